layouts:
  - name: forest-medium-000
    dim: 2
    family: forest
    tier: medium
    step_limit: 91
    start: {position: [33.063, 35.93], heading: -2.344}
    target: {center: [6.74, 16.555], radius: 2.0}
    obstacles:
      - {center: [12.725, 31.211], radius: 1.547}
      - {center: [21.406, 37.938], radius: 1.119}
      - {center: [22.23, 22.945], radius: 1.555}
      - {center: [1.344, 36.313], radius: 1.893}
      - {center: [18.37, 13.929], radius: 2.054}
      - {center: [12.788, 20.857], radius: 1.947}
      - {center: [28.652, 14.83], radius: 1.241}
      - {center: [15.895, 47.329], radius: 1.717}
      - {center: [6.233, 26.068], radius: 1.685}
      - {center: [22.727, 5.389], radius: 2.305}
      - {center: [32.206, 24.229], radius: 1.562}
      - {center: [12.638, 39.734], radius: 1.175}
      - {center: [37.61, 17.566], radius: 1.846}
    oracle: {waypoints: [[33.063, 35.93], [23.5, 15.0], [23.375, 11.5], [22.0, 10.5], [18.625, 8.875], [17.125, 8.5], [15.0, 9.5], [6.74, 16.555]], planned_length: 46.717, driven_length: 45.1848, optimal_time: 15.0616, step_limit: 91, oracle_steps: 52, min_clearance: 2.1908, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5212, average_visibility: 6.515, dispersion: 3.6064, characteristic_dimension: 5.2675, tortuosity: 1.4293, trap_depth: 0.0, score: 0.4048}
  - name: forest-medium-001
    dim: 2
    family: forest
    tier: medium
    step_limit: 75
    start: {position: [14.285, 44.935], heading: -1.684}
    target: {center: [6.579, 12.083], radius: 2.0}
    obstacles:
      - {center: [4.797, 39.805], radius: 2.286}
      - {center: [15.259, 15.187], radius: 1.324}
      - {center: [1.123, 23.741], radius: 1.759}
      - {center: [23.841, 11.219], radius: 1.757}
      - {center: [21.43, 34.04], radius: 1.441}
      - {center: [13.361, 23.655], radius: 1.489}
      - {center: [24.858, 21.392], radius: 2.045}
      - {center: [31.593, 31.605], radius: 1.477}
      - {center: [10.191, 33.323], radius: 1.408}
      - {center: [7.073, 17.63], radius: 1.636}
    oracle: {waypoints: [[14.285, 44.935], [14.875, 32.5], [8.5, 24.875], [9.125, 21.875], [12.0, 18.875], [11.75, 17.75], [10.625, 14.0], [6.579, 12.083]], planned_length: 39.1522, driven_length: 37.3143, optimal_time: 12.4381, step_limit: 75, oracle_steps: 50, min_clearance: 2.3754, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.7148, average_visibility: 6.5002, dispersion: 4.0506, characteristic_dimension: 5.5914, tortuosity: 1.1603, trap_depth: 0.0022, score: 0.3766}
  - name: forest-medium-002
    dim: 2
    family: forest
    tier: medium
    step_limit: 63
    start: {position: [10.583, 11.664], heading: 1.251}
    target: {center: [32.987, 33.291], radius: 2.0}
    obstacles:
      - {center: [15.026, 24.507], radius: 1.119}
      - {center: [15.348, 40.963], radius: 2.418}
      - {center: [26.823, 17.64], radius: 1.626}
      - {center: [21.795, 10.764], radius: 1.656}
      - {center: [30.842, 10.851], radius: 1.228}
      - {center: [7.201, 30.223], radius: 1.701}
      - {center: [26.397, 2.072], radius: 1.503}
      - {center: [35.506, 25.584], radius: 1.821}
      - {center: [27.039, 36.332], radius: 2.184}
      - {center: [37.677, 14.98], radius: 1.357}
      - {center: [24.355, 26.0], radius: 1.871}
      - {center: [9.773, 18.557], radius: 1.75}
      - {center: [16.228, 31.199], radius: 1.03}
    oracle: {waypoints: [[10.583, 11.664], [24.25, 21.25], [27.5, 22.25], [30.25, 26.5], [32.987, 33.291]], planned_length: 32.4779, driven_length: 31.0519, optimal_time: 10.3506, step_limit: 63, oracle_steps: 34, min_clearance: 2.3095, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5823, average_visibility: 6.5384, dispersion: 4.3053, characteristic_dimension: 5.3024, tortuosity: 1.043, trap_depth: 0.0095, score: 0.3734}
  - name: forest-medium-003
    dim: 2
    family: forest
    tier: medium
    step_limit: 59
    start: {position: [29.96, 36.759], heading: -0.803}
    target: {center: [44.15, 10.155], radius: 2.0}
    obstacles:
      - {center: [44.416, 26.88], radius: 2.426}
      - {center: [25.251, 18.223], radius: 1.001}
      - {center: [27.538, 7.156], radius: 2.445}
      - {center: [18.227, 25.273], radius: 1.583}
      - {center: [38.498, 11.613], radius: 1.707}
      - {center: [27.481, 27.728], radius: 2.06}
      - {center: [36.019, 19.875], radius: 1.837}
      - {center: [42.184, 35.758], radius: 1.432}
      - {center: [47.834, 41.205], radius: 1.066}
    oracle: {waypoints: [[29.96, 36.759], [44.125, 15.625], [44.15, 10.155]], planned_length: 30.912, driven_length: 29.4719, optimal_time: 9.824, step_limit: 59, oracle_steps: 31, min_clearance: 2.6561, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5305, average_visibility: 6.666, dispersion: 3.664, characteristic_dimension: 6.7432, tortuosity: 1.0252, trap_depth: 0.0, score: 0.3338}
  - name: forest-medium-004
    dim: 2
    family: forest
    tier: medium
    step_limit: 66
    start: {position: [6.947, 16.906], heading: -0.551}
    target: {center: [40.608, 15.72], radius: 2.0}
    obstacles:
      - {center: [31.125, 27.711], radius: 1.876}
      - {center: [15.083, 33.237], radius: 2.003}
      - {center: [32.245, 12.585], radius: 2.162}
      - {center: [23.765, 12.988], radius: 1.301}
      - {center: [35.996, 21.17], radius: 1.4}
      - {center: [20.268, 23.772], radius: 2.006}
      - {center: [12.489, 5.541], radius: 1.837}
      - {center: [24.994, 35.628], radius: 2.154}
      - {center: [29.809, 2.861], radius: 1.177}
      - {center: [37.098, 33.789], radius: 1.033}
      - {center: [11.563, 26.46], radius: 1.046}
    oracle: {waypoints: [[6.947, 16.906], [32.5, 18.0], [40.608, 15.72]], planned_length: 33.9989, driven_length: 32.5575, optimal_time: 10.8525, step_limit: 66, oracle_steps: 34, min_clearance: 2.2581, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5989, average_visibility: 6.6553, dispersion: 3.1679, characteristic_dimension: 5.8103, tortuosity: 1.0094, trap_depth: 0.0, score: 0.3332}
  - name: forest-medium-005
    dim: 2
    family: forest
    tier: medium
    step_limit: 70
    start: {position: [43.075, 33.734], heading: 2.998}
    target: {center: [10.434, 38.205], radius: 2.0}
    obstacles:
      - {center: [21.301, 34.767], radius: 1.59}
      - {center: [13.389, 20.222], radius: 2.345}
      - {center: [33.824, 25.145], radius: 2.43}
      - {center: [36.181, 36.499], radius: 1.776}
      - {center: [32.666, 44.341], radius: 2.079}
      - {center: [14.008, 30.047], radius: 1.148}
      - {center: [23.468, 16.776], radius: 1.76}
      - {center: [22.355, 43.075], radius: 1.153}
      - {center: [25.511, 26.004], radius: 1.188}
    oracle: {waypoints: [[43.075, 33.734], [36.75, 31.25], [34.875, 31.625], [23.25, 39.0], [19.375, 39.5], [10.434, 38.205]], planned_length: 35.4159, driven_length: 34.6625, optimal_time: 11.5542, step_limit: 70, oracle_steps: 38, min_clearance: 2.4422, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.7744, average_visibility: 6.63, dispersion: 3.0769, characteristic_dimension: 5.7892, tortuosity: 1.075, trap_depth: 0.0026, score: 0.3371}
  - name: forest-medium-006
    dim: 2
    family: forest
    tier: medium
    step_limit: 66
    start: {position: [37.148, 8.764], heading: 2.475}
    target: {center: [21.267, 37.268], radius: 2.0}
    obstacles:
      - {center: [34.757, 18.704], radius: 2.031}
      - {center: [46.535, 29.337], radius: 1.85}
      - {center: [33.415, 37.381], radius: 1.063}
      - {center: [49.419, 21.063], radius: 1.43}
      - {center: [23.568, 10.273], radius: 1.684}
      - {center: [27.541, 26.05], radius: 2.221}
      - {center: [13.212, 29.307], radius: 1.117}
      - {center: [17.951, 17.661], radius: 2.09}
      - {center: [43.135, 36.494], radius: 1.214}
      - {center: [39.262, 44.86], radius: 2.3}
      - {center: [35.014, 29.869], radius: 1.254}
      - {center: [9.985, 20.731], radius: 1.026}
    oracle: {waypoints: [[37.148, 8.764], [21.375, 25.625], [21.267, 37.268]], planned_length: 34.732, driven_length: 32.8791, optimal_time: 10.9597, step_limit: 66, oracle_steps: 35, min_clearance: 2.6229, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5725, average_visibility: 6.7171, dispersion: 2.3, characteristic_dimension: 8.4869, tortuosity: 1.0644, trap_depth: 0.0, score: 0.2824}
  - name: forest-medium-007
    dim: 2
    family: forest
    tier: medium
    step_limit: 69
    start: {position: [38.301, 26.858], heading: -2.773}
    target: {center: [6.45, 13.237], radius: 2.0}
    obstacles:
      - {center: [23.012, 26.262], radius: 1.98}
      - {center: [7.654, 30.581], radius: 2.387}
      - {center: [27.184, 40.548], radius: 1.263}
      - {center: [35.839, 11.485], radius: 1.364}
      - {center: [20.258, 0.602], radius: 1.447}
      - {center: [19.236, 12.761], radius: 1.897}
      - {center: [31.305, 3.847], radius: 2.055}
      - {center: [18.999, 35.429], radius: 2.481}
      - {center: [31.146, 20.747], radius: 2.107}
      - {center: [8.928, 17.942], radius: 1.664}
      - {center: [13.349, 4.169], radius: 1.029}
    oracle: {waypoints: [[38.301, 26.858], [29.875, 25.625], [18.375, 17.25], [7.875, 12.875], [6.45, 13.237]], planned_length: 35.5874, driven_length: 34.111, optimal_time: 11.3703, step_limit: 69, oracle_steps: 36, min_clearance: 2.4707, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5751, average_visibility: 6.4913, dispersion: 3.2917, characteristic_dimension: 6.0175, tortuosity: 1.0273, trap_depth: 0.0, score: 0.3402}
  - name: forest-medium-008
    dim: 2
    family: forest
    tier: medium
    step_limit: 72
    start: {position: [28.912, 11.551], heading: 1.717}
    target: {center: [10.36, 41.903], radius: 2.0}
    obstacles:
      - {center: [30.584, 22.215], radius: 1.449}
      - {center: [21.77, 13.34], radius: 1.632}
      - {center: [11.652, 21.419], radius: 1.861}
      - {center: [25.074, 40.879], radius: 1.571}
      - {center: [36.897, 29.743], radius: 1.937}
      - {center: [32.348, 37.432], radius: 1.245}
      - {center: [10.043, 9.125], radius: 1.641}
      - {center: [4.502, 28.456], radius: 1.795}
      - {center: [17.804, 26.431], radius: 1.075}
      - {center: [28.542, 48.414], radius: 1.069}
      - {center: [0.942, 21.698], radius: 1.109}
      - {center: [17.748, 41.716], radius: 1.193}
      - {center: [14.714, 33.73], radius: 1.764}
    oracle: {waypoints: [[28.912, 11.551], [19.125, 36.625], [15.25, 38.375], [10.36, 41.903]], planned_length: 37.198, driven_length: 35.9239, optimal_time: 11.9746, step_limit: 72, oracle_steps: 39, min_clearance: 2.7878, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.6901, average_visibility: 6.6654, dispersion: 3.7333, characteristic_dimension: 5.5974, tortuosity: 1.0457, trap_depth: 0.0, score: 0.3509}
  - name: forest-medium-009
    dim: 2
    family: forest
    tier: medium
    step_limit: 64
    start: {position: [21.991, 18.406], heading: 0.51}
    target: {center: [41.52, 42.936], radius: 2.0}
    obstacles:
      - {center: [17.693, 34.042], radius: 1.949}
      - {center: [42.479, 33.213], radius: 1.245}
      - {center: [41.357, 17.206], radius: 1.405}
      - {center: [34.339, 41.297], radius: 1.573}
      - {center: [23.229, 48.894], radius: 1.661}
      - {center: [25.467, 24.711], radius: 1.623}
      - {center: [37.939, 26.719], radius: 1.157}
      - {center: [30.76, 34.296], radius: 1.127}
      - {center: [17.244, 44.091], radius: 1.508}
    oracle: {waypoints: [[21.991, 18.406], [28.75, 20.75], [41.625, 39.375], [41.52, 42.936]], planned_length: 33.3584, driven_length: 31.9555, optimal_time: 10.6518, step_limit: 64, oracle_steps: 35, min_clearance: 2.917, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.962, average_visibility: 6.6924, dispersion: 3.7481, characteristic_dimension: 8.1679, tortuosity: 1.0639, trap_depth: 0.0454, score: 0.3072}
  - name: forest-medium-010
    dim: 2
    family: forest
    tier: medium
    step_limit: 75
    start: {position: [10.797, 38.124], heading: 0.317}
    target: {center: [41.444, 38.49], radius: 2.0}
    obstacles:
      - {center: [15.598, 19.228], radius: 2.234}
      - {center: [25.946, 47.916], radius: 1.424}
      - {center: [37.753, 23.527], radius: 1.754}
      - {center: [18.566, 41.09], radius: 1.824}
      - {center: [17.464, 27.597], radius: 1.555}
      - {center: [24.576, 30.939], radius: 1.744}
      - {center: [30.744, 40.57], radius: 2.12}
      - {center: [38.985, 49.645], radius: 1.864}
      - {center: [34.342, 33.339], radius: 1.348}
      - {center: [25.984, 18.933], radius: 1.452}
    oracle: {waypoints: [[10.797, 38.124], [18.875, 35.75], [21.125, 36.375], [28.125, 44.625], [30.625, 46.25], [33.25, 45.625], [41.444, 38.49]], planned_length: 38.1195, driven_length: 37.1946, optimal_time: 12.3982, step_limit: 75, oracle_steps: 44, min_clearance: 2.4131, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5005, average_visibility: 6.4215, dispersion: 3.6364, characteristic_dimension: 5.4724, tortuosity: 1.2437, trap_depth: 0.0, score: 0.3877}
  - name: forest-medium-011
    dim: 2
    family: forest
    tier: medium
    step_limit: 73
    start: {position: [35.604, 9.381], heading: 2.416}
    target: {center: [17.256, 36.082], radius: 2.0}
    obstacles:
      - {center: [6.39, 17.12], radius: 1.876}
      - {center: [20.05, 21.11], radius: 2.332}
      - {center: [24.266, 7.824], radius: 2.269}
      - {center: [23.061, 30.38], radius: 1.533}
      - {center: [28.705, 37.499], radius: 1.216}
      - {center: [34.753, 29.026], radius: 1.443}
      - {center: [29.319, 15.851], radius: 2.439}
      - {center: [45.75, 28.766], radius: 1.02}
      - {center: [14.609, 10.686], radius: 1.628}
      - {center: [42.373, 20.142], radius: 2.461}
      - {center: [9.941, 27.557], radius: 1.628}
    oracle: {waypoints: [[35.604, 9.381], [34.875, 18.0], [33.5, 20.125], [24.125, 25.375], [20.125, 26.625], [17.375, 30.125], [17.256, 36.082]], planned_length: 36.5258, driven_length: 36.3977, optimal_time: 12.1326, step_limit: 73, oracle_steps: 42, min_clearance: 2.491, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.9276, average_visibility: 6.5801, dispersion: 3.3649, characteristic_dimension: 5.9309, tortuosity: 1.1274, trap_depth: 0.0598, score: 0.346}
  - name: forest-medium-012
    dim: 2
    family: forest
    tier: medium
    step_limit: 69
    start: {position: [30.447, 39.311], heading: -2.099}
    target: {center: [12.98, 12.071], radius: 2.0}
    obstacles:
      - {center: [38.546, 27.465], radius: 1.864}
      - {center: [1.929, 27.306], radius: 1.324}
      - {center: [19.824, 15.805], radius: 2.432}
      - {center: [15.217, 24.414], radius: 1.928}
      - {center: [7.603, 33.927], radius: 1.996}
      - {center: [30.598, 23.435], radius: 2.251}
      - {center: [8.091, 19.847], radius: 1.518}
      - {center: [25.699, 33.634], radius: 1.677}
      - {center: [38.772, 16.959], radius: 2.38}
      - {center: [17.906, 36.473], radius: 1.45}
      - {center: [24.121, 7.513], radius: 1.269}
      - {center: [32.743, 9.465], radius: 2.322}
    oracle: {waypoints: [[30.447, 39.311], [30.625, 32.0], [30.0, 30.75], [18.625, 21.0], [16.0, 19.625], [12.875, 15.625], [12.98, 12.071]], planned_length: 35.2873, driven_length: 34.1475, optimal_time: 11.3825, step_limit: 69, oracle_steps: 39, min_clearance: 2.3717, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.6777, average_visibility: 6.4878, dispersion: 3.9021, characteristic_dimension: 5.4642, tortuosity: 1.0905, trap_depth: 0.0898, score: 0.3698}
  - name: forest-medium-013
    dim: 2
    family: forest
    tier: medium
    step_limit: 71
    start: {position: [22.46, 39.501], heading: -1.557}
    target: {center: [25.821, 9.277], radius: 2.0}
    obstacles:
      - {center: [43.626, 14.246], radius: 1.366}
      - {center: [22.14, 23.427], radius: 2.086}
      - {center: [11.724, 16.643], radius: 1.59}
      - {center: [3.893, 31.174], radius: 1.307}
      - {center: [12.79, 31.783], radius: 2.475}
      - {center: [32.192, 23.33], radius: 1.133}
      - {center: [43.576, 29.892], radius: 2.458}
      - {center: [26.365, 31.892], radius: 1.637}
      - {center: [27.477, 14.675], radius: 1.466}
      - {center: [7.596, 23.437], radius: 1.444}
      - {center: [34.34, 35.83], radius: 1.454}
      - {center: [34.75, 12.76], radius: 1.153}
      - {center: [7.669, 9.473], radius: 1.579}
    oracle: {waypoints: [[22.46, 39.501], [21.375, 30.625], [22.5, 29.75], [27.25, 25.625], [27.625, 22.75], [26.0, 19.375], [23.125, 17.125], [22.5, 14.625], [23.125, 12.25], [25.821, 9.277]], planned_length: 36.0005, driven_length: 35.303, optimal_time: 11.7677, step_limit: 71, oracle_steps: 47, min_clearance: 2.6523, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5147, average_visibility: 6.4721, dispersion: 3.863, characteristic_dimension: 5.7754, tortuosity: 1.1838, trap_depth: 0.0007, score: 0.3795}
  - name: forest-medium-014
    dim: 2
    family: forest
    tier: medium
    step_limit: 82
    start: {position: [39.55, 34.189], heading: -2.793}
    target: {center: [8.022, 18.027], radius: 2.0}
    obstacles:
      - {center: [33.612, 36.253], radius: 2.133}
      - {center: [31.283, 9.812], radius: 2.456}
      - {center: [28.524, 22.113], radius: 1.156}
      - {center: [10.134, 24.541], radius: 1.945}
      - {center: [19.966, 40.921], radius: 1.472}
      - {center: [18.912, 22.09], radius: 2.155}
      - {center: [26.892, 41.954], radius: 1.008}
      - {center: [15.545, 31.035], radius: 1.685}
      - {center: [16.253, 13.75], radius: 1.36}
      - {center: [4.504, 37.286], radius: 1.018}
      - {center: [31.826, 28.047], radius: 1.045}
      - {center: [43.673, 15.511], radius: 1.018}
      - {center: [40.044, 22.152], radius: 1.793}
    oracle: {waypoints: [[39.55, 34.189], [35.375, 31.375], [30.75, 31.875], [29.75, 32.125], [23.875, 24.875], [24.25, 20.125], [23.5, 18.75], [21.125, 16.875], [19.25, 17.375], [11.125, 18.125], [8.022, 18.027]], planned_length: 42.6107, driven_length: 40.8513, optimal_time: 13.6171, step_limit: 82, oracle_steps: 54, min_clearance: 2.4097, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5091, average_visibility: 6.4168, dispersion: 4.0349, characteristic_dimension: 5.2869, tortuosity: 1.2027, trap_depth: 0.0582, score: 0.3955}
  - name: forest-medium-015
    dim: 2
    family: forest
    tier: medium
    step_limit: 70
    start: {position: [14.567, 31.383], heading: -0.927}
    target: {center: [31.967, 5.028], radius: 2.0}
    obstacles:
      - {center: [15.82, 14.375], radius: 1.663}
      - {center: [3.776, 15.489], radius: 2.282}
      - {center: [16.752, 1.924], radius: 2.497}
      - {center: [28.112, 30.618], radius: 1.081}
      - {center: [23.97, 16.142], radius: 1.77}
      - {center: [35.113, 10.517], radius: 2.102}
      - {center: [11.481, 20.422], radius: 1.059}
      - {center: [45.855, 19.765], radius: 1.707}
      - {center: [35.342, 35.441], radius: 2.14}
      - {center: [26.745, 4.578], radius: 1.74}
      - {center: [31.296, 19.817], radius: 1.308}
      - {center: [20.957, 23.76], radius: 1.812}
      - {center: [37.628, 27.591], radius: 1.028}
    oracle: {waypoints: [[14.567, 31.383], [24.0, 28.125], [27.375, 22.625], [27.0, 19.75], [30.125, 13.125], [29.625, 9.375], [31.967, 5.028]], planned_length: 35.3781, driven_length: 34.7179, optimal_time: 11.5726, step_limit: 70, oracle_steps: 42, min_clearance: 2.2134, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5115, average_visibility: 6.409, dispersion: 4.4895, characteristic_dimension: 5.1542, tortuosity: 1.1202, trap_depth: 0.0, score: 0.3955}
  - name: forest-medium-016
    dim: 2
    family: forest
    tier: medium
    step_limit: 79
    start: {position: [25.703, 39.668], heading: -2.521}
    target: {center: [12.19, 10.104], radius: 2.0}
    obstacles:
      - {center: [25.417, 11.964], radius: 1.268}
      - {center: [9.027, 39.123], radius: 2.001}
      - {center: [4.98, 24.478], radius: 1.169}
      - {center: [34.82, 29.126], radius: 1.993}
      - {center: [20.234, 31.403], radius: 1.844}
      - {center: [2.508, 30.897], radius: 1.074}
      - {center: [32.949, 19.54], radius: 1.337}
      - {center: [16.093, 15.657], radius: 1.707}
      - {center: [14.162, 24.008], radius: 2.085}
      - {center: [8.388, 17.069], radius: 1.302}
      - {center: [31.125, 4.178], radius: 1.865}
      - {center: [23.976, 21.619], radius: 2.351}
    oracle: {waypoints: [[25.703, 39.668], [25.375, 29.875], [24.375, 29.0], [19.125, 24.625], [18.5, 20.875], [18.375, 20.75], [19.125, 19.25], [21.0, 16.75], [21.375, 15.625], [20.875, 13.5], [18.875, 11.25], [12.19, 10.104]], planned_length: 39.9036, driven_length: 39.4922, optimal_time: 13.1641, step_limit: 79, oracle_steps: 51, min_clearance: 2.4686, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.6533, average_visibility: 6.3663, dispersion: 4.1242, characteristic_dimension: 5.8254, tortuosity: 1.2276, trap_depth: 0.0, score: 0.3875}
  - name: forest-medium-017
    dim: 2
    family: forest
    tier: medium
    step_limit: 71
    start: {position: [33.874, 9.294], heading: 1.494}
    target: {center: [32.67, 43.509], radius: 2.0}
    obstacles:
      - {center: [34.14, 27.14], radius: 2.006}
      - {center: [18.83, 15.393], radius: 1.779}
      - {center: [39.268, 38.128], radius: 1.611}
      - {center: [46.958, 30.515], radius: 1.888}
      - {center: [40.354, 16.346], radius: 1.717}
      - {center: [28.39, 15.033], radius: 1.958}
      - {center: [48.636, 13.864], radius: 1.799}
      - {center: [28.909, 38.256], radius: 1.769}
      - {center: [17.83, 34.724], radius: 2.091}
      - {center: [19.767, 23.411], radius: 1.761}
      - {center: [25.952, 28.587], radius: 1.27}
    oracle: {waypoints: [[33.874, 9.294], [39.25, 28.0], [37.875, 30.5], [32.67, 43.509]], planned_length: 36.328, driven_length: 35.3905, optimal_time: 11.7968, step_limit: 71, oracle_steps: 38, min_clearance: 2.3607, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.516, average_visibility: 6.522, dispersion: 3.8776, characteristic_dimension: 6.9815, tortuosity: 1.0611, trap_depth: 0.0022, score: 0.344}
  - name: forest-medium-018
    dim: 2
    family: forest
    tier: medium
    step_limit: 99
    start: {position: [9.966, 44.42], heading: -1.099}
    target: {center: [17.163, 10.063], radius: 2.0}
    obstacles:
      - {center: [4.302, 21.359], radius: 1.638}
      - {center: [17.065, 35.879], radius: 1.541}
      - {center: [27.256, 21.842], radius: 2.35}
      - {center: [8.848, 28.875], radius: 1.841}
      - {center: [11.243, 14.288], radius: 2.087}
      - {center: [16.286, 26.138], radius: 1.395}
      - {center: [22.952, 30.452], radius: 1.54}
      - {center: [30.043, 33.556], radius: 1.286}
      - {center: [28.464, 42.579], radius: 1.309}
      - {center: [32.854, 15.556], radius: 1.016}
      - {center: [19.92, 15.734], radius: 2.208}
    oracle: {waypoints: [[9.966, 44.42], [3.5, 29.375], [3.75, 27.25], [4.875, 26.375], [9.125, 23.25], [8.875, 19.625], [5.75, 15.375], [5.75, 13.125], [6.625, 11.125], [8.5, 9.375], [10.5, 8.75], [17.163, 10.063]], planned_length: 50.0089, driven_length: 49.3102, optimal_time: 16.4367, step_limit: 99, oracle_steps: 65, min_clearance: 2.5777, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5267, average_visibility: 6.4243, dispersion: 3.7426, characteristic_dimension: 5.476, tortuosity: 1.4246, trap_depth: 0.0145, score: 0.4064}
  - name: forest-medium-019
    dim: 2
    family: forest
    tier: medium
    step_limit: 69
    start: {position: [43.76, 8.028], heading: 2.506}
    target: {center: [16.526, 27.532], radius: 2.0}
    obstacles:
      - {center: [40.465, 32.923], radius: 1.244}
      - {center: [11.346, 9.583], radius: 1.468}
      - {center: [22.559, 30.331], radius: 2.45}
      - {center: [29.615, 4.285], radius: 2.037}
      - {center: [28.129, 17.725], radius: 1.214}
      - {center: [41.043, 12.828], radius: 1.051}
      - {center: [44.315, 23.515], radius: 1.683}
      - {center: [17.269, 4.579], radius: 1.131}
      - {center: [36.693, 20.665], radius: 1.566}
      - {center: [30.325, 35.248], radius: 1.051}
      - {center: [19.237, 19.556], radius: 1.29}
      - {center: [23.397, 12.023], radius: 1.604}
    oracle: {waypoints: [[43.76, 8.028], [38.75, 8.875], [32.75, 17.5], [31.875, 20.25], [30.875, 21.375], [16.526, 27.532]], planned_length: 35.593, driven_length: 34.0526, optimal_time: 11.3509, step_limit: 69, oracle_steps: 39, min_clearance: 2.6687, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5013, average_visibility: 6.5824, dispersion: 3.5556, characteristic_dimension: 6.3218, tortuosity: 1.0626, trap_depth: 0.0, score: 0.3465}
  - name: forest-medium-020
    dim: 2
    family: forest
    tier: medium
    step_limit: 68
    start: {position: [40.817, 16.907], heading: 2.231}
    target: {center: [13.73, 33.287], radius: 2.0}
    obstacles:
      - {center: [37.795, 33.105], radius: 2.456}
      - {center: [30.39, 26.545], radius: 1.22}
      - {center: [20.467, 27.603], radius: 1.78}
      - {center: [34.181, 18.481], radius: 2.083}
      - {center: [24.795, 9.375], radius: 2.15}
      - {center: [33.743, 42.494], radius: 1.634}
      - {center: [18.555, 15.788], radius: 2.01}
      - {center: [12.326, 25.973], radius: 1.135}
      - {center: [24.824, 40.536], radius: 1.084}
    oracle: {waypoints: [[40.817, 16.907], [34.25, 28.625], [28.375, 33.375], [13.73, 33.287]], planned_length: 35.633, driven_length: 33.801, optimal_time: 11.267, step_limit: 68, oracle_steps: 36, min_clearance: 2.751, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.825, average_visibility: 6.6565, dispersion: 3.4306, characteristic_dimension: 6.249, tortuosity: 1.1257, trap_depth: 0.0, score: 0.3422}
  - name: forest-medium-021
    dim: 2
    family: forest
    tier: medium
    step_limit: 74
    start: {position: [9.815, 22.236], heading: 0.13}
    target: {center: [42.885, 10.624], radius: 2.0}
    obstacles:
      - {center: [15.804, 10.259], radius: 2.291}
      - {center: [15.513, 0.772], radius: 2.099}
      - {center: [33.983, 23.63], radius: 1.163}
      - {center: [29.162, 34.348], radius: 1.935}
      - {center: [31.214, 15.167], radius: 1.756}
      - {center: [20.811, 18.04], radius: 1.671}
      - {center: [31.504, 4.381], radius: 1.127}
      - {center: [20.064, 35.735], radius: 1.999}
      - {center: [24.897, 27.355], radius: 1.601}
      - {center: [38.493, 29.842], radius: 1.805}
      - {center: [38.305, 11.304], radius: 1.405}
    oracle: {waypoints: [[9.815, 22.236], [21.875, 23.125], [34.0, 19.25], [41.25, 15.25], [43.25, 11.875], [42.885, 10.624]], planned_length: 38.3284, driven_length: 36.6849, optimal_time: 12.2283, step_limit: 74, oracle_steps: 39, min_clearance: 2.8043, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.9814, average_visibility: 6.6166, dispersion: 3.5097, characteristic_dimension: 6.0399, tortuosity: 1.0936, trap_depth: 0.0041, score: 0.339}
  - name: forest-medium-022
    dim: 2
    family: forest
    tier: medium
    step_limit: 79
    start: {position: [41.898, 6.554], heading: 1.698}
    target: {center: [41.199, 42.45], radius: 2.0}
    obstacles:
      - {center: [27.439, 19.541], radius: 1.536}
      - {center: [29.312, 37.818], radius: 2.413}
      - {center: [47.94, 26.513], radius: 1.318}
      - {center: [41.177, 36.269], radius: 2.348}
      - {center: [41.78, 15.888], radius: 2.402}
      - {center: [32.36, 12.772], radius: 2.191}
      - {center: [30.728, 28.055], radius: 1.709}
      - {center: [22.819, 11.37], radius: 2.467}
    oracle: {waypoints: [[41.898, 6.554], [36.875, 14.375], [35.375, 37.125], [36.375, 39.625], [40.625, 42.375], [41.199, 42.45]], planned_length: 40.4281, driven_length: 39.3701, optimal_time: 13.1234, step_limit: 79, oracle_steps: 43, min_clearance: 2.3242, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5432, average_visibility: 6.4728, dispersion: 3.5828, characteristic_dimension: 5.3608, tortuosity: 1.126, trap_depth: 0.0016, score: 0.3718}
  - name: forest-medium-023
    dim: 2
    family: forest
    tier: medium
    step_limit: 68
    start: {position: [41.71, 30.527], heading: 2.306}
    target: {center: [11.943, 44.722], radius: 2.0}
    obstacles:
      - {center: [24.049, 43.233], radius: 2.444}
      - {center: [20.372, 30.821], radius: 2.43}
      - {center: [29.183, 14.534], radius: 2.126}
      - {center: [32.958, 33.434], radius: 1.439}
      - {center: [39.498, 41.527], radius: 1.551}
      - {center: [11.13, 35.903], radius: 1.622}
      - {center: [12.109, 26.856], radius: 1.962}
      - {center: [32.722, 49.658], radius: 1.135}
      - {center: [29.265, 25.703], radius: 1.312}
      - {center: [15.637, 47.253], radius: 1.1}
    oracle: {waypoints: [[41.71, 30.527], [33.875, 38.375], [23.0, 37.375], [21.0, 38.125], [11.943, 44.722]], planned_length: 35.3513, driven_length: 33.7781, optimal_time: 11.2594, step_limit: 68, oracle_steps: 38, min_clearance: 2.6582, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.7009, average_visibility: 6.6096, dispersion: 3.7343, characteristic_dimension: 7.569, tortuosity: 1.072, trap_depth: 0.0004, score: 0.326}
  - name: forest-medium-024
    dim: 2
    family: forest
    tier: medium
    step_limit: 65
    start: {position: [21.909, 42.112], heading: -1.227}
    target: {center: [16.242, 9.901], radius: 2.0}
    obstacles:
      - {center: [32.801, 19.675], radius: 1.577}
      - {center: [25.397, 36.124], radius: 1.547}
      - {center: [12.236, 13.717], radius: 2.038}
      - {center: [14.7, 31.9], radius: 1.613}
      - {center: [25.029, 28.519], radius: 1.45}
      - {center: [16.893, 22.485], radius: 1.473}
      - {center: [6.867, 38.004], radius: 2.14}
      - {center: [34.212, 32.439], radius: 2.378}
      - {center: [26.017, 10.319], radius: 1.602}
      - {center: [7.637, 22.208], radius: 2.364}
    oracle: {waypoints: [[21.909, 42.112], [20.875, 31.625], [21.5, 20.5], [16.242, 9.901]], planned_length: 33.5119, driven_length: 32.255, optimal_time: 10.7517, step_limit: 65, oracle_steps: 34, min_clearance: 2.5289, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5128, average_visibility: 6.5697, dispersion: 3.6618, characteristic_dimension: 7.5043, tortuosity: 1.0247, trap_depth: 0.0052, score: 0.3251}
  - name: forest-medium-025
    dim: 2
    family: forest
    tier: medium
    step_limit: 81
    start: {position: [36.488, 31.219], heading: -3.036}
    target: {center: [5.885, 38.626], radius: 2.0}
    obstacles:
      - {center: [19.027, 38.701], radius: 1.089}
      - {center: [28.045, 40.321], radius: 2.286}
      - {center: [25.582, 14.972], radius: 1.856}
      - {center: [10.244, 22.755], radius: 2.334}
      - {center: [18.822, 30.187], radius: 2.121}
      - {center: [35.48, 48.601], radius: 1.618}
      - {center: [11.198, 34.966], radius: 1.272}
      - {center: [29.579, 31.264], radius: 2.274}
      - {center: [16.039, 16.641], radius: 1.568}
    oracle: {waypoints: [[36.488, 31.219], [33.25, 26.75], [30.375, 25.5], [27.5, 25.875], [25.625, 27.0], [24.0, 32.125], [23.375, 33.5], [21.25, 35.0], [17.375, 35.0], [12.75, 39.5], [10.125, 39.625], [5.885, 38.626]], planned_length: 40.5396, driven_length: 40.1533, optimal_time: 13.3844, step_limit: 81, oracle_steps: 53, min_clearance: 2.2782, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.6129, average_visibility: 6.4334, dispersion: 3.9024, characteristic_dimension: 5.3171, tortuosity: 1.2875, trap_depth: 0.0317, score: 0.3973}
  - name: forest-medium-026
    dim: 2
    family: forest
    tier: medium
    step_limit: 71
    start: {position: [10.224, 30.531], heading: -0.915}
    target: {center: [36.791, 10.097], radius: 2.0}
    obstacles:
      - {center: [6.977, 8.952], radius: 1.894}
      - {center: [33.554, 16.152], radius: 1.421}
      - {center: [16.665, 9.785], radius: 1.409}
      - {center: [18.888, 20.83], radius: 1.741}
      - {center: [43.222, 22.057], radius: 2.47}
      - {center: [31.389, 26.775], radius: 1.829}
      - {center: [25.915, 35.67], radius: 1.246}
      - {center: [21.632, 0.158], radius: 1.32}
      - {center: [40.161, 30.701], radius: 1.066}
      - {center: [33.282, 37.017], radius: 1.122}
      - {center: [25.381, 9.728], radius: 2.225}
      - {center: [6.125, 17.275], radius: 1.824}
      - {center: [16.834, 28.82], radius: 1.228}
    oracle: {waypoints: [[10.224, 30.531], [14.375, 24.875], [20.5, 25.375], [21.5, 25.375], [28.625, 15.875], [29.0, 14.25], [31.875, 11.5], [36.791, 10.097]], planned_length: 36.7946, driven_length: 35.4131, optimal_time: 11.8044, step_limit: 71, oracle_steps: 45, min_clearance: 2.4151, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.505, average_visibility: 6.5645, dispersion: 3.396, characteristic_dimension: 5.4363, tortuosity: 1.0978, trap_depth: 0.0, score: 0.3619}
  - name: forest-medium-027
    dim: 2
    family: forest
    tier: medium
    step_limit: 79
    start: {position: [32.94, 32.463], heading: -2.448}
    target: {center: [6.686, 9.999], radius: 2.0}
    obstacles:
      - {center: [31.491, 9.583], radius: 1.893}
      - {center: [13.839, 30.357], radius: 1.115}
      - {center: [27.027, 31.383], radius: 1.275}
      - {center: [11.684, 16.149], radius: 2.061}
      - {center: [20.472, 21.391], radius: 2.081}
      - {center: [12.601, 8.459], radius: 1.03}
      - {center: [21.402, 38.96], radius: 1.041}
      - {center: [20.751, 2.152], radius: 2.204}
      - {center: [30.646, 19.399], radius: 1.598}
      - {center: [4.087, 33.593], radius: 1.535}
      - {center: [3.156, 21.8], radius: 2.285}
      - {center: [13.688, 40.914], radius: 1.771}
      - {center: [39.787, 17.564], radius: 2.399}
    oracle: {waypoints: [[32.94, 32.463], [30.625, 28.25], [27.125, 26.125], [19.375, 26.875], [17.125, 25.875], [8.625, 20.625], [6.125, 16.75], [6.686, 9.999]], planned_length: 40.5265, driven_length: 39.3918, optimal_time: 13.1306, step_limit: 79, oracle_steps: 45, min_clearance: 2.4844, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.9367, average_visibility: 6.5377, dispersion: 4.122, characteristic_dimension: 6.1696, tortuosity: 1.1729, trap_depth: 0.0473, score: 0.3643}
  - name: forest-medium-028
    dim: 2
    family: forest
    tier: medium
    step_limit: 66
    start: {position: [15.218, 26.968], heading: 0.897}
    target: {center: [41.439, 43.612], radius: 2.0}
    obstacles:
      - {center: [44.226, 29.38], radius: 1.503}
      - {center: [22.933, 42.607], radius: 1.197}
      - {center: [14.051, 41.872], radius: 1.71}
      - {center: [25.208, 29.097], radius: 1.8}
      - {center: [34.377, 40.196], radius: 2.027}
      - {center: [32.008, 15.752], radius: 2.125}
      - {center: [39.833, 20.314], radius: 1.6}
      - {center: [32.857, 31.217], radius: 1.461}
      - {center: [18.625, 34.738], radius: 1.179}
    oracle: {waypoints: [[15.218, 26.968], [26.625, 35.625], [36.375, 35.0], [38.25, 36.25], [41.375, 42.625], [41.439, 43.612]], planned_length: 34.4323, driven_length: 32.8861, optimal_time: 10.962, step_limit: 66, oracle_steps: 38, min_clearance: 2.2996, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5409, average_visibility: 6.5097, dispersion: 3.8561, characteristic_dimension: 5.7402, tortuosity: 1.1087, trap_depth: 0.0, score: 0.3686}
  - name: forest-medium-029
    dim: 2
    family: forest
    tier: medium
    step_limit: 65
    start: {position: [5.047, 20.317], heading: 0.682}
    target: {center: [27.988, 43.252], radius: 2.0}
    obstacles:
      - {center: [21.218, 46.039], radius: 1.797}
      - {center: [22.091, 17.721], radius: 1.621}
      - {center: [8.055, 25.289], radius: 1.2}
      - {center: [8.842, 47.003], radius: 2.145}
      - {center: [38.827, 27.176], radius: 1.038}
      - {center: [25.324, 33.723], radius: 1.543}
      - {center: [27.311, 23.963], radius: 1.474}
      - {center: [9.405, 34.047], radius: 1.907}
      - {center: [0.526, 43.694], radius: 2.098}
      - {center: [14.483, 41.436], radius: 1.078}
      - {center: [19.274, 27.068], radius: 1.003}
    oracle: {waypoints: [[5.047, 20.317], [10.25, 21.125], [14.75, 27.625], [15.625, 29.75], [22.25, 37.75], [27.988, 43.252]], planned_length: 33.8058, driven_length: 32.0065, optimal_time: 10.6688, step_limit: 65, oracle_steps: 36, min_clearance: 2.8984, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.9749, average_visibility: 6.7221, dispersion: 3.3869, characteristic_dimension: 9.7467, tortuosity: 1.0421, trap_depth: 0.0023, score: 0.2704}
  - name: forest-medium-030
    dim: 2
    family: forest
    tier: medium
    step_limit: 74
    start: {position: [10.116, 36.197], heading: -1.006}
    target: {center: [34.062, 11.427], radius: 2.0}
    obstacles:
      - {center: [24.446, 9.999], radius: 1.068}
      - {center: [27.513, 44.012], radius: 1.288}
      - {center: [19.129, 21.897], radius: 1.158}
      - {center: [17.418, 32.308], radius: 2.056}
      - {center: [34.492, 26.924], radius: 1.655}
      - {center: [16.277, 13.607], radius: 1.487}
      - {center: [7.965, 13.629], radius: 1.644}
      - {center: [16.343, 1.475], radius: 1.934}
      - {center: [8.278, 21.355], radius: 1.378}
      - {center: [27.561, 20.954], radius: 2.371}
      - {center: [0.362, 17.573], radius: 2.359}
      - {center: [38.113, 18.62], radius: 1.329}
      - {center: [30.491, 36.21], radius: 2.087}
    oracle: {waypoints: [[10.116, 36.197], [15.125, 19.5], [22.75, 14.25], [25.375, 14.5], [34.062, 11.427]], planned_length: 38.5411, driven_length: 36.8601, optimal_time: 12.2867, step_limit: 74, oracle_steps: 41, min_clearance: 2.5946, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.7144, average_visibility: 6.6583, dispersion: 3.7949, characteristic_dimension: 6.1721, tortuosity: 1.1187, trap_depth: 0.0, score: 0.3533}
  - name: forest-medium-031
    dim: 2
    family: forest
    tier: medium
    step_limit: 65
    start: {position: [10.651, 8.018], heading: 0.092}
    target: {center: [42.282, 16.581], radius: 2.0}
    obstacles:
      - {center: [31.815, 6.696], radius: 1.703}
      - {center: [36.21, 20.303], radius: 2.348}
      - {center: [18.709, 5.829], radius: 1.41}
      - {center: [29.604, 28.189], radius: 2.376}
      - {center: [13.9, 29.321], radius: 1.331}
      - {center: [15.149, 20.815], radius: 1.506}
      - {center: [43.052, 2.152], radius: 1.429}
      - {center: [27.04, 14.097], radius: 1.943}
      - {center: [18.585, 13.689], radius: 1.305}
    oracle: {waypoints: [[10.651, 8.018], [18.0, 9.75], [28.375, 9.625], [28.625, 9.75], [39.875, 15.875], [42.282, 16.581]], planned_length: 33.5233, driven_length: 32.345, optimal_time: 10.7817, step_limit: 65, oracle_steps: 34, min_clearance: 2.0907, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5038, average_visibility: 6.4103, dispersion: 4.1029, characteristic_dimension: 5.1478, tortuosity: 1.023, trap_depth: 0.0741, score: 0.3754}
  - name: forest-medium-032
    dim: 2
    family: forest
    tier: medium
    step_limit: 68
    start: {position: [27.061, 30.894], heading: -1.993}
    target: {center: [6.448, 5.321], radius: 2.0}
    obstacles:
      - {center: [29.738, 4.481], radius: 2.026}
      - {center: [20.81, 3.631], radius: 1.843}
      - {center: [19.267, 23.476], radius: 1.799}
      - {center: [14.084, 30.093], radius: 1.724}
      - {center: [15.002, 16.266], radius: 1.104}
      - {center: [29.543, 14.291], radius: 1.344}
      - {center: [37.934, 13.161], radius: 1.831}
      - {center: [7.248, 14.324], radius: 1.267}
      - {center: [29.737, 22.83], radius: 1.063}
      - {center: [3.86, 29.348], radius: 2.209}
      - {center: [12.705, 5.995], radius: 1.601}
    oracle: {waypoints: [[27.061, 30.894], [23.5, 20.25], [18.25, 13.75], [9.25, 9.75], [6.448, 5.321]], planned_length: 34.669, driven_length: 33.6143, optimal_time: 11.2048, step_limit: 68, oracle_steps: 36, min_clearance: 2.7109, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5151, average_visibility: 6.6191, dispersion: 3.8714, characteristic_dimension: 7.5963, tortuosity: 1.0555, trap_depth: 0.0, score: 0.3314}
  - name: forest-medium-033
    dim: 2
    family: forest
    tier: medium
    step_limit: 67
    start: {position: [9.856, 10.889], heading: 1.655}
    target: {center: [10.881, 42.654], radius: 2.0}
    obstacles:
      - {center: [17.326, 25.404], radius: 1.628}
      - {center: [2.558, 30.209], radius: 2.081}
      - {center: [11.993, 31.414], radius: 1.138}
      - {center: [29.017, 14.39], radius: 1.096}
      - {center: [10.193, 18.907], radius: 2.287}
      - {center: [0.084, 39.54], radius: 2.003}
      - {center: [22.626, 32.63], radius: 1.13}
      - {center: [30.055, 24.369], radius: 1.702}
      - {center: [17.834, 39.348], radius: 2.242}
      - {center: [20.659, 14.94], radius: 1.781}
    oracle: {waypoints: [[9.856, 10.889], [4.875, 16.5], [4.375, 18.625], [4.625, 20.5], [10.881, 42.654]], planned_length: 34.5979, driven_length: 33.3227, optimal_time: 11.1076, step_limit: 67, oracle_steps: 36, min_clearance: 2.7124, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.547, average_visibility: 6.4971, dispersion: 3.7429, characteristic_dimension: 6.4545, tortuosity: 1.0886, trap_depth: 0.0044, score: 0.3529}
  - name: forest-medium-034
    dim: 2
    family: forest
    tier: medium
    step_limit: 70
    start: {position: [7.965, 17.127], heading: -0.153}
    target: {center: [41.211, 25.019], radius: 2.0}
    obstacles:
      - {center: [9.177, 34.0], radius: 1.623}
      - {center: [26.297, 33.79], radius: 1.618}
      - {center: [15.882, 28.5], radius: 1.635}
      - {center: [27.412, 8.952], radius: 1.296}
      - {center: [34.449, 4.492], radius: 2.319}
      - {center: [16.75, 0.703], radius: 2.483}
      - {center: [19.286, 21.132], radius: 1.099}
      - {center: [13.829, 11.439], radius: 2.204}
      - {center: [17.049, 37.563], radius: 2.486}
      - {center: [36.962, 32.932], radius: 1.552}
      - {center: [31.519, 23.085], radius: 2.037}
      - {center: [41.384, 15.158], radius: 2.189}
    oracle: {waypoints: [[7.965, 17.127], [20.25, 16.625], [33.5, 17.875], [35.75, 19.5], [41.211, 25.019]], planned_length: 36.1437, driven_length: 34.5294, optimal_time: 11.5098, step_limit: 70, oracle_steps: 36, min_clearance: 3.1817, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.2409, average_visibility: 6.6906, dispersion: 2.8904, characteristic_dimension: 8.0243, tortuosity: 1.0578, trap_depth: 0.0046, score: 0.2812}
  - name: forest-medium-035
    dim: 2
    family: forest
    tier: medium
    step_limit: 70
    start: {position: [10.389, 21.497], heading: 0.265}
    target: {center: [43.203, 28.905], radius: 2.0}
    obstacles:
      - {center: [32.22, 10.696], radius: 1.796}
      - {center: [29.833, 32.649], radius: 1.953}
      - {center: [35.577, 41.089], radius: 1.412}
      - {center: [20.02, 19.123], radius: 2.467}
      - {center: [17.944, 33.541], radius: 1.698}
      - {center: [19.617, 5.133], radius: 1.305}
      - {center: [38.2, 26.064], radius: 2.356}
      - {center: [13.277, 41.372], radius: 1.443}
      - {center: [23.286, 43.242], radius: 1.753}
      - {center: [42.533, 8.612], radius: 1.937}
    oracle: {waypoints: [[10.389, 21.497], [34.0, 29.25], [36.0, 31.5], [39.0, 31.875], [41.75, 30.75], [43.203, 28.905]], planned_length: 36.2047, driven_length: 34.9702, optimal_time: 11.6567, step_limit: 70, oracle_steps: 39, min_clearance: 2.5614, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5764, average_visibility: 6.5549, dispersion: 2.6438, characteristic_dimension: 6.4563, tortuosity: 1.0762, trap_depth: 0.0, score: 0.3258}
  - name: forest-medium-036
    dim: 2
    family: forest
    tier: medium
    step_limit: 69
    start: {position: [28.834, 6.143], heading: 2.354}
    target: {center: [18.351, 39.182], radius: 2.0}
    obstacles:
      - {center: [37.51, 29.229], radius: 1.731}
      - {center: [23.529, 13.416], radius: 2.228}
      - {center: [1.376, 26.942], radius: 2.496}
      - {center: [26.213, 36.789], radius: 2.191}
      - {center: [11.941, 5.8], radius: 2.298}
      - {center: [42.314, 15.292], radius: 1.858}
      - {center: [12.07, 17.492], radius: 2.465}
      - {center: [27.367, 26.472], radius: 1.86}
      - {center: [14.542, 30.834], radius: 2.193}
      - {center: [37.154, 42.048], radius: 1.971}
      - {center: [34.304, 19.556], radius: 1.216}
    oracle: {waypoints: [[28.834, 6.143], [28.75, 13.75], [18.125, 35.375], [18.351, 39.182]], planned_length: 35.5154, driven_length: 34.2146, optimal_time: 11.4049, step_limit: 69, oracle_steps: 37, min_clearance: 2.3677, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5089, average_visibility: 6.5832, dispersion: 3.3611, characteristic_dimension: 8.805, tortuosity: 1.0246, trap_depth: 0.0597, score: 0.3002}
  - name: forest-medium-037
    dim: 2
    family: forest
    tier: medium
    step_limit: 69
    start: {position: [36.347, 9.016], heading: 1.707}
    target: {center: [35.148, 43.505], radius: 2.0}
    obstacles:
      - {center: [39.024, 37.751], radius: 2.167}
      - {center: [20.423, 40.416], radius: 1.888}
      - {center: [18.251, 29.091], radius: 1.676}
      - {center: [39.33, 25.794], radius: 2.098}
      - {center: [42.489, 13.456], radius: 1.897}
      - {center: [47.22, 30.778], radius: 1.464}
      - {center: [28.556, 29.255], radius: 1.115}
      - {center: [25.256, 15.801], radius: 1.067}
      - {center: [19.84, 20.967], radius: 1.784}
      - {center: [30.471, 20.192], radius: 1.196}
    oracle: {waypoints: [[36.347, 9.016], [33.75, 26.625], [33.375, 38.25], [35.148, 43.505]], planned_length: 34.9766, driven_length: 34.0118, optimal_time: 11.3373, step_limit: 69, oracle_steps: 35, min_clearance: 2.9744, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.9872, average_visibility: 6.6514, dispersion: 3.5603, characteristic_dimension: 7.5727, tortuosity: 1.0135, trap_depth: 0.0, score: 0.3037}
  - name: forest-medium-038
    dim: 2
    family: forest
    tier: medium
    step_limit: 79
    start: {position: [21.036, 36.293], heading: -1.55}
    target: {center: [36.337, 8.046], radius: 2.0}
    obstacles:
      - {center: [17.86, 6.595], radius: 2.496}
      - {center: [40.118, 27.05], radius: 1.236}
      - {center: [25.654, 21.079], radius: 1.082}
      - {center: [17.324, 27.244], radius: 1.7}
      - {center: [36.812, 19.582], radius: 1.385}
      - {center: [25.877, 29.586], radius: 2.194}
      - {center: [36.173, 39.758], radius: 1.295}
      - {center: [49.237, 17.847], radius: 2.056}
      - {center: [8.522, 22.767], radius: 1.377}
      - {center: [22.223, 14.871], radius: 1.253}
      - {center: [32.39, 13.706], radius: 1.417}
    oracle: {waypoints: [[21.036, 36.293], [28.25, 34.375], [38.25, 23.5], [40.375, 22.625], [41.375, 21.375], [41.625, 18.625], [36.337, 8.046]], planned_length: 40.7257, driven_length: 39.3793, optimal_time: 13.1264, step_limit: 79, oracle_steps: 48, min_clearance: 2.3364, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5432, average_visibility: 6.6266, dispersion: 3.0488, characteristic_dimension: 5.5516, tortuosity: 1.2677, trap_depth: 0.1112, score: 0.3733}
  - name: forest-medium-039
    dim: 2
    family: forest
    tier: medium
    step_limit: 79
    start: {position: [33.13, 10.221], heading: 2.534}
    target: {center: [14.425, 39.273], radius: 2.0}
    obstacles:
      - {center: [16.913, 32.161], radius: 1.802}
      - {center: [36.515, 22.741], radius: 1.026}
      - {center: [29.163, 14.386], radius: 1.516}
      - {center: [35.12, 34.227], radius: 2.262}
      - {center: [44.199, 28.371], radius: 2.035}
      - {center: [26.764, 42.434], radius: 1.713}
      - {center: [28.395, 25.408], radius: 2.333}
      - {center: [13.637, 14.52], radius: 1.304}
      - {center: [13.138, 23.746], radius: 1.377}
      - {center: [6.5, 29.715], radius: 1.553}
      - {center: [5.801, 18.349], radius: 1.688}
      - {center: [20.946, 19.238], radius: 1.826}
      - {center: [17.787, 6.051], radius: 2.313}
    oracle: {waypoints: [[33.13, 10.221], [34.125, 15.125], [33.375, 17.125], [29.25, 19.625], [26.375, 19.875], [23.75, 23.0], [21.75, 29.875], [22.0, 33.75], [20.75, 35.875], [14.625, 39.375], [14.425, 39.273]], planned_length: 39.7179, driven_length: 39.0104, optimal_time: 13.0035, step_limit: 79, oracle_steps: 50, min_clearance: 2.5244, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.7422, average_visibility: 6.4809, dispersion: 3.6625, characteristic_dimension: 5.5777, tortuosity: 1.1495, trap_depth: 0.0, score: 0.367}
  - name: forest-medium-040
    dim: 2
    family: forest
    tier: medium
    step_limit: 77
    start: {position: [11.291, 8.816], heading: 0.675}
    target: {center: [34.775, 32.759], radius: 2.0}
    obstacles:
      - {center: [39.118, 12.975], radius: 1.035}
      - {center: [18.263, 10.807], radius: 1.794}
      - {center: [24.55, 35.094], radius: 1.323}
      - {center: [15.662, 32.984], radius: 2.26}
      - {center: [30.99, 7.07], radius: 1.809}
      - {center: [9.653, 26.948], radius: 1.028}
      - {center: [24.235, 19.115], radius: 1.119}
      - {center: [19.812, 25.303], radius: 1.475}
      - {center: [38.005, 26.164], radius: 1.604}
      - {center: [18.949, 44.009], radius: 2.159}
      - {center: [33.328, 17.873], radius: 1.123}
      - {center: [5.229, 20.548], radius: 1.001}
      - {center: [27.937, 27.381], radius: 2.086}
    oracle: {waypoints: [[11.291, 8.816], [14.875, 14.875], [17.625, 16.125], [25.375, 14.625], [25.75, 15.375], [33.625, 23.5], [33.375, 28.125], [34.775, 32.759]], planned_length: 39.5805, driven_length: 38.0901, optimal_time: 12.6967, step_limit: 77, oracle_steps: 49, min_clearance: 2.6293, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5718, average_visibility: 6.5215, dispersion: 3.9375, characteristic_dimension: 6.5862, tortuosity: 1.1802, trap_depth: 0.01, score: 0.3656}
  - name: forest-medium-041
    dim: 2
    family: forest
    tier: medium
    step_limit: 74
    start: {position: [11.639, 23.526], heading: 0.006}
    target: {center: [43.894, 27.131], radius: 2.0}
    obstacles:
      - {center: [27.244, 36.502], radius: 1.956}
      - {center: [29.447, 11.221], radius: 1.976}
      - {center: [35.186, 43.618], radius: 1.489}
      - {center: [43.752, 9.061], radius: 2.193}
      - {center: [42.785, 18.877], radius: 1.624}
      - {center: [29.951, 28.114], radius: 1.408}
      - {center: [19.189, 12.342], radius: 2.156}
      - {center: [14.726, 37.809], radius: 2.076}
      - {center: [27.553, 20.37], radius: 1.487}
      - {center: [18.662, 29.338], radius: 1.52}
      - {center: [37.326, 28.553], radius: 1.343}
      - {center: [39.126, 36.402], radius: 1.136}
    oracle: {waypoints: [[11.639, 23.526], [19.875, 25.0], [28.125, 31.875], [31.25, 32.875], [36.75, 32.875], [40.5, 32.125], [43.894, 27.131]], planned_length: 37.7495, driven_length: 36.8853, optimal_time: 12.2951, step_limit: 74, oracle_steps: 41, min_clearance: 2.3303, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5893, average_visibility: 6.4996, dispersion: 3.9211, characteristic_dimension: 5.5032, tortuosity: 1.1631, trap_depth: 0.002, score: 0.3794}
  - name: forest-medium-042
    dim: 2
    family: forest
    tier: medium
    step_limit: 67
    start: {position: [15.514, 12.765], heading: 1.784}
    target: {center: [17.409, 43.597], radius: 2.0}
    obstacles:
      - {center: [10.321, 19.759], radius: 2.193}
      - {center: [24.83, 18.018], radius: 1.935}
      - {center: [31.017, 39.808], radius: 2.043}
      - {center: [19.384, 36.871], radius: 2.464}
      - {center: [29.415, 24.884], radius: 1.316}
      - {center: [8.505, 36.609], radius: 1.409}
      - {center: [15.735, 29.303], radius: 1.42}
      - {center: [33.067, 17.645], radius: 1.232}
      - {center: [23.123, 28.686], radius: 1.204}
    oracle: {waypoints: [[15.514, 12.765], [14.875, 24.375], [11.375, 27.0], [10.75, 29.625], [14.125, 39.75], [17.409, 43.597]], planned_length: 34.4317, driven_length: 33.3167, optimal_time: 11.1056, step_limit: 67, oracle_steps: 40, min_clearance: 2.6648, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.6079, average_visibility: 6.504, dispersion: 3.6403, characteristic_dimension: 7.0155, tortuosity: 1.1146, trap_depth: 0.0014, score: 0.3437}
  - name: forest-medium-043
    dim: 2
    family: forest
    tier: medium
    step_limit: 73
    start: {position: [42.922, 20.527], heading: 2.238}
    target: {center: [15.413, 35.334], radius: 2.0}
    obstacles:
      - {center: [12.924, 21.369], radius: 1.091}
      - {center: [28.261, 15.599], radius: 1.643}
      - {center: [21.036, 40.492], radius: 1.677}
      - {center: [24.989, 30.679], radius: 2.166}
      - {center: [30.165, 45.93], radius: 1.58}
      - {center: [30.364, 5.96], radius: 2.148}
      - {center: [38.008, 25.097], radius: 1.025}
      - {center: [22.82, 22.185], radius: 1.826}
      - {center: [39.108, 34.596], radius: 1.392}
      - {center: [16.189, 28.246], radius: 1.951}
      - {center: [38.486, 42.053], radius: 1.014}
      - {center: [18.717, 11.574], radius: 1.149}
      - {center: [35.829, 16.312], radius: 1.344}
      - {center: [32.225, 38.178], radius: 1.467}
    oracle: {waypoints: [[42.922, 20.527], [35.625, 21.25], [30.375, 28.875], [30.375, 32.5], [28.375, 35.125], [26.625, 36.125], [15.413, 35.334]], planned_length: 36.7709, driven_length: 36.0133, optimal_time: 12.0044, step_limit: 73, oracle_steps: 45, min_clearance: 2.8992, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.0401, average_visibility: 6.5405, dispersion: 4.0134, characteristic_dimension: 6.7387, tortuosity: 1.177, trap_depth: 0.0, score: 0.3496}
  - name: forest-medium-044
    dim: 2
    family: forest
    tier: medium
    step_limit: 82
    start: {position: [34.258, 43.71], heading: -2.832}
    target: {center: [8.602, 18.594], radius: 2.0}
    obstacles:
      - {center: [5.743, 25.742], radius: 2.109}
      - {center: [3.774, 37.909], radius: 1.479}
      - {center: [39.581, 30.623], radius: 2.246}
      - {center: [33.685, 24.508], radius: 1.637}
      - {center: [18.384, 30.398], radius: 1.723}
      - {center: [22.37, 20.546], radius: 1.22}
      - {center: [26.118, 13.258], radius: 1.156}
      - {center: [27.259, 33.016], radius: 2.269}
      - {center: [27.479, 43.173], radius: 1.93}
      - {center: [17.144, 13.013], radius: 2.171}
      - {center: [12.025, 45.525], radius: 2.19}
      - {center: [19.128, 40.069], radius: 1.317}
    oracle: {waypoints: [[34.258, 43.71], [29.5, 38.25], [25.25, 38.25], [23.25, 37.25], [22.25, 35.25], [22.75, 29.5], [23.375, 28.75], [22.25, 26.875], [11.625, 18.625], [8.602, 18.594]], planned_length: 41.374, driven_length: 40.9897, optimal_time: 13.6632, step_limit: 82, oracle_steps: 52, min_clearance: 2.4333, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5281, average_visibility: 6.4448, dispersion: 4.1078, characteristic_dimension: 5.3376, tortuosity: 1.1524, trap_depth: 0.0, score: 0.3876}
  - name: forest-medium-045
    dim: 2
    family: forest
    tier: medium
    step_limit: 71
    start: {position: [40.153, 31.932], heading: -2.756}
    target: {center: [5.739, 28.956], radius: 2.0}
    obstacles:
      - {center: [16.702, 32.357], radius: 2.435}
      - {center: [9.52, 23.532], radius: 1.322}
      - {center: [16.791, 12.672], radius: 1.392}
      - {center: [31.19, 41.622], radius: 1.533}
      - {center: [6.57, 42.63], radius: 1.857}
      - {center: [20.26, 19.092], radius: 1.073}
      - {center: [17.154, 46.914], radius: 1.709}
      - {center: [36.421, 14.185], radius: 2.243}
      - {center: [26.078, 34.218], radius: 2.321}
      - {center: [31.867, 26.549], radius: 2.041}
      - {center: [26.575, 12.995], radius: 2.382}
    oracle: {waypoints: [[40.153, 31.932], [31.375, 31.625], [26.25, 28.375], [16.875, 26.375], [15.125, 26.625], [5.739, 28.956]], planned_length: 35.8768, driven_length: 35.2518, optimal_time: 11.7506, step_limit: 71, oracle_steps: 38, min_clearance: 2.4194, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5109, average_visibility: 6.511, dispersion: 3.6, characteristic_dimension: 5.3618, tortuosity: 1.0386, trap_depth: 0.0, score: 0.3598}
  - name: forest-medium-046
    dim: 2
    family: forest
    tier: medium
    step_limit: 67
    start: {position: [8.758, 32.427], heading: 0.078}
    target: {center: [41.799, 41.028], radius: 2.0}
    obstacles:
      - {center: [34.613, 34.411], radius: 1.532}
      - {center: [40.681, 21.43], radius: 1.216}
      - {center: [11.99, 38.664], radius: 1.611}
      - {center: [29.395, 44.345], radius: 1.766}
      - {center: [19.238, 15.472], radius: 2.001}
      - {center: [14.683, 27.478], radius: 2.034}
      - {center: [22.534, 33.569], radius: 2.348}
      - {center: [34.016, 25.164], radius: 1.809}
      - {center: [26.253, 20.678], radius: 1.709}
    oracle: {waypoints: [[8.758, 32.427], [24.375, 39.875], [31.25, 39.375], [41.799, 41.028]], planned_length: 34.873, driven_length: 33.2431, optimal_time: 11.081, step_limit: 67, oracle_steps: 35, min_clearance: 2.4466, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5514, average_visibility: 6.5585, dispersion: 3.7305, characteristic_dimension: 7.7917, tortuosity: 1.0214, trap_depth: 0.0, score: 0.3206}
  - name: forest-medium-047
    dim: 2
    family: forest
    tier: medium
    step_limit: 71
    start: {position: [34.903, 42.514], heading: -2.047}
    target: {center: [34.985, 7.788], radius: 2.0}
    obstacles:
      - {center: [34.173, 35.694], radius: 1.199}
      - {center: [30.412, 16.909], radius: 2.023}
      - {center: [21.807, 22.487], radius: 1.355}
      - {center: [47.825, 23.747], radius: 2.365}
      - {center: [47.362, 14.122], radius: 2.098}
      - {center: [40.169, 18.868], radius: 1.099}
      - {center: [32.0, 26.205], radius: 1.984}
      - {center: [20.387, 31.277], radius: 1.875}
      - {center: [15.637, 10.284], radius: 1.776}
    oracle: {waypoints: [[34.903, 42.514], [38.75, 36.875], [38.625, 34.125], [34.985, 7.788]], planned_length: 36.1664, driven_length: 35.2097, optimal_time: 11.7366, step_limit: 71, oracle_steps: 39, min_clearance: 2.4742, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5194, average_visibility: 6.6887, dispersion: 3.0411, characteristic_dimension: 7.3211, tortuosity: 1.0415, trap_depth: 0.0001, score: 0.3144}
  - name: forest-medium-048
    dim: 2
    family: forest
    tier: medium
    step_limit: 61
    start: {position: [36.952, 22.582], heading: -2.631}
    target: {center: [5.543, 18.527], radius: 2.0}
    obstacles:
      - {center: [14.842, 32.12], radius: 2.194}
      - {center: [16.433, 15.935], radius: 2.431}
      - {center: [30.758, 32.795], radius: 1.468}
      - {center: [16.1, 5.488], radius: 2.118}
      - {center: [24.351, 25.666], radius: 1.857}
      - {center: [33.681, 15.055], radius: 1.342}
      - {center: [5.885, 32.074], radius: 1.49}
      - {center: [34.121, 5.776], radius: 1.974}
      - {center: [24.922, 40.748], radius: 1.279}
      - {center: [7.598, 23.535], radius: 1.235}
      - {center: [26.741, 10.185], radius: 1.243}
      - {center: [24.783, 0.868], radius: 1.154}
    oracle: {waypoints: [[36.952, 22.582], [20.375, 20.875], [14.75, 21.625], [5.543, 18.527]], planned_length: 32.0537, driven_length: 30.4838, optimal_time: 10.1613, step_limit: 61, oracle_steps: 32, min_clearance: 2.5101, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5017, average_visibility: 6.6128, dispersion: 3.1538, characteristic_dimension: 8.0627, tortuosity: 1.0121, trap_depth: 0.0, score: 0.3032}
  - name: forest-medium-049
    dim: 2
    family: forest
    tier: medium
    step_limit: 73
    start: {position: [12.342, 24.087], heading: -0.104}
    target: {center: [39.921, 5.569], radius: 2.0}
    obstacles:
      - {center: [15.119, 13.909], radius: 1.339}
      - {center: [36.322, 28.08], radius: 1.645}
      - {center: [12.223, 4.538], radius: 1.558}
      - {center: [21.487, 6.588], radius: 1.48}
      - {center: [40.004, 16.109], radius: 1.335}
      - {center: [27.672, 29.711], radius: 1.697}
      - {center: [46.248, 21.761], radius: 2.477}
      - {center: [25.09, 15.783], radius: 1.902}
      - {center: [30.643, 7.456], radius: 1.977}
      - {center: [18.881, 21.319], radius: 1.629}
    oracle: {waypoints: [[12.342, 24.087], [15.0, 19.25], [18.875, 15.75], [22.125, 11.375], [27.375, 11.375], [29.75, 12.875], [32.5, 12.625], [34.25, 11.625], [39.921, 5.569]], planned_length: 37.3235, driven_length: 36.2534, optimal_time: 12.0845, step_limit: 73, oracle_steps: 45, min_clearance: 2.2088, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.506, average_visibility: 6.403, dispersion: 4.4238, characteristic_dimension: 5.3938, tortuosity: 1.1236, trap_depth: 0.0659, score: 0.3929}
