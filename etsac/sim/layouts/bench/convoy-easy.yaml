layouts:
  - name: convoy-easy-000
    dim: 2
    family: convoy
    tier: easy
    step_limit: 67
    start: {position: [42.172, 28.406], heading: 3.071}
    target: {center: [7.61, 28.406], radius: 2.0}
    obstacles:
      - {center: [25.807, 23.154], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [25.807, 20.509], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [25.807, 17.865], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [25.807, 15.221], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [25.807, 12.577], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [25.807, 9.933], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [25.807, 7.288], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [25.807, 4.644], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [25.807, 2.0], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [25.807, 37.154], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [25.807, 39.865], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [25.807, 42.577], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [25.807, 45.288], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [25.807, 48.0], radius: 2.0, velocity: [0.4, 0.0]}
    oracle: {waypoints: [[42.172, 28.406], [7.61, 28.406]], planned_length: 34.562, driven_length: 33.4968, optimal_time: 11.1656, step_limit: 67, oracle_steps: 34, min_clearance: 3.2374, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.2532, average_visibility: 6.9214, dispersion: 0.7429, characteristic_dimension: 10.0061, tortuosity: 1.0, trap_depth: 0.0, score: 0.1914}
  - name: convoy-easy-001
    dim: 2
    family: convoy
    tier: easy
    step_limit: 61
    start: {position: [10.754, 19.064], heading: -0.089}
    target: {center: [42.468, 19.064], radius: 2.0}
    obstacles:
      - {center: [26.177, 28.92], radius: 2.0, velocity: [-0.4, 0.0]}
      - {center: [26.177, 31.646], radius: 2.0, velocity: [-0.4, 0.0]}
      - {center: [26.177, 34.371], radius: 2.0, velocity: [-0.4, 0.0]}
      - {center: [26.177, 37.097], radius: 2.0, velocity: [-0.4, 0.0]}
      - {center: [26.177, 39.823], radius: 2.0, velocity: [-0.4, 0.0]}
      - {center: [26.177, 42.549], radius: 2.0, velocity: [-0.4, 0.0]}
      - {center: [26.177, 45.274], radius: 2.0, velocity: [-0.4, 0.0]}
      - {center: [26.177, 48.0], radius: 2.0, velocity: [-0.4, 0.0]}
      - {center: [26.177, 14.92], radius: 2.0, velocity: [-0.4, 0.0]}
      - {center: [26.177, 12.336], radius: 2.0, velocity: [-0.4, 0.0]}
      - {center: [26.177, 9.752], radius: 2.0, velocity: [-0.4, 0.0]}
      - {center: [26.177, 7.168], radius: 2.0, velocity: [-0.4, 0.0]}
      - {center: [26.177, 4.584], radius: 2.0, velocity: [-0.4, 0.0]}
      - {center: [26.177, 2.0], radius: 2.0, velocity: [-0.4, 0.0]}
    oracle: {waypoints: [[10.754, 19.064], [42.468, 19.064]], planned_length: 31.714, driven_length: 30.4968, optimal_time: 10.1656, step_limit: 61, oracle_steps: 31, min_clearance: 2.1853, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.1449, average_visibility: 6.8532, dispersion: 0.8281, characteristic_dimension: 9.1459, tortuosity: 1.0, trap_depth: 0.0, score: 0.2414}
  - name: convoy-easy-002
    dim: 2
    family: convoy
    tier: easy
    step_limit: 69
    start: {position: [28.501, 7.012], heading: 2.012}
    target: {center: [28.501, 42.464], radius: 2.0}
    obstacles:
      - {center: [21.018, 23.246], radius: 2.0, velocity: [0.0, -0.4]}
      - {center: [18.302, 23.246], radius: 2.0, velocity: [0.0, -0.4]}
      - {center: [15.585, 23.246], radius: 2.0, velocity: [0.0, -0.4]}
      - {center: [12.868, 23.246], radius: 2.0, velocity: [0.0, -0.4]}
      - {center: [10.151, 23.246], radius: 2.0, velocity: [0.0, -0.4]}
      - {center: [7.434, 23.246], radius: 2.0, velocity: [0.0, -0.4]}
      - {center: [4.717, 23.246], radius: 2.0, velocity: [0.0, -0.4]}
      - {center: [2.0, 23.246], radius: 2.0, velocity: [0.0, -0.4]}
      - {center: [35.018, 23.246], radius: 2.0, velocity: [0.0, -0.4]}
      - {center: [37.615, 23.246], radius: 2.0, velocity: [0.0, -0.4]}
      - {center: [40.211, 23.246], radius: 2.0, velocity: [0.0, -0.4]}
      - {center: [42.807, 23.246], radius: 2.0, velocity: [0.0, -0.4]}
      - {center: [45.404, 23.246], radius: 2.0, velocity: [0.0, -0.4]}
      - {center: [48.0, 23.246], radius: 2.0, velocity: [0.0, -0.4]}
    oracle: {waypoints: [[28.501, 7.012], [28.501, 42.464]], planned_length: 35.452, driven_length: 34.2092, optimal_time: 11.4031, step_limit: 69, oracle_steps: 35, min_clearance: 4.6659, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 4.5172, average_visibility: 6.9516, dispersion: 0.993, characteristic_dimension: 10.0011, tortuosity: 1.0, trap_depth: 0.0, score: 0.1577}
  - name: convoy-easy-003
    dim: 2
    family: convoy
    tier: easy
    step_limit: 57
    start: {position: [11.675, 26.392], heading: -0.187}
    target: {center: [41.699, 26.392], radius: 2.0}
    obstacles:
      - {center: [26.589, 34.022], radius: 2.0, velocity: [-0.4, 0.0]}
      - {center: [26.589, 36.818], radius: 2.0, velocity: [-0.4, 0.0]}
      - {center: [26.589, 39.613], radius: 2.0, velocity: [-0.4, 0.0]}
      - {center: [26.589, 42.409], radius: 2.0, velocity: [-0.4, 0.0]}
      - {center: [26.589, 45.204], radius: 2.0, velocity: [-0.4, 0.0]}
      - {center: [26.589, 48.0], radius: 2.0, velocity: [-0.4, 0.0]}
      - {center: [26.589, 20.022], radius: 2.0, velocity: [-0.4, 0.0]}
      - {center: [26.589, 17.447], radius: 2.0, velocity: [-0.4, 0.0]}
      - {center: [26.589, 14.873], radius: 2.0, velocity: [-0.4, 0.0]}
      - {center: [26.589, 12.298], radius: 2.0, velocity: [-0.4, 0.0]}
      - {center: [26.589, 9.724], radius: 2.0, velocity: [-0.4, 0.0]}
      - {center: [26.589, 7.149], radius: 2.0, velocity: [-0.4, 0.0]}
      - {center: [26.589, 4.575], radius: 2.0, velocity: [-0.4, 0.0]}
      - {center: [26.589, 2.0], radius: 2.0, velocity: [-0.4, 0.0]}
    oracle: {waypoints: [[11.675, 26.392], [41.699, 26.392]], planned_length: 30.024, driven_length: 28.459, optimal_time: 9.4863, step_limit: 57, oracle_steps: 29, min_clearance: 4.4193, buffer: 0.5, swept: true}
    metrics: {closest_obstacle: 4.3707, average_visibility: 6.9409, dispersion: 1.1803, characteristic_dimension: 10.0043, tortuosity: 1.0, trap_depth: 0.0, score: 0.1662}
  - name: convoy-easy-004
    dim: 2
    family: convoy
    tier: easy
    step_limit: 65
    start: {position: [5.445, 19.537], heading: 0.335}
    target: {center: [39.146, 19.537], radius: 2.0}
    obstacles:
      - {center: [21.72, 29.136], radius: 2.0, velocity: [-0.4, 0.0]}
      - {center: [21.72, 31.831], radius: 2.0, velocity: [-0.4, 0.0]}
      - {center: [21.72, 34.526], radius: 2.0, velocity: [-0.4, 0.0]}
      - {center: [21.72, 37.221], radius: 2.0, velocity: [-0.4, 0.0]}
      - {center: [21.72, 39.916], radius: 2.0, velocity: [-0.4, 0.0]}
      - {center: [21.72, 42.61], radius: 2.0, velocity: [-0.4, 0.0]}
      - {center: [21.72, 45.305], radius: 2.0, velocity: [-0.4, 0.0]}
      - {center: [21.72, 48.0], radius: 2.0, velocity: [-0.4, 0.0]}
      - {center: [21.72, 15.136], radius: 2.0, velocity: [-0.4, 0.0]}
      - {center: [21.72, 12.509], radius: 2.0, velocity: [-0.4, 0.0]}
      - {center: [21.72, 9.882], radius: 2.0, velocity: [-0.4, 0.0]}
      - {center: [21.72, 7.255], radius: 2.0, velocity: [-0.4, 0.0]}
      - {center: [21.72, 4.627], radius: 2.0, velocity: [-0.4, 0.0]}
      - {center: [21.72, 2.0], radius: 2.0, velocity: [-0.4, 0.0]}
    oracle: {waypoints: [[5.445, 19.537], [39.146, 19.537]], planned_length: 33.701, driven_length: 32.3351, optimal_time: 10.7784, step_limit: 65, oracle_steps: 33, min_clearance: 2.5025, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.401, average_visibility: 6.8728, dispersion: 0.8382, characteristic_dimension: 9.401, tortuosity: 1.0, trap_depth: 0.0, score: 0.2295}
  - name: convoy-easy-005
    dim: 2
    family: convoy
    tier: easy
    step_limit: 59
    start: {position: [42.694, 28.339], heading: 2.98}
    target: {center: [12.216, 28.339], radius: 2.0}
    obstacles:
      - {center: [25.281, 21.739], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [25.281, 18.919], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [25.281, 16.099], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [25.281, 13.279], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [25.281, 10.46], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [25.281, 7.64], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [25.281, 4.82], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [25.281, 2.0], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [25.281, 35.739], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [25.281, 38.191], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [25.281, 40.643], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [25.281, 43.096], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [25.281, 45.548], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [25.281, 48.0], radius: 2.0, velocity: [0.4, 0.0]}
    oracle: {waypoints: [[42.694, 28.339], [12.216, 28.339]], planned_length: 30.478, driven_length: 29.4733, optimal_time: 9.8244, step_limit: 59, oracle_steps: 30, min_clearance: 4.6642, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 4.6004, average_visibility: 6.9453, dispersion: 1.1382, characteristic_dimension: 10.0029, tortuosity: 1.0, trap_depth: 0.0, score: 0.1583}
  - name: convoy-easy-006
    dim: 2
    family: convoy
    tier: easy
    step_limit: 67
    start: {position: [44.201, 21.053], heading: 2.829}
    target: {center: [9.893, 21.053], radius: 2.0}
    obstacles:
      - {center: [23.679, 12.94], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [23.679, 10.205], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [23.679, 7.47], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [23.679, 4.735], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [23.679, 2.0], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [23.679, 26.94], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [23.679, 29.573], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [23.679, 32.205], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [23.679, 34.838], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [23.679, 37.47], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [23.679, 40.103], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [23.679, 42.735], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [23.679, 45.368], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [23.679, 48.0], radius: 2.0, velocity: [0.4, 0.0]}
    oracle: {waypoints: [[44.201, 21.053], [9.893, 21.053]], planned_length: 34.308, driven_length: 33.3578, optimal_time: 11.1193, step_limit: 67, oracle_steps: 34, min_clearance: 3.7322, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.887, average_visibility: 6.9354, dispersion: 1.0935, characteristic_dimension: 10.0001, tortuosity: 1.0, trap_depth: 0.0, score: 0.1793}
  - name: convoy-easy-007
    dim: 2
    family: convoy
    tier: easy
    step_limit: 57
    start: {position: [41.682, 29.302], heading: -2.801}
    target: {center: [11.58, 29.302], radius: 2.0}
    obstacles:
      - {center: [27.906, 19.766], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [27.906, 16.805], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [27.906, 13.844], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [27.906, 10.883], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [27.906, 7.922], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [27.906, 4.961], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [27.906, 2.0], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [27.906, 33.766], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [27.906, 36.613], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [27.906, 39.459], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [27.906, 42.306], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [27.906, 45.153], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [27.906, 48.0], radius: 2.0, velocity: [0.4, 0.0]}
    oracle: {waypoints: [[41.682, 29.302], [11.58, 29.302]], planned_length: 30.102, driven_length: 28.3278, optimal_time: 9.4426, step_limit: 57, oracle_steps: 29, min_clearance: 2.3481, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.4645, average_visibility: 6.8713, dispersion: 0.8197, characteristic_dimension: 9.4651, tortuosity: 1.0, trap_depth: 0.0, score: 0.2263}
  - name: convoy-easy-008
    dim: 2
    family: convoy
    tier: easy
    step_limit: 67
    start: {position: [15.979, 5.962], heading: 1.357}
    target: {center: [15.979, 40.797], radius: 2.0}
    obstacles:
      - {center: [8.177, 22.467], radius: 2.0, velocity: [0.0, -0.4]}
      - {center: [6.118, 22.467], radius: 2.0, velocity: [0.0, -0.4]}
      - {center: [4.059, 22.467], radius: 2.0, velocity: [0.0, -0.4]}
      - {center: [2.0, 22.467], radius: 2.0, velocity: [0.0, -0.4]}
      - {center: [22.177, 22.467], radius: 2.0, velocity: [0.0, -0.4]}
      - {center: [25.046, 22.467], radius: 2.0, velocity: [0.0, -0.4]}
      - {center: [27.915, 22.467], radius: 2.0, velocity: [0.0, -0.4]}
      - {center: [30.785, 22.467], radius: 2.0, velocity: [0.0, -0.4]}
      - {center: [33.654, 22.467], radius: 2.0, velocity: [0.0, -0.4]}
      - {center: [36.523, 22.467], radius: 2.0, velocity: [0.0, -0.4]}
      - {center: [39.392, 22.467], radius: 2.0, velocity: [0.0, -0.4]}
      - {center: [42.262, 22.467], radius: 2.0, velocity: [0.0, -0.4]}
      - {center: [45.131, 22.467], radius: 2.0, velocity: [0.0, -0.4]}
      - {center: [48.0, 22.467], radius: 2.0, velocity: [0.0, -0.4]}
    oracle: {waypoints: [[15.979, 5.962], [15.979, 40.797]], planned_length: 34.835, driven_length: 33.4423, optimal_time: 11.1474, step_limit: 67, oracle_steps: 34, min_clearance: 4.1322, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 4.198, average_visibility: 6.9434, dispersion: 1.0922, characteristic_dimension: 10.0002, tortuosity: 1.0, trap_depth: 0.0, score: 0.1696}
  - name: convoy-easy-009
    dim: 2
    family: convoy
    tier: easy
    step_limit: 69
    start: {position: [23.289, 8.315], heading: 1.851}
    target: {center: [23.289, 43.956], radius: 2.0}
    obstacles:
      - {center: [15.881, 29.822], radius: 2.0, velocity: [0.0, -0.4]}
      - {center: [13.105, 29.822], radius: 2.0, velocity: [0.0, -0.4]}
      - {center: [10.329, 29.822], radius: 2.0, velocity: [0.0, -0.4]}
      - {center: [7.552, 29.822], radius: 2.0, velocity: [0.0, -0.4]}
      - {center: [4.776, 29.822], radius: 2.0, velocity: [0.0, -0.4]}
      - {center: [2.0, 29.822], radius: 2.0, velocity: [0.0, -0.4]}
      - {center: [29.881, 29.822], radius: 2.0, velocity: [0.0, -0.4]}
      - {center: [32.47, 29.822], radius: 2.0, velocity: [0.0, -0.4]}
      - {center: [35.058, 29.822], radius: 2.0, velocity: [0.0, -0.4]}
      - {center: [37.646, 29.822], radius: 2.0, velocity: [0.0, -0.4]}
      - {center: [40.235, 29.822], radius: 2.0, velocity: [0.0, -0.4]}
      - {center: [42.823, 29.822], radius: 2.0, velocity: [0.0, -0.4]}
      - {center: [45.412, 29.822], radius: 2.0, velocity: [0.0, -0.4]}
      - {center: [48.0, 29.822], radius: 2.0, velocity: [0.0, -0.4]}
    oracle: {waypoints: [[23.289, 8.315], [23.289, 43.956]], planned_length: 35.641, driven_length: 34.3883, optimal_time: 11.4628, step_limit: 69, oracle_steps: 35, min_clearance: 4.6939, buffer: 0.5, swept: true}
    metrics: {closest_obstacle: 4.5954, average_visibility: 6.9512, dispersion: 1.0278, characteristic_dimension: 10.0223, tortuosity: 1.0, trap_depth: 0.0, score: 0.1557}
  - name: convoy-easy-010
    dim: 2
    family: convoy
    tier: easy
    step_limit: 63
    start: {position: [20.117, 42.109], heading: -2.024}
    target: {center: [20.117, 9.717], radius: 2.0}
    obstacles:
      - {center: [26.24, 21.934], radius: 2.0, velocity: [-0.0, 0.4]}
      - {center: [28.96, 21.934], radius: 2.0, velocity: [-0.0, 0.4]}
      - {center: [31.68, 21.934], radius: 2.0, velocity: [-0.0, 0.4]}
      - {center: [34.4, 21.934], radius: 2.0, velocity: [-0.0, 0.4]}
      - {center: [37.12, 21.934], radius: 2.0, velocity: [-0.0, 0.4]}
      - {center: [39.84, 21.934], radius: 2.0, velocity: [-0.0, 0.4]}
      - {center: [42.56, 21.934], radius: 2.0, velocity: [-0.0, 0.4]}
      - {center: [45.28, 21.934], radius: 2.0, velocity: [-0.0, 0.4]}
      - {center: [48.0, 21.934], radius: 2.0, velocity: [-0.0, 0.4]}
      - {center: [12.24, 21.934], radius: 2.0, velocity: [-0.0, 0.4]}
      - {center: [9.68, 21.934], radius: 2.0, velocity: [-0.0, 0.4]}
      - {center: [7.12, 21.934], radius: 2.0, velocity: [-0.0, 0.4]}
      - {center: [4.56, 21.934], radius: 2.0, velocity: [-0.0, 0.4]}
      - {center: [2.0, 21.934], radius: 2.0, velocity: [-0.0, 0.4]}
    oracle: {waypoints: [[20.117, 42.109], [20.117, 9.717]], planned_length: 32.392, driven_length: 31.1934, optimal_time: 10.3978, step_limit: 63, oracle_steps: 32, min_clearance: 4.2551, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 4.1242, average_visibility: 6.9414, dispersion: 1.084, characteristic_dimension: 10.0071, tortuosity: 1.0, trap_depth: 0.0, score: 0.1716}
  - name: convoy-easy-011
    dim: 2
    family: convoy
    tier: easy
    step_limit: 61
    start: {position: [13.062, 14.355], heading: -0.465}
    target: {center: [44.176, 14.355], radius: 2.0}
    obstacles:
      - {center: [27.442, 22.879], radius: 2.0, velocity: [-0.4, 0.0]}
      - {center: [27.442, 25.67], radius: 2.0, velocity: [-0.4, 0.0]}
      - {center: [27.442, 28.461], radius: 2.0, velocity: [-0.4, 0.0]}
      - {center: [27.442, 31.253], radius: 2.0, velocity: [-0.4, 0.0]}
      - {center: [27.442, 34.044], radius: 2.0, velocity: [-0.4, 0.0]}
      - {center: [27.442, 36.835], radius: 2.0, velocity: [-0.4, 0.0]}
      - {center: [27.442, 39.626], radius: 2.0, velocity: [-0.4, 0.0]}
      - {center: [27.442, 42.418], radius: 2.0, velocity: [-0.4, 0.0]}
      - {center: [27.442, 45.209], radius: 2.0, velocity: [-0.4, 0.0]}
      - {center: [27.442, 48.0], radius: 2.0, velocity: [-0.4, 0.0]}
      - {center: [27.442, 8.879], radius: 2.0, velocity: [-0.4, 0.0]}
      - {center: [27.442, 6.586], radius: 2.0, velocity: [-0.4, 0.0]}
      - {center: [27.442, 4.293], radius: 2.0, velocity: [-0.4, 0.0]}
      - {center: [27.442, 2.0], radius: 2.0, velocity: [-0.4, 0.0]}
    oracle: {waypoints: [[13.062, 14.355], [44.176, 14.355]], planned_length: 31.114, driven_length: 30.1716, optimal_time: 10.0572, step_limit: 61, oracle_steps: 31, min_clearance: 3.4303, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.4766, average_visibility: 6.9166, dispersion: 0.9524, characteristic_dimension: 10.0033, tortuosity: 1.0, trap_depth: 0.0, score: 0.1892}
  - name: convoy-easy-012
    dim: 2
    family: convoy
    tier: easy
    step_limit: 71
    start: {position: [9.706, 42.56], heading: -2.065}
    target: {center: [9.706, 7.023], radius: 2.0}
    obstacles:
      - {center: [21.316, 21.372], radius: 2.0, velocity: [-0.0, 0.4]}
      - {center: [24.281, 21.372], radius: 2.0, velocity: [-0.0, 0.4]}
      - {center: [27.246, 21.372], radius: 2.0, velocity: [-0.0, 0.4]}
      - {center: [30.211, 21.372], radius: 2.0, velocity: [-0.0, 0.4]}
      - {center: [33.176, 21.372], radius: 2.0, velocity: [-0.0, 0.4]}
      - {center: [36.141, 21.372], radius: 2.0, velocity: [-0.0, 0.4]}
      - {center: [39.105, 21.372], radius: 2.0, velocity: [-0.0, 0.4]}
      - {center: [42.07, 21.372], radius: 2.0, velocity: [-0.0, 0.4]}
      - {center: [45.035, 21.372], radius: 2.0, velocity: [-0.0, 0.4]}
      - {center: [48.0, 21.372], radius: 2.0, velocity: [-0.0, 0.4]}
      - {center: [7.316, 21.372], radius: 2.0, velocity: [-0.0, 0.4]}
      - {center: [4.658, 21.372], radius: 2.0, velocity: [-0.0, 0.4]}
      - {center: [2.0, 21.372], radius: 2.0, velocity: [-0.0, 0.4]}
    oracle: {waypoints: [[9.706, 42.56], [12.875, 29.625], [12.625, 19.875], [9.706, 7.023]], planned_length: 36.2501, driven_length: 35.1826, optimal_time: 11.7275, step_limit: 71, oracle_steps: 37, min_clearance: 3.7506, buffer: 1.0, swept: true}
    metrics: {closest_obstacle: 3.4488, average_visibility: 6.9294, dispersion: 0.7483, characteristic_dimension: 10.0016, tortuosity: 1.0201, trap_depth: 0.0, score: 0.1887}
  - name: convoy-easy-013
    dim: 2
    family: convoy
    tier: easy
    step_limit: 67
    start: {position: [36.874, 7.475], heading: 1.871}
    target: {center: [36.874, 42.599], radius: 2.0}
    obstacles:
      - {center: [30.362, 27.894], radius: 2.0, velocity: [0.0, -0.4]}
      - {center: [27.526, 27.894], radius: 2.0, velocity: [0.0, -0.4]}
      - {center: [24.69, 27.894], radius: 2.0, velocity: [0.0, -0.4]}
      - {center: [21.854, 27.894], radius: 2.0, velocity: [0.0, -0.4]}
      - {center: [19.017, 27.894], radius: 2.0, velocity: [0.0, -0.4]}
      - {center: [16.181, 27.894], radius: 2.0, velocity: [0.0, -0.4]}
      - {center: [13.345, 27.894], radius: 2.0, velocity: [0.0, -0.4]}
      - {center: [10.509, 27.894], radius: 2.0, velocity: [0.0, -0.4]}
      - {center: [7.672, 27.894], radius: 2.0, velocity: [0.0, -0.4]}
      - {center: [4.836, 27.894], radius: 2.0, velocity: [0.0, -0.4]}
      - {center: [2.0, 27.894], radius: 2.0, velocity: [0.0, -0.4]}
      - {center: [44.362, 27.894], radius: 2.0, velocity: [0.0, -0.4]}
      - {center: [46.181, 27.894], radius: 2.0, velocity: [0.0, -0.4]}
      - {center: [48.0, 27.894], radius: 2.0, velocity: [0.0, -0.4]}
    oracle: {waypoints: [[36.874, 7.475], [36.874, 42.599]], planned_length: 35.124, driven_length: 33.3699, optimal_time: 11.1233, step_limit: 67, oracle_steps: 34, min_clearance: 4.3529, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 4.5131, average_visibility: 6.9511, dispersion: 0.9859, characteristic_dimension: 10.0072, tortuosity: 1.0, trap_depth: 0.0, score: 0.1576}
  - name: convoy-easy-014
    dim: 2
    family: convoy
    tier: easy
    step_limit: 61
    start: {position: [8.49, 14.049], heading: 0.232}
    target: {center: [40.169, 14.049], radius: 2.0}
    obstacles:
      - {center: [26.396, 22.327], radius: 2.0, velocity: [-0.4, 0.0]}
      - {center: [26.396, 25.179], radius: 2.0, velocity: [-0.4, 0.0]}
      - {center: [26.396, 28.032], radius: 2.0, velocity: [-0.4, 0.0]}
      - {center: [26.396, 30.884], radius: 2.0, velocity: [-0.4, 0.0]}
      - {center: [26.396, 33.737], radius: 2.0, velocity: [-0.4, 0.0]}
      - {center: [26.396, 36.59], radius: 2.0, velocity: [-0.4, 0.0]}
      - {center: [26.396, 39.442], radius: 2.0, velocity: [-0.4, 0.0]}
      - {center: [26.396, 42.295], radius: 2.0, velocity: [-0.4, 0.0]}
      - {center: [26.396, 45.147], radius: 2.0, velocity: [-0.4, 0.0]}
      - {center: [26.396, 48.0], radius: 2.0, velocity: [-0.4, 0.0]}
      - {center: [26.396, 8.327], radius: 2.0, velocity: [-0.4, 0.0]}
      - {center: [26.396, 6.218], radius: 2.0, velocity: [-0.4, 0.0]}
      - {center: [26.396, 4.109], radius: 2.0, velocity: [-0.4, 0.0]}
      - {center: [26.396, 2.0], radius: 2.0, velocity: [-0.4, 0.0]}
    oracle: {waypoints: [[8.49, 14.049], [40.169, 14.049]], planned_length: 31.679, driven_length: 30.4288, optimal_time: 10.1429, step_limit: 61, oracle_steps: 31, min_clearance: 3.8548, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.7251, average_visibility: 6.9282, dispersion: 1.0625, characteristic_dimension: 10.0179, tortuosity: 1.0, trap_depth: 0.0, score: 0.1834}
  - name: convoy-easy-015
    dim: 2
    family: convoy
    tier: easy
    step_limit: 63
    start: {position: [43.912, 6.77], heading: 1.605}
    target: {center: [43.912, 39.609], radius: 2.0}
    obstacles:
      - {center: [36.912, 25.64], radius: 2.0, velocity: [0.0, -0.4]}
      - {center: [34.002, 25.64], radius: 2.0, velocity: [0.0, -0.4]}
      - {center: [31.093, 25.64], radius: 2.0, velocity: [0.0, -0.4]}
      - {center: [28.184, 25.64], radius: 2.0, velocity: [0.0, -0.4]}
      - {center: [25.275, 25.64], radius: 2.0, velocity: [0.0, -0.4]}
      - {center: [22.365, 25.64], radius: 2.0, velocity: [0.0, -0.4]}
      - {center: [19.456, 25.64], radius: 2.0, velocity: [0.0, -0.4]}
      - {center: [16.547, 25.64], radius: 2.0, velocity: [0.0, -0.4]}
      - {center: [13.637, 25.64], radius: 2.0, velocity: [0.0, -0.4]}
      - {center: [10.728, 25.64], radius: 2.0, velocity: [0.0, -0.4]}
      - {center: [7.819, 25.64], radius: 2.0, velocity: [0.0, -0.4]}
      - {center: [4.909, 25.64], radius: 2.0, velocity: [0.0, -0.4]}
      - {center: [2.0, 25.64], radius: 2.0, velocity: [0.0, -0.4]}
      - {center: [48.0, 25.64], radius: 2.0, velocity: [0.0, -0.4]}
      - {center: [48.0, 25.64], radius: 2.0, velocity: [0.0, -0.4]}
    oracle: {waypoints: [[43.912, 6.77], [43.912, 39.609]], planned_length: 32.839, driven_length: 31.4958, optimal_time: 10.4986, step_limit: 63, oracle_steps: 32, min_clearance: 2.1113, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.088, average_visibility: 6.7348, dispersion: 2.6015, characteristic_dimension: 7.088, tortuosity: 1.0, trap_depth: 0.0, score: 0.3141}
  - name: convoy-easy-016
    dim: 2
    family: convoy
    tier: easy
    step_limit: 59
    start: {position: [6.212, 25.095], heading: 0.003}
    target: {center: [36.828, 25.095], radius: 2.0}
    obstacles:
      - {center: [21.609, 32.347], radius: 2.0, velocity: [-0.4, 0.0]}
      - {center: [21.609, 34.956], radius: 2.0, velocity: [-0.4, 0.0]}
      - {center: [21.609, 37.565], radius: 2.0, velocity: [-0.4, 0.0]}
      - {center: [21.609, 40.174], radius: 2.0, velocity: [-0.4, 0.0]}
      - {center: [21.609, 42.782], radius: 2.0, velocity: [-0.4, 0.0]}
      - {center: [21.609, 45.391], radius: 2.0, velocity: [-0.4, 0.0]}
      - {center: [21.609, 48.0], radius: 2.0, velocity: [-0.4, 0.0]}
      - {center: [21.609, 18.347], radius: 2.0, velocity: [-0.4, 0.0]}
      - {center: [21.609, 15.623], radius: 2.0, velocity: [-0.4, 0.0]}
      - {center: [21.609, 12.898], radius: 2.0, velocity: [-0.4, 0.0]}
      - {center: [21.609, 10.174], radius: 2.0, velocity: [-0.4, 0.0]}
      - {center: [21.609, 7.449], radius: 2.0, velocity: [-0.4, 0.0]}
      - {center: [21.609, 4.725], radius: 2.0, velocity: [-0.4, 0.0]}
      - {center: [21.609, 2.0], radius: 2.0, velocity: [-0.4, 0.0]}
    oracle: {waypoints: [[6.212, 25.095], [36.828, 25.095]], planned_length: 30.616, driven_length: 29.4953, optimal_time: 9.8318, step_limit: 59, oracle_steps: 30, min_clearance: 4.7454, buffer: 0.5, swept: true}
    metrics: {closest_obstacle: 4.7488, average_visibility: 6.9462, dispersion: 1.1613, characteristic_dimension: 10.0053, tortuosity: 1.0, trap_depth: 0.0, score: 0.1542}
  - name: convoy-easy-017
    dim: 2
    family: convoy
    tier: easy
    step_limit: 65
    start: {position: [10.355, 27.357], heading: -0.326}
    target: {center: [43.736, 27.357], radius: 2.0}
    obstacles:
      - {center: [25.711, 32.913], radius: 2.0, velocity: [-0.4, 0.0]}
      - {center: [25.711, 35.427], radius: 2.0, velocity: [-0.4, 0.0]}
      - {center: [25.711, 37.942], radius: 2.0, velocity: [-0.4, 0.0]}
      - {center: [25.711, 40.456], radius: 2.0, velocity: [-0.4, 0.0]}
      - {center: [25.711, 42.971], radius: 2.0, velocity: [-0.4, 0.0]}
      - {center: [25.711, 45.485], radius: 2.0, velocity: [-0.4, 0.0]}
      - {center: [25.711, 48.0], radius: 2.0, velocity: [-0.4, 0.0]}
      - {center: [25.711, 18.913], radius: 2.0, velocity: [-0.4, 0.0]}
      - {center: [25.711, 16.094], radius: 2.0, velocity: [-0.4, 0.0]}
      - {center: [25.711, 13.275], radius: 2.0, velocity: [-0.4, 0.0]}
      - {center: [25.711, 10.456], radius: 2.0, velocity: [-0.4, 0.0]}
      - {center: [25.711, 7.638], radius: 2.0, velocity: [-0.4, 0.0]}
      - {center: [25.711, 4.819], radius: 2.0, velocity: [-0.4, 0.0]}
      - {center: [25.711, 2.0], radius: 2.0, velocity: [-0.4, 0.0]}
    oracle: {waypoints: [[10.355, 27.357], [43.736, 27.357]], planned_length: 33.381, driven_length: 32.3447, optimal_time: 10.7816, step_limit: 65, oracle_steps: 33, min_clearance: 3.5711, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.5562, average_visibility: 6.9264, dispersion: 0.9185, characteristic_dimension: 10.0013, tortuosity: 1.0, trap_depth: 0.0, score: 0.1858}
  - name: convoy-easy-018
    dim: 2
    family: convoy
    tier: easy
    step_limit: 57
    start: {position: [19.528, 40.082], heading: -1.354}
    target: {center: [19.528, 9.914], radius: 2.0}
    obstacles:
      - {center: [29.273, 24.407], radius: 2.0, velocity: [-0.0, 0.4]}
      - {center: [31.949, 24.407], radius: 2.0, velocity: [-0.0, 0.4]}
      - {center: [34.624, 24.407], radius: 2.0, velocity: [-0.0, 0.4]}
      - {center: [37.299, 24.407], radius: 2.0, velocity: [-0.0, 0.4]}
      - {center: [39.974, 24.407], radius: 2.0, velocity: [-0.0, 0.4]}
      - {center: [42.65, 24.407], radius: 2.0, velocity: [-0.0, 0.4]}
      - {center: [45.325, 24.407], radius: 2.0, velocity: [-0.0, 0.4]}
      - {center: [48.0, 24.407], radius: 2.0, velocity: [-0.0, 0.4]}
      - {center: [15.273, 24.407], radius: 2.0, velocity: [-0.0, 0.4]}
      - {center: [12.619, 24.407], radius: 2.0, velocity: [-0.0, 0.4]}
      - {center: [9.964, 24.407], radius: 2.0, velocity: [-0.0, 0.4]}
      - {center: [7.309, 24.407], radius: 2.0, velocity: [-0.0, 0.4]}
      - {center: [4.655, 24.407], radius: 2.0, velocity: [-0.0, 0.4]}
      - {center: [2.0, 24.407], radius: 2.0, velocity: [-0.0, 0.4]}
    oracle: {waypoints: [[19.528, 40.082], [19.528, 9.914]], planned_length: 30.168, driven_length: 28.4393, optimal_time: 9.4798, step_limit: 57, oracle_steps: 29, min_clearance: 2.2448, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.2559, average_visibility: 6.8538, dispersion: 0.8361, characteristic_dimension: 9.257, tortuosity: 1.0, trap_depth: 0.0, score: 0.2365}
  - name: convoy-easy-019
    dim: 2
    family: convoy
    tier: easy
    step_limit: 67
    start: {position: [40.238, 8.418], heading: 1.265}
    target: {center: [40.238, 42.764], radius: 2.0}
    obstacles:
      - {center: [33.308, 27.795], radius: 2.0, velocity: [0.0, -0.4]}
      - {center: [30.462, 27.795], radius: 2.0, velocity: [0.0, -0.4]}
      - {center: [27.616, 27.795], radius: 2.0, velocity: [0.0, -0.4]}
      - {center: [24.77, 27.795], radius: 2.0, velocity: [0.0, -0.4]}
      - {center: [21.923, 27.795], radius: 2.0, velocity: [0.0, -0.4]}
      - {center: [19.077, 27.795], radius: 2.0, velocity: [0.0, -0.4]}
      - {center: [16.231, 27.795], radius: 2.0, velocity: [0.0, -0.4]}
      - {center: [13.385, 27.795], radius: 2.0, velocity: [0.0, -0.4]}
      - {center: [10.539, 27.795], radius: 2.0, velocity: [0.0, -0.4]}
      - {center: [7.692, 27.795], radius: 2.0, velocity: [0.0, -0.4]}
      - {center: [4.846, 27.795], radius: 2.0, velocity: [0.0, -0.4]}
      - {center: [2.0, 27.795], radius: 2.0, velocity: [0.0, -0.4]}
      - {center: [47.308, 27.795], radius: 2.0, velocity: [0.0, -0.4]}
      - {center: [48.0, 27.795], radius: 2.0, velocity: [0.0, -0.4]}
    oracle: {waypoints: [[40.238, 8.418], [40.238, 42.764]], planned_length: 34.346, driven_length: 33.3646, optimal_time: 11.1215, step_limit: 67, oracle_steps: 34, min_clearance: 4.8866, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 4.9302, average_visibility: 6.9539, dispersion: 0.9353, characteristic_dimension: 10.0012, tortuosity: 1.0, trap_depth: 0.0, score: 0.1439}
  - name: convoy-easy-020
    dim: 2
    family: convoy
    tier: easy
    step_limit: 67
    start: {position: [10.008, 27.457], heading: 0.115}
    target: {center: [44.849, 27.457], radius: 2.0}
    obstacles:
      - {center: [27.55, 33.847], radius: 2.0, velocity: [-0.4, 0.0]}
      - {center: [27.55, 36.677], radius: 2.0, velocity: [-0.4, 0.0]}
      - {center: [27.55, 39.508], radius: 2.0, velocity: [-0.4, 0.0]}
      - {center: [27.55, 42.339], radius: 2.0, velocity: [-0.4, 0.0]}
      - {center: [27.55, 45.169], radius: 2.0, velocity: [-0.4, 0.0]}
      - {center: [27.55, 48.0], radius: 2.0, velocity: [-0.4, 0.0]}
      - {center: [27.55, 19.847], radius: 2.0, velocity: [-0.4, 0.0]}
      - {center: [27.55, 16.872], radius: 2.0, velocity: [-0.4, 0.0]}
      - {center: [27.55, 13.898], radius: 2.0, velocity: [-0.4, 0.0]}
      - {center: [27.55, 10.923], radius: 2.0, velocity: [-0.4, 0.0]}
      - {center: [27.55, 7.949], radius: 2.0, velocity: [-0.4, 0.0]}
      - {center: [27.55, 4.974], radius: 2.0, velocity: [-0.4, 0.0]}
      - {center: [27.55, 2.0], radius: 2.0, velocity: [-0.4, 0.0]}
    oracle: {waypoints: [[10.008, 27.457], [44.849, 27.457]], planned_length: 34.841, driven_length: 33.4941, optimal_time: 11.1647, step_limit: 67, oracle_steps: 34, min_clearance: 4.339, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 4.3909, average_visibility: 6.9428, dispersion: 1.1206, characteristic_dimension: 10.0058, tortuosity: 1.0, trap_depth: 0.0, score: 0.1643}
  - name: convoy-easy-021
    dim: 2
    family: convoy
    tier: easy
    step_limit: 69
    start: {position: [41.662, 5.059], heading: 2.881}
    target: {center: [5.839, 5.059], radius: 2.0}
    obstacles:
      - {center: [23.884, 2.0], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [23.884, 2.0], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [23.884, 2.0], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [23.884, 12.059], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [23.884, 15.054], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [23.884, 18.049], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [23.884, 21.044], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [23.884, 24.039], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [23.884, 27.034], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [23.884, 30.029], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [23.884, 33.025], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [23.884, 36.02], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [23.884, 39.015], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [23.884, 42.01], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [23.884, 45.005], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [23.884, 48.0], radius: 2.0, velocity: [0.4, 0.0]}
    oracle: {waypoints: [[41.662, 5.059], [32.5, 7.0], [22.0, 7.0], [5.839, 5.059]], planned_length: 36.1425, driven_length: 34.3409, optimal_time: 11.447, step_limit: 69, oracle_steps: 35, min_clearance: 2.8781, buffer: 1.0, swept: true}
    metrics: {closest_obstacle: 3.003, average_visibility: 6.7366, dispersion: 2.7808, characteristic_dimension: 6.0742, tortuosity: 1.0089, trap_depth: 0.0, score: 0.3069}
  - name: convoy-easy-022
    dim: 2
    family: convoy
    tier: easy
    step_limit: 67
    start: {position: [42.655, 40.593], heading: -1.134}
    target: {center: [42.655, 5.741], radius: 2.0}
    obstacles:
      - {center: [48.0, 19.336], radius: 2.0, velocity: [-0.0, 0.4]}
      - {center: [48.0, 19.336], radius: 2.0, velocity: [-0.0, 0.4]}
      - {center: [35.655, 19.336], radius: 2.0, velocity: [-0.0, 0.4]}
      - {center: [32.85, 19.336], radius: 2.0, velocity: [-0.0, 0.4]}
      - {center: [30.046, 19.336], radius: 2.0, velocity: [-0.0, 0.4]}
      - {center: [27.241, 19.336], radius: 2.0, velocity: [-0.0, 0.4]}
      - {center: [24.437, 19.336], radius: 2.0, velocity: [-0.0, 0.4]}
      - {center: [21.632, 19.336], radius: 2.0, velocity: [-0.0, 0.4]}
      - {center: [18.827, 19.336], radius: 2.0, velocity: [-0.0, 0.4]}
      - {center: [16.023, 19.336], radius: 2.0, velocity: [-0.0, 0.4]}
      - {center: [13.218, 19.336], radius: 2.0, velocity: [-0.0, 0.4]}
      - {center: [10.414, 19.336], radius: 2.0, velocity: [-0.0, 0.4]}
      - {center: [7.609, 19.336], radius: 2.0, velocity: [-0.0, 0.4]}
      - {center: [4.805, 19.336], radius: 2.0, velocity: [-0.0, 0.4]}
      - {center: [2.0, 19.336], radius: 2.0, velocity: [-0.0, 0.4]}
    oracle: {waypoints: [[42.655, 40.593], [42.655, 5.741]], planned_length: 34.852, driven_length: 33.2151, optimal_time: 11.0717, step_limit: 67, oracle_steps: 34, min_clearance: 3.2539, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.3494, average_visibility: 6.897, dispersion: 1.1915, characteristic_dimension: 8.3688, tortuosity: 1.0, trap_depth: 0.0, score: 0.2232}
  - name: convoy-easy-023
    dim: 2
    family: convoy
    tier: easy
    step_limit: 61
    start: {position: [33.125, 11.837], heading: 1.852}
    target: {center: [33.125, 43.25], radius: 2.0}
    obstacles:
      - {center: [27.151, 27.808], radius: 2.0, velocity: [0.0, -0.4]}
      - {center: [24.357, 27.808], radius: 2.0, velocity: [0.0, -0.4]}
      - {center: [21.562, 27.808], radius: 2.0, velocity: [0.0, -0.4]}
      - {center: [18.768, 27.808], radius: 2.0, velocity: [0.0, -0.4]}
      - {center: [15.973, 27.808], radius: 2.0, velocity: [0.0, -0.4]}
      - {center: [13.178, 27.808], radius: 2.0, velocity: [0.0, -0.4]}
      - {center: [10.384, 27.808], radius: 2.0, velocity: [0.0, -0.4]}
      - {center: [7.589, 27.808], radius: 2.0, velocity: [0.0, -0.4]}
      - {center: [4.795, 27.808], radius: 2.0, velocity: [0.0, -0.4]}
      - {center: [2.0, 27.808], radius: 2.0, velocity: [0.0, -0.4]}
      - {center: [41.151, 27.808], radius: 2.0, velocity: [0.0, -0.4]}
      - {center: [43.434, 27.808], radius: 2.0, velocity: [0.0, -0.4]}
      - {center: [45.717, 27.808], radius: 2.0, velocity: [0.0, -0.4]}
      - {center: [48.0, 27.808], radius: 2.0, velocity: [0.0, -0.4]}
    oracle: {waypoints: [[33.125, 11.837], [33.125, 43.25]], planned_length: 31.413, driven_length: 30.3878, optimal_time: 10.1293, step_limit: 61, oracle_steps: 31, min_clearance: 3.9007, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.9742, average_visibility: 6.9361, dispersion: 1.1654, characteristic_dimension: 10.0009, tortuosity: 1.0, trap_depth: 0.0, score: 0.1781}
  - name: convoy-easy-024
    dim: 2
    family: convoy
    tier: easy
    step_limit: 65
    start: {position: [9.45, 10.104], heading: 1.645}
    target: {center: [9.45, 44.244], radius: 2.0}
    obstacles:
      - {center: [2.55, 28.702], radius: 2.0, velocity: [0.0, -0.4]}
      - {center: [2.0, 28.702], radius: 2.0, velocity: [0.0, -0.4]}
      - {center: [16.55, 28.702], radius: 2.0, velocity: [0.0, -0.4]}
      - {center: [19.409, 28.702], radius: 2.0, velocity: [0.0, -0.4]}
      - {center: [22.268, 28.702], radius: 2.0, velocity: [0.0, -0.4]}
      - {center: [25.127, 28.702], radius: 2.0, velocity: [0.0, -0.4]}
      - {center: [27.986, 28.702], radius: 2.0, velocity: [0.0, -0.4]}
      - {center: [30.846, 28.702], radius: 2.0, velocity: [0.0, -0.4]}
      - {center: [33.705, 28.702], radius: 2.0, velocity: [0.0, -0.4]}
      - {center: [36.564, 28.702], radius: 2.0, velocity: [0.0, -0.4]}
      - {center: [39.423, 28.702], radius: 2.0, velocity: [0.0, -0.4]}
      - {center: [42.282, 28.702], radius: 2.0, velocity: [0.0, -0.4]}
      - {center: [45.141, 28.702], radius: 2.0, velocity: [0.0, -0.4]}
      - {center: [48.0, 28.702], radius: 2.0, velocity: [0.0, -0.4]}
    oracle: {waypoints: [[9.45, 10.104], [9.45, 44.244]], planned_length: 34.14, driven_length: 32.4968, optimal_time: 10.8323, step_limit: 65, oracle_steps: 33, min_clearance: 4.8485, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 4.9002, average_visibility: 6.9503, dispersion: 1.029, characteristic_dimension: 10.0014, tortuosity: 1.0, trap_depth: 0.0, score: 0.1468}
  - name: convoy-easy-025
    dim: 2
    family: convoy
    tier: easy
    step_limit: 57
    start: {position: [38.528, 42.776], heading: 3.118}
    target: {center: [8.193, 42.776], radius: 2.0}
    obstacles:
      - {center: [19.833, 35.776], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [19.833, 32.962], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [19.833, 30.147], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [19.833, 27.332], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [19.833, 24.518], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [19.833, 21.703], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [19.833, 18.888], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [19.833, 16.073], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [19.833, 13.259], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [19.833, 10.444], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [19.833, 7.629], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [19.833, 4.815], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [19.833, 2.0], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [19.833, 48.0], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [19.833, 48.0], radius: 2.0, velocity: [0.4, 0.0]}
    oracle: {waypoints: [[38.528, 42.776], [8.193, 42.776]], planned_length: 30.335, driven_length: 28.4956, optimal_time: 9.4985, step_limit: 57, oracle_steps: 29, min_clearance: 3.2092, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.2246, average_visibility: 6.8828, dispersion: 1.2358, characteristic_dimension: 8.2271, tortuosity: 1.0, trap_depth: 0.0, score: 0.2304}
  - name: convoy-easy-026
    dim: 2
    family: convoy
    tier: easy
    step_limit: 59
    start: {position: [8.439, 42.148], heading: -1.712}
    target: {center: [8.439, 10.875], radius: 2.0}
    obstacles:
      - {center: [15.439, 24.066], radius: 2.0, velocity: [-0.0, 0.4]}
      - {center: [18.399, 24.066], radius: 2.0, velocity: [-0.0, 0.4]}
      - {center: [21.359, 24.066], radius: 2.0, velocity: [-0.0, 0.4]}
      - {center: [24.319, 24.066], radius: 2.0, velocity: [-0.0, 0.4]}
      - {center: [27.279, 24.066], radius: 2.0, velocity: [-0.0, 0.4]}
      - {center: [30.24, 24.066], radius: 2.0, velocity: [-0.0, 0.4]}
      - {center: [33.2, 24.066], radius: 2.0, velocity: [-0.0, 0.4]}
      - {center: [36.16, 24.066], radius: 2.0, velocity: [-0.0, 0.4]}
      - {center: [39.12, 24.066], radius: 2.0, velocity: [-0.0, 0.4]}
      - {center: [42.08, 24.066], radius: 2.0, velocity: [-0.0, 0.4]}
      - {center: [45.04, 24.066], radius: 2.0, velocity: [-0.0, 0.4]}
      - {center: [48.0, 24.066], radius: 2.0, velocity: [-0.0, 0.4]}
      - {center: [2.0, 24.066], radius: 2.0, velocity: [-0.0, 0.4]}
      - {center: [2.0, 24.066], radius: 2.0, velocity: [-0.0, 0.4]}
    oracle: {waypoints: [[8.439, 42.148], [8.439, 10.875]], planned_length: 31.273, driven_length: 29.4832, optimal_time: 9.8277, step_limit: 59, oracle_steps: 30, min_clearance: 4.3514, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 4.4418, average_visibility: 6.9327, dispersion: 1.1654, characteristic_dimension: 9.4571, tortuosity: 1.0, trap_depth: 0.0, score: 0.1722}
  - name: convoy-easy-027
    dim: 2
    family: convoy
    tier: easy
    step_limit: 61
    start: {position: [24.818, 6.865], heading: 1.742}
    target: {center: [24.818, 38.936], radius: 2.0}
    obstacles:
      - {center: [16.832, 26.747], radius: 2.0, velocity: [0.0, -0.4]}
      - {center: [13.866, 26.747], radius: 2.0, velocity: [0.0, -0.4]}
      - {center: [10.899, 26.747], radius: 2.0, velocity: [0.0, -0.4]}
      - {center: [7.933, 26.747], radius: 2.0, velocity: [0.0, -0.4]}
      - {center: [4.966, 26.747], radius: 2.0, velocity: [0.0, -0.4]}
      - {center: [2.0, 26.747], radius: 2.0, velocity: [0.0, -0.4]}
      - {center: [30.832, 26.747], radius: 2.0, velocity: [0.0, -0.4]}
      - {center: [33.694, 26.747], radius: 2.0, velocity: [0.0, -0.4]}
      - {center: [36.555, 26.747], radius: 2.0, velocity: [0.0, -0.4]}
      - {center: [39.416, 26.747], radius: 2.0, velocity: [0.0, -0.4]}
      - {center: [42.277, 26.747], radius: 2.0, velocity: [0.0, -0.4]}
      - {center: [45.139, 26.747], radius: 2.0, velocity: [0.0, -0.4]}
      - {center: [48.0, 26.747], radius: 2.0, velocity: [0.0, -0.4]}
    oracle: {waypoints: [[24.818, 6.865], [24.818, 38.936]], planned_length: 32.071, driven_length: 30.4685, optimal_time: 10.1562, step_limit: 61, oracle_steps: 31, min_clearance: 4.1524, buffer: 0.25, swept: true}
    metrics: {closest_obstacle: 4.0145, average_visibility: 6.938, dispersion: 1.1231, characteristic_dimension: 10.0027, tortuosity: 1.0, trap_depth: 0.0, score: 0.1759}
  - name: convoy-easy-028
    dim: 2
    family: convoy
    tier: easy
    step_limit: 65
    start: {position: [5.875, 10.63], heading: 1.422}
    target: {center: [5.875, 43.081], radius: 2.0}
    obstacles:
      - {center: [3.116, 26.312], radius: 2.0, velocity: [0.0, -0.4]}
      - {center: [2.0, 26.312], radius: 2.0, velocity: [0.0, -0.4]}
      - {center: [17.116, 26.312], radius: 2.0, velocity: [0.0, -0.4]}
      - {center: [19.924, 26.312], radius: 2.0, velocity: [0.0, -0.4]}
      - {center: [22.731, 26.312], radius: 2.0, velocity: [0.0, -0.4]}
      - {center: [25.539, 26.312], radius: 2.0, velocity: [0.0, -0.4]}
      - {center: [28.347, 26.312], radius: 2.0, velocity: [0.0, -0.4]}
      - {center: [31.154, 26.312], radius: 2.0, velocity: [0.0, -0.4]}
      - {center: [33.962, 26.312], radius: 2.0, velocity: [0.0, -0.4]}
      - {center: [36.77, 26.312], radius: 2.0, velocity: [0.0, -0.4]}
      - {center: [39.577, 26.312], radius: 2.0, velocity: [0.0, -0.4]}
      - {center: [42.385, 26.312], radius: 2.0, velocity: [0.0, -0.4]}
      - {center: [45.192, 26.312], radius: 2.0, velocity: [0.0, -0.4]}
      - {center: [48.0, 26.312], radius: 2.0, velocity: [0.0, -0.4]}
    oracle: {waypoints: [[5.875, 10.63], [8.625, 18.875], [8.375, 28.0], [5.875, 43.081]], planned_length: 33.1068, driven_length: 32.0088, optimal_time: 10.6696, step_limit: 65, oracle_steps: 33, min_clearance: 3.4191, buffer: 1.0, swept: true}
    metrics: {closest_obstacle: 3.3875, average_visibility: 6.9018, dispersion: 1.4627, characteristic_dimension: 10.0094, tortuosity: 1.0202, trap_depth: 0.0, score: 0.206}
  - name: convoy-easy-029
    dim: 2
    family: convoy
    tier: easy
    step_limit: 61
    start: {position: [11.683, 11.124], heading: 1.409}
    target: {center: [11.683, 43.053], radius: 2.0}
    obstacles:
      - {center: [6.536, 29.321], radius: 2.0, velocity: [0.0, -0.4]}
      - {center: [4.268, 29.321], radius: 2.0, velocity: [0.0, -0.4]}
      - {center: [2.0, 29.321], radius: 2.0, velocity: [0.0, -0.4]}
      - {center: [20.536, 29.321], radius: 2.0, velocity: [0.0, -0.4]}
      - {center: [23.283, 29.321], radius: 2.0, velocity: [0.0, -0.4]}
      - {center: [26.029, 29.321], radius: 2.0, velocity: [0.0, -0.4]}
      - {center: [28.776, 29.321], radius: 2.0, velocity: [0.0, -0.4]}
      - {center: [31.522, 29.321], radius: 2.0, velocity: [0.0, -0.4]}
      - {center: [34.268, 29.321], radius: 2.0, velocity: [0.0, -0.4]}
      - {center: [37.015, 29.321], radius: 2.0, velocity: [0.0, -0.4]}
      - {center: [39.761, 29.321], radius: 2.0, velocity: [0.0, -0.4]}
      - {center: [42.507, 29.321], radius: 2.0, velocity: [0.0, -0.4]}
      - {center: [45.254, 29.321], radius: 2.0, velocity: [0.0, -0.4]}
      - {center: [48.0, 29.321], radius: 2.0, velocity: [0.0, -0.4]}
    oracle: {waypoints: [[11.683, 11.124], [11.683, 43.053]], planned_length: 31.929, driven_length: 30.4735, optimal_time: 10.1578, step_limit: 61, oracle_steps: 31, min_clearance: 3.2458, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.1471, average_visibility: 6.9073, dispersion: 0.8217, characteristic_dimension: 10.0005, tortuosity: 1.0, trap_depth: 0.0, score: 0.1967}
  - name: convoy-easy-030
    dim: 2
    family: convoy
    tier: easy
    step_limit: 57
    start: {position: [29.189, 8.853], heading: 1.422}
    target: {center: [29.189, 39.129], radius: 2.0}
    obstacles:
      - {center: [23.066, 23.357], radius: 2.0, velocity: [0.0, -0.4]}
      - {center: [20.433, 23.357], radius: 2.0, velocity: [0.0, -0.4]}
      - {center: [17.8, 23.357], radius: 2.0, velocity: [0.0, -0.4]}
      - {center: [15.166, 23.357], radius: 2.0, velocity: [0.0, -0.4]}
      - {center: [12.533, 23.357], radius: 2.0, velocity: [0.0, -0.4]}
      - {center: [9.9, 23.357], radius: 2.0, velocity: [0.0, -0.4]}
      - {center: [7.267, 23.357], radius: 2.0, velocity: [0.0, -0.4]}
      - {center: [4.633, 23.357], radius: 2.0, velocity: [0.0, -0.4]}
      - {center: [2.0, 23.357], radius: 2.0, velocity: [0.0, -0.4]}
      - {center: [37.066, 23.357], radius: 2.0, velocity: [0.0, -0.4]}
      - {center: [39.8, 23.357], radius: 2.0, velocity: [0.0, -0.4]}
      - {center: [42.533, 23.357], radius: 2.0, velocity: [0.0, -0.4]}
      - {center: [45.267, 23.357], radius: 2.0, velocity: [0.0, -0.4]}
      - {center: [48.0, 23.357], radius: 2.0, velocity: [0.0, -0.4]}
    oracle: {waypoints: [[29.189, 8.853], [29.189, 39.129]], planned_length: 30.276, driven_length: 28.4797, optimal_time: 9.4932, step_limit: 57, oracle_steps: 29, min_clearance: 4.0248, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 4.126, average_visibility: 6.9355, dispersion: 1.1707, characteristic_dimension: 10.0185, tortuosity: 1.0, trap_depth: 0.0, score: 0.1733}
  - name: convoy-easy-031
    dim: 2
    family: convoy
    tier: easy
    step_limit: 63
    start: {position: [21.654, 41.575], heading: -1.225}
    target: {center: [21.654, 8.929], radius: 2.0}
    obstacles:
      - {center: [28.444, 26.265], radius: 2.0, velocity: [-0.0, 0.4]}
      - {center: [31.238, 26.265], radius: 2.0, velocity: [-0.0, 0.4]}
      - {center: [34.032, 26.265], radius: 2.0, velocity: [-0.0, 0.4]}
      - {center: [36.825, 26.265], radius: 2.0, velocity: [-0.0, 0.4]}
      - {center: [39.619, 26.265], radius: 2.0, velocity: [-0.0, 0.4]}
      - {center: [42.413, 26.265], radius: 2.0, velocity: [-0.0, 0.4]}
      - {center: [45.206, 26.265], radius: 2.0, velocity: [-0.0, 0.4]}
      - {center: [48.0, 26.265], radius: 2.0, velocity: [-0.0, 0.4]}
      - {center: [14.444, 26.265], radius: 2.0, velocity: [-0.0, 0.4]}
      - {center: [11.956, 26.265], radius: 2.0, velocity: [-0.0, 0.4]}
      - {center: [9.467, 26.265], radius: 2.0, velocity: [-0.0, 0.4]}
      - {center: [6.978, 26.265], radius: 2.0, velocity: [-0.0, 0.4]}
      - {center: [4.489, 26.265], radius: 2.0, velocity: [-0.0, 0.4]}
      - {center: [2.0, 26.265], radius: 2.0, velocity: [-0.0, 0.4]}
    oracle: {waypoints: [[21.654, 41.575], [21.654, 8.929]], planned_length: 32.646, driven_length: 31.3238, optimal_time: 10.4413, step_limit: 63, oracle_steps: 32, min_clearance: 4.7238, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 4.7929, average_visibility: 6.9504, dispersion: 1.0303, characteristic_dimension: 10.02, tortuosity: 1.0, trap_depth: 0.0, score: 0.1498}
  - name: convoy-easy-032
    dim: 2
    family: convoy
    tier: easy
    step_limit: 67
    start: {position: [41.596, 36.109], heading: 2.625}
    target: {center: [7.584, 36.109], radius: 2.0}
    obstacles:
      - {center: [22.259, 29.004], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [22.259, 26.304], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [22.259, 23.603], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [22.259, 20.903], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [22.259, 18.203], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [22.259, 15.502], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [22.259, 12.802], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [22.259, 10.101], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [22.259, 7.401], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [22.259, 4.7], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [22.259, 2.0], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [22.259, 43.004], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [22.259, 45.502], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [22.259, 48.0], radius: 2.0, velocity: [0.4, 0.0]}
    oracle: {waypoints: [[41.596, 36.109], [7.584, 36.109]], planned_length: 34.012, driven_length: 33.0684, optimal_time: 11.0228, step_limit: 67, oracle_steps: 34, min_clearance: 4.7001, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 4.8952, average_visibility: 6.9532, dispersion: 0.9855, characteristic_dimension: 10.0012, tortuosity: 1.0, trap_depth: 0.0, score: 0.146}
  - name: convoy-easy-033
    dim: 2
    family: convoy
    tier: easy
    step_limit: 61
    start: {position: [43.685, 43.998], heading: 2.832}
    target: {center: [12.05, 43.998], radius: 2.0}
    obstacles:
      - {center: [28.764, 36.998], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [28.764, 34.082], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [28.764, 31.165], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [28.764, 28.249], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [28.764, 25.332], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [28.764, 22.416], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [28.764, 19.499], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [28.764, 16.583], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [28.764, 13.666], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [28.764, 10.75], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [28.764, 7.833], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [28.764, 4.917], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [28.764, 2.0], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [28.764, 48.0], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [28.764, 48.0], radius: 2.0, velocity: [0.4, 0.0]}
    oracle: {waypoints: [[43.685, 43.998], [12.05, 43.998]], planned_length: 31.635, driven_length: 30.3774, optimal_time: 10.1258, step_limit: 61, oracle_steps: 33, min_clearance: 2.0245, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.0022, average_visibility: 6.7071, dispersion: 2.6562, characteristic_dimension: 7.0026, tortuosity: 1.0, trap_depth: 0.0, score: 0.3198}
  - name: convoy-easy-034
    dim: 2
    family: convoy
    tier: easy
    step_limit: 59
    start: {position: [40.107, 12.505], heading: -2.904}
    target: {center: [8.816, 12.505], radius: 2.0}
    obstacles:
      - {center: [21.495, 7.27], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [21.495, 4.635], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [21.495, 2.0], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [21.495, 21.27], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [21.495, 24.24], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [21.495, 27.21], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [21.495, 30.18], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [21.495, 33.15], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [21.495, 36.12], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [21.495, 39.09], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [21.495, 42.06], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [21.495, 45.03], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [21.495, 48.0], radius: 2.0, velocity: [0.4, 0.0]}
    oracle: {waypoints: [[40.107, 12.505], [8.816, 12.505]], planned_length: 31.291, driven_length: 29.424, optimal_time: 9.808, step_limit: 59, oracle_steps: 30, min_clearance: 3.0729, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.235, average_visibility: 6.9123, dispersion: 0.8346, characteristic_dimension: 10.0001, tortuosity: 1.0, trap_depth: 0.0, score: 0.1942}
  - name: convoy-easy-035
    dim: 2
    family: convoy
    tier: easy
    step_limit: 67
    start: {position: [27.111, 43.454], heading: -1.657}
    target: {center: [27.111, 8.645], radius: 2.0}
    obstacles:
      - {center: [35.313, 27.537], radius: 2.0, velocity: [-0.0, 0.4]}
      - {center: [37.85, 27.537], radius: 2.0, velocity: [-0.0, 0.4]}
      - {center: [40.388, 27.537], radius: 2.0, velocity: [-0.0, 0.4]}
      - {center: [42.925, 27.537], radius: 2.0, velocity: [-0.0, 0.4]}
      - {center: [45.463, 27.537], radius: 2.0, velocity: [-0.0, 0.4]}
      - {center: [48.0, 27.537], radius: 2.0, velocity: [-0.0, 0.4]}
      - {center: [21.313, 27.537], radius: 2.0, velocity: [-0.0, 0.4]}
      - {center: [18.554, 27.537], radius: 2.0, velocity: [-0.0, 0.4]}
      - {center: [15.795, 27.537], radius: 2.0, velocity: [-0.0, 0.4]}
      - {center: [13.036, 27.537], radius: 2.0, velocity: [-0.0, 0.4]}
      - {center: [10.277, 27.537], radius: 2.0, velocity: [-0.0, 0.4]}
      - {center: [7.518, 27.537], radius: 2.0, velocity: [-0.0, 0.4]}
      - {center: [4.759, 27.537], radius: 2.0, velocity: [-0.0, 0.4]}
      - {center: [2.0, 27.537], radius: 2.0, velocity: [-0.0, 0.4]}
    oracle: {waypoints: [[27.111, 43.454], [27.111, 8.645]], planned_length: 34.809, driven_length: 33.4971, optimal_time: 11.1657, step_limit: 67, oracle_steps: 34, min_clearance: 3.8203, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.7983, average_visibility: 6.9369, dispersion: 1.0213, characteristic_dimension: 10.0018, tortuosity: 1.0, trap_depth: 0.0, score: 0.1804}
  - name: convoy-easy-036
    dim: 2
    family: convoy
    tier: easy
    step_limit: 65
    start: {position: [9.357, 28.568], heading: 0.183}
    target: {center: [43.63, 28.568], radius: 2.0}
    obstacles:
      - {center: [30.433, 36.733], radius: 2.0, velocity: [-0.4, 0.0]}
      - {center: [30.433, 39.55], radius: 2.0, velocity: [-0.4, 0.0]}
      - {center: [30.433, 42.366], radius: 2.0, velocity: [-0.4, 0.0]}
      - {center: [30.433, 45.183], radius: 2.0, velocity: [-0.4, 0.0]}
      - {center: [30.433, 48.0], radius: 2.0, velocity: [-0.4, 0.0]}
      - {center: [30.433, 22.733], radius: 2.0, velocity: [-0.4, 0.0]}
      - {center: [30.433, 19.771], radius: 2.0, velocity: [-0.4, 0.0]}
      - {center: [30.433, 16.809], radius: 2.0, velocity: [-0.4, 0.0]}
      - {center: [30.433, 13.847], radius: 2.0, velocity: [-0.4, 0.0]}
      - {center: [30.433, 10.886], radius: 2.0, velocity: [-0.4, 0.0]}
      - {center: [30.433, 7.924], radius: 2.0, velocity: [-0.4, 0.0]}
      - {center: [30.433, 4.962], radius: 2.0, velocity: [-0.4, 0.0]}
      - {center: [30.433, 2.0], radius: 2.0, velocity: [-0.4, 0.0]}
    oracle: {waypoints: [[9.357, 28.568], [43.63, 28.568]], planned_length: 34.273, driven_length: 32.4624, optimal_time: 10.8208, step_limit: 65, oracle_steps: 33, min_clearance: 3.9598, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.8357, average_visibility: 6.9373, dispersion: 1.0504, characteristic_dimension: 10.0042, tortuosity: 1.0, trap_depth: 0.0, score: 0.1798}
  - name: convoy-easy-037
    dim: 2
    family: convoy
    tier: easy
    step_limit: 63
    start: {position: [6.323, 7.031], heading: -0.131}
    target: {center: [39.648, 7.031], radius: 2.0}
    obstacles:
      - {center: [21.991, 14.031], radius: 2.0, velocity: [-0.4, 0.0]}
      - {center: [21.991, 16.862], radius: 2.0, velocity: [-0.4, 0.0]}
      - {center: [21.991, 19.693], radius: 2.0, velocity: [-0.4, 0.0]}
      - {center: [21.991, 22.524], radius: 2.0, velocity: [-0.4, 0.0]}
      - {center: [21.991, 25.354], radius: 2.0, velocity: [-0.4, 0.0]}
      - {center: [21.991, 28.185], radius: 2.0, velocity: [-0.4, 0.0]}
      - {center: [21.991, 31.016], radius: 2.0, velocity: [-0.4, 0.0]}
      - {center: [21.991, 33.846], radius: 2.0, velocity: [-0.4, 0.0]}
      - {center: [21.991, 36.677], radius: 2.0, velocity: [-0.4, 0.0]}
      - {center: [21.991, 39.508], radius: 2.0, velocity: [-0.4, 0.0]}
      - {center: [21.991, 42.339], radius: 2.0, velocity: [-0.4, 0.0]}
      - {center: [21.991, 45.169], radius: 2.0, velocity: [-0.4, 0.0]}
      - {center: [21.991, 48.0], radius: 2.0, velocity: [-0.4, 0.0]}
      - {center: [21.991, 2.0], radius: 2.0, velocity: [-0.4, 0.0]}
      - {center: [21.991, 2.0], radius: 2.0, velocity: [-0.4, 0.0]}
    oracle: {waypoints: [[6.323, 7.031], [39.648, 7.031]], planned_length: 33.325, driven_length: 31.4879, optimal_time: 10.496, step_limit: 63, oracle_steps: 32, min_clearance: 3.056, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.0328, average_visibility: 6.8851, dispersion: 1.2, characteristic_dimension: 8.0402, tortuosity: 1.0, trap_depth: 0.0, score: 0.2383}
  - name: convoy-easy-038
    dim: 2
    family: convoy
    tier: easy
    step_limit: 69
    start: {position: [6.77, 27.784], heading: -0.468}
    target: {center: [42.707, 27.784], radius: 2.0}
    obstacles:
      - {center: [23.308, 34.101], radius: 2.0, velocity: [-0.4, 0.0]}
      - {center: [23.308, 36.881], radius: 2.0, velocity: [-0.4, 0.0]}
      - {center: [23.308, 39.661], radius: 2.0, velocity: [-0.4, 0.0]}
      - {center: [23.308, 42.44], radius: 2.0, velocity: [-0.4, 0.0]}
      - {center: [23.308, 45.22], radius: 2.0, velocity: [-0.4, 0.0]}
      - {center: [23.308, 48.0], radius: 2.0, velocity: [-0.4, 0.0]}
      - {center: [23.308, 20.101], radius: 2.0, velocity: [-0.4, 0.0]}
      - {center: [23.308, 17.515], radius: 2.0, velocity: [-0.4, 0.0]}
      - {center: [23.308, 14.929], radius: 2.0, velocity: [-0.4, 0.0]}
      - {center: [23.308, 12.343], radius: 2.0, velocity: [-0.4, 0.0]}
      - {center: [23.308, 9.758], radius: 2.0, velocity: [-0.4, 0.0]}
      - {center: [23.308, 7.172], radius: 2.0, velocity: [-0.4, 0.0]}
      - {center: [23.308, 4.586], radius: 2.0, velocity: [-0.4, 0.0]}
      - {center: [23.308, 2.0], radius: 2.0, velocity: [-0.4, 0.0]}
    oracle: {waypoints: [[6.77, 27.784], [42.707, 27.784]], planned_length: 35.937, driven_length: 34.1646, optimal_time: 11.3882, step_limit: 69, oracle_steps: 35, min_clearance: 4.4934, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 4.3198, average_visibility: 6.9492, dispersion: 0.9793, characteristic_dimension: 10.0177, tortuosity: 1.0, trap_depth: 0.0, score: 0.1632}
  - name: convoy-easy-039
    dim: 2
    family: convoy
    tier: easy
    step_limit: 62
    start: {position: [8.895, 32.793], heading: 0.368}
    target: {center: [41.128, 32.793], radius: 2.0}
    obstacles:
      - {center: [27.239, 36.94], radius: 2.0, velocity: [-0.4, 0.0]}
      - {center: [27.239, 39.705], radius: 2.0, velocity: [-0.4, 0.0]}
      - {center: [27.239, 42.47], radius: 2.0, velocity: [-0.4, 0.0]}
      - {center: [27.239, 45.235], radius: 2.0, velocity: [-0.4, 0.0]}
      - {center: [27.239, 48.0], radius: 2.0, velocity: [-0.4, 0.0]}
      - {center: [27.239, 22.94], radius: 2.0, velocity: [-0.4, 0.0]}
      - {center: [27.239, 19.948], radius: 2.0, velocity: [-0.4, 0.0]}
      - {center: [27.239, 16.957], radius: 2.0, velocity: [-0.4, 0.0]}
      - {center: [27.239, 13.966], radius: 2.0, velocity: [-0.4, 0.0]}
      - {center: [27.239, 10.974], radius: 2.0, velocity: [-0.4, 0.0]}
      - {center: [27.239, 7.983], radius: 2.0, velocity: [-0.4, 0.0]}
      - {center: [27.239, 4.991], radius: 2.0, velocity: [-0.4, 0.0]}
      - {center: [27.239, 2.0], radius: 2.0, velocity: [-0.4, 0.0]}
    oracle: {waypoints: [[8.895, 32.793], [41.128, 32.793]], planned_length: 32.233, driven_length: 30.9014, optimal_time: 10.3005, step_limit: 62, oracle_steps: 32, min_clearance: 1.9331, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.1482, average_visibility: 6.8576, dispersion: 0.8, characteristic_dimension: 9.1494, tortuosity: 1.0, trap_depth: 0.0, score: 0.2406}
  - name: convoy-easy-040
    dim: 2
    family: convoy
    tier: easy
    step_limit: 65
    start: {position: [27.029, 10.677], heading: 1.836}
    target: {center: [27.029, 44.18], radius: 2.0}
    obstacles:
      - {center: [19.656, 30.464], radius: 2.0, velocity: [0.0, -0.4]}
      - {center: [16.713, 30.464], radius: 2.0, velocity: [0.0, -0.4]}
      - {center: [13.771, 30.464], radius: 2.0, velocity: [0.0, -0.4]}
      - {center: [10.828, 30.464], radius: 2.0, velocity: [0.0, -0.4]}
      - {center: [7.885, 30.464], radius: 2.0, velocity: [0.0, -0.4]}
      - {center: [4.943, 30.464], radius: 2.0, velocity: [0.0, -0.4]}
      - {center: [2.0, 30.464], radius: 2.0, velocity: [0.0, -0.4]}
      - {center: [33.656, 30.464], radius: 2.0, velocity: [0.0, -0.4]}
      - {center: [36.525, 30.464], radius: 2.0, velocity: [0.0, -0.4]}
      - {center: [39.394, 30.464], radius: 2.0, velocity: [0.0, -0.4]}
      - {center: [42.262, 30.464], radius: 2.0, velocity: [0.0, -0.4]}
      - {center: [45.131, 30.464], radius: 2.0, velocity: [0.0, -0.4]}
      - {center: [48.0, 30.464], radius: 2.0, velocity: [0.0, -0.4]}
    oracle: {waypoints: [[27.029, 10.677], [27.029, 44.18]], planned_length: 33.503, driven_length: 32.4025, optimal_time: 10.8008, step_limit: 65, oracle_steps: 33, min_clearance: 4.7968, buffer: 0.25, swept: true}
    metrics: {closest_obstacle: 4.627, average_visibility: 6.9476, dispersion: 1.1029, characteristic_dimension: 10.0, tortuosity: 1.0, trap_depth: 0.0, score: 0.1567}
  - name: convoy-easy-041
    dim: 2
    family: convoy
    tier: easy
    step_limit: 59
    start: {position: [10.543, 43.603], heading: -0.224}
    target: {center: [40.578, 43.603], radius: 2.0}
    obstacles:
      - {center: [27.964, 46.775], radius: 2.0, velocity: [-0.4, 0.0]}
      - {center: [27.964, 48.0], radius: 2.0, velocity: [-0.4, 0.0]}
      - {center: [27.964, 32.775], radius: 2.0, velocity: [-0.4, 0.0]}
      - {center: [27.964, 29.977], radius: 2.0, velocity: [-0.4, 0.0]}
      - {center: [27.964, 27.179], radius: 2.0, velocity: [-0.4, 0.0]}
      - {center: [27.964, 24.382], radius: 2.0, velocity: [-0.4, 0.0]}
      - {center: [27.964, 21.584], radius: 2.0, velocity: [-0.4, 0.0]}
      - {center: [27.964, 18.786], radius: 2.0, velocity: [-0.4, 0.0]}
      - {center: [27.964, 15.988], radius: 2.0, velocity: [-0.4, 0.0]}
      - {center: [27.964, 13.191], radius: 2.0, velocity: [-0.4, 0.0]}
      - {center: [27.964, 10.393], radius: 2.0, velocity: [-0.4, 0.0]}
      - {center: [27.964, 7.595], radius: 2.0, velocity: [-0.4, 0.0]}
      - {center: [27.964, 4.798], radius: 2.0, velocity: [-0.4, 0.0]}
      - {center: [27.964, 2.0], radius: 2.0, velocity: [-0.4, 0.0]}
    oracle: {waypoints: [[10.543, 43.603], [21.625, 41.25], [29.125, 41.375], [40.578, 43.603]], planned_length: 30.4978, driven_length: 29.29, optimal_time: 9.7633, step_limit: 59, oracle_steps: 30, min_clearance: 3.8026, buffer: 1.0, swept: true}
    metrics: {closest_obstacle: 3.4686, average_visibility: 6.9124, dispersion: 1.2846, characteristic_dimension: 10.0032, tortuosity: 1.0154, trap_depth: 0.0, score: 0.1989}
  - name: convoy-easy-042
    dim: 2
    family: convoy
    tier: easy
    step_limit: 59
    start: {position: [6.486, 27.983], heading: 0.172}
    target: {center: [37.089, 27.983], radius: 2.0}
    obstacles:
      - {center: [21.336, 33.761], radius: 2.0, velocity: [-0.4, 0.0]}
      - {center: [21.336, 36.609], radius: 2.0, velocity: [-0.4, 0.0]}
      - {center: [21.336, 39.457], radius: 2.0, velocity: [-0.4, 0.0]}
      - {center: [21.336, 42.305], radius: 2.0, velocity: [-0.4, 0.0]}
      - {center: [21.336, 45.152], radius: 2.0, velocity: [-0.4, 0.0]}
      - {center: [21.336, 48.0], radius: 2.0, velocity: [-0.4, 0.0]}
      - {center: [21.336, 19.761], radius: 2.0, velocity: [-0.4, 0.0]}
      - {center: [21.336, 16.801], radius: 2.0, velocity: [-0.4, 0.0]}
      - {center: [21.336, 13.841], radius: 2.0, velocity: [-0.4, 0.0]}
      - {center: [21.336, 10.881], radius: 2.0, velocity: [-0.4, 0.0]}
      - {center: [21.336, 7.92], radius: 2.0, velocity: [-0.4, 0.0]}
      - {center: [21.336, 4.96], radius: 2.0, velocity: [-0.4, 0.0]}
      - {center: [21.336, 2.0], radius: 2.0, velocity: [-0.4, 0.0]}
    oracle: {waypoints: [[6.486, 27.983], [37.089, 27.983]], planned_length: 30.603, driven_length: 29.4677, optimal_time: 9.8226, step_limit: 59, oracle_steps: 30, min_clearance: 3.8373, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.7783, average_visibility: 6.929, dispersion: 1.1613, characteristic_dimension: 10.0017, tortuosity: 1.0, trap_depth: 0.0, score: 0.1841}
  - name: convoy-easy-043
    dim: 2
    family: convoy
    tier: easy
    step_limit: 57
    start: {position: [39.294, 18.519], heading: -2.974}
    target: {center: [9.126, 18.519], radius: 2.0}
    obstacles:
      - {center: [25.819, 10.865], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [25.819, 7.91], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [25.819, 4.955], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [25.819, 2.0], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [25.819, 24.865], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [25.819, 27.757], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [25.819, 30.649], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [25.819, 33.541], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [25.819, 36.433], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [25.819, 39.325], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [25.819, 42.216], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [25.819, 45.108], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [25.819, 48.0], radius: 2.0, velocity: [0.4, 0.0]}
    oracle: {waypoints: [[39.294, 18.519], [9.126, 18.519]], planned_length: 30.168, driven_length: 28.4702, optimal_time: 9.4901, step_limit: 57, oracle_steps: 29, min_clearance: 4.1977, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 4.3469, average_visibility: 6.9408, dispersion: 1.1803, characteristic_dimension: 10.0055, tortuosity: 1.0, trap_depth: 0.0, score: 0.1669}
  - name: convoy-easy-044
    dim: 2
    family: convoy
    tier: easy
    step_limit: 63
    start: {position: [34.862, 10.252], heading: 1.803}
    target: {center: [34.862, 42.952], radius: 2.0}
    obstacles:
      - {center: [28.58, 29.645], radius: 2.0, velocity: [0.0, -0.4]}
      - {center: [25.627, 29.645], radius: 2.0, velocity: [0.0, -0.4]}
      - {center: [22.673, 29.645], radius: 2.0, velocity: [0.0, -0.4]}
      - {center: [19.72, 29.645], radius: 2.0, velocity: [0.0, -0.4]}
      - {center: [16.767, 29.645], radius: 2.0, velocity: [0.0, -0.4]}
      - {center: [13.813, 29.645], radius: 2.0, velocity: [0.0, -0.4]}
      - {center: [10.86, 29.645], radius: 2.0, velocity: [0.0, -0.4]}
      - {center: [7.907, 29.645], radius: 2.0, velocity: [0.0, -0.4]}
      - {center: [4.953, 29.645], radius: 2.0, velocity: [0.0, -0.4]}
      - {center: [2.0, 29.645], radius: 2.0, velocity: [0.0, -0.4]}
      - {center: [42.58, 29.645], radius: 2.0, velocity: [0.0, -0.4]}
      - {center: [45.29, 29.645], radius: 2.0, velocity: [0.0, -0.4]}
      - {center: [48.0, 29.645], radius: 2.0, velocity: [0.0, -0.4]}
    oracle: {waypoints: [[34.862, 10.252], [34.862, 42.952]], planned_length: 32.7, driven_length: 31.4291, optimal_time: 10.4764, step_limit: 63, oracle_steps: 32, min_clearance: 4.1183, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 4.282, average_visibility: 6.9431, dispersion: 1.0606, characteristic_dimension: 10.0002, tortuosity: 1.0, trap_depth: 0.0, score: 0.1664}
  - name: convoy-easy-045
    dim: 2
    family: convoy
    tier: easy
    step_limit: 65
    start: {position: [31.584, 8.185], heading: 1.834}
    target: {center: [31.584, 42.168], radius: 2.0}
    obstacles:
      - {center: [24.768, 27.197], radius: 2.0, velocity: [0.0, -0.4]}
      - {center: [21.922, 27.197], radius: 2.0, velocity: [0.0, -0.4]}
      - {center: [19.076, 27.197], radius: 2.0, velocity: [0.0, -0.4]}
      - {center: [16.23, 27.197], radius: 2.0, velocity: [0.0, -0.4]}
      - {center: [13.384, 27.197], radius: 2.0, velocity: [0.0, -0.4]}
      - {center: [10.538, 27.197], radius: 2.0, velocity: [0.0, -0.4]}
      - {center: [7.692, 27.197], radius: 2.0, velocity: [0.0, -0.4]}
      - {center: [4.846, 27.197], radius: 2.0, velocity: [0.0, -0.4]}
      - {center: [2.0, 27.197], radius: 2.0, velocity: [0.0, -0.4]}
      - {center: [38.768, 27.197], radius: 2.0, velocity: [0.0, -0.4]}
      - {center: [41.076, 27.197], radius: 2.0, velocity: [0.0, -0.4]}
      - {center: [43.384, 27.197], radius: 2.0, velocity: [0.0, -0.4]}
      - {center: [45.692, 27.197], radius: 2.0, velocity: [0.0, -0.4]}
      - {center: [48.0, 27.197], radius: 2.0, velocity: [0.0, -0.4]}
    oracle: {waypoints: [[31.584, 8.185], [31.584, 42.168]], planned_length: 33.983, driven_length: 32.4041, optimal_time: 10.8014, step_limit: 65, oracle_steps: 33, min_clearance: 4.6424, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 4.8164, average_visibility: 6.9531, dispersion: 1.0073, characteristic_dimension: 10.0024, tortuosity: 1.0, trap_depth: 0.0, score: 0.1488}
  - name: convoy-easy-046
    dim: 2
    family: convoy
    tier: easy
    step_limit: 61
    start: {position: [37.486, 41.687], heading: -2.052}
    target: {center: [37.486, 10.735], radius: 2.0}
    obstacles:
      - {center: [44.609, 23.521], radius: 2.0, velocity: [-0.0, 0.4]}
      - {center: [46.305, 23.521], radius: 2.0, velocity: [-0.0, 0.4]}
      - {center: [48.0, 23.521], radius: 2.0, velocity: [-0.0, 0.4]}
      - {center: [30.609, 23.521], radius: 2.0, velocity: [-0.0, 0.4]}
      - {center: [27.748, 23.521], radius: 2.0, velocity: [-0.0, 0.4]}
      - {center: [24.887, 23.521], radius: 2.0, velocity: [-0.0, 0.4]}
      - {center: [22.027, 23.521], radius: 2.0, velocity: [-0.0, 0.4]}
      - {center: [19.166, 23.521], radius: 2.0, velocity: [-0.0, 0.4]}
      - {center: [16.305, 23.521], radius: 2.0, velocity: [-0.0, 0.4]}
      - {center: [13.444, 23.521], radius: 2.0, velocity: [-0.0, 0.4]}
      - {center: [10.583, 23.521], radius: 2.0, velocity: [-0.0, 0.4]}
      - {center: [7.722, 23.521], radius: 2.0, velocity: [-0.0, 0.4]}
      - {center: [4.861, 23.521], radius: 2.0, velocity: [-0.0, 0.4]}
      - {center: [2.0, 23.521], radius: 2.0, velocity: [-0.0, 0.4]}
    oracle: {waypoints: [[37.486, 41.687], [37.486, 10.735]], planned_length: 30.952, driven_length: 30.1407, optimal_time: 10.0469, step_limit: 61, oracle_steps: 31, min_clearance: 4.6546, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 4.877, average_visibility: 6.9482, dispersion: 1.072, characteristic_dimension: 10.0001, tortuosity: 1.0, trap_depth: 0.0, score: 0.1485}
  - name: convoy-easy-047
    dim: 2
    family: convoy
    tier: easy
    step_limit: 59
    start: {position: [13.803, 23.749], heading: 0.31}
    target: {center: [44.046, 23.749], radius: 2.0}
    obstacles:
      - {center: [28.438, 30.568], radius: 2.0, velocity: [-0.4, 0.0]}
      - {center: [28.438, 33.473], radius: 2.0, velocity: [-0.4, 0.0]}
      - {center: [28.438, 36.378], radius: 2.0, velocity: [-0.4, 0.0]}
      - {center: [28.438, 39.284], radius: 2.0, velocity: [-0.4, 0.0]}
      - {center: [28.438, 42.189], radius: 2.0, velocity: [-0.4, 0.0]}
      - {center: [28.438, 45.095], radius: 2.0, velocity: [-0.4, 0.0]}
      - {center: [28.438, 48.0], radius: 2.0, velocity: [-0.4, 0.0]}
      - {center: [28.438, 16.568], radius: 2.0, velocity: [-0.4, 0.0]}
      - {center: [28.438, 13.654], radius: 2.0, velocity: [-0.4, 0.0]}
      - {center: [28.438, 10.741], radius: 2.0, velocity: [-0.4, 0.0]}
      - {center: [28.438, 7.827], radius: 2.0, velocity: [-0.4, 0.0]}
      - {center: [28.438, 4.914], radius: 2.0, velocity: [-0.4, 0.0]}
      - {center: [28.438, 2.0], radius: 2.0, velocity: [-0.4, 0.0]}
    oracle: {waypoints: [[13.803, 23.749], [44.046, 23.749]], planned_length: 30.243, driven_length: 29.3597, optimal_time: 9.7866, step_limit: 59, oracle_steps: 30, min_clearance: 4.8296, buffer: 0.25, swept: true}
    metrics: {closest_obstacle: 4.8191, average_visibility: 6.9444, dispersion: 1.1803, characteristic_dimension: 10.0007, tortuosity: 1.0, trap_depth: 0.0, score: 0.1526}
  - name: convoy-easy-048
    dim: 2
    family: convoy
    tier: easy
    step_limit: 61
    start: {position: [11.129, 39.167], heading: -1.441}
    target: {center: [11.129, 7.422], radius: 2.0}
    obstacles:
      - {center: [17.815, 22.636], radius: 2.0, velocity: [-0.0, 0.4]}
      - {center: [20.559, 22.636], radius: 2.0, velocity: [-0.0, 0.4]}
      - {center: [23.303, 22.636], radius: 2.0, velocity: [-0.0, 0.4]}
      - {center: [26.047, 22.636], radius: 2.0, velocity: [-0.0, 0.4]}
      - {center: [28.791, 22.636], radius: 2.0, velocity: [-0.0, 0.4]}
      - {center: [31.536, 22.636], radius: 2.0, velocity: [-0.0, 0.4]}
      - {center: [34.28, 22.636], radius: 2.0, velocity: [-0.0, 0.4]}
      - {center: [37.024, 22.636], radius: 2.0, velocity: [-0.0, 0.4]}
      - {center: [39.768, 22.636], radius: 2.0, velocity: [-0.0, 0.4]}
      - {center: [42.512, 22.636], radius: 2.0, velocity: [-0.0, 0.4]}
      - {center: [45.256, 22.636], radius: 2.0, velocity: [-0.0, 0.4]}
      - {center: [48.0, 22.636], radius: 2.0, velocity: [-0.0, 0.4]}
      - {center: [3.815, 22.636], radius: 2.0, velocity: [-0.0, 0.4]}
      - {center: [2.0, 22.636], radius: 2.0, velocity: [-0.0, 0.4]}
    oracle: {waypoints: [[11.129, 39.167], [11.129, 7.422]], planned_length: 31.745, driven_length: 30.4881, optimal_time: 10.1627, step_limit: 61, oracle_steps: 31, min_clearance: 4.6677, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 4.686, average_visibility: 6.9479, dispersion: 1.0781, characteristic_dimension: 10.0001, tortuosity: 1.0, trap_depth: 0.0, score: 0.1544}
  - name: convoy-easy-049
    dim: 2
    family: convoy
    tier: easy
    step_limit: 61
    start: {position: [9.896, 7.077], heading: 1.64}
    target: {center: [9.896, 39.301], radius: 2.0}
    obstacles:
      - {center: [2.784, 22.615], radius: 2.0, velocity: [0.0, -0.4]}
      - {center: [2.0, 22.615], radius: 2.0, velocity: [0.0, -0.4]}
      - {center: [16.784, 22.615], radius: 2.0, velocity: [0.0, -0.4]}
      - {center: [19.621, 22.615], radius: 2.0, velocity: [0.0, -0.4]}
      - {center: [22.459, 22.615], radius: 2.0, velocity: [0.0, -0.4]}
      - {center: [25.297, 22.615], radius: 2.0, velocity: [0.0, -0.4]}
      - {center: [28.135, 22.615], radius: 2.0, velocity: [0.0, -0.4]}
      - {center: [30.973, 22.615], radius: 2.0, velocity: [0.0, -0.4]}
      - {center: [33.811, 22.615], radius: 2.0, velocity: [0.0, -0.4]}
      - {center: [36.649, 22.615], radius: 2.0, velocity: [0.0, -0.4]}
      - {center: [39.486, 22.615], radius: 2.0, velocity: [0.0, -0.4]}
      - {center: [42.324, 22.615], radius: 2.0, velocity: [0.0, -0.4]}
      - {center: [45.162, 22.615], radius: 2.0, velocity: [0.0, -0.4]}
      - {center: [48.0, 22.615], radius: 2.0, velocity: [0.0, -0.4]}
    oracle: {waypoints: [[9.896, 7.077], [9.896, 39.301]], planned_length: 32.224, driven_length: 30.4965, optimal_time: 10.1655, step_limit: 61, oracle_steps: 31, min_clearance: 4.8487, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 4.8909, average_visibility: 6.9505, dispersion: 1.0308, characteristic_dimension: 10.0197, tortuosity: 1.0, trap_depth: 0.0, score: 0.1469}
