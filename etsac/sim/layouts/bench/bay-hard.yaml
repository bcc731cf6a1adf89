layouts:
  - name: bay-hard-000
    dim: 2
    family: bay
    tier: hard
    step_limit: 84
    start: {position: [20.012, 8.995], heading: 1.599}
    target: {center: [27.52, 30.471], radius: 2.0}
    obstacles:
      - {center: [32.62, 22.332], radius: 1.5}
      - {center: [33.115, 23.748], radius: 1.5}
      - {center: [33.61, 25.164], radius: 1.5}
      - {center: [34.105, 26.58], radius: 1.5}
      - {center: [34.6, 27.996], radius: 1.5}
      - {center: [18.46, 27.282], radius: 1.5}
      - {center: [18.955, 28.698], radius: 1.5}
      - {center: [19.45, 30.114], radius: 1.5}
      - {center: [19.945, 31.53], radius: 1.5}
      - {center: [20.44, 32.946], radius: 1.5}
      - {center: [32.62, 22.332], radius: 1.5}
      - {center: [31.204, 22.827], radius: 1.5}
      - {center: [29.788, 23.322], radius: 1.5}
      - {center: [28.372, 23.817], radius: 1.5}
      - {center: [26.956, 24.312], radius: 1.5}
      - {center: [25.54, 24.807], radius: 1.5}
      - {center: [24.124, 25.302], radius: 1.5}
      - {center: [22.708, 25.797], radius: 1.5}
      - {center: [21.292, 26.292], radius: 1.5}
      - {center: [19.876, 26.787], radius: 1.5}
      - {center: [18.46, 27.282], radius: 1.5}
    oracle: {waypoints: [[20.012, 8.995], [35.125, 19.125], [36.125, 20.125], [38.625, 27.375], [38.625, 29.125], [37.375, 31.125], [35.375, 32.125], [33.125, 31.875], [27.52, 30.471]], planned_length: 41.6637, driven_length: 41.9463, optimal_time: 13.9821, step_limit: 84, oracle_steps: 45, min_clearance: 2.1172, buffer: 1.0}
    metrics: {closest_obstacle: 2.509, average_visibility: 6.5341, dispersion: 1.5833, characteristic_dimension: 9.5129, tortuosity: 1.8313, score: 0.3886}
  - name: bay-hard-001
    dim: 2
    family: bay
    tier: hard
    step_limit: 107
    start: {position: [15.17, 10.737], heading: 1.262}
    target: {center: [29.974, 31.89], radius: 2.0}
    obstacles:
      - {center: [31.859, 23.247], radius: 1.5}
      - {center: [32.719, 24.476], radius: 1.5}
      - {center: [33.579, 25.705], radius: 1.5}
      - {center: [34.439, 26.934], radius: 1.5}
      - {center: [35.3, 28.163], radius: 1.5}
      - {center: [36.16, 29.392], radius: 1.5}
      - {center: [37.02, 30.621], radius: 1.5}
      - {center: [21.208, 30.701], radius: 1.5}
      - {center: [22.069, 31.93], radius: 1.5}
      - {center: [22.929, 33.159], radius: 1.5}
      - {center: [23.789, 34.388], radius: 1.5}
      - {center: [24.649, 35.617], radius: 1.5}
      - {center: [25.509, 36.846], radius: 1.5}
      - {center: [26.369, 38.075], radius: 1.5}
      - {center: [35.956, 20.38], radius: 1.5}
      - {center: [34.778, 21.204], radius: 1.5}
      - {center: [33.6, 22.029], radius: 1.5}
      - {center: [32.423, 22.853], radius: 1.5}
      - {center: [31.245, 23.677], radius: 1.5}
      - {center: [30.067, 24.501], radius: 1.5}
      - {center: [28.889, 25.326], radius: 1.5}
      - {center: [27.712, 26.15], radius: 1.5}
      - {center: [26.534, 26.974], radius: 1.5}
      - {center: [25.356, 27.798], radius: 1.5}
      - {center: [24.178, 28.623], radius: 1.5}
      - {center: [23.001, 29.447], radius: 1.5}
      - {center: [21.823, 30.271], radius: 1.5}
      - {center: [20.645, 31.095], radius: 1.5}
      - {center: [19.467, 31.919], radius: 1.5}
      - {center: [18.29, 32.744], radius: 1.5}
      - {center: [17.112, 33.568], radius: 1.5}
    oracle: {waypoints: [[15.17, 10.737], [12.875, 33.875], [13.625, 35.875], [21.125, 42.125], [27.375, 42.125], [29.125, 41.125], [30.375, 39.375], [30.375, 36.875], [29.974, 31.89]], planned_length: 53.0676, driven_length: 53.1146, optimal_time: 17.7049, step_limit: 107, oracle_steps: 55, min_clearance: 2.4391, buffer: 1.0}
    metrics: {closest_obstacle: 2.5052, average_visibility: 6.667, dispersion: 1.6355, characteristic_dimension: 9.5063, tortuosity: 2.0554, score: 0.3982}
  - name: bay-hard-002
    dim: 2
    family: bay
    tier: hard
    step_limit: 124
    start: {position: [38.941, 27.634], heading: -2.738}
    target: {center: [17.308, 20.618], radius: 2.0}
    obstacles:
      - {center: [21.319, 27.701], radius: 1.5}
      - {center: [19.892, 27.238], radius: 1.5}
      - {center: [18.465, 26.775], radius: 1.5}
      - {center: [17.038, 26.312], radius: 1.5}
      - {center: [15.611, 25.85], radius: 1.5}
      - {center: [14.184, 25.387], radius: 1.5}
      - {center: [12.758, 24.924], radius: 1.5}
      - {center: [11.331, 24.461], radius: 1.5}
      - {center: [9.904, 23.998], radius: 1.5}
      - {center: [24.712, 17.237], radius: 1.5}
      - {center: [23.285, 16.774], radius: 1.5}
      - {center: [21.859, 16.312], radius: 1.5}
      - {center: [20.432, 15.849], radius: 1.5}
      - {center: [19.005, 15.386], radius: 1.5}
      - {center: [17.578, 14.923], radius: 1.5}
      - {center: [16.151, 14.461], radius: 1.5}
      - {center: [14.724, 13.998], radius: 1.5}
      - {center: [13.298, 13.535], radius: 1.5}
      - {center: [18.233, 37.213], radius: 1.5}
      - {center: [18.689, 35.809], radius: 1.5}
      - {center: [19.144, 34.404], radius: 1.5}
      - {center: [19.6, 33.0], radius: 1.5}
      - {center: [20.055, 31.596], radius: 1.5}
      - {center: [20.511, 30.192], radius: 1.5}
      - {center: [20.966, 28.788], radius: 1.5}
      - {center: [21.421, 27.384], radius: 1.5}
      - {center: [21.877, 25.979], radius: 1.5}
      - {center: [22.332, 24.575], radius: 1.5}
      - {center: [22.788, 23.171], radius: 1.5}
      - {center: [23.243, 21.767], radius: 1.5}
      - {center: [23.699, 20.363], radius: 1.5}
      - {center: [24.154, 18.958], radius: 1.5}
      - {center: [24.609, 17.554], radius: 1.5}
      - {center: [25.065, 16.15], radius: 1.5}
      - {center: [25.52, 14.746], radius: 1.5}
      - {center: [25.976, 13.342], radius: 1.5}
      - {center: [26.431, 11.938], radius: 1.5}
      - {center: [26.886, 10.533], radius: 1.5}
      - {center: [27.342, 9.129], radius: 1.5}
      - {center: [27.797, 7.725], radius: 1.5}
    oracle: {waypoints: [[38.941, 27.634], [19.625, 41.125], [17.625, 41.375], [15.875, 40.625], [6.875, 30.125], [5.875, 24.375], [5.875, 22.875], [7.125, 20.875], [9.125, 19.875], [17.308, 20.618]], planned_length: 61.4572, driven_length: 61.8232, optimal_time: 20.6077, step_limit: 124, oracle_steps: 65, min_clearance: 2.3374, buffer: 1.0}
    metrics: {closest_obstacle: 2.5043, average_visibility: 6.5847, dispersion: 2.0162, characteristic_dimension: 8.0941, tortuosity: 2.7023, score: 0.4591}
  - name: bay-hard-003
    dim: 2
    family: bay
    tier: hard
    step_limit: 125
    start: {position: [37.666, 35.906], heading: -1.949}
    target: {center: [19.154, 19.967], radius: 2.0}
    obstacles:
      - {center: [20.112, 28.049], radius: 1.5}
      - {center: [18.976, 27.071], radius: 1.5}
      - {center: [17.839, 26.092], radius: 1.5}
      - {center: [16.702, 25.113], radius: 1.5}
      - {center: [15.565, 24.135], radius: 1.5}
      - {center: [14.429, 23.156], radius: 1.5}
      - {center: [13.292, 22.177], radius: 1.5}
      - {center: [12.155, 21.198], radius: 1.5}
      - {center: [11.019, 20.22], radius: 1.5}
      - {center: [27.29, 19.714], radius: 1.5}
      - {center: [26.153, 18.735], radius: 1.5}
      - {center: [25.016, 17.756], radius: 1.5}
      - {center: [23.879, 16.777], radius: 1.5}
      - {center: [22.743, 15.799], radius: 1.5}
      - {center: [21.606, 14.82], radius: 1.5}
      - {center: [20.469, 13.841], radius: 1.5}
      - {center: [19.333, 12.863], radius: 1.5}
      - {center: [18.196, 11.884], radius: 1.5}
      - {center: [13.587, 35.627], radius: 1.5}
      - {center: [14.551, 34.509], radius: 1.5}
      - {center: [15.514, 33.39], radius: 1.5}
      - {center: [16.477, 32.271], radius: 1.5}
      - {center: [17.44, 31.153], radius: 1.5}
      - {center: [18.403, 30.034], radius: 1.5}
      - {center: [19.367, 28.916], radius: 1.5}
      - {center: [20.33, 27.797], radius: 1.5}
      - {center: [21.293, 26.678], radius: 1.5}
      - {center: [22.256, 25.56], radius: 1.5}
      - {center: [23.219, 24.441], radius: 1.5}
      - {center: [24.183, 23.322], radius: 1.5}
      - {center: [25.146, 22.204], radius: 1.5}
      - {center: [26.109, 21.085], radius: 1.5}
      - {center: [27.072, 19.966], radius: 1.5}
      - {center: [28.035, 18.848], radius: 1.5}
      - {center: [28.998, 17.729], radius: 1.5}
      - {center: [29.962, 16.61], radius: 1.5}
      - {center: [30.925, 15.492], radius: 1.5}
      - {center: [31.888, 14.373], radius: 1.5}
      - {center: [32.851, 13.254], radius: 1.5}
      - {center: [33.814, 12.136], radius: 1.5}
    oracle: {waypoints: [[37.666, 35.906], [37.875, 11.125], [36.875, 9.375], [35.125, 8.125], [17.625, 7.875], [16.375, 8.125], [14.875, 9.375], [14.125, 11.125], [14.125, 12.875], [15.125, 14.625], [19.154, 19.967]], planned_length: 62.0377, driven_length: 62.4821, optimal_time: 20.8274, step_limit: 125, oracle_steps: 64, min_clearance: 2.5643, buffer: 1.0}
    metrics: {closest_obstacle: 2.5005, average_visibility: 6.5729, dispersion: 1.768, characteristic_dimension: 8.0836, tortuosity: 2.5396, score: 0.4488}
  - name: bay-hard-004
    dim: 2
    family: bay
    tier: hard
    step_limit: 103
    start: {position: [13.108, 36.04], heading: -0.614}
    target: {center: [30.297, 20.079], radius: 2.0}
    obstacles:
      - {center: [21.477, 19.398], radius: 1.5}
      - {center: [22.576, 18.378], radius: 1.5}
      - {center: [23.675, 17.357], radius: 1.5}
      - {center: [24.775, 16.336], radius: 1.5}
      - {center: [25.874, 15.316], radius: 1.5}
      - {center: [26.973, 14.295], radius: 1.5}
      - {center: [28.072, 13.274], radius: 1.5}
      - {center: [30.323, 28.924], radius: 1.5}
      - {center: [31.422, 27.904], radius: 1.5}
      - {center: [32.521, 26.883], radius: 1.5}
      - {center: [33.621, 25.862], radius: 1.5}
      - {center: [34.72, 24.842], radius: 1.5}
      - {center: [35.819, 23.821], radius: 1.5}
      - {center: [36.918, 22.8], radius: 1.5}
      - {center: [18.075, 15.734], radius: 1.5}
      - {center: [19.053, 16.788], radius: 1.5}
      - {center: [20.031, 17.841], radius: 1.5}
      - {center: [21.009, 18.895], radius: 1.5}
      - {center: [21.987, 19.948], radius: 1.5}
      - {center: [22.966, 21.001], radius: 1.5}
      - {center: [23.944, 22.055], radius: 1.5}
      - {center: [24.922, 23.108], radius: 1.5}
      - {center: [25.9, 24.161], radius: 1.5}
      - {center: [26.878, 25.215], radius: 1.5}
      - {center: [27.856, 26.268], radius: 1.5}
      - {center: [28.835, 27.322], radius: 1.5}
      - {center: [29.813, 28.375], radius: 1.5}
      - {center: [30.791, 29.428], radius: 1.5}
      - {center: [31.769, 30.482], radius: 1.5}
      - {center: [32.747, 31.535], radius: 1.5}
      - {center: [33.725, 32.588], radius: 1.5}
    oracle: {waypoints: [[13.108, 36.04], [34.875, 36.625], [36.125, 35.875], [37.375, 34.625], [41.125, 22.875], [40.625, 20.875], [39.625, 19.625], [37.375, 18.625], [34.875, 19.125], [30.297, 20.079]], planned_length: 50.6847, driven_length: 51.0231, optimal_time: 17.0077, step_limit: 103, oracle_steps: 53, min_clearance: 2.5316, buffer: 1.0}
    metrics: {closest_obstacle: 2.5008, average_visibility: 6.5835, dispersion: 1.6863, characteristic_dimension: 9.5024, tortuosity: 2.1608, score: 0.4069}
  - name: bay-hard-005
    dim: 2
    family: bay
    tier: hard
    step_limit: 125
    start: {position: [8.345, 24.457], heading: -0.193}
    target: {center: [31.14, 20.719], radius: 2.0}
    obstacles:
      - {center: [24.329, 16.263], radius: 1.5}
      - {center: [25.809, 16.02], radius: 1.5}
      - {center: [27.29, 15.777], radius: 1.5}
      - {center: [28.77, 15.534], radius: 1.5}
      - {center: [30.25, 15.292], radius: 1.5}
      - {center: [31.73, 15.049], radius: 1.5}
      - {center: [33.211, 14.806], radius: 1.5}
      - {center: [34.691, 14.564], radius: 1.5}
      - {center: [36.171, 14.321], radius: 1.5}
      - {center: [26.109, 27.118], radius: 1.5}
      - {center: [27.589, 26.875], radius: 1.5}
      - {center: [29.069, 26.632], radius: 1.5}
      - {center: [30.55, 26.389], radius: 1.5}
      - {center: [32.03, 26.147], radius: 1.5}
      - {center: [33.51, 25.904], radius: 1.5}
      - {center: [34.99, 25.661], radius: 1.5}
      - {center: [36.471, 25.419], radius: 1.5}
      - {center: [37.951, 25.176], radius: 1.5}
      - {center: [22.711, 6.394], radius: 1.5}
      - {center: [22.95, 7.851], radius: 1.5}
      - {center: [23.189, 9.308], radius: 1.5}
      - {center: [23.428, 10.764], radius: 1.5}
      - {center: [23.667, 12.221], radius: 1.5}
      - {center: [23.905, 13.678], radius: 1.5}
      - {center: [24.144, 15.135], radius: 1.5}
      - {center: [24.383, 16.591], radius: 1.5}
      - {center: [24.622, 18.048], radius: 1.5}
      - {center: [24.861, 19.505], radius: 1.5}
      - {center: [25.1, 20.962], radius: 1.5}
      - {center: [25.339, 22.418], radius: 1.5}
      - {center: [25.577, 23.875], radius: 1.5}
      - {center: [25.816, 25.332], radius: 1.5}
      - {center: [26.055, 26.789], radius: 1.5}
      - {center: [26.294, 28.245], radius: 1.5}
      - {center: [26.533, 29.702], radius: 1.5}
      - {center: [26.772, 31.159], radius: 1.5}
      - {center: [27.01, 32.616], radius: 1.5}
      - {center: [27.249, 34.072], radius: 1.5}
      - {center: [27.488, 35.529], radius: 1.5}
      - {center: [27.727, 36.986], radius: 1.5}
    oracle: {waypoints: [[8.345, 24.457], [25.625, 40.625], [27.875, 41.125], [29.625, 40.625], [31.125, 39.375], [41.625, 27.125], [42.125, 24.875], [41.375, 22.875], [38.875, 20.625], [31.14, 20.719]], planned_length: 61.4159, driven_length: 62.2704, optimal_time: 20.7568, step_limit: 125, oracle_steps: 65, min_clearance: 2.6747, buffer: 1.0}
    metrics: {closest_obstacle: 2.5023, average_visibility: 6.5698, dispersion: 1.7895, characteristic_dimension: 8.1131, tortuosity: 2.6588, score: 0.4524}
  - name: bay-hard-006
    dim: 2
    family: bay
    tier: hard
    step_limit: 88
    start: {position: [27.204, 41.025], heading: -1.306}
    target: {center: [26.261, 15.252], radius: 2.0}
    obstacles:
      - {center: [18.985, 21.522], radius: 1.5}
      - {center: [18.93, 20.023], radius: 1.5}
      - {center: [18.876, 18.524], radius: 1.5}
      - {center: [18.821, 17.025], radius: 1.5}
      - {center: [18.766, 15.526], radius: 1.5}
      - {center: [33.975, 20.974], radius: 1.5}
      - {center: [33.92, 19.475], radius: 1.5}
      - {center: [33.865, 17.976], radius: 1.5}
      - {center: [33.811, 16.477], radius: 1.5}
      - {center: [33.756, 14.978], radius: 1.5}
      - {center: [18.985, 21.522], radius: 1.5}
      - {center: [20.484, 21.468], radius: 1.5}
      - {center: [21.983, 21.413], radius: 1.5}
      - {center: [23.482, 21.358], radius: 1.5}
      - {center: [24.981, 21.303], radius: 1.5}
      - {center: [26.48, 21.248], radius: 1.5}
      - {center: [27.979, 21.193], radius: 1.5}
      - {center: [29.478, 21.139], radius: 1.5}
      - {center: [30.977, 21.084], radius: 1.5}
      - {center: [32.476, 21.029], radius: 1.5}
      - {center: [33.975, 20.974], radius: 1.5}
    oracle: {waypoints: [[27.204, 41.025], [37.875, 22.375], [38.125, 19.375], [37.875, 14.125], [37.125, 12.625], [35.875, 11.375], [33.875, 10.875], [32.125, 11.125], [26.261, 15.252]], planned_length: 44.1982, driven_length: 43.7836, optimal_time: 14.5945, step_limit: 88, oracle_steps: 45, min_clearance: 2.4132, buffer: 1.0}
    metrics: {closest_obstacle: 2.5038, average_visibility: 6.5787, dispersion: 1.4607, characteristic_dimension: 9.5122, tortuosity: 1.7138, score: 0.3769}
  - name: bay-hard-007
    dim: 2
    family: bay
    tier: hard
    step_limit: 83
    start: {position: [18.86, 11.148], heading: 1.188}
    target: {center: [21.87, 33.773], radius: 2.0}
    obstacles:
      - {center: [28.513, 26.836], radius: 1.5}
      - {center: [28.711, 28.323], radius: 1.5}
      - {center: [28.909, 29.81], radius: 1.5}
      - {center: [29.107, 31.297], radius: 1.5}
      - {center: [29.304, 32.784], radius: 1.5}
      - {center: [13.644, 28.814], radius: 1.5}
      - {center: [13.842, 30.301], radius: 1.5}
      - {center: [14.04, 31.788], radius: 1.5}
      - {center: [14.238, 33.275], radius: 1.5}
      - {center: [14.435, 34.762], radius: 1.5}
      - {center: [28.513, 26.836], radius: 1.5}
      - {center: [27.026, 27.034], radius: 1.5}
      - {center: [25.54, 27.232], radius: 1.5}
      - {center: [24.053, 27.43], radius: 1.5}
      - {center: [22.566, 27.628], radius: 1.5}
      - {center: [21.079, 27.825], radius: 1.5}
      - {center: [19.592, 28.023], radius: 1.5}
      - {center: [18.105, 28.221], radius: 1.5}
      - {center: [16.618, 28.419], radius: 1.5}
      - {center: [15.131, 28.617], radius: 1.5}
      - {center: [13.644, 28.814], radius: 1.5}
    oracle: {waypoints: [[18.86, 11.148], [31.875, 24.375], [32.625, 26.375], [33.375, 33.125], [32.875, 34.875], [31.375, 36.375], [29.625, 36.875], [27.625, 36.625], [21.87, 33.773]], planned_length: 41.6839, driven_length: 41.4693, optimal_time: 13.8231, step_limit: 83, oracle_steps: 43, min_clearance: 2.1577, buffer: 1.0}
    metrics: {closest_obstacle: 2.5049, average_visibility: 6.5458, dispersion: 1.5952, characteristic_dimension: 9.5071, tortuosity: 1.8263, score: 0.3885}
  - name: bay-hard-008
    dim: 2
    family: bay
    tier: hard
    step_limit: 83
    start: {position: [31.7, 10.574], heading: 1.676}
    target: {center: [22.203, 31.5], radius: 2.0}
    obstacles:
      - {center: [31.512, 29.136], radius: 1.5}
      - {center: [30.892, 30.502], radius: 1.5}
      - {center: [30.272, 31.868], radius: 1.5}
      - {center: [29.653, 33.234], radius: 1.5}
      - {center: [29.033, 34.6], radius: 1.5}
      - {center: [17.853, 22.937], radius: 1.5}
      - {center: [17.233, 24.303], radius: 1.5}
      - {center: [16.613, 25.669], radius: 1.5}
      - {center: [15.993, 27.035], radius: 1.5}
      - {center: [15.373, 28.401], radius: 1.5}
      - {center: [31.512, 29.136], radius: 1.5}
      - {center: [30.146, 28.516], radius: 1.5}
      - {center: [28.78, 27.896], radius: 1.5}
      - {center: [27.414, 27.277], radius: 1.5}
      - {center: [26.049, 26.657], radius: 1.5}
      - {center: [24.683, 26.037], radius: 1.5}
      - {center: [23.317, 25.417], radius: 1.5}
      - {center: [21.951, 24.797], radius: 1.5}
      - {center: [20.585, 24.177], radius: 1.5}
      - {center: [19.219, 23.557], radius: 1.5}
      - {center: [17.853, 22.937], radius: 1.5}
    oracle: {waypoints: [[31.7, 10.574], [35.625, 29.125], [35.375, 30.625], [32.375, 37.125], [30.875, 38.375], [29.375, 38.625], [27.875, 38.625], [26.625, 37.875], [22.125, 33.125], [22.203, 31.5]], planned_length: 42.2423, driven_length: 41.4538, optimal_time: 13.8179, step_limit: 83, oracle_steps: 43, min_clearance: 2.2349, buffer: 1.0}
    metrics: {closest_obstacle: 2.5008, average_visibility: 6.5646, dispersion: 1.6824, characteristic_dimension: 9.5015, tortuosity: 1.8382, score: 0.3911}
  - name: bay-hard-009
    dim: 2
    family: bay
    tier: hard
    step_limit: 127
    start: {position: [7.154, 18.982], heading: 0.196}
    target: {center: [31.458, 21.685], radius: 2.0}
    obstacles:
      - {center: [26.103, 15.555], radius: 1.5}
      - {center: [27.593, 15.721], radius: 1.5}
      - {center: [29.084, 15.887], radius: 1.5}
      - {center: [30.575, 16.053], radius: 1.5}
      - {center: [32.066, 16.218], radius: 1.5}
      - {center: [33.557, 16.384], radius: 1.5}
      - {center: [35.047, 16.55], radius: 1.5}
      - {center: [36.538, 16.716], radius: 1.5}
      - {center: [38.029, 16.881], radius: 1.5}
      - {center: [24.887, 26.488], radius: 1.5}
      - {center: [26.378, 26.654], radius: 1.5}
      - {center: [27.869, 26.819], radius: 1.5}
      - {center: [29.359, 26.985], radius: 1.5}
      - {center: [30.85, 27.151], radius: 1.5}
      - {center: [32.341, 27.317], radius: 1.5}
      - {center: [33.832, 27.483], radius: 1.5}
      - {center: [35.323, 27.648], radius: 1.5}
      - {center: [36.813, 27.814], radius: 1.5}
      - {center: [27.208, 5.617], radius: 1.5}
      - {center: [27.044, 7.084], radius: 1.5}
      - {center: [26.881, 8.551], radius: 1.5}
      - {center: [26.718, 10.018], radius: 1.5}
      - {center: [26.555, 11.485], radius: 1.5}
      - {center: [26.392, 12.952], radius: 1.5}
      - {center: [26.229, 14.419], radius: 1.5}
      - {center: [26.066, 15.887], radius: 1.5}
      - {center: [25.903, 17.354], radius: 1.5}
      - {center: [25.739, 18.821], radius: 1.5}
      - {center: [25.576, 20.288], radius: 1.5}
      - {center: [25.413, 21.755], radius: 1.5}
      - {center: [25.25, 23.222], radius: 1.5}
      - {center: [25.087, 24.689], radius: 1.5}
      - {center: [24.924, 26.157], radius: 1.5}
      - {center: [24.761, 27.624], radius: 1.5}
      - {center: [24.597, 29.091], radius: 1.5}
      - {center: [24.434, 30.558], radius: 1.5}
      - {center: [24.271, 32.025], radius: 1.5}
      - {center: [24.108, 33.492], radius: 1.5}
      - {center: [23.945, 34.96], radius: 1.5}
      - {center: [23.782, 36.427], radius: 1.5}
    oracle: {waypoints: [[7.154, 18.982], [20.875, 39.375], [22.625, 40.375], [24.375, 40.625], [26.375, 39.625], [39.875, 30.625], [40.875, 28.875], [40.875, 26.625], [39.875, 25.125], [35.375, 21.625], [31.458, 21.685]], planned_length: 62.5103, driven_length: 63.4802, optimal_time: 21.1601, step_limit: 127, oracle_steps: 66, min_clearance: 2.6043, buffer: 1.0}
    metrics: {closest_obstacle: 2.5019, average_visibility: 6.576, dispersion: 1.746, characteristic_dimension: 8.1108, tortuosity: 2.5563, score: 0.4482}
  - name: bay-hard-010
    dim: 2
    family: bay
    tier: hard
    step_limit: 103
    start: {position: [31.86, 42.671], heading: -1.485}
    target: {center: [29.685, 18.583], radius: 2.0}
    obstacles:
      - {center: [23.751, 25.143], radius: 1.5}
      - {center: [23.616, 23.649], radius: 1.5}
      - {center: [23.481, 22.155], radius: 1.5}
      - {center: [23.346, 20.661], radius: 1.5}
      - {center: [23.211, 19.167], radius: 1.5}
      - {center: [23.076, 17.673], radius: 1.5}
      - {center: [22.941, 16.179], radius: 1.5}
      - {center: [36.698, 23.974], radius: 1.5}
      - {center: [36.563, 22.48], radius: 1.5}
      - {center: [36.428, 20.986], radius: 1.5}
      - {center: [36.293, 19.492], radius: 1.5}
      - {center: [36.159, 17.998], radius: 1.5}
      - {center: [36.024, 16.504], radius: 1.5}
      - {center: [35.889, 15.01], radius: 1.5}
      - {center: [18.771, 25.593], radius: 1.5}
      - {center: [20.203, 25.463], radius: 1.5}
      - {center: [21.634, 25.334], radius: 1.5}
      - {center: [23.066, 25.205], radius: 1.5}
      - {center: [24.498, 25.076], radius: 1.5}
      - {center: [25.929, 24.946], radius: 1.5}
      - {center: [27.361, 24.817], radius: 1.5}
      - {center: [28.793, 24.688], radius: 1.5}
      - {center: [30.225, 24.558], radius: 1.5}
      - {center: [31.656, 24.429], radius: 1.5}
      - {center: [33.088, 24.3], radius: 1.5}
      - {center: [34.52, 24.171], radius: 1.5}
      - {center: [35.951, 24.041], radius: 1.5}
      - {center: [37.383, 23.912], radius: 1.5}
      - {center: [38.815, 23.783], radius: 1.5}
      - {center: [40.246, 23.654], radius: 1.5}
      - {center: [41.678, 23.524], radius: 1.5}
    oracle: {waypoints: [[31.86, 42.671], [15.875, 28.375], [15.125, 27.625], [14.625, 25.625], [15.125, 23.625], [19.625, 13.625], [21.375, 12.375], [22.875, 12.125], [24.625, 12.375], [26.125, 13.625], [29.685, 18.583]], planned_length: 51.0901, driven_length: 51.3456, optimal_time: 17.1152, step_limit: 103, oracle_steps: 54, min_clearance: 2.5667, buffer: 1.0}
    metrics: {closest_obstacle: 2.5009, average_visibility: 6.5941, dispersion: 1.6311, characteristic_dimension: 9.5113, tortuosity: 2.1124, score: 0.4029}
  - name: bay-hard-011
    dim: 2
    family: bay
    tier: hard
    step_limit: 126
    start: {position: [20.873, 8.815], heading: 1.563}
    target: {center: [23.575, 32.143], radius: 2.0}
    obstacles:
      - {center: [28.348, 25.55], radius: 1.5}
      - {center: [28.521, 27.04], radius: 1.5}
      - {center: [28.694, 28.53], radius: 1.5}
      - {center: [28.866, 30.02], radius: 1.5}
      - {center: [29.039, 31.51], radius: 1.5}
      - {center: [29.212, 33.0], radius: 1.5}
      - {center: [29.384, 34.49], radius: 1.5}
      - {center: [29.557, 35.98], radius: 1.5}
      - {center: [29.729, 37.47], radius: 1.5}
      - {center: [17.421, 26.816], radius: 1.5}
      - {center: [17.594, 28.306], radius: 1.5}
      - {center: [17.767, 29.796], radius: 1.5}
      - {center: [17.939, 31.286], radius: 1.5}
      - {center: [18.112, 32.776], radius: 1.5}
      - {center: [18.285, 34.266], radius: 1.5}
      - {center: [18.457, 35.756], radius: 1.5}
      - {center: [18.63, 37.246], radius: 1.5}
      - {center: [18.803, 38.736], radius: 1.5}
      - {center: [38.282, 24.399], radius: 1.5}
      - {center: [36.816, 24.569], radius: 1.5}
      - {center: [35.349, 24.739], radius: 1.5}
      - {center: [33.883, 24.909], radius: 1.5}
      - {center: [32.416, 25.078], radius: 1.5}
      - {center: [30.95, 25.248], radius: 1.5}
      - {center: [29.484, 25.418], radius: 1.5}
      - {center: [28.017, 25.588], radius: 1.5}
      - {center: [26.551, 25.758], radius: 1.5}
      - {center: [25.084, 25.928], radius: 1.5}
      - {center: [23.618, 26.098], radius: 1.5}
      - {center: [22.152, 26.268], radius: 1.5}
      - {center: [20.685, 26.438], radius: 1.5}
      - {center: [19.219, 26.607], radius: 1.5}
      - {center: [17.753, 26.777], radius: 1.5}
      - {center: [16.286, 26.947], radius: 1.5}
      - {center: [14.82, 27.117], radius: 1.5}
      - {center: [13.353, 27.287], radius: 1.5}
      - {center: [11.887, 27.457], radius: 1.5}
      - {center: [10.421, 27.627], radius: 1.5}
      - {center: [8.954, 27.797], radius: 1.5}
      - {center: [7.488, 27.967], radius: 1.5}
    oracle: {waypoints: [[20.873, 8.815], [3.875, 25.875], [3.375, 27.875], [3.625, 29.625], [5.125, 31.375], [16.375, 42.125], [18.375, 42.875], [20.375, 42.625], [21.625, 41.625], [23.625, 39.125], [23.575, 32.143]], planned_length: 61.7133, driven_length: 62.6908, optimal_time: 20.8969, step_limit: 126, oracle_steps: 65, min_clearance: 2.6443, buffer: 1.0}
    metrics: {closest_obstacle: 2.5087, average_visibility: 6.4781, dispersion: 2.2177, characteristic_dimension: 5.988, tortuosity: 2.6279, score: 0.5032}
  - name: bay-hard-012
    dim: 2
    family: bay
    tier: hard
    step_limit: 127
    start: {position: [17.421, 40.276], heading: -1.137}
    target: {center: [29.23, 17.699], radius: 2.0}
    obstacles:
      - {center: [21.575, 20.466], radius: 1.5}
      - {center: [22.271, 19.137], radius: 1.5}
      - {center: [22.966, 17.808], radius: 1.5}
      - {center: [23.661, 16.479], radius: 1.5}
      - {center: [24.356, 15.15], radius: 1.5}
      - {center: [25.051, 13.821], radius: 1.5}
      - {center: [25.746, 12.491], radius: 1.5}
      - {center: [26.442, 11.162], radius: 1.5}
      - {center: [27.137, 9.833], radius: 1.5}
      - {center: [31.323, 25.564], radius: 1.5}
      - {center: [32.018, 24.235], radius: 1.5}
      - {center: [32.713, 22.906], radius: 1.5}
      - {center: [33.408, 21.577], radius: 1.5}
      - {center: [34.103, 20.248], radius: 1.5}
      - {center: [34.799, 18.919], radius: 1.5}
      - {center: [35.494, 17.589], radius: 1.5}
      - {center: [36.189, 16.26], radius: 1.5}
      - {center: [36.884, 14.931], radius: 1.5}
      - {center: [12.714, 15.832], radius: 1.5}
      - {center: [14.022, 16.516], radius: 1.5}
      - {center: [15.33, 17.2], radius: 1.5}
      - {center: [16.638, 17.884], radius: 1.5}
      - {center: [17.947, 18.568], radius: 1.5}
      - {center: [19.255, 19.253], radius: 1.5}
      - {center: [20.563, 19.937], radius: 1.5}
      - {center: [21.871, 20.621], radius: 1.5}
      - {center: [23.179, 21.305], radius: 1.5}
      - {center: [24.487, 21.989], radius: 1.5}
      - {center: [25.795, 22.673], radius: 1.5}
      - {center: [27.103, 23.357], radius: 1.5}
      - {center: [28.411, 24.042], radius: 1.5}
      - {center: [29.719, 24.726], radius: 1.5}
      - {center: [31.027, 25.41], radius: 1.5}
      - {center: [32.335, 26.094], radius: 1.5}
      - {center: [33.644, 26.778], radius: 1.5}
      - {center: [34.952, 27.462], radius: 1.5}
      - {center: [36.26, 28.147], radius: 1.5}
      - {center: [37.568, 28.831], radius: 1.5}
      - {center: [38.876, 29.515], radius: 1.5}
      - {center: [40.184, 30.199], radius: 1.5}
    oracle: {waypoints: [[17.421, 40.276], [42.125, 33.875], [43.375, 32.875], [44.375, 30.625], [40.625, 13.125], [39.125, 11.375], [37.375, 10.875], [35.875, 10.875], [34.125, 11.875], [29.23, 17.699]], planned_length: 62.7284, driven_length: 63.3246, optimal_time: 21.1082, step_limit: 127, oracle_steps: 66, min_clearance: 2.5443, buffer: 1.0}
    metrics: {closest_obstacle: 2.5029, average_visibility: 6.5668, dispersion: 2.0317, characteristic_dimension: 8.1205, tortuosity: 2.462, score: 0.4524}
  - name: bay-hard-013
    dim: 2
    family: bay
    tier: hard
    step_limit: 85
    start: {position: [18.278, 40.843], heading: -1.299}
    target: {center: [24.937, 18.563], radius: 2.0}
    obstacles:
      - {center: [16.033, 22.164], radius: 1.5}
      - {center: [16.463, 20.727], radius: 1.5}
      - {center: [16.892, 19.29], radius: 1.5}
      - {center: [17.322, 17.853], radius: 1.5}
      - {center: [17.751, 16.415], radius: 1.5}
      - {center: [30.405, 26.459], radius: 1.5}
      - {center: [30.834, 25.022], radius: 1.5}
      - {center: [31.264, 23.585], radius: 1.5}
      - {center: [31.693, 22.148], radius: 1.5}
      - {center: [32.123, 20.711], radius: 1.5}
      - {center: [16.033, 22.164], radius: 1.5}
      - {center: [17.47, 22.594], radius: 1.5}
      - {center: [18.907, 23.023], radius: 1.5}
      - {center: [20.345, 23.453], radius: 1.5}
      - {center: [21.782, 23.882], radius: 1.5}
      - {center: [23.219, 24.312], radius: 1.5}
      - {center: [24.656, 24.741], radius: 1.5}
      - {center: [26.093, 25.171], radius: 1.5}
      - {center: [27.531, 25.6], radius: 1.5}
      - {center: [28.968, 26.03], radius: 1.5}
      - {center: [30.405, 26.459], radius: 1.5}
    oracle: {waypoints: [[18.278, 40.843], [33.625, 29.125], [34.625, 26.875], [36.125, 21.375], [36.125, 19.375], [34.625, 17.375], [32.625, 16.625], [30.375, 16.875], [24.937, 18.563]], planned_length: 42.066, driven_length: 42.0115, optimal_time: 14.0038, step_limit: 85, oracle_steps: 44, min_clearance: 2.2124, buffer: 1.0}
    metrics: {closest_obstacle: 2.502, average_visibility: 6.5473, dispersion: 1.5765, characteristic_dimension: 9.502, tortuosity: 1.809, score: 0.3871}
  - name: bay-hard-014
    dim: 2
    family: bay
    tier: hard
    step_limit: 84
    start: {position: [13.317, 14.629], heading: 0.769}
    target: {center: [30.295, 28.788], radius: 2.0}
    obstacles:
      - {center: [30.491, 19.185], radius: 1.5}
      - {center: [31.643, 20.146], radius: 1.5}
      - {center: [32.795, 21.106], radius: 1.5}
      - {center: [33.947, 22.067], radius: 1.5}
      - {center: [35.099, 23.028], radius: 1.5}
      - {center: [20.884, 30.705], radius: 1.5}
      - {center: [22.036, 31.665], radius: 1.5}
      - {center: [23.188, 32.626], radius: 1.5}
      - {center: [24.34, 33.587], radius: 1.5}
      - {center: [25.492, 34.547], radius: 1.5}
      - {center: [30.491, 19.185], radius: 1.5}
      - {center: [29.53, 20.337], radius: 1.5}
      - {center: [28.57, 21.489], radius: 1.5}
      - {center: [27.609, 22.641], radius: 1.5}
      - {center: [26.648, 23.793], radius: 1.5}
      - {center: [25.687, 24.945], radius: 1.5}
      - {center: [24.727, 26.097], radius: 1.5}
      - {center: [23.766, 27.249], radius: 1.5}
      - {center: [22.805, 28.401], radius: 1.5}
      - {center: [21.845, 29.553], radius: 1.5}
      - {center: [20.884, 30.705], radius: 1.5}
    oracle: {waypoints: [[13.317, 14.629], [31.625, 15.125], [33.875, 16.625], [37.875, 20.125], [38.625, 20.875], [39.125, 22.375], [39.125, 24.125], [38.125, 25.875], [33.375, 28.875], [30.295, 28.788]], planned_length: 41.4406, driven_length: 41.6222, optimal_time: 13.8741, step_limit: 84, oracle_steps: 44, min_clearance: 2.1848, buffer: 1.0}
    metrics: {closest_obstacle: 2.5084, average_visibility: 6.5543, dispersion: 1.6766, characteristic_dimension: 9.5161, tortuosity: 1.8745, score: 0.3928}
  - name: bay-hard-015
    dim: 2
    family: bay
    tier: hard
    step_limit: 85
    start: {position: [38.938, 34.559], heading: -2.238}
    target: {center: [18.96, 23.058], radius: 2.0}
    obstacles:
      - {center: [20.418, 32.551], radius: 1.5}
      - {center: [19.118, 31.803], radius: 1.5}
      - {center: [17.818, 31.054], radius: 1.5}
      - {center: [16.518, 30.306], radius: 1.5}
      - {center: [15.218, 29.558], radius: 1.5}
      - {center: [27.901, 19.552], radius: 1.5}
      - {center: [26.601, 18.803], radius: 1.5}
      - {center: [25.301, 18.055], radius: 1.5}
      - {center: [24.002, 17.306], radius: 1.5}
      - {center: [22.702, 16.558], radius: 1.5}
      - {center: [20.418, 32.551], radius: 1.5}
      - {center: [21.166, 31.251], radius: 1.5}
      - {center: [21.914, 29.951], radius: 1.5}
      - {center: [22.663, 28.651], radius: 1.5}
      - {center: [23.411, 27.351], radius: 1.5}
      - {center: [24.159, 26.051], radius: 1.5}
      - {center: [24.908, 24.751], radius: 1.5}
      - {center: [25.656, 23.451], radius: 1.5}
      - {center: [26.405, 22.151], radius: 1.5}
      - {center: [27.153, 20.851], radius: 1.5}
      - {center: [27.901, 19.552], radius: 1.5}
    oracle: {waypoints: [[38.938, 34.559], [20.125, 36.625], [18.625, 36.375], [12.875, 32.875], [11.625, 31.625], [11.125, 29.875], [11.375, 27.875], [13.125, 25.875], [18.96, 23.058]], planned_length: 41.9186, driven_length: 42.0547, optimal_time: 14.0182, step_limit: 85, oracle_steps: 45, min_clearance: 2.1799, buffer: 1.0}
    metrics: {closest_obstacle: 2.502, average_visibility: 6.5462, dispersion: 1.574, characteristic_dimension: 9.5043, tortuosity: 1.8184, score: 0.3876}
  - name: bay-hard-016
    dim: 2
    family: bay
    tier: hard
    step_limit: 86
    start: {position: [37.268, 13.992], heading: 2.358}
    target: {center: [19.424, 30.036], radius: 2.0}
    obstacles:
      - {center: [28.901, 31.601], radius: 1.5}
      - {center: [27.785, 32.604], radius: 1.5}
      - {center: [26.67, 33.607], radius: 1.5}
      - {center: [25.554, 34.61], radius: 1.5}
      - {center: [24.439, 35.613], radius: 1.5}
      - {center: [18.871, 20.447], radius: 1.5}
      - {center: [17.756, 21.45], radius: 1.5}
      - {center: [16.641, 22.453], radius: 1.5}
      - {center: [15.525, 23.456], radius: 1.5}
      - {center: [14.41, 24.459], radius: 1.5}
      - {center: [28.901, 31.601], radius: 1.5}
      - {center: [27.898, 30.486], radius: 1.5}
      - {center: [26.895, 29.37], radius: 1.5}
      - {center: [25.892, 28.255], radius: 1.5}
      - {center: [24.889, 27.139], radius: 1.5}
      - {center: [23.886, 26.024], radius: 1.5}
      - {center: [22.883, 24.908], radius: 1.5}
      - {center: [21.88, 23.793], radius: 1.5}
      - {center: [20.877, 22.678], radius: 1.5}
      - {center: [19.874, 21.562], radius: 1.5}
      - {center: [18.871, 20.447], radius: 1.5}
    oracle: {waypoints: [[37.268, 13.992], [17.125, 16.625], [11.125, 21.875], [10.375, 23.625], [10.375, 25.625], [11.375, 27.125], [14.625, 30.125], [19.424, 30.036]], planned_length: 43.2165, driven_length: 42.8078, optimal_time: 14.2693, step_limit: 86, oracle_steps: 45, min_clearance: 2.2262, buffer: 1.0}
    metrics: {closest_obstacle: 2.5041, average_visibility: 6.5822, dispersion: 1.5977, characteristic_dimension: 9.5224, tortuosity: 1.801, score: 0.3857}
  - name: bay-hard-017
    dim: 2
    family: bay
    tier: hard
    step_limit: 125
    start: {position: [36.866, 36.797], heading: -1.843}
    target: {center: [19.517, 19.548], radius: 2.0}
    obstacles:
      - {center: [19.894, 27.679], radius: 1.5}
      - {center: [18.83, 26.621], radius: 1.5}
      - {center: [17.766, 25.564], radius: 1.5}
      - {center: [16.702, 24.506], radius: 1.5}
      - {center: [15.639, 23.448], radius: 1.5}
      - {center: [14.575, 22.391], radius: 1.5}
      - {center: [13.511, 21.333], radius: 1.5}
      - {center: [12.448, 20.276], radius: 1.5}
      - {center: [11.384, 19.218], radius: 1.5}
      - {center: [27.649, 19.878], radius: 1.5}
      - {center: [26.586, 18.821], radius: 1.5}
      - {center: [25.522, 17.763], radius: 1.5}
      - {center: [24.458, 16.705], radius: 1.5}
      - {center: [23.395, 15.648], radius: 1.5}
      - {center: [22.331, 14.59], radius: 1.5}
      - {center: [21.267, 13.533], radius: 1.5}
      - {center: [20.203, 12.475], radius: 1.5}
      - {center: [19.14, 11.417], radius: 1.5}
      - {center: [12.843, 34.77], radius: 1.5}
      - {center: [13.884, 33.723], radius: 1.5}
      - {center: [14.925, 32.677], radius: 1.5}
      - {center: [15.965, 31.63], radius: 1.5}
      - {center: [17.006, 30.583], radius: 1.5}
      - {center: [18.047, 29.536], radius: 1.5}
      - {center: [19.088, 28.489], radius: 1.5}
      - {center: [20.129, 27.442], radius: 1.5}
      - {center: [21.169, 26.396], radius: 1.5}
      - {center: [22.21, 25.349], radius: 1.5}
      - {center: [23.251, 24.302], radius: 1.5}
      - {center: [24.292, 23.255], radius: 1.5}
      - {center: [25.333, 22.208], radius: 1.5}
      - {center: [26.374, 21.161], radius: 1.5}
      - {center: [27.414, 20.115], radius: 1.5}
      - {center: [28.455, 19.068], radius: 1.5}
      - {center: [29.496, 18.021], radius: 1.5}
      - {center: [30.537, 16.974], radius: 1.5}
      - {center: [31.578, 15.927], radius: 1.5}
      - {center: [32.618, 14.881], radius: 1.5}
      - {center: [33.659, 13.834], radius: 1.5}
      - {center: [34.7, 12.787], radius: 1.5}
    oracle: {waypoints: [[36.866, 36.797], [11.875, 38.875], [10.125, 37.875], [8.875, 36.125], [7.375, 19.375], [7.375, 17.875], [8.875, 15.875], [10.875, 15.125], [13.125, 15.375], [19.517, 19.548]], planned_length: 62.0939, driven_length: 62.2055, optimal_time: 20.7352, step_limit: 125, oracle_steps: 66, min_clearance: 2.5782, buffer: 1.0}
    metrics: {closest_obstacle: 2.5071, average_visibility: 6.5737, dispersion: 1.744, characteristic_dimension: 7.9999, tortuosity: 2.5381, score: 0.4495}
  - name: bay-hard-018
    dim: 2
    family: bay
    tier: hard
    step_limit: 125
    start: {position: [10.988, 15.274], heading: 0.908}
    target: {center: [31.323, 27.645], radius: 2.0}
    obstacles:
      - {center: [29.056, 19.828], radius: 1.5}
      - {center: [30.337, 20.607], radius: 1.5}
      - {center: [31.619, 21.387], radius: 1.5}
      - {center: [32.9, 22.167], radius: 1.5}
      - {center: [34.182, 22.946], radius: 1.5}
      - {center: [35.463, 23.726], radius: 1.5}
      - {center: [36.745, 24.505], radius: 1.5}
      - {center: [38.026, 25.285], radius: 1.5}
      - {center: [39.308, 26.065], radius: 1.5}
      - {center: [23.339, 29.225], radius: 1.5}
      - {center: [24.62, 30.005], radius: 1.5}
      - {center: [25.902, 30.785], radius: 1.5}
      - {center: [27.183, 31.564], radius: 1.5}
      - {center: [28.465, 32.344], radius: 1.5}
      - {center: [29.746, 33.123], radius: 1.5}
      - {center: [31.028, 33.903], radius: 1.5}
      - {center: [32.309, 34.683], radius: 1.5}
      - {center: [33.591, 35.462], radius: 1.5}
      - {center: [34.253, 11.284], radius: 1.5}
      - {center: [33.486, 12.546], radius: 1.5}
      - {center: [32.719, 13.807], radius: 1.5}
      - {center: [31.951, 15.068], radius: 1.5}
      - {center: [31.184, 16.329], radius: 1.5}
      - {center: [30.417, 17.59], radius: 1.5}
      - {center: [29.65, 18.851], radius: 1.5}
      - {center: [28.883, 20.113], radius: 1.5}
      - {center: [28.115, 21.374], radius: 1.5}
      - {center: [27.348, 22.635], radius: 1.5}
      - {center: [26.581, 23.896], radius: 1.5}
      - {center: [25.814, 25.157], radius: 1.5}
      - {center: [25.046, 26.418], radius: 1.5}
      - {center: [24.279, 27.679], radius: 1.5}
      - {center: [23.512, 28.941], radius: 1.5}
      - {center: [22.745, 30.202], radius: 1.5}
      - {center: [21.977, 31.463], radius: 1.5}
      - {center: [21.21, 32.724], radius: 1.5}
      - {center: [20.443, 33.985], radius: 1.5}
      - {center: [19.676, 35.246], radius: 1.5}
      - {center: [18.909, 36.507], radius: 1.5}
      - {center: [18.141, 37.769], radius: 1.5}
    oracle: {waypoints: [[10.988, 15.274], [14.125, 38.875], [15.125, 40.625], [17.125, 41.875], [19.125, 41.875], [35.125, 39.375], [36.375, 38.375], [37.125, 37.625], [37.625, 36.125], [37.625, 34.375], [36.625, 32.625], [31.323, 27.645]], planned_length: 61.6589, driven_length: 62.3824, optimal_time: 20.7941, step_limit: 125, oracle_steps: 64, min_clearance: 2.7143, buffer: 1.0}
    metrics: {closest_obstacle: 2.5142, average_visibility: 6.5765, dispersion: 1.7823, characteristic_dimension: 8.1079, tortuosity: 2.5905, score: 0.4497}
  - name: bay-hard-019
    dim: 2
    family: bay
    tier: hard
    step_limit: 103
    start: {position: [39.58, 27.719], heading: 2.936}
    target: {center: [15.339, 28.076], radius: 2.0}
    obstacles:
      - {center: [21.434, 34.487], radius: 1.5}
      - {center: [19.934, 34.509], radius: 1.5}
      - {center: [18.434, 34.531], radius: 1.5}
      - {center: [16.934, 34.553], radius: 1.5}
      - {center: [15.435, 34.575], radius: 1.5}
      - {center: [13.935, 34.597], radius: 1.5}
      - {center: [12.435, 34.619], radius: 1.5}
      - {center: [21.243, 21.488], radius: 1.5}
      - {center: [19.743, 21.51], radius: 1.5}
      - {center: [18.243, 21.532], radius: 1.5}
      - {center: [16.743, 21.554], radius: 1.5}
      - {center: [15.243, 21.576], radius: 1.5}
      - {center: [13.744, 21.598], radius: 1.5}
      - {center: [12.244, 21.621], radius: 1.5}
      - {center: [21.507, 39.486], radius: 1.5}
      - {center: [21.486, 38.049], radius: 1.5}
      - {center: [21.465, 36.612], radius: 1.5}
      - {center: [21.444, 35.174], radius: 1.5}
      - {center: [21.423, 33.737], radius: 1.5}
      - {center: [21.402, 32.299], radius: 1.5}
      - {center: [21.381, 30.862], radius: 1.5}
      - {center: [21.359, 29.425], radius: 1.5}
      - {center: [21.338, 27.987], radius: 1.5}
      - {center: [21.317, 26.55], radius: 1.5}
      - {center: [21.296, 25.113], radius: 1.5}
      - {center: [21.275, 23.675], radius: 1.5}
      - {center: [21.254, 22.238], radius: 1.5}
      - {center: [21.233, 20.801], radius: 1.5}
      - {center: [21.211, 19.363], radius: 1.5}
      - {center: [21.19, 17.926], radius: 1.5}
      - {center: [21.169, 16.489], radius: 1.5}
    oracle: {waypoints: [[39.58, 27.719], [23.625, 43.125], [21.375, 43.625], [19.625, 43.125], [9.875, 37.875], [8.625, 36.375], [8.375, 34.625], [8.625, 32.875], [10.625, 30.625], [15.339, 28.076]], planned_length: 51.235, driven_length: 51.3102, optimal_time: 17.1034, step_limit: 103, oracle_steps: 53, min_clearance: 2.5803, buffer: 1.0}
    metrics: {closest_obstacle: 2.5077, average_visibility: 6.5982, dispersion: 1.8447, characteristic_dimension: 9.0176, tortuosity: 2.1133, score: 0.4169}
  - name: bay-hard-020
    dim: 2
    family: bay
    tier: hard
    step_limit: 124
    start: {position: [10.559, 33.319], heading: -0.607}
    target: {center: [31.398, 22.437], radius: 2.0}
    obstacles:
      - {center: [23.534, 20.339], radius: 1.5}
      - {center: [24.864, 19.644], radius: 1.5}
      - {center: [26.193, 18.95], radius: 1.5}
      - {center: [27.523, 18.256], radius: 1.5}
      - {center: [28.853, 17.561], radius: 1.5}
      - {center: [30.182, 16.867], radius: 1.5}
      - {center: [31.512, 16.173], radius: 1.5}
      - {center: [32.841, 15.478], radius: 1.5}
      - {center: [34.171, 14.784], radius: 1.5}
      - {center: [28.626, 30.089], radius: 1.5}
      - {center: [29.955, 29.395], radius: 1.5}
      - {center: [31.285, 28.701], radius: 1.5}
      - {center: [32.615, 28.006], radius: 1.5}
      - {center: [33.944, 27.312], radius: 1.5}
      - {center: [35.274, 26.618], radius: 1.5}
      - {center: [36.603, 25.923], radius: 1.5}
      - {center: [37.933, 25.229], radius: 1.5}
      - {center: [39.263, 24.535], radius: 1.5}
      - {center: [18.905, 11.474], radius: 1.5}
      - {center: [19.589, 12.783], radius: 1.5}
      - {center: [20.272, 14.091], radius: 1.5}
      - {center: [20.955, 15.4], radius: 1.5}
      - {center: [21.638, 16.708], radius: 1.5}
      - {center: [22.322, 18.017], radius: 1.5}
      - {center: [23.005, 19.326], radius: 1.5}
      - {center: [23.688, 20.634], radius: 1.5}
      - {center: [24.372, 21.943], radius: 1.5}
      - {center: [25.055, 23.251], radius: 1.5}
      - {center: [25.738, 24.56], radius: 1.5}
      - {center: [26.422, 25.868], radius: 1.5}
      - {center: [27.105, 27.177], radius: 1.5}
      - {center: [27.788, 28.485], radius: 1.5}
      - {center: [28.471, 29.794], radius: 1.5}
      - {center: [29.155, 31.102], radius: 1.5}
      - {center: [29.838, 32.411], radius: 1.5}
      - {center: [30.521, 33.719], radius: 1.5}
      - {center: [31.205, 35.028], radius: 1.5}
      - {center: [31.888, 36.336], radius: 1.5}
      - {center: [32.571, 37.645], radius: 1.5}
      - {center: [33.254, 38.953], radius: 1.5}
    oracle: {waypoints: [[10.559, 33.319], [15.125, 9.625], [16.125, 8.375], [18.125, 7.375], [20.625, 7.625], [35.625, 10.875], [37.375, 12.125], [38.375, 14.375], [37.875, 16.625], [36.375, 18.375], [31.398, 22.437]], planned_length: 61.4741, driven_length: 61.7924, optimal_time: 20.5975, step_limit: 124, oracle_steps: 64, min_clearance: 2.6685, buffer: 1.0}
    metrics: {closest_obstacle: 2.502, average_visibility: 6.5714, dispersion: 1.7733, characteristic_dimension: 8.1188, tortuosity: 2.6149, score: 0.4506}
  - name: bay-hard-021
    dim: 2
    family: bay
    tier: hard
    step_limit: 105
    start: {position: [13.327, 13.119], heading: 1.064}
    target: {center: [30.365, 30.461], radius: 2.0}
    obstacles:
      - {center: [30.797, 21.626], radius: 1.5}
      - {center: [31.848, 22.696], radius: 1.5}
      - {center: [32.9, 23.766], radius: 1.5}
      - {center: [33.951, 24.836], radius: 1.5}
      - {center: [35.002, 25.906], radius: 1.5}
      - {center: [36.053, 26.976], radius: 1.5}
      - {center: [37.105, 28.046], radius: 1.5}
      - {center: [21.524, 30.737], radius: 1.5}
      - {center: [22.575, 31.807], radius: 1.5}
      - {center: [23.626, 32.877], radius: 1.5}
      - {center: [24.677, 33.947], radius: 1.5}
      - {center: [25.729, 35.017], radius: 1.5}
      - {center: [26.78, 36.087], radius: 1.5}
      - {center: [27.831, 37.157], radius: 1.5}
      - {center: [34.364, 18.122], radius: 1.5}
      - {center: [33.338, 19.129], radius: 1.5}
      - {center: [32.313, 20.137], radius: 1.5}
      - {center: [31.288, 21.144], radius: 1.5}
      - {center: [30.262, 22.151], radius: 1.5}
      - {center: [29.237, 23.159], radius: 1.5}
      - {center: [28.211, 24.166], radius: 1.5}
      - {center: [27.186, 25.174], radius: 1.5}
      - {center: [26.16, 26.181], radius: 1.5}
      - {center: [25.135, 27.189], radius: 1.5}
      - {center: [24.11, 28.196], radius: 1.5}
      - {center: [23.084, 29.203], radius: 1.5}
      - {center: [22.059, 30.211], radius: 1.5}
      - {center: [21.033, 31.218], radius: 1.5}
      - {center: [20.008, 32.226], radius: 1.5}
      - {center: [18.983, 33.233], radius: 1.5}
      - {center: [17.957, 34.241], radius: 1.5}
    oracle: {waypoints: [[13.327, 13.119], [35.625, 14.125], [37.125, 15.125], [38.125, 16.375], [41.125, 27.375], [41.125, 29.375], [39.625, 31.375], [37.625, 32.125], [36.125, 32.125], [30.365, 30.461]], planned_length: 51.2575, driven_length: 52.1289, optimal_time: 17.3763, step_limit: 105, oracle_steps: 55, min_clearance: 2.5795, buffer: 1.0}
    metrics: {closest_obstacle: 2.5019, average_visibility: 6.5958, dispersion: 1.6618, characteristic_dimension: 9.5048, tortuosity: 2.1084, score: 0.4035}
  - name: bay-hard-022
    dim: 2
    family: bay
    tier: hard
    step_limit: 102
    start: {position: [12.783, 35.324], heading: -0.361}
    target: {center: [30.429, 19.963], radius: 2.0}
    obstacles:
      - {center: [21.635, 19.0], radius: 1.5}
      - {center: [22.767, 18.015], radius: 1.5}
      - {center: [23.898, 17.03], radius: 1.5}
      - {center: [25.029, 16.045], radius: 1.5}
      - {center: [26.161, 15.06], radius: 1.5}
      - {center: [27.292, 14.075], radius: 1.5}
      - {center: [28.424, 13.09], radius: 1.5}
      - {center: [30.171, 28.805], radius: 1.5}
      - {center: [31.302, 27.82], radius: 1.5}
      - {center: [32.434, 26.835], radius: 1.5}
      - {center: [33.565, 25.85], radius: 1.5}
      - {center: [34.696, 24.865], radius: 1.5}
      - {center: [35.828, 23.881], radius: 1.5}
      - {center: [36.959, 22.896], radius: 1.5}
      - {center: [18.352, 15.228], radius: 1.5}
      - {center: [19.296, 16.313], radius: 1.5}
      - {center: [20.24, 17.397], radius: 1.5}
      - {center: [21.184, 18.481], radius: 1.5}
      - {center: [22.128, 19.565], radius: 1.5}
      - {center: [23.072, 20.65], radius: 1.5}
      - {center: [24.015, 21.734], radius: 1.5}
      - {center: [24.959, 22.818], radius: 1.5}
      - {center: [25.903, 23.902], radius: 1.5}
      - {center: [26.847, 24.987], radius: 1.5}
      - {center: [27.791, 26.071], radius: 1.5}
      - {center: [28.735, 27.155], radius: 1.5}
      - {center: [29.679, 28.239], radius: 1.5}
      - {center: [30.622, 29.323], radius: 1.5}
      - {center: [31.566, 30.408], radius: 1.5}
      - {center: [32.51, 31.492], radius: 1.5}
      - {center: [33.454, 32.576], radius: 1.5}
    oracle: {waypoints: [[12.783, 35.324], [34.125, 36.625], [35.625, 36.125], [37.125, 34.625], [41.125, 23.125], [40.625, 20.875], [39.125, 19.375], [37.625, 18.875], [35.625, 18.875], [30.429, 19.963]], planned_length: 50.5759, driven_length: 50.5298, optimal_time: 16.8433, step_limit: 102, oracle_steps: 52, min_clearance: 2.5131, buffer: 1.0}
    metrics: {closest_obstacle: 2.5008, average_visibility: 6.5884, dispersion: 1.6765, characteristic_dimension: 9.5065, tortuosity: 2.1618, score: 0.4065}
  - name: bay-hard-023
    dim: 2
    family: bay
    tier: hard
    step_limit: 85
    start: {position: [17.529, 10.27], heading: 1.156}
    target: {center: [22.249, 33.357], radius: 2.0}
    obstacles:
      - {center: [28.395, 25.976], radius: 1.5}
      - {center: [28.696, 27.446], radius: 1.5}
      - {center: [28.996, 28.915], radius: 1.5}
      - {center: [29.296, 30.385], radius: 1.5}
      - {center: [29.597, 31.854], radius: 1.5}
      - {center: [13.699, 28.98], radius: 1.5}
      - {center: [14.0, 30.45], radius: 1.5}
      - {center: [14.3, 31.919], radius: 1.5}
      - {center: [14.6, 33.389], radius: 1.5}
      - {center: [14.901, 34.859], radius: 1.5}
      - {center: [28.395, 25.976], radius: 1.5}
      - {center: [26.926, 26.276], radius: 1.5}
      - {center: [25.456, 26.577], radius: 1.5}
      - {center: [23.986, 26.877], radius: 1.5}
      - {center: [22.517, 27.178], radius: 1.5}
      - {center: [21.047, 27.478], radius: 1.5}
      - {center: [19.578, 27.779], radius: 1.5}
      - {center: [18.108, 28.079], radius: 1.5}
      - {center: [16.638, 28.379], radius: 1.5}
      - {center: [15.169, 28.68], radius: 1.5}
      - {center: [13.699, 28.98], radius: 1.5}
    oracle: {waypoints: [[17.529, 10.27], [31.875, 23.625], [32.875, 26.875], [33.625, 31.625], [33.625, 33.125], [32.375, 34.875], [30.625, 35.875], [28.375, 35.875], [22.249, 33.357]], planned_length: 42.3488, driven_length: 42.4777, optimal_time: 14.1592, step_limit: 85, oracle_steps: 44, min_clearance: 2.2594, buffer: 1.0}
    metrics: {closest_obstacle: 2.5013, average_visibility: 6.5552, dispersion: 1.5439, characteristic_dimension: 9.5225, tortuosity: 1.7971, score: 0.385}
  - name: bay-hard-024
    dim: 2
    family: bay
    tier: hard
    step_limit: 86
    start: {position: [40.017, 20.89], heading: -3.129}
    target: {center: [18.061, 30.053], radius: 2.0}
    obstacles:
      - {center: [26.487, 34.664], radius: 1.5}
      - {center: [25.103, 35.241], radius: 1.5}
      - {center: [23.718, 35.819], radius: 1.5}
      - {center: [22.334, 36.397], radius: 1.5}
      - {center: [20.95, 36.974], radius: 1.5}
      - {center: [20.71, 20.821], radius: 1.5}
      - {center: [19.326, 21.398], radius: 1.5}
      - {center: [17.942, 21.976], radius: 1.5}
      - {center: [16.557, 22.554], radius: 1.5}
      - {center: [15.173, 23.131], radius: 1.5}
      - {center: [26.487, 34.664], radius: 1.5}
      - {center: [25.909, 33.279], radius: 1.5}
      - {center: [25.332, 31.895], radius: 1.5}
      - {center: [24.754, 30.511], radius: 1.5}
      - {center: [24.176, 29.126], radius: 1.5}
      - {center: [23.599, 27.742], radius: 1.5}
      - {center: [23.021, 26.358], radius: 1.5}
      - {center: [22.443, 24.973], radius: 1.5}
      - {center: [21.866, 23.589], radius: 1.5}
      - {center: [21.288, 22.205], radius: 1.5}
      - {center: [20.71, 20.821], radius: 1.5}
    oracle: {waypoints: [[40.017, 20.89], [29.375, 37.625], [27.625, 38.625], [21.375, 41.125], [19.375, 40.875], [17.875, 39.625], [16.875, 38.125], [16.875, 35.875], [18.061, 30.053]], planned_length: 42.5416, driven_length: 42.9059, optimal_time: 14.302, step_limit: 86, oracle_steps: 46, min_clearance: 2.1703, buffer: 1.0}
    metrics: {closest_obstacle: 2.5038, average_visibility: 6.5531, dispersion: 1.5581, characteristic_dimension: 9.5126, tortuosity: 1.7881, score: 0.385}
  - name: bay-hard-025
    dim: 2
    family: bay
    tier: hard
    step_limit: 105
    start: {position: [41.574, 29.172], heading: -2.898}
    target: {center: [16.709, 25.96], radius: 2.0}
    obstacles:
      - {center: [21.827, 33.175], radius: 1.5}
      - {center: [20.339, 32.983], radius: 1.5}
      - {center: [18.851, 32.791], radius: 1.5}
      - {center: [17.364, 32.598], radius: 1.5}
      - {center: [15.876, 32.406], radius: 1.5}
      - {center: [14.388, 32.214], radius: 1.5}
      - {center: [12.901, 32.022], radius: 1.5}
      - {center: [23.492, 20.282], radius: 1.5}
      - {center: [22.005, 20.09], radius: 1.5}
      - {center: [20.517, 19.898], radius: 1.5}
      - {center: [19.029, 19.705], radius: 1.5}
      - {center: [17.542, 19.513], radius: 1.5}
      - {center: [16.054, 19.321], radius: 1.5}
      - {center: [14.566, 19.129], radius: 1.5}
      - {center: [21.186, 38.134], radius: 1.5}
      - {center: [21.37, 36.708], radius: 1.5}
      - {center: [21.554, 35.282], radius: 1.5}
      - {center: [21.739, 33.857], radius: 1.5}
      - {center: [21.923, 32.431], radius: 1.5}
      - {center: [22.107, 31.005], radius: 1.5}
      - {center: [22.291, 29.58], radius: 1.5}
      - {center: [22.475, 28.154], radius: 1.5}
      - {center: [22.659, 26.728], radius: 1.5}
      - {center: [22.844, 25.303], radius: 1.5}
      - {center: [23.028, 23.877], radius: 1.5}
      - {center: [23.212, 22.452], radius: 1.5}
      - {center: [23.396, 21.026], radius: 1.5}
      - {center: [23.58, 19.6], radius: 1.5}
      - {center: [23.765, 18.175], radius: 1.5}
      - {center: [23.949, 16.749], radius: 1.5}
      - {center: [24.133, 15.323], radius: 1.5}
    oracle: {waypoints: [[41.574, 29.172], [26.875, 12.375], [25.625, 11.375], [23.625, 11.125], [12.375, 15.625], [10.875, 17.125], [10.375, 19.625], [11.125, 21.375], [15.625, 25.875], [16.709, 25.96]], planned_length: 52.0794, driven_length: 52.1179, optimal_time: 17.3726, step_limit: 105, oracle_steps: 54, min_clearance: 2.6435, buffer: 1.0}
    metrics: {closest_obstacle: 2.5049, average_visibility: 6.6069, dispersion: 1.619, characteristic_dimension: 9.5139, tortuosity: 2.0772, score: 0.4004}
  - name: bay-hard-026
    dim: 2
    family: bay
    tier: hard
    step_limit: 86
    start: {position: [15.532, 10.557], heading: 1.458}
    target: {center: [28.057, 31.699], radius: 2.0}
    obstacles:
      - {center: [31.451, 22.715], radius: 1.5}
      - {center: [32.216, 24.005], radius: 1.5}
      - {center: [32.98, 25.296], radius: 1.5}
      - {center: [33.745, 26.586], radius: 1.5}
      - {center: [34.509, 27.877], radius: 1.5}
      - {center: [18.546, 30.36], radius: 1.5}
      - {center: [19.31, 31.651], radius: 1.5}
      - {center: [20.075, 32.941], radius: 1.5}
      - {center: [20.839, 34.232], radius: 1.5}
      - {center: [21.604, 35.522], radius: 1.5}
      - {center: [31.451, 22.715], radius: 1.5}
      - {center: [30.161, 23.479], radius: 1.5}
      - {center: [28.87, 24.244], radius: 1.5}
      - {center: [27.58, 25.008], radius: 1.5}
      - {center: [26.289, 25.773], radius: 1.5}
      - {center: [24.999, 26.537], radius: 1.5}
      - {center: [23.708, 27.302], radius: 1.5}
      - {center: [22.417, 28.066], radius: 1.5}
      - {center: [21.127, 28.831], radius: 1.5}
      - {center: [19.836, 29.595], radius: 1.5}
      - {center: [18.546, 30.36], radius: 1.5}
    oracle: {waypoints: [[15.532, 10.557], [14.375, 31.125], [18.375, 38.125], [19.875, 39.375], [22.375, 39.625], [24.375, 38.625], [28.125, 32.875], [28.057, 31.699]], planned_length: 43.4066, driven_length: 42.5967, optimal_time: 14.1989, step_limit: 86, oracle_steps: 44, min_clearance: 2.2224, buffer: 1.0}
    metrics: {closest_obstacle: 2.5013, average_visibility: 6.5723, dispersion: 1.5886, characteristic_dimension: 9.5186, tortuosity: 1.7664, score: 0.3838}
  - name: bay-hard-027
    dim: 2
    family: bay
    tier: hard
    step_limit: 102
    start: {position: [13.048, 35.057], heading: -1.063}
    target: {center: [29.967, 20.951], radius: 2.0}
    obstacles:
      - {center: [21.197, 19.801], radius: 1.5}
      - {center: [22.349, 18.84], radius: 1.5}
      - {center: [23.501, 17.88], radius: 1.5}
      - {center: [24.653, 16.919], radius: 1.5}
      - {center: [25.805, 15.959], radius: 1.5}
      - {center: [26.957, 14.998], radius: 1.5}
      - {center: [28.109, 14.038], radius: 1.5}
      - {center: [29.521, 29.786], radius: 1.5}
      - {center: [30.673, 28.825], radius: 1.5}
      - {center: [31.826, 27.865], radius: 1.5}
      - {center: [32.978, 26.904], radius: 1.5}
      - {center: [34.13, 25.944], radius: 1.5}
      - {center: [35.282, 24.983], radius: 1.5}
      - {center: [36.434, 24.022], radius: 1.5}
      - {center: [17.995, 15.961], radius: 1.5}
      - {center: [18.915, 17.065], radius: 1.5}
      - {center: [19.836, 18.169], radius: 1.5}
      - {center: [20.756, 19.273], radius: 1.5}
      - {center: [21.677, 20.377], radius: 1.5}
      - {center: [22.597, 21.481], radius: 1.5}
      - {center: [23.518, 22.585], radius: 1.5}
      - {center: [24.438, 23.689], radius: 1.5}
      - {center: [25.359, 24.793], radius: 1.5}
      - {center: [26.279, 25.897], radius: 1.5}
      - {center: [27.2, 27.002], radius: 1.5}
      - {center: [28.121, 28.106], radius: 1.5}
      - {center: [29.041, 29.21], radius: 1.5}
      - {center: [29.962, 30.314], radius: 1.5}
      - {center: [30.882, 31.418], radius: 1.5}
      - {center: [31.803, 32.522], radius: 1.5}
      - {center: [32.723, 33.626], radius: 1.5}
    oracle: {waypoints: [[13.048, 35.057], [13.875, 15.125], [14.625, 13.625], [15.875, 12.375], [23.625, 10.375], [28.875, 9.875], [30.375, 10.625], [31.625, 11.875], [32.125, 13.375], [32.125, 15.375], [29.967, 20.951]], planned_length: 49.6766, driven_length: 50.5375, optimal_time: 16.8458, step_limit: 102, oracle_steps: 52, min_clearance: 2.7112, buffer: 1.0}
    metrics: {closest_obstacle: 2.5029, average_visibility: 6.587, dispersion: 1.72, characteristic_dimension: 9.516, tortuosity: 2.2552, score: 0.4112}
  - name: bay-hard-028
    dim: 2
    family: bay
    tier: hard
    step_limit: 124
    start: {position: [12.922, 13.951], heading: 0.508}
    target: {center: [30.378, 29.609], radius: 2.0}
    obstacles:
      - {center: [29.584, 21.508], radius: 1.5}
      - {center: [30.701, 22.51], radius: 1.5}
      - {center: [31.817, 23.511], radius: 1.5}
      - {center: [32.934, 24.513], radius: 1.5}
      - {center: [34.05, 25.514], radius: 1.5}
      - {center: [35.167, 26.516], radius: 1.5}
      - {center: [36.284, 27.517], radius: 1.5}
      - {center: [37.4, 28.519], radius: 1.5}
      - {center: [38.517, 29.521], radius: 1.5}
      - {center: [22.239, 29.697], radius: 1.5}
      - {center: [23.356, 30.698], radius: 1.5}
      - {center: [24.472, 31.7], radius: 1.5}
      - {center: [25.589, 32.701], radius: 1.5}
      - {center: [26.706, 33.703], radius: 1.5}
      - {center: [27.822, 34.704], radius: 1.5}
      - {center: [28.939, 35.706], radius: 1.5}
      - {center: [30.055, 36.708], radius: 1.5}
      - {center: [31.172, 37.709], radius: 1.5}
      - {center: [36.261, 14.064], radius: 1.5}
      - {center: [35.275, 15.163], radius: 1.5}
      - {center: [34.29, 16.262], radius: 1.5}
      - {center: [33.304, 17.36], radius: 1.5}
      - {center: [32.318, 18.459], radius: 1.5}
      - {center: [31.333, 19.558], radius: 1.5}
      - {center: [30.347, 20.657], radius: 1.5}
      - {center: [29.361, 21.756], radius: 1.5}
      - {center: [28.376, 22.855], radius: 1.5}
      - {center: [27.39, 23.954], radius: 1.5}
      - {center: [26.404, 25.053], radius: 1.5}
      - {center: [25.419, 26.152], radius: 1.5}
      - {center: [24.433, 27.251], radius: 1.5}
      - {center: [23.447, 28.35], radius: 1.5}
      - {center: [22.462, 29.448], radius: 1.5}
      - {center: [21.476, 30.547], radius: 1.5}
      - {center: [20.49, 31.646], radius: 1.5}
      - {center: [19.505, 32.745], radius: 1.5}
      - {center: [18.519, 33.844], radius: 1.5}
      - {center: [17.533, 34.943], radius: 1.5}
      - {center: [16.548, 36.042], radius: 1.5}
      - {center: [15.562, 37.141], radius: 1.5}
    oracle: {waypoints: [[12.922, 13.951], [11.375, 37.625], [12.125, 39.375], [13.625, 40.875], [16.625, 41.375], [31.875, 41.875], [33.875, 40.875], [35.125, 39.125], [35.375, 37.125], [34.375, 35.125], [30.378, 29.609]], planned_length: 61.4995, driven_length: 61.9055, optimal_time: 20.6352, step_limit: 124, oracle_steps: 65, min_clearance: 2.7399, buffer: 1.0}
    metrics: {closest_obstacle: 2.5019, average_visibility: 6.576, dispersion: 1.7814, characteristic_dimension: 8.0435, tortuosity: 2.6226, score: 0.4523}
  - name: bay-hard-029
    dim: 2
    family: bay
    tier: hard
    step_limit: 85
    start: {position: [23.41, 41.091], heading: -1.753}
    target: {center: [27.862, 18.673], radius: 2.0}
    obstacles:
      - {center: [19.337, 23.097], radius: 1.5}
      - {center: [19.629, 21.626], radius: 1.5}
      - {center: [19.921, 20.155], radius: 1.5}
      - {center: [20.214, 18.683], radius: 1.5}
      - {center: [20.506, 17.212], radius: 1.5}
      - {center: [34.05, 26.019], radius: 1.5}
      - {center: [34.342, 24.547], radius: 1.5}
      - {center: [34.634, 23.076], radius: 1.5}
      - {center: [34.926, 21.605], radius: 1.5}
      - {center: [35.218, 20.134], radius: 1.5}
      - {center: [19.337, 23.097], radius: 1.5}
      - {center: [20.808, 23.389], radius: 1.5}
      - {center: [22.28, 23.681], radius: 1.5}
      - {center: [23.751, 23.974], radius: 1.5}
      - {center: [25.222, 24.266], radius: 1.5}
      - {center: [26.693, 24.558], radius: 1.5}
      - {center: [28.165, 24.85], radius: 1.5}
      - {center: [29.636, 25.142], radius: 1.5}
      - {center: [31.107, 25.434], radius: 1.5}
      - {center: [32.579, 25.727], radius: 1.5}
      - {center: [34.05, 26.019], radius: 1.5}
    oracle: {waypoints: [[23.41, 41.091], [36.875, 28.875], [37.625, 28.125], [38.375, 25.375], [39.375, 19.625], [38.625, 17.875], [37.125, 16.375], [35.625, 16.125], [33.875, 16.125], [27.862, 18.673]], planned_length: 41.7546, driven_length: 42.0335, optimal_time: 14.0112, step_limit: 85, oracle_steps: 45, min_clearance: 2.1845, buffer: 1.0}
    metrics: {closest_obstacle: 2.5034, average_visibility: 6.5386, dispersion: 1.574, characteristic_dimension: 9.5083, tortuosity: 1.8269, score: 0.3882}
  - name: bay-hard-030
    dim: 2
    family: bay
    tier: hard
    step_limit: 103
    start: {position: [40.549, 28.365], heading: 3.106}
    target: {center: [17.932, 23.173], radius: 2.0}
    obstacles:
      - {center: [22.326, 30.851], radius: 1.5}
      - {center: [20.864, 30.515], radius: 1.5}
      - {center: [19.402, 30.179], radius: 1.5}
      - {center: [17.94, 29.844], radius: 1.5}
      - {center: [16.478, 29.508], radius: 1.5}
      - {center: [15.016, 29.173], radius: 1.5}
      - {center: [13.554, 28.837], radius: 1.5}
      - {center: [25.235, 18.18], radius: 1.5}
      - {center: [23.773, 17.845], radius: 1.5}
      - {center: [22.311, 17.509], radius: 1.5}
      - {center: [20.849, 17.173], radius: 1.5}
      - {center: [19.387, 16.838], radius: 1.5}
      - {center: [17.925, 16.502], radius: 1.5}
      - {center: [16.463, 16.166], radius: 1.5}
      - {center: [21.207, 35.724], radius: 1.5}
      - {center: [21.529, 34.323], radius: 1.5}
      - {center: [21.851, 32.922], radius: 1.5}
      - {center: [22.172, 31.521], radius: 1.5}
      - {center: [22.494, 30.12], radius: 1.5}
      - {center: [22.815, 28.719], radius: 1.5}
      - {center: [23.137, 27.317], radius: 1.5}
      - {center: [23.459, 25.916], radius: 1.5}
      - {center: [23.78, 24.515], radius: 1.5}
      - {center: [24.102, 23.114], radius: 1.5}
      - {center: [24.424, 21.713], radius: 1.5}
      - {center: [24.745, 20.312], radius: 1.5}
      - {center: [25.067, 18.911], radius: 1.5}
      - {center: [25.388, 17.51], radius: 1.5}
      - {center: [25.71, 16.109], radius: 1.5}
      - {center: [26.032, 14.708], radius: 1.5}
      - {center: [26.353, 13.307], radius: 1.5}
    oracle: {waypoints: [[40.549, 28.365], [22.625, 39.625], [20.375, 39.875], [18.625, 38.875], [10.125, 31.125], [9.375, 29.125], [9.875, 26.875], [13.375, 23.125], [17.932, 23.173]], planned_length: 51.0772, driven_length: 51.1503, optimal_time: 17.0501, step_limit: 103, oracle_steps: 53, min_clearance: 2.5361, buffer: 1.0}
    metrics: {closest_obstacle: 2.5018, average_visibility: 6.6008, dispersion: 1.7184, characteristic_dimension: 9.5047, tortuosity: 2.2011, score: 0.4088}
  - name: bay-hard-031
    dim: 2
    family: bay
    tier: hard
    step_limit: 106
    start: {position: [9.422, 17.23], heading: 0.7}
    target: {center: [32.462, 25.027], radius: 2.0}
    obstacles:
      - {center: [28.862, 16.947], radius: 1.5}
      - {center: [30.283, 17.427], radius: 1.5}
      - {center: [31.704, 17.908], radius: 1.5}
      - {center: [33.125, 18.389], radius: 1.5}
      - {center: [34.545, 18.87], radius: 1.5}
      - {center: [35.966, 19.351], radius: 1.5}
      - {center: [37.387, 19.831], radius: 1.5}
      - {center: [24.695, 29.261], radius: 1.5}
      - {center: [26.116, 29.741], radius: 1.5}
      - {center: [27.537, 30.222], radius: 1.5}
      - {center: [28.958, 30.703], radius: 1.5}
      - {center: [30.379, 31.184], radius: 1.5}
      - {center: [31.799, 31.665], radius: 1.5}
      - {center: [33.22, 32.145], radius: 1.5}
      - {center: [30.465, 12.21], radius: 1.5}
      - {center: [30.004, 13.572], radius: 1.5}
      - {center: [29.543, 14.934], radius: 1.5}
      - {center: [29.082, 16.295], radius: 1.5}
      - {center: [28.622, 17.657], radius: 1.5}
      - {center: [28.161, 19.019], radius: 1.5}
      - {center: [27.7, 20.38], radius: 1.5}
      - {center: [27.239, 21.742], radius: 1.5}
      - {center: [26.779, 23.104], radius: 1.5}
      - {center: [26.318, 24.465], radius: 1.5}
      - {center: [25.857, 25.827], radius: 1.5}
      - {center: [25.396, 27.189], radius: 1.5}
      - {center: [24.936, 28.55], radius: 1.5}
      - {center: [24.475, 29.912], radius: 1.5}
      - {center: [24.014, 31.274], radius: 1.5}
      - {center: [23.553, 32.635], radius: 1.5}
      - {center: [23.092, 33.997], radius: 1.5}
    oracle: {waypoints: [[9.422, 17.23], [29.625, 8.125], [31.375, 8.125], [32.875, 8.875], [41.125, 17.875], [41.625, 20.125], [40.875, 22.125], [37.375, 25.125], [32.462, 25.027]], planned_length: 51.7607, driven_length: 52.7943, optimal_time: 17.5981, step_limit: 106, oracle_steps: 56, min_clearance: 2.6368, buffer: 1.0}
    metrics: {closest_obstacle: 2.5128, average_visibility: 6.6109, dispersion: 1.6842, characteristic_dimension: 9.5225, tortuosity: 2.128, score: 0.4038}
  - name: bay-hard-032
    dim: 2
    family: bay
    tier: hard
    step_limit: 128
    start: {position: [41.266, 27.193], heading: -3.053}
    target: {center: [16.007, 28.088], radius: 2.0}
    obstacles:
      - {center: [22.198, 33.372], radius: 1.5}
      - {center: [20.698, 33.425], radius: 1.5}
      - {center: [19.199, 33.478], radius: 1.5}
      - {center: [17.7, 33.531], radius: 1.5}
      - {center: [16.201, 33.584], radius: 1.5}
      - {center: [14.702, 33.637], radius: 1.5}
      - {center: [13.203, 33.691], radius: 1.5}
      - {center: [11.704, 33.744], radius: 1.5}
      - {center: [10.205, 33.797], radius: 1.5}
      - {center: [21.808, 22.379], radius: 1.5}
      - {center: [20.309, 22.432], radius: 1.5}
      - {center: [18.81, 22.485], radius: 1.5}
      - {center: [17.311, 22.538], radius: 1.5}
      - {center: [15.812, 22.591], radius: 1.5}
      - {center: [14.313, 22.644], radius: 1.5}
      - {center: [12.814, 22.697], radius: 1.5}
      - {center: [11.315, 22.75], radius: 1.5}
      - {center: [9.816, 22.804], radius: 1.5}
      - {center: [22.551, 43.366], radius: 1.5}
      - {center: [22.499, 41.89], radius: 1.5}
      - {center: [22.447, 40.415], radius: 1.5}
      - {center: [22.395, 38.94], radius: 1.5}
      - {center: [22.342, 37.465], radius: 1.5}
      - {center: [22.29, 35.989], radius: 1.5}
      - {center: [22.238, 34.514], radius: 1.5}
      - {center: [22.186, 33.039], radius: 1.5}
      - {center: [22.133, 31.564], radius: 1.5}
      - {center: [22.081, 30.088], radius: 1.5}
      - {center: [22.029, 28.613], radius: 1.5}
      - {center: [21.977, 27.138], radius: 1.5}
      - {center: [21.925, 25.663], radius: 1.5}
      - {center: [21.872, 24.187], radius: 1.5}
      - {center: [21.82, 22.712], radius: 1.5}
      - {center: [21.768, 21.237], radius: 1.5}
      - {center: [21.716, 19.762], radius: 1.5}
      - {center: [21.663, 18.286], radius: 1.5}
      - {center: [21.611, 16.811], radius: 1.5}
      - {center: [21.559, 15.336], radius: 1.5}
      - {center: [21.507, 13.86], radius: 1.5}
      - {center: [21.454, 12.385], radius: 1.5}
    oracle: {waypoints: [[41.266, 27.193], [23.875, 9.125], [22.625, 8.375], [20.125, 8.375], [18.125, 9.875], [6.625, 20.125], [5.625, 22.375], [5.875, 24.125], [6.875, 25.625], [10.375, 28.125], [16.007, 28.088]], planned_length: 62.9066, driven_length: 63.8501, optimal_time: 21.2834, step_limit: 128, oracle_steps: 66, min_clearance: 2.5189, buffer: 1.0}
    metrics: {closest_obstacle: 2.5049, average_visibility: 6.5762, dispersion: 1.9605, characteristic_dimension: 8.0183, tortuosity: 2.4889, score: 0.453}
  - name: bay-hard-033
    dim: 2
    family: bay
    tier: hard
    step_limit: 127
    start: {position: [9.63, 32.077], heading: 0.091}
    target: {center: [32.191, 21.719], radius: 2.0}
    obstacles:
      - {center: [24.443, 19.224], radius: 1.5}
      - {center: [25.806, 18.599], radius: 1.5}
      - {center: [27.17, 17.973], radius: 1.5}
      - {center: [28.533, 17.347], radius: 1.5}
      - {center: [29.896, 16.721], radius: 1.5}
      - {center: [31.259, 16.095], radius: 1.5}
      - {center: [32.622, 15.469], radius: 1.5}
      - {center: [33.986, 14.843], radius: 1.5}
      - {center: [35.349, 14.218], radius: 1.5}
      - {center: [29.033, 29.221], radius: 1.5}
      - {center: [30.396, 28.595], radius: 1.5}
      - {center: [31.759, 27.969], radius: 1.5}
      - {center: [33.122, 27.344], radius: 1.5}
      - {center: [34.486, 26.718], radius: 1.5}
      - {center: [35.849, 26.092], radius: 1.5}
      - {center: [37.212, 25.466], radius: 1.5}
      - {center: [38.575, 24.84], radius: 1.5}
      - {center: [39.938, 24.214], radius: 1.5}
      - {center: [20.271, 10.136], radius: 1.5}
      - {center: [20.887, 11.478], radius: 1.5}
      - {center: [21.503, 12.82], radius: 1.5}
      - {center: [22.119, 14.161], radius: 1.5}
      - {center: [22.734, 15.503], radius: 1.5}
      - {center: [23.35, 16.844], radius: 1.5}
      - {center: [23.966, 18.186], radius: 1.5}
      - {center: [24.582, 19.527], radius: 1.5}
      - {center: [25.198, 20.869], radius: 1.5}
      - {center: [25.814, 22.21], radius: 1.5}
      - {center: [26.43, 23.552], radius: 1.5}
      - {center: [27.046, 24.894], radius: 1.5}
      - {center: [27.662, 26.235], radius: 1.5}
      - {center: [28.278, 27.577], radius: 1.5}
      - {center: [28.894, 28.918], radius: 1.5}
      - {center: [29.51, 30.26], radius: 1.5}
      - {center: [30.126, 31.601], radius: 1.5}
      - {center: [30.741, 32.943], radius: 1.5}
      - {center: [31.357, 34.284], radius: 1.5}
      - {center: [31.973, 35.626], radius: 1.5}
      - {center: [32.589, 36.968], radius: 1.5}
      - {center: [33.205, 38.309], radius: 1.5}
    oracle: {waypoints: [[9.63, 32.077], [16.625, 8.125], [18.375, 6.375], [19.875, 6.125], [21.625, 6.125], [37.375, 10.625], [38.625, 11.625], [39.375, 13.375], [39.375, 15.375], [38.625, 16.625], [33.375, 21.625], [32.191, 21.719]], planned_length: 62.4785, driven_length: 63.2188, optimal_time: 21.0729, step_limit: 127, oracle_steps: 67, min_clearance: 2.6171, buffer: 1.0}
    metrics: {closest_obstacle: 2.5018, average_visibility: 6.5706, dispersion: 1.9602, characteristic_dimension: 8.0214, tortuosity: 2.5167, score: 0.4541}
  - name: bay-hard-034
    dim: 2
    family: bay
    tier: hard
    step_limit: 103
    start: {position: [21.878, 10.168], heading: 1.662}
    target: {center: [22.917, 34.556], radius: 2.0}
    obstacles:
      - {center: [29.155, 28.285], radius: 1.5}
      - {center: [29.219, 29.784], radius: 1.5}
      - {center: [29.283, 31.282], radius: 1.5}
      - {center: [29.347, 32.781], radius: 1.5}
      - {center: [29.411, 34.28], radius: 1.5}
      - {center: [29.475, 35.778], radius: 1.5}
      - {center: [29.538, 37.277], radius: 1.5}
      - {center: [16.167, 28.838], radius: 1.5}
      - {center: [16.231, 30.337], radius: 1.5}
      - {center: [16.295, 31.836], radius: 1.5}
      - {center: [16.359, 33.334], radius: 1.5}
      - {center: [16.422, 34.833], radius: 1.5}
      - {center: [16.486, 36.332], radius: 1.5}
      - {center: [16.55, 37.83], radius: 1.5}
      - {center: [34.151, 28.072], radius: 1.5}
      - {center: [32.715, 28.134], radius: 1.5}
      - {center: [31.278, 28.195], radius: 1.5}
      - {center: [29.842, 28.256], radius: 1.5}
      - {center: [28.406, 28.317], radius: 1.5}
      - {center: [26.97, 28.378], radius: 1.5}
      - {center: [25.534, 28.439], radius: 1.5}
      - {center: [24.097, 28.501], radius: 1.5}
      - {center: [22.661, 28.562], radius: 1.5}
      - {center: [21.225, 28.623], radius: 1.5}
      - {center: [19.789, 28.684], radius: 1.5}
      - {center: [18.353, 28.745], radius: 1.5}
      - {center: [16.916, 28.807], radius: 1.5}
      - {center: [15.48, 28.868], radius: 1.5}
      - {center: [14.044, 28.929], radius: 1.5}
      - {center: [12.608, 28.99], radius: 1.5}
      - {center: [11.172, 29.051], radius: 1.5}
    oracle: {waypoints: [[21.878, 10.168], [37.875, 26.125], [38.375, 28.375], [37.625, 30.375], [32.875, 39.625], [31.625, 40.875], [29.875, 41.375], [27.875, 41.125], [26.125, 39.625], [22.917, 34.556]], planned_length: 51.3412, driven_length: 51.4832, optimal_time: 17.1611, step_limit: 103, oracle_steps: 54, min_clearance: 2.5788, buffer: 1.0}
    metrics: {closest_obstacle: 2.5048, average_visibility: 6.5951, dispersion: 1.6425, characteristic_dimension: 9.5116, tortuosity: 2.1033, score: 0.4026}
  - name: bay-hard-035
    dim: 2
    family: bay
    tier: hard
    step_limit: 88
    start: {position: [17.598, 8.635], heading: 1.524}
    target: {center: [25.021, 32.658], radius: 2.0}
    obstacles:
      - {center: [30.415, 24.711], radius: 1.5}
      - {center: [30.858, 26.144], radius: 1.5}
      - {center: [31.301, 27.578], radius: 1.5}
      - {center: [31.744, 29.011], radius: 1.5}
      - {center: [32.187, 30.444], radius: 1.5}
      - {center: [16.084, 29.139], radius: 1.5}
      - {center: [16.527, 30.572], radius: 1.5}
      - {center: [16.969, 32.006], radius: 1.5}
      - {center: [17.412, 33.439], radius: 1.5}
      - {center: [17.855, 34.872], radius: 1.5}
      - {center: [30.415, 24.711], radius: 1.5}
      - {center: [28.982, 25.154], radius: 1.5}
      - {center: [27.549, 25.597], radius: 1.5}
      - {center: [26.116, 26.04], radius: 1.5}
      - {center: [24.683, 26.482], radius: 1.5}
      - {center: [23.25, 26.925], radius: 1.5}
      - {center: [21.816, 27.368], radius: 1.5}
      - {center: [20.383, 27.811], radius: 1.5}
      - {center: [18.95, 28.254], radius: 1.5}
      - {center: [17.517, 28.696], radius: 1.5}
      - {center: [16.084, 29.139], radius: 1.5}
    oracle: {waypoints: [[17.598, 8.635], [33.875, 22.375], [36.375, 30.125], [35.875, 32.375], [34.875, 33.625], [32.875, 34.625], [30.625, 34.375], [25.021, 32.658]], planned_length: 43.7109, driven_length: 43.5784, optimal_time: 14.5261, step_limit: 88, oracle_steps: 46, min_clearance: 2.2153, buffer: 1.0}
    metrics: {closest_obstacle: 2.5101, average_visibility: 6.5667, dispersion: 1.5114, characteristic_dimension: 9.5185, tortuosity: 1.7384, score: 0.3799}
  - name: bay-hard-036
    dim: 2
    family: bay
    tier: hard
    step_limit: 88
    start: {position: [14.851, 11.273], heading: 0.85}
    target: {center: [29.192, 31.398], radius: 2.0}
    obstacles:
      - {center: [31.818, 22.159], radius: 1.5}
      - {center: [32.688, 23.381], radius: 1.5}
      - {center: [33.559, 24.602], radius: 1.5}
      - {center: [34.429, 25.824], radius: 1.5}
      - {center: [35.3, 27.046], radius: 1.5}
      - {center: [19.602, 30.864], radius: 1.5}
      - {center: [20.472, 32.086], radius: 1.5}
      - {center: [21.343, 33.307], radius: 1.5}
      - {center: [22.213, 34.529], radius: 1.5}
      - {center: [23.084, 35.75], radius: 1.5}
      - {center: [31.818, 22.159], radius: 1.5}
      - {center: [30.596, 23.03], radius: 1.5}
      - {center: [29.375, 23.9], radius: 1.5}
      - {center: [28.153, 24.771], radius: 1.5}
      - {center: [26.931, 25.641], radius: 1.5}
      - {center: [25.71, 26.512], radius: 1.5}
      - {center: [24.488, 27.382], radius: 1.5}
      - {center: [23.267, 28.253], radius: 1.5}
      - {center: [22.045, 29.123], radius: 1.5}
      - {center: [20.824, 29.994], radius: 1.5}
      - {center: [19.602, 30.864], radius: 1.5}
    oracle: {waypoints: [[14.851, 11.273], [15.625, 32.125], [19.625, 38.125], [21.125, 39.375], [22.875, 39.875], [24.625, 39.625], [25.625, 38.875], [29.125, 35.375], [29.192, 31.398]], planned_length: 43.7951, driven_length: 43.7616, optimal_time: 14.5872, step_limit: 88, oracle_steps: 46, min_clearance: 2.311, buffer: 1.0}
    metrics: {closest_obstacle: 2.5068, average_visibility: 6.59, dispersion: 1.6045, characteristic_dimension: 9.5074, tortuosity: 1.7722, score: 0.384}
  - name: bay-hard-037
    dim: 2
    family: bay
    tier: hard
    step_limit: 83
    start: {position: [15.222, 12.582], heading: 1.067}
    target: {center: [29.432, 30.067], radius: 2.0}
    obstacles:
      - {center: [31.468, 20.68], radius: 1.5}
      - {center: [32.414, 21.844], radius: 1.5}
      - {center: [33.36, 23.008], radius: 1.5}
      - {center: [34.306, 24.172], radius: 1.5}
      - {center: [35.252, 25.336], radius: 1.5}
      - {center: [19.827, 30.141], radius: 1.5}
      - {center: [20.773, 31.305], radius: 1.5}
      - {center: [21.719, 32.469], radius: 1.5}
      - {center: [22.665, 33.633], radius: 1.5}
      - {center: [23.611, 34.797], radius: 1.5}
      - {center: [31.468, 20.68], radius: 1.5}
      - {center: [30.304, 21.626], radius: 1.5}
      - {center: [29.139, 22.572], radius: 1.5}
      - {center: [27.975, 23.518], radius: 1.5}
      - {center: [26.811, 24.464], radius: 1.5}
      - {center: [25.647, 25.41], radius: 1.5}
      - {center: [24.483, 26.356], radius: 1.5}
      - {center: [23.319, 27.302], radius: 1.5}
      - {center: [22.155, 28.249], radius: 1.5}
      - {center: [20.991, 29.195], radius: 1.5}
      - {center: [19.827, 30.141], radius: 1.5}
    oracle: {waypoints: [[15.222, 12.582], [15.875, 31.625], [21.125, 38.125], [22.875, 38.875], [24.625, 38.875], [26.375, 37.875], [29.375, 33.375], [29.432, 30.067]], planned_length: 41.7959, driven_length: 41.1663, optimal_time: 13.7221, step_limit: 83, oracle_steps: 43, min_clearance: 2.1339, buffer: 1.0}
    metrics: {closest_obstacle: 2.5008, average_visibility: 6.5523, dispersion: 1.6686, characteristic_dimension: 9.5026, tortuosity: 1.855, score: 0.3921}
  - name: bay-hard-038
    dim: 2
    family: bay
    tier: hard
    step_limit: 85
    start: {position: [13.216, 36.448], heading: -0.627}
    target: {center: [30.329, 19.823], radius: 2.0}
    obstacles:
      - {center: [20.799, 18.625], radius: 1.5}
      - {center: [21.875, 17.579], radius: 1.5}
      - {center: [22.951, 16.534], radius: 1.5}
      - {center: [24.027, 15.489], radius: 1.5}
      - {center: [25.103, 14.444], radius: 1.5}
      - {center: [31.251, 29.383], radius: 1.5}
      - {center: [32.327, 28.338], radius: 1.5}
      - {center: [33.403, 27.293], radius: 1.5}
      - {center: [34.479, 26.248], radius: 1.5}
      - {center: [35.555, 25.203], radius: 1.5}
      - {center: [20.799, 18.625], radius: 1.5}
      - {center: [21.844, 19.701], radius: 1.5}
      - {center: [22.89, 20.776], radius: 1.5}
      - {center: [23.935, 21.852], radius: 1.5}
      - {center: [24.98, 22.928], radius: 1.5}
      - {center: [26.025, 24.004], radius: 1.5}
      - {center: [27.07, 25.08], radius: 1.5}
      - {center: [28.116, 26.156], radius: 1.5}
      - {center: [29.161, 27.232], radius: 1.5}
      - {center: [30.206, 28.308], radius: 1.5}
      - {center: [31.251, 29.383], radius: 1.5}
    oracle: {waypoints: [[13.216, 36.448], [32.875, 33.375], [39.125, 27.375], [39.625, 25.625], [39.625, 24.125], [38.375, 22.125], [33.875, 19.875], [30.329, 19.823]], planned_length: 42.8176, driven_length: 42.2819, optimal_time: 14.094, step_limit: 85, oracle_steps: 44, min_clearance: 2.1418, buffer: 1.0}
    metrics: {closest_obstacle: 2.5053, average_visibility: 6.5679, dispersion: 1.5838, characteristic_dimension: 9.5094, tortuosity: 1.7946, score: 0.3856}
  - name: bay-hard-039
    dim: 2
    family: bay
    tier: hard
    step_limit: 125
    start: {position: [34.917, 11.651], heading: 1.737}
    target: {center: [21.77, 30.915], radius: 2.0}
    obstacles:
      - {center: [29.695, 29.06], radius: 1.5}
      - {center: [28.849, 30.299], radius: 1.5}
      - {center: [28.004, 31.538], radius: 1.5}
      - {center: [27.158, 32.777], radius: 1.5}
      - {center: [26.313, 34.016], radius: 1.5}
      - {center: [25.467, 35.255], radius: 1.5}
      - {center: [24.622, 36.493], radius: 1.5}
      - {center: [23.776, 37.732], radius: 1.5}
      - {center: [22.93, 38.971], radius: 1.5}
      - {center: [20.609, 22.859], radius: 1.5}
      - {center: [19.764, 24.098], radius: 1.5}
      - {center: [18.918, 25.337], radius: 1.5}
      - {center: [18.073, 26.576], radius: 1.5}
      - {center: [17.227, 27.815], radius: 1.5}
      - {center: [16.381, 29.054], radius: 1.5}
      - {center: [15.536, 30.293], radius: 1.5}
      - {center: [14.69, 31.532], radius: 1.5}
      - {center: [13.845, 32.771], radius: 1.5}
      - {center: [37.955, 34.697], radius: 1.5}
      - {center: [36.735, 33.865], radius: 1.5}
      - {center: [35.516, 33.033], radius: 1.5}
      - {center: [34.297, 32.2], radius: 1.5}
      - {center: [33.077, 31.368], radius: 1.5}
      - {center: [31.858, 30.536], radius: 1.5}
      - {center: [30.639, 29.704], radius: 1.5}
      - {center: [29.42, 28.872], radius: 1.5}
      - {center: [28.2, 28.04], radius: 1.5}
      - {center: [26.981, 27.208], radius: 1.5}
      - {center: [25.762, 26.375], radius: 1.5}
      - {center: [24.542, 25.543], radius: 1.5}
      - {center: [23.323, 24.711], radius: 1.5}
      - {center: [22.104, 23.879], radius: 1.5}
      - {center: [20.885, 23.047], radius: 1.5}
      - {center: [19.665, 22.215], radius: 1.5}
      - {center: [18.446, 21.383], radius: 1.5}
      - {center: [17.227, 20.55], radius: 1.5}
      - {center: [16.007, 19.718], radius: 1.5}
      - {center: [14.788, 18.886], radius: 1.5}
      - {center: [13.569, 18.054], radius: 1.5}
      - {center: [12.35, 17.222], radius: 1.5}
    oracle: {waypoints: [[34.917, 11.651], [11.375, 13.125], [9.625, 14.125], [8.375, 15.875], [8.125, 17.625], [9.875, 34.125], [11.125, 35.875], [12.875, 36.875], [14.875, 36.875], [16.875, 35.625], [21.77, 30.915]], planned_length: 61.4322, driven_length: 62.4511, optimal_time: 20.817, step_limit: 125, oracle_steps: 66, min_clearance: 2.7225, buffer: 1.0}
    metrics: {closest_obstacle: 2.5181, average_visibility: 6.5765, dispersion: 1.7571, characteristic_dimension: 8.1413, tortuosity: 2.634, score: 0.4496}
  - name: bay-hard-040
    dim: 2
    family: bay
    tier: hard
    step_limit: 88
    start: {position: [31.642, 40.347], heading: -2.261}
    target: {center: [20.557, 17.734], radius: 2.0}
    obstacles:
      - {center: [16.464, 26.423], radius: 1.5}
      - {center: [15.804, 25.076], radius: 1.5}
      - {center: [15.143, 23.729], radius: 1.5}
      - {center: [14.483, 22.382], radius: 1.5}
      - {center: [13.823, 21.035], radius: 1.5}
      - {center: [29.933, 19.82], radius: 1.5}
      - {center: [29.273, 18.473], radius: 1.5}
      - {center: [28.612, 17.127], radius: 1.5}
      - {center: [27.952, 15.78], radius: 1.5}
      - {center: [27.292, 14.433], radius: 1.5}
      - {center: [16.464, 26.423], radius: 1.5}
      - {center: [17.811, 25.762], radius: 1.5}
      - {center: [19.158, 25.102], radius: 1.5}
      - {center: [20.505, 24.442], radius: 1.5}
      - {center: [21.851, 23.782], radius: 1.5}
      - {center: [23.198, 23.121], radius: 1.5}
      - {center: [24.545, 22.461], radius: 1.5}
      - {center: [25.892, 21.801], radius: 1.5}
      - {center: [27.239, 21.141], radius: 1.5}
      - {center: [28.586, 20.481], radius: 1.5}
      - {center: [29.933, 19.82], radius: 1.5}
    oracle: {waypoints: [[31.642, 40.347], [34.125, 19.375], [31.625, 13.875], [30.125, 11.375], [28.125, 10.375], [26.125, 10.375], [24.625, 11.375], [20.625, 16.125], [20.557, 17.734]], planned_length: 43.9346, driven_length: 43.6192, optimal_time: 14.5397, step_limit: 88, oracle_steps: 46, min_clearance: 2.2461, buffer: 1.0}
    metrics: {closest_obstacle: 2.5004, average_visibility: 6.5821, dispersion: 1.5706, characteristic_dimension: 9.5054, tortuosity: 1.7446, score: 0.3819}
  - name: bay-hard-041
    dim: 2
    family: bay
    tier: hard
    step_limit: 125
    start: {position: [11.501, 17.773], heading: 0.394}
    target: {center: [35.711, 18.322], radius: 2.0}
    obstacles:
      - {center: [29.838, 12.687], radius: 1.5}
      - {center: [31.337, 12.721], radius: 1.5}
      - {center: [32.837, 12.755], radius: 1.5}
      - {center: [34.336, 12.789], radius: 1.5}
      - {center: [35.836, 12.823], radius: 1.5}
      - {center: [37.336, 12.857], radius: 1.5}
      - {center: [38.835, 12.891], radius: 1.5}
      - {center: [40.335, 12.925], radius: 1.5}
      - {center: [41.835, 12.96], radius: 1.5}
      - {center: [29.588, 23.684], radius: 1.5}
      - {center: [31.088, 23.718], radius: 1.5}
      - {center: [32.587, 23.753], radius: 1.5}
      - {center: [34.087, 23.787], radius: 1.5}
      - {center: [35.587, 23.821], radius: 1.5}
      - {center: [37.086, 23.855], radius: 1.5}
      - {center: [38.586, 23.889], radius: 1.5}
      - {center: [40.085, 23.923], radius: 1.5}
      - {center: [41.585, 23.957], radius: 1.5}
      - {center: [30.065, 2.69], radius: 1.5}
      - {center: [30.031, 4.166], radius: 1.5}
      - {center: [29.998, 5.641], radius: 1.5}
      - {center: [29.964, 7.117], radius: 1.5}
      - {center: [29.931, 8.593], radius: 1.5}
      - {center: [29.897, 10.069], radius: 1.5}
      - {center: [29.864, 11.545], radius: 1.5}
      - {center: [29.83, 13.021], radius: 1.5}
      - {center: [29.797, 14.496], radius: 1.5}
      - {center: [29.763, 15.972], radius: 1.5}
      - {center: [29.73, 17.448], radius: 1.5}
      - {center: [29.696, 18.924], radius: 1.5}
      - {center: [29.663, 20.4], radius: 1.5}
      - {center: [29.629, 21.875], radius: 1.5}
      - {center: [29.596, 23.351], radius: 1.5}
      - {center: [29.562, 24.827], radius: 1.5}
      - {center: [29.529, 26.303], radius: 1.5}
      - {center: [29.495, 27.779], radius: 1.5}
      - {center: [29.462, 29.254], radius: 1.5}
      - {center: [29.428, 30.73], radius: 1.5}
      - {center: [29.395, 32.206], radius: 1.5}
      - {center: [29.361, 33.682], radius: 1.5}
    oracle: {waypoints: [[11.501, 17.773], [26.375, 36.375], [27.375, 37.375], [29.875, 37.875], [31.625, 37.125], [44.375, 26.875], [45.375, 25.625], [45.625, 24.125], [45.625, 22.875], [44.625, 21.125], [40.125, 18.375], [35.711, 18.322]], planned_length: 62.1195, driven_length: 62.3212, optimal_time: 20.7737, step_limit: 125, oracle_steps: 64, min_clearance: 2.6034, buffer: 1.0}
    metrics: {closest_obstacle: 2.5021, average_visibility: 6.5262, dispersion: 2.088, characteristic_dimension: 6.9163, tortuosity: 2.5652, score: 0.4801}
  - name: bay-hard-042
    dim: 2
    family: bay
    tier: hard
    step_limit: 123
    start: {position: [31.865, 10.988], heading: 2.419}
    target: {center: [23.825, 32.311], radius: 2.0}
    obstacles:
      - {center: [31.088, 28.638], radius: 1.5}
      - {center: [30.559, 30.041], radius: 1.5}
      - {center: [30.029, 31.445], radius: 1.5}
      - {center: [29.5, 32.848], radius: 1.5}
      - {center: [28.971, 34.252], radius: 1.5}
      - {center: [28.442, 35.655], radius: 1.5}
      - {center: [27.912, 37.059], radius: 1.5}
      - {center: [27.383, 38.463], radius: 1.5}
      - {center: [26.854, 39.866], radius: 1.5}
      - {center: [20.795, 24.757], radius: 1.5}
      - {center: [20.266, 26.16], radius: 1.5}
      - {center: [19.737, 27.564], radius: 1.5}
      - {center: [19.208, 28.967], radius: 1.5}
      - {center: [18.678, 30.371], radius: 1.5}
      - {center: [18.149, 31.774], radius: 1.5}
      - {center: [17.62, 33.178], radius: 1.5}
      - {center: [17.091, 34.581], radius: 1.5}
      - {center: [16.561, 35.985], radius: 1.5}
      - {center: [40.445, 32.166], radius: 1.5}
      - {center: [39.064, 31.645], radius: 1.5}
      - {center: [37.682, 31.124], radius: 1.5}
      - {center: [36.301, 30.604], radius: 1.5}
      - {center: [34.92, 30.083], radius: 1.5}
      - {center: [33.539, 29.562], radius: 1.5}
      - {center: [32.157, 29.041], radius: 1.5}
      - {center: [30.776, 28.52], radius: 1.5}
      - {center: [29.395, 27.999], radius: 1.5}
      - {center: [28.014, 27.479], radius: 1.5}
      - {center: [26.632, 26.958], radius: 1.5}
      - {center: [25.251, 26.437], radius: 1.5}
      - {center: [23.87, 25.916], radius: 1.5}
      - {center: [22.489, 25.395], radius: 1.5}
      - {center: [21.107, 24.874], radius: 1.5}
      - {center: [19.726, 24.353], radius: 1.5}
      - {center: [18.345, 23.833], radius: 1.5}
      - {center: [16.964, 23.312], radius: 1.5}
      - {center: [15.582, 22.791], radius: 1.5}
      - {center: [14.201, 22.27], radius: 1.5}
      - {center: [12.82, 21.749], radius: 1.5}
      - {center: [11.439, 21.228], radius: 1.5}
    oracle: {waypoints: [[31.865, 10.988], [44.375, 30.875], [44.625, 32.875], [43.625, 34.875], [41.875, 36.125], [27.875, 43.875], [25.625, 43.875], [24.125, 42.875], [23.125, 41.625], [22.625, 39.625], [23.825, 32.311]], planned_length: 61.0256, driven_length: 61.2052, optimal_time: 20.4017, step_limit: 123, oracle_steps: 65, min_clearance: 2.6131, buffer: 1.0}
    metrics: {closest_obstacle: 2.502, average_visibility: 6.5405, dispersion: 2.2195, characteristic_dimension: 8.0156, tortuosity: 2.6779, score: 0.4663}
  - name: bay-hard-043
    dim: 2
    family: bay
    tier: hard
    step_limit: 86
    start: {position: [41.571, 21.426], heading: 2.539}
    target: {center: [17.661, 25.531], radius: 2.0}
    obstacles:
      - {center: [24.843, 31.907], radius: 1.5}
      - {center: [23.365, 32.161], radius: 1.5}
      - {center: [21.886, 32.415], radius: 1.5}
      - {center: [20.408, 32.669], radius: 1.5}
      - {center: [18.93, 32.923], radius: 1.5}
      - {center: [22.305, 17.124], radius: 1.5}
      - {center: [20.827, 17.378], radius: 1.5}
      - {center: [19.348, 17.631], radius: 1.5}
      - {center: [17.87, 17.885], radius: 1.5}
      - {center: [16.392, 18.139], radius: 1.5}
      - {center: [24.843, 31.907], radius: 1.5}
      - {center: [24.589, 30.429], radius: 1.5}
      - {center: [24.336, 28.951], radius: 1.5}
      - {center: [24.082, 27.472], radius: 1.5}
      - {center: [23.828, 25.994], radius: 1.5}
      - {center: [23.574, 24.516], radius: 1.5}
      - {center: [23.32, 23.037], radius: 1.5}
      - {center: [23.067, 21.559], radius: 1.5}
      - {center: [22.813, 20.08], radius: 1.5}
      - {center: [22.559, 18.602], radius: 1.5}
      - {center: [22.305, 17.124], radius: 1.5}
    oracle: {waypoints: [[41.571, 21.426], [27.125, 35.375], [24.875, 36.125], [18.375, 37.125], [16.375, 36.125], [15.125, 34.625], [14.875, 32.875], [15.125, 31.125], [17.661, 25.531]], planned_length: 42.8957, driven_length: 42.7555, optimal_time: 14.2518, step_limit: 86, oracle_steps: 44, min_clearance: 2.2686, buffer: 1.0}
    metrics: {closest_obstacle: 2.5066, average_visibility: 6.5614, dispersion: 1.5145, characteristic_dimension: 9.514, tortuosity: 1.7682, score: 0.3822}
  - name: bay-hard-044
    dim: 2
    family: bay
    tier: hard
    step_limit: 102
    start: {position: [32.891, 10.749], heading: 2.45}
    target: {center: [21.788, 31.145], radius: 2.0}
    obstacles:
      - {center: [30.365, 28.983], radius: 1.5}
      - {center: [29.648, 30.3], radius: 1.5}
      - {center: [28.931, 31.618], radius: 1.5}
      - {center: [28.214, 32.935], radius: 1.5}
      - {center: [27.496, 34.252], radius: 1.5}
      - {center: [26.779, 35.57], radius: 1.5}
      - {center: [26.062, 36.887], radius: 1.5}
      - {center: [18.948, 22.767], radius: 1.5}
      - {center: [18.23, 24.084], radius: 1.5}
      - {center: [17.513, 25.402], radius: 1.5}
      - {center: [16.796, 26.719], radius: 1.5}
      - {center: [16.079, 28.037], radius: 1.5}
      - {center: [15.362, 29.354], radius: 1.5}
      - {center: [14.644, 30.671], radius: 1.5}
      - {center: [34.757, 31.374], radius: 1.5}
      - {center: [33.494, 30.686], radius: 1.5}
      - {center: [32.232, 29.999], radius: 1.5}
      - {center: [30.969, 29.312], radius: 1.5}
      - {center: [29.707, 28.624], radius: 1.5}
      - {center: [28.444, 27.937], radius: 1.5}
      - {center: [27.181, 27.25], radius: 1.5}
      - {center: [25.919, 26.562], radius: 1.5}
      - {center: [24.656, 25.875], radius: 1.5}
      - {center: [23.394, 25.188], radius: 1.5}
      - {center: [22.131, 24.5], radius: 1.5}
      - {center: [20.869, 23.813], radius: 1.5}
      - {center: [19.606, 23.125], radius: 1.5}
      - {center: [18.344, 22.438], radius: 1.5}
      - {center: [17.081, 21.751], radius: 1.5}
      - {center: [15.819, 21.063], radius: 1.5}
      - {center: [14.556, 20.376], radius: 1.5}
    oracle: {waypoints: [[32.891, 10.749], [12.625, 16.625], [10.875, 18.375], [10.375, 20.875], [10.625, 31.875], [11.625, 33.375], [12.375, 34.125], [14.375, 34.875], [16.625, 34.375], [21.788, 31.145]], planned_length: 50.5223, driven_length: 50.5485, optimal_time: 16.8495, step_limit: 102, oracle_steps: 52, min_clearance: 2.5117, buffer: 1.0}
    metrics: {closest_obstacle: 2.5026, average_visibility: 6.5945, dispersion: 1.6373, characteristic_dimension: 9.5178, tortuosity: 2.1756, score: 0.4056}
  - name: bay-hard-045
    dim: 2
    family: bay
    tier: hard
    step_limit: 86
    start: {position: [36.974, 13.6], heading: 2.836}
    target: {center: [19.544, 30.195], radius: 2.0}
    obstacles:
      - {center: [29.061, 31.489], radius: 1.5}
      - {center: [27.975, 32.523], radius: 1.5}
      - {center: [26.888, 33.558], radius: 1.5}
      - {center: [25.802, 34.592], radius: 1.5}
      - {center: [24.716, 35.626], radius: 1.5}
      - {center: [18.718, 20.625], radius: 1.5}
      - {center: [17.632, 21.66], radius: 1.5}
      - {center: [16.545, 22.694], radius: 1.5}
      - {center: [15.459, 23.728], radius: 1.5}
      - {center: [14.372, 24.763], radius: 1.5}
      - {center: [29.061, 31.489], radius: 1.5}
      - {center: [28.027, 30.403], radius: 1.5}
      - {center: [26.992, 29.316], radius: 1.5}
      - {center: [25.958, 28.23], radius: 1.5}
      - {center: [24.924, 27.144], radius: 1.5}
      - {center: [23.89, 26.057], radius: 1.5}
      - {center: [22.855, 24.971], radius: 1.5}
      - {center: [21.821, 23.885], radius: 1.5}
      - {center: [20.787, 22.798], radius: 1.5}
      - {center: [19.752, 21.712], radius: 1.5}
      - {center: [18.718, 20.625], radius: 1.5}
    oracle: {waypoints: [[36.974, 13.6], [32.875, 33.125], [31.875, 34.375], [26.625, 39.375], [25.125, 39.625], [24.875, 39.625], [24.625, 39.625], [23.375, 39.625], [21.375, 38.125], [19.625, 33.625], [19.544, 30.195]], planned_length: 42.8314, driven_length: 42.951, optimal_time: 14.317, step_limit: 86, oracle_steps: 46, min_clearance: 2.1636, buffer: 1.0}
    metrics: {closest_obstacle: 2.5003, average_visibility: 6.5645, dispersion: 1.5723, characteristic_dimension: 9.5025, tortuosity: 1.7797, score: 0.3848}
  - name: bay-hard-046
    dim: 2
    family: bay
    tier: hard
    step_limit: 123
    start: {position: [35.764, 36.715], heading: -1.957}
    target: {center: [21.051, 20.208], radius: 2.0}
    obstacles:
      - {center: [20.937, 28.347], radius: 1.5}
      - {center: [19.939, 27.227], radius: 1.5}
      - {center: [18.941, 26.107], radius: 1.5}
      - {center: [17.943, 24.987], radius: 1.5}
      - {center: [16.945, 23.868], radius: 1.5}
      - {center: [15.947, 22.748], radius: 1.5}
      - {center: [14.949, 21.628], radius: 1.5}
      - {center: [13.951, 20.508], radius: 1.5}
      - {center: [12.953, 19.389], radius: 1.5}
      - {center: [29.149, 21.028], radius: 1.5}
      - {center: [28.151, 19.908], radius: 1.5}
      - {center: [27.153, 18.788], radius: 1.5}
      - {center: [26.155, 17.668], radius: 1.5}
      - {center: [25.157, 16.548], radius: 1.5}
      - {center: [24.159, 15.429], radius: 1.5}
      - {center: [23.161, 14.309], radius: 1.5}
      - {center: [22.163, 13.189], radius: 1.5}
      - {center: [21.165, 12.069], radius: 1.5}
      - {center: [13.472, 35.0], radius: 1.5}
      - {center: [14.574, 34.018], radius: 1.5}
      - {center: [15.676, 33.036], radius: 1.5}
      - {center: [16.778, 32.054], radius: 1.5}
      - {center: [17.88, 31.072], radius: 1.5}
      - {center: [18.982, 30.089], radius: 1.5}
      - {center: [20.084, 29.107], radius: 1.5}
      - {center: [21.186, 28.125], radius: 1.5}
      - {center: [22.288, 27.143], radius: 1.5}
      - {center: [23.39, 26.16], radius: 1.5}
      - {center: [24.492, 25.178], radius: 1.5}
      - {center: [25.594, 24.196], radius: 1.5}
      - {center: [26.696, 23.214], radius: 1.5}
      - {center: [27.798, 22.232], radius: 1.5}
      - {center: [28.9, 21.249], radius: 1.5}
      - {center: [30.002, 20.267], radius: 1.5}
      - {center: [31.104, 19.285], radius: 1.5}
      - {center: [32.206, 18.303], radius: 1.5}
      - {center: [33.308, 17.32], radius: 1.5}
      - {center: [34.41, 16.338], radius: 1.5}
      - {center: [35.512, 15.356], radius: 1.5}
      - {center: [36.614, 14.374], radius: 1.5}
    oracle: {waypoints: [[35.764, 36.715], [12.625, 39.125], [10.875, 38.125], [9.875, 37.125], [9.375, 35.125], [8.875, 18.375], [9.875, 16.625], [11.625, 15.375], [14.125, 15.375], [15.375, 16.125], [21.051, 20.208]], planned_length: 60.6288, driven_length: 61.4514, optimal_time: 20.4838, step_limit: 123, oracle_steps: 65, min_clearance: 2.6515, buffer: 1.0}
    metrics: {closest_obstacle: 2.5037, average_visibility: 6.5558, dispersion: 1.8279, characteristic_dimension: 8.0496, tortuosity: 2.7419, score: 0.4571}
  - name: bay-hard-047
    dim: 2
    family: bay
    tier: hard
    step_limit: 89
    start: {position: [22.15, 43.665], heading: -2.081}
    target: {center: [21.865, 18.158], radius: 2.0}
    obstacles:
      - {center: [14.432, 24.242], radius: 1.5}
      - {center: [14.416, 22.742], radius: 1.5}
      - {center: [14.399, 21.242], radius: 1.5}
      - {center: [14.382, 19.742], radius: 1.5}
      - {center: [14.365, 18.242], radius: 1.5}
      - {center: [29.432, 24.074], radius: 1.5}
      - {center: [29.415, 22.574], radius: 1.5}
      - {center: [29.398, 21.074], radius: 1.5}
      - {center: [29.381, 19.574], radius: 1.5}
      - {center: [29.364, 18.074], radius: 1.5}
      - {center: [14.432, 24.242], radius: 1.5}
      - {center: [15.932, 24.225], radius: 1.5}
      - {center: [17.432, 24.208], radius: 1.5}
      - {center: [18.932, 24.192], radius: 1.5}
      - {center: [20.432, 24.175], radius: 1.5}
      - {center: [21.932, 24.158], radius: 1.5}
      - {center: [23.432, 24.141], radius: 1.5}
      - {center: [24.932, 24.124], radius: 1.5}
      - {center: [26.432, 24.108], radius: 1.5}
      - {center: [27.932, 24.091], radius: 1.5}
      - {center: [29.432, 24.074], radius: 1.5}
    oracle: {waypoints: [[22.15, 43.665], [33.375, 25.375], [33.625, 20.125], [33.375, 16.875], [32.375, 15.375], [30.875, 14.125], [28.875, 13.875], [27.125, 14.625], [21.865, 18.158]], planned_length: 43.9866, driven_length: 44.1359, optimal_time: 14.712, step_limit: 89, oracle_steps: 47, min_clearance: 2.4052, buffer: 1.0}
    metrics: {closest_obstacle: 2.5012, average_visibility: 6.5741, dispersion: 1.5254, characteristic_dimension: 9.5042, tortuosity: 1.7244, score: 0.3797}
  - name: bay-hard-048
    dim: 2
    family: bay
    tier: hard
    step_limit: 125
    start: {position: [39.706, 27.694], heading: -2.745}
    target: {center: [17.191, 20.761], radius: 2.0}
    obstacles:
      - {center: [21.306, 27.783], radius: 1.5}
      - {center: [19.873, 27.342], radius: 1.5}
      - {center: [18.439, 26.9], radius: 1.5}
      - {center: [17.006, 26.459], radius: 1.5}
      - {center: [15.572, 26.017], radius: 1.5}
      - {center: [14.138, 25.576], radius: 1.5}
      - {center: [12.705, 25.134], radius: 1.5}
      - {center: [11.271, 24.693], radius: 1.5}
      - {center: [9.838, 24.252], radius: 1.5}
      - {center: [24.544, 17.27], radius: 1.5}
      - {center: [23.11, 16.829], radius: 1.5}
      - {center: [21.677, 16.387], radius: 1.5}
      - {center: [20.243, 15.946], radius: 1.5}
      - {center: [18.809, 15.505], radius: 1.5}
      - {center: [17.376, 15.063], radius: 1.5}
      - {center: [15.942, 14.622], radius: 1.5}
      - {center: [14.509, 14.18], radius: 1.5}
      - {center: [13.075, 13.739], radius: 1.5}
      - {center: [18.363, 37.34], radius: 1.5}
      - {center: [18.798, 35.929], radius: 1.5}
      - {center: [19.232, 34.519], radius: 1.5}
      - {center: [19.667, 33.108], radius: 1.5}
      - {center: [20.101, 31.697], radius: 1.5}
      - {center: [20.536, 30.286], radius: 1.5}
      - {center: [20.97, 28.875], radius: 1.5}
      - {center: [21.404, 27.465], radius: 1.5}
      - {center: [21.839, 26.054], radius: 1.5}
      - {center: [22.273, 24.643], radius: 1.5}
      - {center: [22.708, 23.232], radius: 1.5}
      - {center: [23.142, 21.821], radius: 1.5}
      - {center: [23.577, 20.411], radius: 1.5}
      - {center: [24.011, 19.0], radius: 1.5}
      - {center: [24.446, 17.589], radius: 1.5}
      - {center: [24.88, 16.178], radius: 1.5}
      - {center: [25.314, 14.767], radius: 1.5}
      - {center: [25.749, 13.356], radius: 1.5}
      - {center: [26.183, 11.946], radius: 1.5}
      - {center: [26.618, 10.535], radius: 1.5}
      - {center: [27.052, 9.124], radius: 1.5}
      - {center: [27.487, 7.713], radius: 1.5}
    oracle: {waypoints: [[39.706, 27.694], [19.625, 41.375], [17.125, 41.375], [15.375, 40.125], [5.875, 25.625], [5.625, 23.875], [6.625, 21.625], [8.375, 20.375], [10.625, 20.125], [17.191, 20.761]], planned_length: 61.5251, driven_length: 62.1175, optimal_time: 20.7058, step_limit: 125, oracle_steps: 65, min_clearance: 2.6362, buffer: 1.0}
    metrics: {closest_obstacle: 2.503, average_visibility: 6.557, dispersion: 2.0, characteristic_dimension: 8.1283, tortuosity: 2.6116, score: 0.4564}
  - name: bay-hard-049
    dim: 2
    family: bay
    tier: hard
    step_limit: 87
    start: {position: [10.794, 34.691], heading: -0.898}
    target: {center: [31.542, 21.917], radius: 2.0}
    obstacles:
      - {center: [22.501, 18.676], radius: 1.5}
      - {center: [23.778, 17.889], radius: 1.5}
      - {center: [25.055, 17.103], radius: 1.5}
      - {center: [26.333, 16.316], radius: 1.5}
      - {center: [27.61, 15.53], radius: 1.5}
      - {center: [30.365, 31.449], radius: 1.5}
      - {center: [31.642, 30.662], radius: 1.5}
      - {center: [32.92, 29.876], radius: 1.5}
      - {center: [34.197, 29.09], radius: 1.5}
      - {center: [35.474, 28.303], radius: 1.5}
      - {center: [22.501, 18.676], radius: 1.5}
      - {center: [23.287, 19.953], radius: 1.5}
      - {center: [24.074, 21.23], radius: 1.5}
      - {center: [24.86, 22.508], radius: 1.5}
      - {center: [25.646, 23.785], radius: 1.5}
      - {center: [26.433, 25.062], radius: 1.5}
      - {center: [27.219, 26.34], radius: 1.5}
      - {center: [28.006, 27.617], radius: 1.5}
      - {center: [28.792, 28.894], radius: 1.5}
      - {center: [29.579, 30.172], radius: 1.5}
      - {center: [30.365, 31.449], radius: 1.5}
    oracle: {waypoints: [[10.794, 34.691], [31.125, 35.625], [36.375, 32.625], [38.125, 31.375], [39.625, 29.625], [39.375, 26.875], [38.125, 25.125], [31.542, 21.917]], planned_length: 43.0896, driven_length: 43.1313, optimal_time: 14.3771, step_limit: 87, oracle_steps: 46, min_clearance: 2.2538, buffer: 1.0}
    metrics: {closest_obstacle: 2.504, average_visibility: 6.5594, dispersion: 1.5172, characteristic_dimension: 9.5211, tortuosity: 1.7685, score: 0.3824}
