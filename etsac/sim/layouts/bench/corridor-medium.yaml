layouts:
  - name: corridor-medium-000
    dim: 2
    family: corridor
    tier: medium
    step_limit: 63
    start: {position: [44.872, 41.005], heading: -3.013}
    target: {center: [18.071, 23.845], radius: 2.0}
    obstacles:
      - {center: [42.493, 34.272], radius: 2.429}
      - {center: [33.326, 25.828], radius: 2.896}
      - {center: [33.201, 38.078], radius: 2.07}
    oracle: {waypoints: [[44.872, 41.005], [39.625, 38.375], [37.375, 36.125], [36.625, 34.875], [20.375, 23.875], [18.071, 23.845]], planned_length: 32.4362, driven_length: 31.0639, optimal_time: 10.3546, step_limit: 63, oracle_steps: 32, min_clearance: 2.1023, buffer: 1.0}
    metrics: {closest_obstacle: 2.5002, average_visibility: 6.4531, dispersion: 2.9618, characteristic_dimension: 5.5445, tortuosity: 1.0192, score: 0.4108}
  - name: corridor-medium-001
    dim: 2
    family: corridor
    tier: medium
    step_limit: 84
    start: {position: [5.786, 31.541], heading: -0.201}
    target: {center: [39.014, 27.889], radius: 2.0}
    obstacles:
      - {center: [19.173, 27.517], radius: 1.899}
      - {center: [25.731, 24.731], radius: 1.929}
      - {center: [11.047, 25.874], radius: 2.594}
      - {center: [33.028, 34.132], radius: 1.6}
      - {center: [18.713, 35.155], radius: 2.271}
      - {center: [11.613, 34.261], radius: 1.664}
    oracle: {waypoints: [[5.786, 31.541], [8.125, 36.875], [10.125, 38.375], [19.125, 40.125], [21.125, 39.375], [22.875, 37.875], [33.625, 27.875], [39.014, 27.889]], planned_length: 42.0048, driven_length: 41.8415, optimal_time: 13.9472, step_limit: 84, oracle_steps: 46, min_clearance: 2.1671, buffer: 1.0}
    metrics: {closest_obstacle: 2.5035, average_visibility: 6.5466, dispersion: 3.2353, characteristic_dimension: 8.6181, tortuosity: 1.2566, score: 0.396}
  - name: corridor-medium-002
    dim: 2
    family: corridor
    tier: medium
    step_limit: 71
    start: {position: [37.067, 42.91], heading: -1.462}
    target: {center: [43.571, 12.312], radius: 2.0}
    obstacles:
      - {center: [49.593, 19.057], radius: 2.111}
      - {center: [40.663, 18.428], radius: 2.543}
      - {center: [46.267, 30.901], radius: 2.002}
    oracle: {waypoints: [[37.067, 42.91], [35.375, 18.375], [36.125, 15.875], [39.375, 12.375], [43.571, 12.312]], planned_length: 36.1761, driven_length: 35.1503, optimal_time: 11.7168, step_limit: 71, oracle_steps: 36, min_clearance: 2.8298, buffer: 1.0}
    metrics: {closest_obstacle: 2.5197, average_visibility: 6.7504, dispersion: 1.1233, characteristic_dimension: 9.5224, tortuosity: 1.1565, score: 0.3066}
  - name: corridor-medium-003
    dim: 2
    family: corridor
    tier: medium
    step_limit: 78
    start: {position: [39.121, 21.033], heading: -2.725}
    target: {center: [8.464, 16.914], radius: 2.0}
    obstacles:
      - {center: [27.531, 15.76], radius: 2.727}
      - {center: [14.355, 14.179], radius: 1.576}
      - {center: [22.4, 22.405], radius: 1.844}
      - {center: [12.835, 22.145], radius: 2.575}
      - {center: [32.817, 25.843], radius: 1.556}
    oracle: {waypoints: [[39.121, 21.033], [30.875, 11.625], [29.125, 10.625], [25.375, 10.375], [14.125, 9.875], [12.125, 10.625], [8.375, 14.375], [8.464, 16.914]], planned_length: 39.5251, driven_length: 38.6575, optimal_time: 12.8858, step_limit: 78, oracle_steps: 40, min_clearance: 2.5008, buffer: 1.0}
    metrics: {closest_obstacle: 2.5039, average_visibility: 6.6199, dispersion: 2.25, characteristic_dimension: 9.5084, tortuosity: 1.2778, score: 0.3557}
  - name: corridor-medium-004
    dim: 2
    family: corridor
    tier: medium
    step_limit: 76
    start: {position: [40.092, 31.652], heading: 2.454}
    target: {center: [5.56, 41.367], radius: 2.0}
    obstacles:
      - {center: [16.625, 39.619], radius: 2.75}
      - {center: [20.559, 30.594], radius: 1.712}
      - {center: [30.16, 30.886], radius: 2.762}
    oracle: {waypoints: [[40.092, 31.652], [31.125, 36.375], [17.125, 34.375], [16.375, 34.125], [14.125, 34.875], [5.56, 41.367]], planned_length: 38.1865, driven_length: 37.7576, optimal_time: 12.5859, step_limit: 76, oracle_steps: 39, min_clearance: 2.2861, buffer: 1.0}
    metrics: {closest_obstacle: 2.5125, average_visibility: 6.4338, dispersion: 2.8961, characteristic_dimension: 5.39, tortuosity: 1.0645, score: 0.4204}
  - name: corridor-medium-005
    dim: 2
    family: corridor
    tier: medium
    step_limit: 66
    start: {position: [25.798, 44.487], heading: -2.445}
    target: {center: [14.899, 15.898], radius: 2.0}
    obstacles:
      - {center: [22.678, 37.921], radius: 1.889}
      - {center: [13.317, 28.688], radius: 2.959}
      - {center: [23.68, 31.188], radius: 1.796}
      - {center: [29.72, 36.884], radius: 1.564}
    oracle: {waypoints: [[25.798, 44.487], [20.125, 41.625], [18.125, 39.625], [18.875, 27.625], [14.899, 15.898]], planned_length: 33.5886, driven_length: 32.9532, optimal_time: 10.9844, step_limit: 66, oracle_steps: 34, min_clearance: 2.4801, buffer: 1.0}
    metrics: {closest_obstacle: 2.5229, average_visibility: 6.4564, dispersion: 3.1765, characteristic_dimension: 6.0784, tortuosity: 1.0978, score: 0.4196}
  - name: corridor-medium-006
    dim: 2
    family: corridor
    tier: medium
    step_limit: 61
    start: {position: [39.796, 12.832], heading: -3.095}
    target: {center: [9.763, 19.775], radius: 2.0}
    obstacles:
      - {center: [26.115, 10.768], radius: 2.714}
      - {center: [21.546, 21.012], radius: 2.708}
      - {center: [32.219, 21.515], radius: 2.587}
      - {center: [17.294, 11.239], radius: 2.463}
    oracle: {waypoints: [[39.796, 12.832], [26.375, 16.125], [20.875, 15.625], [9.763, 19.775]], planned_length: 31.2034, driven_length: 30.0867, optimal_time: 10.0289, step_limit: 61, oracle_steps: 31, min_clearance: 2.2438, buffer: 1.0}
    metrics: {closest_obstacle: 2.551, average_visibility: 6.3434, dispersion: 3.8413, characteristic_dimension: 5.4915, tortuosity: 1.0123, score: 0.4337}
  - name: corridor-medium-007
    dim: 2
    family: corridor
    tier: medium
    step_limit: 83
    start: {position: [20.93, 10.4], heading: 2.071}
    target: {center: [12.863, 40.816], radius: 2.0}
    obstacles:
      - {center: [17.955, 32.62], radius: 2.257}
      - {center: [21.317, 25.282], radius: 2.271}
      - {center: [15.635, 14.408], radius: 2.598}
      - {center: [10.757, 25.461], radius: 1.907}
      - {center: [24.604, 18.181], radius: 2.013}
      - {center: [9.985, 35.082], radius: 2.438}
    oracle: {waypoints: [[20.93, 10.4], [27.875, 14.875], [29.125, 16.875], [29.125, 19.625], [21.875, 35.625], [15.125, 40.875], [12.863, 40.816]], planned_length: 41.7504, driven_length: 41.2647, optimal_time: 13.7549, step_limit: 83, oracle_steps: 45, min_clearance: 2.2014, buffer: 1.0}
    metrics: {closest_obstacle: 2.5077, average_visibility: 6.4735, dispersion: 3.1716, characteristic_dimension: 9.5079, tortuosity: 1.3268, score: 0.3886}
  - name: corridor-medium-008
    dim: 2
    family: corridor
    tier: medium
    step_limit: 63
    start: {position: [33.212, 7.167], heading: 0.787}
    target: {center: [44.302, 36.556], radius: 2.0}
    obstacles:
      - {center: [43.515, 13.349], radius: 2.129}
      - {center: [30.516, 21.289], radius: 2.165}
      - {center: [40.451, 28.863], radius: 1.521}
    oracle: {waypoints: [[33.212, 7.167], [44.375, 27.625], [44.625, 29.625], [44.302, 36.556]], planned_length: 32.2595, driven_length: 31.2033, optimal_time: 10.4011, step_limit: 63, oracle_steps: 32, min_clearance: 2.3908, buffer: 1.0}
    metrics: {closest_obstacle: 2.5171, average_visibility: 6.7122, dispersion: 2.5802, characteristic_dimension: 8.0281, tortuosity: 1.027, score: 0.3496}
  - name: corridor-medium-009
    dim: 2
    family: corridor
    tier: medium
    step_limit: 61
    start: {position: [41.698, 5.097], heading: 2.09}
    target: {center: [39.719, 36.262], radius: 2.0}
    obstacles:
      - {center: [46.957, 26.732], radius: 2.612}
      - {center: [48.284, 14.015], radius: 1.988}
      - {center: [34.86, 31.179], radius: 2.303}
    oracle: {waypoints: [[41.698, 5.097], [39.719, 36.262]], planned_length: 31.2278, driven_length: 30.1886, optimal_time: 10.0629, step_limit: 61, oracle_steps: 31, min_clearance: 2.8079, buffer: 1.0}
    metrics: {closest_obstacle: 2.8684, average_visibility: 6.7473, dispersion: 2.4444, characteristic_dimension: 7.9911, tortuosity: 1.0, score: 0.3278}
  - name: corridor-medium-010
    dim: 2
    family: corridor
    tier: medium
    step_limit: 83
    start: {position: [41.634, 8.767], heading: 2.335}
    target: {center: [17.181, 26.287], radius: 2.0}
    obstacles:
      - {center: [38.933, 16.614], radius: 2.455}
      - {center: [24.167, 25.32], radius: 2.8}
      - {center: [27.893, 12.278], radius: 2.455}
      - {center: [31.85, 22.469], radius: 1.889}
      - {center: [17.955, 19.301], radius: 1.674}
      - {center: [34.908, 7.546], radius: 2.129}
    oracle: {waypoints: [[41.634, 8.767], [35.875, 12.625], [29.375, 17.375], [21.625, 16.875], [19.875, 15.375], [18.375, 15.125], [16.625, 15.125], [15.125, 16.125], [14.125, 17.375], [13.625, 19.375], [14.125, 21.375], [17.181, 26.287]], planned_length: 41.6359, driven_length: 41.1851, optimal_time: 13.7284, step_limit: 83, oracle_steps: 43, min_clearance: 2.0573, buffer: 1.0}
    metrics: {closest_obstacle: 2.5026, average_visibility: 6.2636, dispersion: 4.5119, characteristic_dimension: 5.3408, tortuosity: 1.3841, score: 0.5103}
  - name: corridor-medium-011
    dim: 2
    family: corridor
    tier: medium
    step_limit: 59
    start: {position: [19.909, 34.866], heading: -0.636}
    target: {center: [42.401, 14.465], radius: 2.0}
    obstacles:
      - {center: [33.505, 30.963], radius: 2.146}
      - {center: [25.889, 24.017], radius: 2.179}
      - {center: [34.162, 16.194], radius: 2.952}
    oracle: {waypoints: [[19.909, 34.866], [37.875, 20.375], [42.401, 14.465]], planned_length: 30.5257, driven_length: 29.4662, optimal_time: 9.8221, step_limit: 59, oracle_steps: 30, min_clearance: 2.4588, buffer: 1.0}
    metrics: {closest_obstacle: 2.5114, average_visibility: 6.4995, dispersion: 2.9194, characteristic_dimension: 5.999, tortuosity: 1.0053, score: 0.397}
  - name: corridor-medium-012
    dim: 2
    family: corridor
    tier: medium
    step_limit: 59
    start: {position: [24.491, 10.251], heading: 0.923}
    target: {center: [42.992, 34.903], radius: 2.0}
    obstacles:
      - {center: [26.929, 22.485], radius: 2.49}
      - {center: [32.689, 30.313], radius: 2.178}
      - {center: [37.091, 20.377], radius: 1.905}
    oracle: {waypoints: [[24.491, 10.251], [34.125, 23.875], [42.992, 34.903]], planned_length: 30.8368, driven_length: 29.4949, optimal_time: 9.8316, step_limit: 59, oracle_steps: 30, min_clearance: 2.5154, buffer: 1.0}
    metrics: {closest_obstacle: 2.5381, average_visibility: 6.5406, dispersion: 2.976, characteristic_dimension: 6.2521, tortuosity: 1.0005, score: 0.3907}
  - name: corridor-medium-013
    dim: 2
    family: corridor
    tier: medium
    step_limit: 78
    start: {position: [19.357, 42.258], heading: -1.729}
    target: {center: [10.923, 11.167], radius: 2.0}
    obstacles:
      - {center: [7.105, 18.108], radius: 1.58}
      - {center: [16.533, 28.563], radius: 2.684}
      - {center: [17.293, 36.931], radius: 1.535}
      - {center: [18.692, 19.685], radius: 2.01}
      - {center: [8.949, 26.431], radius: 1.566}
    oracle: {waypoints: [[19.357, 42.258], [21.375, 37.875], [23.375, 18.875], [22.375, 16.875], [15.625, 11.125], [10.923, 11.167]], planned_length: 39.7356, driven_length: 38.9432, optimal_time: 12.9811, step_limit: 78, oracle_steps: 41, min_clearance: 2.28, buffer: 1.0}
    metrics: {closest_obstacle: 2.5183, average_visibility: 6.5999, dispersion: 2.4, characteristic_dimension: 9.5259, tortuosity: 1.2335, score: 0.3536}
  - name: corridor-medium-014
    dim: 2
    family: corridor
    tier: medium
    step_limit: 74
    start: {position: [10.423, 39.526], heading: -0.956}
    target: {center: [20.507, 10.903], radius: 2.0}
    obstacles:
      - {center: [14.787, 19.031], radius: 2.675}
      - {center: [23.764, 18.596], radius: 2.932}
      - {center: [10.672, 25.099], radius: 1.63}
    oracle: {waypoints: [[10.423, 39.526], [6.375, 25.125], [6.875, 23.125], [10.375, 16.125], [15.375, 10.875], [20.507, 10.903]], planned_length: 37.229, driven_length: 36.5185, optimal_time: 12.1728, step_limit: 74, oracle_steps: 39, min_clearance: 2.1765, buffer: 1.0}
    metrics: {closest_obstacle: 2.5145, average_visibility: 6.6566, dispersion: 2.4, characteristic_dimension: 9.042, tortuosity: 1.2268, score: 0.36}
  - name: corridor-medium-015
    dim: 2
    family: corridor
    tier: medium
    step_limit: 69
    start: {position: [35.838, 36.847], heading: -1.256}
    target: {center: [44.522, 7.238], radius: 2.0}
    obstacles:
      - {center: [34.971, 27.386], radius: 1.951}
      - {center: [41.938, 13.551], radius: 1.887}
      - {center: [44.867, 25.005], radius: 1.679}
      - {center: [34.8, 20.381], radius: 1.871}
      - {center: [48.464, 17.723], radius: 2.462}
    oracle: {waypoints: [[35.838, 36.847], [39.625, 27.875], [39.125, 17.125], [37.625, 15.125], [37.375, 12.875], [38.125, 11.125], [42.125, 7.125], [44.522, 7.238]], planned_length: 35.2244, driven_length: 34.0455, optimal_time: 11.3485, step_limit: 69, oracle_steps: 36, min_clearance: 1.9323, buffer: 1.0}
    metrics: {closest_obstacle: 2.5082, average_visibility: 6.4192, dispersion: 3.8451, characteristic_dimension: 6.1286, tortuosity: 1.1416, score: 0.444}
  - name: corridor-medium-016
    dim: 2
    family: corridor
    tier: medium
    step_limit: 64
    start: {position: [7.994, 37.291], heading: -1.685}
    target: {center: [14.838, 6.031], radius: 2.0}
    obstacles:
      - {center: [14.69, 18.915], radius: 2.877}
      - {center: [17.154, 30.168], radius: 2.606}
      - {center: [5.041, 30.384], radius: 2.391}
    oracle: {waypoints: [[7.994, 37.291], [10.125, 30.625], [9.125, 18.125], [10.125, 15.875], [14.838, 6.031]], planned_length: 32.9145, driven_length: 31.9733, optimal_time: 10.6578, step_limit: 64, oracle_steps: 33, min_clearance: 2.5229, buffer: 1.0}
    metrics: {closest_obstacle: 2.5253, average_visibility: 6.5214, dispersion: 2.7368, characteristic_dimension: 7.1257, tortuosity: 1.0286, score: 0.3754}
  - name: corridor-medium-017
    dim: 2
    family: corridor
    tier: medium
    step_limit: 84
    start: {position: [20.623, 9.914], heading: 1.332}
    target: {center: [12.265, 43.665], radius: 2.0}
    obstacles:
      - {center: [21.134, 17.915], radius: 2.491}
      - {center: [14.85, 38.435], radius: 1.781}
      - {center: [10.756, 26.309], radius: 2.38}
      - {center: [21.119, 26.961], radius: 1.932}
      - {center: [13.176, 16.994], radius: 2.166}
    oracle: {waypoints: [[20.623, 9.914], [25.625, 15.375], [26.125, 17.125], [26.125, 17.875], [26.125, 18.125], [25.625, 28.125], [18.125, 41.375], [14.875, 43.625], [12.265, 43.665]], planned_length: 42.0266, driven_length: 41.5084, optimal_time: 13.8361, step_limit: 84, oracle_steps: 43, min_clearance: 2.5123, buffer: 1.0}
    metrics: {closest_obstacle: 2.5005, average_visibility: 6.5364, dispersion: 2.5529, characteristic_dimension: 9.5009, tortuosity: 1.2087, score: 0.357}
  - name: corridor-medium-018
    dim: 2
    family: corridor
    tier: medium
    step_limit: 80
    start: {position: [13.13, 28.451], heading: 0.151}
    target: {center: [44.667, 29.051], radius: 2.0}
    obstacles:
      - {center: [20.389, 23.762], radius: 2.349}
      - {center: [34.157, 25.767], radius: 2.222}
      - {center: [32.013, 32.502], radius: 1.723}
      - {center: [23.941, 32.703], radius: 2.435}
      - {center: [39.152, 34.622], radius: 1.982}
    oracle: {waypoints: [[13.13, 28.451], [16.125, 21.125], [17.875, 19.375], [19.875, 18.875], [21.625, 18.875], [35.875, 21.125], [37.875, 22.625], [44.667, 29.051]], planned_length: 40.4776, driven_length: 39.8239, optimal_time: 13.2746, step_limit: 80, oracle_steps: 43, min_clearance: 2.8153, buffer: 1.0}
    metrics: {closest_obstacle: 2.5168, average_visibility: 6.5939, dispersion: 2.2822, characteristic_dimension: 9.5318, tortuosity: 1.2833, score: 0.3571}
  - name: corridor-medium-019
    dim: 2
    family: corridor
    tier: medium
    step_limit: 81
    start: {position: [18.509, 41.643], heading: -1.811}
    target: {center: [8.139, 9.233], radius: 2.0}
    obstacles:
      - {center: [11.901, 22.488], radius: 2.22}
      - {center: [19.794, 34.69], radius: 1.658}
      - {center: [14.568, 13.323], radius: 1.762}
      - {center: [14.687, 29.284], radius: 1.993}
      - {center: [11.881, 36.658], radius: 1.839}
      - {center: [6.344, 18.077], radius: 1.869}
    oracle: {waypoints: [[18.509, 41.643], [23.375, 37.125], [24.125, 34.875], [23.625, 32.625], [15.625, 19.375], [12.625, 17.125], [11.625, 16.625], [8.125, 11.375], [8.139, 9.233]], planned_length: 40.1142, driven_length: 40.1749, optimal_time: 13.3916, step_limit: 81, oracle_steps: 43, min_clearance: 2.1679, buffer: 1.0}
    metrics: {closest_obstacle: 2.5048, average_visibility: 6.4161, dispersion: 3.8272, characteristic_dimension: 5.6475, tortuosity: 1.1788, score: 0.458}
  - name: corridor-medium-020
    dim: 2
    family: corridor
    tier: medium
    step_limit: 84
    start: {position: [12.001, 37.417], heading: -0.223}
    target: {center: [43.332, 38.359], radius: 2.0}
    obstacles:
      - {center: [24.609, 35.566], radius: 1.522}
      - {center: [33.73, 34.033], radius: 2.619}
      - {center: [30.298, 42.785], radius: 1.716}
      - {center: [38.157, 44.104], radius: 2.519}
      - {center: [17.092, 42.648], radius: 2.076}
      - {center: [17.552, 33.665], radius: 2.125}
    oracle: {waypoints: [[12.001, 37.417], [13.125, 31.875], [14.375, 30.125], [16.125, 29.125], [19.625, 28.875], [35.125, 28.875], [36.875, 29.875], [43.375, 36.875], [43.332, 38.359]], planned_length: 41.8826, driven_length: 41.7762, optimal_time: 13.9254, step_limit: 84, oracle_steps: 45, min_clearance: 2.5346, buffer: 1.0}
    metrics: {closest_obstacle: 2.5054, average_visibility: 6.5707, dispersion: 2.5799, characteristic_dimension: 9.5148, tortuosity: 1.3362, score: 0.3721}
  - name: corridor-medium-021
    dim: 2
    family: corridor
    tier: medium
    step_limit: 63
    start: {position: [36.754, 8.113], heading: 2.648}
    target: {center: [12.928, 27.582], radius: 2.0}
    obstacles:
      - {center: [20.856, 23.604], radius: 1.964}
      - {center: [31.99, 21.21], radius: 1.589}
      - {center: [29.991, 7.43], radius: 2.442}
    oracle: {waypoints: [[36.754, 8.113], [24.125, 19.125], [19.625, 19.125], [17.875, 20.125], [12.875, 26.875], [12.928, 27.582]], planned_length: 32.3805, driven_length: 31.4966, optimal_time: 10.4989, step_limit: 63, oracle_steps: 33, min_clearance: 1.9495, buffer: 1.0}
    metrics: {closest_obstacle: 2.5037, average_visibility: 6.6015, dispersion: 2.5344, characteristic_dimension: 9.5175, tortuosity: 1.0524, score: 0.3297}
  - name: corridor-medium-022
    dim: 2
    family: corridor
    tier: medium
    step_limit: 77
    start: {position: [27.573, 8.33], heading: 0.795}
    target: {center: [39.09, 39.551], radius: 2.0}
    obstacles:
      - {center: [27.946, 21.137], radius: 1.598}
      - {center: [38.693, 27.523], radius: 2.697}
      - {center: [35.782, 17.835], radius: 1.918}
      - {center: [32.431, 36.195], radius: 2.213}
      - {center: [29.677, 14.048], radius: 1.947}
    oracle: {waypoints: [[27.573, 8.33], [25.125, 13.125], [23.625, 21.375], [24.375, 23.375], [32.375, 31.375], [34.125, 31.625], [35.625, 32.625], [39.125, 36.875], [39.09, 39.551]], planned_length: 38.9712, driven_length: 38.0109, optimal_time: 12.6703, step_limit: 77, oracle_steps: 42, min_clearance: 1.893, buffer: 1.0}
    metrics: {closest_obstacle: 2.5111, average_visibility: 6.4646, dispersion: 3.2102, characteristic_dimension: 5.9563, tortuosity: 1.1711, score: 0.4343}
  - name: corridor-medium-023
    dim: 2
    family: corridor
    tier: medium
    step_limit: 87
    start: {position: [12.827, 43.349], heading: -2.161}
    target: {center: [7.158, 10.032], radius: 2.0}
    obstacles:
      - {center: [13.997, 21.261], radius: 1.666}
      - {center: [11.685, 31.344], radius: 1.801}
      - {center: [15.846, 37.473], radius: 2.184}
      - {center: [9.359, 15.601], radius: 1.769}
      - {center: [4.148, 26.676], radius: 2.985}
    oracle: {waypoints: [[12.827, 43.349], [18.375, 41.625], [19.875, 40.125], [20.625, 38.125], [20.375, 35.625], [18.125, 19.875], [17.125, 18.375], [11.875, 11.875], [7.158, 10.032]], planned_length: 43.7118, driven_length: 43.255, optimal_time: 14.4183, step_limit: 87, oracle_steps: 48, min_clearance: 2.1775, buffer: 1.0}
    metrics: {closest_obstacle: 2.5067, average_visibility: 6.5529, dispersion: 2.6023, characteristic_dimension: 9.5195, tortuosity: 1.2934, score: 0.3681}
  - name: corridor-medium-024
    dim: 2
    family: corridor
    tier: medium
    step_limit: 72
    start: {position: [23.523, 8.22], heading: 1.382}
    target: {center: [40.409, 34.122], radius: 2.0}
    obstacles:
      - {center: [29.124, 23.54], radius: 2.416}
      - {center: [32.885, 30.096], radius: 1.682}
      - {center: [24.29, 17.651], radius: 1.629}
      - {center: [31.875, 11.624], radius: 2.098}
      - {center: [37.815, 23.843], radius: 1.618}
    oracle: {waypoints: [[23.523, 8.22], [29.125, 15.625], [40.375, 20.375], [41.875, 22.375], [42.125, 24.375], [40.409, 34.122]], planned_length: 35.9094, driven_length: 35.6681, optimal_time: 11.8894, step_limit: 72, oracle_steps: 37, min_clearance: 2.2012, buffer: 1.0}
    metrics: {closest_obstacle: 2.5091, average_visibility: 6.5458, dispersion: 3.5724, characteristic_dimension: 6.0655, tortuosity: 1.1614, score: 0.4376}
  - name: corridor-medium-025
    dim: 2
    family: corridor
    tier: medium
    step_limit: 82
    start: {position: [38.876, 29.173], heading: 2.504}
    target: {center: [5.809, 38.21], radius: 2.0}
    obstacles:
      - {center: [12.429, 31.19], radius: 1.732}
      - {center: [24.872, 37.576], radius: 2.285}
      - {center: [13.867, 39.436], radius: 2.768}
      - {center: [31.357, 30.74], radius: 2.434}
      - {center: [23.278, 28.687], radius: 2.69}
    oracle: {waypoints: [[38.876, 29.173], [34.625, 34.625], [27.375, 41.875], [25.625, 42.375], [13.625, 44.875], [11.125, 44.125], [5.875, 39.125], [5.809, 38.21]], planned_length: 42.0216, driven_length: 40.8022, optimal_time: 13.6007, step_limit: 82, oracle_steps: 42, min_clearance: 2.2587, buffer: 1.0}
    metrics: {closest_obstacle: 2.5077, average_visibility: 6.4228, dispersion: 3.2353, characteristic_dimension: 7.7972, tortuosity: 1.2258, score: 0.4104}
  - name: corridor-medium-026
    dim: 2
    family: corridor
    tier: medium
    step_limit: 66
    start: {position: [10.255, 34.2], heading: -1.305}
    target: {center: [31.244, 12.303], radius: 2.0}
    obstacles:
      - {center: [25.681, 17.038], radius: 2.299}
      - {center: [17.094, 24.607], radius: 1.664}
      - {center: [19.459, 33.028], radius: 1.79}
      - {center: [24.753, 25.947], radius: 2.308}
    oracle: {waypoints: [[10.255, 34.2], [13.375, 22.375], [23.375, 12.375], [26.625, 12.125], [31.244, 12.303]], planned_length: 34.2538, driven_length: 32.9765, optimal_time: 10.9922, step_limit: 66, oracle_steps: 34, min_clearance: 2.5159, buffer: 1.0}
    metrics: {closest_obstacle: 2.5025, average_visibility: 6.6362, dispersion: 2.0432, characteristic_dimension: 9.5253, tortuosity: 1.1293, score: 0.3293}
  - name: corridor-medium-027
    dim: 2
    family: corridor
    tier: medium
    step_limit: 84
    start: {position: [21.32, 6.326], heading: 1.8}
    target: {center: [29.2, 41.166], radius: 2.0}
    obstacles:
      - {center: [27.672, 23.665], radius: 1.627}
      - {center: [25.225, 16.943], radius: 2.014}
      - {center: [20.359, 29.553], radius: 1.832}
      - {center: [33.414, 32.497], radius: 2.097}
      - {center: [25.782, 34.865], radius: 1.826}
    oracle: {waypoints: [[21.32, 6.326], [15.875, 29.625], [16.375, 31.625], [19.375, 34.875], [26.125, 41.125], [29.2, 41.166]], planned_length: 42.6858, driven_length: 41.8316, optimal_time: 13.9439, step_limit: 84, oracle_steps: 43, min_clearance: 2.3198, buffer: 1.0}
    metrics: {closest_obstacle: 2.501, average_visibility: 6.6858, dispersion: 2.1512, characteristic_dimension: 9.5038, tortuosity: 1.195, score: 0.3407}
  - name: corridor-medium-028
    dim: 2
    family: corridor
    tier: medium
    step_limit: 72
    start: {position: [44.916, 44.72], heading: -1.93}
    target: {center: [18.493, 22.609], radius: 2.0}
    obstacles:
      - {center: [32.539, 30.453], radius: 2.673}
      - {center: [33.443, 42.917], radius: 1.618}
      - {center: [21.037, 29.472], radius: 2.778}
      - {center: [40.119, 34.805], radius: 2.901}
    oracle: {waypoints: [[44.916, 44.72], [29.375, 34.625], [26.375, 31.625], [26.375, 28.125], [25.125, 25.875], [20.625, 22.625], [18.493, 22.609]], planned_length: 36.5314, driven_length: 35.9927, optimal_time: 11.9976, step_limit: 72, oracle_steps: 38, min_clearance: 1.908, buffer: 1.0}
    metrics: {closest_obstacle: 2.5155, average_visibility: 6.2881, dispersion: 4.0, characteristic_dimension: 6.0536, tortuosity: 1.0603, score: 0.4393}
  - name: corridor-medium-029
    dim: 2
    family: corridor
    tier: medium
    step_limit: 87
    start: {position: [13.136, 24.528], heading: -0.698}
    target: {center: [44.178, 15.171], radius: 2.0}
    obstacles:
      - {center: [28.095, 13.598], radius: 2.959}
      - {center: [36.954, 21.024], radius: 2.091}
      - {center: [21.914, 26.867], radius: 2.83}
      - {center: [29.419, 21.153], radius: 1.568}
      - {center: [18.314, 16.439], radius: 2.846}
    oracle: {waypoints: [[13.136, 24.528], [17.875, 30.375], [19.125, 31.625], [21.625, 32.375], [24.125, 31.875], [39.625, 24.875], [44.125, 20.375], [44.178, 15.171]], planned_length: 43.0293, driven_length: 43.1805, optimal_time: 14.3935, step_limit: 87, oracle_steps: 47, min_clearance: 2.5843, buffer: 1.0}
    metrics: {closest_obstacle: 2.5068, average_visibility: 6.5815, dispersion: 2.5287, characteristic_dimension: 9.5071, tortuosity: 1.3272, score: 0.3696}
  - name: corridor-medium-030
    dim: 2
    family: corridor
    tier: medium
    step_limit: 87
    start: {position: [7.853, 27.919], heading: 0.68}
    target: {center: [38.976, 38.034], radius: 2.0}
    obstacles:
      - {center: [21.654, 29.548], radius: 2.035}
      - {center: [32.026, 38.087], radius: 1.806}
      - {center: [19.023, 35.752], radius: 1.677}
      - {center: [29.928, 30.379], radius: 2.422}
      - {center: [11.134, 34.064], radius: 1.739}
      - {center: [14.06, 24.761], radius: 2.736}
    oracle: {waypoints: [[7.853, 27.919], [6.875, 33.625], [6.875, 35.375], [7.875, 36.875], [9.375, 38.125], [32.375, 42.625], [34.375, 41.875], [38.976, 38.034]], planned_length: 42.8602, driven_length: 43.0518, optimal_time: 14.3506, step_limit: 87, oracle_steps: 46, min_clearance: 2.2111, buffer: 1.0}
    metrics: {closest_obstacle: 2.5062, average_visibility: 6.5581, dispersion: 2.7168, characteristic_dimension: 9.395, tortuosity: 1.3097, score: 0.375}
  - name: corridor-medium-031
    dim: 2
    family: corridor
    tier: medium
    step_limit: 75
    start: {position: [5.711, 30.177], heading: -0.486}
    target: {center: [38.447, 22.896], radius: 2.0}
    obstacles:
      - {center: [15.703, 22.466], radius: 1.849}
      - {center: [23.006, 22.738], radius: 1.833}
      - {center: [29.605, 27.077], radius: 2.483}
    oracle: {waypoints: [[5.711, 30.177], [30.125, 32.125], [32.125, 31.625], [38.375, 25.375], [38.447, 22.896]], planned_length: 37.872, driven_length: 37.1965, optimal_time: 12.3988, step_limit: 75, oracle_steps: 39, min_clearance: 2.5901, buffer: 1.0}
    metrics: {closest_obstacle: 2.5086, average_visibility: 6.7736, dispersion: 1.4118, characteristic_dimension: 9.5162, tortuosity: 1.1293, score: 0.3095}
  - name: corridor-medium-032
    dim: 2
    family: corridor
    tier: medium
    step_limit: 89
    start: {position: [44.624, 11.028], heading: 1.234}
    target: {center: [39.098, 44.927], radius: 2.0}
    obstacles:
      - {center: [47.491, 21.002], radius: 1.737}
      - {center: [44.561, 36.192], radius: 2.825}
      - {center: [44.336, 27.662], radius: 2.471}
      - {center: [37.538, 24.501], radius: 1.68}
      - {center: [39.012, 15.95], radius: 2.86}
    oracle: {waypoints: [[44.624, 11.028], [37.125, 10.375], [34.375, 12.875], [33.625, 15.125], [33.125, 24.875], [39.098, 44.927]], planned_length: 44.3011, driven_length: 44.1358, optimal_time: 14.7119, step_limit: 89, oracle_steps: 49, min_clearance: 2.4532, buffer: 1.0}
    metrics: {closest_obstacle: 2.5114, average_visibility: 6.5869, dispersion: 2.4134, characteristic_dimension: 9.5187, tortuosity: 1.2898, score: 0.3618}
  - name: corridor-medium-033
    dim: 2
    family: corridor
    tier: medium
    step_limit: 65
    start: {position: [28.666, 44.733], heading: -1.229}
    target: {center: [36.442, 13.386], radius: 2.0}
    obstacles:
      - {center: [34.537, 39.645], radius: 2.581}
      - {center: [24.98, 32.631], radius: 2.763}
      - {center: [32.939, 22.426], radius: 1.584}
      - {center: [37.535, 32.458], radius: 1.8}
    oracle: {waypoints: [[28.666, 44.733], [29.625, 37.625], [37.125, 23.375], [36.442, 13.386]], planned_length: 33.2879, driven_length: 32.0197, optimal_time: 10.6732, step_limit: 65, oracle_steps: 33, min_clearance: 2.3195, buffer: 1.0}
    metrics: {closest_obstacle: 2.5284, average_visibility: 6.4425, dispersion: 3.7333, characteristic_dimension: 6.6858, tortuosity: 1.0307, score: 0.4108}
  - name: corridor-medium-034
    dim: 2
    family: corridor
    tier: medium
    step_limit: 82
    start: {position: [43.324, 24.971], heading: -2.465}
    target: {center: [8.531, 18.357], radius: 2.0}
    obstacles:
      - {center: [29.108, 18.0], radius: 2.16}
      - {center: [22.012, 15.319], radius: 1.645}
      - {center: [35.589, 30.577], radius: 2.735}
      - {center: [13.796, 24.916], radius: 2.904}
      - {center: [22.123, 23.414], radius: 2.208}
    oracle: {waypoints: [[43.324, 24.971], [31.625, 13.875], [22.625, 11.125], [20.875, 11.125], [8.531, 18.357]], planned_length: 41.5914, driven_length: 40.8779, optimal_time: 13.626, step_limit: 82, oracle_steps: 42, min_clearance: 2.1938, buffer: 1.0}
    metrics: {closest_obstacle: 2.5217, average_visibility: 6.691, dispersion: 2.1786, characteristic_dimension: 9.5346, tortuosity: 1.1744, score: 0.337}
  - name: corridor-medium-035
    dim: 2
    family: corridor
    tier: medium
    step_limit: 78
    start: {position: [38.635, 34.539], heading: 2.99}
    target: {center: [5.483, 31.744], radius: 2.0}
    obstacles:
      - {center: [19.919, 36.386], radius: 1.694}
      - {center: [34.01, 28.687], radius: 1.522}
      - {center: [23.406, 26.44], radius: 2.536}
      - {center: [13.882, 30.559], radius: 2.29}
      - {center: [30.792, 36.87], radius: 2.04}
    oracle: {waypoints: [[38.635, 34.539], [29.375, 31.625], [21.375, 31.625], [18.375, 28.625], [17.375, 27.125], [15.625, 25.875], [13.125, 25.625], [10.875, 26.625], [5.483, 31.744]], planned_length: 38.3133, driven_length: 38.5219, optimal_time: 12.8406, step_limit: 78, oracle_steps: 40, min_clearance: 2.458, buffer: 1.0}
    metrics: {closest_obstacle: 2.5215, average_visibility: 6.2582, dispersion: 4.2323, characteristic_dimension: 5.2331, tortuosity: 1.1516, score: 0.4756}
  - name: corridor-medium-036
    dim: 2
    family: corridor
    tier: medium
    step_limit: 69
    start: {position: [41.709, 40.424], heading: -3.035}
    target: {center: [7.667, 34.95], radius: 2.0}
    obstacles:
      - {center: [11.77, 42.884], radius: 2.107}
      - {center: [16.297, 28.453], radius: 2.107}
      - {center: [27.347, 37.0], radius: 2.531}
    oracle: {waypoints: [[41.709, 40.424], [26.875, 42.125], [24.875, 41.625], [7.667, 34.95]], planned_length: 35.45, driven_length: 34.3115, optimal_time: 11.4372, step_limit: 69, oracle_steps: 35, min_clearance: 2.4226, buffer: 1.0}
    metrics: {closest_obstacle: 2.5079, average_visibility: 6.7287, dispersion: 1.7762, characteristic_dimension: 9.5241, tortuosity: 1.0282, score: 0.3024}
  - name: corridor-medium-037
    dim: 2
    family: corridor
    tier: medium
    step_limit: 68
    start: {position: [44.385, 38.951], heading: -1.839}
    target: {center: [33.335, 10.935], radius: 2.0}
    obstacles:
      - {center: [36.571, 16.313], radius: 2.348}
      - {center: [39.778, 33.625], radius: 2.631}
      - {center: [38.13, 24.233], radius: 2.41}
    oracle: {waypoints: [[44.385, 38.951], [45.125, 33.125], [41.125, 14.125], [38.875, 11.625], [33.335, 10.935]], planned_length: 34.2355, driven_length: 33.7995, optimal_time: 11.2665, step_limit: 68, oracle_steps: 35, min_clearance: 2.3328, buffer: 1.0}
    metrics: {closest_obstacle: 2.5007, average_visibility: 6.3182, dispersion: 3.7681, characteristic_dimension: 7.5937, tortuosity: 1.1368, score: 0.4178}
  - name: corridor-medium-038
    dim: 2
    family: corridor
    tier: medium
    step_limit: 71
    start: {position: [33.774, 38.106], heading: -2.251}
    target: {center: [21.945, 7.608], radius: 2.0}
    obstacles:
      - {center: [24.377, 23.852], radius: 2.48}
      - {center: [18.491, 14.55], radius: 2.778}
      - {center: [27.754, 16.806], radius: 2.027}
    oracle: {waypoints: [[33.774, 38.106], [32.375, 15.875], [31.375, 13.875], [23.375, 7.625], [21.945, 7.608]], planned_length: 36.0931, driven_length: 35.4745, optimal_time: 11.8248, step_limit: 71, oracle_steps: 37, min_clearance: 2.811, buffer: 1.0}
    metrics: {closest_obstacle: 2.5126, average_visibility: 6.7832, dispersion: 1.8904, characteristic_dimension: 9.53, tortuosity: 1.1034, score: 0.3166}
  - name: corridor-medium-039
    dim: 2
    family: corridor
    tier: medium
    step_limit: 65
    start: {position: [16.892, 15.821], heading: 0.654}
    target: {center: [41.414, 36.56], radius: 2.0}
    obstacles:
      - {center: [27.851, 27.635], radius: 2.811}
      - {center: [39.316, 25.715], radius: 2.928}
      - {center: [33.05, 36.058], radius: 1.959}
    oracle: {waypoints: [[16.892, 15.821], [30.875, 23.125], [33.875, 26.125], [34.125, 27.875], [35.625, 29.875], [41.414, 36.56]], planned_length: 33.1293, driven_length: 32.0012, optimal_time: 10.6671, step_limit: 65, oracle_steps: 33, min_clearance: 1.9049, buffer: 1.0}
    metrics: {closest_obstacle: 2.5165, average_visibility: 6.4851, dispersion: 2.8657, characteristic_dimension: 6.0594, tortuosity: 1.0316, score: 0.3999}
  - name: corridor-medium-040
    dim: 2
    family: corridor
    tier: medium
    step_limit: 72
    start: {position: [14.824, 38.241], heading: -2.086}
    target: {center: [6.587, 6.615], radius: 2.0}
    obstacles:
      - {center: [19.455, 24.589], radius: 2.558}
      - {center: [9.722, 13.279], radius: 1.956}
      - {center: [6.482, 21.093], radius: 2.939}
    oracle: {waypoints: [[14.824, 38.241], [14.375, 24.125], [14.375, 12.625], [13.625, 10.875], [9.375, 6.625], [6.587, 6.615]], planned_length: 36.3255, driven_length: 35.6487, optimal_time: 11.8829, step_limit: 72, oracle_steps: 37, min_clearance: 2.679, buffer: 1.0}
    metrics: {closest_obstacle: 2.5038, average_visibility: 6.6214, dispersion: 2.6395, characteristic_dimension: 8.1078, tortuosity: 1.1115, score: 0.3675}
  - name: corridor-medium-041
    dim: 2
    family: corridor
    tier: medium
    step_limit: 61
    start: {position: [19.619, 9.305], heading: 1.506}
    target: {center: [22.653, 40.533], radius: 2.0}
    obstacles:
      - {center: [13.082, 17.332], radius: 1.848}
      - {center: [25.814, 24.186], radius: 1.657}
      - {center: [24.532, 34.477], radius: 2.01}
    oracle: {waypoints: [[19.619, 9.305], [19.875, 35.375], [22.653, 40.533]], planned_length: 31.9298, driven_length: 30.3692, optimal_time: 10.1231, step_limit: 61, oracle_steps: 31, min_clearance: 2.6999, buffer: 1.0}
    metrics: {closest_obstacle: 2.5162, average_visibility: 6.7484, dispersion: 2.3256, characteristic_dimension: 9.5294, tortuosity: 1.0177, score: 0.3131}
  - name: corridor-medium-042
    dim: 2
    family: corridor
    tier: medium
    step_limit: 67
    start: {position: [38.999, 6.485], heading: 2.76}
    target: {center: [6.212, 17.081], radius: 2.0}
    obstacles:
      - {center: [16.771, 11.266], radius: 2.354}
      - {center: [30.848, 16.295], radius: 2.378}
      - {center: [31.123, 1.619], radius: 2.415}
    oracle: {waypoints: [[38.999, 6.485], [15.625, 17.125], [6.212, 17.081]], planned_length: 35.0949, driven_length: 33.3619, optimal_time: 11.1206, step_limit: 67, oracle_steps: 34, min_clearance: 2.5188, buffer: 1.0}
    metrics: {closest_obstacle: 2.5041, average_visibility: 6.6981, dispersion: 2.4507, characteristic_dimension: 9.5075, tortuosity: 1.0185, score: 0.3187}
  - name: corridor-medium-043
    dim: 2
    family: corridor
    tier: medium
    step_limit: 78
    start: {position: [37.9, 44.56], heading: -2.213}
    target: {center: [30.302, 13.275], radius: 2.0}
    obstacles:
      - {center: [37.102, 17.084], radius: 1.536}
      - {center: [34.731, 39.896], radius: 1.574}
      - {center: [30.488, 31.371], radius: 2.677}
      - {center: [32.907, 22.664], radius: 2.397}
      - {center: [39.425, 32.647], radius: 2.024}
    oracle: {waypoints: [[37.9, 44.56], [33.125, 43.875], [31.625, 42.625], [25.375, 33.125], [25.125, 30.625], [30.302, 13.275]], planned_length: 38.7664, driven_length: 38.711, optimal_time: 12.9037, step_limit: 78, oracle_steps: 41, min_clearance: 2.2485, buffer: 1.0}
    metrics: {closest_obstacle: 2.5116, average_visibility: 6.4847, dispersion: 3.1975, characteristic_dimension: 8.5303, tortuosity: 1.2041, score: 0.3912}
  - name: corridor-medium-044
    dim: 2
    family: corridor
    tier: medium
    step_limit: 79
    start: {position: [31.766, 43.745], heading: -2.19}
    target: {center: [25.182, 8.447], radius: 2.0}
    obstacles:
      - {center: [24.64, 36.191], radius: 2.215}
      - {center: [28.063, 24.332], radius: 1.819}
      - {center: [21.389, 19.255], radius: 1.654}
      - {center: [30.915, 31.101], radius: 2.282}
      - {center: [31.519, 14.21], radius: 2.659}
    oracle: {waypoints: [[31.766, 43.745], [35.875, 31.375], [35.375, 28.875], [31.625, 21.625], [25.125, 15.125], [25.182, 8.447]], planned_length: 39.6172, driven_length: 39.2472, optimal_time: 13.0824, step_limit: 79, oracle_steps: 42, min_clearance: 2.1448, buffer: 1.0}
    metrics: {closest_obstacle: 2.51, average_visibility: 6.4736, dispersion: 3.2625, characteristic_dimension: 6.2504, tortuosity: 1.1033, score: 0.4195}
  - name: corridor-medium-045
    dim: 2
    family: corridor
    tier: medium
    step_limit: 78
    start: {position: [19.309, 41.871], heading: -1.02}
    target: {center: [37.4, 12.158], radius: 2.0}
    obstacles:
      - {center: [32.088, 19.111], radius: 1.523}
      - {center: [29.997, 35.026], radius: 2.929}
      - {center: [23.181, 25.017], radius: 1.88}
      - {center: [22.293, 36.165], radius: 1.534}
    oracle: {waypoints: [[19.309, 41.871], [18.125, 36.125], [18.625, 34.125], [23.125, 29.625], [25.625, 28.875], [35.125, 21.875], [37.375, 18.125], [37.4, 12.158]], planned_length: 39.043, driven_length: 38.8462, optimal_time: 12.9487, step_limit: 78, oracle_steps: 41, min_clearance: 2.2031, buffer: 1.0}
    metrics: {closest_obstacle: 2.504, average_visibility: 6.5597, dispersion: 3.2152, characteristic_dimension: 7.6587, tortuosity: 1.1223, score: 0.3935}
  - name: corridor-medium-046
    dim: 2
    family: corridor
    tier: medium
    step_limit: 72
    start: {position: [17.922, 44.472], heading: -1.229}
    target: {center: [33.053, 18.27], radius: 2.0}
    obstacles:
      - {center: [28.776, 36.187], radius: 1.729}
      - {center: [32.241, 24.608], radius: 2.947}
      - {center: [19.629, 37.351], radius: 2.99}
      - {center: [24.788, 29.405], radius: 2.287}
    oracle: {waypoints: [[17.922, 44.472], [14.625, 39.875], [14.125, 38.125], [14.125, 35.875], [15.375, 33.625], [21.625, 25.625], [31.375, 18.375], [33.053, 18.27]], planned_length: 36.2844, driven_length: 35.553, optimal_time: 11.851, step_limit: 72, oracle_steps: 38, min_clearance: 2.2411, buffer: 1.0}
    metrics: {closest_obstacle: 2.5142, average_visibility: 6.3664, dispersion: 2.8844, characteristic_dimension: 9.5144, tortuosity: 1.1992, score: 0.3681}
  - name: corridor-medium-047
    dim: 2
    family: corridor
    tier: medium
    step_limit: 84
    start: {position: [42.696, 34.538], heading: 3.029}
    target: {center: [9.112, 44.436], radius: 2.0}
    obstacles:
      - {center: [23.593, 34.16], radius: 1.602}
      - {center: [20.946, 41.124], radius: 1.52}
      - {center: [16.232, 48.866], radius: 2.912}
      - {center: [32.047, 44.549], radius: 2.714}
      - {center: [12.865, 37.872], radius: 1.618}
    oracle: {waypoints: [[42.696, 34.538], [23.375, 29.875], [21.625, 30.375], [17.125, 34.625], [17.125, 38.625], [16.125, 40.625], [10.875, 44.375], [9.112, 44.436]], planned_length: 42.3373, driven_length: 41.905, optimal_time: 13.9683, step_limit: 84, oracle_steps: 44, min_clearance: 2.03, buffer: 1.0}
    metrics: {closest_obstacle: 2.5013, average_visibility: 6.5819, dispersion: 2.8304, characteristic_dimension: 5.5796, tortuosity: 1.2092, score: 0.434}
  - name: corridor-medium-048
    dim: 2
    family: corridor
    tier: medium
    step_limit: 81
    start: {position: [26.348, 42.894], heading: -1.906}
    target: {center: [23.779, 9.682], radius: 2.0}
    obstacles:
      - {center: [21.891, 27.527], radius: 1.689}
      - {center: [28.485, 18.878], radius: 1.98}
      - {center: [29.005, 35.944], radius: 2.432}
      - {center: [19.072, 15.112], radius: 1.746}
      - {center: [20.245, 33.903], radius: 1.652}
    oracle: {waypoints: [[26.348, 42.894], [31.875, 40.125], [33.375, 38.625], [34.125, 36.125], [33.625, 33.875], [23.875, 20.125], [23.779, 9.682]], planned_length: 40.5176, driven_length: 40.2536, optimal_time: 13.4179, step_limit: 81, oracle_steps: 44, min_clearance: 2.2918, buffer: 1.0}
    metrics: {closest_obstacle: 2.5027, average_visibility: 6.4603, dispersion: 3.1098, characteristic_dimension: 6.4194, tortuosity: 1.2163, score: 0.4301}
  - name: corridor-medium-049
    dim: 2
    family: corridor
    tier: medium
    step_limit: 70
    start: {position: [5.037, 40.897], heading: -1.451}
    target: {center: [21.143, 9.396], radius: 2.0}
    obstacles:
      - {center: [19.68, 24.061], radius: 2.672}
      - {center: [13.597, 38.076], radius: 2.379}
      - {center: [15.173, 14.81], radius: 1.672}
      - {center: [4.446, 28.95], radius: 1.713}
      - {center: [7.242, 22.077], radius: 2.535}
    oracle: {waypoints: [[5.037, 40.897], [15.625, 20.625], [21.125, 14.375], [21.143, 9.396]], planned_length: 36.1749, driven_length: 34.9214, optimal_time: 11.6405, step_limit: 70, oracle_steps: 36, min_clearance: 2.1371, buffer: 1.0}
    metrics: {closest_obstacle: 2.5089, average_visibility: 6.5069, dispersion: 4.137, characteristic_dimension: 5.9734, tortuosity: 1.0225, score: 0.4312}
