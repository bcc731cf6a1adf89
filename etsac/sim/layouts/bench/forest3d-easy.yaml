layouts:
  - name: forest3d-easy-000
    dim: 3
    family: forest3d
    tier: easy
    step_limit: 61
    start: {position: [17.744, 6.946, 31.042], heading: 0.634, pitch: 0.0}
    target: {center: [42.822, 25.735, 33.86], radius: 2.0}
    obstacles:
      - {center: [32.383, 25.225, 21.422], radius: 2.171}
      - {center: [28.329, 14.554, 39.948], radius: 2.09}
      - {center: [47.514, 10.659, 41.738], radius: 2.016}
      - {center: [20.305, 18.798, 33.558], radius: 2.196}
      - {center: [37.257, 3.329, 33.938], radius: 2.682}
      - {center: [27.487, 14.643, 25.823], radius: 1.615}
      - {center: [24.897, 31.961, 24.847], radius: 2.261}
      - {center: [25.638, 5.743, 18.971], radius: 2.284}
      - {center: [40.339, 11.381, 17.821], radius: 2.638}
      - {center: [33.241, 22.53, 34.833], radius: 2.164}
      - {center: [35.386, 25.276, 48.939], radius: 2.818}
      - {center: [28.956, 3.623, 42.966], radius: 1.954}
    oracle: {waypoints: [[17.744, 6.946, 31.042], [36.25, 19.25, 33.25], [42.822, 25.735, 33.86]], planned_length: 31.5854, driven_length: 30.3819, optimal_time: 10.1273, step_limit: 61, oracle_steps: 31, min_clearance: 2.5251, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5312, average_visibility: 6.9227, dispersion: 0.8646, characteristic_dimension: 9.9565, tortuosity: 1.0039, trap_depth: 0.0, score: 0.2172}
  - name: forest3d-easy-001
    dim: 3
    family: forest3d
    tier: easy
    step_limit: 68
    start: {position: [41.762, 15.511, 36.954], heading: 2.566, pitch: 0.0}
    target: {center: [11.598, 30.14, 38.586], radius: 2.0}
    obstacles:
      - {center: [19.135, 30.066, 38.183], radius: 1.701}
      - {center: [24.2, 23.186, 46.185], radius: 1.748}
      - {center: [19.072, 40.78, 35.765], radius: 1.945}
      - {center: [20.319, 37.513, 49.662], radius: 2.728}
      - {center: [40.619, 21.614, 48.075], radius: 1.519}
      - {center: [26.927, 26.637, 33.787], radius: 1.639}
      - {center: [33.224, 9.112, 37.678], radius: 2.699}
      - {center: [36.206, 30.792, 38.496], radius: 2.825}
      - {center: [15.538, 13.155, 36.363], radius: 2.18}
      - {center: [21.247, 18.199, 23.069], radius: 2.126}
      - {center: [28.857, 13.031, 46.711], radius: 1.818}
      - {center: [29.712, 19.375, 39.191], radius: 1.646}
    oracle: {waypoints: [[41.762, 15.511, 36.954], [28.25, 25.75, 38.75], [17.75, 25.75, 38.75], [11.598, 30.14, 38.586]], planned_length: 35.1076, driven_length: 33.8163, optimal_time: 11.2721, step_limit: 68, oracle_steps: 37, min_clearance: 2.7102, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.6504, average_visibility: 6.8656, dispersion: 1.2254, characteristic_dimension: 9.1801, tortuosity: 1.046, trap_depth: 0.0379, score: 0.2418}
  - name: forest3d-easy-002
    dim: 3
    family: forest3d
    tier: easy
    step_limit: 69
    start: {position: [43.673, 33.659, 31.221], heading: -2.962, pitch: 0.0}
    target: {center: [9.309, 32.809, 23.815], radius: 2.0}
    obstacles:
      - {center: [27.128, 38.685, 24.133], radius: 2.5}
      - {center: [17.63, 29.986, 20.758], radius: 2.069}
      - {center: [10.795, 34.312, 41.676], radius: 2.651}
      - {center: [32.944, 26.688, 30.068], radius: 1.755}
      - {center: [38.533, 42.272, 27.617], radius: 1.743}
      - {center: [28.575, 37.216, 42.091], radius: 2.477}
      - {center: [37.934, 34.177, 19.724], radius: 2.411}
      - {center: [14.449, 46.843, 20.85], radius: 2.676}
      - {center: [19.199, 30.108, 10.29], radius: 2.413}
      - {center: [14.703, 24.848, 35.753], radius: 2.383}
    oracle: {waypoints: [[43.673, 33.659, 31.221], [9.309, 32.809, 23.815]], planned_length: 35.1633, driven_length: 34.2315, optimal_time: 11.4105, step_limit: 69, oracle_steps: 35, min_clearance: 3.6451, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.5439, average_visibility: 6.968, dispersion: 0.3803, characteristic_dimension: 10.7699, tortuosity: 1.0, trap_depth: 0.0, score: 0.1624}
  - name: forest3d-easy-003
    dim: 3
    family: forest3d
    tier: easy
    step_limit: 61
    start: {position: [19.297, 43.145, 32.516], heading: -1.658, pitch: 0.0}
    target: {center: [18.732, 11.294, 32.616], radius: 2.0}
    obstacles:
      - {center: [7.215, 30.264, 24.299], radius: 2.414}
      - {center: [25.592, 30.607, 38.48], radius: 1.878}
      - {center: [23.597, 18.331, 23.746], radius: 2.217}
      - {center: [11.579, 14.111, 36.192], radius: 1.577}
      - {center: [13.298, 25.704, 43.999], radius: 2.308}
      - {center: [16.774, 33.873, 29.769], radius: 1.992}
      - {center: [29.408, 37.47, 27.231], radius: 1.865}
      - {center: [29.191, 17.266, 34.125], radius: 2.929}
      - {center: [17.262, 29.587, 20.0], radius: 1.929}
      - {center: [15.398, 35.9, 48.872], radius: 1.759}
      - {center: [19.027, 16.953, 47.785], radius: 1.504}
    oracle: {waypoints: [[19.297, 43.145, 32.516], [19.75, 33.25, 33.25], [18.732, 11.294, 32.616]], planned_length: 31.9213, driven_length: 30.3713, optimal_time: 10.1238, step_limit: 61, oracle_steps: 31, min_clearance: 2.5317, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5178, average_visibility: 6.9806, dispersion: 0.2016, characteristic_dimension: 9.5456, tortuosity: 1.002, trap_depth: 0.0, score: 0.2083}
  - name: forest3d-easy-004
    dim: 3
    family: forest3d
    tier: easy
    step_limit: 57
    start: {position: [37.892, 29.374, 37.581], heading: -3.068, pitch: 0.0}
    target: {center: [9.744, 18.906, 38.378], radius: 2.0}
    obstacles:
      - {center: [23.956, 33.989, 40.759], radius: 1.876}
      - {center: [26.057, 21.133, 31.273], radius: 1.853}
      - {center: [33.252, 24.117, 46.116], radius: 2.001}
      - {center: [14.993, 23.662, 23.264], radius: 2.346}
      - {center: [34.395, 15.972, 32.608], radius: 1.617}
      - {center: [7.833, 31.834, 37.123], radius: 2.38}
      - {center: [16.192, 8.459, 43.406], radius: 2.954}
      - {center: [15.345, 22.676, 43.582], radius: 2.716}
      - {center: [26.132, 45.047, 38.652], radius: 2.484}
    oracle: {waypoints: [[37.892, 29.374, 37.581], [9.744, 18.906, 38.378]], planned_length: 30.042, driven_length: 28.3837, optimal_time: 9.4612, step_limit: 57, oracle_steps: 29, min_clearance: 2.9184, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.8881, average_visibility: 6.9349, dispersion: 0.4262, characteristic_dimension: 9.9282, tortuosity: 1.0, trap_depth: 0.0, score: 0.1967}
  - name: forest3d-easy-005
    dim: 3
    family: forest3d
    tier: easy
    step_limit: 61
    start: {position: [21.431, 32.033, 28.648], heading: -1.008, pitch: 0.0}
    target: {center: [44.292, 12.352, 35.713], radius: 2.0}
    obstacles:
      - {center: [44.514, 25.546, 23.167], radius: 2.373}
      - {center: [20.125, 21.676, 30.237], radius: 2.944}
      - {center: [35.393, 22.591, 18.561], radius: 1.647}
      - {center: [32.603, 36.21, 24.236], radius: 2.687}
      - {center: [27.983, 7.698, 36.673], radius: 2.624}
      - {center: [35.011, 10.769, 25.965], radius: 2.841}
      - {center: [35.188, 13.933, 46.501], radius: 2.492}
      - {center: [44.756, 30.401, 34.789], radius: 2.325}
      - {center: [27.619, 32.311, 43.059], radius: 2.102}
      - {center: [42.336, 24.99, 43.376], radius: 2.079}
      - {center: [31.873, 20.895, 33.329], radius: 2.31}
    oracle: {waypoints: [[21.431, 32.033, 28.648], [34.25, 22.25, 29.25], [35.25, 21.25, 29.75], [44.292, 12.352, 35.713]], planned_length: 31.6543, driven_length: 30.2494, optimal_time: 10.0831, step_limit: 61, oracle_steps: 32, min_clearance: 2.3771, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5158, average_visibility: 6.9396, dispersion: 0.5625, characteristic_dimension: 9.6317, tortuosity: 1.0217, trap_depth: 0.0, score: 0.2188}
  - name: forest3d-easy-006
    dim: 3
    family: forest3d
    tier: easy
    step_limit: 60
    start: {position: [39.724, 27.944, 14.462], heading: -2.927, pitch: 0.0}
    target: {center: [14.243, 11.423, 17.746], radius: 2.0}
    obstacles:
      - {center: [24.058, 14.76, 3.555], radius: 1.666}
      - {center: [24.252, 34.039, 14.853], radius: 2.708}
      - {center: [21.709, 13.308, 18.081], radius: 1.735}
      - {center: [15.111, 23.39, 17.09], radius: 1.806}
      - {center: [38.481, 21.436, 13.384], radius: 2.358}
      - {center: [19.89, 6.409, 8.658], radius: 2.552}
      - {center: [26.357, 20.228, 25.475], radius: 2.261}
      - {center: [28.35, 23.903, 0.661], radius: 1.652}
      - {center: [37.226, 25.377, 28.608], radius: 2.917}
      - {center: [39.244, 9.841, 12.453], radius: 2.701}
    oracle: {waypoints: [[39.724, 27.944, 14.462], [19.75, 16.75, 16.25], [18.25, 15.25, 16.25], [14.243, 11.423, 17.746]], planned_length: 30.8272, driven_length: 29.8458, optimal_time: 9.9486, step_limit: 60, oracle_steps: 31, min_clearance: 2.5106, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5015, average_visibility: 6.9169, dispersion: 0.7253, characteristic_dimension: 9.997, tortuosity: 1.0092, trap_depth: 0.0, score: 0.2156}
  - name: forest3d-easy-007
    dim: 3
    family: forest3d
    tier: easy
    step_limit: 61
    start: {position: [23.15, 36.126, 24.052], heading: -1.727, pitch: 0.0}
    target: {center: [12.413, 6.732, 27.712], radius: 2.0}
    obstacles:
      - {center: [19.32, 9.647, 19.876], radius: 2.003}
      - {center: [17.308, 29.21, 32.429], radius: 2.084}
      - {center: [7.765, 23.245, 37.399], radius: 1.524}
      - {center: [9.448, 11.359, 28.366], radius: 1.985}
      - {center: [21.927, 27.504, 15.469], radius: 1.626}
      - {center: [11.877, 20.702, 19.549], radius: 2.862}
      - {center: [20.549, 13.602, 38.959], radius: 2.521}
      - {center: [24.474, 20.036, 21.438], radius: 1.987}
      - {center: [28.452, 14.424, 32.082], radius: 1.533}
      - {center: [10.269, 33.374, 22.331], radius: 2.3}
      - {center: [30.084, 29.73, 33.183], radius: 2.864}
    oracle: {waypoints: [[23.15, 36.126, 24.052], [12.413, 6.732, 27.712]], planned_length: 31.5069, driven_length: 30.4112, optimal_time: 10.1371, step_limit: 61, oracle_steps: 31, min_clearance: 2.5702, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5087, average_visibility: 6.9437, dispersion: 0.4688, characteristic_dimension: 9.6773, tortuosity: 1.0, trap_depth: 0.0, score: 0.2127}
  - name: forest3d-easy-008
    dim: 3
    family: forest3d
    tier: easy
    step_limit: 59
    start: {position: [43.843, 23.379, 12.634], heading: 2.314, pitch: 0.0}
    target: {center: [21.665, 44.293, 14.749], radius: 2.0}
    obstacles:
      - {center: [42.614, 36.971, 23.917], radius: 2.33}
      - {center: [30.096, 25.672, 9.977], radius: 2.023}
      - {center: [30.182, 44.064, 10.644], radius: 1.515}
      - {center: [48.482, 35.043, 7.784], radius: 2.543}
      - {center: [21.111, 33.357, 14.023], radius: 1.974}
      - {center: [25.837, 42.309, 0.466], radius: 2.762}
      - {center: [23.823, 32.413, 27.486], radius: 2.73}
      - {center: [20.964, 27.274, 5.451], radius: 1.8}
      - {center: [28.938, 45.982, 25.867], radius: 1.966}
      - {center: [35.092, 39.841, 17.636], radius: 1.764}
      - {center: [37.877, 38.541, 0.302], radius: 2.494}
    oracle: {waypoints: [[43.843, 23.379, 12.634], [21.665, 44.293, 14.749]], planned_length: 30.557, driven_length: 29.4875, optimal_time: 9.8292, step_limit: 59, oracle_steps: 30, min_clearance: 5.1931, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 5.2373, average_visibility: 6.9941, dispersion: 0.3118, characteristic_dimension: 12.707, tortuosity: 1.0, trap_depth: 0.0, score: 0.0796}
  - name: forest3d-easy-009
    dim: 3
    family: forest3d
    tier: easy
    step_limit: 70
    start: {position: [17.006, 12.249, 16.519], heading: 0.638, pitch: 0.0}
    target: {center: [39.152, 38.785, 6.699], radius: 2.0}
    obstacles:
      - {center: [22.871, 34.956, 3.652], radius: 2.532}
      - {center: [21.419, 29.151, 26.39], radius: 1.627}
      - {center: [27.436, 11.047, 3.228], radius: 1.564}
      - {center: [28.573, 41.49, 19.147], radius: 1.699}
      - {center: [33.184, 35.589, 1.556], radius: 1.768}
      - {center: [35.043, 21.364, 16.269], radius: 2.359}
      - {center: [21.204, 25.122, 10.905], radius: 1.588}
      - {center: [41.145, 28.928, 5.087], radius: 2.035}
      - {center: [34.096, 31.368, 23.662], radius: 1.626}
      - {center: [23.14, 15.007, 20.056], radius: 1.678}
    oracle: {waypoints: [[17.006, 12.249, 16.519], [39.152, 38.785, 6.699]], planned_length: 35.931, driven_length: 34.8505, optimal_time: 11.6168, step_limit: 70, oracle_steps: 36, min_clearance: 3.7519, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.8082, average_visibility: 6.9794, dispersion: 0.492, characteristic_dimension: 11.3346, tortuosity: 1.0, trap_depth: 0.0, score: 0.1478}
  - name: forest3d-easy-010
    dim: 3
    family: forest3d
    tier: easy
    step_limit: 71
    start: {position: [22.444, 14.864, 5.117], heading: 0.96, pitch: 0.0}
    target: {center: [41.936, 43.823, 13.157], radius: 2.0}
    obstacles:
      - {center: [24.258, 34.583, 16.769], radius: 2.519}
      - {center: [26.302, 45.131, 8.542], radius: 2.961}
      - {center: [18.96, 24.465, 5.764], radius: 1.653}
      - {center: [36.624, 11.738, 6.578], radius: 2.522}
      - {center: [36.994, 28.62, 21.028], radius: 2.76}
      - {center: [39.837, 33.27, 10.296], radius: 2.214}
      - {center: [29.443, 32.511, 4.919], radius: 2.225}
      - {center: [36.509, 43.301, 14.88], radius: 1.58}
      - {center: [31.319, 16.687, 16.691], radius: 2.886}
    oracle: {waypoints: [[22.444, 14.864, 5.117], [36.75, 35.75, 13.25], [41.936, 43.823, 13.157]], planned_length: 36.1857, driven_length: 35.0312, optimal_time: 11.6771, step_limit: 71, oracle_steps: 37, min_clearance: 2.5091, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5809, average_visibility: 6.9372, dispersion: 0.8174, characteristic_dimension: 9.7934, tortuosity: 1.0102, trap_depth: 0.0, score: 0.2178}
  - name: forest3d-easy-011
    dim: 3
    family: forest3d
    tier: easy
    step_limit: 68
    start: {position: [9.837, 32.273, 11.563], heading: -0.986, pitch: 0.0}
    target: {center: [37.291, 17.109, 17.164], radius: 2.0}
    obstacles:
      - {center: [38.049, 29.523, 15.626], radius: 2.7}
      - {center: [10.854, 15.413, 18.342], radius: 2.947}
      - {center: [27.843, 30.053, 2.024], radius: 2.647}
      - {center: [25.285, 33.391, 15.873], radius: 1.71}
      - {center: [17.195, 27.365, 11.526], radius: 2.765}
      - {center: [20.429, 13.467, 3.286], radius: 2.882}
      - {center: [21.797, 40.686, 3.081], radius: 2.838}
      - {center: [27.259, 17.64, 17.77], radius: 2.662}
      - {center: [20.953, 24.809, 26.402], radius: 1.785}
      - {center: [25.423, 5.091, 25.923], radius: 2.055}
      - {center: [32.216, 10.771, 3.21], radius: 2.428}
      - {center: [33.624, 21.225, 28.498], radius: 2.878}
    oracle: {waypoints: [[9.837, 32.273, 11.563], [15.25, 26.75, 17.25], [30.25, 22.25, 17.25], [37.291, 17.109, 17.164]], planned_length: 33.9783, driven_length: 33.5016, optimal_time: 11.1672, step_limit: 68, oracle_steps: 42, min_clearance: 2.4165, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.6386, average_visibility: 6.8295, dispersion: 1.0122, characteristic_dimension: 9.678, tortuosity: 1.0665, trap_depth: 0.0, score: 0.2332}
  - name: forest3d-easy-012
    dim: 3
    family: forest3d
    tier: easy
    step_limit: 70
    start: {position: [34.24, 30.678, 41.376], heading: -2.627, pitch: 0.0}
    target: {center: [7.609, 10.32, 29.43], radius: 2.0}
    obstacles:
      - {center: [15.621, 12.417, 45.056], radius: 2.916}
      - {center: [17.852, 9.739, 19.258], radius: 2.644}
      - {center: [36.469, 22.783, 31.987], radius: 2.904}
      - {center: [11.799, 30.309, 34.402], radius: 2.935}
      - {center: [22.758, 18.854, 34.082], radius: 2.914}
      - {center: [3.339, 20.534, 34.715], radius: 2.91}
      - {center: [28.769, 19.037, 45.766], radius: 1.735}
      - {center: [18.327, 2.261, 35.501], radius: 2.566}
      - {center: [22.263, 40.964, 30.544], radius: 2.715}
      - {center: [7.839, 28.077, 22.228], radius: 2.555}
      - {center: [24.647, 31.144, 44.611], radius: 1.903}
    oracle: {waypoints: [[34.24, 30.678, 41.376], [18.75, 21.25, 37.25], [7.609, 10.32, 29.43]], planned_length: 36.0539, driven_length: 34.6805, optimal_time: 11.5602, step_limit: 70, oracle_steps: 36, min_clearance: 2.4152, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.547, average_visibility: 6.9321, dispersion: 0.4658, characteristic_dimension: 9.9882, tortuosity: 1.0131, trap_depth: 0.0, score: 0.2092}
  - name: forest3d-easy-013
    dim: 3
    family: forest3d
    tier: easy
    step_limit: 64
    start: {position: [12.638, 26.721, 22.656], heading: 0.101, pitch: 0.0}
    target: {center: [44.456, 23.712, 16.941], radius: 2.0}
    obstacles:
      - {center: [33.26, 31.991, 27.869], radius: 1.619}
      - {center: [29.9, 11.986, 6.475], radius: 2.472}
      - {center: [39.367, 18.989, 4.666], radius: 2.538}
      - {center: [34.846, 10.677, 25.878], radius: 2.505}
      - {center: [14.392, 18.324, 8.097], radius: 2.693}
      - {center: [23.231, 14.936, 20.994], radius: 2.269}
      - {center: [31.913, 30.789, 6.889], radius: 2.486}
      - {center: [24.714, 37.939, 20.023], radius: 1.849}
      - {center: [22.9, 24.157, 13.813], radius: 1.665}
      - {center: [38.072, 24.31, 21.457], radius: 2.208}
      - {center: [18.451, 30.485, 21.09], radius: 1.887}
      - {center: [23.084, 26.088, 34.188], radius: 2.135}
    oracle: {waypoints: [[12.638, 26.721, 22.656], [37.25, 23.75, 16.75], [44.456, 23.712, 16.941]], planned_length: 32.6931, driven_length: 31.78, optimal_time: 10.5933, step_limit: 64, oracle_steps: 33, min_clearance: 2.4873, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5096, average_visibility: 6.8518, dispersion: 0.9848, characteristic_dimension: 9.5519, tortuosity: 1.007, trap_depth: 0.0, score: 0.2287}
  - name: forest3d-easy-014
    dim: 3
    family: forest3d
    tier: easy
    step_limit: 63
    start: {position: [37.082, 22.213, 33.439], heading: 3.09, pitch: 0.0}
    target: {center: [6.104, 17.085, 26.366], radius: 2.0}
    obstacles:
      - {center: [12.305, 23.085, 22.09], radius: 2.456}
      - {center: [27.287, 9.581, 34.417], radius: 2.074}
      - {center: [17.414, 8.908, 28.58], radius: 1.583}
      - {center: [15.691, 27.042, 36.932], radius: 1.676}
      - {center: [19.279, 18.133, 32.165], radius: 1.836}
      - {center: [26.985, 10.806, 23.188], radius: 2.322}
      - {center: [26.044, 22.693, 24.636], radius: 1.748}
      - {center: [29.678, 15.744, 43.539], radius: 2.71}
      - {center: [27.582, 24.378, 37.438], radius: 1.82}
      - {center: [16.579, 33.733, 20.318], radius: 2.842}
      - {center: [30.704, 33.886, 32.231], radius: 2.928}
    oracle: {waypoints: [[37.082, 22.213, 33.439], [15.25, 17.25, 26.25], [6.104, 17.085, 26.366]], planned_length: 32.6631, driven_length: 31.1064, optimal_time: 10.3688, step_limit: 63, oracle_steps: 33, min_clearance: 2.7513, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5356, average_visibility: 6.9286, dispersion: 0.5808, characteristic_dimension: 9.5715, tortuosity: 1.0148, trap_depth: 0.0, score: 0.2186}
  - name: forest3d-easy-015
    dim: 3
    family: forest3d
    tier: easy
    step_limit: 66
    start: {position: [8.745, 32.4, 20.71], heading: 0.483, pitch: 0.0}
    target: {center: [41.438, 38.719, 25.452], radius: 2.0}
    obstacles:
      - {center: [15.836, 40.595, 12.576], radius: 2.919}
      - {center: [28.085, 28.291, 9.404], radius: 1.621}
      - {center: [32.021, 48.72, 23.89], radius: 1.972}
      - {center: [22.03, 18.466, 26.74], radius: 2.406}
      - {center: [11.521, 46.114, 23.339], radius: 1.511}
      - {center: [25.168, 31.041, 21.991], radius: 2.975}
      - {center: [40.297, 33.239, 19.753], radius: 2.965}
      - {center: [29.352, 35.056, 36.405], radius: 1.795}
      - {center: [16.699, 30.522, 35.61], radius: 1.883}
      - {center: [39.701, 20.566, 28.806], radius: 2.683}
      - {center: [38.508, 46.801, 14.125], radius: 1.746}
    oracle: {waypoints: [[8.745, 32.4, 20.71], [33.75, 38.75, 25.25], [41.438, 38.719, 25.452]], planned_length: 33.8858, driven_length: 32.9928, optimal_time: 10.9976, step_limit: 66, oracle_steps: 34, min_clearance: 2.7797, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5757, average_visibility: 6.9188, dispersion: 0.4818, characteristic_dimension: 9.716, tortuosity: 1.0075, trap_depth: 0.0, score: 0.2122}
  - name: forest3d-easy-016
    dim: 3
    family: forest3d
    tier: easy
    step_limit: 64
    start: {position: [28.892, 10.891, 29.944], heading: 2.088, pitch: 0.0}
    target: {center: [25.886, 43.001, 20.764], radius: 2.0}
    obstacles:
      - {center: [22.668, 21.396, 42.76], radius: 1.873}
      - {center: [35.422, 19.95, 30.644], radius: 2.419}
      - {center: [19.818, 17.964, 26.198], radius: 2.709}
      - {center: [29.351, 24.577, 12.923], radius: 2.156}
      - {center: [19.301, 31.519, 21.129], radius: 1.682}
      - {center: [36.012, 20.099, 19.027], radius: 1.895}
      - {center: [35.144, 37.42, 20.226], radius: 2.451}
      - {center: [25.396, 26.637, 33.199], radius: 2.48}
      - {center: [15.122, 32.497, 31.446], radius: 2.73}
      - {center: [29.553, 40.776, 34.379], radius: 2.658}
    oracle: {waypoints: [[28.892, 10.891, 29.944], [25.886, 43.001, 20.764]], planned_length: 33.5315, driven_length: 31.8819, optimal_time: 10.6273, step_limit: 64, oracle_steps: 33, min_clearance: 5.1653, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 5.2976, average_visibility: 6.9876, dispersion: 0.5392, characteristic_dimension: 12.1574, tortuosity: 1.0, trap_depth: 0.0, score: 0.091}
  - name: forest3d-easy-017
    dim: 3
    family: forest3d
    tier: easy
    step_limit: 65
    start: {position: [39.647, 17.196, 35.422], heading: -2.859, pitch: 0.0}
    target: {center: [7.093, 12.939, 27.732], radius: 2.0}
    obstacles:
      - {center: [9.976, 20.594, 22.358], radius: 2.565}
      - {center: [21.669, 14.914, 25.995], radius: 2.442}
      - {center: [16.775, 23.192, 39.019], radius: 2.209}
      - {center: [15.171, 32.831, 35.312], radius: 2.048}
      - {center: [34.846, 4.289, 27.787], radius: 2.321}
      - {center: [27.364, 10.115, 49.951], radius: 2.804}
      - {center: [35.579, 14.442, 22.38], radius: 2.241}
      - {center: [15.214, 6.225, 42.718], radius: 2.841}
      - {center: [30.448, 29.647, 39.243], radius: 2.941}
      - {center: [14.761, 14.753, 14.195], radius: 1.89}
      - {center: [28.316, 10.362, 35.883], radius: 2.233}
    oracle: {waypoints: [[39.647, 17.196, 35.422], [7.093, 12.939, 27.732]], planned_length: 33.7197, driven_length: 32.1073, optimal_time: 10.7024, step_limit: 65, oracle_steps: 33, min_clearance: 2.4623, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.6046, average_visibility: 6.9139, dispersion: 0.5049, characteristic_dimension: 9.6489, tortuosity: 1.0, trap_depth: 0.0, score: 0.2117}
  - name: forest3d-easy-018
    dim: 3
    family: forest3d
    tier: easy
    step_limit: 69
    start: {position: [27.783, 11.303, 23.884], heading: 1.772, pitch: 0.0}
    target: {center: [16.043, 44.748, 18.704], radius: 2.0}
    obstacles:
      - {center: [6.242, 32.742, 18.458], radius: 2.483}
      - {center: [23.654, 17.371, 14.608], radius: 1.636}
      - {center: [14.89, 22.771, 13.664], radius: 2.031}
      - {center: [16.224, 39.603, 24.442], radius: 2.356}
      - {center: [25.057, 44.806, 32.255], radius: 2.139}
      - {center: [34.419, 25.413, 19.452], radius: 1.726}
      - {center: [25.909, 45.313, 19.753], radius: 2.764}
      - {center: [5.707, 39.553, 27.343], radius: 2.192}
      - {center: [30.433, 17.946, 28.731], radius: 2.71}
      - {center: [35.895, 26.249, 34.53], radius: 2.536}
      - {center: [12.778, 16.058, 22.325], radius: 2.26}
      - {center: [21.597, 28.309, 6.982], radius: 2.907}
    oracle: {waypoints: [[27.783, 11.303, 23.884], [16.043, 44.748, 18.704]], planned_length: 35.8222, driven_length: 34.4148, optimal_time: 11.4716, step_limit: 69, oracle_steps: 35, min_clearance: 2.771, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.8424, average_visibility: 6.9463, dispersion: 0.4506, characteristic_dimension: 9.8585, tortuosity: 1.0, trap_depth: 0.0, score: 0.1994}
  - name: forest3d-easy-019
    dim: 3
    family: forest3d
    tier: easy
    step_limit: 66
    start: {position: [6.133, 29.796, 10.713], heading: -0.092, pitch: 0.0}
    target: {center: [39.47, 29.208, 20.026], radius: 2.0}
    obstacles:
      - {center: [31.442, 21.753, 14.372], radius: 2.958}
      - {center: [41.057, 21.655, 6.059], radius: 1.836}
      - {center: [13.839, 25.421, 4.399], radius: 2.133}
      - {center: [13.538, 21.425, 19.912], radius: 2.388}
      - {center: [31.467, 19.915, 27.739], radius: 2.826}
      - {center: [9.34, 31.884, 18.18], radius: 2.248}
      - {center: [12.348, 40.152, 22.983], radius: 1.597}
      - {center: [24.67, 34.252, 22.227], radius: 2.102}
      - {center: [39.945, 40.415, 8.988], radius: 2.641}
      - {center: [17.9, 35.654, 3.362], radius: 1.617}
      - {center: [26.526, 38.88, 13.432], radius: 1.819}
      - {center: [33.401, 42.697, 19.744], radius: 1.712}
    oracle: {waypoints: [[6.133, 29.796, 10.713], [39.47, 29.208, 20.026]], planned_length: 34.6184, driven_length: 32.8584, optimal_time: 10.9528, step_limit: 66, oracle_steps: 34, min_clearance: 4.8768, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 4.4443, average_visibility: 6.9866, dispersion: 0.3714, characteristic_dimension: 11.624, tortuosity: 1.0, trap_depth: 0.0, score: 0.1215}
  - name: forest3d-easy-020
    dim: 3
    family: forest3d
    tier: easy
    step_limit: 67
    start: {position: [43.742, 19.912, 40.614], heading: 2.853, pitch: 0.0}
    target: {center: [10.986, 13.462, 35.764], radius: 2.0}
    obstacles:
      - {center: [37.517, 9.229, 31.949], radius: 2.091}
      - {center: [20.344, 19.538, 32.312], radius: 2.04}
      - {center: [32.39, 3.304, 40.38], radius: 2.913}
      - {center: [18.071, 21.033, 44.838], radius: 2.978}
      - {center: [26.164, 30.548, 35.496], radius: 2.094}
      - {center: [28.664, 30.398, 47.943], radius: 2.464}
      - {center: [31.617, 20.045, 26.153], radius: 2.243}
      - {center: [36.714, 22.541, 39.201], radius: 2.258}
      - {center: [40.388, 10.315, 47.426], radius: 2.973}
      - {center: [21.098, 4.051, 35.998], radius: 2.517}
    oracle: {waypoints: [[43.742, 19.912, 40.614], [24.25, 13.25, 35.75], [10.986, 13.462, 35.764]], planned_length: 34.4312, driven_length: 33.3165, optimal_time: 11.1055, step_limit: 67, oracle_steps: 35, min_clearance: 2.7199, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5029, average_visibility: 6.9288, dispersion: 0.5324, characteristic_dimension: 9.5104, tortuosity: 1.0206, trap_depth: 0.0, score: 0.2205}
  - name: forest3d-easy-021
    dim: 3
    family: forest3d
    tier: easy
    step_limit: 61
    start: {position: [35.612, 44.364, 38.947], heading: -1.575, pitch: 0.0}
    target: {center: [22.733, 17.346, 42.674], radius: 2.0}
    obstacles:
      - {center: [36.298, 26.479, 44.082], radius: 1.693}
      - {center: [15.86, 29.489, 37.799], radius: 1.683}
      - {center: [28.667, 18.966, 37.423], radius: 1.666}
      - {center: [38.254, 30.825, 25.864], radius: 2.368}
      - {center: [20.752, 25.005, 48.495], radius: 2.297}
      - {center: [30.633, 32.864, 37.442], radius: 2.269}
      - {center: [28.306, 41.89, 29.247], radius: 1.682}
      - {center: [25.595, 42.897, 45.052], radius: 2.851}
      - {center: [19.107, 38.806, 31.68], radius: 1.867}
    oracle: {waypoints: [[35.612, 44.364, 38.947], [22.75, 27.75, 42.75], [22.733, 17.346, 42.674]], planned_length: 31.7565, driven_length: 30.4493, optimal_time: 10.1498, step_limit: 61, oracle_steps: 33, min_clearance: 2.4684, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5166, average_visibility: 6.9358, dispersion: 0.6615, characteristic_dimension: 9.9141, tortuosity: 1.0529, trap_depth: 0.0, score: 0.2214}
  - name: forest3d-easy-022
    dim: 3
    family: forest3d
    tier: easy
    step_limit: 65
    start: {position: [39.146, 30.01, 30.642], heading: 2.511, pitch: 0.0}
    target: {center: [7.42, 40.103, 35.996], radius: 2.0}
    obstacles:
      - {center: [22.188, 40.903, 27.195], radius: 2.061}
      - {center: [18.673, 45.374, 43.477], radius: 2.025}
      - {center: [17.164, 25.06, 29.889], radius: 2.91}
      - {center: [38.378, 36.445, 42.4], radius: 1.831}
      - {center: [13.243, 45.834, 24.567], radius: 2.043}
      - {center: [16.913, 29.599, 43.944], radius: 2.166}
      - {center: [33.724, 27.395, 36.98], radius: 2.865}
      - {center: [29.979, 25.447, 26.887], radius: 2.048}
      - {center: [31.563, 39.262, 32.427], radius: 2.028}
      - {center: [9.436, 36.09, 17.978], radius: 2.137}
    oracle: {waypoints: [[39.146, 30.01, 30.642], [7.42, 40.103, 35.996]], planned_length: 33.7205, driven_length: 32.2743, optimal_time: 10.7581, step_limit: 65, oracle_steps: 33, min_clearance: 4.3245, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 4.0674, average_visibility: 6.9675, dispersion: 0.4657, characteristic_dimension: 11.1426, tortuosity: 1.0, trap_depth: 0.0, score: 0.1426}
  - name: forest3d-easy-023
    dim: 3
    family: forest3d
    tier: easy
    step_limit: 63
    start: {position: [10.583, 9.629, 41.236], heading: 0.964, pitch: 0.0}
    target: {center: [16.564, 40.123, 33.689], radius: 2.0}
    obstacles:
      - {center: [27.658, 31.251, 35.079], radius: 2.042}
      - {center: [12.722, 18.438, 26.272], radius: 1.861}
      - {center: [5.172, 34.725, 44.077], radius: 2.637}
      - {center: [6.605, 29.241, 27.285], radius: 2.041}
      - {center: [4.828, 11.767, 27.535], radius: 1.751}
      - {center: [17.048, 18.967, 35.105], radius: 1.714}
      - {center: [18.065, 32.86, 31.887], radius: 1.535}
      - {center: [1.895, 20.511, 38.863], radius: 2.05}
      - {center: [20.707, 33.157, 46.583], radius: 2.297}
      - {center: [24.569, 33.287, 23.391], radius: 1.882}
    oracle: {waypoints: [[10.583, 9.629, 41.236], [16.564, 40.123, 33.689]], planned_length: 31.9783, driven_length: 31.0972, optimal_time: 10.3657, step_limit: 63, oracle_steps: 32, min_clearance: 2.963, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.8883, average_visibility: 6.9846, dispersion: 0.1292, characteristic_dimension: 10.083, tortuosity: 1.0, trap_depth: 0.0, score: 0.187}
  - name: forest3d-easy-024
    dim: 3
    family: forest3d
    tier: easy
    step_limit: 64
    start: {position: [12.866, 19.382, 36.468], heading: -0.106, pitch: 0.0}
    target: {center: [44.471, 16.985, 34.849], radius: 2.0}
    obstacles:
      - {center: [30.793, 30.081, 26.213], radius: 1.689}
      - {center: [37.23, 24.193, 45.683], radius: 2.969}
      - {center: [33.769, 14.153, 22.279], radius: 2.132}
      - {center: [29.537, 26.867, 36.808], radius: 2.091}
      - {center: [23.422, 11.772, 33.867], radius: 1.63}
      - {center: [38.11, 7.191, 45.476], radius: 2.656}
      - {center: [18.542, 19.782, 38.128], radius: 1.654}
      - {center: [26.842, 14.861, 45.666], radius: 2.031}
      - {center: [17.769, 32.059, 33.917], radius: 2.592}
      - {center: [36.504, 22.159, 28.982], radius: 1.649}
      - {center: [18.146, 17.59, 23.183], radius: 2.81}
    oracle: {waypoints: [[12.866, 19.382, 36.468], [17.75, 16.75, 34.75], [44.471, 16.985, 34.849]], planned_length: 32.5302, driven_length: 31.5243, optimal_time: 10.5081, step_limit: 64, oracle_steps: 34, min_clearance: 2.2437, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.6275, average_visibility: 6.9495, dispersion: 0.5455, characteristic_dimension: 9.8927, tortuosity: 1.025, trap_depth: 0.0, score: 0.2114}
  - name: forest3d-easy-025
    dim: 3
    family: forest3d
    tier: easy
    step_limit: 65
    start: {position: [38.487, 15.31, 26.556], heading: 2.287, pitch: 0.0}
    target: {center: [10.815, 31.71, 35.425], radius: 2.0}
    obstacles:
      - {center: [33.38, 29.99, 38.091], radius: 1.824}
      - {center: [34.938, 21.993, 28.114], radius: 1.506}
      - {center: [18.587, 15.995, 24.713], radius: 1.864}
      - {center: [37.01, 32.0, 28.582], radius: 2.211}
      - {center: [29.057, 15.021, 37.652], radius: 1.604}
      - {center: [11.02, 31.233, 22.073], radius: 1.647}
      - {center: [17.86, 38.097, 33.98], radius: 2.382}
      - {center: [20.886, 28.283, 28.563], radius: 1.973}
      - {center: [28.473, 32.541, 20.165], radius: 2.037}
      - {center: [26.775, 7.735, 23.175], radius: 1.62}
      - {center: [14.794, 17.197, 40.394], radius: 2.629}
      - {center: [28.664, 19.194, 16.126], radius: 2.764}
    oracle: {waypoints: [[38.487, 15.31, 26.556], [33.75, 18.75, 30.25], [10.815, 31.71, 35.425]], planned_length: 33.7692, driven_length: 32.4767, optimal_time: 10.8256, step_limit: 65, oracle_steps: 38, min_clearance: 2.4104, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5424, average_visibility: 6.9471, dispersion: 0.4964, characteristic_dimension: 9.651, tortuosity: 1.0121, trap_depth: 0.0, score: 0.2146}
  - name: forest3d-easy-026
    dim: 3
    family: forest3d
    tier: easy
    step_limit: 68
    start: {position: [10.189, 31.923, 28.324], heading: -1.018, pitch: 0.0}
    target: {center: [33.034, 7.431, 18.148], radius: 2.0}
    obstacles:
      - {center: [21.213, 19.47, 27.341], radius: 1.897}
      - {center: [15.617, 28.94, 12.278], radius: 1.917}
      - {center: [35.595, 22.186, 15.644], radius: 2.143}
      - {center: [26.512, 18.936, 9.466], radius: 1.684}
      - {center: [28.651, 9.426, 12.612], radius: 1.595}
      - {center: [26.977, 34.525, 28.045], radius: 2.013}
      - {center: [39.949, 15.399, 30.319], radius: 2.7}
      - {center: [15.195, 7.336, 12.263], radius: 2.237}
      - {center: [24.79, 6.269, 31.25], radius: 2.966}
      - {center: [13.284, 21.927, 36.964], radius: 1.642}
      - {center: [7.557, 17.824, 19.468], radius: 2.917}
    oracle: {waypoints: [[10.189, 31.923, 28.324], [31.25, 10.75, 18.25], [33.034, 7.431, 18.148]], planned_length: 35.2869, driven_length: 33.7835, optimal_time: 11.2612, step_limit: 68, oracle_steps: 36, min_clearance: 2.8295, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5853, average_visibility: 6.9579, dispersion: 0.317, characteristic_dimension: 9.5956, tortuosity: 1.0081, trap_depth: 0.0, score: 0.2095}
  - name: forest3d-easy-027
    dim: 3
    family: forest3d
    tier: easy
    step_limit: 67
    start: {position: [15.557, 36.563, 27.086], heading: -0.952, pitch: 0.0}
    target: {center: [36.087, 8.466, 24.107], radius: 2.0}
    obstacles:
      - {center: [19.346, 29.463, 19.117], radius: 2.424}
      - {center: [30.805, 34.887, 13.829], radius: 2.007}
      - {center: [33.073, 11.295, 19.618], radius: 2.387}
      - {center: [27.541, 22.755, 34.196], radius: 2.152}
      - {center: [16.199, 26.524, 31.725], radius: 2.099}
      - {center: [28.097, 7.941, 35.85], radius: 2.579}
      - {center: [34.041, 33.606, 30.925], radius: 2.794}
      - {center: [40.398, 20.746, 9.87], radius: 1.854}
      - {center: [39.741, 20.475, 23.85], radius: 2.232}
      - {center: [29.516, 25.236, 20.404], radius: 2.007}
      - {center: [23.778, 2.871, 25.937], radius: 2.686}
      - {center: [15.21, 14.098, 24.892], radius: 2.031}
    oracle: {waypoints: [[15.557, 36.563, 27.086], [36.25, 8.75, 24.25], [36.087, 8.466, 24.107]], planned_length: 35.1396, driven_length: 33.4411, optimal_time: 11.147, step_limit: 67, oracle_steps: 34, min_clearance: 2.7054, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.6576, average_visibility: 6.9313, dispersion: 0.6901, characteristic_dimension: 9.7235, tortuosity: 1.0061, trap_depth: 0.0, score: 0.2134}
  - name: forest3d-easy-028
    dim: 3
    family: forest3d
    tier: easy
    step_limit: 71
    start: {position: [36.027, 8.086, 17.134], heading: 3.127, pitch: 0.0}
    target: {center: [5.125, 25.363, 23.192], radius: 2.0}
    obstacles:
      - {center: [26.152, 3.675, 9.574], radius: 2.104}
      - {center: [8.334, 28.063, 9.46], radius: 2.033}
      - {center: [16.453, 15.267, 10.796], radius: 2.871}
      - {center: [17.243, 16.755, 27.374], radius: 2.523}
      - {center: [26.218, 21.711, 4.885], radius: 2.699}
      - {center: [36.14, 13.808, 29.818], radius: 2.377}
      - {center: [34.651, 26.746, 25.795], radius: 2.615}
      - {center: [17.941, 30.909, 24.202], radius: 1.573}
      - {center: [23.817, 27.332, 15.902], radius: 2.325}
      - {center: [26.859, 6.727, 25.031], radius: 1.681}
      - {center: [9.957, 6.056, 15.042], radius: 2.588}
      - {center: [7.477, 10.507, 33.247], radius: 1.776}
    oracle: {waypoints: [[36.027, 8.086, 17.134], [5.125, 25.363, 23.192]], planned_length: 35.9183, driven_length: 35.0459, optimal_time: 11.682, step_limit: 71, oracle_steps: 36, min_clearance: 4.2844, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 4.2831, average_visibility: 6.9759, dispersion: 0.308, characteristic_dimension: 11.3475, tortuosity: 1.0, trap_depth: 0.0, score: 0.1295}
  - name: forest3d-easy-029
    dim: 3
    family: forest3d
    tier: easy
    step_limit: 61
    start: {position: [6.826, 7.413, 30.927], heading: -0.015, pitch: 0.0}
    target: {center: [37.597, 14.455, 34.94], radius: 2.0}
    obstacles:
      - {center: [33.619, 12.973, 45.308], radius: 2.715}
      - {center: [25.584, 26.703, 24.075], radius: 2.553}
      - {center: [34.472, 21.242, 25.028], radius: 1.826}
      - {center: [12.365, 14.024, 43.87], radius: 1.698}
      - {center: [22.049, 8.801, 37.964], radius: 2.695}
      - {center: [35.062, 3.277, 19.671], radius: 2.898}
      - {center: [18.98, 21.107, 32.31], radius: 1.519}
      - {center: [11.735, 3.506, 43.022], radius: 2.607}
      - {center: [36.523, 2.049, 45.818], radius: 2.131}
      - {center: [22.591, 22.561, 44.676], radius: 2.904}
    oracle: {waypoints: [[6.826, 7.413, 30.927], [37.597, 14.455, 34.94]], planned_length: 31.8206, driven_length: 30.3726, optimal_time: 10.1242, step_limit: 61, oracle_steps: 31, min_clearance: 2.5667, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.7714, average_visibility: 6.9457, dispersion: 0.3359, characteristic_dimension: 9.7741, tortuosity: 1.0, trap_depth: 0.0, score: 0.2005}
  - name: forest3d-easy-030
    dim: 3
    family: forest3d
    tier: easy
    step_limit: 71
    start: {position: [43.506, 41.103, 16.78], heading: -1.32, pitch: 0.0}
    target: {center: [36.86, 6.572, 9.967], radius: 2.0}
    obstacles:
      - {center: [44.897, 33.737, 8.702], radius: 2.535}
      - {center: [39.794, 18.11, 30.247], radius: 1.971}
      - {center: [28.983, 11.144, 9.766], radius: 1.575}
      - {center: [34.281, 34.688, 22.051], radius: 2.153}
      - {center: [36.434, 26.015, 14.864], radius: 2.709}
      - {center: [48.453, 21.825, 1.981], radius: 2.24}
      - {center: [30.342, 9.742, 22.861], radius: 1.629}
      - {center: [48.803, 27.082, 19.194], radius: 2.472}
      - {center: [27.686, 20.286, 18.382], radius: 2.084}
      - {center: [41.417, 7.172, 15.898], radius: 2.266}
    oracle: {waypoints: [[43.506, 41.103, 16.78], [41.75, 24.25, 14.75], [36.86, 6.572, 9.967]], planned_length: 36.0206, driven_length: 35.1447, optimal_time: 11.7149, step_limit: 71, oracle_steps: 36, min_clearance: 2.9487, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.7615, average_visibility: 6.9069, dispersion: 0.9269, characteristic_dimension: 9.2371, tortuosity: 1.0056, trap_depth: 0.0, score: 0.2231}
  - name: forest3d-easy-031
    dim: 3
    family: forest3d
    tier: easy
    step_limit: 61
    start: {position: [44.013, 38.56, 6.441], heading: -2.283, pitch: 0.0}
    target: {center: [19.752, 18.518, 6.235], radius: 2.0}
    obstacles:
      - {center: [42.396, 29.307, 22.824], radius: 2.69}
      - {center: [37.945, 26.929, 4.095], radius: 2.256}
      - {center: [28.219, 25.763, 16.517], radius: 2.916}
      - {center: [22.986, 31.075, 5.002], radius: 2.66}
      - {center: [28.879, 43.838, 6.079], radius: 2.962}
      - {center: [25.841, 19.005, 7.935], radius: 2.146}
      - {center: [33.651, 36.461, 15.985], radius: 1.765}
      - {center: [14.666, 31.237, 15.089], radius: 2.779}
    oracle: {waypoints: [[44.013, 38.56, 6.441], [22.25, 21.75, 6.25], [19.752, 18.518, 6.235]], planned_length: 31.5847, driven_length: 30.2365, optimal_time: 10.0788, step_limit: 61, oracle_steps: 31, min_clearance: 2.557, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5326, average_visibility: 6.873, dispersion: 2.3438, characteristic_dimension: 9.1273, tortuosity: 1.0037, trap_depth: 0.0, score: 0.2617}
  - name: forest3d-easy-032
    dim: 3
    family: forest3d
    tier: easy
    step_limit: 65
    start: {position: [13.972, 10.222, 21.598], heading: 0.551, pitch: 0.0}
    target: {center: [32.456, 37.545, 27.922], radius: 2.0}
    obstacles:
      - {center: [12.912, 21.984, 23.142], radius: 2.662}
      - {center: [27.355, 25.34, 39.754], radius: 2.249}
      - {center: [26.73, 16.048, 26.513], radius: 2.68}
      - {center: [24.599, 35.455, 35.349], radius: 2.715}
      - {center: [37.707, 22.873, 27.587], radius: 2.502}
      - {center: [15.976, 38.533, 24.902], radius: 1.592}
      - {center: [21.41, 15.321, 14.744], radius: 2.68}
      - {center: [35.387, 13.01, 21.666], radius: 1.654}
      - {center: [17.406, 18.657, 32.851], radius: 1.98}
      - {center: [16.312, 24.45, 9.946], radius: 2.152}
      - {center: [30.332, 37.574, 9.979], radius: 1.735}
    oracle: {waypoints: [[13.972, 10.222, 21.598], [32.456, 37.545, 27.922]], planned_length: 33.5887, driven_length: 32.1378, optimal_time: 10.7126, step_limit: 65, oracle_steps: 33, min_clearance: 4.5532, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 4.8097, average_visibility: 6.981, dispersion: 0.5441, characteristic_dimension: 11.8971, tortuosity: 1.0, trap_depth: 0.0, score: 0.11}
  - name: forest3d-easy-033
    dim: 3
    family: forest3d
    tier: easy
    step_limit: 66
    start: {position: [37.478, 9.884, 16.631], heading: 2.487, pitch: 0.0}
    target: {center: [5.336, 16.528, 25.737], radius: 2.0}
    obstacles:
      - {center: [23.307, 19.269, 37.993], radius: 2.56}
      - {center: [10.445, 30.228, 22.539], radius: 2.162}
      - {center: [8.362, 0.82, 28.534], radius: 2.23}
      - {center: [19.439, 21.22, 11.033], radius: 2.601}
      - {center: [16.372, 18.895, 26.483], radius: 2.515}
      - {center: [31.858, 15.866, 8.069], radius: 2.329}
      - {center: [29.796, 0.047, 17.634], radius: 2.463}
      - {center: [31.065, 6.224, 27.741], radius: 2.85}
      - {center: [6.8, 20.379, 15.364], radius: 2.529}
      - {center: [19.105, 5.44, 26.889], radius: 2.432}
      - {center: [3.478, 4.313, 18.676], radius: 2.074}
      - {center: [24.474, 29.718, 18.239], radius: 2.238}
    oracle: {waypoints: [[37.478, 9.884, 16.631], [5.336, 16.528, 25.737]], planned_length: 34.0613, driven_length: 32.9285, optimal_time: 10.9762, step_limit: 66, oracle_steps: 34, min_clearance: 3.2915, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.2152, average_visibility: 6.979, dispersion: 0.2415, characteristic_dimension: 10.4388, tortuosity: 1.0, trap_depth: 0.0, score: 0.1742}
  - name: forest3d-easy-034
    dim: 3
    family: forest3d
    tier: easy
    step_limit: 63
    start: {position: [12.045, 5.697, 22.333], heading: 1.552, pitch: 0.0}
    target: {center: [8.905, 38.596, 22.695], radius: 2.0}
    obstacles:
      - {center: [0.613, 26.142, 15.178], radius: 2.694}
      - {center: [24.838, 20.924, 13.263], radius: 2.091}
      - {center: [15.332, 18.062, 30.795], radius: 2.906}
      - {center: [17.12, 31.576, 27.836], radius: 2.059}
      - {center: [21.475, 30.943, 17.125], radius: 1.806}
      - {center: [8.47, 17.077, 10.355], radius: 2.353}
      - {center: [3.77, 35.409, 7.281], radius: 2.871}
      - {center: [1.571, 15.306, 32.1], radius: 1.996}
      - {center: [14.386, 19.655, 19.113], radius: 1.742}
      - {center: [8.047, 30.959, 33.769], radius: 1.606}
    oracle: {waypoints: [[12.045, 5.697, 22.333], [8.905, 38.596, 22.695]], planned_length: 33.0505, driven_length: 31.4939, optimal_time: 10.498, step_limit: 63, oracle_steps: 32, min_clearance: 3.2307, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.2305, average_visibility: 6.9891, dispersion: 0.1841, characteristic_dimension: 10.2483, tortuosity: 1.0, trap_depth: 0.0, score: 0.1752}
  - name: forest3d-easy-035
    dim: 3
    family: forest3d
    tier: easy
    step_limit: 66
    start: {position: [27.223, 11.945, 30.015], heading: 1.959, pitch: 0.0}
    target: {center: [13.447, 40.564, 37.812], radius: 2.0}
    obstacles:
      - {center: [27.048, 24.463, 29.524], radius: 1.645}
      - {center: [13.22, 40.954, 23.232], radius: 2.908}
      - {center: [15.849, 33.331, 32.276], radius: 2.213}
      - {center: [21.21, 21.933, 15.119], radius: 1.677}
      - {center: [14.335, 20.895, 45.32], radius: 2.388}
      - {center: [27.191, 30.874, 38.044], radius: 1.719}
      - {center: [27.678, 37.35, 27.899], radius: 2.024}
      - {center: [14.196, 13.328, 27.476], radius: 1.725}
      - {center: [26.787, 15.877, 37.869], radius: 2.659}
      - {center: [19.055, 26.035, 24.214], radius: 1.658}
    oracle: {waypoints: [[27.223, 11.945, 30.015], [13.25, 34.75, 37.75], [13.447, 40.564, 37.812]], planned_length: 33.6591, driven_length: 32.6535, optimal_time: 10.8845, step_limit: 66, oracle_steps: 35, min_clearance: 2.5101, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5661, average_visibility: 6.9285, dispersion: 0.5049, characteristic_dimension: 9.6052, tortuosity: 1.0292, trap_depth: 0.0, score: 0.2179}
  - name: forest3d-easy-036
    dim: 3
    family: forest3d
    tier: easy
    step_limit: 59
    start: {position: [39.484, 39.173, 35.06], heading: -2.368, pitch: 0.0}
    target: {center: [19.787, 16.014, 28.431], radius: 2.0}
    obstacles:
      - {center: [36.682, 23.904, 22.192], radius: 2.577}
      - {center: [19.419, 23.441, 36.145], radius: 2.394}
      - {center: [32.225, 23.799, 43.053], radius: 2.067}
      - {center: [29.884, 38.791, 21.332], radius: 1.748}
      - {center: [36.237, 33.864, 43.86], radius: 2.649}
      - {center: [41.638, 22.143, 35.512], radius: 2.556}
      - {center: [26.997, 32.844, 31.207], radius: 1.885}
      - {center: [19.629, 24.461, 20.803], radius: 2.166}
      - {center: [22.569, 22.285, 45.912], radius: 1.814}
      - {center: [28.254, 29.674, 18.096], radius: 1.742}
      - {center: [23.723, 32.348, 42.297], radius: 2.736}
      - {center: [26.908, 13.899, 37.011], radius: 2.098}
    oracle: {waypoints: [[39.484, 39.173, 35.06], [19.787, 16.014, 28.431]], planned_length: 31.1168, driven_length: 29.203, optimal_time: 9.7343, step_limit: 59, oracle_steps: 30, min_clearance: 3.5792, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.6207, average_visibility: 6.9732, dispersion: 0.4444, characteristic_dimension: 10.7957, tortuosity: 1.0, trap_depth: 0.0, score: 0.1608}
  - name: forest3d-easy-037
    dim: 3
    family: forest3d
    tier: easy
    step_limit: 58
    start: {position: [42.756, 15.781, 26.545], heading: 3.076, pitch: 0.0}
    target: {center: [14.449, 8.954, 34.106], radius: 2.0}
    obstacles:
      - {center: [30.775, 10.163, 20.071], radius: 1.762}
      - {center: [30.848, 21.052, 31.54], radius: 1.529}
      - {center: [14.677, 23.906, 33.505], radius: 2.433}
      - {center: [21.14, 15.222, 34.22], radius: 2.219}
      - {center: [39.36, 13.822, 37.196], radius: 2.537}
      - {center: [24.769, 3.58, 30.086], radius: 2.467}
      - {center: [20.556, 6.248, 42.945], radius: 2.986}
      - {center: [39.853, 3.044, 27.277], radius: 2.642}
      - {center: [20.382, 10.839, 22.4], radius: 1.667}
      - {center: [24.71, 29.266, 31.399], radius: 2.505}
      - {center: [30.793, 10.408, 49.145], radius: 1.805}
    oracle: {waypoints: [[42.756, 15.781, 26.545], [14.449, 8.954, 34.106]], planned_length: 30.0843, driven_length: 28.9885, optimal_time: 9.6628, step_limit: 58, oracle_steps: 30, min_clearance: 2.8695, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.7753, average_visibility: 6.9516, dispersion: 0.5574, characteristic_dimension: 9.7951, tortuosity: 1.0, trap_depth: 0.0, score: 0.2045}
  - name: forest3d-easy-038
    dim: 3
    family: forest3d
    tier: easy
    step_limit: 60
    start: {position: [33.894, 33.279, 30.562], heading: -1.754, pitch: 0.0}
    target: {center: [43.62, 5.248, 23.442], radius: 2.0}
    obstacles:
      - {center: [31.044, 26.571, 34.496], radius: 1.831}
      - {center: [27.857, 17.671, 20.801], radius: 2.911}
      - {center: [43.249, 15.654, 12.95], radius: 1.601}
      - {center: [46.908, 26.067, 21.092], radius: 1.754}
      - {center: [40.122, 6.105, 31.949], radius: 2.314}
      - {center: [40.834, 9.913, 20.871], radius: 2.465}
      - {center: [39.345, 23.974, 41.348], radius: 2.937}
      - {center: [36.459, 27.486, 14.797], radius: 1.752}
      - {center: [28.528, 4.051, 22.959], radius: 2.304}
    oracle: {waypoints: [[33.894, 33.279, 30.562], [41.25, 7.75, 25.75], [43.62, 5.248, 23.442]], planned_length: 31.1477, driven_length: 29.8542, optimal_time: 9.9514, step_limit: 60, oracle_steps: 32, min_clearance: 2.8096, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.7309, average_visibility: 6.897, dispersion: 0.8783, characteristic_dimension: 7.1927, tortuosity: 1.0208, trap_depth: 0.0, score: 0.2567}
  - name: forest3d-easy-039
    dim: 3
    family: forest3d
    tier: easy
    step_limit: 65
    start: {position: [17.501, 38.079, 31.612], heading: -1.651, pitch: 0.0}
    target: {center: [14.352, 9.485, 41.154], radius: 2.0}
    obstacles:
      - {center: [17.227, 9.862, 30.074], radius: 2.339}
      - {center: [22.347, 27.703, 28.465], radius: 2.134}
      - {center: [7.342, 15.422, 38.909], radius: 2.705}
      - {center: [4.519, 23.481, 27.694], radius: 2.45}
      - {center: [29.166, 24.344, 38.176], radius: 2.586}
      - {center: [4.879, 34.141, 37.967], radius: 1.518}
      - {center: [13.136, 27.235, 36.085], radius: 2.299}
      - {center: [20.224, 18.229, 21.206], radius: 1.59}
      - {center: [10.993, 31.784, 46.397], radius: 1.743}
      - {center: [23.315, 34.189, 36.478], radius: 1.98}
    oracle: {waypoints: [[17.501, 38.079, 31.612], [14.25, 28.75, 41.25], [14.352, 9.485, 41.154]], planned_length: 33.0673, driven_length: 32.46, optimal_time: 10.82, step_limit: 65, oracle_steps: 42, min_clearance: 2.7743, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.6841, average_visibility: 6.9125, dispersion: 0.9353, characteristic_dimension: 10.0966, tortuosity: 1.091, trap_depth: 0.0, score: 0.2254}
  - name: forest3d-easy-040
    dim: 3
    family: forest3d
    tier: easy
    step_limit: 65
    start: {position: [13.958, 19.843, 20.048], heading: 1.165, pitch: 0.0}
    target: {center: [38.215, 42.813, 14.993], radius: 2.0}
    obstacles:
      - {center: [31.746, 20.323, 17.624], radius: 2.401}
      - {center: [30.662, 48.563, 22.1], radius: 2.536}
      - {center: [42.835, 34.745, 21.843], radius: 1.862}
      - {center: [22.312, 34.134, 23.377], radius: 2.053}
      - {center: [30.8, 41.366, 4.733], radius: 1.906}
      - {center: [16.801, 19.924, 5.549], radius: 2.944}
      - {center: [21.942, 46.322, 14.603], radius: 1.64}
      - {center: [31.372, 25.859, 32.591], radius: 2.557}
      - {center: [15.707, 34.737, 6.712], radius: 2.116}
      - {center: [26.008, 28.346, 5.215], radius: 2.847}
      - {center: [35.607, 30.252, 10.873], radius: 1.935}
      - {center: [11.741, 36.153, 19.606], radius: 2.385}
    oracle: {waypoints: [[13.958, 19.843, 20.048], [38.215, 42.813, 14.993]], planned_length: 33.7872, driven_length: 32.1937, optimal_time: 10.7312, step_limit: 65, oracle_steps: 33, min_clearance: 5.2672, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 5.2686, average_visibility: 6.9979, dispersion: 0.1071, characteristic_dimension: 12.7887, tortuosity: 1.0, trap_depth: 0.0, score: 0.0731}
  - name: forest3d-easy-041
    dim: 3
    family: forest3d
    tier: easy
    step_limit: 59
    start: {position: [10.503, 35.537, 36.729], heading: 0.269, pitch: 0.0}
    target: {center: [39.823, 42.499, 41.528], radius: 2.0}
    obstacles:
      - {center: [29.426, 35.958, 26.543], radius: 1.704}
      - {center: [24.974, 40.687, 46.697], radius: 1.75}
      - {center: [22.814, 39.845, 33.855], radius: 1.995}
      - {center: [21.24, 49.481, 42.542], radius: 1.584}
      - {center: [32.198, 30.311, 42.189], radius: 2.631}
      - {center: [10.988, 49.501, 42.228], radius: 1.892}
      - {center: [35.314, 44.983, 29.812], radius: 2.848}
      - {center: [19.174, 28.558, 28.622], radius: 2.95}
      - {center: [19.346, 45.076, 25.524], radius: 2.132}
    oracle: {waypoints: [[10.503, 35.537, 36.729], [39.823, 42.499, 41.528]], planned_length: 30.515, driven_length: 29.423, optimal_time: 9.8077, step_limit: 59, oracle_steps: 30, min_clearance: 3.136, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.0663, average_visibility: 6.9621, dispersion: 0.3817, characteristic_dimension: 10.1255, tortuosity: 1.0, trap_depth: 0.0, score: 0.1868}
  - name: forest3d-easy-042
    dim: 3
    family: forest3d
    tier: easy
    step_limit: 66
    start: {position: [15.86, 37.88, 7.046], heading: -0.625, pitch: 0.0}
    target: {center: [38.367, 14.544, 14.265], radius: 2.0}
    obstacles:
      - {center: [18.669, 25.195, 15.028], radius: 2.157}
      - {center: [25.393, 38.765, 4.56], radius: 2.12}
      - {center: [29.485, 15.155, 15.444], radius: 1.558}
      - {center: [39.409, 22.081, 6.025], radius: 2.847}
      - {center: [24.844, 25.135, 0.421], radius: 2.815}
      - {center: [41.657, 30.101, 23.408], radius: 2.596}
      - {center: [23.472, 20.606, 23.959], radius: 2.593}
      - {center: [28.227, 40.681, 18.086], radius: 2.627}
      - {center: [12.953, 24.934, 24.263], radius: 2.694}
      - {center: [28.219, 29.934, 10.099], radius: 2.033}
    oracle: {waypoints: [[15.86, 37.88, 7.046], [26.75, 26.75, 14.25], [38.367, 14.544, 14.265]], planned_length: 34.0077, driven_length: 32.5936, optimal_time: 10.8645, step_limit: 66, oracle_steps: 36, min_clearance: 2.7699, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5788, average_visibility: 6.9543, dispersion: 0.5749, characteristic_dimension: 9.8249, tortuosity: 1.0239, trap_depth: 0.0, score: 0.2142}
  - name: forest3d-easy-043
    dim: 3
    family: forest3d
    tier: easy
    step_limit: 64
    start: {position: [13.528, 7.908, 29.098], heading: -0.128, pitch: 0.0}
    target: {center: [43.067, 18.781, 32.722], radius: 2.0}
    obstacles:
      - {center: [22.807, 1.778, 38.655], radius: 1.696}
      - {center: [27.852, 21.299, 23.141], radius: 1.759}
      - {center: [33.527, 31.246, 32.315], radius: 1.607}
      - {center: [25.04, 9.223, 46.789], radius: 2.616}
      - {center: [40.675, 13.433, 42.31], radius: 2.227}
      - {center: [33.276, 23.299, 43.944], radius: 2.228}
      - {center: [26.086, 10.325, 30.722], radius: 2.93}
      - {center: [34.838, 8.99, 23.026], radius: 2.428}
      - {center: [18.761, 22.126, 35.461], radius: 2.305}
      - {center: [44.912, 5.516, 30.344], radius: 1.586}
      - {center: [36.411, 15.313, 12.928], radius: 1.593}
    oracle: {waypoints: [[13.528, 7.908, 29.098], [28.25, 18.75, 32.75], [43.067, 18.781, 32.722]], planned_length: 33.4617, driven_length: 31.9757, optimal_time: 10.6586, step_limit: 64, oracle_steps: 35, min_clearance: 2.4922, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.612, average_visibility: 6.919, dispersion: 0.563, characteristic_dimension: 9.6609, tortuosity: 1.0561, trap_depth: 0.0, score: 0.2212}
  - name: forest3d-easy-044
    dim: 3
    family: forest3d
    tier: easy
    step_limit: 67
    start: {position: [7.751, 12.67, 12.853], heading: 0.801, pitch: 0.0}
    target: {center: [33.506, 35.582, 11.164], radius: 2.0}
    obstacles:
      - {center: [32.675, 29.797, 23.574], radius: 1.883}
      - {center: [11.205, 26.449, 2.672], radius: 2.266}
      - {center: [5.029, 26.961, 16.279], radius: 2.054}
      - {center: [13.319, 19.377, 18.884], radius: 2.067}
      - {center: [16.367, 32.288, 16.396], radius: 2.643}
      - {center: [25.402, 39.627, 18.807], radius: 1.767}
      - {center: [23.146, 43.582, 8.444], radius: 2.723}
      - {center: [21.281, 10.677, 15.953], radius: 1.827}
      - {center: [21.946, 19.272, 6.776], radius: 2.188}
      - {center: [35.613, 25.211, 7.865], radius: 2.563}
      - {center: [30.504, 19.101, 19.666], radius: 2.561}
    oracle: {waypoints: [[7.751, 12.67, 12.853], [33.506, 35.582, 11.164]], planned_length: 34.5128, driven_length: 33.4927, optimal_time: 11.1642, step_limit: 67, oracle_steps: 34, min_clearance: 4.4344, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 4.5114, average_visibility: 6.98, dispersion: 0.3524, characteristic_dimension: 11.6854, tortuosity: 1.0, trap_depth: 0.0, score: 0.1183}
  - name: forest3d-easy-045
    dim: 3
    family: forest3d
    tier: easy
    step_limit: 69
    start: {position: [38.518, 28.653, 29.717], heading: -2.835, pitch: 0.0}
    target: {center: [6.442, 28.007, 36.867], radius: 2.0}
    obstacles:
      - {center: [13.733, 38.963, 35.944], radius: 2.536}
      - {center: [18.649, 19.766, 29.226], radius: 2.507}
      - {center: [30.516, 38.683, 39.623], radius: 1.564}
      - {center: [22.589, 31.437, 19.799], radius: 2.356}
      - {center: [12.045, 27.354, 39.982], radius: 2.357}
      - {center: [30.224, 14.305, 18.487], radius: 1.803}
      - {center: [28.745, 39.195, 26.13], radius: 1.664}
      - {center: [31.388, 25.552, 31.685], radius: 2.754}
      - {center: [26.282, 27.173, 42.265], radius: 1.612}
      - {center: [12.451, 14.681, 37.399], radius: 1.678}
      - {center: [35.716, 16.85, 38.722], radius: 2.904}
      - {center: [6.992, 24.32, 27.382], radius: 1.903}
    oracle: {waypoints: [[38.518, 28.653, 29.717], [32.75, 29.75, 35.25], [10.75, 29.75, 35.25], [6.442, 28.007, 36.867]], planned_length: 34.9882, driven_length: 34.255, optimal_time: 11.4183, step_limit: 69, oracle_steps: 45, min_clearance: 2.2907, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5392, average_visibility: 6.9116, dispersion: 0.591, characteristic_dimension: 9.7727, tortuosity: 1.0645, trap_depth: 0.0, score: 0.2237}
  - name: forest3d-easy-046
    dim: 3
    family: forest3d
    tier: easy
    step_limit: 70
    start: {position: [5.863, 31.214, 5.026], heading: 0.25, pitch: 0.0}
    target: {center: [39.846, 21.917, 11.886], radius: 2.0}
    obstacles:
      - {center: [25.894, 12.672, 4.283], radius: 1.88}
      - {center: [36.034, 29.08, 10.956], radius: 2.238}
      - {center: [30.244, 20.289, 13.981], radius: 1.957}
      - {center: [10.602, 30.414, 18.108], radius: 2.94}
      - {center: [22.876, 32.077, 11.639], radius: 2.841}
      - {center: [16.133, 18.717, 19.535], radius: 2.136}
      - {center: [23.873, 11.93, 17.591], radius: 1.838}
      - {center: [31.144, 34.405, 21.496], radius: 1.981}
    oracle: {waypoints: [[5.863, 31.214, 5.026], [39.846, 21.917, 11.886]], planned_length: 35.8934, driven_length: 34.9863, optimal_time: 11.6621, step_limit: 70, oracle_steps: 36, min_clearance: 3.292, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.4735, average_visibility: 6.9162, dispersion: 0.9701, characteristic_dimension: 10.5864, tortuosity: 1.0, trap_depth: 0.0, score: 0.1808}
  - name: forest3d-easy-047
    dim: 3
    family: forest3d
    tier: easy
    step_limit: 71
    start: {position: [42.9, 5.15, 24.69], heading: 1.488, pitch: 0.0}
    target: {center: [30.428, 37.393, 20.08], radius: 2.0}
    obstacles:
      - {center: [41.43, 25.255, 26.23], radius: 2.412}
      - {center: [35.034, 15.791, 33.081], radius: 2.593}
      - {center: [23.984, 17.242, 13.356], radius: 1.827}
      - {center: [26.838, 28.121, 35.732], radius: 2.636}
      - {center: [35.151, 7.654, 17.55], radius: 2.589}
      - {center: [43.624, 14.281, 21.736], radius: 2.559}
      - {center: [40.057, 24.523, 16.017], radius: 1.778}
      - {center: [40.789, 37.867, 32.543], radius: 2.796}
      - {center: [43.587, 34.844, 14.822], radius: 1.608}
      - {center: [30.792, 28.892, 16.857], radius: 2.282}
      - {center: [18.222, 27.859, 11.352], radius: 2.878}
    oracle: {waypoints: [[42.9, 5.15, 24.69], [34.25, 21.25, 20.25], [34.25, 30.25, 20.25], [30.428, 37.393, 20.08]], planned_length: 35.9112, driven_length: 35.292, optimal_time: 11.764, step_limit: 71, oracle_steps: 38, min_clearance: 2.5874, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.511, average_visibility: 6.8955, dispersion: 0.8184, characteristic_dimension: 9.5629, tortuosity: 1.0296, trap_depth: 0.0, score: 0.2276}
  - name: forest3d-easy-048
    dim: 3
    family: forest3d
    tier: easy
    step_limit: 63
    start: {position: [35.918, 9.436, 25.917], heading: 1.874, pitch: 0.0}
    target: {center: [35.211, 41.93, 22.852], radius: 2.0}
    obstacles:
      - {center: [34.234, 16.731, 11.635], radius: 2.334}
      - {center: [35.519, 33.169, 9.356], radius: 2.497}
      - {center: [28.739, 37.696, 38.386], radius: 2.137}
      - {center: [24.247, 38.562, 15.453], radius: 2.139}
      - {center: [34.396, 19.292, 28.555], radius: 1.769}
      - {center: [44.792, 26.018, 12.569], radius: 1.989}
      - {center: [33.399, 29.02, 33.021], radius: 1.525}
      - {center: [44.601, 14.306, 18.192], radius: 2.04}
      - {center: [47.218, 31.827, 29.768], radius: 2.178}
      - {center: [22.745, 21.947, 15.495], radius: 2.184}
      - {center: [40.879, 36.837, 21.216], radius: 1.552}
    oracle: {waypoints: [[35.918, 9.436, 25.917], [35.25, 30.25, 22.75], [35.211, 41.93, 22.852]], planned_length: 32.7447, driven_length: 31.2638, optimal_time: 10.4213, step_limit: 63, oracle_steps: 32, min_clearance: 2.4394, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5024, average_visibility: 6.9512, dispersion: 0.404, characteristic_dimension: 9.5592, tortuosity: 1.003, trap_depth: 0.0, score: 0.2137}
  - name: forest3d-easy-049
    dim: 3
    family: forest3d
    tier: easy
    step_limit: 68
    start: {position: [23.433, 43.823, 9.895], heading: -1.403, pitch: 0.0}
    target: {center: [38.28, 13.062, 19.142], radius: 2.0}
    obstacles:
      - {center: [32.249, 11.295, 12.939], radius: 1.575}
      - {center: [32.79, 32.89, 9.182], radius: 2.977}
      - {center: [14.678, 32.962, 12.523], radius: 2.852}
      - {center: [28.445, 18.165, 5.683], radius: 2.804}
      - {center: [44.443, 21.535, 19.358], radius: 2.512}
      - {center: [32.065, 22.687, 25.539], radius: 1.922}
      - {center: [20.117, 20.919, 19.58], radius: 2.799}
      - {center: [43.238, 32.197, 14.604], radius: 1.956}
      - {center: [42.138, 21.525, 30.812], radius: 2.333}
      - {center: [33.824, 34.904, 29.849], radius: 2.95}
      - {center: [18.468, 32.93, 1.07], radius: 1.512}
      - {center: [29.388, 41.824, 21.425], radius: 2.701}
    oracle: {waypoints: [[23.433, 43.823, 9.895], [38.28, 13.062, 19.142]], planned_length: 35.3861, driven_length: 33.9305, optimal_time: 11.3102, step_limit: 68, oracle_steps: 35, min_clearance: 2.8835, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.6975, average_visibility: 6.9605, dispersion: 0.289, characteristic_dimension: 9.7147, tortuosity: 1.0, trap_depth: 0.0, score: 0.2023}
