layouts:
  - name: corridor-medium-000
    dim: 2
    family: corridor
    tier: medium
    step_limit: 74
    start: {position: [44.872, 41.005], heading: -2.342}
    target: {center: [18.071, 23.845], radius: 2.0}
    obstacles:
      - {center: [42.197, 34.734], radius: 2.429}
      - {center: [32.884, 26.518], radius: 2.896}
      - {center: [33.459, 37.675], radius: 2.07}
      - {center: [24.66, 26.694], radius: 1.684}
    oracle: {waypoints: [[44.872, 41.005], [32.25, 43.125], [30.25, 42.25], [18.125, 27.125], [18.071, 23.845]], planned_length: 37.6474, driven_length: 36.8102, optimal_time: 12.2701, step_limit: 74, oracle_steps: 42, min_clearance: 3.0863, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.1045, average_visibility: 6.7292, dispersion: 2.3553, characteristic_dimension: 10.1479, tortuosity: 1.183, trap_depth: 0.0997, score: 0.2601}
  - name: corridor-medium-001
    dim: 2
    family: corridor
    tier: medium
    step_limit: 85
    start: {position: [5.786, 31.541], heading: -0.053}
    target: {center: [39.014, 27.889], radius: 2.0}
    obstacles:
      - {center: [19.127, 27.097], radius: 1.899}
      - {center: [25.648, 23.971], radius: 1.929}
      - {center: [10.955, 25.036], radius: 2.594}
      - {center: [33.129, 35.051], radius: 1.6}
      - {center: [18.804, 35.983], radius: 2.271}
    oracle: {waypoints: [[5.786, 31.541], [16.125, 41.125], [18.5, 41.75], [20.875, 41.375], [23.5, 38.25], [34.875, 27.875], [39.014, 27.889]], planned_length: 42.5741, driven_length: 42.2192, optimal_time: 14.0731, step_limit: 85, oracle_steps: 49, min_clearance: 2.2592, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5257, average_visibility: 6.7103, dispersion: 2.0465, characteristic_dimension: 9.5298, tortuosity: 1.2736, trap_depth: 0.0105, score: 0.2889}
  - name: corridor-medium-002
    dim: 2
    family: corridor
    tier: medium
    step_limit: 78
    start: {position: [37.067, 42.91], heading: -1.179}
    target: {center: [43.571, 12.312], radius: 2.0}
    obstacles:
      - {center: [48.701, 18.867], radius: 2.111}
      - {center: [40.855, 18.469], radius: 2.543}
      - {center: [45.472, 30.732], radius: 2.002}
      - {center: [34.339, 36.082], radius: 2.768}
    oracle: {waypoints: [[37.067, 42.91], [40.5, 37.375], [39.5, 24.375], [35.625, 21.5], [34.75, 18.625], [35.375, 15.875], [36.75, 14.0], [41.375, 12.375], [43.571, 12.312]], planned_length: 39.6262, driven_length: 38.5927, optimal_time: 12.8642, step_limit: 78, oracle_steps: 47, min_clearance: 2.9091, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.0077, average_visibility: 6.5273, dispersion: 2.75, characteristic_dimension: 7.6129, tortuosity: 1.2668, trap_depth: 4.0186, score: 0.4171}
  - name: corridor-medium-003
    dim: 2
    family: corridor
    tier: medium
    step_limit: 80
    start: {position: [39.121, 21.033], heading: 2.883}
    target: {center: [8.464, 16.914], radius: 2.0}
    obstacles:
      - {center: [27.613, 15.151], radius: 2.727}
      - {center: [14.433, 13.602], radius: 1.576}
      - {center: [22.32, 22.997], radius: 1.844}
      - {center: [12.732, 22.905], radius: 2.575}
      - {center: [32.692, 26.769], radius: 1.556}
    oracle: {waypoints: [[39.121, 21.033], [27.875, 23.625], [25.0, 27.625], [22.875, 28.375], [20.75, 28.125], [18.5, 26.75], [17.875, 25.125], [17.875, 20.625], [17.25, 18.75], [15.25, 18.0], [8.464, 16.914]], planned_length: 40.7227, driven_length: 39.8906, optimal_time: 13.2969, step_limit: 80, oracle_steps: 52, min_clearance: 2.2688, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5681, average_visibility: 6.3524, dispersion: 4.0, characteristic_dimension: 5.1727, tortuosity: 1.3165, trap_depth: 0.0037, score: 0.407}
  - name: corridor-medium-004
    dim: 2
    family: corridor
    tier: medium
    step_limit: 92
    start: {position: [40.092, 31.652], heading: 2.533}
    target: {center: [5.56, 41.367], radius: 2.0}
    obstacles:
      - {center: [16.58, 39.46], radius: 2.75}
      - {center: [20.773, 31.353], radius: 1.712}
      - {center: [30.276, 31.298], radius: 2.762}
      - {center: [34.067, 39.824], radius: 2.131}
      - {center: [9.475, 35.177], radius: 2.296}
    oracle: {waypoints: [[40.092, 31.652], [39.375, 41.75], [38.25, 43.625], [37.25, 44.5], [34.375, 45.5], [15.5, 45.625], [5.56, 41.367]], planned_length: 46.3718, driven_length: 45.518, optimal_time: 15.1727, step_limit: 92, oracle_steps: 50, min_clearance: 3.4571, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.301, average_visibility: 6.4598, dispersion: 3.369, characteristic_dimension: 7.791, tortuosity: 1.2927, trap_depth: 0.0022, score: 0.327}
  - name: corridor-medium-005
    dim: 2
    family: corridor
    tier: medium
    step_limit: 67
    start: {position: [25.798, 44.487], heading: -2.445}
    target: {center: [14.899, 15.898], radius: 2.0}
    obstacles:
      - {center: [22.678, 37.921], radius: 1.889}
      - {center: [13.317, 28.688], radius: 2.959}
      - {center: [23.68, 31.188], radius: 1.796}
      - {center: [29.72, 36.884], radius: 1.564}
    oracle: {waypoints: [[25.798, 44.487], [19.625, 42.375], [18.0, 40.5], [19.375, 26.875], [14.899, 15.898]], planned_length: 34.5542, driven_length: 33.392, optimal_time: 11.1307, step_limit: 67, oracle_steps: 39, min_clearance: 2.5715, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5078, average_visibility: 6.5066, dispersion: 3.2429, characteristic_dimension: 6.0741, tortuosity: 1.1294, trap_depth: 0.0067, score: 0.3548}
  - name: corridor-medium-006
    dim: 2
    family: corridor
    tier: medium
    step_limit: 60
    start: {position: [39.796, 12.832], heading: -3.095}
    target: {center: [9.763, 19.775], radius: 2.0}
    obstacles:
      - {center: [26.115, 10.768], radius: 2.714}
      - {center: [21.546, 21.012], radius: 2.708}
      - {center: [32.219, 21.515], radius: 2.587}
      - {center: [17.294, 11.239], radius: 2.463}
    oracle: {waypoints: [[39.796, 12.832], [27.125, 16.625], [21.625, 15.0], [9.763, 19.775]], planned_length: 31.7486, driven_length: 29.991, optimal_time: 9.997, step_limit: 60, oracle_steps: 33, min_clearance: 2.3895, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.6178, average_visibility: 6.3242, dispersion: 3.8594, characteristic_dimension: 5.4903, tortuosity: 1.03, trap_depth: 0.0047, score: 0.3632}
  - name: corridor-medium-007
    dim: 2
    family: corridor
    tier: medium
    step_limit: 71
    start: {position: [20.93, 10.4], heading: 1.562}
    target: {center: [12.863, 40.816], radius: 2.0}
    obstacles:
      - {center: [18.409, 32.74], radius: 2.257}
      - {center: [21.991, 25.461], radius: 2.271}
      - {center: [18.257, 18.544], radius: 2.409}
      - {center: [9.795, 25.206], radius: 1.907}
    oracle: {waypoints: [[20.93, 10.4], [13.875, 14.5], [12.5, 17.0], [15.0, 24.125], [14.25, 26.75], [12.875, 39.375], [12.863, 40.816]], planned_length: 35.4346, driven_length: 35.0396, optimal_time: 11.6799, step_limit: 71, oracle_steps: 42, min_clearance: 2.5584, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5131, average_visibility: 6.4623, dispersion: 3.5664, characteristic_dimension: 6.5704, tortuosity: 1.1261, trap_depth: 0.0, score: 0.3543}
  - name: corridor-medium-008
    dim: 2
    family: corridor
    tier: medium
    step_limit: 68
    start: {position: [33.212, 7.167], heading: 1.551}
    target: {center: [44.302, 36.556], radius: 2.0}
    obstacles:
      - {center: [42.643, 13.678], radius: 2.129}
      - {center: [31.394, 20.957], radius: 2.165}
      - {center: [40.555, 28.824], radius: 1.521}
      - {center: [31.239, 13.657], radius: 1.619}
      - {center: [44.16, 22.238], radius: 2.606}
    oracle: {waypoints: [[33.212, 7.167], [36.375, 15.625], [35.625, 29.875], [36.625, 32.0], [43.125, 36.625], [44.302, 36.556]], planned_length: 34.8049, driven_length: 33.6306, optimal_time: 11.2102, step_limit: 68, oracle_steps: 37, min_clearance: 2.3385, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5031, average_visibility: 6.5615, dispersion: 4.0, characteristic_dimension: 7.6563, tortuosity: 1.108, trap_depth: 0.0318, score: 0.3432}
  - name: corridor-medium-009
    dim: 2
    family: corridor
    tier: medium
    step_limit: 72
    start: {position: [41.698, 5.097], heading: 1.893}
    target: {center: [39.719, 36.262], radius: 2.0}
    obstacles:
      - {center: [46.131, 26.68], radius: 2.612}
      - {center: [47.394, 13.959], radius: 1.988}
      - {center: [35.505, 31.22], radius: 2.303}
      - {center: [39.334, 12.491], radius: 1.626}
      - {center: [40.306, 19.73], radius: 1.678}
    oracle: {waypoints: [[41.698, 5.097], [35.5, 9.0], [34.25, 11.625], [34.375, 13.875], [35.375, 20.875], [41.25, 30.375], [41.125, 32.75], [39.719, 36.262]], planned_length: 36.8876, driven_length: 35.9788, optimal_time: 11.9929, step_limit: 72, oracle_steps: 41, min_clearance: 3.1475, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.0276, average_visibility: 6.539, dispersion: 3.5705, characteristic_dimension: 6.643, tortuosity: 1.1812, trap_depth: 0.0078, score: 0.343}
  - name: corridor-medium-010
    dim: 2
    family: corridor
    tier: medium
    step_limit: 86
    start: {position: [41.634, 8.767], heading: 3.034}
    target: {center: [17.181, 26.287], radius: 2.0}
    obstacles:
      - {center: [39.399, 17.265], radius: 2.455}
      - {center: [24.485, 25.764], radius: 2.8}
      - {center: [27.393, 11.58], radius: 2.455}
      - {center: [19.474, 17.919], radius: 2.872}
      - {center: [32.378, 23.206], radius: 1.889}
    oracle: {waypoints: [[41.634, 8.767], [27.875, 5.625], [25.625, 5.875], [23.0, 7.5], [15.125, 13.25], [14.25, 14.25], [13.25, 16.5], [13.125, 18.5], [13.875, 21.0], [17.181, 26.287]], planned_length: 43.8556, driven_length: 42.9651, optimal_time: 14.3217, step_limit: 86, oracle_steps: 47, min_clearance: 3.349, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.3267, average_visibility: 6.6542, dispersion: 2.7345, characteristic_dimension: 9.1272, tortuosity: 1.4579, trap_depth: 0.0, score: 0.3027}
  - name: corridor-medium-011
    dim: 2
    family: corridor
    tier: medium
    step_limit: 80
    start: {position: [19.909, 34.866], heading: -0.54}
    target: {center: [42.401, 14.465], radius: 2.0}
    obstacles:
      - {center: [32.981, 30.385], radius: 2.146}
      - {center: [26.226, 24.389], radius: 2.179}
      - {center: [34.519, 16.588], radius: 2.952}
      - {center: [41.804, 22.183], radius: 1.699}
    oracle: {waypoints: [[19.909, 34.866], [20.75, 22.875], [22.25, 20.25], [30.5, 11.5], [33.25, 10.25], [35.875, 10.25], [42.401, 14.465]], planned_length: 40.4844, driven_length: 39.7962, optimal_time: 13.2654, step_limit: 80, oracle_steps: 45, min_clearance: 3.3466, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.1078, average_visibility: 6.6702, dispersion: 2.0613, characteristic_dimension: 10.1595, tortuosity: 1.3332, trap_depth: 0.0, score: 0.2686}
  - name: corridor-medium-012
    dim: 2
    family: corridor
    tier: medium
    step_limit: 73
    start: {position: [24.491, 10.251], heading: 0.526}
    target: {center: [42.992, 34.903], radius: 2.0}
    obstacles:
      - {center: [27.468, 22.08], radius: 2.49}
      - {center: [33.237, 29.902], radius: 2.178}
      - {center: [36.692, 20.677], radius: 1.905}
      - {center: [41.24, 26.055], radius: 1.651}
    oracle: {waypoints: [[24.491, 10.251], [39.625, 16.125], [42.875, 20.625], [46.25, 24.75], [46.375, 26.5], [42.992, 34.903]], planned_length: 37.9275, driven_length: 36.3831, optimal_time: 12.1277, step_limit: 73, oracle_steps: 41, min_clearance: 2.7429, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.0529, average_visibility: 6.604, dispersion: 2.719, characteristic_dimension: 7.1092, tortuosity: 1.2305, trap_depth: 0.0, score: 0.3213}
  - name: corridor-medium-013
    dim: 2
    family: corridor
    tier: medium
    step_limit: 82
    start: {position: [19.357, 42.258], heading: -2.255}
    target: {center: [10.923, 11.167], radius: 2.0}
    obstacles:
      - {center: [6.22, 18.348], radius: 1.58}
      - {center: [16.671, 28.525], radius: 2.684}
      - {center: [17.196, 36.957], radius: 1.535}
      - {center: [19.54, 19.455], radius: 2.01}
      - {center: [8.0, 26.689], radius: 1.566}
    oracle: {waypoints: [[19.357, 42.258], [22.125, 38.0], [25.125, 19.375], [24.625, 17.25], [23.625, 15.75], [16.875, 11.125], [10.923, 11.167]], planned_length: 42.0641, driven_length: 40.8735, optimal_time: 13.6245, step_limit: 82, oracle_steps: 47, min_clearance: 2.8168, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.1661, average_visibility: 6.7499, dispersion: 2.1647, characteristic_dimension: 10.2252, tortuosity: 1.3057, trap_depth: 0.0, score: 0.2634}
  - name: corridor-medium-014
    dim: 2
    family: corridor
    tier: medium
    step_limit: 73
    start: {position: [10.423, 39.526], heading: -1.57}
    target: {center: [20.507, 10.903], radius: 2.0}
    obstacles:
      - {center: [15.104, 19.143], radius: 2.675}
      - {center: [24.462, 17.562], radius: 2.237}
      - {center: [17.998, 35.997], radius: 2.582}
      - {center: [7.989, 31.887], radius: 2.147}
    oracle: {waypoints: [[10.423, 39.526], [13.25, 32.75], [8.875, 19.625], [9.125, 17.5], [10.5, 15.0], [17.625, 10.875], [20.507, 10.903]], planned_length: 37.2849, driven_length: 36.1151, optimal_time: 12.0384, step_limit: 73, oracle_steps: 42, min_clearance: 2.7019, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5726, average_visibility: 6.5203, dispersion: 2.9934, characteristic_dimension: 6.0933, tortuosity: 1.2286, trap_depth: 0.0, score: 0.3588}
  - name: corridor-medium-015
    dim: 2
    family: corridor
    tier: medium
    step_limit: 72
    start: {position: [35.838, 36.847], heading: -1.256}
    target: {center: [44.522, 7.238], radius: 2.0}
    obstacles:
      - {center: [34.971, 27.386], radius: 1.951}
      - {center: [41.938, 13.551], radius: 1.887}
      - {center: [44.867, 25.005], radius: 1.679}
      - {center: [34.8, 20.381], radius: 1.871}
      - {center: [48.464, 17.723], radius: 2.462}
    oracle: {waypoints: [[35.838, 36.847], [40.375, 28.125], [39.375, 18.0], [36.75, 15.125], [36.625, 12.625], [37.375, 10.625], [42.125, 7.125], [44.522, 7.238]], planned_length: 36.8378, driven_length: 35.7813, optimal_time: 11.9271, step_limit: 72, oracle_steps: 44, min_clearance: 2.6625, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.9166, average_visibility: 6.486, dispersion: 3.8389, characteristic_dimension: 6.1262, tortuosity: 1.1939, trap_depth: 0.0155, score: 0.3627}
  - name: corridor-medium-016
    dim: 2
    family: corridor
    tier: medium
    step_limit: 77
    start: {position: [7.994, 37.291], heading: -1.562}
    target: {center: [14.838, 6.031], radius: 2.0}
    obstacles:
      - {center: [14.371, 18.845], radius: 2.877}
      - {center: [16.247, 29.969], radius: 2.606}
      - {center: [5.574, 30.501], radius: 2.391}
      - {center: [6.775, 10.318], radius: 2.253}
      - {center: [4.809, 19.725], radius: 1.687}
    oracle: {waypoints: [[7.994, 37.291], [10.875, 31.0], [10.75, 27.75], [11.75, 25.75], [16.75, 24.25], [18.5, 23.75], [19.875, 22.125], [20.75, 19.375], [20.5, 17.0], [14.838, 6.031]], planned_length: 39.1947, driven_length: 38.4589, optimal_time: 12.8196, step_limit: 77, oracle_steps: 47, min_clearance: 2.3181, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.637, average_visibility: 6.3957, dispersion: 3.1646, characteristic_dimension: 5.7062, tortuosity: 1.2248, trap_depth: 0.0023, score: 0.3688}
  - name: corridor-medium-017
    dim: 2
    family: corridor
    tier: medium
    step_limit: 87
    start: {position: [20.623, 9.914], heading: 1.332}
    target: {center: [12.265, 43.665], radius: 2.0}
    obstacles:
      - {center: [21.134, 17.915], radius: 2.491}
      - {center: [14.85, 38.435], radius: 1.781}
      - {center: [10.756, 26.309], radius: 2.38}
      - {center: [21.119, 26.961], radius: 1.932}
      - {center: [13.176, 16.994], radius: 2.166}
    oracle: {waypoints: [[20.623, 9.914], [26.375, 15.0], [27.125, 17.125], [27.125, 17.875], [27.125, 18.125], [26.375, 28.375], [18.75, 42.0], [14.875, 43.75], [12.265, 43.665]], planned_length: 43.6857, driven_length: 43.0844, optimal_time: 14.3615, step_limit: 87, oracle_steps: 48, min_clearance: 3.2299, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.0733, average_visibility: 6.6674, dispersion: 2.4545, characteristic_dimension: 9.7863, tortuosity: 1.2564, trap_depth: 0.0058, score: 0.276}
  - name: corridor-medium-018
    dim: 2
    family: corridor
    tier: medium
    step_limit: 79
    start: {position: [13.13, 28.451], heading: -0.061}
    target: {center: [44.667, 29.051], radius: 2.0}
    obstacles:
      - {center: [20.405, 22.958], radius: 2.349}
      - {center: [22.04, 31.328], radius: 2.196}
      - {center: [30.745, 24.526], radius: 1.737}
      - {center: [33.092, 32.287], radius: 2.955}
    oracle: {waypoints: [[13.13, 28.451], [18.75, 36.0], [21.125, 37.0], [33.625, 38.75], [36.375, 37.875], [38.875, 35.25], [44.667, 29.051]], planned_length: 39.6048, driven_length: 39.357, optimal_time: 13.119, step_limit: 79, oracle_steps: 44, min_clearance: 3.3144, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.2337, average_visibility: 6.683, dispersion: 2.2, characteristic_dimension: 10.2706, tortuosity: 1.2556, trap_depth: 0.0, score: 0.2579}
  - name: corridor-medium-019
    dim: 2
    family: corridor
    tier: medium
    step_limit: 76
    start: {position: [18.509, 41.643], heading: -1.723}
    target: {center: [8.139, 9.233], radius: 2.0}
    obstacles:
      - {center: [11.829, 22.511], radius: 2.22}
      - {center: [20.324, 34.52], radius: 1.658}
      - {center: [18.718, 24.544], radius: 1.814}
      - {center: [10.86, 33.244], radius: 2.369}
      - {center: [13.483, 15.513], radius: 1.924}
    oracle: {waypoints: [[18.509, 41.643], [15.875, 35.0], [16.375, 31.125], [15.25, 29.875], [7.75, 26.5], [6.625, 25.0], [6.125, 22.0], [8.139, 9.233]], planned_length: 38.8006, driven_length: 37.8859, optimal_time: 12.6286, step_limit: 76, oracle_steps: 46, min_clearance: 2.3916, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5052, average_visibility: 6.4251, dispersion: 4.3694, characteristic_dimension: 5.6459, tortuosity: 1.1402, trap_depth: 0.0, score: 0.388}
  - name: corridor-medium-020
    dim: 2
    family: corridor
    tier: medium
    step_limit: 79
    start: {position: [12.001, 37.417], heading: -0.19}
    target: {center: [43.332, 38.359], radius: 2.0}
    obstacles:
      - {center: [24.62, 35.194], radius: 1.522}
      - {center: [33.75, 33.36], radius: 2.619}
      - {center: [22.01, 41.221], radius: 1.928}
      - {center: [38.128, 45.087], radius: 2.519}
      - {center: [29.205, 44.915], radius: 2.452}
    oracle: {waypoints: [[12.001, 37.417], [23.625, 30.25], [33.125, 27.25], [36.0, 27.625], [38.0, 28.875], [43.375, 37.875], [43.332, 38.359]], planned_length: 39.8449, driven_length: 39.207, optimal_time: 13.069, step_limit: 79, oracle_steps: 42, min_clearance: 3.2059, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.2088, average_visibility: 6.736, dispersion: 2.1863, characteristic_dimension: 10.2502, tortuosity: 1.2712, trap_depth: 2.0189, score: 0.3072}
  - name: corridor-medium-021
    dim: 2
    family: corridor
    tier: medium
    step_limit: 70
    start: {position: [36.754, 8.113], heading: 2.856}
    target: {center: [12.928, 27.582], radius: 2.0}
    obstacles:
      - {center: [20.703, 23.417], radius: 1.964}
      - {center: [31.427, 20.52], radius: 1.589}
      - {center: [30.114, 9.097], radius: 1.646}
      - {center: [21.432, 15.639], radius: 1.799}
    oracle: {waypoints: [[36.754, 8.113], [25.625, 20.875], [25.875, 25.25], [24.75, 27.125], [23.0, 28.375], [20.375, 28.875], [12.928, 27.582]], planned_length: 35.8828, driven_length: 34.9811, optimal_time: 11.6604, step_limit: 70, oracle_steps: 41, min_clearance: 2.651, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5519, average_visibility: 6.5701, dispersion: 3.2966, characteristic_dimension: 7.7659, tortuosity: 1.1662, trap_depth: 0.0, score: 0.3319}
  - name: corridor-medium-022
    dim: 2
    family: corridor
    tier: medium
    step_limit: 83
    start: {position: [27.573, 8.33], heading: 1.339}
    target: {center: [39.09, 39.551], radius: 2.0}
    obstacles:
      - {center: [27.308, 21.373], radius: 1.598}
      - {center: [39.285, 27.305], radius: 2.697}
      - {center: [36.472, 17.581], radius: 1.918}
      - {center: [32.476, 32.612], radius: 2.018}
    oracle: {waypoints: [[27.573, 8.33], [32.5, 21.375], [28.125, 29.25], [27.375, 30.5], [26.875, 32.875], [27.625, 35.25], [32.875, 39.625], [39.09, 39.551]], planned_length: 42.3779, driven_length: 41.4607, optimal_time: 13.8202, step_limit: 83, oracle_steps: 49, min_clearance: 3.0263, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.9416, average_visibility: 6.6634, dispersion: 2.8187, characteristic_dimension: 6.4016, tortuosity: 1.2735, trap_depth: 0.0325, score: 0.3414}
  - name: corridor-medium-023
    dim: 2
    family: corridor
    tier: medium
    step_limit: 95
    start: {position: [12.827, 43.349], heading: -1.872}
    target: {center: [7.158, 10.032], radius: 2.0}
    obstacles:
      - {center: [14.796, 21.125], radius: 1.666}
      - {center: [11.831, 31.319], radius: 1.801}
      - {center: [16.496, 37.363], radius: 2.184}
      - {center: [11.09, 14.673], radius: 2.732}
      - {center: [3.201, 26.837], radius: 2.985}
    oracle: {waypoints: [[12.827, 43.349], [19.25, 42.375], [21.25, 40.5], [22.25, 37.625], [21.625, 34.875], [18.75, 32.625], [5.625, 17.75], [4.75, 14.625], [5.625, 11.625], [7.158, 10.032]], planned_length: 47.1714, driven_length: 47.212, optimal_time: 15.7373, step_limit: 95, oracle_steps: 58, min_clearance: 2.2998, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5242, average_visibility: 6.4341, dispersion: 3.9789, characteristic_dimension: 7.2925, tortuosity: 1.3958, trap_depth: 0.0, score: 0.3809}
  - name: corridor-medium-024
    dim: 2
    family: corridor
    tier: medium
    step_limit: 83
    start: {position: [23.523, 8.22], heading: 1.019}
    target: {center: [40.409, 34.122], radius: 2.0}
    obstacles:
      - {center: [28.611, 23.875], radius: 2.416}
      - {center: [32.312, 30.47], radius: 1.682}
      - {center: [23.66, 18.061], radius: 1.629}
      - {center: [32.592, 11.156], radius: 2.098}
      - {center: [36.703, 19.771], radius: 2.403}
    oracle: {waypoints: [[23.523, 8.22], [32.875, 5.5], [35.75, 6.5], [40.375, 12.625], [42.625, 19.375], [42.375, 21.5], [40.409, 34.122]], planned_length: 42.4875, driven_length: 41.1503, optimal_time: 13.7168, step_limit: 83, oracle_steps: 47, min_clearance: 3.5034, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.2289, average_visibility: 6.7235, dispersion: 2.3041, characteristic_dimension: 9.0586, tortuosity: 1.3741, trap_depth: 0.0, score: 0.2891}
  - name: corridor-medium-025
    dim: 2
    family: corridor
    tier: medium
    step_limit: 91
    start: {position: [38.876, 29.173], heading: 2.811}
    target: {center: [5.809, 38.21], radius: 2.0}
    obstacles:
      - {center: [12.208, 30.382], radius: 1.732}
      - {center: [19.726, 33.502], radius: 2.996}
      - {center: [30.082, 37.401], radius: 1.946}
      - {center: [14.985, 41.916], radius: 1.936}
      - {center: [32.01, 27.613], radius: 2.509}
    oracle: {waypoints: [[38.876, 29.173], [34.0, 33.125], [28.125, 32.25], [27.0, 33.25], [18.75, 45.875], [16.625, 47.125], [13.375, 47.125], [11.375, 46.0], [5.875, 38.375], [5.809, 38.21]], planned_length: 46.3924, driven_length: 45.4212, optimal_time: 15.1404, step_limit: 91, oracle_steps: 56, min_clearance: 2.6395, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.6503, average_visibility: 6.2503, dispersion: 3.9786, characteristic_dimension: 5.7769, tortuosity: 1.3534, trap_depth: 0.0, score: 0.4007}
  - name: corridor-medium-026
    dim: 2
    family: corridor
    tier: medium
    step_limit: 71
    start: {position: [10.255, 34.2], heading: -0.806}
    target: {center: [31.244, 12.303], radius: 2.0}
    obstacles:
      - {center: [25.592, 16.953], radius: 2.299}
      - {center: [16.889, 24.411], radius: 1.664}
      - {center: [20.161, 33.7], radius: 1.79}
      - {center: [26.712, 24.22], radius: 2.014}
    oracle: {waypoints: [[10.255, 34.2], [12.125, 22.375], [13.125, 20.875], [23.0, 11.75], [25.375, 11.125], [31.244, 12.303]], planned_length: 35.6621, driven_length: 35.3129, optimal_time: 11.771, step_limit: 71, oracle_steps: 39, min_clearance: 3.2336, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.2822, average_visibility: 6.7356, dispersion: 1.9167, characteristic_dimension: 10.2841, tortuosity: 1.1757, trap_depth: 0.9909, score: 0.2637}
  - name: corridor-medium-027
    dim: 2
    family: corridor
    tier: medium
    step_limit: 86
    start: {position: [21.32, 6.326], heading: 1.8}
    target: {center: [29.2, 41.166], radius: 2.0}
    obstacles:
      - {center: [27.672, 23.665], radius: 1.627}
      - {center: [25.225, 16.943], radius: 2.014}
      - {center: [20.359, 29.553], radius: 1.832}
      - {center: [33.414, 32.497], radius: 2.097}
      - {center: [25.782, 34.865], radius: 1.826}
    oracle: {waypoints: [[21.32, 6.326], [15.0, 29.625], [15.5, 31.75], [19.375, 34.875], [26.125, 41.125], [29.2, 41.166]], planned_length: 43.5765, driven_length: 42.7551, optimal_time: 14.2517, step_limit: 86, oracle_steps: 48, min_clearance: 2.3195, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5357, average_visibility: 6.7318, dispersion: 2.1364, characteristic_dimension: 9.5367, tortuosity: 1.2199, trap_depth: 0.0006, score: 0.2839}
  - name: corridor-medium-028
    dim: 2
    family: corridor
    tier: medium
    step_limit: 75
    start: {position: [44.916, 44.72], heading: -1.93}
    target: {center: [18.493, 22.609], radius: 2.0}
    obstacles:
      - {center: [32.539, 30.453], radius: 2.673}
      - {center: [33.443, 42.917], radius: 1.618}
      - {center: [21.037, 29.472], radius: 2.778}
      - {center: [40.119, 34.805], radius: 2.901}
    oracle: {waypoints: [[44.916, 44.72], [28.625, 35.25], [26.625, 32.375], [27.0, 27.5], [25.75, 25.25], [20.625, 22.625], [18.493, 22.609]], planned_length: 37.6992, driven_length: 37.3811, optimal_time: 12.4604, step_limit: 75, oracle_steps: 44, min_clearance: 2.5117, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5901, average_visibility: 6.3704, dispersion: 3.9342, characteristic_dimension: 6.0581, tortuosity: 1.0942, trap_depth: 0.0, score: 0.3653}
  - name: corridor-medium-029
    dim: 2
    family: corridor
    tier: medium
    step_limit: 89
    start: {position: [13.136, 24.528], heading: -0.698}
    target: {center: [44.178, 15.171], radius: 2.0}
    obstacles:
      - {center: [28.095, 13.598], radius: 2.959}
      - {center: [36.954, 21.024], radius: 2.091}
      - {center: [21.914, 26.867], radius: 2.83}
      - {center: [29.419, 21.153], radius: 1.568}
      - {center: [18.314, 16.439], radius: 2.846}
    oracle: {waypoints: [[13.136, 24.528], [17.125, 31.0], [18.75, 32.375], [21.625, 33.25], [24.625, 32.625], [40.0, 25.75], [44.125, 20.375], [44.178, 15.171]], planned_length: 44.6226, driven_length: 44.3355, optimal_time: 14.7785, step_limit: 89, oracle_steps: 52, min_clearance: 3.5912, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.2039, average_visibility: 6.6968, dispersion: 2.2222, characteristic_dimension: 10.2306, tortuosity: 1.3763, trap_depth: 3.6198, score: 0.3574}
  - name: corridor-medium-030
    dim: 2
    family: corridor
    tier: medium
    step_limit: 82
    start: {position: [7.853, 27.919], heading: 0.426}
    target: {center: [38.976, 38.034], radius: 2.0}
    obstacles:
      - {center: [21.794, 29.117], radius: 2.035}
      - {center: [31.913, 38.436], radius: 1.806}
      - {center: [20.363, 36.84], radius: 2.628}
      - {center: [30.159, 29.669], radius: 2.422}
      - {center: [10.885, 34.829], radius: 1.739}
    oracle: {waypoints: [[7.853, 27.919], [21.875, 23.5], [31.5, 23.875], [33.5, 24.75], [38.875, 31.625], [38.976, 38.034]], planned_length: 41.6537, driven_length: 40.6251, optimal_time: 13.5417, step_limit: 82, oracle_steps: 45, min_clearance: 3.0716, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.2407, average_visibility: 6.7551, dispersion: 2.1786, characteristic_dimension: 10.264, tortuosity: 1.2728, trap_depth: 0.2237, score: 0.2628}
  - name: corridor-medium-031
    dim: 2
    family: corridor
    tier: medium
    step_limit: 78
    start: {position: [5.711, 30.177], heading: -0.012}
    target: {center: [38.447, 22.896], radius: 2.0}
    obstacles:
      - {center: [15.849, 23.12], radius: 1.849}
      - {center: [23.102, 23.166], radius: 1.833}
      - {center: [29.547, 26.813], radius: 2.483}
      - {center: [15.281, 30.95], radius: 2.659}
    oracle: {waypoints: [[5.711, 30.177], [11.875, 19.5], [13.375, 18.375], [15.875, 17.75], [23.875, 17.875], [38.447, 22.896]], planned_length: 40.1942, driven_length: 38.8719, optimal_time: 12.9573, step_limit: 78, oracle_steps: 43, min_clearance: 3.1636, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.3544, average_visibility: 6.7233, dispersion: 2.9136, characteristic_dimension: 10.3915, tortuosity: 1.1985, trap_depth: 0.0052, score: 0.2602}
  - name: corridor-medium-032
    dim: 2
    family: corridor
    tier: medium
    step_limit: 90
    start: {position: [44.624, 11.028], heading: 1.234}
    target: {center: [39.098, 44.927], radius: 2.0}
    obstacles:
      - {center: [47.491, 21.002], radius: 1.737}
      - {center: [44.561, 36.192], radius: 2.825}
      - {center: [44.336, 27.662], radius: 2.471}
      - {center: [37.538, 24.501], radius: 1.68}
      - {center: [39.012, 15.95], radius: 2.86}
    oracle: {waypoints: [[44.624, 11.028], [37.125, 9.875], [33.75, 12.375], [32.75, 14.75], [32.375, 25.0], [39.098, 44.927]], planned_length: 45.6515, driven_length: 44.5483, optimal_time: 14.8494, step_limit: 90, oracle_steps: 53, min_clearance: 2.8064, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.858, average_visibility: 6.6817, dispersion: 2.3152, characteristic_dimension: 9.8913, tortuosity: 1.3291, trap_depth: 0.0044, score: 0.285}
  - name: corridor-medium-033
    dim: 2
    family: corridor
    tier: medium
    step_limit: 66
    start: {position: [28.666, 44.733], heading: -1.229}
    target: {center: [36.442, 13.386], radius: 2.0}
    obstacles:
      - {center: [34.537, 39.645], radius: 2.581}
      - {center: [24.98, 32.631], radius: 2.763}
      - {center: [32.939, 22.426], radius: 1.584}
      - {center: [37.535, 32.458], radius: 1.8}
    oracle: {waypoints: [[28.666, 44.733], [28.75, 37.75], [37.875, 23.75], [36.442, 13.386]], planned_length: 34.1573, driven_length: 32.7607, optimal_time: 10.9202, step_limit: 66, oracle_steps: 36, min_clearance: 2.4579, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.6701, average_visibility: 6.4801, dispersion: 3.7536, characteristic_dimension: 6.687, tortuosity: 1.0576, trap_depth: 0.0, score: 0.3417}
  - name: corridor-medium-034
    dim: 2
    family: corridor
    tier: medium
    step_limit: 83
    start: {position: [43.324, 24.971], heading: -2.465}
    target: {center: [8.531, 18.357], radius: 2.0}
    obstacles:
      - {center: [29.108, 18.0], radius: 2.16}
      - {center: [22.012, 15.319], radius: 1.645}
      - {center: [35.589, 30.577], radius: 2.735}
      - {center: [13.796, 24.916], radius: 2.904}
      - {center: [22.123, 23.414], radius: 2.208}
    oracle: {waypoints: [[43.324, 24.971], [32.0, 13.125], [23.0, 10.25], [20.5, 10.375], [8.531, 18.357]], planned_length: 42.7254, driven_length: 41.305, optimal_time: 13.7683, step_limit: 83, oracle_steps: 44, min_clearance: 3.2233, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.3005, average_visibility: 6.7825, dispersion: 2.0465, characteristic_dimension: 10.3007, tortuosity: 1.2064, trap_depth: 0.0055, score: 0.2446}
  - name: corridor-medium-035
    dim: 2
    family: corridor
    tier: medium
    step_limit: 80
    start: {position: [38.635, 34.539], heading: 2.99}
    target: {center: [5.483, 31.744], radius: 2.0}
    obstacles:
      - {center: [19.919, 36.386], radius: 1.694}
      - {center: [34.01, 28.687], radius: 1.522}
      - {center: [23.406, 26.44], radius: 2.536}
      - {center: [13.882, 30.559], radius: 2.29}
      - {center: [30.792, 36.87], radius: 2.04}
    oracle: {waypoints: [[38.635, 34.539], [29.375, 31.5], [20.625, 31.5], [18.875, 29.375], [17.375, 26.125], [16.0, 25.125], [12.75, 24.875], [10.25, 26.0], [5.483, 31.744]], planned_length: 39.9939, driven_length: 39.5546, optimal_time: 13.1849, step_limit: 80, oracle_steps: 48, min_clearance: 2.3789, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5241, average_visibility: 6.3051, dispersion: 4.2112, characteristic_dimension: 5.2338, tortuosity: 1.2021, trap_depth: 0.0001, score: 0.4008}
  - name: corridor-medium-036
    dim: 2
    family: corridor
    tier: medium
    step_limit: 91
    start: {position: [41.709, 40.424], heading: -2.76}
    target: {center: [7.667, 34.95], radius: 2.0}
    obstacles:
      - {center: [11.912, 41.998], radius: 2.107}
      - {center: [16.143, 29.413], radius: 2.107}
      - {center: [27.325, 37.135], radius: 2.531}
      - {center: [19.597, 35.515], radius: 1.762}
      - {center: [31.786, 45.904], radius: 2.838}
    oracle: {waypoints: [[41.709, 40.424], [17.625, 24.0], [15.25, 23.875], [13.0, 24.75], [7.625, 31.625], [7.667, 34.95]], planned_length: 45.9956, driven_length: 45.1039, optimal_time: 15.0346, step_limit: 91, oracle_steps: 50, min_clearance: 2.7791, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.8558, average_visibility: 6.7441, dispersion: 1.9027, characteristic_dimension: 9.9069, tortuosity: 1.334, trap_depth: 0.0107, score: 0.2753}
  - name: corridor-medium-037
    dim: 2
    family: corridor
    tier: medium
    step_limit: 70
    start: {position: [44.385, 38.951], heading: -2.089}
    target: {center: [33.335, 10.935], radius: 2.0}
    obstacles:
      - {center: [36.731, 16.249], radius: 2.348}
      - {center: [34.74, 23.689], radius: 2.276}
      - {center: [47.408, 30.194], radius: 2.504}
      - {center: [40.442, 31.324], radius: 1.513}
    oracle: {waypoints: [[44.385, 38.951], [36.75, 34.75], [30.0, 27.0], [29.0, 24.375], [29.125, 22.25], [31.375, 13.875], [33.335, 10.935]], planned_length: 36.135, driven_length: 34.9799, optimal_time: 11.66, step_limit: 70, oracle_steps: 38, min_clearance: 3.2213, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.2694, average_visibility: 6.6599, dispersion: 2.8356, characteristic_dimension: 10.289, tortuosity: 1.1998, trap_depth: 0.0052, score: 0.2643}
  - name: corridor-medium-038
    dim: 2
    family: corridor
    tier: medium
    step_limit: 85
    start: {position: [33.774, 38.106], heading: -2.226}
    target: {center: [21.945, 7.608], radius: 2.0}
    obstacles:
      - {center: [24.797, 23.689], radius: 2.48}
      - {center: [19.159, 14.291], radius: 2.778}
      - {center: [25.825, 32.943], radius: 2.775}
      - {center: [29.355, 15.089], radius: 2.446}
      - {center: [35.193, 25.908], radius: 2.757}
    oracle: {waypoints: [[33.774, 38.106], [29.375, 27.375], [30.375, 21.375], [34.25, 18.5], [35.25, 15.875], [35.125, 13.625], [33.75, 11.0], [26.875, 7.625], [21.945, 7.608]], planned_length: 43.1201, driven_length: 42.3165, optimal_time: 14.1055, step_limit: 85, oracle_steps: 50, min_clearance: 2.2437, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.6221, average_visibility: 6.3571, dispersion: 3.7011, characteristic_dimension: 5.585, tortuosity: 1.3182, trap_depth: 0.0561, score: 0.3941}
  - name: corridor-medium-039
    dim: 2
    family: corridor
    tier: medium
    step_limit: 82
    start: {position: [16.892, 15.821], heading: 0.764}
    target: {center: [41.414, 36.56], radius: 2.0}
    obstacles:
      - {center: [28.008, 27.449], radius: 2.811}
      - {center: [38.757, 26.376], radius: 2.928}
      - {center: [33.455, 35.579], radius: 1.959}
      - {center: [28.491, 16.75], radius: 2.892}
      - {center: [17.398, 25.208], radius: 2.317}
    oracle: {waypoints: [[16.892, 15.821], [22.875, 23.25], [21.875, 29.0], [22.875, 31.125], [29.625, 39.5], [31.25, 40.625], [34.125, 41.0], [36.125, 40.375], [41.414, 36.56]], planned_length: 41.9725, driven_length: 40.5211, optimal_time: 13.507, step_limit: 82, oracle_steps: 47, min_clearance: 2.8226, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.7442, average_visibility: 6.5367, dispersion: 3.1243, characteristic_dimension: 5.9409, tortuosity: 1.3069, trap_depth: 0.0, score: 0.3663}
  - name: corridor-medium-040
    dim: 2
    family: corridor
    tier: medium
    step_limit: 73
    start: {position: [14.824, 38.241], heading: -2.079}
    target: {center: [6.587, 6.615], radius: 2.0}
    obstacles:
      - {center: [18.497, 24.838], radius: 2.558}
      - {center: [9.558, 13.321], radius: 1.956}
      - {center: [6.936, 20.975], radius: 2.939}
      - {center: [5.808, 29.58], radius: 2.367}
    oracle: {waypoints: [[14.824, 38.241], [13.0, 24.125], [14.875, 12.0], [13.75, 9.75], [7.875, 6.625], [6.587, 6.615]], planned_length: 36.9605, driven_length: 36.1366, optimal_time: 12.0455, step_limit: 73, oracle_steps: 40, min_clearance: 2.8567, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.803, average_visibility: 6.5676, dispersion: 3.4094, characteristic_dimension: 6.7314, tortuosity: 1.1309, trap_depth: 0.0563, score: 0.3393}
  - name: corridor-medium-041
    dim: 2
    family: corridor
    tier: medium
    step_limit: 77
    start: {position: [19.619, 9.305], heading: 1.05}
    target: {center: [22.653, 40.533], radius: 2.0}
    obstacles:
      - {center: [13.988, 17.244], radius: 1.848}
      - {center: [25.226, 24.243], radius: 1.657}
      - {center: [24.226, 34.506], radius: 2.01}
      - {center: [16.123, 26.091], radius: 2.852}
      - {center: [16.891, 35.013], radius: 2.126}
    oracle: {waypoints: [[19.619, 9.305], [30.125, 22.625], [30.375, 24.625], [29.375, 36.5], [27.75, 38.75], [22.875, 40.625], [22.653, 40.533]], planned_length: 39.1361, driven_length: 38.0018, optimal_time: 12.6673, step_limit: 77, oracle_steps: 42, min_clearance: 3.0879, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.1915, average_visibility: 6.7528, dispersion: 1.8228, characteristic_dimension: 10.2176, tortuosity: 1.2474, trap_depth: 0.0042, score: 0.2497}
  - name: corridor-medium-042
    dim: 2
    family: corridor
    tier: medium
    step_limit: 69
    start: {position: [38.999, 6.485], heading: 2.664}
    target: {center: [6.212, 17.081], radius: 2.0}
    obstacles:
      - {center: [16.859, 11.538], radius: 2.354}
      - {center: [30.586, 15.482], radius: 2.378}
      - {center: [31.394, 2.458], radius: 2.415}
      - {center: [25.049, 6.653], radius: 2.059}
    oracle: {waypoints: [[38.999, 6.485], [26.75, 11.5], [16.875, 17.5], [6.212, 17.081]], planned_length: 35.462, driven_length: 34.2126, optimal_time: 11.4042, step_limit: 69, oracle_steps: 36, min_clearance: 2.8588, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.7496, average_visibility: 6.5458, dispersion: 3.4965, characteristic_dimension: 6.1976, tortuosity: 1.0292, trap_depth: 0.0, score: 0.3354}
  - name: corridor-medium-043
    dim: 2
    family: corridor
    tier: medium
    step_limit: 80
    start: {position: [37.9, 44.56], heading: -2.008}
    target: {center: [30.302, 13.275], radius: 2.0}
    obstacles:
      - {center: [38.027, 16.86], radius: 1.536}
      - {center: [34.411, 39.974], radius: 1.574}
      - {center: [29.826, 31.532], radius: 2.677}
      - {center: [32.958, 22.651], radius: 2.397}
    oracle: {waypoints: [[37.9, 44.56], [32.375, 44.625], [29.875, 42.25], [24.125, 34.0], [23.625, 31.875], [23.875, 29.875], [30.302, 13.275]], planned_length: 41.0291, driven_length: 39.9318, optimal_time: 13.3106, step_limit: 80, oracle_steps: 46, min_clearance: 2.745, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.053, average_visibility: 6.6194, dispersion: 2.8434, characteristic_dimension: 8.452, tortuosity: 1.2744, trap_depth: 0.0, score: 0.3079}
  - name: corridor-medium-044
    dim: 2
    family: corridor
    tier: medium
    step_limit: 78
    start: {position: [31.766, 43.745], heading: -1.651}
    target: {center: [25.182, 8.447], radius: 2.0}
    obstacles:
      - {center: [23.719, 36.363], radius: 2.215}
      - {center: [28.05, 24.335], radius: 1.819}
      - {center: [20.453, 19.43], radius: 1.654}
      - {center: [31.158, 31.056], radius: 2.282}
      - {center: [32.366, 14.052], radius: 2.659}
    oracle: {waypoints: [[31.766, 43.745], [37.0, 31.375], [36.375, 28.5], [30.875, 20.625], [25.125, 13.125], [25.182, 8.447]], planned_length: 40.1083, driven_length: 38.739, optimal_time: 12.913, step_limit: 78, oracle_steps: 43, min_clearance: 2.2727, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5245, average_visibility: 6.5851, dispersion: 2.963, characteristic_dimension: 6.6761, tortuosity: 1.117, trap_depth: 0.0, score: 0.3357}
  - name: corridor-medium-045
    dim: 2
    family: corridor
    tier: medium
    step_limit: 79
    start: {position: [19.309, 41.871], heading: -1.02}
    target: {center: [37.4, 12.158], radius: 2.0}
    obstacles:
      - {center: [32.088, 19.111], radius: 1.523}
      - {center: [29.997, 35.026], radius: 2.929}
      - {center: [23.181, 25.017], radius: 1.88}
      - {center: [22.293, 36.165], radius: 1.534}
    oracle: {waypoints: [[19.309, 41.871], [17.25, 36.125], [17.875, 33.75], [23.125, 30.5], [26.0, 29.625], [35.75, 22.625], [37.375, 18.125], [37.4, 12.158]], planned_length: 40.4934, driven_length: 39.1608, optimal_time: 13.0536, step_limit: 79, oracle_steps: 47, min_clearance: 2.9635, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.8451, average_visibility: 6.6228, dispersion: 3.1411, characteristic_dimension: 7.6599, tortuosity: 1.164, trap_depth: 0.0, score: 0.3199}
  - name: corridor-medium-046
    dim: 2
    family: corridor
    tier: medium
    step_limit: 74
    start: {position: [17.922, 44.472], heading: -1.229}
    target: {center: [33.053, 18.27], radius: 2.0}
    obstacles:
      - {center: [28.776, 36.187], radius: 1.729}
      - {center: [32.241, 24.608], radius: 2.947}
      - {center: [19.629, 37.351], radius: 2.99}
      - {center: [24.788, 29.405], radius: 2.287}
    oracle: {waypoints: [[17.922, 44.472], [13.875, 40.375], [13.125, 38.125], [13.375, 35.5], [14.75, 33.0], [21.0, 25.0], [31.375, 18.125], [33.053, 18.27]], planned_length: 37.9029, driven_length: 36.8497, optimal_time: 12.2832, step_limit: 74, oracle_steps: 42, min_clearance: 2.6437, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.9358, average_visibility: 6.5419, dispersion: 2.6928, characteristic_dimension: 9.9909, tortuosity: 1.2527, trap_depth: 0.1116, score: 0.2872}
  - name: corridor-medium-047
    dim: 2
    family: corridor
    tier: medium
    step_limit: 85
    start: {position: [42.696, 34.538], heading: 3.029}
    target: {center: [9.112, 44.436], radius: 2.0}
    obstacles:
      - {center: [23.593, 34.16], radius: 1.602}
      - {center: [20.946, 41.124], radius: 1.52}
      - {center: [16.232, 48.866], radius: 2.912}
      - {center: [32.047, 44.549], radius: 2.714}
      - {center: [12.865, 37.872], radius: 1.618}
    oracle: {waypoints: [[42.696, 34.538], [23.375, 29.0], [21.25, 29.625], [17.125, 34.625], [17.625, 37.875], [16.125, 41.625], [10.875, 44.375], [9.112, 44.436]], planned_length: 43.8138, driven_length: 42.3683, optimal_time: 14.1228, step_limit: 85, oracle_steps: 51, min_clearance: 2.4094, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.7701, average_visibility: 6.6089, dispersion: 2.8927, characteristic_dimension: 5.5736, tortuosity: 1.2514, trap_depth: 0.0, score: 0.3589}
  - name: corridor-medium-048
    dim: 2
    family: corridor
    tier: medium
    step_limit: 78
    start: {position: [26.348, 42.894], heading: -1.333}
    target: {center: [23.779, 9.682], radius: 2.0}
    obstacles:
      - {center: [21.35, 27.569], radius: 1.689}
      - {center: [29.147, 18.827], radius: 1.98}
      - {center: [29.535, 35.903], radius: 2.432}
      - {center: [21.817, 34.067], radius: 1.652}
      - {center: [18.116, 15.811], radius: 1.787}
    oracle: {waypoints: [[26.348, 42.894], [17.75, 37.25], [16.75, 35.125], [16.125, 27.125], [16.875, 26.625], [23.875, 14.375], [23.779, 9.682]], planned_length: 40.3622, driven_length: 38.979, optimal_time: 12.993, step_limit: 78, oracle_steps: 46, min_clearance: 2.5129, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5015, average_visibility: 6.6246, dispersion: 3.3497, characteristic_dimension: 7.8682, tortuosity: 1.2117, trap_depth: 0.0, score: 0.3371}
  - name: corridor-medium-049
    dim: 2
    family: corridor
    tier: medium
    step_limit: 71
    start: {position: [5.037, 40.897], heading: -1.451}
    target: {center: [21.143, 9.396], radius: 2.0}
    obstacles:
      - {center: [19.68, 24.061], radius: 2.672}
      - {center: [13.597, 38.076], radius: 2.379}
      - {center: [15.173, 14.81], radius: 1.672}
      - {center: [4.446, 28.95], radius: 1.713}
      - {center: [7.242, 22.077], radius: 2.535}
    oracle: {waypoints: [[5.037, 40.897], [15.0, 21.375], [21.125, 14.375], [21.143, 9.396]], planned_length: 36.1978, driven_length: 35.4231, optimal_time: 11.8077, step_limit: 71, oracle_steps: 38, min_clearance: 2.2518, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5209, average_visibility: 6.5065, dispersion: 4.1644, characteristic_dimension: 5.9735, tortuosity: 1.0231, trap_depth: 0.0451, score: 0.3607}
