layouts:
  - name: convoy-medium-000
    dim: 2
    family: convoy
    tier: medium
    step_limit: 61
    start: {position: [9.937, 40.602], heading: -1.882}
    target: {center: [9.937, 8.827], radius: 2.0}
    obstacles:
      - {center: [14.645, 25.681], radius: 2.0, velocity: [-0.0, 0.7]}
      - {center: [17.424, 25.681], radius: 2.0, velocity: [-0.0, 0.7]}
      - {center: [20.204, 25.681], radius: 2.0, velocity: [-0.0, 0.7]}
      - {center: [22.984, 25.681], radius: 2.0, velocity: [-0.0, 0.7]}
      - {center: [25.763, 25.681], radius: 2.0, velocity: [-0.0, 0.7]}
      - {center: [28.543, 25.681], radius: 2.0, velocity: [-0.0, 0.7]}
      - {center: [31.322, 25.681], radius: 2.0, velocity: [-0.0, 0.7]}
      - {center: [34.102, 25.681], radius: 2.0, velocity: [-0.0, 0.7]}
      - {center: [36.882, 25.681], radius: 2.0, velocity: [-0.0, 0.7]}
      - {center: [39.661, 25.681], radius: 2.0, velocity: [-0.0, 0.7]}
      - {center: [42.441, 25.681], radius: 2.0, velocity: [-0.0, 0.7]}
      - {center: [45.22, 25.681], radius: 2.0, velocity: [-0.0, 0.7]}
      - {center: [48.0, 25.681], radius: 2.0, velocity: [-0.0, 0.7]}
      - {center: [2.645, 25.681], radius: 2.0, velocity: [-0.0, 0.7]}
      - {center: [2.0, 25.681], radius: 2.0, velocity: [-0.0, 0.7]}
    oracle: {waypoints: [[9.937, 40.602], [9.937, 8.827]], planned_length: 31.775, driven_length: 30.3594, optimal_time: 10.1198, step_limit: 61, oracle_steps: 31, min_clearance: 2.5389, buffer: 1.0}
    metrics: {closest_obstacle: 2.7123, average_visibility: 6.8859, dispersion: 1.0543, characteristic_dimension: 8.0204, tortuosity: 1.0, score: 0.2943}
  - name: convoy-medium-001
    dim: 2
    family: convoy
    tier: medium
    step_limit: 57
    start: {position: [37.464, 41.283], heading: -2.947}
    target: {center: [7.328, 41.283], radius: 2.0}
    obstacles:
      - {center: [19.146, 35.748], radius: 2.0, velocity: [0.7, 0.0]}
      - {center: [19.146, 32.936], radius: 2.0, velocity: [0.7, 0.0]}
      - {center: [19.146, 30.124], radius: 2.0, velocity: [0.7, 0.0]}
      - {center: [19.146, 27.311], radius: 2.0, velocity: [0.7, 0.0]}
      - {center: [19.146, 24.499], radius: 2.0, velocity: [0.7, 0.0]}
      - {center: [19.146, 21.687], radius: 2.0, velocity: [0.7, 0.0]}
      - {center: [19.146, 18.874], radius: 2.0, velocity: [0.7, 0.0]}
      - {center: [19.146, 16.062], radius: 2.0, velocity: [0.7, 0.0]}
      - {center: [19.146, 13.249], radius: 2.0, velocity: [0.7, 0.0]}
      - {center: [19.146, 10.437], radius: 2.0, velocity: [0.7, 0.0]}
      - {center: [19.146, 7.625], radius: 2.0, velocity: [0.7, 0.0]}
      - {center: [19.146, 4.812], radius: 2.0, velocity: [0.7, 0.0]}
      - {center: [19.146, 2.0], radius: 2.0, velocity: [0.7, 0.0]}
      - {center: [19.146, 47.748], radius: 2.0, velocity: [0.7, 0.0]}
      - {center: [19.146, 48.0], radius: 2.0, velocity: [0.7, 0.0]}
    oracle: {waypoints: [[37.464, 41.283], [7.328, 41.283]], planned_length: 30.136, driven_length: 28.4543, optimal_time: 9.4848, step_limit: 57, oracle_steps: 29, min_clearance: 3.5007, buffer: 1.0}
    metrics: {closest_obstacle: 3.5351, average_visibility: 6.8921, dispersion: 1.2623, characteristic_dimension: 8.0005, tortuosity: 1.0, score: 0.2697}
  - name: convoy-medium-002
    dim: 2
    family: convoy
    tier: medium
    step_limit: 59
    start: {position: [36.78, 40.61], heading: 2.856}
    target: {center: [6.246, 40.61], radius: 2.0}
    obstacles:
      - {center: [20.688, 33.657], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [20.688, 30.779], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [20.688, 27.901], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [20.688, 25.023], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [20.688, 22.145], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [20.688, 19.268], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [20.688, 16.39], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [20.688, 13.512], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [20.688, 10.634], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [20.688, 7.756], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [20.688, 4.878], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [20.688, 2.0], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [20.688, 47.657], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [20.688, 48.0], radius: 2.0, velocity: [0.4, 0.0]}
    oracle: {waypoints: [[36.78, 40.61], [6.246, 40.61]], planned_length: 30.534, driven_length: 29.3831, optimal_time: 9.7944, step_limit: 59, oracle_steps: 30, min_clearance: 4.9618, buffer: 1.0}
    metrics: {closest_obstacle: 4.9539, average_visibility: 6.9471, dispersion: 1.0323, characteristic_dimension: 10.0064, tortuosity: 1.0, score: 0.1743}
  - name: convoy-medium-003
    dim: 2
    family: convoy
    tier: medium
    step_limit: 67
    start: {position: [8.721, 34.825], heading: -0.203}
    target: {center: [43.665, 34.825], radius: 2.0}
    obstacles:
      - {center: [27.143, 41.997], radius: 2.0, velocity: [-0.4, 0.0]}
      - {center: [27.143, 43.998], radius: 2.0, velocity: [-0.4, 0.0]}
      - {center: [27.143, 45.999], radius: 2.0, velocity: [-0.4, 0.0]}
      - {center: [27.143, 48.0], radius: 2.0, velocity: [-0.4, 0.0]}
      - {center: [27.143, 27.997], radius: 2.0, velocity: [-0.4, 0.0]}
      - {center: [27.143, 25.109], radius: 2.0, velocity: [-0.4, 0.0]}
      - {center: [27.143, 22.22], radius: 2.0, velocity: [-0.4, 0.0]}
      - {center: [27.143, 19.331], radius: 2.0, velocity: [-0.4, 0.0]}
      - {center: [27.143, 16.443], radius: 2.0, velocity: [-0.4, 0.0]}
      - {center: [27.143, 13.554], radius: 2.0, velocity: [-0.4, 0.0]}
      - {center: [27.143, 10.666], radius: 2.0, velocity: [-0.4, 0.0]}
      - {center: [27.143, 7.777], radius: 2.0, velocity: [-0.4, 0.0]}
      - {center: [27.143, 4.889], radius: 2.0, velocity: [-0.4, 0.0]}
      - {center: [27.143, 2.0], radius: 2.0, velocity: [-0.4, 0.0]}
    oracle: {waypoints: [[8.721, 34.825], [43.665, 34.825]], planned_length: 34.944, driven_length: 33.4497, optimal_time: 11.1499, step_limit: 67, oracle_steps: 34, min_clearance: 4.6865, buffer: 1.0}
    metrics: {closest_obstacle: 4.828, average_visibility: 6.9531, dispersion: 1.0071, characteristic_dimension: 10.0, tortuosity: 1.0, score: 0.1782}
  - name: convoy-medium-004
    dim: 2
    family: convoy
    tier: medium
    step_limit: 65
    start: {position: [41.821, 17.813], heading: 2.788}
    target: {center: [7.651, 17.813], radius: 2.0}
    obstacles:
      - {center: [24.989, 10.753], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [24.989, 7.835], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [24.989, 4.918], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [24.989, 2.0], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [24.989, 24.753], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [24.989, 27.659], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [24.989, 30.565], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [24.989, 33.47], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [24.989, 36.376], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [24.989, 39.282], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [24.989, 42.188], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [24.989, 45.094], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [24.989, 48.0], radius: 2.0, velocity: [0.4, 0.0]}
    oracle: {waypoints: [[41.821, 17.813], [7.651, 17.813]], planned_length: 34.17, driven_length: 32.3151, optimal_time: 10.7717, step_limit: 65, oracle_steps: 33, min_clearance: 4.7754, buffer: 1.0}
    metrics: {closest_obstacle: 4.9409, average_visibility: 6.9537, dispersion: 0.8986, characteristic_dimension: 10.0065, tortuosity: 1.0, score: 0.1713}
  - name: convoy-medium-005
    dim: 2
    family: convoy
    tier: medium
    step_limit: 61
    start: {position: [44.373, 27.497], heading: 3.136}
    target: {center: [12.638, 27.497], radius: 2.0}
    obstacles:
      - {center: [29.744, 18.067], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [29.744, 15.389], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [29.744, 12.711], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [29.744, 10.033], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [29.744, 7.356], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [29.744, 4.678], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [29.744, 2.0], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [29.744, 32.067], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [29.744, 34.722], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [29.744, 37.378], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [29.744, 40.033], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [29.744, 42.689], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [29.744, 45.344], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [29.744, 48.0], radius: 2.0, velocity: [0.4, 0.0]}
    oracle: {waypoints: [[44.373, 27.497], [12.638, 27.497]], planned_length: 31.735, driven_length: 30.4954, optimal_time: 10.1651, step_limit: 61, oracle_steps: 31, min_clearance: 2.5763, buffer: 1.0}
    metrics: {closest_obstacle: 2.5751, average_visibility: 6.8775, dispersion: 0.8438, characteristic_dimension: 9.5816, tortuosity: 1.0, score: 0.2658}
  - name: convoy-medium-006
    dim: 2
    family: convoy
    tier: medium
    step_limit: 69
    start: {position: [40.307, 6.906], heading: 1.667}
    target: {center: [40.307, 42.722], radius: 2.0}
    obstacles:
      - {center: [30.863, 23.114], radius: 2.0, velocity: [0.0, -0.4]}
      - {center: [27.977, 23.114], radius: 2.0, velocity: [0.0, -0.4]}
      - {center: [25.09, 23.114], radius: 2.0, velocity: [0.0, -0.4]}
      - {center: [22.204, 23.114], radius: 2.0, velocity: [0.0, -0.4]}
      - {center: [19.318, 23.114], radius: 2.0, velocity: [0.0, -0.4]}
      - {center: [16.431, 23.114], radius: 2.0, velocity: [0.0, -0.4]}
      - {center: [13.545, 23.114], radius: 2.0, velocity: [0.0, -0.4]}
      - {center: [10.659, 23.114], radius: 2.0, velocity: [0.0, -0.4]}
      - {center: [7.773, 23.114], radius: 2.0, velocity: [0.0, -0.4]}
      - {center: [4.886, 23.114], radius: 2.0, velocity: [0.0, -0.4]}
      - {center: [2.0, 23.114], radius: 2.0, velocity: [0.0, -0.4]}
      - {center: [44.863, 23.114], radius: 2.0, velocity: [0.0, -0.4]}
      - {center: [46.431, 23.114], radius: 2.0, velocity: [0.0, -0.4]}
      - {center: [48.0, 23.114], radius: 2.0, velocity: [0.0, -0.4]}
    oracle: {waypoints: [[40.307, 6.906], [40.307, 42.722]], planned_length: 35.816, driven_length: 34.4972, optimal_time: 11.4991, step_limit: 69, oracle_steps: 35, min_clearance: 2.5384, buffer: 1.0}
    metrics: {closest_obstacle: 2.5561, average_visibility: 6.8932, dispersion: 0.6759, characteristic_dimension: 9.5561, tortuosity: 1.0, score: 0.2623}
  - name: convoy-medium-007
    dim: 2
    family: convoy
    tier: medium
    step_limit: 67
    start: {position: [8.631, 21.475], heading: -0.476}
    target: {center: [43.539, 21.475], radius: 2.0}
    obstacles:
      - {center: [28.125, 29.631], radius: 2.0, velocity: [-0.4, 0.0]}
      - {center: [28.125, 32.255], radius: 2.0, velocity: [-0.4, 0.0]}
      - {center: [28.125, 34.879], radius: 2.0, velocity: [-0.4, 0.0]}
      - {center: [28.125, 37.503], radius: 2.0, velocity: [-0.4, 0.0]}
      - {center: [28.125, 40.128], radius: 2.0, velocity: [-0.4, 0.0]}
      - {center: [28.125, 42.752], radius: 2.0, velocity: [-0.4, 0.0]}
      - {center: [28.125, 45.376], radius: 2.0, velocity: [-0.4, 0.0]}
      - {center: [28.125, 48.0], radius: 2.0, velocity: [-0.4, 0.0]}
      - {center: [28.125, 15.631], radius: 2.0, velocity: [-0.4, 0.0]}
      - {center: [28.125, 12.905], radius: 2.0, velocity: [-0.4, 0.0]}
      - {center: [28.125, 10.179], radius: 2.0, velocity: [-0.4, 0.0]}
      - {center: [28.125, 7.452], radius: 2.0, velocity: [-0.4, 0.0]}
      - {center: [28.125, 4.726], radius: 2.0, velocity: [-0.4, 0.0]}
      - {center: [28.125, 2.0], radius: 2.0, velocity: [-0.4, 0.0]}
    oracle: {waypoints: [[8.631, 21.475], [43.539, 21.475]], planned_length: 34.908, driven_length: 33.1496, optimal_time: 11.0499, step_limit: 67, oracle_steps: 34, min_clearance: 3.6583, buffer: 1.0}
    metrics: {closest_obstacle: 3.8451, average_visibility: 6.9395, dispersion: 1.0355, characteristic_dimension: 10.0064, tortuosity: 1.0, score: 0.2149}
  - name: convoy-medium-008
    dim: 2
    family: convoy
    tier: medium
    step_limit: 59
    start: {position: [8.076, 38.272], heading: -1.206}
    target: {center: [8.076, 7.244], radius: 2.0}
    obstacles:
      - {center: [14.022, 20.97], radius: 2.0, velocity: [-0.0, 0.7]}
      - {center: [16.854, 20.97], radius: 2.0, velocity: [-0.0, 0.7]}
      - {center: [19.685, 20.97], radius: 2.0, velocity: [-0.0, 0.7]}
      - {center: [22.517, 20.97], radius: 2.0, velocity: [-0.0, 0.7]}
      - {center: [25.348, 20.97], radius: 2.0, velocity: [-0.0, 0.7]}
      - {center: [28.18, 20.97], radius: 2.0, velocity: [-0.0, 0.7]}
      - {center: [31.011, 20.97], radius: 2.0, velocity: [-0.0, 0.7]}
      - {center: [33.842, 20.97], radius: 2.0, velocity: [-0.0, 0.7]}
      - {center: [36.674, 20.97], radius: 2.0, velocity: [-0.0, 0.7]}
      - {center: [39.506, 20.97], radius: 2.0, velocity: [-0.0, 0.7]}
      - {center: [42.337, 20.97], radius: 2.0, velocity: [-0.0, 0.7]}
      - {center: [45.168, 20.97], radius: 2.0, velocity: [-0.0, 0.7]}
      - {center: [48.0, 20.97], radius: 2.0, velocity: [-0.0, 0.7]}
      - {center: [2.022, 20.97], radius: 2.0, velocity: [-0.0, 0.7]}
      - {center: [2.0, 20.97], radius: 2.0, velocity: [-0.0, 0.7]}
    oracle: {waypoints: [[8.076, 38.272], [8.076, 7.244]], planned_length: 31.028, driven_length: 29.3019, optimal_time: 9.7673, step_limit: 59, oracle_steps: 30, min_clearance: 3.8783, buffer: 1.0}
    metrics: {closest_obstacle: 3.9467, average_visibility: 6.896, dispersion: 1.254, characteristic_dimension: 8.0043, tortuosity: 1.0, score: 0.2544}
  - name: convoy-medium-009
    dim: 2
    family: convoy
    tier: medium
    step_limit: 59
    start: {position: [12.27, 9.019], heading: -0.223}
    target: {center: [42.947, 9.019], radius: 2.0}
    obstacles:
      - {center: [27.035, 14.252], radius: 2.0, velocity: [-0.7, 0.0]}
      - {center: [27.035, 17.064], radius: 2.0, velocity: [-0.7, 0.0]}
      - {center: [27.035, 19.876], radius: 2.0, velocity: [-0.7, 0.0]}
      - {center: [27.035, 22.689], radius: 2.0, velocity: [-0.7, 0.0]}
      - {center: [27.035, 25.501], radius: 2.0, velocity: [-0.7, 0.0]}
      - {center: [27.035, 28.314], radius: 2.0, velocity: [-0.7, 0.0]}
      - {center: [27.035, 31.126], radius: 2.0, velocity: [-0.7, 0.0]}
      - {center: [27.035, 33.938], radius: 2.0, velocity: [-0.7, 0.0]}
      - {center: [27.035, 36.751], radius: 2.0, velocity: [-0.7, 0.0]}
      - {center: [27.035, 39.563], radius: 2.0, velocity: [-0.7, 0.0]}
      - {center: [27.035, 42.375], radius: 2.0, velocity: [-0.7, 0.0]}
      - {center: [27.035, 45.188], radius: 2.0, velocity: [-0.7, 0.0]}
      - {center: [27.035, 48.0], radius: 2.0, velocity: [-0.7, 0.0]}
      - {center: [27.035, 2.252], radius: 2.0, velocity: [-0.7, 0.0]}
      - {center: [27.035, 2.0], radius: 2.0, velocity: [-0.7, 0.0]}
    oracle: {waypoints: [[12.27, 9.019], [42.947, 9.019]], planned_length: 30.677, driven_length: 29.435, optimal_time: 9.8117, step_limit: 59, oracle_steps: 30, min_clearance: 3.0524, buffer: 1.0}
    metrics: {closest_obstacle: 3.2365, average_visibility: 6.8937, dispersion: 1.1935, characteristic_dimension: 8.0182, tortuosity: 1.0, score: 0.2785}
  - name: convoy-medium-010
    dim: 2
    family: convoy
    tier: medium
    step_limit: 61
    start: {position: [41.022, 9.426], heading: 1.882}
    target: {center: [41.022, 41.63], radius: 2.0}
    obstacles:
      - {center: [34.752, 25.438], radius: 2.0, velocity: [0.0, -0.55]}
      - {center: [31.775, 25.438], radius: 2.0, velocity: [0.0, -0.55]}
      - {center: [28.797, 25.438], radius: 2.0, velocity: [0.0, -0.55]}
      - {center: [25.82, 25.438], radius: 2.0, velocity: [0.0, -0.55]}
      - {center: [22.842, 25.438], radius: 2.0, velocity: [0.0, -0.55]}
      - {center: [19.865, 25.438], radius: 2.0, velocity: [0.0, -0.55]}
      - {center: [16.887, 25.438], radius: 2.0, velocity: [0.0, -0.55]}
      - {center: [13.91, 25.438], radius: 2.0, velocity: [0.0, -0.55]}
      - {center: [10.932, 25.438], radius: 2.0, velocity: [0.0, -0.55]}
      - {center: [7.955, 25.438], radius: 2.0, velocity: [0.0, -0.55]}
      - {center: [4.977, 25.438], radius: 2.0, velocity: [0.0, -0.55]}
      - {center: [2.0, 25.438], radius: 2.0, velocity: [0.0, -0.55]}
      - {center: [47.752, 25.438], radius: 2.0, velocity: [0.0, -0.55]}
      - {center: [48.0, 25.438], radius: 2.0, velocity: [0.0, -0.55]}
    oracle: {waypoints: [[41.022, 9.426], [41.022, 41.63]], planned_length: 32.204, driven_length: 30.3594, optimal_time: 10.1198, step_limit: 61, oracle_steps: 31, min_clearance: 4.2518, buffer: 1.0}
    metrics: {closest_obstacle: 4.2702, average_visibility: 6.9274, dispersion: 1.1846, characteristic_dimension: 9.001, tortuosity: 1.0, score: 0.2218}
  - name: convoy-medium-011
    dim: 2
    family: convoy
    tier: medium
    step_limit: 59
    start: {position: [30.982, 7.8], heading: 1.911}
    target: {center: [30.982, 38.263], radius: 2.0}
    obstacles:
      - {center: [24.966, 26.719], radius: 2.0, velocity: [0.0, -0.4]}
      - {center: [22.095, 26.719], radius: 2.0, velocity: [0.0, -0.4]}
      - {center: [19.224, 26.719], radius: 2.0, velocity: [0.0, -0.4]}
      - {center: [16.354, 26.719], radius: 2.0, velocity: [0.0, -0.4]}
      - {center: [13.483, 26.719], radius: 2.0, velocity: [0.0, -0.4]}
      - {center: [10.612, 26.719], radius: 2.0, velocity: [0.0, -0.4]}
      - {center: [7.741, 26.719], radius: 2.0, velocity: [0.0, -0.4]}
      - {center: [4.871, 26.719], radius: 2.0, velocity: [0.0, -0.4]}
      - {center: [2.0, 26.719], radius: 2.0, velocity: [0.0, -0.4]}
      - {center: [38.966, 26.719], radius: 2.0, velocity: [0.0, -0.4]}
      - {center: [41.224, 26.719], radius: 2.0, velocity: [0.0, -0.4]}
      - {center: [43.483, 26.719], radius: 2.0, velocity: [0.0, -0.4]}
      - {center: [45.741, 26.719], radius: 2.0, velocity: [0.0, -0.4]}
      - {center: [48.0, 26.719], radius: 2.0, velocity: [0.0, -0.4]}
    oracle: {waypoints: [[30.982, 7.8], [30.982, 38.263]], planned_length: 30.463, driven_length: 29.3287, optimal_time: 9.7762, step_limit: 59, oracle_steps: 30, min_clearance: 3.8233, buffer: 1.0}
    metrics: {closest_obstacle: 4.0197, average_visibility: 6.9339, dispersion: 1.1382, characteristic_dimension: 10.0225, tortuosity: 1.0, score: 0.211}
  - name: convoy-medium-012
    dim: 2
    family: convoy
    tier: medium
    step_limit: 65
    start: {position: [8.236, 43.506], heading: -1.127}
    target: {center: [8.236, 10.012], radius: 2.0}
    obstacles:
      - {center: [14.053, 24.778], radius: 2.0, velocity: [-0.0, 0.7]}
      - {center: [16.882, 24.778], radius: 2.0, velocity: [-0.0, 0.7]}
      - {center: [19.711, 24.778], radius: 2.0, velocity: [-0.0, 0.7]}
      - {center: [22.54, 24.778], radius: 2.0, velocity: [-0.0, 0.7]}
      - {center: [25.368, 24.778], radius: 2.0, velocity: [-0.0, 0.7]}
      - {center: [28.197, 24.778], radius: 2.0, velocity: [-0.0, 0.7]}
      - {center: [31.026, 24.778], radius: 2.0, velocity: [-0.0, 0.7]}
      - {center: [33.855, 24.778], radius: 2.0, velocity: [-0.0, 0.7]}
      - {center: [36.684, 24.778], radius: 2.0, velocity: [-0.0, 0.7]}
      - {center: [39.513, 24.778], radius: 2.0, velocity: [-0.0, 0.7]}
      - {center: [42.342, 24.778], radius: 2.0, velocity: [-0.0, 0.7]}
      - {center: [45.171, 24.778], radius: 2.0, velocity: [-0.0, 0.7]}
      - {center: [48.0, 24.778], radius: 2.0, velocity: [-0.0, 0.7]}
      - {center: [2.053, 24.778], radius: 2.0, velocity: [-0.0, 0.7]}
      - {center: [2.0, 24.778], radius: 2.0, velocity: [-0.0, 0.7]}
    oracle: {waypoints: [[8.236, 43.506], [8.236, 10.012]], planned_length: 33.494, driven_length: 32.2067, optimal_time: 10.7356, step_limit: 65, oracle_steps: 33, min_clearance: 3.6361, buffer: 1.0}
    metrics: {closest_obstacle: 3.8232, average_visibility: 6.9026, dispersion: 1.2296, characteristic_dimension: 8.0365, tortuosity: 1.0, score: 0.2575}
  - name: convoy-medium-013
    dim: 2
    family: convoy
    tier: medium
    step_limit: 65
    start: {position: [5.512, 9.298], heading: 0.039}
    target: {center: [39.07, 9.298], radius: 2.0}
    obstacles:
      - {center: [20.803, 14.517], radius: 2.0, velocity: [-0.7, 0.0]}
      - {center: [20.803, 17.308], radius: 2.0, velocity: [-0.7, 0.0]}
      - {center: [20.803, 20.098], radius: 2.0, velocity: [-0.7, 0.0]}
      - {center: [20.803, 22.888], radius: 2.0, velocity: [-0.7, 0.0]}
      - {center: [20.803, 25.678], radius: 2.0, velocity: [-0.7, 0.0]}
      - {center: [20.803, 28.468], radius: 2.0, velocity: [-0.7, 0.0]}
      - {center: [20.803, 31.259], radius: 2.0, velocity: [-0.7, 0.0]}
      - {center: [20.803, 34.049], radius: 2.0, velocity: [-0.7, 0.0]}
      - {center: [20.803, 36.839], radius: 2.0, velocity: [-0.7, 0.0]}
      - {center: [20.803, 39.629], radius: 2.0, velocity: [-0.7, 0.0]}
      - {center: [20.803, 42.42], radius: 2.0, velocity: [-0.7, 0.0]}
      - {center: [20.803, 45.21], radius: 2.0, velocity: [-0.7, 0.0]}
      - {center: [20.803, 48.0], radius: 2.0, velocity: [-0.7, 0.0]}
      - {center: [20.803, 2.517], radius: 2.0, velocity: [-0.7, 0.0]}
      - {center: [20.803, 2.0], radius: 2.0, velocity: [-0.7, 0.0]}
    oracle: {waypoints: [[5.512, 9.298], [39.07, 9.298]], planned_length: 33.558, driven_length: 32.4959, optimal_time: 10.832, step_limit: 65, oracle_steps: 33, min_clearance: 3.269, buffer: 1.0}
    metrics: {closest_obstacle: 3.2199, average_visibility: 6.897, dispersion: 1.1912, characteristic_dimension: 8.0045, tortuosity: 1.0, score: 0.2792}
  - name: convoy-medium-014
    dim: 2
    family: convoy
    tier: medium
    step_limit: 62
    start: {position: [44.367, 11.565], heading: 1.122}
    target: {center: [44.367, 43.365], radius: 2.0}
    obstacles:
      - {center: [38.367, 30.877], radius: 2.0, velocity: [0.0, -0.7]}
      - {center: [35.57, 30.877], radius: 2.0, velocity: [0.0, -0.7]}
      - {center: [32.772, 30.877], radius: 2.0, velocity: [0.0, -0.7]}
      - {center: [29.975, 30.877], radius: 2.0, velocity: [0.0, -0.7]}
      - {center: [27.177, 30.877], radius: 2.0, velocity: [0.0, -0.7]}
      - {center: [24.38, 30.877], radius: 2.0, velocity: [0.0, -0.7]}
      - {center: [21.582, 30.877], radius: 2.0, velocity: [0.0, -0.7]}
      - {center: [18.785, 30.877], radius: 2.0, velocity: [0.0, -0.7]}
      - {center: [15.987, 30.877], radius: 2.0, velocity: [0.0, -0.7]}
      - {center: [13.19, 30.877], radius: 2.0, velocity: [0.0, -0.7]}
      - {center: [10.392, 30.877], radius: 2.0, velocity: [0.0, -0.7]}
      - {center: [7.595, 30.877], radius: 2.0, velocity: [0.0, -0.7]}
      - {center: [4.797, 30.877], radius: 2.0, velocity: [0.0, -0.7]}
      - {center: [2.0, 30.877], radius: 2.0, velocity: [0.0, -0.7]}
      - {center: [48.0, 30.877], radius: 2.0, velocity: [0.0, -0.7]}
      - {center: [48.0, 30.877], radius: 2.0, velocity: [0.0, -0.7]}
    oracle: {waypoints: [[44.367, 11.565], [44.367, 43.365]], planned_length: 31.8, driven_length: 30.5089, optimal_time: 10.1696, step_limit: 62, oracle_steps: 43, min_clearance: 1.6513, buffer: 1.0}
    metrics: {closest_obstacle: 1.6331, average_visibility: 6.6391, dispersion: 2.6202, characteristic_dimension: 5.6332, tortuosity: 1.0, score: 0.4231}
  - name: convoy-medium-015
    dim: 2
    family: convoy
    tier: medium
    step_limit: 59
    start: {position: [41.684, 27.375], heading: 3.077}
    target: {center: [10.835, 27.375], radius: 2.0}
    obstacles:
      - {center: [24.654, 17.947], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [24.654, 15.289], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [24.654, 12.631], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [24.654, 9.973], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [24.654, 7.316], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [24.654, 4.658], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [24.654, 2.0], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [24.654, 31.947], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [24.654, 34.622], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [24.654, 37.298], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [24.654, 39.973], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [24.654, 42.649], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [24.654, 45.324], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [24.654, 48.0], radius: 2.0, velocity: [0.4, 0.0]}
    oracle: {waypoints: [[41.684, 27.375], [10.835, 27.375]], planned_length: 30.849, driven_length: 29.4964, optimal_time: 9.8321, step_limit: 59, oracle_steps: 30, min_clearance: 2.5649, buffer: 1.0}
    metrics: {closest_obstacle: 2.5745, average_visibility: 6.8801, dispersion: 0.768, characteristic_dimension: 9.5777, tortuosity: 1.0, score: 0.264}
  - name: convoy-medium-016
    dim: 2
    family: convoy
    tier: medium
    step_limit: 67
    start: {position: [41.064, 43.699], heading: -1.381}
    target: {center: [41.064, 8.517], radius: 2.0}
    obstacles:
      - {center: [48.0, 24.555], radius: 2.0, velocity: [-0.0, 0.4]}
      - {center: [48.0, 24.555], radius: 2.0, velocity: [-0.0, 0.4]}
      - {center: [34.064, 24.555], radius: 2.0, velocity: [-0.0, 0.4]}
      - {center: [31.149, 24.555], radius: 2.0, velocity: [-0.0, 0.4]}
      - {center: [28.234, 24.555], radius: 2.0, velocity: [-0.0, 0.4]}
      - {center: [25.319, 24.555], radius: 2.0, velocity: [-0.0, 0.4]}
      - {center: [22.404, 24.555], radius: 2.0, velocity: [-0.0, 0.4]}
      - {center: [19.49, 24.555], radius: 2.0, velocity: [-0.0, 0.4]}
      - {center: [16.575, 24.555], radius: 2.0, velocity: [-0.0, 0.4]}
      - {center: [13.66, 24.555], radius: 2.0, velocity: [-0.0, 0.4]}
      - {center: [10.745, 24.555], radius: 2.0, velocity: [-0.0, 0.4]}
      - {center: [7.83, 24.555], radius: 2.0, velocity: [-0.0, 0.4]}
      - {center: [4.915, 24.555], radius: 2.0, velocity: [-0.0, 0.4]}
      - {center: [2.0, 24.555], radius: 2.0, velocity: [-0.0, 0.4]}
    oracle: {waypoints: [[41.064, 43.699], [41.064, 8.517]], planned_length: 35.182, driven_length: 33.4581, optimal_time: 11.1527, step_limit: 67, oracle_steps: 34, min_clearance: 4.794, buffer: 1.0}
    metrics: {closest_obstacle: 4.9396, average_visibility: 6.9531, dispersion: 0.9718, characteristic_dimension: 9.9613, tortuosity: 1.0, score: 0.174}
  - name: convoy-medium-017
    dim: 2
    family: convoy
    tier: medium
    step_limit: 61
    start: {position: [41.471, 38.696], heading: -2.057}
    target: {center: [41.471, 7.696], radius: 2.0}
    obstacles:
      - {center: [47.095, 21.845], radius: 2.0, velocity: [-0.0, 0.4]}
      - {center: [48.0, 21.845], radius: 2.0, velocity: [-0.0, 0.4]}
      - {center: [33.095, 21.845], radius: 2.0, velocity: [-0.0, 0.4]}
      - {center: [30.268, 21.845], radius: 2.0, velocity: [-0.0, 0.4]}
      - {center: [27.441, 21.845], radius: 2.0, velocity: [-0.0, 0.4]}
      - {center: [24.614, 21.845], radius: 2.0, velocity: [-0.0, 0.4]}
      - {center: [21.788, 21.845], radius: 2.0, velocity: [-0.0, 0.4]}
      - {center: [18.961, 21.845], radius: 2.0, velocity: [-0.0, 0.4]}
      - {center: [16.134, 21.845], radius: 2.0, velocity: [-0.0, 0.4]}
      - {center: [13.307, 21.845], radius: 2.0, velocity: [-0.0, 0.4]}
      - {center: [10.48, 21.845], radius: 2.0, velocity: [-0.0, 0.4]}
      - {center: [7.654, 21.845], radius: 2.0, velocity: [-0.0, 0.4]}
      - {center: [4.827, 21.845], radius: 2.0, velocity: [-0.0, 0.4]}
      - {center: [2.0, 21.845], radius: 2.0, velocity: [-0.0, 0.4]}
    oracle: {waypoints: [[41.471, 38.696], [41.471, 7.696]], planned_length: 31.0, driven_length: 30.131, optimal_time: 10.0437, step_limit: 61, oracle_steps: 31, min_clearance: 3.8242, buffer: 1.0}
    metrics: {closest_obstacle: 3.6249, average_visibility: 6.9273, dispersion: 1.008, characteristic_dimension: 10.0051, tortuosity: 1.0, score: 0.2226}
  - name: convoy-medium-018
    dim: 2
    family: convoy
    tier: medium
    step_limit: 61
    start: {position: [6.933, 14.982], heading: 0.439}
    target: {center: [38.596, 14.982], radius: 2.0}
    obstacles:
      - {center: [21.642, 21.472], radius: 2.0, velocity: [-0.4, 0.0]}
      - {center: [21.642, 24.42], radius: 2.0, velocity: [-0.4, 0.0]}
      - {center: [21.642, 27.367], radius: 2.0, velocity: [-0.4, 0.0]}
      - {center: [21.642, 30.315], radius: 2.0, velocity: [-0.4, 0.0]}
      - {center: [21.642, 33.262], radius: 2.0, velocity: [-0.4, 0.0]}
      - {center: [21.642, 36.21], radius: 2.0, velocity: [-0.4, 0.0]}
      - {center: [21.642, 39.157], radius: 2.0, velocity: [-0.4, 0.0]}
      - {center: [21.642, 42.105], radius: 2.0, velocity: [-0.4, 0.0]}
      - {center: [21.642, 45.052], radius: 2.0, velocity: [-0.4, 0.0]}
      - {center: [21.642, 48.0], radius: 2.0, velocity: [-0.4, 0.0]}
      - {center: [21.642, 7.472], radius: 2.0, velocity: [-0.4, 0.0]}
      - {center: [21.642, 4.736], radius: 2.0, velocity: [-0.4, 0.0]}
      - {center: [21.642, 2.0], radius: 2.0, velocity: [-0.4, 0.0]}
    oracle: {waypoints: [[6.933, 14.982], [38.596, 14.982]], planned_length: 31.663, driven_length: 30.2132, optimal_time: 10.0711, step_limit: 61, oracle_steps: 31, min_clearance: 4.4238, buffer: 1.0}
    metrics: {closest_obstacle: 4.4909, average_visibility: 6.9465, dispersion: 1.1094, characteristic_dimension: 10.0058, tortuosity: 1.0, score: 0.1931}
  - name: convoy-medium-019
    dim: 2
    family: convoy
    tier: medium
    step_limit: 65
    start: {position: [43.677, 14.579], heading: 3.123}
    target: {center: [9.517, 14.579], radius: 2.0}
    obstacles:
      - {center: [26.649, 7.47], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [26.649, 4.735], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [26.649, 2.0], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [26.649, 21.47], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [26.649, 24.418], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [26.649, 27.365], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [26.649, 30.313], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [26.649, 33.261], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [26.649, 36.209], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [26.649, 39.157], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [26.649, 42.104], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [26.649, 45.052], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [26.649, 48.0], radius: 2.0, velocity: [0.4, 0.0]}
    oracle: {waypoints: [[43.677, 14.579], [9.517, 14.579]], planned_length: 34.16, driven_length: 32.4955, optimal_time: 10.8318, step_limit: 65, oracle_steps: 33, min_clearance: 4.8924, buffer: 1.0}
    metrics: {closest_obstacle: 4.8935, average_visibility: 6.953, dispersion: 1.0145, characteristic_dimension: 10.0171, tortuosity: 1.0, score: 0.1757}
  - name: convoy-medium-020
    dim: 2
    family: convoy
    tier: medium
    step_limit: 65
    start: {position: [42.988, 30.858], heading: 2.862}
    target: {center: [9.483, 30.858], radius: 2.0}
    obstacles:
      - {center: [23.835, 24.249], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [23.835, 21.468], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [23.835, 18.687], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [23.835, 15.905], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [23.835, 13.124], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [23.835, 10.343], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [23.835, 7.562], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [23.835, 4.781], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [23.835, 2.0], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [23.835, 38.249], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [23.835, 40.687], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [23.835, 43.124], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [23.835, 45.562], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [23.835, 48.0], radius: 2.0, velocity: [0.4, 0.0]}
    oracle: {waypoints: [[42.988, 30.858], [9.483, 30.858]], planned_length: 33.505, driven_length: 32.3897, optimal_time: 10.7966, step_limit: 65, oracle_steps: 33, min_clearance: 4.7875, buffer: 1.0}
    metrics: {closest_obstacle: 4.6103, average_visibility: 6.9504, dispersion: 1.0294, characteristic_dimension: 10.0086, tortuosity: 1.0, score: 0.1866}
  - name: convoy-medium-021
    dim: 2
    family: convoy
    tier: medium
    step_limit: 65
    start: {position: [39.516, 13.831], heading: 2.661}
    target: {center: [5.624, 13.831], radius: 2.0}
    obstacles:
      - {center: [19.716, 5.646], radius: 2.0, velocity: [0.55, 0.0]}
      - {center: [19.716, 3.823], radius: 2.0, velocity: [0.55, 0.0]}
      - {center: [19.716, 2.0], radius: 2.0, velocity: [0.55, 0.0]}
      - {center: [19.716, 18.646], radius: 2.0, velocity: [0.55, 0.0]}
      - {center: [19.716, 21.582], radius: 2.0, velocity: [0.55, 0.0]}
      - {center: [19.716, 24.517], radius: 2.0, velocity: [0.55, 0.0]}
      - {center: [19.716, 27.452], radius: 2.0, velocity: [0.55, 0.0]}
      - {center: [19.716, 30.388], radius: 2.0, velocity: [0.55, 0.0]}
      - {center: [19.716, 33.323], radius: 2.0, velocity: [0.55, 0.0]}
      - {center: [19.716, 36.259], radius: 2.0, velocity: [0.55, 0.0]}
      - {center: [19.716, 39.194], radius: 2.0, velocity: [0.55, 0.0]}
      - {center: [19.716, 42.129], radius: 2.0, velocity: [0.55, 0.0]}
      - {center: [19.716, 45.065], radius: 2.0, velocity: [0.55, 0.0]}
      - {center: [19.716, 48.0], radius: 2.0, velocity: [0.55, 0.0]}
    oracle: {waypoints: [[39.516, 13.831], [5.624, 13.831]], planned_length: 33.892, driven_length: 32.1414, optimal_time: 10.7138, step_limit: 65, oracle_steps: 33, min_clearance: 2.6029, buffer: 1.0}
    metrics: {closest_obstacle: 2.8153, average_visibility: 6.8992, dispersion: 1.0657, characteristic_dimension: 9.0013, tortuosity: 1.0, score: 0.2726}
  - name: convoy-medium-022
    dim: 2
    family: convoy
    tier: medium
    step_limit: 63
    start: {position: [42.034, 34.748], heading: -3.128}
    target: {center: [8.979, 34.748], radius: 2.0}
    obstacles:
      - {center: [25.438, 27.746], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [25.438, 24.885], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [25.438, 22.024], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [25.438, 19.164], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [25.438, 16.303], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [25.438, 13.442], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [25.438, 10.582], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [25.438, 7.721], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [25.438, 4.861], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [25.438, 2.0], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [25.438, 41.746], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [25.438, 43.83], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [25.438, 45.915], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [25.438, 48.0], radius: 2.0, velocity: [0.4, 0.0]}
    oracle: {waypoints: [[42.034, 34.748], [8.979, 34.748]], planned_length: 33.055, driven_length: 31.4954, optimal_time: 10.4985, step_limit: 63, oracle_steps: 32, min_clearance: 4.9937, buffer: 1.0}
    metrics: {closest_obstacle: 4.9991, average_visibility: 6.9521, dispersion: 0.8955, characteristic_dimension: 10.0074, tortuosity: 1.0, score: 0.1691}
  - name: convoy-medium-023
    dim: 2
    family: convoy
    tier: medium
    step_limit: 69
    start: {position: [42.191, 28.432], heading: -2.761}
    target: {center: [6.874, 28.432], radius: 2.0}
    obstacles:
      - {center: [23.929, 21.71], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [23.929, 18.895], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [23.929, 16.079], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [23.929, 13.263], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [23.929, 10.447], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [23.929, 7.632], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [23.929, 4.816], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [23.929, 2.0], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [23.929, 35.71], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [23.929, 38.168], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [23.929, 40.626], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [23.929, 43.084], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [23.929, 45.542], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [23.929, 48.0], radius: 2.0, velocity: [0.4, 0.0]}
    oracle: {waypoints: [[42.191, 28.432], [6.874, 28.432]], planned_length: 35.317, driven_length: 34.2835, optimal_time: 11.4278, step_limit: 69, oracle_steps: 35, min_clearance: 4.5165, buffer: 1.0}
    metrics: {closest_obstacle: 4.7229, average_visibility: 6.9542, dispersion: 0.993, characteristic_dimension: 10.006, tortuosity: 1.0, score: 0.1816}
  - name: convoy-medium-024
    dim: 2
    family: convoy
    tier: medium
    step_limit: 69
    start: {position: [5.445, 17.774], heading: 0.483}
    target: {center: [40.769, 17.774], radius: 2.0}
    obstacles:
      - {center: [25.93, 23.969], radius: 2.0, velocity: [-0.4, 0.0]}
      - {center: [25.93, 26.639], radius: 2.0, velocity: [-0.4, 0.0]}
      - {center: [25.93, 29.309], radius: 2.0, velocity: [-0.4, 0.0]}
      - {center: [25.93, 31.979], radius: 2.0, velocity: [-0.4, 0.0]}
      - {center: [25.93, 34.649], radius: 2.0, velocity: [-0.4, 0.0]}
      - {center: [25.93, 37.319], radius: 2.0, velocity: [-0.4, 0.0]}
      - {center: [25.93, 39.99], radius: 2.0, velocity: [-0.4, 0.0]}
      - {center: [25.93, 42.66], radius: 2.0, velocity: [-0.4, 0.0]}
      - {center: [25.93, 45.33], radius: 2.0, velocity: [-0.4, 0.0]}
      - {center: [25.93, 48.0], radius: 2.0, velocity: [-0.4, 0.0]}
      - {center: [25.93, 9.969], radius: 2.0, velocity: [-0.4, 0.0]}
      - {center: [25.93, 7.312], radius: 2.0, velocity: [-0.4, 0.0]}
      - {center: [25.93, 4.656], radius: 2.0, velocity: [-0.4, 0.0]}
      - {center: [25.93, 2.0], radius: 2.0, velocity: [-0.4, 0.0]}
    oracle: {waypoints: [[5.445, 17.774], [40.769, 17.774]], planned_length: 35.324, driven_length: 34.1358, optimal_time: 11.3786, step_limit: 69, oracle_steps: 35, min_clearance: 4.0609, buffer: 1.0}
    metrics: {closest_obstacle: 4.1951, average_visibility: 6.942, dispersion: 1.1049, characteristic_dimension: 10.0005, tortuosity: 1.0, score: 0.204}
  - name: convoy-medium-025
    dim: 2
    family: convoy
    tier: medium
    step_limit: 69
    start: {position: [44.771, 40.529], heading: 3.008}
    target: {center: [9.235, 40.529], radius: 2.0}
    obstacles:
      - {center: [23.699, 34.389], radius: 2.0, velocity: [0.55, 0.0]}
      - {center: [23.699, 31.445], radius: 2.0, velocity: [0.55, 0.0]}
      - {center: [23.699, 28.5], radius: 2.0, velocity: [0.55, 0.0]}
      - {center: [23.699, 25.556], radius: 2.0, velocity: [0.55, 0.0]}
      - {center: [23.699, 22.611], radius: 2.0, velocity: [0.55, 0.0]}
      - {center: [23.699, 19.667], radius: 2.0, velocity: [0.55, 0.0]}
      - {center: [23.699, 16.722], radius: 2.0, velocity: [0.55, 0.0]}
      - {center: [23.699, 13.778], radius: 2.0, velocity: [0.55, 0.0]}
      - {center: [23.699, 10.833], radius: 2.0, velocity: [0.55, 0.0]}
      - {center: [23.699, 7.889], radius: 2.0, velocity: [0.55, 0.0]}
      - {center: [23.699, 4.944], radius: 2.0, velocity: [0.55, 0.0]}
      - {center: [23.699, 2.0], radius: 2.0, velocity: [0.55, 0.0]}
      - {center: [23.699, 47.389], radius: 2.0, velocity: [0.55, 0.0]}
      - {center: [23.699, 48.0], radius: 2.0, velocity: [0.55, 0.0]}
    oracle: {waypoints: [[44.771, 40.529], [9.235, 40.529]], planned_length: 35.536, driven_length: 34.4869, optimal_time: 11.4956, step_limit: 69, oracle_steps: 35, min_clearance: 4.2551, buffer: 1.0}
    metrics: {closest_obstacle: 4.14, average_visibility: 6.9269, dispersion: 1.1667, characteristic_dimension: 9.0, tortuosity: 1.0, score: 0.2262}
  - name: convoy-medium-026
    dim: 2
    family: convoy
    tier: medium
    step_limit: 57
    start: {position: [34.891, 38.474], heading: -1.678}
    target: {center: [34.891, 8.184], radius: 2.0}
    obstacles:
      - {center: [43.937, 22.448], radius: 2.0, velocity: [-0.0, 0.55]}
      - {center: [45.969, 22.448], radius: 2.0, velocity: [-0.0, 0.55]}
      - {center: [48.0, 22.448], radius: 2.0, velocity: [-0.0, 0.55]}
      - {center: [30.937, 22.448], radius: 2.0, velocity: [-0.0, 0.55]}
      - {center: [28.043, 22.448], radius: 2.0, velocity: [-0.0, 0.55]}
      - {center: [25.15, 22.448], radius: 2.0, velocity: [-0.0, 0.55]}
      - {center: [22.256, 22.448], radius: 2.0, velocity: [-0.0, 0.55]}
      - {center: [19.362, 22.448], radius: 2.0, velocity: [-0.0, 0.55]}
      - {center: [16.469, 22.448], radius: 2.0, velocity: [-0.0, 0.55]}
      - {center: [13.575, 22.448], radius: 2.0, velocity: [-0.0, 0.55]}
      - {center: [10.681, 22.448], radius: 2.0, velocity: [-0.0, 0.55]}
      - {center: [7.787, 22.448], radius: 2.0, velocity: [-0.0, 0.55]}
      - {center: [4.894, 22.448], radius: 2.0, velocity: [-0.0, 0.55]}
      - {center: [2.0, 22.448], radius: 2.0, velocity: [-0.0, 0.55]}
    oracle: {waypoints: [[34.891, 38.474], [34.891, 8.184]], planned_length: 30.29, driven_length: 28.3732, optimal_time: 9.4577, step_limit: 57, oracle_steps: 40, min_clearance: 1.9585, buffer: 1.0}
    metrics: {closest_obstacle: 1.9543, average_visibility: 6.8642, dispersion: 0.6829, characteristic_dimension: 8.9545, tortuosity: 1.0, score: 0.2962}
  - name: convoy-medium-027
    dim: 2
    family: convoy
    tier: medium
    step_limit: 67
    start: {position: [19.604, 6.042], heading: 1.19}
    target: {center: [19.604, 40.667], radius: 2.0}
    obstacles:
      - {center: [13.236, 25.656], radius: 2.0, velocity: [0.0, -0.4]}
      - {center: [10.427, 25.656], radius: 2.0, velocity: [0.0, -0.4]}
      - {center: [7.618, 25.656], radius: 2.0, velocity: [0.0, -0.4]}
      - {center: [4.809, 25.656], radius: 2.0, velocity: [0.0, -0.4]}
      - {center: [2.0, 25.656], radius: 2.0, velocity: [0.0, -0.4]}
      - {center: [27.236, 25.656], radius: 2.0, velocity: [0.0, -0.4]}
      - {center: [30.202, 25.656], radius: 2.0, velocity: [0.0, -0.4]}
      - {center: [33.168, 25.656], radius: 2.0, velocity: [0.0, -0.4]}
      - {center: [36.135, 25.656], radius: 2.0, velocity: [0.0, -0.4]}
      - {center: [39.101, 25.656], radius: 2.0, velocity: [0.0, -0.4]}
      - {center: [42.067, 25.656], radius: 2.0, velocity: [0.0, -0.4]}
      - {center: [45.034, 25.656], radius: 2.0, velocity: [0.0, -0.4]}
      - {center: [48.0, 25.656], radius: 2.0, velocity: [0.0, -0.4]}
    oracle: {waypoints: [[19.604, 6.042], [19.604, 40.667]], planned_length: 34.625, driven_length: 33.2836, optimal_time: 11.0945, step_limit: 67, oracle_steps: 34, min_clearance: 4.5435, buffer: 1.0}
    metrics: {closest_obstacle: 4.368, average_visibility: 6.9468, dispersion: 1.0857, characteristic_dimension: 10.0003, tortuosity: 1.0, score: 0.1971}
  - name: convoy-medium-028
    dim: 2
    family: convoy
    tier: medium
    step_limit: 67
    start: {position: [17.78, 39.671], heading: -1.996}
    target: {center: [17.78, 5.019], radius: 2.0}
    obstacles:
      - {center: [23.61, 21.23], radius: 2.0, velocity: [-0.0, 0.4]}
      - {center: [26.32, 21.23], radius: 2.0, velocity: [-0.0, 0.4]}
      - {center: [29.03, 21.23], radius: 2.0, velocity: [-0.0, 0.4]}
      - {center: [31.74, 21.23], radius: 2.0, velocity: [-0.0, 0.4]}
      - {center: [34.45, 21.23], radius: 2.0, velocity: [-0.0, 0.4]}
      - {center: [37.16, 21.23], radius: 2.0, velocity: [-0.0, 0.4]}
      - {center: [39.87, 21.23], radius: 2.0, velocity: [-0.0, 0.4]}
      - {center: [42.58, 21.23], radius: 2.0, velocity: [-0.0, 0.4]}
      - {center: [45.29, 21.23], radius: 2.0, velocity: [-0.0, 0.4]}
      - {center: [48.0, 21.23], radius: 2.0, velocity: [-0.0, 0.4]}
      - {center: [9.61, 21.23], radius: 2.0, velocity: [-0.0, 0.4]}
      - {center: [7.073, 21.23], radius: 2.0, velocity: [-0.0, 0.4]}
      - {center: [4.537, 21.23], radius: 2.0, velocity: [-0.0, 0.4]}
      - {center: [2.0, 21.23], radius: 2.0, velocity: [-0.0, 0.4]}
    oracle: {waypoints: [[17.78, 39.671], [17.78, 5.019]], planned_length: 34.652, driven_length: 33.2298, optimal_time: 11.0766, step_limit: 67, oracle_steps: 34, min_clearance: 4.0358, buffer: 1.0}
    metrics: {closest_obstacle: 3.8301, average_visibility: 6.9298, dispersion: 1.1143, characteristic_dimension: 10.0006, tortuosity: 1.0, score: 0.2178}
  - name: convoy-medium-029
    dim: 2
    family: convoy
    tier: medium
    step_limit: 61
    start: {position: [6.026, 10.016], heading: 0.305}
    target: {center: [38.07, 10.016], radius: 2.0}
    obstacles:
      - {center: [21.594, 17.002], radius: 2.0, velocity: [-0.4, 0.0]}
      - {center: [21.594, 19.82], radius: 2.0, velocity: [-0.4, 0.0]}
      - {center: [21.594, 22.638], radius: 2.0, velocity: [-0.4, 0.0]}
      - {center: [21.594, 25.456], radius: 2.0, velocity: [-0.4, 0.0]}
      - {center: [21.594, 28.274], radius: 2.0, velocity: [-0.4, 0.0]}
      - {center: [21.594, 31.092], radius: 2.0, velocity: [-0.4, 0.0]}
      - {center: [21.594, 33.91], radius: 2.0, velocity: [-0.4, 0.0]}
      - {center: [21.594, 36.728], radius: 2.0, velocity: [-0.4, 0.0]}
      - {center: [21.594, 39.546], radius: 2.0, velocity: [-0.4, 0.0]}
      - {center: [21.594, 42.364], radius: 2.0, velocity: [-0.4, 0.0]}
      - {center: [21.594, 45.182], radius: 2.0, velocity: [-0.4, 0.0]}
      - {center: [21.594, 48.0], radius: 2.0, velocity: [-0.4, 0.0]}
      - {center: [21.594, 3.002], radius: 2.0, velocity: [-0.4, 0.0]}
      - {center: [21.594, 2.0], radius: 2.0, velocity: [-0.4, 0.0]}
    oracle: {waypoints: [[6.026, 10.016], [38.07, 10.016]], planned_length: 32.044, driven_length: 30.3654, optimal_time: 10.1218, step_limit: 61, oracle_steps: 31, min_clearance: 4.9221, buffer: 1.0}
    metrics: {closest_obstacle: 4.9876, average_visibility: 6.9489, dispersion: 1.0154, characteristic_dimension: 10.0111, tortuosity: 1.0, score: 0.1725}
  - name: convoy-medium-030
    dim: 2
    family: convoy
    tier: medium
    step_limit: 63
    start: {position: [6.758, 39.207], heading: 0.365}
    target: {center: [39.856, 39.207], radius: 2.0}
    obstacles:
      - {center: [25.934, 43.676], radius: 2.0, velocity: [-0.4, 0.0]}
      - {center: [25.934, 45.838], radius: 2.0, velocity: [-0.4, 0.0]}
      - {center: [25.934, 48.0], radius: 2.0, velocity: [-0.4, 0.0]}
      - {center: [25.934, 29.676], radius: 2.0, velocity: [-0.4, 0.0]}
      - {center: [25.934, 26.908], radius: 2.0, velocity: [-0.4, 0.0]}
      - {center: [25.934, 24.141], radius: 2.0, velocity: [-0.4, 0.0]}
      - {center: [25.934, 21.373], radius: 2.0, velocity: [-0.4, 0.0]}
      - {center: [25.934, 18.606], radius: 2.0, velocity: [-0.4, 0.0]}
      - {center: [25.934, 15.838], radius: 2.0, velocity: [-0.4, 0.0]}
      - {center: [25.934, 13.07], radius: 2.0, velocity: [-0.4, 0.0]}
      - {center: [25.934, 10.303], radius: 2.0, velocity: [-0.4, 0.0]}
      - {center: [25.934, 7.535], radius: 2.0, velocity: [-0.4, 0.0]}
      - {center: [25.934, 4.768], radius: 2.0, velocity: [-0.4, 0.0]}
      - {center: [25.934, 2.0], radius: 2.0, velocity: [-0.4, 0.0]}
    oracle: {waypoints: [[6.758, 39.207], [39.856, 39.207]], planned_length: 33.098, driven_length: 31.3026, optimal_time: 10.4342, step_limit: 63, oracle_steps: 32, min_clearance: 2.2772, buffer: 1.0}
    metrics: {closest_obstacle: 2.4701, average_visibility: 6.8792, dispersion: 0.7612, characteristic_dimension: 9.4714, tortuosity: 1.0, score: 0.2695}
  - name: convoy-medium-031
    dim: 2
    family: convoy
    tier: medium
    step_limit: 67
    start: {position: [41.093, 38.78], heading: 3.112}
    target: {center: [5.958, 38.78], radius: 2.0}
    obstacles:
      - {center: [21.636, 34.784], radius: 2.0, velocity: [0.7, 0.0]}
      - {center: [21.636, 31.804], radius: 2.0, velocity: [0.7, 0.0]}
      - {center: [21.636, 28.824], radius: 2.0, velocity: [0.7, 0.0]}
      - {center: [21.636, 25.843], radius: 2.0, velocity: [0.7, 0.0]}
      - {center: [21.636, 22.863], radius: 2.0, velocity: [0.7, 0.0]}
      - {center: [21.636, 19.882], radius: 2.0, velocity: [0.7, 0.0]}
      - {center: [21.636, 16.902], radius: 2.0, velocity: [0.7, 0.0]}
      - {center: [21.636, 13.922], radius: 2.0, velocity: [0.7, 0.0]}
      - {center: [21.636, 10.941], radius: 2.0, velocity: [0.7, 0.0]}
      - {center: [21.636, 7.961], radius: 2.0, velocity: [0.7, 0.0]}
      - {center: [21.636, 4.98], radius: 2.0, velocity: [0.7, 0.0]}
      - {center: [21.636, 2.0], radius: 2.0, velocity: [0.7, 0.0]}
      - {center: [21.636, 46.784], radius: 2.0, velocity: [0.7, 0.0]}
      - {center: [21.636, 48.0], radius: 2.0, velocity: [0.7, 0.0]}
    oracle: {waypoints: [[41.093, 38.78], [5.958, 38.78]], planned_length: 35.135, driven_length: 33.2635, optimal_time: 11.0878, step_limit: 67, oracle_steps: 39, min_clearance: 1.9985, buffer: 1.0}
    metrics: {closest_obstacle: 1.9988, average_visibility: 6.8733, dispersion: 0.9718, characteristic_dimension: 8.0114, tortuosity: 1.0, score: 0.3187}
  - name: convoy-medium-032
    dim: 2
    family: convoy
    tier: medium
    step_limit: 69
    start: {position: [41.835, 15.066], heading: 2.873}
    target: {center: [6.099, 15.066], radius: 2.0}
    obstacles:
      - {center: [23.826, 7.69], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [23.826, 4.845], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [23.826, 2.0], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [23.826, 21.69], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [23.826, 24.614], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [23.826, 27.537], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [23.826, 30.46], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [23.826, 33.383], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [23.826, 36.307], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [23.826, 39.23], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [23.826, 42.153], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [23.826, 45.077], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [23.826, 48.0], radius: 2.0, velocity: [0.4, 0.0]}
    oracle: {waypoints: [[41.835, 15.066], [6.099, 15.066]], planned_length: 35.736, driven_length: 34.3987, optimal_time: 11.4662, step_limit: 69, oracle_steps: 35, min_clearance: 4.4613, buffer: 1.0}
    metrics: {closest_obstacle: 4.6266, average_visibility: 6.9519, dispersion: 1.0278, characteristic_dimension: 10.0172, tortuosity: 1.0, score: 0.1858}
  - name: convoy-medium-033
    dim: 2
    family: convoy
    tier: medium
    step_limit: 64
    start: {position: [27.003, 41.188], heading: -1.147}
    target: {center: [27.003, 8.475], radius: 2.0}
    obstacles:
      - {center: [35.94, 20.98], radius: 2.0, velocity: [-0.0, 0.4]}
      - {center: [38.352, 20.98], radius: 2.0, velocity: [-0.0, 0.4]}
      - {center: [40.764, 20.98], radius: 2.0, velocity: [-0.0, 0.4]}
      - {center: [43.176, 20.98], radius: 2.0, velocity: [-0.0, 0.4]}
      - {center: [45.588, 20.98], radius: 2.0, velocity: [-0.0, 0.4]}
      - {center: [48.0, 20.98], radius: 2.0, velocity: [-0.0, 0.4]}
      - {center: [21.94, 20.98], radius: 2.0, velocity: [-0.0, 0.4]}
      - {center: [19.091, 20.98], radius: 2.0, velocity: [-0.0, 0.4]}
      - {center: [16.243, 20.98], radius: 2.0, velocity: [-0.0, 0.4]}
      - {center: [13.394, 20.98], radius: 2.0, velocity: [-0.0, 0.4]}
      - {center: [10.546, 20.98], radius: 2.0, velocity: [-0.0, 0.4]}
      - {center: [7.697, 20.98], radius: 2.0, velocity: [-0.0, 0.4]}
      - {center: [4.849, 20.98], radius: 2.0, velocity: [-0.0, 0.4]}
      - {center: [2.0, 20.98], radius: 2.0, velocity: [-0.0, 0.4]}
    oracle: {waypoints: [[27.003, 41.188], [27.003, 8.475]], planned_length: 32.713, driven_length: 31.5459, optimal_time: 10.5153, step_limit: 64, oracle_steps: 36, min_clearance: 3.108, buffer: 1.0}
    metrics: {closest_obstacle: 3.0631, average_visibility: 6.9076, dispersion: 0.7424, characteristic_dimension: 10.0003, tortuosity: 1.0, score: 0.2371}
  - name: convoy-medium-034
    dim: 2
    family: convoy
    tier: medium
    step_limit: 67
    start: {position: [40.408, 34.049], heading: -2.642}
    target: {center: [5.782, 34.049], radius: 2.0}
    obstacles:
      - {center: [23.364, 27.492], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [23.364, 24.659], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [23.364, 21.827], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [23.364, 18.994], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [23.364, 16.162], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [23.364, 13.33], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [23.364, 10.497], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [23.364, 7.665], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [23.364, 4.832], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [23.364, 2.0], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [23.364, 41.492], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [23.364, 43.661], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [23.364, 45.831], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [23.364, 48.0], radius: 2.0, velocity: [0.4, 0.0]}
    oracle: {waypoints: [[40.408, 34.049], [5.782, 34.049]], planned_length: 34.626, driven_length: 33.1032, optimal_time: 11.0344, step_limit: 67, oracle_steps: 34, min_clearance: 4.339, buffer: 1.0}
    metrics: {closest_obstacle: 4.5577, average_visibility: 6.948, dispersion: 1.0857, characteristic_dimension: 10.0044, tortuosity: 1.0, score: 0.1901}
  - name: convoy-medium-035
    dim: 2
    family: convoy
    tier: medium
    step_limit: 65
    start: {position: [7.54, 40.436], heading: -0.152}
    target: {center: [41.773, 40.436], radius: 2.0}
    obstacles:
      - {center: [24.602, 47.462], radius: 2.0, velocity: [-0.7, 0.0]}
      - {center: [24.602, 48.0], radius: 2.0, velocity: [-0.7, 0.0]}
      - {center: [24.602, 35.462], radius: 2.0, velocity: [-0.7, 0.0]}
      - {center: [24.602, 32.673], radius: 2.0, velocity: [-0.7, 0.0]}
      - {center: [24.602, 29.885], radius: 2.0, velocity: [-0.7, 0.0]}
      - {center: [24.602, 27.096], radius: 2.0, velocity: [-0.7, 0.0]}
      - {center: [24.602, 24.308], radius: 2.0, velocity: [-0.7, 0.0]}
      - {center: [24.602, 21.519], radius: 2.0, velocity: [-0.7, 0.0]}
      - {center: [24.602, 18.731], radius: 2.0, velocity: [-0.7, 0.0]}
      - {center: [24.602, 15.942], radius: 2.0, velocity: [-0.7, 0.0]}
      - {center: [24.602, 13.154], radius: 2.0, velocity: [-0.7, 0.0]}
      - {center: [24.602, 10.365], radius: 2.0, velocity: [-0.7, 0.0]}
      - {center: [24.602, 7.577], radius: 2.0, velocity: [-0.7, 0.0]}
      - {center: [24.602, 4.788], radius: 2.0, velocity: [-0.7, 0.0]}
      - {center: [24.602, 2.0], radius: 2.0, velocity: [-0.7, 0.0]}
    oracle: {waypoints: [[7.54, 40.436], [41.773, 40.436]], planned_length: 34.233, driven_length: 32.4789, optimal_time: 10.8263, step_limit: 65, oracle_steps: 33, min_clearance: 3.0261, buffer: 1.0}
    metrics: {closest_obstacle: 2.974, average_visibility: 6.8964, dispersion: 1.0, characteristic_dimension: 8.0002, tortuosity: 1.0, score: 0.2834}
  - name: convoy-medium-036
    dim: 2
    family: convoy
    tier: medium
    step_limit: 64
    start: {position: [5.898, 9.26], heading: 1.385}
    target: {center: [5.898, 42.32], radius: 2.0}
    obstacles:
      - {center: [2.0, 24.846], radius: 2.0, velocity: [0.0, -0.55]}
      - {center: [2.0, 24.846], radius: 2.0, velocity: [0.0, -0.55]}
      - {center: [12.398, 24.846], radius: 2.0, velocity: [0.0, -0.55]}
      - {center: [15.365, 24.846], radius: 2.0, velocity: [0.0, -0.55]}
      - {center: [18.332, 24.846], radius: 2.0, velocity: [0.0, -0.55]}
      - {center: [21.299, 24.846], radius: 2.0, velocity: [0.0, -0.55]}
      - {center: [24.266, 24.846], radius: 2.0, velocity: [0.0, -0.55]}
      - {center: [27.232, 24.846], radius: 2.0, velocity: [0.0, -0.55]}
      - {center: [30.199, 24.846], radius: 2.0, velocity: [0.0, -0.55]}
      - {center: [33.166, 24.846], radius: 2.0, velocity: [0.0, -0.55]}
      - {center: [36.133, 24.846], radius: 2.0, velocity: [0.0, -0.55]}
      - {center: [39.1, 24.846], radius: 2.0, velocity: [0.0, -0.55]}
      - {center: [42.066, 24.846], radius: 2.0, velocity: [0.0, -0.55]}
      - {center: [45.033, 24.846], radius: 2.0, velocity: [0.0, -0.55]}
      - {center: [48.0, 24.846], radius: 2.0, velocity: [0.0, -0.55]}
    oracle: {waypoints: [[5.898, 9.26], [5.898, 42.32]], planned_length: 33.06, driven_length: 31.7249, optimal_time: 10.575, step_limit: 64, oracle_steps: 46, min_clearance: 1.8035, buffer: 1.0}
    metrics: {closest_obstacle: 1.9037, average_visibility: 6.724, dispersion: 2.5373, characteristic_dimension: 6.4204, tortuosity: 1.0, score: 0.3944}
  - name: convoy-medium-037
    dim: 2
    family: convoy
    tier: medium
    step_limit: 67
    start: {position: [9.675, 10.339], heading: -0.205}
    target: {center: [44.391, 10.339], radius: 2.0}
    obstacles:
      - {center: [27.469, 16.145], radius: 2.0, velocity: [-0.55, 0.0]}
      - {center: [27.469, 19.041], radius: 2.0, velocity: [-0.55, 0.0]}
      - {center: [27.469, 21.937], radius: 2.0, velocity: [-0.55, 0.0]}
      - {center: [27.469, 24.832], radius: 2.0, velocity: [-0.55, 0.0]}
      - {center: [27.469, 27.728], radius: 2.0, velocity: [-0.55, 0.0]}
      - {center: [27.469, 30.624], radius: 2.0, velocity: [-0.55, 0.0]}
      - {center: [27.469, 33.52], radius: 2.0, velocity: [-0.55, 0.0]}
      - {center: [27.469, 36.416], radius: 2.0, velocity: [-0.55, 0.0]}
      - {center: [27.469, 39.312], radius: 2.0, velocity: [-0.55, 0.0]}
      - {center: [27.469, 42.208], radius: 2.0, velocity: [-0.55, 0.0]}
      - {center: [27.469, 45.104], radius: 2.0, velocity: [-0.55, 0.0]}
      - {center: [27.469, 48.0], radius: 2.0, velocity: [-0.55, 0.0]}
      - {center: [27.469, 3.145], radius: 2.0, velocity: [-0.55, 0.0]}
      - {center: [27.469, 2.0], radius: 2.0, velocity: [-0.55, 0.0]}
    oracle: {waypoints: [[9.675, 10.339], [44.391, 10.339]], planned_length: 34.716, driven_length: 33.4484, optimal_time: 11.1495, step_limit: 67, oracle_steps: 34, min_clearance: 3.859, buffer: 1.0}
    metrics: {closest_obstacle: 3.8097, average_visibility: 6.9222, dispersion: 1.1, characteristic_dimension: 9.0216, tortuosity: 1.0, score: 0.2362}
  - name: convoy-medium-038
    dim: 2
    family: convoy
    tier: medium
    step_limit: 67
    start: {position: [39.068, 40.646], heading: -1.994}
    target: {center: [39.068, 5.686], radius: 2.0}
    obstacles:
      - {center: [45.756, 24.133], radius: 2.0, velocity: [-0.0, 0.4]}
      - {center: [48.0, 24.133], radius: 2.0, velocity: [-0.0, 0.4]}
      - {center: [31.756, 24.133], radius: 2.0, velocity: [-0.0, 0.4]}
      - {center: [28.78, 24.133], radius: 2.0, velocity: [-0.0, 0.4]}
      - {center: [25.805, 24.133], radius: 2.0, velocity: [-0.0, 0.4]}
      - {center: [22.829, 24.133], radius: 2.0, velocity: [-0.0, 0.4]}
      - {center: [19.854, 24.133], radius: 2.0, velocity: [-0.0, 0.4]}
      - {center: [16.878, 24.133], radius: 2.0, velocity: [-0.0, 0.4]}
      - {center: [13.902, 24.133], radius: 2.0, velocity: [-0.0, 0.4]}
      - {center: [10.927, 24.133], radius: 2.0, velocity: [-0.0, 0.4]}
      - {center: [7.951, 24.133], radius: 2.0, velocity: [-0.0, 0.4]}
      - {center: [4.976, 24.133], radius: 2.0, velocity: [-0.0, 0.4]}
      - {center: [2.0, 24.133], radius: 2.0, velocity: [-0.0, 0.4]}
    oracle: {waypoints: [[39.068, 40.646], [39.068, 5.686]], planned_length: 34.96, driven_length: 33.2323, optimal_time: 11.0774, step_limit: 67, oracle_steps: 34, min_clearance: 4.8449, buffer: 1.0}
    metrics: {closest_obstacle: 4.6917, average_visibility: 6.9493, dispersion: 1.078, characteristic_dimension: 10.0246, tortuosity: 1.0, score: 0.1846}
  - name: convoy-medium-039
    dim: 2
    family: convoy
    tier: medium
    step_limit: 69
    start: {position: [43.071, 15.642], heading: -3.028}
    target: {center: [7.381, 15.642], radius: 2.0}
    obstacles:
      - {center: [23.807, 10.007], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [23.807, 7.338], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [23.807, 4.669], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [23.807, 2.0], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [23.807, 24.007], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [23.807, 27.006], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [23.807, 30.005], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [23.807, 33.004], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [23.807, 36.003], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [23.807, 39.003], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [23.807, 42.002], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [23.807, 45.001], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [23.807, 48.0], radius: 2.0, velocity: [0.4, 0.0]}
    oracle: {waypoints: [[43.071, 15.642], [7.381, 15.642]], planned_length: 35.69, driven_length: 34.4945, optimal_time: 11.4982, step_limit: 69, oracle_steps: 35, min_clearance: 3.5418, buffer: 1.0}
    metrics: {closest_obstacle: 3.6361, average_visibility: 6.9347, dispersion: 0.8889, characteristic_dimension: 10.006, tortuosity: 1.0, score: 0.219}
  - name: convoy-medium-040
    dim: 2
    family: convoy
    tier: medium
    step_limit: 57
    start: {position: [7.405, 38.232], heading: -1.69}
    target: {center: [7.405, 8.039], radius: 2.0}
    obstacles:
      - {center: [14.405, 22.708], radius: 2.0, velocity: [-0.0, 0.4]}
      - {center: [17.204, 22.708], radius: 2.0, velocity: [-0.0, 0.4]}
      - {center: [20.004, 22.708], radius: 2.0, velocity: [-0.0, 0.4]}
      - {center: [22.803, 22.708], radius: 2.0, velocity: [-0.0, 0.4]}
      - {center: [25.603, 22.708], radius: 2.0, velocity: [-0.0, 0.4]}
      - {center: [28.403, 22.708], radius: 2.0, velocity: [-0.0, 0.4]}
      - {center: [31.202, 22.708], radius: 2.0, velocity: [-0.0, 0.4]}
      - {center: [34.002, 22.708], radius: 2.0, velocity: [-0.0, 0.4]}
      - {center: [36.802, 22.708], radius: 2.0, velocity: [-0.0, 0.4]}
      - {center: [39.601, 22.708], radius: 2.0, velocity: [-0.0, 0.4]}
      - {center: [42.401, 22.708], radius: 2.0, velocity: [-0.0, 0.4]}
      - {center: [45.2, 22.708], radius: 2.0, velocity: [-0.0, 0.4]}
      - {center: [48.0, 22.708], radius: 2.0, velocity: [-0.0, 0.4]}
      - {center: [2.0, 22.708], radius: 2.0, velocity: [-0.0, 0.4]}
      - {center: [2.0, 22.708], radius: 2.0, velocity: [-0.0, 0.4]}
    oracle: {waypoints: [[7.405, 38.232], [7.405, 8.039]], planned_length: 30.193, driven_length: 28.4922, optimal_time: 9.4974, step_limit: 57, oracle_steps: 29, min_clearance: 3.4395, buffer: 1.0}
    metrics: {closest_obstacle: 3.4086, average_visibility: 6.8869, dispersion: 1.2787, characteristic_dimension: 8.4247, tortuosity: 1.0, score: 0.2672}
  - name: convoy-medium-041
    dim: 2
    family: convoy
    tier: medium
    step_limit: 59
    start: {position: [7.244, 34.07], heading: 0.277}
    target: {center: [38.132, 34.07], radius: 2.0}
    obstacles:
      - {center: [25.904, 40.788], radius: 2.0, velocity: [-0.4, 0.0]}
      - {center: [25.904, 43.192], radius: 2.0, velocity: [-0.4, 0.0]}
      - {center: [25.904, 45.596], radius: 2.0, velocity: [-0.4, 0.0]}
      - {center: [25.904, 48.0], radius: 2.0, velocity: [-0.4, 0.0]}
      - {center: [25.904, 26.788], radius: 2.0, velocity: [-0.4, 0.0]}
      - {center: [25.904, 24.033], radius: 2.0, velocity: [-0.4, 0.0]}
      - {center: [25.904, 21.279], radius: 2.0, velocity: [-0.4, 0.0]}
      - {center: [25.904, 18.525], radius: 2.0, velocity: [-0.4, 0.0]}
      - {center: [25.904, 15.771], radius: 2.0, velocity: [-0.4, 0.0]}
      - {center: [25.904, 13.017], radius: 2.0, velocity: [-0.4, 0.0]}
      - {center: [25.904, 10.263], radius: 2.0, velocity: [-0.4, 0.0]}
      - {center: [25.904, 7.508], radius: 2.0, velocity: [-0.4, 0.0]}
      - {center: [25.904, 4.754], radius: 2.0, velocity: [-0.4, 0.0]}
      - {center: [25.904, 2.0], radius: 2.0, velocity: [-0.4, 0.0]}
    oracle: {waypoints: [[7.244, 34.07], [38.132, 34.07]], planned_length: 30.888, driven_length: 29.391, optimal_time: 9.797, step_limit: 59, oracle_steps: 30, min_clearance: 4.5396, buffer: 1.0}
    metrics: {closest_obstacle: 4.718, average_visibility: 6.9469, dispersion: 1.088, characteristic_dimension: 10.0001, tortuosity: 1.0, score: 0.1844}
  - name: convoy-medium-042
    dim: 2
    family: convoy
    tier: medium
    step_limit: 63
    start: {position: [37.3, 7.633], heading: 1.427}
    target: {center: [37.3, 40.516], radius: 2.0}
    obstacles:
      - {center: [32.234, 24.661], radius: 2.0, velocity: [0.0, -0.55]}
      - {center: [29.485, 24.661], radius: 2.0, velocity: [0.0, -0.55]}
      - {center: [26.737, 24.661], radius: 2.0, velocity: [0.0, -0.55]}
      - {center: [23.988, 24.661], radius: 2.0, velocity: [0.0, -0.55]}
      - {center: [21.24, 24.661], radius: 2.0, velocity: [0.0, -0.55]}
      - {center: [18.491, 24.661], radius: 2.0, velocity: [0.0, -0.55]}
      - {center: [15.743, 24.661], radius: 2.0, velocity: [0.0, -0.55]}
      - {center: [12.994, 24.661], radius: 2.0, velocity: [0.0, -0.55]}
      - {center: [10.246, 24.661], radius: 2.0, velocity: [0.0, -0.55]}
      - {center: [7.497, 24.661], radius: 2.0, velocity: [0.0, -0.55]}
      - {center: [4.749, 24.661], radius: 2.0, velocity: [0.0, -0.55]}
      - {center: [2.0, 24.661], radius: 2.0, velocity: [0.0, -0.55]}
      - {center: [45.234, 24.661], radius: 2.0, velocity: [0.0, -0.55]}
      - {center: [48.0, 24.661], radius: 2.0, velocity: [0.0, -0.55]}
    oracle: {waypoints: [[37.3, 7.633], [37.3, 40.516]], planned_length: 32.883, driven_length: 31.4825, optimal_time: 10.4942, step_limit: 63, oracle_steps: 32, min_clearance: 3.0486, buffer: 1.0}
    metrics: {closest_obstacle: 3.0661, average_visibility: 6.9059, dispersion: 1.0376, characteristic_dimension: 9.0003, tortuosity: 1.0, score: 0.2626}
  - name: convoy-medium-043
    dim: 2
    family: convoy
    tier: medium
    step_limit: 62
    start: {position: [38.562, 39.927], heading: -2.968}
    target: {center: [6.252, 39.927], radius: 2.0}
    obstacles:
      - {center: [22.146, 30.101], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [22.146, 27.291], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [22.146, 24.481], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [22.146, 21.671], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [22.146, 18.861], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [22.146, 16.05], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [22.146, 13.24], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [22.146, 10.43], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [22.146, 7.62], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [22.146, 4.81], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [22.146, 2.0], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [22.146, 44.101], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [22.146, 46.05], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [22.146, 48.0], radius: 2.0, velocity: [0.4, 0.0]}
    oracle: {waypoints: [[38.562, 39.927], [6.252, 39.927]], planned_length: 32.31, driven_length: 30.7743, optimal_time: 10.2581, step_limit: 62, oracle_steps: 33, min_clearance: 2.1543, buffer: 1.0}
    metrics: {closest_obstacle: 2.179, average_visibility: 6.8582, dispersion: 0.8397, characteristic_dimension: 9.1845, tortuosity: 1.0, score: 0.2879}
  - name: convoy-medium-044
    dim: 2
    family: convoy
    tier: medium
    step_limit: 65
    start: {position: [9.646, 6.36], heading: 1.968}
    target: {center: [9.646, 40.153], radius: 2.0}
    obstacles:
      - {center: [2.685, 27.239], radius: 2.0, velocity: [0.0, -0.55]}
      - {center: [2.0, 27.239], radius: 2.0, velocity: [0.0, -0.55]}
      - {center: [15.685, 27.239], radius: 2.0, velocity: [0.0, -0.55]}
      - {center: [18.622, 27.239], radius: 2.0, velocity: [0.0, -0.55]}
      - {center: [21.56, 27.239], radius: 2.0, velocity: [0.0, -0.55]}
      - {center: [24.498, 27.239], radius: 2.0, velocity: [0.0, -0.55]}
      - {center: [27.436, 27.239], radius: 2.0, velocity: [0.0, -0.55]}
      - {center: [30.373, 27.239], radius: 2.0, velocity: [0.0, -0.55]}
      - {center: [33.311, 27.239], radius: 2.0, velocity: [0.0, -0.55]}
      - {center: [36.249, 27.239], radius: 2.0, velocity: [0.0, -0.55]}
      - {center: [39.187, 27.239], radius: 2.0, velocity: [0.0, -0.55]}
      - {center: [42.124, 27.239], radius: 2.0, velocity: [0.0, -0.55]}
      - {center: [45.062, 27.239], radius: 2.0, velocity: [0.0, -0.55]}
      - {center: [48.0, 27.239], radius: 2.0, velocity: [0.0, -0.55]}
    oracle: {waypoints: [[9.646, 6.36], [9.646, 40.153]], planned_length: 33.793, driven_length: 32.2648, optimal_time: 10.7549, step_limit: 65, oracle_steps: 33, min_clearance: 4.2139, buffer: 1.0}
    metrics: {closest_obstacle: 4.0392, average_visibility: 6.928, dispersion: 1.0803, characteristic_dimension: 9.0014, tortuosity: 1.0, score: 0.2276}
  - name: convoy-medium-045
    dim: 2
    family: convoy
    tier: medium
    step_limit: 67
    start: {position: [31.216, 7.626], heading: 1.138}
    target: {center: [31.216, 42.565], radius: 2.0}
    obstacles:
      - {center: [25.247, 28.595], radius: 2.0, velocity: [0.0, -0.4]}
      - {center: [22.341, 28.595], radius: 2.0, velocity: [0.0, -0.4]}
      - {center: [19.435, 28.595], radius: 2.0, velocity: [0.0, -0.4]}
      - {center: [16.529, 28.595], radius: 2.0, velocity: [0.0, -0.4]}
      - {center: [13.624, 28.595], radius: 2.0, velocity: [0.0, -0.4]}
      - {center: [10.718, 28.595], radius: 2.0, velocity: [0.0, -0.4]}
      - {center: [7.812, 28.595], radius: 2.0, velocity: [0.0, -0.4]}
      - {center: [4.906, 28.595], radius: 2.0, velocity: [0.0, -0.4]}
      - {center: [2.0, 28.595], radius: 2.0, velocity: [0.0, -0.4]}
      - {center: [39.247, 28.595], radius: 2.0, velocity: [0.0, -0.4]}
      - {center: [42.165, 28.595], radius: 2.0, velocity: [0.0, -0.4]}
      - {center: [45.082, 28.595], radius: 2.0, velocity: [0.0, -0.4]}
      - {center: [48.0, 28.595], radius: 2.0, velocity: [0.0, -0.4]}
    oracle: {waypoints: [[31.216, 7.626], [31.216, 42.565]], planned_length: 34.939, driven_length: 33.2202, optimal_time: 11.0734, step_limit: 67, oracle_steps: 34, min_clearance: 4.0557, buffer: 1.0}
    metrics: {closest_obstacle: 3.9698, average_visibility: 6.9413, dispersion: 1.0071, characteristic_dimension: 10.0051, tortuosity: 1.0, score: 0.2097}
  - name: convoy-medium-046
    dim: 2
    family: convoy
    tier: medium
    step_limit: 61
    start: {position: [6.102, 40.342], heading: 0.39}
    target: {center: [38.1, 40.342], radius: 2.0}
    obstacles:
      - {center: [24.54, 47.279], radius: 2.0, velocity: [-0.55, 0.0]}
      - {center: [24.54, 48.0], radius: 2.0, velocity: [-0.55, 0.0]}
      - {center: [24.54, 34.279], radius: 2.0, velocity: [-0.55, 0.0]}
      - {center: [24.54, 31.344], radius: 2.0, velocity: [-0.55, 0.0]}
      - {center: [24.54, 28.41], radius: 2.0, velocity: [-0.55, 0.0]}
      - {center: [24.54, 25.475], radius: 2.0, velocity: [-0.55, 0.0]}
      - {center: [24.54, 22.541], radius: 2.0, velocity: [-0.55, 0.0]}
      - {center: [24.54, 19.607], radius: 2.0, velocity: [-0.55, 0.0]}
      - {center: [24.54, 16.672], radius: 2.0, velocity: [-0.55, 0.0]}
      - {center: [24.54, 13.738], radius: 2.0, velocity: [-0.55, 0.0]}
      - {center: [24.54, 10.803], radius: 2.0, velocity: [-0.55, 0.0]}
      - {center: [24.54, 7.869], radius: 2.0, velocity: [-0.55, 0.0]}
      - {center: [24.54, 4.934], radius: 2.0, velocity: [-0.55, 0.0]}
      - {center: [24.54, 2.0], radius: 2.0, velocity: [-0.55, 0.0]}
    oracle: {waypoints: [[6.102, 40.342], [38.1, 40.342]], planned_length: 31.998, driven_length: 30.2735, optimal_time: 10.0912, step_limit: 61, oracle_steps: 31, min_clearance: 4.2501, buffer: 1.0}
    metrics: {closest_obstacle: 4.0633, average_visibility: 6.9233, dispersion: 1.2248, characteristic_dimension: 9.002, tortuosity: 1.0, score: 0.2305}
  - name: convoy-medium-047
    dim: 2
    family: convoy
    tier: medium
    step_limit: 61
    start: {position: [10.839, 9.523], heading: 0.045}
    target: {center: [43.189, 9.523], radius: 2.0}
    obstacles:
      - {center: [26.436, 14.455], radius: 2.0, velocity: [-0.7, 0.0]}
      - {center: [26.436, 17.25], radius: 2.0, velocity: [-0.7, 0.0]}
      - {center: [26.436, 20.045], radius: 2.0, velocity: [-0.7, 0.0]}
      - {center: [26.436, 22.841], radius: 2.0, velocity: [-0.7, 0.0]}
      - {center: [26.436, 25.636], radius: 2.0, velocity: [-0.7, 0.0]}
      - {center: [26.436, 28.432], radius: 2.0, velocity: [-0.7, 0.0]}
      - {center: [26.436, 31.227], radius: 2.0, velocity: [-0.7, 0.0]}
      - {center: [26.436, 34.023], radius: 2.0, velocity: [-0.7, 0.0]}
      - {center: [26.436, 36.818], radius: 2.0, velocity: [-0.7, 0.0]}
      - {center: [26.436, 39.614], radius: 2.0, velocity: [-0.7, 0.0]}
      - {center: [26.436, 42.409], radius: 2.0, velocity: [-0.7, 0.0]}
      - {center: [26.436, 45.205], radius: 2.0, velocity: [-0.7, 0.0]}
      - {center: [26.436, 48.0], radius: 2.0, velocity: [-0.7, 0.0]}
      - {center: [26.436, 2.455], radius: 2.0, velocity: [-0.7, 0.0]}
      - {center: [26.436, 2.0], radius: 2.0, velocity: [-0.7, 0.0]}
    oracle: {waypoints: [[10.839, 9.523], [43.189, 9.523]], planned_length: 32.35, driven_length: 30.496, optimal_time: 10.1653, step_limit: 61, oracle_steps: 31, min_clearance: 2.9869, buffer: 1.0}
    metrics: {closest_obstacle: 2.9323, average_visibility: 6.8901, dispersion: 1.084, characteristic_dimension: 8.0012, tortuosity: 1.0, score: 0.2872}
  - name: convoy-medium-048
    dim: 2
    family: convoy
    tier: medium
    step_limit: 67
    start: {position: [13.182, 5.375], heading: 2.085}
    target: {center: [13.182, 40.163], radius: 2.0}
    obstacles:
      - {center: [4.572, 25.341], radius: 2.0, velocity: [0.0, -0.55]}
      - {center: [2.0, 25.341], radius: 2.0, velocity: [0.0, -0.55]}
      - {center: [17.572, 25.341], radius: 2.0, velocity: [0.0, -0.55]}
      - {center: [20.338, 25.341], radius: 2.0, velocity: [0.0, -0.55]}
      - {center: [23.104, 25.341], radius: 2.0, velocity: [0.0, -0.55]}
      - {center: [25.871, 25.341], radius: 2.0, velocity: [0.0, -0.55]}
      - {center: [28.637, 25.341], radius: 2.0, velocity: [0.0, -0.55]}
      - {center: [31.403, 25.341], radius: 2.0, velocity: [0.0, -0.55]}
      - {center: [34.169, 25.341], radius: 2.0, velocity: [0.0, -0.55]}
      - {center: [36.935, 25.341], radius: 2.0, velocity: [0.0, -0.55]}
      - {center: [39.701, 25.341], radius: 2.0, velocity: [0.0, -0.55]}
      - {center: [42.468, 25.341], radius: 2.0, velocity: [0.0, -0.55]}
      - {center: [45.234, 25.341], radius: 2.0, velocity: [0.0, -0.55]}
      - {center: [48.0, 25.341], radius: 2.0, velocity: [0.0, -0.55]}
    oracle: {waypoints: [[13.182, 5.375], [13.182, 40.163]], planned_length: 34.788, driven_length: 33.0733, optimal_time: 11.0244, step_limit: 67, oracle_steps: 34, min_clearance: 2.5985, buffer: 1.0}
    metrics: {closest_obstacle: 2.3915, average_visibility: 6.8826, dispersion: 0.8936, characteristic_dimension: 9.0066, tortuosity: 1.0, score: 0.2841}
  - name: convoy-medium-049
    dim: 2
    family: convoy
    tier: medium
    step_limit: 67
    start: {position: [43.264, 16.265], heading: 3.037}
    target: {center: [8.059, 16.265], radius: 2.0}
    obstacles:
      - {center: [24.648, 8.546], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [24.648, 6.364], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [24.648, 4.182], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [24.648, 2.0], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [24.648, 22.546], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [24.648, 25.374], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [24.648, 28.202], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [24.648, 31.031], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [24.648, 33.859], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [24.648, 36.687], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [24.648, 39.515], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [24.648, 42.344], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [24.648, 45.172], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [24.648, 48.0], radius: 2.0, velocity: [0.4, 0.0]}
    oracle: {waypoints: [[43.264, 16.265], [8.059, 16.265]], planned_length: 35.205, driven_length: 33.4973, optimal_time: 11.1658, step_limit: 67, oracle_steps: 34, min_clearance: 4.2051, buffer: 1.0}
    metrics: {closest_obstacle: 4.2813, average_visibility: 6.9486, dispersion: 1.0423, characteristic_dimension: 10.0021, tortuosity: 1.0, score: 0.1991}
