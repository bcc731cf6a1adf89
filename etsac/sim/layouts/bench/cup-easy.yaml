layouts:
  - name: cup-easy-000
    dim: 2
    family: cup
    tier: easy
    step_limit: 84
    start: {position: [14.868, 36.688], heading: -1.154}
    target: {center: [31.239, 11.457], radius: 2.0}
    obstacles:
      - {center: [15.649, 16.841], radius: 1.5}
      - {center: [15.104, 17.68], radius: 1.5}
      - {center: [31.587, 27.183], radius: 1.5}
      - {center: [31.043, 28.022], radius: 1.5}
      - {center: [16.193, 16.002], radius: 1.5}
      - {center: [17.419, 16.798], radius: 1.5}
      - {center: [18.645, 17.593], radius: 1.5}
      - {center: [19.871, 18.389], radius: 1.5}
      - {center: [21.097, 19.184], radius: 1.5}
      - {center: [22.323, 19.98], radius: 1.5}
      - {center: [23.549, 20.776], radius: 1.5}
      - {center: [24.775, 21.571], radius: 1.5}
      - {center: [26.002, 22.367], radius: 1.5}
      - {center: [27.228, 23.162], radius: 1.5}
      - {center: [28.454, 23.958], radius: 1.5}
      - {center: [29.68, 24.753], radius: 1.5}
      - {center: [30.906, 25.549], radius: 1.5}
      - {center: [32.132, 26.344], radius: 1.5}
    oracle: {waypoints: [[14.868, 36.688], [33.75, 32.25], [35.25, 30.75], [36.875, 28.0], [37.125, 26.0], [31.239, 11.457]], planned_length: 42.4166, driven_length: 41.7006, optimal_time: 13.9002, step_limit: 84, oracle_steps: 47, min_clearance: 3.2163, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.2352, average_visibility: 6.8022, dispersion: 1.1813, characteristic_dimension: 10.2618, tortuosity: 1.4103, score: 0.2982}
  - name: cup-easy-001
    dim: 2
    family: cup
    tier: easy
    step_limit: 84
    start: {position: [33.735, 39.465], heading: -1.456}
    target: {center: [25.445, 8.687], radius: 2.0}
    obstacles:
      - {center: [18.376, 24.508], radius: 1.5}
      - {center: [18.636, 25.473], radius: 1.5}
      - {center: [36.722, 19.566], radius: 1.5}
      - {center: [36.983, 20.532], radius: 1.5}
      - {center: [18.116, 23.542], radius: 1.5}
      - {center: [19.527, 23.162], radius: 1.5}
      - {center: [20.939, 22.782], radius: 1.5}
      - {center: [22.35, 22.402], radius: 1.5}
      - {center: [23.761, 22.022], radius: 1.5}
      - {center: [25.172, 21.641], radius: 1.5}
      - {center: [26.584, 21.261], radius: 1.5}
      - {center: [27.995, 20.881], radius: 1.5}
      - {center: [29.406, 20.501], radius: 1.5}
      - {center: [30.817, 20.121], radius: 1.5}
      - {center: [32.229, 19.741], radius: 1.5}
      - {center: [33.64, 19.361], radius: 1.5}
      - {center: [35.051, 18.981], radius: 1.5}
      - {center: [36.462, 18.601], radius: 1.5}
    oracle: {waypoints: [[33.735, 39.465], [42.0, 21.125], [41.375, 17.625], [40.25, 15.25], [28.375, 8.625], [25.445, 8.687]], planned_length: 42.8283, driven_length: 41.7849, optimal_time: 13.9283, step_limit: 84, oracle_steps: 46, min_clearance: 3.255, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.2727, average_visibility: 6.8217, dispersion: 1.052, characteristic_dimension: 10.2944, tortuosity: 1.3436, score: 0.2855}
  - name: cup-easy-002
    dim: 2
    family: cup
    tier: easy
    step_limit: 90
    start: {position: [9.474, 19.74], heading: 0.285}
    target: {center: [42.944, 17.042], radius: 2.0}
    obstacles:
      - {center: [28.854, 8.947], radius: 1.5}
      - {center: [27.857, 9.027], radius: 1.5}
      - {center: [30.38, 27.886], radius: 1.5}
      - {center: [29.384, 27.966], radius: 1.5}
      - {center: [29.851, 8.867], radius: 1.5}
      - {center: [29.968, 10.323], radius: 1.5}
      - {center: [30.085, 11.78], radius: 1.5}
      - {center: [30.203, 13.237], radius: 1.5}
      - {center: [30.32, 14.694], radius: 1.5}
      - {center: [30.438, 16.151], radius: 1.5}
      - {center: [30.555, 17.608], radius: 1.5}
      - {center: [30.673, 19.064], radius: 1.5}
      - {center: [30.79, 20.521], radius: 1.5}
      - {center: [30.908, 21.978], radius: 1.5}
      - {center: [31.025, 23.435], radius: 1.5}
      - {center: [31.142, 24.892], radius: 1.5}
      - {center: [31.26, 26.348], radius: 1.5}
      - {center: [31.377, 27.805], radius: 1.5}
    oracle: {waypoints: [[9.474, 19.74], [25.25, 4.75], [27.875, 4.0], [29.5, 3.875], [32.5, 4.625], [42.944, 17.042]], planned_length: 45.4394, driven_length: 44.6897, optimal_time: 14.8966, step_limit: 90, oracle_steps: 49, min_clearance: 3.5751, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.258, average_visibility: 6.6988, dispersion: 1.6721, characteristic_dimension: 7.3671, tortuosity: 1.3532, score: 0.3593}
  - name: cup-easy-003
    dim: 2
    family: cup
    tier: easy
    step_limit: 90
    start: {position: [20.954, 9.107], heading: 0.84}
    target: {center: [32.245, 41.168], radius: 2.0}
    obstacles:
      - {center: [36.357, 23.628], radius: 1.5}
      - {center: [36.025, 22.685], radius: 1.5}
      - {center: [18.436, 29.939], radius: 1.5}
      - {center: [18.103, 28.996], radius: 1.5}
      - {center: [36.689, 24.571], radius: 1.5}
      - {center: [35.31, 25.057], radius: 1.5}
      - {center: [33.932, 25.542], radius: 1.5}
      - {center: [32.553, 26.028], radius: 1.5}
      - {center: [31.175, 26.513], radius: 1.5}
      - {center: [29.796, 26.999], radius: 1.5}
      - {center: [28.418, 27.484], radius: 1.5}
      - {center: [27.039, 27.97], radius: 1.5}
      - {center: [25.661, 28.455], radius: 1.5}
      - {center: [24.282, 28.941], radius: 1.5}
      - {center: [22.903, 29.426], radius: 1.5}
      - {center: [21.525, 29.912], radius: 1.5}
      - {center: [20.146, 30.397], radius: 1.5}
      - {center: [18.768, 30.883], radius: 1.5}
    oracle: {waypoints: [[20.954, 9.107], [13.125, 28.5], [14.125, 32.75], [15.75, 34.875], [32.245, 41.168]], planned_length: 45.6095, driven_length: 44.7404, optimal_time: 14.9135, step_limit: 90, oracle_steps: 50, min_clearance: 3.4432, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.2332, average_visibility: 6.8259, dispersion: 1.0217, characteristic_dimension: 10.2792, tortuosity: 1.3418, score: 0.2861}
  - name: cup-easy-004
    dim: 2
    family: cup
    tier: easy
    step_limit: 86
    start: {position: [40.067, 22.454], heading: -2.921}
    target: {center: [8.142, 18.662], radius: 2.0}
    obstacles:
      - {center: [21.769, 28.699], radius: 1.5}
      - {center: [22.762, 28.817], radius: 1.5}
      - {center: [24.01, 9.831], radius: 1.5}
      - {center: [25.003, 9.949], radius: 1.5}
      - {center: [20.776, 28.581], radius: 1.5}
      - {center: [20.948, 27.129], radius: 1.5}
      - {center: [21.12, 25.678], radius: 1.5}
      - {center: [21.293, 24.227], radius: 1.5}
      - {center: [21.465, 22.775], radius: 1.5}
      - {center: [21.638, 21.324], radius: 1.5}
      - {center: [21.81, 19.873], radius: 1.5}
      - {center: [21.982, 18.421], radius: 1.5}
      - {center: [22.155, 16.97], radius: 1.5}
      - {center: [22.327, 15.519], radius: 1.5}
      - {center: [22.499, 14.067], radius: 1.5}
      - {center: [22.672, 12.616], radius: 1.5}
      - {center: [22.844, 11.165], radius: 1.5}
      - {center: [23.017, 9.713], radius: 1.5}
    oracle: {waypoints: [[40.067, 22.454], [24.25, 33.625], [20.875, 33.625], [18.0, 32.75], [8.125, 21.125], [8.142, 18.662]], planned_length: 43.4604, driven_length: 42.8165, optimal_time: 14.2722, step_limit: 86, oracle_steps: 49, min_clearance: 3.266, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.2862, average_visibility: 6.8283, dispersion: 1.0629, characteristic_dimension: 10.3129, tortuosity: 1.3518, score: 0.2856}
  - name: cup-easy-005
    dim: 2
    family: cup
    tier: easy
    step_limit: 87
    start: {position: [20.596, 10.07], heading: 1.799}
    target: {center: [24.397, 41.627], radius: 2.0}
    obstacles:
      - {center: [31.936, 27.985], radius: 1.5}
      - {center: [31.816, 26.992], radius: 1.5}
      - {center: [13.072, 30.257], radius: 1.5}
      - {center: [12.952, 29.264], radius: 1.5}
      - {center: [32.055, 28.978], radius: 1.5}
      - {center: [30.604, 29.152], radius: 1.5}
      - {center: [29.153, 29.327], radius: 1.5}
      - {center: [27.702, 29.502], radius: 1.5}
      - {center: [26.251, 29.677], radius: 1.5}
      - {center: [24.8, 29.852], radius: 1.5}
      - {center: [23.349, 30.026], radius: 1.5}
      - {center: [21.898, 30.201], radius: 1.5}
      - {center: [20.447, 30.376], radius: 1.5}
      - {center: [18.996, 30.551], radius: 1.5}
      - {center: [17.545, 30.726], radius: 1.5}
      - {center: [16.094, 30.9], radius: 1.5}
      - {center: [14.643, 31.075], radius: 1.5}
      - {center: [13.192, 31.25], radius: 1.5}
    oracle: {waypoints: [[20.596, 10.07], [36.0, 24.25], [36.875, 27.125], [36.875, 30.375], [35.75, 32.375], [24.397, 41.627]], planned_length: 44.1323, driven_length: 43.2454, optimal_time: 14.4151, step_limit: 87, oracle_steps: 48, min_clearance: 3.5059, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.3021, average_visibility: 6.8158, dispersion: 1.1011, characteristic_dimension: 10.3188, tortuosity: 1.3885, score: 0.2901}
  - name: cup-easy-006
    dim: 2
    family: cup
    tier: easy
    step_limit: 86
    start: {position: [9.646, 29.998], heading: -0.176}
    target: {center: [40.329, 21.172], radius: 2.0}
    obstacles:
      - {center: [25.634, 16.582], radius: 1.5}
      - {center: [24.673, 16.858], radius: 1.5}
      - {center: [30.887, 34.841], radius: 1.5}
      - {center: [29.925, 35.118], radius: 1.5}
      - {center: [26.595, 16.305], radius: 1.5}
      - {center: [26.999, 17.71], radius: 1.5}
      - {center: [27.403, 19.115], radius: 1.5}
      - {center: [27.807, 20.519], radius: 1.5}
      - {center: [28.211, 21.924], radius: 1.5}
      - {center: [28.615, 23.328], radius: 1.5}
      - {center: [29.019, 24.733], radius: 1.5}
      - {center: [29.423, 26.137], radius: 1.5}
      - {center: [29.827, 27.542], radius: 1.5}
      - {center: [30.231, 28.947], radius: 1.5}
      - {center: [30.635, 30.351], radius: 1.5}
      - {center: [31.039, 31.756], radius: 1.5}
      - {center: [31.444, 33.16], radius: 1.5}
      - {center: [31.848, 34.565], radius: 1.5}
    oracle: {waypoints: [[9.646, 29.998], [21.125, 13.25], [23.0, 12.125], [26.875, 11.25], [29.375, 12.125], [40.329, 21.172]], planned_length: 43.3191, driven_length: 42.8964, optimal_time: 14.2988, step_limit: 86, oracle_steps: 47, min_clearance: 3.5864, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.3637, average_visibility: 6.821, dispersion: 1.1314, characteristic_dimension: 10.3709, tortuosity: 1.3568, score: 0.2842}
  - name: cup-easy-007
    dim: 2
    family: cup
    tier: easy
    step_limit: 90
    start: {position: [29.781, 7.986], heading: 1.968}
    target: {center: [23.984, 40.117], radius: 2.0}
    obstacles:
      - {center: [35.779, 28.557], radius: 1.5}
      - {center: [35.956, 27.573], radius: 1.5}
      - {center: [17.081, 25.184], radius: 1.5}
      - {center: [17.258, 24.2], radius: 1.5}
      - {center: [35.601, 29.542], radius: 1.5}
      - {center: [34.163, 29.282], radius: 1.5}
      - {center: [32.725, 29.023], radius: 1.5}
      - {center: [31.286, 28.763], radius: 1.5}
      - {center: [29.848, 28.504], radius: 1.5}
      - {center: [28.41, 28.244], radius: 1.5}
      - {center: [26.971, 27.985], radius: 1.5}
      - {center: [25.533, 27.725], radius: 1.5}
      - {center: [24.095, 27.466], radius: 1.5}
      - {center: [22.656, 27.206], radius: 1.5}
      - {center: [21.218, 26.947], radius: 1.5}
      - {center: [19.78, 26.687], radius: 1.5}
      - {center: [18.341, 26.427], radius: 1.5}
      - {center: [16.903, 26.168], radius: 1.5}
    oracle: {waypoints: [[29.781, 7.986], [13.625, 20.75], [12.625, 22.25], [11.875, 25.875], [12.125, 27.75], [13.125, 29.5], [23.984, 40.117]], planned_length: 45.1882, driven_length: 44.7627, optimal_time: 14.9209, step_limit: 90, oracle_steps: 48, min_clearance: 3.5712, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.4331, average_visibility: 6.8279, dispersion: 1.044, characteristic_dimension: 10.4634, tortuosity: 1.384, score: 0.2805}
  - name: cup-easy-008
    dim: 2
    family: cup
    tier: easy
    step_limit: 88
    start: {position: [19.176, 8.056], heading: 1.185}
    target: {center: [24.356, 40.418], radius: 2.0}
    obstacles:
      - {center: [30.736, 26.333], radius: 1.5}
      - {center: [30.578, 25.346], radius: 1.5}
      - {center: [11.974, 29.336], radius: 1.5}
      - {center: [11.816, 28.348], radius: 1.5}
      - {center: [30.894, 27.32], radius: 1.5}
      - {center: [29.451, 27.551], radius: 1.5}
      - {center: [28.007, 27.782], radius: 1.5}
      - {center: [26.564, 28.013], radius: 1.5}
      - {center: [25.121, 28.244], radius: 1.5}
      - {center: [23.678, 28.475], radius: 1.5}
      - {center: [22.235, 28.706], radius: 1.5}
      - {center: [20.791, 28.937], radius: 1.5}
      - {center: [19.348, 29.168], radius: 1.5}
      - {center: [17.905, 29.399], radius: 1.5}
      - {center: [16.462, 29.63], radius: 1.5}
      - {center: [15.019, 29.861], radius: 1.5}
      - {center: [13.576, 30.092], radius: 1.5}
      - {center: [12.132, 30.323], radius: 1.5}
    oracle: {waypoints: [[19.176, 8.056], [34.875, 22.75], [35.75, 25.875], [35.875, 27.875], [35.125, 30.0], [24.356, 40.418]], planned_length: 43.9889, driven_length: 43.5237, optimal_time: 14.5079, step_limit: 88, oracle_steps: 47, min_clearance: 3.4333, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.3328, average_visibility: 6.8176, dispersion: 1.0734, characteristic_dimension: 10.3335, tortuosity: 1.3422, score: 0.2831}
  - name: cup-easy-009
    dim: 2
    family: cup
    tier: easy
    step_limit: 85
    start: {position: [7.171, 24.027], heading: -0.249}
    target: {center: [36.828, 28.756], radius: 2.0}
    obstacles:
      - {center: [26.436, 17.511], radius: 1.5}
      - {center: [25.449, 17.354], radius: 1.5}
      - {center: [23.444, 36.274], radius: 1.5}
      - {center: [22.457, 36.117], radius: 1.5}
      - {center: [27.424, 17.669], radius: 1.5}
      - {center: [27.194, 19.112], radius: 1.5}
      - {center: [26.963, 20.555], radius: 1.5}
      - {center: [26.733, 21.999], radius: 1.5}
      - {center: [26.503, 23.442], radius: 1.5}
      - {center: [26.273, 24.885], radius: 1.5}
      - {center: [26.043, 26.328], radius: 1.5}
      - {center: [25.813, 27.772], radius: 1.5}
      - {center: [25.582, 29.215], radius: 1.5}
      - {center: [25.352, 30.658], radius: 1.5}
      - {center: [25.122, 32.102], radius: 1.5}
      - {center: [24.892, 33.545], radius: 1.5}
      - {center: [24.662, 34.988], radius: 1.5}
      - {center: [24.432, 36.432], radius: 1.5}
    oracle: {waypoints: [[7.171, 24.027], [19.25, 40.0], [21.375, 41.0], [25.25, 41.375], [27.75, 40.25], [36.828, 28.756]], planned_length: 43.6556, driven_length: 42.4999, optimal_time: 14.1666, step_limit: 85, oracle_steps: 48, min_clearance: 3.4823, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.3413, average_visibility: 6.8076, dispersion: 1.1818, characteristic_dimension: 10.3449, tortuosity: 1.4537, score: 0.297}
  - name: cup-easy-010
    dim: 2
    family: cup
    tier: easy
    step_limit: 89
    start: {position: [26.681, 42.631], heading: -1.327}
    target: {center: [19.481, 9.639], radius: 2.0}
    obstacles:
      - {center: [13.7, 24.194], radius: 1.5}
      - {center: [13.913, 25.171], radius: 1.5}
      - {center: [32.263, 20.142], radius: 1.5}
      - {center: [32.476, 21.119], radius: 1.5}
      - {center: [13.487, 23.217], radius: 1.5}
      - {center: [14.915, 22.905], radius: 1.5}
      - {center: [16.343, 22.593], radius: 1.5}
      - {center: [17.771, 22.282], radius: 1.5}
      - {center: [19.199, 21.97], radius: 1.5}
      - {center: [20.626, 21.658], radius: 1.5}
      - {center: [22.054, 21.347], radius: 1.5}
      - {center: [23.482, 21.035], radius: 1.5}
      - {center: [24.91, 20.723], radius: 1.5}
      - {center: [26.338, 20.412], radius: 1.5}
      - {center: [27.766, 20.1], radius: 1.5}
      - {center: [29.194, 19.789], radius: 1.5}
      - {center: [30.622, 19.477], radius: 1.5}
      - {center: [32.05, 19.165], radius: 1.5}
    oracle: {waypoints: [[26.681, 42.631], [9.625, 27.75], [8.5, 23.875], [8.875, 21.25], [9.875, 19.75], [19.481, 9.639]], planned_length: 45.0712, driven_length: 44.4358, optimal_time: 14.8119, step_limit: 89, oracle_steps: 49, min_clearance: 3.4312, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.2628, average_visibility: 6.8239, dispersion: 1.044, characteristic_dimension: 10.2728, tortuosity: 1.3347, score: 0.2849}
  - name: cup-easy-011
    dim: 2
    family: cup
    tier: easy
    step_limit: 84
    start: {position: [29.466, 12.176], heading: 2.124}
    target: {center: [21.546, 41.896], radius: 2.0}
    obstacles:
      - {center: [32.909, 30.957], radius: 1.5}
      - {center: [33.167, 29.99], radius: 1.5}
      - {center: [14.55, 26.064], radius: 1.5}
      - {center: [14.807, 25.098], radius: 1.5}
      - {center: [32.652, 31.923], radius: 1.5}
      - {center: [31.239, 31.546], radius: 1.5}
      - {center: [29.827, 31.17], radius: 1.5}
      - {center: [28.415, 30.794], radius: 1.5}
      - {center: [27.003, 30.417], radius: 1.5}
      - {center: [25.59, 30.041], radius: 1.5}
      - {center: [24.178, 29.665], radius: 1.5}
      - {center: [22.766, 29.288], radius: 1.5}
      - {center: [21.354, 28.912], radius: 1.5}
      - {center: [19.941, 28.536], radius: 1.5}
      - {center: [18.529, 28.159], radius: 1.5}
      - {center: [17.117, 27.783], radius: 1.5}
      - {center: [15.705, 27.407], radius: 1.5}
      - {center: [14.292, 27.03], radius: 1.5}
    oracle: {waypoints: [[29.466, 12.176], [38.0, 28.625], [38.125, 30.75], [37.125, 34.25], [28.375, 41.875], [21.546, 41.896]], planned_length: 42.7349, driven_length: 41.7852, optimal_time: 13.9284, step_limit: 84, oracle_steps: 48, min_clearance: 3.395, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.194, average_visibility: 6.8375, dispersion: 0.9884, characteristic_dimension: 10.202, tortuosity: 1.3894, score: 0.2929}
  - name: cup-easy-012
    dim: 2
    family: cup
    tier: easy
    step_limit: 85
    start: {position: [39.888, 27.435], heading: -2.95}
    target: {center: [10.57, 15.996], radius: 2.0}
    obstacles:
      - {center: [19.8, 28.568], radius: 1.5}
      - {center: [20.731, 28.931], radius: 1.5}
      - {center: [26.706, 10.867], radius: 1.5}
      - {center: [27.638, 11.231], radius: 1.5}
      - {center: [18.868, 28.204], radius: 1.5}
      - {center: [19.399, 26.843], radius: 1.5}
      - {center: [19.931, 25.481], radius: 1.5}
      - {center: [20.462, 24.119], radius: 1.5}
      - {center: [20.993, 22.758], radius: 1.5}
      - {center: [21.525, 21.396], radius: 1.5}
      - {center: [22.056, 20.035], radius: 1.5}
      - {center: [22.587, 18.673], radius: 1.5}
      - {center: [23.118, 17.312], radius: 1.5}
      - {center: [23.65, 15.95], radius: 1.5}
      - {center: [24.181, 14.588], radius: 1.5}
      - {center: [24.712, 13.227], radius: 1.5}
      - {center: [25.243, 11.865], radius: 1.5}
      - {center: [25.775, 10.504], radius: 1.5}
    oracle: {waypoints: [[39.888, 27.435], [20.875, 34.0], [18.0, 33.25], [16.25, 32.5], [10.625, 25.625], [10.57, 15.996]], planned_length: 43.5017, driven_length: 42.1156, optimal_time: 14.0385, step_limit: 85, oracle_steps: 46, min_clearance: 3.3543, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.247, average_visibility: 6.847, dispersion: 0.9773, characteristic_dimension: 10.2629, tortuosity: 1.3823, score: 0.2885}
  - name: cup-easy-013
    dim: 2
    family: cup
    tier: easy
    step_limit: 93
    start: {position: [31.958, 41.795], heading: -1.768}
    target: {center: [26.9, 8.46], radius: 2.0}
    obstacles:
      - {center: [18.855, 23.563], radius: 1.5}
      - {center: [19.005, 24.552], radius: 1.5}
      - {center: [37.64, 20.713], radius: 1.5}
      - {center: [37.79, 21.702], radius: 1.5}
      - {center: [18.705, 22.574], radius: 1.5}
      - {center: [20.15, 22.355], radius: 1.5}
      - {center: [21.595, 22.136], radius: 1.5}
      - {center: [23.04, 21.917], radius: 1.5}
      - {center: [24.485, 21.698], radius: 1.5}
      - {center: [25.93, 21.478], radius: 1.5}
      - {center: [27.375, 21.259], radius: 1.5}
      - {center: [28.82, 21.04], radius: 1.5}
      - {center: [30.265, 20.821], radius: 1.5}
      - {center: [31.71, 20.601], radius: 1.5}
      - {center: [33.155, 20.382], radius: 1.5}
      - {center: [34.6, 20.163], radius: 1.5}
      - {center: [36.045, 19.944], radius: 1.5}
      - {center: [37.49, 19.724], radius: 1.5}
    oracle: {waypoints: [[31.958, 41.795], [15.125, 27.75], [14.25, 26.125], [13.625, 22.375], [14.375, 20.0], [26.9, 8.46]], planned_length: 47.0916, driven_length: 46.1227, optimal_time: 15.3742, step_limit: 93, oracle_steps: 50, min_clearance: 3.6233, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.3282, average_visibility: 6.8274, dispersion: 1.0316, characteristic_dimension: 10.3301, tortuosity: 1.3967, score: 0.2878}
  - name: cup-easy-014
    dim: 2
    family: cup
    tier: easy
    step_limit: 87
    start: {position: [37.444, 13.898], heading: 2.444}
    target: {center: [12.467, 35.581], radius: 2.0}
    obstacles:
      - {center: [28.632, 33.156], radius: 1.5}
      - {center: [29.387, 32.501], radius: 1.5}
      - {center: [16.176, 18.808], radius: 1.5}
      - {center: [16.931, 18.153], radius: 1.5}
      - {center: [27.876, 33.812], radius: 1.5}
      - {center: [26.918, 32.708], radius: 1.5}
      - {center: [25.96, 31.604], radius: 1.5}
      - {center: [25.002, 30.501], radius: 1.5}
      - {center: [24.044, 29.397], radius: 1.5}
      - {center: [23.086, 28.293], radius: 1.5}
      - {center: [22.128, 27.19], radius: 1.5}
      - {center: [21.17, 26.086], radius: 1.5}
      - {center: [20.212, 24.982], radius: 1.5}
      - {center: [19.253, 23.879], radius: 1.5}
      - {center: [18.295, 22.775], radius: 1.5}
      - {center: [17.337, 21.671], radius: 1.5}
      - {center: [16.379, 20.568], radius: 1.5}
      - {center: [15.421, 19.464], radius: 1.5}
    oracle: {waypoints: [[37.444, 13.898], [33.875, 34.75], [32.25, 36.625], [30.0, 38.375], [27.625, 38.875], [12.467, 35.581]], planned_length: 44.4257, driven_length: 43.4544, optimal_time: 14.4848, step_limit: 87, oracle_steps: 47, min_clearance: 3.4471, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.3031, average_visibility: 6.8266, dispersion: 1.095, characteristic_dimension: 10.3537, tortuosity: 1.3432, score: 0.2842}
  - name: cup-easy-015
    dim: 2
    family: cup
    tier: easy
    step_limit: 84
    start: {position: [36.394, 36.343], heading: -2.73}
    target: {center: [16.277, 12.888], radius: 2.0}
    obstacles:
      - {center: [18.668, 28.823], radius: 1.5}
      - {center: [19.319, 29.582], radius: 1.5}
      - {center: [33.09, 16.453], radius: 1.5}
      - {center: [33.741, 17.212], radius: 1.5}
      - {center: [18.017, 28.064], radius: 1.5}
      - {center: [19.126, 27.112], radius: 1.5}
      - {center: [20.236, 26.161], radius: 1.5}
      - {center: [21.345, 25.209], radius: 1.5}
      - {center: [22.454, 24.258], radius: 1.5}
      - {center: [23.564, 23.306], radius: 1.5}
      - {center: [24.673, 22.355], radius: 1.5}
      - {center: [25.783, 21.403], radius: 1.5}
      - {center: [26.892, 20.451], radius: 1.5}
      - {center: [28.001, 19.5], radius: 1.5}
      - {center: [29.111, 18.548], radius: 1.5}
      - {center: [30.22, 17.597], radius: 1.5}
      - {center: [31.329, 16.645], radius: 1.5}
      - {center: [32.439, 15.694], radius: 1.5}
    oracle: {waypoints: [[36.394, 36.343], [17.5, 34.25], [15.625, 33.0], [13.375, 30.0], [13.125, 27.0], [16.277, 12.888]], planned_length: 42.4832, driven_length: 41.9236, optimal_time: 13.9745, step_limit: 84, oracle_steps: 45, min_clearance: 3.2189, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.2872, average_visibility: 6.8159, dispersion: 1.1462, characteristic_dimension: 10.3009, tortuosity: 1.3748, score: 0.2907}
  - name: cup-easy-016
    dim: 2
    family: cup
    tier: easy
    step_limit: 90
    start: {position: [26.549, 7.796], heading: 1.94}
    target: {center: [31.008, 39.979], radius: 2.0}
    obstacles:
      - {center: [38.895, 26.342], radius: 1.5}
      - {center: [38.758, 25.352], radius: 1.5}
      - {center: [20.075, 28.95], radius: 1.5}
      - {center: [19.937, 27.96], radius: 1.5}
      - {center: [39.032, 27.333], radius: 1.5}
      - {center: [37.584, 27.534], radius: 1.5}
      - {center: [36.137, 27.734], radius: 1.5}
      - {center: [34.689, 27.935], radius: 1.5}
      - {center: [33.241, 28.135], radius: 1.5}
      - {center: [31.794, 28.336], radius: 1.5}
      - {center: [30.346, 28.537], radius: 1.5}
      - {center: [28.898, 28.737], radius: 1.5}
      - {center: [27.45, 28.938], radius: 1.5}
      - {center: [26.003, 29.138], radius: 1.5}
      - {center: [24.555, 29.339], radius: 1.5}
      - {center: [23.107, 29.54], radius: 1.5}
      - {center: [21.66, 29.74], radius: 1.5}
      - {center: [20.212, 29.941], radius: 1.5}
    oracle: {waypoints: [[26.549, 7.796], [42.875, 22.5], [43.75, 24.875], [43.875, 28.625], [42.5, 31.0], [31.008, 39.979]], planned_length: 45.5828, driven_length: 44.6225, optimal_time: 14.8742, step_limit: 90, oracle_steps: 50, min_clearance: 3.5402, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.2983, average_visibility: 6.8105, dispersion: 1.4239, characteristic_dimension: 9.4692, tortuosity: 1.403, score: 0.3154}
  - name: cup-easy-017
    dim: 2
    family: cup
    tier: easy
    step_limit: 86
    start: {position: [28.421, 38.361], heading: -2.313}
    target: {center: [16.539, 10.301], radius: 2.0}
    obstacles:
      - {center: [12.44, 25.575], radius: 1.5}
      - {center: [12.829, 26.496], radius: 1.5}
      - {center: [29.936, 18.166], radius: 1.5}
      - {center: [30.326, 19.087], radius: 1.5}
      - {center: [12.05, 24.654], radius: 1.5}
      - {center: [13.396, 24.084], radius: 1.5}
      - {center: [14.741, 23.514], radius: 1.5}
      - {center: [16.087, 22.944], radius: 1.5}
      - {center: [17.433, 22.374], radius: 1.5}
      - {center: [18.779, 21.804], radius: 1.5}
      - {center: [20.125, 21.235], radius: 1.5}
      - {center: [21.471, 20.665], radius: 1.5}
      - {center: [22.817, 20.095], radius: 1.5}
      - {center: [24.162, 19.525], radius: 1.5}
      - {center: [25.508, 18.955], radius: 1.5}
      - {center: [26.854, 18.385], radius: 1.5}
      - {center: [28.2, 17.815], radius: 1.5}
      - {center: [29.546, 17.246], radius: 1.5}
    oracle: {waypoints: [[28.421, 38.361], [35.25, 20.0], [35.125, 17.625], [33.75, 14.5], [28.125, 10.375], [16.539, 10.301]], planned_length: 43.9439, driven_length: 42.8833, optimal_time: 14.2944, step_limit: 86, oracle_steps: 48, min_clearance: 3.5299, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.201, average_visibility: 6.8401, dispersion: 1.0847, characteristic_dimension: 10.2393, tortuosity: 1.4421, score: 0.2995}
  - name: cup-easy-018
    dim: 2
    family: cup
    tier: easy
    step_limit: 85
    start: {position: [41.73, 33.395], heading: -2.642}
    target: {center: [11.038, 26.684], radius: 2.0}
    obstacles:
      - {center: [21.901, 39.811], radius: 1.5}
      - {center: [22.878, 40.024], radius: 1.5}
      - {center: [25.96, 21.249], radius: 1.5}
      - {center: [26.937, 21.463], radius: 1.5}
      - {center: [20.924, 39.597], radius: 1.5}
      - {center: [21.237, 38.169], radius: 1.5}
      - {center: [21.549, 36.742], radius: 1.5}
      - {center: [21.861, 35.314], radius: 1.5}
      - {center: [22.173, 33.886], radius: 1.5}
      - {center: [22.485, 32.458], radius: 1.5}
      - {center: [22.798, 31.03], radius: 1.5}
      - {center: [23.11, 29.603], radius: 1.5}
      - {center: [23.422, 28.175], radius: 1.5}
      - {center: [23.734, 26.747], radius: 1.5}
      - {center: [24.046, 25.319], radius: 1.5}
      - {center: [24.359, 23.891], radius: 1.5}
      - {center: [24.671, 22.464], radius: 1.5}
      - {center: [24.983, 21.036], radius: 1.5}
    oracle: {waypoints: [[41.73, 33.395], [30.0, 17.5], [28.25, 16.625], [24.0, 16.125], [22.0, 17.0], [11.038, 26.684]], planned_length: 42.8004, driven_length: 42.2175, optimal_time: 14.0725, step_limit: 85, oracle_steps: 46, min_clearance: 3.2885, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.2628, average_visibility: 6.8158, dispersion: 1.1329, characteristic_dimension: 10.2862, tortuosity: 1.3623, score: 0.2902}
  - name: cup-easy-019
    dim: 2
    family: cup
    tier: easy
    step_limit: 84
    start: {position: [38.954, 19.435], heading: 2.962}
    target: {center: [10.206, 31.782], radius: 2.0}
    obstacles:
      - {center: [26.677, 33.992], radius: 1.5}
      - {center: [27.595, 33.597], radius: 1.5}
      - {center: [19.178, 16.534], radius: 1.5}
      - {center: [20.097, 16.139], radius: 1.5}
      - {center: [25.758, 34.387], radius: 1.5}
      - {center: [25.181, 33.044], radius: 1.5}
      - {center: [24.604, 31.701], radius: 1.5}
      - {center: [24.027, 30.358], radius: 1.5}
      - {center: [23.451, 29.015], radius: 1.5}
      - {center: [22.874, 27.672], radius: 1.5}
      - {center: [22.297, 26.329], radius: 1.5}
      - {center: [21.72, 24.986], radius: 1.5}
      - {center: [21.143, 23.643], radius: 1.5}
      - {center: [20.567, 22.3], radius: 1.5}
      - {center: [19.99, 20.957], radius: 1.5}
      - {center: [19.413, 19.614], radius: 1.5}
      - {center: [18.836, 18.272], radius: 1.5}
      - {center: [18.26, 16.929], radius: 1.5}
    oracle: {waypoints: [[38.954, 19.435], [31.5, 36.75], [29.75, 38.125], [26.125, 39.375], [23.5, 38.875], [10.206, 31.782]], planned_length: 42.6514, driven_length: 41.506, optimal_time: 13.8353, step_limit: 84, oracle_steps: 46, min_clearance: 3.3004, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.3313, average_visibility: 6.8206, dispersion: 1.1047, characteristic_dimension: 10.3338, tortuosity: 1.3632, score: 0.2861}
  - name: cup-easy-020
    dim: 2
    family: cup
    tier: easy
    step_limit: 84
    start: {position: [35.557, 12.828], heading: 1.778}
    target: {center: [15.721, 36.971], radius: 2.0}
    obstacles:
      - {center: [30.161, 32.939], radius: 1.5}
      - {center: [30.796, 32.166], radius: 1.5}
      - {center: [15.481, 20.877], radius: 1.5}
      - {center: [16.116, 20.105], radius: 1.5}
      - {center: [29.526, 33.712], radius: 1.5}
      - {center: [28.397, 32.784], radius: 1.5}
      - {center: [27.268, 31.856], radius: 1.5}
      - {center: [26.139, 30.928], radius: 1.5}
      - {center: [25.009, 30.0], radius: 1.5}
      - {center: [23.88, 29.072], radius: 1.5}
      - {center: [22.751, 28.145], radius: 1.5}
      - {center: [21.622, 27.217], radius: 1.5}
      - {center: [20.492, 26.289], radius: 1.5}
      - {center: [19.363, 25.361], radius: 1.5}
      - {center: [18.234, 24.433], radius: 1.5}
      - {center: [17.104, 23.506], radius: 1.5}
      - {center: [15.975, 22.578], radius: 1.5}
      - {center: [14.846, 21.65], radius: 1.5}
    oracle: {waypoints: [[35.557, 12.828], [35.625, 33.5], [34.75, 35.25], [32.5, 37.75], [29.875, 38.75], [15.721, 36.971]], planned_length: 43.0665, driven_length: 41.704, optimal_time: 13.9013, step_limit: 84, oracle_steps: 45, min_clearance: 3.2818, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.3255, average_visibility: 6.8132, dispersion: 1.1494, characteristic_dimension: 10.327, tortuosity: 1.3783, score: 0.2894}
  - name: cup-easy-021
    dim: 2
    family: cup
    tier: easy
    step_limit: 88
    start: {position: [34.402, 39.143], heading: -2.112}
    target: {center: [20.302, 9.759], radius: 2.0}
    obstacles:
      - {center: [17.344, 28.073], radius: 1.5}
      - {center: [17.776, 28.975], radius: 1.5}
      - {center: [34.474, 19.853], radius: 1.5}
      - {center: [34.906, 20.754], radius: 1.5}
      - {center: [16.911, 27.172], radius: 1.5}
      - {center: [18.229, 26.539], radius: 1.5}
      - {center: [19.547, 25.907], radius: 1.5}
      - {center: [20.864, 25.275], radius: 1.5}
      - {center: [22.182, 24.642], radius: 1.5}
      - {center: [23.5, 24.01], radius: 1.5}
      - {center: [24.817, 23.378], radius: 1.5}
      - {center: [26.135, 22.745], radius: 1.5}
      - {center: [27.453, 22.113], radius: 1.5}
      - {center: [28.77, 21.481], radius: 1.5}
      - {center: [30.088, 20.848], radius: 1.5}
      - {center: [31.406, 20.216], radius: 1.5}
      - {center: [32.723, 19.584], radius: 1.5}
      - {center: [34.041, 18.951], radius: 1.5}
    oracle: {waypoints: [[34.402, 39.143], [40.0, 20.625], [38.75, 17.25], [38.25, 16.25], [30.625, 9.875], [20.302, 9.759]], planned_length: 44.3253, driven_length: 43.5335, optimal_time: 14.5112, step_limit: 88, oracle_steps: 49, min_clearance: 3.3129, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.2728, average_visibility: 6.8517, dispersion: 0.9497, characteristic_dimension: 10.2894, tortuosity: 1.36, score: 0.2839}
  - name: cup-easy-022
    dim: 2
    family: cup
    tier: easy
    step_limit: 87
    start: {position: [8.992, 32.612], heading: -0.115}
    target: {center: [40.567, 22.212], radius: 2.0}
    obstacles:
      - {center: [25.836, 18.26], radius: 1.5}
      - {center: [24.886, 18.573], radius: 1.5}
      - {center: [31.78, 36.307], radius: 1.5}
      - {center: [30.83, 36.619], radius: 1.5}
      - {center: [26.786, 17.947], radius: 1.5}
      - {center: [27.243, 19.336], radius: 1.5}
      - {center: [27.7, 20.724], radius: 1.5}
      - {center: [28.157, 22.112], radius: 1.5}
      - {center: [28.615, 23.5], radius: 1.5}
      - {center: [29.072, 24.888], radius: 1.5}
      - {center: [29.529, 26.276], radius: 1.5}
      - {center: [29.986, 27.665], radius: 1.5}
      - {center: [30.443, 29.053], radius: 1.5}
      - {center: [30.901, 30.441], radius: 1.5}
      - {center: [31.358, 31.829], radius: 1.5}
      - {center: [31.815, 33.217], radius: 1.5}
      - {center: [32.272, 34.606], radius: 1.5}
      - {center: [32.729, 35.994], radius: 1.5}
    oracle: {waypoints: [[8.992, 32.612], [21.125, 15.25], [23.125, 13.875], [26.625, 12.875], [28.875, 13.375], [40.567, 22.212]], planned_length: 44.2092, driven_length: 43.2262, optimal_time: 14.4087, step_limit: 87, oracle_steps: 47, min_clearance: 3.6686, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.3697, average_visibility: 6.8243, dispersion: 1.1011, characteristic_dimension: 10.4269, tortuosity: 1.3299, score: 0.2791}
  - name: cup-easy-023
    dim: 2
    family: cup
    tier: easy
    step_limit: 84
    start: {position: [12.497, 15.9], heading: 0.46}
    target: {center: [38.124, 36.225], radius: 2.0}
    obstacles:
      - {center: [32.591, 21.475], radius: 1.5}
      - {center: [31.807, 20.854], radius: 1.5}
      - {center: [20.784, 36.362], radius: 1.5}
      - {center: [20.0, 35.74], radius: 1.5}
      - {center: [33.374, 22.097], radius: 1.5}
      - {center: [32.466, 23.242], radius: 1.5}
      - {center: [31.558, 24.387], radius: 1.5}
      - {center: [30.649, 25.532], radius: 1.5}
      - {center: [29.741, 26.677], radius: 1.5}
      - {center: [28.833, 27.822], radius: 1.5}
      - {center: [27.925, 28.967], radius: 1.5}
      - {center: [27.017, 30.113], radius: 1.5}
      - {center: [26.108, 31.258], radius: 1.5}
      - {center: [25.2, 32.403], radius: 1.5}
      - {center: [24.292, 33.548], radius: 1.5}
      - {center: [23.384, 34.693], radius: 1.5}
      - {center: [22.476, 35.838], radius: 1.5}
      - {center: [21.567, 36.983], radius: 1.5}
    oracle: {waypoints: [[12.497, 15.9], [33.5, 16.125], [36.25, 18.0], [38.375, 21.375], [38.124, 36.225]], planned_length: 43.173, driven_length: 41.8214, optimal_time: 13.9405, step_limit: 84, oracle_steps: 45, min_clearance: 3.3032, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.1171, average_visibility: 6.8162, dispersion: 1.0805, characteristic_dimension: 10.1651, tortuosity: 1.3199, score: 0.2917}
  - name: cup-easy-024
    dim: 2
    family: cup
    tier: easy
    step_limit: 88
    start: {position: [19.324, 7.741], heading: 1.603}
    target: {center: [26.912, 39.694], radius: 2.0}
    obstacles:
      - {center: [33.983, 24.71], radius: 1.5}
      - {center: [33.752, 23.737], radius: 1.5}
      - {center: [15.497, 29.1], radius: 1.5}
      - {center: [15.266, 28.127], radius: 1.5}
      - {center: [34.214, 25.683], radius: 1.5}
      - {center: [32.792, 26.02], radius: 1.5}
      - {center: [31.37, 26.358], radius: 1.5}
      - {center: [29.948, 26.696], radius: 1.5}
      - {center: [28.526, 27.033], radius: 1.5}
      - {center: [27.104, 27.371], radius: 1.5}
      - {center: [25.682, 27.709], radius: 1.5}
      - {center: [24.26, 28.046], radius: 1.5}
      - {center: [22.838, 28.384], radius: 1.5}
      - {center: [21.416, 28.722], radius: 1.5}
      - {center: [19.994, 29.059], radius: 1.5}
      - {center: [18.572, 29.397], radius: 1.5}
      - {center: [17.15, 29.735], radius: 1.5}
      - {center: [15.728, 30.072], radius: 1.5}
    oracle: {waypoints: [[19.324, 7.741], [10.25, 27.625], [10.875, 31.375], [12.25, 33.75], [25.875, 39.625], [26.912, 39.694]], planned_length: 44.2796, driven_length: 43.5888, optimal_time: 14.5296, step_limit: 88, oracle_steps: 47, min_clearance: 3.3644, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.2547, average_visibility: 6.8155, dispersion: 1.0615, characteristic_dimension: 10.2574, tortuosity: 1.3483, score: 0.2877}
  - name: cup-easy-025
    dim: 2
    family: cup
    tier: easy
    step_limit: 87
    start: {position: [10.876, 26.992], heading: 0.004}
    target: {center: [41.009, 22.782], radius: 2.0}
    obstacles:
      - {center: [27.868, 14.818], radius: 1.5}
      - {center: [26.878, 14.957], radius: 1.5}
      - {center: [30.497, 33.635], radius: 1.5}
      - {center: [29.507, 33.774], radius: 1.5}
      - {center: [28.859, 14.68], radius: 1.5}
      - {center: [29.061, 16.127], radius: 1.5}
      - {center: [29.263, 17.575], radius: 1.5}
      - {center: [29.465, 19.022], radius: 1.5}
      - {center: [29.667, 20.47], radius: 1.5}
      - {center: [29.87, 21.917], radius: 1.5}
      - {center: [30.072, 23.365], radius: 1.5}
      - {center: [30.274, 24.812], radius: 1.5}
      - {center: [30.476, 26.26], radius: 1.5}
      - {center: [30.679, 27.707], radius: 1.5}
      - {center: [30.881, 29.155], radius: 1.5}
      - {center: [31.083, 30.602], radius: 1.5}
      - {center: [31.285, 32.05], radius: 1.5}
      - {center: [31.488, 33.497], radius: 1.5}
    oracle: {waypoints: [[10.876, 26.992], [23.75, 11.0], [26.125, 10.0], [29.75, 9.75], [31.25, 10.25], [33.375, 12.5], [41.009, 22.782]], planned_length: 44.2228, driven_length: 43.3085, optimal_time: 14.4362, step_limit: 87, oracle_steps: 48, min_clearance: 3.5478, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.2807, average_visibility: 6.8072, dispersion: 1.1461, characteristic_dimension: 10.2833, tortuosity: 1.4535, score: 0.2994}
  - name: cup-easy-026
    dim: 2
    family: cup
    tier: easy
    step_limit: 82
    start: {position: [13.617, 13.496], heading: 0.817}
    target: {center: [33.639, 36.004], radius: 2.0}
    obstacles:
      - {center: [32.282, 18.669], radius: 1.5}
      - {center: [31.617, 17.922], radius: 1.5}
      - {center: [18.086, 31.297], radius: 1.5}
      - {center: [17.421, 30.55], radius: 1.5}
      - {center: [32.947, 19.417], radius: 1.5}
      - {center: [31.855, 20.388], radius: 1.5}
      - {center: [30.763, 21.359], radius: 1.5}
      - {center: [29.67, 22.331], radius: 1.5}
      - {center: [28.578, 23.302], radius: 1.5}
      - {center: [27.486, 24.274], radius: 1.5}
      - {center: [26.394, 25.245], radius: 1.5}
      - {center: [25.302, 26.216], radius: 1.5}
      - {center: [24.21, 27.188], radius: 1.5}
      - {center: [23.118, 28.159], radius: 1.5}
      - {center: [22.026, 29.13], radius: 1.5}
      - {center: [20.934, 30.102], radius: 1.5}
      - {center: [19.842, 31.073], radius: 1.5}
      - {center: [18.75, 32.045], radius: 1.5}
    oracle: {waypoints: [[13.617, 13.496], [12.625, 32.0], [14.0, 34.25], [17.0, 36.75], [33.639, 36.004]], planned_length: 41.7283, driven_length: 40.6969, optimal_time: 13.5656, step_limit: 82, oracle_steps: 46, min_clearance: 3.0954, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.1221, average_visibility: 6.7971, dispersion: 1.1548, characteristic_dimension: 10.128, tortuosity: 1.3852, score: 0.3017}
  - name: cup-easy-027
    dim: 2
    family: cup
    tier: easy
    step_limit: 82
    start: {position: [21.982, 42.928], heading: -1.767}
    target: {center: [17.682, 12.66], radius: 2.0}
    obstacles:
      - {center: [8.752, 27.941], radius: 1.5}
      - {center: [8.893, 28.931], radius: 1.5}
      - {center: [27.563, 25.269], radius: 1.5}
      - {center: [27.704, 26.259], radius: 1.5}
      - {center: [8.612, 26.951], radius: 1.5}
      - {center: [10.059, 26.745], radius: 1.5}
      - {center: [11.506, 26.54], radius: 1.5}
      - {center: [12.953, 26.334], radius: 1.5}
      - {center: [14.4, 26.129], radius: 1.5}
      - {center: [15.847, 25.923], radius: 1.5}
      - {center: [17.294, 25.718], radius: 1.5}
      - {center: [18.741, 25.512], radius: 1.5}
      - {center: [20.188, 25.306], radius: 1.5}
      - {center: [21.635, 25.101], radius: 1.5}
      - {center: [23.082, 24.895], radius: 1.5}
      - {center: [24.529, 24.69], radius: 1.5}
      - {center: [25.976, 24.484], radius: 1.5}
      - {center: [27.423, 24.279], radius: 1.5}
    oracle: {waypoints: [[21.982, 42.928], [32.5, 27.75], [32.625, 25.25], [31.875, 22.0], [27.125, 18.125], [17.682, 12.66]], planned_length: 41.3452, driven_length: 40.5754, optimal_time: 13.5251, step_limit: 82, oracle_steps: 45, min_clearance: 3.1875, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.081, average_visibility: 6.8099, dispersion: 1.1617, characteristic_dimension: 10.0992, tortuosity: 1.3524, score: 0.3}
  - name: cup-easy-028
    dim: 2
    family: cup
    tier: easy
    step_limit: 82
    start: {position: [19.959, 43.154], heading: -1.549}
    target: {center: [21.147, 12.497], radius: 2.0}
    obstacles:
      - {center: [9.809, 26.261], radius: 1.5}
      - {center: [9.77, 27.261], radius: 1.5}
      - {center: [28.795, 26.997], radius: 1.5}
      - {center: [28.756, 27.996], radius: 1.5}
      - {center: [9.848, 25.262], radius: 1.5}
      - {center: [11.308, 25.319], radius: 1.5}
      - {center: [12.769, 25.375], radius: 1.5}
      - {center: [14.229, 25.432], radius: 1.5}
      - {center: [15.689, 25.488], radius: 1.5}
      - {center: [17.15, 25.545], radius: 1.5}
      - {center: [18.61, 25.602], radius: 1.5}
      - {center: [20.071, 25.658], radius: 1.5}
      - {center: [21.531, 25.715], radius: 1.5}
      - {center: [22.992, 25.771], radius: 1.5}
      - {center: [24.452, 25.828], radius: 1.5}
      - {center: [25.913, 25.885], radius: 1.5}
      - {center: [27.373, 25.941], radius: 1.5}
      - {center: [28.833, 25.998], radius: 1.5}
    oracle: {waypoints: [[19.959, 43.154], [33.125, 30.5], [33.75, 28.25], [33.625, 24.5], [32.75, 22.875], [21.147, 12.497]], planned_length: 41.761, driven_length: 40.8504, optimal_time: 13.6168, step_limit: 82, oracle_steps: 45, min_clearance: 3.2179, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.3332, average_visibility: 6.8146, dispersion: 1.1361, characteristic_dimension: 10.3335, tortuosity: 1.3612, score: 0.2868}
  - name: cup-easy-029
    dim: 2
    family: cup
    tier: easy
    step_limit: 86
    start: {position: [39.089, 33.727], heading: -2.949}
    target: {center: [8.065, 28.029], radius: 2.0}
    obstacles:
      - {center: [18.763, 38.482], radius: 1.5}
      - {center: [19.747, 38.663], radius: 1.5}
      - {center: [22.195, 19.795], radius: 1.5}
      - {center: [23.179, 19.975], radius: 1.5}
      - {center: [17.78, 38.301], radius: 1.5}
      - {center: [18.044, 36.864], radius: 1.5}
      - {center: [18.308, 35.426], radius: 1.5}
      - {center: [18.572, 33.989], radius: 1.5}
      - {center: [18.836, 32.551], radius: 1.5}
      - {center: [19.1, 31.114], radius: 1.5}
      - {center: [19.364, 29.677], radius: 1.5}
      - {center: [19.628, 28.239], radius: 1.5}
      - {center: [19.892, 26.802], radius: 1.5}
      - {center: [20.156, 25.364], radius: 1.5}
      - {center: [20.42, 23.927], radius: 1.5}
      - {center: [20.684, 22.489], radius: 1.5}
      - {center: [20.948, 21.052], radius: 1.5}
      - {center: [21.211, 19.614], radius: 1.5}
    oracle: {waypoints: [[39.089, 33.727], [21.125, 43.5], [19.125, 43.625], [15.25, 42.625], [8.125, 33.875], [8.065, 28.029]], planned_length: 43.5865, driven_length: 42.5703, optimal_time: 14.1901, step_limit: 86, oracle_steps: 48, min_clearance: 3.4716, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.1926, average_visibility: 6.8312, dispersion: 1.2386, characteristic_dimension: 9.8395, tortuosity: 1.3818, score: 0.3051}
  - name: cup-easy-030
    dim: 2
    family: cup
    tier: easy
    step_limit: 86
    start: {position: [23.855, 9.761], heading: 2.179}
    target: {center: [18.829, 42.74], radius: 2.0}
    obstacles:
      - {center: [29.21, 29.065], radius: 1.5}
      - {center: [29.36, 28.077], radius: 1.5}
      - {center: [10.427, 26.203], radius: 1.5}
      - {center: [10.577, 25.214], radius: 1.5}
      - {center: [29.059, 30.054], radius: 1.5}
      - {center: [27.614, 29.834], radius: 1.5}
      - {center: [26.169, 29.614], radius: 1.5}
      - {center: [24.725, 29.393], radius: 1.5}
      - {center: [23.28, 29.173], radius: 1.5}
      - {center: [21.835, 28.953], radius: 1.5}
      - {center: [20.39, 28.733], radius: 1.5}
      - {center: [18.945, 28.513], radius: 1.5}
      - {center: [17.5, 28.292], radius: 1.5}
      - {center: [16.055, 28.072], radius: 1.5}
      - {center: [14.611, 27.852], radius: 1.5}
      - {center: [13.166, 27.632], radius: 1.5}
      - {center: [11.721, 27.412], radius: 1.5}
      - {center: [10.276, 27.192], radius: 1.5}
    oracle: {waypoints: [[23.855, 9.761], [34.125, 26.5], [34.125, 30.0], [33.375, 32.625], [23.625, 41.375], [18.829, 42.74]], planned_length: 43.9555, driven_length: 42.9267, optimal_time: 14.3089, step_limit: 86, oracle_steps: 48, min_clearance: 3.4427, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.265, average_visibility: 6.8372, dispersion: 1.0282, characteristic_dimension: 10.2651, tortuosity: 1.3176, score: 0.2823}
  - name: cup-easy-031
    dim: 2
    family: cup
    tier: easy
    step_limit: 88
    start: {position: [22.679, 11.118], heading: 1.025}
    target: {center: [34.642, 40.517], radius: 2.0}
    obstacles:
      - {center: [38.216, 24.799], radius: 1.5}
      - {center: [37.839, 23.873], radius: 1.5}
      - {center: [20.617, 31.96], radius: 1.5}
      - {center: [20.24, 31.034], radius: 1.5}
      - {center: [38.592, 25.725], radius: 1.5}
      - {center: [37.239, 26.276], radius: 1.5}
      - {center: [35.885, 26.827], radius: 1.5}
      - {center: [34.531, 27.378], radius: 1.5}
      - {center: [33.177, 27.929], radius: 1.5}
      - {center: [31.824, 28.479], radius: 1.5}
      - {center: [30.47, 29.03], radius: 1.5}
      - {center: [29.116, 29.581], radius: 1.5}
      - {center: [27.762, 30.132], radius: 1.5}
      - {center: [26.409, 30.683], radius: 1.5}
      - {center: [25.055, 31.234], radius: 1.5}
      - {center: [23.701, 31.784], radius: 1.5}
      - {center: [22.347, 32.335], radius: 1.5}
      - {center: [20.994, 32.886], radius: 1.5}
    oracle: {waypoints: [[22.679, 11.118], [40.875, 19.875], [42.375, 21.75], [43.5, 24.75], [43.375, 27.25], [34.642, 40.517]], planned_length: 44.1851, driven_length: 43.7848, optimal_time: 14.5949, step_limit: 88, oracle_steps: 47, min_clearance: 3.5073, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.3339, average_visibility: 6.8148, dispersion: 1.3258, characteristic_dimension: 9.9094, tortuosity: 1.3921, score: 0.3025}
  - name: cup-easy-032
    dim: 2
    family: cup
    tier: easy
    step_limit: 83
    start: {position: [38.95, 29.224], heading: -2.551}
    target: {center: [11.066, 15.402], radius: 2.0}
    obstacles:
      - {center: [16.607, 30.296], radius: 1.5}
      - {center: [17.503, 30.74], radius: 1.5}
      - {center: [25.046, 13.273], radius: 1.5}
      - {center: [25.942, 13.717], radius: 1.5}
      - {center: [15.711, 29.852], radius: 1.5}
      - {center: [16.36, 28.542], radius: 1.5}
      - {center: [17.009, 27.233], radius: 1.5}
      - {center: [17.658, 25.923], radius: 1.5}
      - {center: [18.308, 24.614], radius: 1.5}
      - {center: [18.957, 23.304], radius: 1.5}
      - {center: [19.606, 21.995], radius: 1.5}
      - {center: [20.255, 20.685], radius: 1.5}
      - {center: [20.904, 19.376], radius: 1.5}
      - {center: [21.553, 18.067], radius: 1.5}
      - {center: [22.202, 16.757], radius: 1.5}
      - {center: [22.851, 15.448], radius: 1.5}
      - {center: [23.501, 14.138], radius: 1.5}
      - {center: [24.15, 12.829], radius: 1.5}
    oracle: {waypoints: [[38.95, 29.224], [29.875, 10.625], [28.0, 9.125], [24.375, 7.75], [21.875, 8.375], [11.066, 15.402]], planned_length: 42.4424, driven_length: 41.2575, optimal_time: 13.7525, step_limit: 83, oracle_steps: 45, min_clearance: 3.4933, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.3294, average_visibility: 6.8077, dispersion: 1.193, characteristic_dimension: 10.3316, tortuosity: 1.3638, score: 0.2888}
  - name: cup-easy-033
    dim: 2
    family: cup
    tier: easy
    step_limit: 86
    start: {position: [15.575, 36.044], heading: -1.307}
    target: {center: [35.57, 12.217], radius: 2.0}
    obstacles:
      - {center: [21.102, 15.519], radius: 1.5}
      - {center: [20.46, 16.285], radius: 1.5}
      - {center: [35.657, 27.733], radius: 1.5}
      - {center: [35.014, 28.499], radius: 1.5}
      - {center: [21.745, 14.753], radius: 1.5}
      - {center: [22.865, 15.693], radius: 1.5}
      - {center: [23.984, 16.632], radius: 1.5}
      - {center: [25.104, 17.572], radius: 1.5}
      - {center: [26.223, 18.511], radius: 1.5}
      - {center: [27.343, 19.451], radius: 1.5}
      - {center: [28.463, 20.39], radius: 1.5}
      - {center: [29.582, 21.33], radius: 1.5}
      - {center: [30.702, 22.269], radius: 1.5}
      - {center: [31.821, 23.209], radius: 1.5}
      - {center: [32.941, 24.148], radius: 1.5}
      - {center: [34.06, 25.088], radius: 1.5}
      - {center: [35.18, 26.027], radius: 1.5}
      - {center: [36.3, 26.967], radius: 1.5}
    oracle: {waypoints: [[15.575, 36.044], [15.625, 15.0], [16.375, 13.375], [19.25, 10.375], [21.875, 9.75], [35.57, 12.217]], planned_length: 43.6028, driven_length: 42.6058, optimal_time: 14.2019, step_limit: 86, oracle_steps: 46, min_clearance: 3.3418, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.3318, average_visibility: 6.8071, dispersion: 1.1591, characteristic_dimension: 10.3318, tortuosity: 1.4018, score: 0.2919}
  - name: cup-easy-034
    dim: 2
    family: cup
    tier: easy
    step_limit: 85
    start: {position: [25.938, 41.152], heading: -0.956}
    target: {center: [32.193, 11.692], radius: 2.0}
    obstacles:
      - {center: [21.146, 22.543], radius: 1.5}
      - {center: [20.938, 23.522], radius: 1.5}
      - {center: [39.732, 26.49], radius: 1.5}
      - {center: [39.524, 27.468], radius: 1.5}
      - {center: [21.354, 21.565], radius: 1.5}
      - {center: [22.783, 21.869], radius: 1.5}
      - {center: [24.213, 22.172], radius: 1.5}
      - {center: [25.643, 22.476], radius: 1.5}
      - {center: [27.072, 22.779], radius: 1.5}
      - {center: [28.502, 23.083], radius: 1.5}
      - {center: [29.932, 23.386], radius: 1.5}
      - {center: [31.361, 23.69], radius: 1.5}
      - {center: [32.791, 23.994], radius: 1.5}
      - {center: [34.221, 24.297], radius: 1.5}
      - {center: [35.65, 24.601], radius: 1.5}
      - {center: [37.08, 24.904], radius: 1.5}
      - {center: [38.51, 25.208], radius: 1.5}
      - {center: [39.939, 25.511], radius: 1.5}
    oracle: {waypoints: [[25.938, 41.152], [16.125, 25.0], [16.125, 22.125], [16.875, 19.25], [25.625, 11.625], [32.193, 11.692]], planned_length: 42.92, driven_length: 42.1617, optimal_time: 14.0539, step_limit: 85, oracle_steps: 49, min_clearance: 3.3613, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.1889, average_visibility: 6.8324, dispersion: 1.052, characteristic_dimension: 10.197, tortuosity: 1.4251, score: 0.2985}
  - name: cup-easy-035
    dim: 2
    family: cup
    tier: easy
    step_limit: 84
    start: {position: [38.45, 16.376], heading: 2.087}
    target: {center: [14.051, 34.429], radius: 2.0}
    obstacles:
      - {center: [29.789, 33.864], radius: 1.5}
      - {center: [30.592, 33.269], radius: 1.5}
      - {center: [18.487, 18.59], radius: 1.5}
      - {center: [19.291, 17.995], radius: 1.5}
      - {center: [28.985, 34.458], radius: 1.5}
      - {center: [28.115, 33.283], radius: 1.5}
      - {center: [27.246, 32.109], radius: 1.5}
      - {center: [26.377, 30.934], radius: 1.5}
      - {center: [25.507, 29.759], radius: 1.5}
      - {center: [24.638, 28.584], radius: 1.5}
      - {center: [23.769, 27.409], radius: 1.5}
      - {center: [22.899, 26.234], radius: 1.5}
      - {center: [22.03, 25.059], radius: 1.5}
      - {center: [21.161, 23.884], radius: 1.5}
      - {center: [20.292, 22.709], radius: 1.5}
      - {center: [19.422, 21.535], radius: 1.5}
      - {center: [18.553, 20.36], radius: 1.5}
      - {center: [17.684, 19.185], radius: 1.5}
    oracle: {waypoints: [[38.45, 16.376], [35.125, 35.5], [34.0, 37.0], [30.5, 39.25], [28.0, 39.375], [14.051, 34.429]], planned_length: 42.7498, driven_length: 41.5336, optimal_time: 13.8445, step_limit: 84, oracle_steps: 45, min_clearance: 3.2559, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.3482, average_visibility: 6.8116, dispersion: 1.1744, characteristic_dimension: 10.37, tortuosity: 1.4085, score: 0.2915}
  - name: cup-easy-036
    dim: 2
    family: cup
    tier: easy
    step_limit: 82
    start: {position: [13.757, 13.577], heading: 0.98}
    target: {center: [36.319, 33.39], radius: 2.0}
    obstacles:
      - {center: [33.419, 16.469], radius: 1.5}
      - {center: [32.668, 15.809], radius: 1.5}
      - {center: [20.882, 30.746], radius: 1.5}
      - {center: [20.131, 30.086], radius: 1.5}
      - {center: [34.171, 17.129], radius: 1.5}
      - {center: [33.206, 18.227], radius: 1.5}
      - {center: [32.242, 19.326], radius: 1.5}
      - {center: [31.278, 20.424], radius: 1.5}
      - {center: [30.313, 21.522], radius: 1.5}
      - {center: [29.349, 22.62], radius: 1.5}
      - {center: [28.384, 23.718], radius: 1.5}
      - {center: [27.42, 24.817], radius: 1.5}
      - {center: [26.456, 25.915], radius: 1.5}
      - {center: [25.491, 27.013], radius: 1.5}
      - {center: [24.527, 28.111], radius: 1.5}
      - {center: [23.563, 29.209], radius: 1.5}
      - {center: [22.598, 30.308], radius: 1.5}
      - {center: [21.634, 31.406], radius: 1.5}
    oracle: {waypoints: [[13.757, 13.577], [15.375, 31.75], [17.0, 34.0], [19.375, 35.875], [22.25, 36.375], [36.319, 33.39]], planned_length: 41.3466, driven_length: 40.9094, optimal_time: 13.6365, step_limit: 82, oracle_steps: 44, min_clearance: 3.2578, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.291, average_visibility: 6.8105, dispersion: 1.1856, characteristic_dimension: 10.3412, tortuosity: 1.377, score: 0.2912}
  - name: cup-easy-037
    dim: 2
    family: cup
    tier: easy
    step_limit: 89
    start: {position: [41.288, 33.679], heading: 3.093}
    target: {center: [9.761, 22.958], radius: 2.0}
    obstacles:
      - {center: [19.158, 35.493], radius: 1.5}
      - {center: [20.105, 35.815], radius: 1.5}
      - {center: [25.275, 17.505], radius: 1.5}
      - {center: [26.222, 17.827], radius: 1.5}
      - {center: [18.211, 35.171], radius: 1.5}
      - {center: [18.682, 33.788], radius: 1.5}
      - {center: [19.152, 32.404], radius: 1.5}
      - {center: [19.623, 31.02], radius: 1.5}
      - {center: [20.094, 29.637], radius: 1.5}
      - {center: [20.564, 28.253], radius: 1.5}
      - {center: [21.035, 26.869], radius: 1.5}
      - {center: [21.505, 25.485], radius: 1.5}
      - {center: [21.976, 24.102], radius: 1.5}
      - {center: [22.446, 22.718], radius: 1.5}
      - {center: [22.917, 21.334], radius: 1.5}
      - {center: [23.388, 19.951], radius: 1.5}
      - {center: [23.858, 18.567], radius: 1.5}
      - {center: [24.329, 17.183], radius: 1.5}
    oracle: {waypoints: [[41.288, 33.679], [21.0, 40.75], [19.125, 40.75], [15.5, 39.375], [9.875, 31.375], [9.761, 22.958]], planned_length: 45.4343, driven_length: 44.4729, optimal_time: 14.8243, step_limit: 89, oracle_steps: 48, min_clearance: 3.4601, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.1366, average_visibility: 6.8462, dispersion: 0.9727, characteristic_dimension: 10.1871, tortuosity: 1.3644, score: 0.2919}
  - name: cup-easy-038
    dim: 2
    family: cup
    tier: easy
    step_limit: 86
    start: {position: [8.117, 26.704], heading: 0.048}
    target: {center: [40.496, 26.758], radius: 2.0}
    obstacles:
      - {center: [27.325, 18.14], radius: 1.5}
      - {center: [26.325, 18.139], radius: 1.5}
      - {center: [27.294, 37.14], radius: 1.5}
      - {center: [26.294, 37.139], radius: 1.5}
      - {center: [28.325, 18.142], radius: 1.5}
      - {center: [28.323, 19.604], radius: 1.5}
      - {center: [28.32, 21.065], radius: 1.5}
      - {center: [28.318, 22.527], radius: 1.5}
      - {center: [28.315, 23.988], radius: 1.5}
      - {center: [28.313, 25.45], radius: 1.5}
      - {center: [28.311, 26.911], radius: 1.5}
      - {center: [28.308, 28.373], radius: 1.5}
      - {center: [28.306, 29.834], radius: 1.5}
      - {center: [28.303, 31.296], radius: 1.5}
      - {center: [28.301, 32.757], radius: 1.5}
      - {center: [28.298, 34.219], radius: 1.5}
      - {center: [28.296, 35.68], radius: 1.5}
      - {center: [28.294, 37.142], radius: 1.5}
    oracle: {waypoints: [[8.117, 26.704], [24.125, 13.625], [25.875, 13.125], [29.875, 13.375], [32.0, 14.75], [40.496, 26.758]], planned_length: 43.7402, driven_length: 42.9722, optimal_time: 14.3241, step_limit: 86, oracle_steps: 47, min_clearance: 3.5193, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.3445, average_visibility: 6.8219, dispersion: 1.125, characteristic_dimension: 10.3616, tortuosity: 1.3509, score: 0.2842}
  - name: cup-easy-039
    dim: 2
    family: cup
    tier: easy
    step_limit: 85
    start: {position: [37.947, 18.394], heading: 2.207}
    target: {center: [11.102, 31.907], radius: 2.0}
    obstacles:
      - {center: [26.072, 35.25], radius: 1.5}
      - {center: [26.965, 34.8], radius: 1.5}
      - {center: [17.529, 18.279], radius: 1.5}
      - {center: [18.422, 17.829], radius: 1.5}
      - {center: [25.179, 35.7], radius: 1.5}
      - {center: [24.522, 34.394], radius: 1.5}
      - {center: [23.865, 33.089], radius: 1.5}
      - {center: [23.207, 31.783], radius: 1.5}
      - {center: [22.55, 30.478], radius: 1.5}
      - {center: [21.893, 29.172], radius: 1.5}
      - {center: [21.236, 27.867], radius: 1.5}
      - {center: [20.579, 26.561], radius: 1.5}
      - {center: [19.922, 25.256], radius: 1.5}
      - {center: [19.265, 23.95], radius: 1.5}
      - {center: [18.607, 22.645], radius: 1.5}
      - {center: [17.95, 21.339], radius: 1.5}
      - {center: [17.293, 20.034], radius: 1.5}
      - {center: [16.636, 18.728], radius: 1.5}
    oracle: {waypoints: [[37.947, 18.394], [18.125, 12.75], [15.125, 13.875], [13.0, 15.25], [11.125, 20.375], [11.102, 31.907]], planned_length: 43.3342, driven_length: 42.3379, optimal_time: 14.1126, step_limit: 85, oracle_steps: 48, min_clearance: 3.3791, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.1097, average_visibility: 6.8105, dispersion: 1.1771, characteristic_dimension: 10.115, tortuosity: 1.4419, score: 0.3082}
  - name: cup-easy-040
    dim: 2
    family: cup
    tier: easy
    step_limit: 85
    start: {position: [39.54, 28.499], heading: -2.933}
    target: {center: [8.382, 26.041], radius: 2.0}
    obstacles:
      - {center: [21.917, 37.508], radius: 1.5}
      - {center: [22.914, 37.586], radius: 1.5}
      - {center: [23.411, 18.567], radius: 1.5}
      - {center: [24.408, 18.645], radius: 1.5}
      - {center: [20.92, 37.429], radius: 1.5}
      - {center: [21.035, 35.972], radius: 1.5}
      - {center: [21.15, 34.515], radius: 1.5}
      - {center: [21.265, 33.058], radius: 1.5}
      - {center: [21.38, 31.601], radius: 1.5}
      - {center: [21.495, 30.144], radius: 1.5}
      - {center: [21.61, 28.687], radius: 1.5}
      - {center: [21.725, 27.23], radius: 1.5}
      - {center: [21.84, 25.773], radius: 1.5}
      - {center: [21.955, 24.316], radius: 1.5}
      - {center: [22.07, 22.859], radius: 1.5}
      - {center: [22.185, 21.402], radius: 1.5}
      - {center: [22.299, 19.945], radius: 1.5}
      - {center: [22.414, 18.488], radius: 1.5}
    oracle: {waypoints: [[39.54, 28.499], [27.25, 14.5], [25.5, 13.75], [21.25, 13.625], [19.0, 14.75], [8.382, 26.041]], planned_length: 42.799, driven_length: 42.1534, optimal_time: 14.0511, step_limit: 85, oracle_steps: 46, min_clearance: 3.3187, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.3275, average_visibility: 6.8211, dispersion: 1.0983, characteristic_dimension: 10.3295, tortuosity: 1.3694, score: 0.2868}
  - name: cup-easy-041
    dim: 2
    family: cup
    tier: easy
    step_limit: 86
    start: {position: [9.992, 18.525], heading: 0.755}
    target: {center: [40.445, 28.011], radius: 2.0}
    obstacles:
      - {center: [32.081, 14.604], radius: 1.5}
      - {center: [31.126, 14.307], radius: 1.5}
      - {center: [26.43, 32.744], radius: 1.5}
      - {center: [25.475, 32.447], radius: 1.5}
      - {center: [33.035, 14.901], radius: 1.5}
      - {center: [32.601, 16.297], radius: 1.5}
      - {center: [32.166, 17.692], radius: 1.5}
      - {center: [31.731, 19.088], radius: 1.5}
      - {center: [31.297, 20.483], radius: 1.5}
      - {center: [30.862, 21.878], radius: 1.5}
      - {center: [30.427, 23.274], radius: 1.5}
      - {center: [29.993, 24.669], radius: 1.5}
      - {center: [29.558, 26.065], radius: 1.5}
      - {center: [29.123, 27.46], radius: 1.5}
      - {center: [28.689, 28.855], radius: 1.5}
      - {center: [28.254, 30.251], radius: 1.5}
      - {center: [27.819, 31.646], radius: 1.5}
      - {center: [27.384, 33.042], radius: 1.5}
    oracle: {waypoints: [[9.992, 18.525], [21.875, 36.0], [24.0, 37.25], [27.125, 38.125], [29.5, 37.625], [40.445, 28.011]], planned_length: 43.8379, driven_length: 42.6286, optimal_time: 14.2095, step_limit: 86, oracle_steps: 46, min_clearance: 3.4912, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.3402, average_visibility: 6.8137, dispersion: 1.1525, characteristic_dimension: 10.3471, tortuosity: 1.3744, score: 0.2881}
  - name: cup-easy-042
    dim: 2
    family: cup
    tier: easy
    step_limit: 83
    start: {position: [10.196, 22.426], heading: 0.016}
    target: {center: [39.667, 30.57], radius: 2.0}
    obstacles:
      - {center: [30.362, 17.115], radius: 1.5}
      - {center: [29.398, 16.849], radius: 1.5}
      - {center: [25.301, 35.429], radius: 1.5}
      - {center: [24.337, 35.162], radius: 1.5}
      - {center: [31.326, 17.382], radius: 1.5}
      - {center: [30.936, 18.79], radius: 1.5}
      - {center: [30.547, 20.199], radius: 1.5}
      - {center: [30.158, 21.608], radius: 1.5}
      - {center: [29.768, 23.016], radius: 1.5}
      - {center: [29.379, 24.425], radius: 1.5}
      - {center: [28.99, 25.834], radius: 1.5}
      - {center: [28.6, 27.243], radius: 1.5}
      - {center: [28.211, 28.651], radius: 1.5}
      - {center: [27.822, 30.06], radius: 1.5}
      - {center: [27.432, 31.469], radius: 1.5}
      - {center: [27.043, 32.878], radius: 1.5}
      - {center: [26.654, 34.286], radius: 1.5}
      - {center: [26.265, 35.695], radius: 1.5}
    oracle: {waypoints: [[10.196, 22.426], [20.375, 38.25], [22.0, 39.625], [26.375, 40.75], [29.25, 39.75], [39.667, 30.57]], planned_length: 42.3899, driven_length: 41.4267, optimal_time: 13.8089, step_limit: 83, oracle_steps: 46, min_clearance: 3.5313, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.3114, average_visibility: 6.8111, dispersion: 1.1813, characteristic_dimension: 10.3165, tortuosity: 1.3864, score: 0.2918}
  - name: cup-easy-043
    dim: 2
    family: cup
    tier: easy
    step_limit: 92
    start: {position: [8.689, 27.195], heading: -0.069}
    target: {center: [41.095, 17.115], radius: 2.0}
    obstacles:
      - {center: [25.218, 11.815], radius: 1.5}
      - {center: [24.263, 12.112], radius: 1.5}
      - {center: [30.861, 29.958], radius: 1.5}
      - {center: [29.906, 30.255], radius: 1.5}
      - {center: [26.172, 11.518], radius: 1.5}
      - {center: [26.607, 12.914], radius: 1.5}
      - {center: [27.041, 14.309], radius: 1.5}
      - {center: [27.475, 15.705], radius: 1.5}
      - {center: [27.909, 17.101], radius: 1.5}
      - {center: [28.343, 18.496], radius: 1.5}
      - {center: [28.777, 19.892], radius: 1.5}
      - {center: [29.211, 21.287], radius: 1.5}
      - {center: [29.645, 22.683], radius: 1.5}
      - {center: [30.08, 24.078], radius: 1.5}
      - {center: [30.514, 25.474], radius: 1.5}
      - {center: [30.948, 26.87], radius: 1.5}
      - {center: [31.382, 28.265], radius: 1.5}
      - {center: [31.816, 29.661], radius: 1.5}
    oracle: {waypoints: [[8.689, 27.195], [21.0, 8.25], [24.25, 6.875], [27.25, 6.625], [29.5, 7.75], [41.095, 17.115]], planned_length: 46.5531, driven_length: 45.6425, optimal_time: 15.2142, step_limit: 92, oracle_steps: 50, min_clearance: 3.5215, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.2866, average_visibility: 6.8269, dispersion: 1.2553, characteristic_dimension: 10.0201, tortuosity: 1.3717, score: 0.2979}
  - name: cup-easy-044
    dim: 2
    family: cup
    tier: easy
    step_limit: 86
    start: {position: [10.819, 28.804], heading: -0.334}
    target: {center: [43.965, 30.926], radius: 2.0}
    obstacles:
      - {center: [30.664, 22.036], radius: 1.5}
      - {center: [29.666, 21.972], radius: 1.5}
      - {center: [29.45, 40.997], radius: 1.5}
      - {center: [28.452, 40.934], radius: 1.5}
      - {center: [31.662, 22.1], radius: 1.5}
      - {center: [31.568, 23.559], radius: 1.5}
      - {center: [31.475, 25.017], radius: 1.5}
      - {center: [31.382, 26.476], radius: 1.5}
      - {center: [31.288, 27.934], radius: 1.5}
      - {center: [31.195, 29.393], radius: 1.5}
      - {center: [31.102, 30.851], radius: 1.5}
      - {center: [31.008, 32.31], radius: 1.5}
      - {center: [30.915, 33.769], radius: 1.5}
      - {center: [30.821, 35.227], radius: 1.5}
      - {center: [30.728, 36.686], radius: 1.5}
      - {center: [30.635, 38.144], radius: 1.5}
      - {center: [30.541, 39.603], radius: 1.5}
      - {center: [30.448, 41.061], radius: 1.5}
    oracle: {waypoints: [[10.819, 28.804], [28.375, 17.125], [33.0, 17.25], [34.75, 18.125], [43.875, 29.125], [43.965, 30.926]], planned_length: 43.7645, driven_length: 42.6134, optimal_time: 14.2045, step_limit: 86, oracle_steps: 47, min_clearance: 3.2307, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.2513, average_visibility: 6.8237, dispersion: 1.209, characteristic_dimension: 10.312, tortuosity: 1.3177, score: 0.2868}
  - name: cup-easy-045
    dim: 2
    family: cup
    tier: easy
    step_limit: 88
    start: {position: [8.647, 33.607], heading: -0.453}
    target: {center: [41.684, 31.393], radius: 2.0}
    obstacles:
      - {center: [27.475, 23.12], radius: 1.5}
      - {center: [26.478, 23.187], radius: 1.5}
      - {center: [28.745, 42.078], radius: 1.5}
      - {center: [27.748, 42.144], radius: 1.5}
      - {center: [28.473, 23.053], radius: 1.5}
      - {center: [28.571, 24.511], radius: 1.5}
      - {center: [28.668, 25.97], radius: 1.5}
      - {center: [28.766, 27.428], radius: 1.5}
      - {center: [28.864, 28.886], radius: 1.5}
      - {center: [28.962, 30.345], radius: 1.5}
      - {center: [29.059, 31.803], radius: 1.5}
      - {center: [29.157, 33.261], radius: 1.5}
      - {center: [29.255, 34.719], radius: 1.5}
      - {center: [29.352, 36.178], radius: 1.5}
      - {center: [29.45, 37.636], radius: 1.5}
      - {center: [29.548, 39.094], radius: 1.5}
      - {center: [29.645, 40.552], radius: 1.5}
      - {center: [29.743, 42.011], radius: 1.5}
    oracle: {waypoints: [[8.647, 33.607], [23.875, 18.875], [26.125, 18.125], [29.375, 18.125], [31.75, 19.25], [41.684, 31.393]], planned_length: 45.1263, driven_length: 43.9436, optimal_time: 14.6479, step_limit: 88, oracle_steps: 47, min_clearance: 3.4575, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.3402, average_visibility: 6.8267, dispersion: 1.0769, characteristic_dimension: 10.3439, tortuosity: 1.3629, score: 0.2847}
  - name: cup-easy-046
    dim: 2
    family: cup
    tier: easy
    step_limit: 87
    start: {position: [21.948, 9.937], heading: 1.418}
    target: {center: [17.806, 43.584], radius: 2.0}
    obstacles:
      - {center: [30.294, 29.192], radius: 1.5}
      - {center: [30.416, 28.199], radius: 1.5}
      - {center: [11.436, 26.87], radius: 1.5}
      - {center: [11.559, 25.878], radius: 1.5}
      - {center: [30.172, 30.184], radius: 1.5}
      - {center: [28.721, 30.006], radius: 1.5}
      - {center: [27.271, 29.827], radius: 1.5}
      - {center: [25.82, 29.649], radius: 1.5}
      - {center: [24.369, 29.47], radius: 1.5}
      - {center: [22.919, 29.291], radius: 1.5}
      - {center: [21.468, 29.113], radius: 1.5}
      - {center: [20.018, 28.934], radius: 1.5}
      - {center: [18.567, 28.756], radius: 1.5}
      - {center: [17.116, 28.577], radius: 1.5}
      - {center: [15.666, 28.398], radius: 1.5}
      - {center: [14.215, 28.22], radius: 1.5}
      - {center: [12.765, 28.041], radius: 1.5}
      - {center: [11.314, 27.863], radius: 1.5}
    oracle: {waypoints: [[21.948, 9.937], [7.125, 23.5], [6.25, 27.625], [6.875, 30.25], [17.806, 43.584]], planned_length: 44.2487, driven_length: 43.4324, optimal_time: 14.4775, step_limit: 87, oracle_steps: 48, min_clearance: 3.3024, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.2482, average_visibility: 6.8247, dispersion: 1.3483, characteristic_dimension: 9.8149, tortuosity: 1.3052, score: 0.298}
  - name: cup-easy-047
    dim: 2
    family: cup
    tier: easy
    step_limit: 87
    start: {position: [10.987, 20.021], heading: 0.274}
    target: {center: [39.888, 32.133], radius: 2.0}
    obstacles:
      - {center: [31.786, 18.274], radius: 1.5}
      - {center: [30.863, 17.887], radius: 1.5}
      - {center: [24.442, 35.797], radius: 1.5}
      - {center: [23.519, 35.41], radius: 1.5}
      - {center: [32.708, 18.66], radius: 1.5}
      - {center: [32.143, 20.008], radius: 1.5}
      - {center: [31.578, 21.356], radius: 1.5}
      - {center: [31.013, 22.704], radius: 1.5}
      - {center: [30.448, 24.052], radius: 1.5}
      - {center: [29.883, 25.4], radius: 1.5}
      - {center: [29.318, 26.748], radius: 1.5}
      - {center: [28.753, 28.096], radius: 1.5}
      - {center: [28.189, 29.444], radius: 1.5}
      - {center: [27.624, 30.792], radius: 1.5}
      - {center: [27.059, 32.14], radius: 1.5}
      - {center: [26.494, 33.488], radius: 1.5}
      - {center: [25.929, 34.835], radius: 1.5}
      - {center: [25.364, 36.183], radius: 1.5}
    oracle: {waypoints: [[10.987, 20.021], [19.75, 38.75], [21.75, 40.125], [25.375, 41.25], [27.75, 40.625], [39.888, 32.133]], planned_length: 44.1698, driven_length: 43.294, optimal_time: 14.4313, step_limit: 87, oracle_steps: 48, min_clearance: 3.4453, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.3294, average_visibility: 6.8156, dispersion: 1.1348, characteristic_dimension: 10.3371, tortuosity: 1.4095, score: 0.2918}
  - name: cup-easy-048
    dim: 2
    family: cup
    tier: easy
    step_limit: 88
    start: {position: [40.532, 19.872], heading: 2.893}
    target: {center: [9.614, 29.371], radius: 2.0}
    obstacles:
      - {center: [26.729, 33.751], radius: 1.5}
      - {center: [27.685, 33.457], radius: 1.5}
      - {center: [21.149, 15.589], radius: 1.5}
      - {center: [22.105, 15.295], radius: 1.5}
      - {center: [25.773, 34.045], radius: 1.5}
      - {center: [25.344, 32.648], radius: 1.5}
      - {center: [24.914, 31.251], radius: 1.5}
      - {center: [24.485, 29.853], radius: 1.5}
      - {center: [24.056, 28.456], radius: 1.5}
      - {center: [23.627, 27.059], radius: 1.5}
      - {center: [23.197, 25.662], radius: 1.5}
      - {center: [22.768, 24.265], radius: 1.5}
      - {center: [22.339, 22.868], radius: 1.5}
      - {center: [21.91, 21.471], radius: 1.5}
      - {center: [21.481, 20.074], radius: 1.5}
      - {center: [21.051, 18.677], radius: 1.5}
      - {center: [20.622, 17.28], radius: 1.5}
      - {center: [20.193, 15.883], radius: 1.5}
    oracle: {waypoints: [[40.532, 19.872], [31.25, 37.0], [29.5, 38.125], [26.5, 39.0], [23.75, 38.625], [9.614, 29.371]], planned_length: 44.3579, driven_length: 43.5943, optimal_time: 14.5314, step_limit: 88, oracle_steps: 48, min_clearance: 3.3276, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.3122, average_visibility: 6.8245, dispersion: 1.095, characteristic_dimension: 10.3407, tortuosity: 1.3714, score: 0.2872}
  - name: cup-easy-049
    dim: 2
    family: cup
    tier: easy
    step_limit: 84
    start: {position: [12.779, 33.768], heading: -0.486}
    target: {center: [40.576, 21.66], radius: 2.0}
    obstacles:
      - {center: [25.463, 16.29], radius: 1.5}
      - {center: [24.546, 16.689], radius: 1.5}
      - {center: [33.05, 33.709], radius: 1.5}
      - {center: [32.133, 34.109], radius: 1.5}
      - {center: [26.38, 15.891], radius: 1.5}
      - {center: [26.963, 17.231], radius: 1.5}
      - {center: [27.547, 18.57], radius: 1.5}
      - {center: [28.13, 19.91], radius: 1.5}
      - {center: [28.714, 21.25], radius: 1.5}
      - {center: [29.298, 22.59], radius: 1.5}
      - {center: [29.881, 23.93], radius: 1.5}
      - {center: [30.465, 25.27], radius: 1.5}
      - {center: [31.049, 26.61], radius: 1.5}
      - {center: [31.632, 27.95], radius: 1.5}
      - {center: [32.216, 29.29], radius: 1.5}
      - {center: [32.799, 30.63], radius: 1.5}
      - {center: [33.383, 31.97], radius: 1.5}
      - {center: [33.967, 33.31], radius: 1.5}
    oracle: {waypoints: [[12.779, 33.768], [31.625, 39.125], [33.75, 38.875], [36.75, 37.5], [40.625, 31.875], [40.576, 21.66]], planned_length: 42.078, driven_length: 41.6392, optimal_time: 13.8797, step_limit: 84, oracle_steps: 46, min_clearance: 3.5092, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.1689, average_visibility: 6.8332, dispersion: 1.1647, characteristic_dimension: 10.2239, tortuosity: 1.3878, score: 0.2977}
