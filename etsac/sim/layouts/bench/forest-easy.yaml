layouts:
  - name: forest-easy-000
    dim: 2
    family: forest
    tier: easy
    step_limit: 69
    start: {position: [13.448, 10.072], heading: 0.114}
    target: {center: [44.524, 27.776], radius: 2.0}
    obstacles:
      - {center: [29.86, 10.644], radius: 1.46}
      - {center: [34.268, 32.648], radius: 1.193}
      - {center: [23.135, 18.343], radius: 1.896}
      - {center: [17.654, 23.744], radius: 1.779}
      - {center: [19.812, 8.009], radius: 1.382}
      - {center: [46.481, 13.305], radius: 2.104}
      - {center: [16.051, 15.127], radius: 1.079}
      - {center: [24.032, 38.8], radius: 1.535}
      - {center: [35.06, 2.482], radius: 1.463}
      - {center: [31.717, 23.95], radius: 1.758}
      - {center: [31.283, 39.77], radius: 1.759}
      - {center: [24.164, 24.75], radius: 1.006}
      - {center: [43.461, 20.279], radius: 2.315}
      - {center: [33.953, 14.976], radius: 1.03}
      - {center: [36.405, 9.458], radius: 1.824}
      - {center: [14.992, 30.316], radius: 1.935}
      - {center: [21.476, 30.328], radius: 1.393}
      - {center: [38.051, 28.08], radius: 1.393}
      - {center: [42.978, 5.001], radius: 2.156}
    oracle: {waypoints: [[13.448, 10.072], [25.375, 14.375], [35.125, 21.125], [44.524, 27.776]], planned_length: 36.0522, driven_length: 34.3358, optimal_time: 11.4453, step_limit: 69, oracle_steps: 35, min_clearance: 2.2584, buffer: 1.0}
    metrics: {closest_obstacle: 2.5047, average_visibility: 6.2991, dispersion: 5.7534, characteristic_dimension: 5.6742, tortuosity: 1.008, score: 0.4803}
  - name: forest-easy-001
    dim: 2
    family: forest
    tier: easy
    step_limit: 66
    start: {position: [12.468, 31.899], heading: 0.04}
    target: {center: [42.954, 19.86], radius: 2.0}
    obstacles:
      - {center: [35.837, 13.316], radius: 1.314}
      - {center: [15.194, 25.468], radius: 2.074}
      - {center: [35.821, 25.133], radius: 1.512}
      - {center: [23.742, 19.059], radius: 1.013}
      - {center: [9.471, 12.694], radius: 1.058}
      - {center: [23.22, 41.05], radius: 2.364}
      - {center: [42.368, 40.546], radius: 2.181}
      - {center: [16.922, 11.439], radius: 1.542}
      - {center: [23.189, 29.817], radius: 1.464}
      - {center: [26.715, 11.068], radius: 2.12}
      - {center: [36.721, 32.983], radius: 1.44}
      - {center: [34.212, 44.166], radius: 1.255}
      - {center: [33.446, 5.28], radius: 1.841}
    oracle: {waypoints: [[12.468, 31.899], [17.875, 29.375], [25.125, 22.375], [42.954, 19.86]], planned_length: 34.0504, driven_length: 32.8741, optimal_time: 10.958, step_limit: 66, oracle_steps: 34, min_clearance: 2.2684, buffer: 1.0}
    metrics: {closest_obstacle: 2.5452, average_visibility: 6.5721, dispersion: 3.4783, characteristic_dimension: 5.6455, tortuosity: 1.0389, score: 0.4206}
  - name: forest-easy-002
    dim: 2
    family: forest
    tier: easy
    step_limit: 89
    start: {position: [9.285, 12.583], heading: 0.72}
    target: {center: [23.733, 44.209], radius: 2.0}
    obstacles:
      - {center: [30.589, 15.259], radius: 1.77}
      - {center: [7.259, 45.562], radius: 1.487}
      - {center: [23.106, 25.592], radius: 1.781}
      - {center: [11.166, 22.62], radius: 1.131}
      - {center: [29.53, 26.302], radius: 1.497}
      - {center: [13.291, 40.297], radius: 2.178}
      - {center: [2.198, 39.864], radius: 1.329}
      - {center: [27.662, 38.793], radius: 1.159}
      - {center: [16.509, 30.981], radius: 2.003}
      - {center: [23.12, 35.119], radius: 1.601}
      - {center: [19.646, 18.086], radius: 2.054}
      - {center: [23.145, 11.88], radius: 1.485}
      - {center: [33.755, 35.19], radius: 1.553}
      - {center: [7.994, 28.582], radius: 2.304}
      - {center: [34.942, 21.044], radius: 2.05}
    oracle: {waypoints: [[9.285, 12.583], [3.125, 27.625], [3.125, 29.875], [4.375, 31.875], [8.875, 35.375], [14.625, 35.625], [16.375, 36.625], [23.733, 44.209]], planned_length: 44.9016, driven_length: 44.3467, optimal_time: 14.7822, step_limit: 89, oracle_steps: 48, min_clearance: 2.1202, buffer: 1.0}
    metrics: {closest_obstacle: 2.5103, average_visibility: 6.3139, dispersion: 4.5967, characteristic_dimension: 5.69, tortuosity: 1.2914, score: 0.494}
  - name: forest-easy-003
    dim: 2
    family: forest
    tier: easy
    step_limit: 133
    start: {position: [32.105, 42.823], heading: -1.258}
    target: {center: [32.067, 7.699], radius: 2.0}
    obstacles:
      - {center: [39.36, 23.0], radius: 1.061}
      - {center: [32.094, 13.535], radius: 2.22}
      - {center: [17.618, 22.407], radius: 1.66}
      - {center: [44.03, 28.059], radius: 1.805}
      - {center: [20.876, 37.879], radius: 1.64}
      - {center: [34.594, 28.26], radius: 1.046}
      - {center: [38.947, 38.411], radius: 1.503}
      - {center: [45.826, 11.448], radius: 1.406}
      - {center: [17.888, 15.11], radius: 2.075}
      - {center: [29.288, 31.32], radius: 1.644}
      - {center: [20.603, 29.538], radius: 1.855}
      - {center: [42.253, 18.199], radius: 1.261}
      - {center: [24.851, 13.051], radius: 1.923}
      - {center: [25.49, 24.084], radius: 1.0}
      - {center: [32.517, 22.338], radius: 1.763}
      - {center: [48.818, 16.832], radius: 1.128}
      - {center: [13.521, 28.822], radius: 1.295}
      - {center: [39.531, 9.698], radius: 1.583}
    oracle: {waypoints: [[32.105, 42.823], [19.875, 42.125], [18.125, 41.125], [9.875, 30.375], [9.625, 28.125], [13.625, 13.125], [14.375, 12.125], [19.125, 7.625], [32.067, 7.699]], planned_length: 66.3397, driven_length: 66.0074, optimal_time: 22.0025, step_limit: 133, oracle_steps: 71, min_clearance: 2.6041, buffer: 1.0}
    metrics: {closest_obstacle: 2.5003, average_visibility: 6.6512, dispersion: 2.6966, characteristic_dimension: 9.5114, tortuosity: 1.8887, score: 0.4167}
  - name: forest-easy-004
    dim: 2
    family: forest
    tier: easy
    step_limit: 137
    start: {position: [10.328, 24.631], heading: -0.304}
    target: {center: [41.049, 29.01], radius: 2.0}
    obstacles:
      - {center: [27.111, 7.319], radius: 1.789}
      - {center: [39.411, 15.372], radius: 2.306}
      - {center: [34.948, 25.366], radius: 2.0}
      - {center: [27.415, 13.771], radius: 1.637}
      - {center: [12.29, 42.127], radius: 1.397}
      - {center: [27.456, 37.52], radius: 2.414}
      - {center: [18.671, 42.6], radius: 1.714}
      - {center: [28.851, 20.348], radius: 1.267}
      - {center: [22.269, 27.736], radius: 2.337}
      - {center: [35.109, 44.079], radius: 2.003}
      - {center: [32.084, 31.527], radius: 1.53}
      - {center: [37.835, 35.632], radius: 2.41}
      - {center: [13.617, 34.813], radius: 1.657}
      - {center: [16.277, 17.412], radius: 2.474}
      - {center: [18.633, 8.4], radius: 1.711}
      - {center: [26.286, 46.355], radius: 1.156}
      - {center: [33.176, 9.304], radius: 1.493}
    oracle: {waypoints: [[10.328, 24.631], [11.375, 15.875], [14.875, 6.125], [16.375, 4.625], [18.125, 4.125], [27.875, 2.875], [35.375, 5.875], [43.375, 12.375], [44.375, 14.625], [44.125, 17.125], [41.049, 29.01]], planned_length: 68.5855, driven_length: 68.3982, optimal_time: 22.7994, step_limit: 137, oracle_steps: 72, min_clearance: 2.1396, buffer: 1.0}
    metrics: {closest_obstacle: 2.5088, average_visibility: 6.2968, dispersion: 3.8696, characteristic_dimension: 5.53, tortuosity: 2.2102, score: 0.5437}
  - name: forest-easy-005
    dim: 2
    family: forest
    tier: easy
    step_limit: 63
    start: {position: [8.628, 24.227], heading: 0.136}
    target: {center: [39.989, 31.619], radius: 2.0}
    obstacles:
      - {center: [32.159, 44.23], radius: 1.945}
      - {center: [16.783, 29.154], radius: 2.25}
      - {center: [25.173, 13.097], radius: 1.002}
      - {center: [18.13, 46.613], radius: 1.937}
      - {center: [38.042, 11.523], radius: 1.743}
    oracle: {waypoints: [[8.628, 24.227], [18.125, 24.375], [39.989, 31.619]], planned_length: 32.531, driven_length: 31.4247, optimal_time: 10.4749, step_limit: 63, oracle_steps: 32, min_clearance: 2.6511, buffer: 1.0}
    metrics: {closest_obstacle: 2.5495, average_visibility: 6.8234, dispersion: 1.0, characteristic_dimension: 9.5496, tortuosity: 1.0096, score: 0.2747}
  - name: forest-easy-006
    dim: 2
    family: forest
    tier: easy
    step_limit: 67
    start: {position: [37.716, 13.939], heading: 2.477}
    target: {center: [7.329, 30.323], radius: 2.0}
    obstacles:
      - {center: [16.323, 36.466], radius: 1.935}
      - {center: [14.332, 18.17], radius: 1.971}
      - {center: [33.363, 19.791], radius: 1.88}
      - {center: [28.327, 33.861], radius: 1.516}
      - {center: [13.732, 4.26], radius: 2.477}
    oracle: {waypoints: [[37.716, 13.939], [31.125, 15.875], [7.329, 30.323]], planned_length: 34.7082, driven_length: 33.1891, optimal_time: 11.063, step_limit: 67, oracle_steps: 34, min_clearance: 2.5068, buffer: 1.0}
    metrics: {closest_obstacle: 2.5088, average_visibility: 6.82, dispersion: 1.4857, characteristic_dimension: 9.5252, tortuosity: 1.0054, score: 0.288}
  - name: forest-easy-007
    dim: 2
    family: forest
    tier: easy
    step_limit: 61
    start: {position: [13.323, 30.868], heading: 0.702}
    target: {center: [43.614, 41.104], radius: 2.0}
    obstacles:
      - {center: [15.621, 47.928], radius: 1.345}
      - {center: [32.969, 27.343], radius: 1.971}
      - {center: [21.536, 37.427], radius: 1.66}
      - {center: [44.598, 21.606], radius: 2.149}
    oracle: {waypoints: [[13.323, 30.868], [23.625, 33.625], [43.614, 41.104]], planned_length: 32.0069, driven_length: 30.2205, optimal_time: 10.0735, step_limit: 61, oracle_steps: 31, min_clearance: 2.7693, buffer: 1.0}
    metrics: {closest_obstacle: 2.5531, average_visibility: 6.8692, dispersion: 0.9538, characteristic_dimension: 9.5755, tortuosity: 1.001, score: 0.2699}
  - name: forest-easy-008
    dim: 2
    family: forest
    tier: easy
    step_limit: 61
    start: {position: [11.089, 21.189], heading: 1.044}
    target: {center: [34.824, 42.147], radius: 2.0}
    obstacles:
      - {center: [21.903, 16.893], radius: 1.602}
      - {center: [42.924, 23.741], radius: 2.054}
      - {center: [36.475, 37.156], radius: 2.098}
      - {center: [5.177, 41.699], radius: 1.582}
    oracle: {waypoints: [[11.089, 21.189], [34.824, 42.147]], planned_length: 31.6637, driven_length: 30.3499, optimal_time: 10.1166, step_limit: 61, oracle_steps: 31, min_clearance: 2.8338, buffer: 1.0}
    metrics: {closest_obstacle: 2.7366, average_visibility: 6.895, dispersion: 0.5938, characteristic_dimension: 9.7413, tortuosity: 1.0, score: 0.2503}
  - name: forest-easy-009
    dim: 2
    family: forest
    tier: easy
    step_limit: 75
    start: {position: [9.246, 9.379], heading: 0.505}
    target: {center: [38.662, 22.407], radius: 2.0}
    obstacles:
      - {center: [18.088, 21.385], radius: 1.642}
      - {center: [26.364, 1.877], radius: 2.266}
      - {center: [35.825, 6.676], radius: 1.586}
      - {center: [29.273, 14.022], radius: 1.05}
      - {center: [17.812, 8.801], radius: 1.886}
      - {center: [42.227, 3.371], radius: 1.895}
      - {center: [26.0, 34.609], radius: 1.878}
      - {center: [31.256, 21.792], radius: 1.642}
      - {center: [38.674, 13.184], radius: 2.483}
      - {center: [6.337, 25.844], radius: 1.236}
      - {center: [14.436, 30.212], radius: 1.751}
      - {center: [23.428, 16.205], radius: 2.139}
      - {center: [11.422, 17.327], radius: 1.452}
      - {center: [23.318, 25.29], radius: 1.076}
    oracle: {waypoints: [[9.246, 9.379], [17.125, 13.375], [20.125, 12.875], [21.375, 11.875], [29.125, 10.375], [30.875, 10.625], [33.625, 13.125], [33.875, 15.125], [38.662, 22.407]], planned_length: 37.5848, driven_length: 37.3535, optimal_time: 12.4512, step_limit: 75, oracle_steps: 39, min_clearance: 1.9037, buffer: 1.0}
    metrics: {closest_obstacle: 2.5022, average_visibility: 6.2967, dispersion: 5.2895, characteristic_dimension: 5.3897, tortuosity: 1.1682, score: 0.5012}
  - name: forest-easy-010
    dim: 2
    family: forest
    tier: easy
    step_limit: 132
    start: {position: [11.281, 44.403], heading: -1.078}
    target: {center: [17.385, 12.658], radius: 2.0}
    obstacles:
      - {center: [3.571, 26.032], radius: 1.628}
      - {center: [11.122, 14.605], radius: 1.927}
      - {center: [31.794, 29.32], radius: 1.627}
      - {center: [30.879, 41.047], radius: 2.299}
      - {center: [12.21, 28.114], radius: 1.759}
      - {center: [23.841, 33.167], radius: 1.503}
      - {center: [24.585, 21.024], radius: 2.421}
      - {center: [16.298, 40.206], radius: 1.278}
      - {center: [22.101, 40.725], radius: 1.328}
      - {center: [2.845, 38.479], radius: 1.015}
      - {center: [9.919, 37.214], radius: 2.034}
      - {center: [16.85, 20.465], radius: 2.198}
      - {center: [35.784, 19.684], radius: 2.173}
      - {center: [2.812, 13.674], radius: 1.411}
      - {center: [18.114, 31.199], radius: 1.407}
    oracle: {waypoints: [[11.281, 44.403], [30.875, 45.875], [32.125, 45.875], [33.875, 44.875], [35.125, 43.625], [35.875, 41.125], [36.125, 28.875], [35.125, 26.625], [27.625, 16.875], [17.385, 12.658]], planned_length: 65.3826, driven_length: 65.8459, optimal_time: 21.9486, step_limit: 132, oracle_steps: 69, min_clearance: 2.5426, buffer: 1.0}
    metrics: {closest_obstacle: 2.5088, average_visibility: 6.3427, dispersion: 4.1521, characteristic_dimension: 6.6305, tortuosity: 2.0226, score: 0.521}
  - name: forest-easy-011
    dim: 2
    family: forest
    tier: easy
    step_limit: 61
    start: {position: [31.479, 7.72], heading: 1.349}
    target: {center: [39.705, 37.923], radius: 2.0}
    obstacles:
      - {center: [39.595, 23.528], radius: 1.364}
      - {center: [46.781, 8.886], radius: 1.244}
      - {center: [27.183, 30.115], radius: 2.338}
      - {center: [30.633, 16.148], radius: 1.258}
    oracle: {waypoints: [[31.479, 7.72], [35.625, 18.625], [35.625, 24.375], [39.705, 37.923]], planned_length: 31.5656, driven_length: 30.2763, optimal_time: 10.0921, step_limit: 61, oracle_steps: 31, min_clearance: 2.3813, buffer: 1.0}
    metrics: {closest_obstacle: 2.5298, average_visibility: 6.7719, dispersion: 1.75, characteristic_dimension: 9.1841, tortuosity: 1.0084, score: 0.302}
  - name: forest-easy-012
    dim: 2
    family: forest
    tier: easy
    step_limit: 78
    start: {position: [41.08, 43.734], heading: -2.637}
    target: {center: [17.997, 19.688], radius: 2.0}
    obstacles:
      - {center: [23.458, 31.325], radius: 1.84}
      - {center: [26.001, 17.583], radius: 1.261}
      - {center: [36.527, 18.651], radius: 1.691}
      - {center: [19.383, 46.835], radius: 1.266}
      - {center: [10.216, 39.9], radius: 2.175}
      - {center: [46.354, 31.482], radius: 1.098}
      - {center: [40.955, 28.448], radius: 1.105}
      - {center: [22.972, 41.26], radius: 1.204}
      - {center: [32.577, 39.957], radius: 1.237}
      - {center: [29.92, 11.547], radius: 2.22}
      - {center: [32.123, 32.749], radius: 1.517}
      - {center: [18.081, 27.626], radius: 1.072}
      - {center: [9.675, 31.944], radius: 1.801}
      - {center: [38.174, 33.904], radius: 1.124}
      - {center: [31.34, 23.616], radius: 2.104}
    oracle: {waypoints: [[41.08, 43.734], [31.875, 43.875], [30.125, 42.875], [27.875, 40.125], [27.875, 30.125], [26.375, 27.875], [17.997, 19.688]], planned_length: 39.193, driven_length: 38.6986, optimal_time: 12.8995, step_limit: 78, oracle_steps: 40, min_clearance: 2.3982, buffer: 1.0}
    metrics: {closest_obstacle: 2.5008, average_visibility: 6.5174, dispersion: 4.8481, characteristic_dimension: 5.6298, tortuosity: 1.1758, score: 0.4807}
  - name: forest-easy-013
    dim: 2
    family: forest
    tier: easy
    step_limit: 135
    start: {position: [23.949, 43.215], heading: -1.435}
    target: {center: [37.921, 14.618], radius: 2.0}
    obstacles:
      - {center: [18.782, 12.824], radius: 1.163}
      - {center: [36.699, 21.289], radius: 1.529}
      - {center: [25.967, 35.148], radius: 2.139}
      - {center: [35.507, 39.992], radius: 2.131}
      - {center: [41.227, 25.156], radius: 1.079}
      - {center: [46.253, 34.591], radius: 1.903}
      - {center: [23.572, 17.587], radius: 1.085}
      - {center: [12.333, 23.572], radius: 2.092}
      - {center: [45.627, 41.987], radius: 2.162}
      - {center: [45.727, 22.225], radius: 1.202}
      - {center: [38.48, 33.14], radius: 1.319}
      - {center: [29.993, 21.27], radius: 1.912}
      - {center: [15.948, 32.788], radius: 2.438}
      - {center: [21.051, 27.214], radius: 1.951}
      - {center: [28.104, 28.046], radius: 1.871}
      - {center: [29.862, 14.869], radius: 1.157}
    oracle: {waypoints: [[23.949, 43.215], [12.625, 36.625], [11.125, 34.625], [10.875, 31.875], [11.875, 29.875], [13.625, 28.125], [15.375, 27.125], [16.875, 25.375], [17.125, 22.375], [14.875, 12.625], [15.625, 10.625], [17.125, 9.375], [18.625, 9.125], [19.875, 9.125], [31.375, 11.375], [37.921, 14.618]], planned_length: 66.2939, driven_length: 67.2849, optimal_time: 22.4283, step_limit: 135, oracle_steps: 71, min_clearance: 2.115, buffer: 1.0}
    metrics: {closest_obstacle: 2.5019, average_visibility: 6.5013, dispersion: 3.2509, characteristic_dimension: 5.3773, tortuosity: 2.0829, score: 0.5198}
  - name: forest-easy-014
    dim: 2
    family: forest
    tier: easy
    step_limit: 83
    start: {position: [6.158, 30.989], heading: -0.246}
    target: {center: [41.512, 33.131], radius: 2.0}
    obstacles:
      - {center: [20.732, 14.947], radius: 1.43}
      - {center: [26.943, 33.594], radius: 1.839}
      - {center: [18.123, 26.515], radius: 2.024}
      - {center: [10.06, 35.092], radius: 1.5}
      - {center: [24.954, 45.83], radius: 2.468}
      - {center: [35.163, 21.651], radius: 1.996}
      - {center: [35.844, 37.747], radius: 2.245}
      - {center: [18.816, 34.485], radius: 1.018}
      - {center: [35.82, 13.287], radius: 1.833}
      - {center: [12.321, 17.065], radius: 1.549}
      - {center: [11.49, 48.369], radius: 1.924}
      - {center: [24.915, 21.03], radius: 1.405}
    oracle: {waypoints: [[6.158, 30.989], [10.375, 30.875], [12.375, 31.625], [15.125, 34.875], [15.875, 36.625], [17.375, 37.875], [19.625, 38.125], [27.625, 38.125], [29.625, 37.125], [33.625, 33.125], [36.875, 32.875], [41.512, 33.131]], planned_length: 40.5288, driven_length: 41.1624, optimal_time: 13.7208, step_limit: 83, oracle_steps: 43, min_clearance: 2.3828, buffer: 1.0}
    metrics: {closest_obstacle: 2.507, average_visibility: 6.4123, dispersion: 4.0122, characteristic_dimension: 5.7548, tortuosity: 1.1443, score: 0.4556}
  - name: forest-easy-015
    dim: 2
    family: forest
    tier: easy
    step_limit: 69
    start: {position: [42.269, 29.885], heading: -2.663}
    target: {center: [15.043, 8.681], radius: 2.0}
    obstacles:
      - {center: [34.612, 28.932], radius: 1.317}
      - {center: [30.83, 4.506], radius: 2.104}
      - {center: [44.002, 14.615], radius: 1.825}
      - {center: [17.718, 13.519], radius: 2.113}
      - {center: [22.498, 28.473], radius: 1.76}
    oracle: {waypoints: [[42.269, 29.885], [19.375, 8.625], [15.043, 8.681]], planned_length: 35.5753, driven_length: 34.0321, optimal_time: 11.344, step_limit: 69, oracle_steps: 35, min_clearance: 2.5117, buffer: 1.0}
    metrics: {closest_obstacle: 2.6008, average_visibility: 6.771, dispersion: 1.4583, characteristic_dimension: 9.6039, tortuosity: 1.0309, score: 0.2889}
  - name: forest-easy-016
    dim: 2
    family: forest
    tier: easy
    step_limit: 66
    start: {position: [16.696, 10.401], heading: 1.216}
    target: {center: [17.147, 43.369], radius: 2.0}
    obstacles:
      - {center: [7.821, 19.062], radius: 2.467}
      - {center: [28.879, 28.75], radius: 2.405}
      - {center: [0.878, 34.221], radius: 1.099}
      - {center: [33.482, 14.176], radius: 1.985}
      - {center: [23.096, 20.436], radius: 1.235}
      - {center: [18.029, 35.955], radius: 1.204}
      - {center: [28.694, 40.505], radius: 2.126}
      - {center: [9.619, 30.335], radius: 1.166}
      - {center: [8.933, 40.507], radius: 1.331}
      - {center: [18.577, 28.138], radius: 2.095}
      - {center: [35.746, 35.77], radius: 1.298}
      - {center: [0.426, 26.017], radius: 1.081}
    oracle: {waypoints: [[16.696, 10.401], [13.875, 28.375], [14.375, 37.375], [17.147, 43.369]], planned_length: 33.8118, driven_length: 32.9299, optimal_time: 10.9766, step_limit: 66, oracle_steps: 34, min_clearance: 2.2906, buffer: 1.0}
    metrics: {closest_obstacle: 2.514, average_visibility: 6.6143, dispersion: 3.8102, characteristic_dimension: 6.1713, tortuosity: 1.0255, score: 0.4167}
  - name: forest-easy-017
    dim: 2
    family: forest
    tier: easy
    step_limit: 78
    start: {position: [39.737, 25.898], heading: -2.849}
    target: {center: [8.05, 23.729], radius: 2.0}
    obstacles:
      - {center: [31.925, 25.291], radius: 1.525}
      - {center: [16.109, 36.068], radius: 1.753}
      - {center: [19.124, 30.478], radius: 1.397}
      - {center: [21.558, 23.812], radius: 1.2}
      - {center: [20.17, 9.427], radius: 1.935}
      - {center: [12.929, 4.293], radius: 2.123}
      - {center: [32.394, 19.104], radius: 1.476}
      - {center: [23.567, 42.921], radius: 2.341}
      - {center: [26.67, 32.994], radius: 2.242}
      - {center: [20.43, 16.591], radius: 1.595}
      - {center: [10.335, 32.029], radius: 1.426}
      - {center: [34.161, 11.283], radius: 2.356}
      - {center: [13.173, 20.763], radius: 1.014}
      - {center: [32.853, 40.78], radius: 1.351}
      - {center: [12.803, 42.883], radius: 2.045}
      - {center: [34.138, 31.25], radius: 1.743}
      - {center: [12.821, 11.503], radius: 1.962}
    oracle: {waypoints: [[39.737, 25.898], [35.375, 17.125], [34.125, 15.875], [32.875, 15.625], [31.125, 15.625], [13.875, 23.875], [8.05, 23.729]], planned_length: 39.5383, driven_length: 38.905, optimal_time: 12.9683, step_limit: 78, oracle_steps: 41, min_clearance: 1.5194, buffer: 0.5}
    metrics: {closest_obstacle: 2.0046, average_visibility: 6.3477, dispersion: 4.5125, characteristic_dimension: 4.3204, tortuosity: 1.2449, score: 0.5284}
  - name: forest-easy-018
    dim: 2
    family: forest
    tier: easy
    step_limit: 71
    start: {position: [23.041, 13.691], heading: 0.807}
    target: {center: [42.028, 44.056], radius: 2.0}
    obstacles:
      - {center: [18.323, 41.846], radius: 1.472}
      - {center: [47.636, 36.839], radius: 1.91}
      - {center: [40.354, 13.623], radius: 2.173}
      - {center: [35.971, 31.03], radius: 2.447}
      - {center: [22.123, 28.492], radius: 2.442}
    oracle: {waypoints: [[23.041, 13.691], [31.875, 34.125], [42.028, 44.056]], planned_length: 36.4642, driven_length: 35.209, optimal_time: 11.7363, step_limit: 71, oracle_steps: 36, min_clearance: 2.6588, buffer: 1.0}
    metrics: {closest_obstacle: 2.5413, average_visibility: 6.7641, dispersion: 1.7279, characteristic_dimension: 9.5413, tortuosity: 1.0182, score: 0.2967}
  - name: forest-easy-019
    dim: 2
    family: forest
    tier: easy
    step_limit: 139
    start: {position: [33.179, 38.432], heading: -2.69}
    target: {center: [8.529, 18.912], radius: 2.0}
    obstacles:
      - {center: [23.057, 5.992], radius: 2.394}
      - {center: [14.139, 15.552], radius: 1.389}
      - {center: [9.116, 30.175], radius: 2.408}
      - {center: [41.403, 19.806], radius: 2.086}
      - {center: [24.616, 28.952], radius: 1.517}
      - {center: [21.09, 39.212], radius: 2.061}
      - {center: [20.316, 18.661], radius: 2.36}
      - {center: [31.593, 31.33], radius: 1.923}
      - {center: [0.548, 34.074], radius: 1.538}
      - {center: [31.526, 21.689], radius: 1.987}
      - {center: [14.744, 35.839], radius: 1.057}
      - {center: [6.002, 37.143], radius: 1.448}
      - {center: [27.077, 14.647], radius: 1.33}
      - {center: [15.492, 46.07], radius: 1.32}
      - {center: [13.639, 23.191], radius: 2.432}
      - {center: [34.377, 15.539], radius: 1.446}
    oracle: {waypoints: [[33.179, 38.432], [45.625, 21.875], [46.125, 19.875], [45.625, 17.625], [44.125, 15.875], [34.875, 11.375], [26.625, 10.625], [13.875, 11.625], [12.375, 11.875], [8.625, 15.375], [8.529, 18.912]], planned_length: 68.9328, driven_length: 69.2065, optimal_time: 23.0688, step_limit: 139, oracle_steps: 74, min_clearance: 2.2393, buffer: 1.0}
    metrics: {closest_obstacle: 2.5029, average_visibility: 6.4753, dispersion: 3.5379, characteristic_dimension: 5.8359, tortuosity: 2.1923, score: 0.5242}
  - name: forest-easy-020
    dim: 2
    family: forest
    tier: easy
    step_limit: 65
    start: {position: [25.71, 11.348], heading: 1.177}
    target: {center: [38.752, 39.459], radius: 2.0}
    obstacles:
      - {center: [42.634, 19.799], radius: 1.86}
      - {center: [35.014, 33.698], radius: 1.845}
      - {center: [19.938, 28.737], radius: 1.386}
      - {center: [33.127, 19.436], radius: 1.916}
      - {center: [21.415, 18.937], radius: 1.37}
      - {center: [21.563, 36.863], radius: 1.728}
      - {center: [44.788, 31.978], radius: 1.027}
      - {center: [13.719, 22.401], radius: 1.54}
      - {center: [20.832, 45.314], radius: 1.844}
      - {center: [43.79, 9.659], radius: 1.702}
    oracle: {waypoints: [[25.71, 11.348], [29.375, 22.125], [38.875, 31.375], [39.375, 33.125], [39.375, 34.875], [38.752, 39.459]], planned_length: 32.8387, driven_length: 32.0922, optimal_time: 10.6974, step_limit: 65, oracle_steps: 33, min_clearance: 2.4635, buffer: 1.0}
    metrics: {closest_obstacle: 2.503, average_visibility: 6.5927, dispersion: 2.9624, characteristic_dimension: 7.4758, tortuosity: 1.0597, score: 0.3791}
  - name: forest-easy-021
    dim: 2
    family: forest
    tier: easy
    step_limit: 91
    start: {position: [40.535, 21.776], heading: 2.766}
    target: {center: [6.295, 17.531], radius: 2.0}
    obstacles:
      - {center: [26.467, 3.055], radius: 2.046}
      - {center: [20.652, 30.093], radius: 1.525}
      - {center: [35.462, 5.677], radius: 2.459}
      - {center: [27.652, 20.364], radius: 1.613}
      - {center: [14.776, 10.903], radius: 2.426}
      - {center: [14.782, 25.546], radius: 2.231}
      - {center: [9.428, 33.99], radius: 2.261}
      - {center: [32.017, 29.844], radius: 1.022}
      - {center: [17.122, 3.588], radius: 1.96}
      - {center: [25.66, 37.062], radius: 2.328}
      - {center: [29.285, 13.501], radius: 1.542}
      - {center: [32.182, 39.059], radius: 1.231}
      - {center: [22.171, 23.075], radius: 1.103}
      - {center: [23.374, 15.386], radius: 1.169}
      - {center: [35.537, 14.86], radius: 1.22}
      - {center: [34.597, 24.078], radius: 1.449}
      - {center: [16.362, 36.304], radius: 1.074}
    oracle: {waypoints: [[40.535, 21.776], [39.125, 13.375], [38.125, 12.125], [37.125, 11.375], [29.625, 9.375], [27.625, 9.625], [21.375, 12.125], [14.125, 17.625], [6.295, 17.531]], planned_length: 44.8091, driven_length: 45.143, optimal_time: 15.0477, step_limit: 91, oracle_steps: 50, min_clearance: 2.1645, buffer: 1.0}
    metrics: {closest_obstacle: 2.5105, average_visibility: 6.4243, dispersion: 4.4972, characteristic_dimension: 5.5098, tortuosity: 1.2987, score: 0.4925}
  - name: forest-easy-022
    dim: 2
    family: forest
    tier: easy
    step_limit: 69
    start: {position: [14.799, 44.072], heading: -2.285}
    target: {center: [5.824, 10.089], radius: 2.0}
    obstacles:
      - {center: [18.955, 35.702], radius: 1.94}
      - {center: [7.448, 39.58], radius: 1.561}
      - {center: [26.964, 35.569], radius: 1.013}
      - {center: [15.948, 10.057], radius: 1.409}
      - {center: [13.227, 17.714], radius: 1.833}
      - {center: [21.531, 27.209], radius: 1.582}
      - {center: [4.118, 19.125], radius: 1.843}
      - {center: [24.487, 19.742], radius: 1.682}
      - {center: [23.381, 9.832], radius: 1.512}
      - {center: [0.357, 43.302], radius: 1.447}
    oracle: {waypoints: [[14.799, 44.072], [8.125, 17.125], [5.824, 10.089]], planned_length: 35.1639, driven_length: 34.1572, optimal_time: 11.3857, step_limit: 69, oracle_steps: 35, min_clearance: 2.4499, buffer: 1.0}
    metrics: {closest_obstacle: 2.5284, average_visibility: 6.6723, dispersion: 3.2535, characteristic_dimension: 5.7146, tortuosity: 1.0004, score: 0.404}
  - name: forest-easy-023
    dim: 2
    family: forest
    tier: easy
    step_limit: 121
    start: {position: [6.852, 22.035], heading: -0.586}
    target: {center: [36.941, 10.186], radius: 2.0}
    obstacles:
      - {center: [16.983, 15.262], radius: 1.339}
      - {center: [39.334, 28.589], radius: 1.006}
      - {center: [17.246, 29.657], radius: 1.535}
      - {center: [26.703, 32.963], radius: 2.32}
      - {center: [9.179, 15.959], radius: 1.635}
      - {center: [15.114, 2.372], radius: 1.765}
      - {center: [15.845, 21.377], radius: 1.297}
      - {center: [26.5, 21.438], radius: 2.227}
      - {center: [11.851, 9.589], radius: 1.186}
      - {center: [35.682, 22.372], radius: 2.184}
      - {center: [21.014, 6.437], radius: 1.299}
      - {center: [7.449, 4.57], radius: 1.012}
      - {center: [32.554, 15.223], radius: 2.319}
      - {center: [24.476, 13.266], radius: 1.168}
      - {center: [32.5, 5.735], radius: 2.349}
    oracle: {waypoints: [[6.852, 22.035], [15.625, 25.375], [29.875, 27.125], [38.375, 32.125], [40.375, 32.125], [41.875, 31.125], [42.875, 29.625], [42.875, 27.625], [36.941, 10.186]], planned_length: 59.6324, driven_length: 60.4802, optimal_time: 20.1601, step_limit: 121, oracle_steps: 63, min_clearance: 2.2281, buffer: 1.0}
    metrics: {closest_obstacle: 2.5137, average_visibility: 6.5045, dispersion: 4.1167, characteristic_dimension: 5.8195, tortuosity: 1.844, score: 0.5205}
  - name: forest-easy-024
    dim: 2
    family: forest
    tier: easy
    step_limit: 59
    start: {position: [5.556, 33.249], heading: 0.162}
    target: {center: [36.106, 38.088], radius: 2.0}
    obstacles:
      - {center: [20.76, 43.767], radius: 1.181}
      - {center: [11.826, 23.646], radius: 1.655}
      - {center: [30.833, 18.698], radius: 1.362}
      - {center: [26.366, 30.201], radius: 1.114}
    oracle: {waypoints: [[5.556, 33.249], [36.106, 38.088]], planned_length: 30.9309, driven_length: 29.4954, optimal_time: 9.8318, step_limit: 59, oracle_steps: 30, min_clearance: 5.1551, buffer: 1.0}
    metrics: {closest_obstacle: 5.1533, average_visibility: 6.9766, dispersion: 0.72, characteristic_dimension: 12.218, tortuosity: 1.0, score: 0.1182}
  - name: forest-easy-025
    dim: 2
    family: forest
    tier: easy
    step_limit: 141
    start: {position: [9.243, 38.891], heading: -0.14}
    target: {center: [39.794, 21.935], radius: 2.0}
    obstacles:
      - {center: [43.117, 33.771], radius: 1.792}
      - {center: [31.17, 31.005], radius: 1.625}
      - {center: [27.156, 44.215], radius: 1.447}
      - {center: [12.376, 29.38], radius: 2.139}
      - {center: [18.541, 26.634], radius: 1.079}
      - {center: [42.19, 40.263], radius: 1.635}
      - {center: [16.849, 43.673], radius: 2.488}
      - {center: [8.196, 19.364], radius: 2.453}
      - {center: [33.958, 24.547], radius: 1.178}
      - {center: [33.654, 37.69], radius: 1.425}
      - {center: [24.798, 8.067], radius: 1.247}
      - {center: [29.368, 12.088], radius: 1.019}
      - {center: [16.308, 13.775], radius: 1.318}
      - {center: [24.659, 37.261], radius: 1.272}
      - {center: [18.514, 34.075], radius: 1.922}
      - {center: [34.0, 17.534], radius: 2.484}
      - {center: [32.914, 47.953], radius: 1.592}
      - {center: [23.634, 29.369], radius: 1.254}
      - {center: [24.273, 22.978], radius: 1.009}
      - {center: [18.16, 20.614], radius: 1.068}
    oracle: {waypoints: [[9.243, 38.891], [7.625, 29.125], [8.125, 27.125], [13.375, 21.125], [12.875, 15.625], [12.375, 14.125], [12.625, 12.125], [13.875, 10.625], [23.375, 4.375], [25.375, 4.125], [27.375, 5.125], [39.125, 15.375], [39.794, 21.935]], planned_length: 68.8149, driven_length: 70.0855, optimal_time: 23.3618, step_limit: 141, oracle_steps: 75, min_clearance: 2.6173, buffer: 1.0}
    metrics: {closest_obstacle: 2.5076, average_visibility: 6.4022, dispersion: 3.8628, characteristic_dimension: 6.2644, tortuosity: 1.9695, score: 0.5161}
  - name: forest-easy-026
    dim: 2
    family: forest
    tier: easy
    step_limit: 145
    start: {position: [42.557, 26.86], heading: 2.501}
    target: {center: [12.278, 39.985], radius: 2.0}
    obstacles:
      - {center: [18.429, 28.129], radius: 1.516}
      - {center: [30.853, 35.921], radius: 1.125}
      - {center: [25.989, 20.069], radius: 2.202}
      - {center: [16.617, 42.119], radius: 1.257}
      - {center: [44.421, 47.135], radius: 1.127}
      - {center: [10.756, 21.299], radius: 2.044}
      - {center: [24.956, 32.328], radius: 2.395}
      - {center: [33.528, 26.364], radius: 2.468}
      - {center: [23.375, 47.024], radius: 1.303}
      - {center: [18.589, 21.263], radius: 1.478}
      - {center: [28.38, 41.131], radius: 1.124}
      - {center: [23.802, 25.946], radius: 1.024}
      - {center: [38.898, 32.511], radius: 2.151}
      - {center: [33.188, 43.946], radius: 1.208}
      - {center: [32.039, 14.184], radius: 2.344}
      - {center: [12.533, 32.68], radius: 2.271}
      - {center: [18.66, 36.826], radius: 1.339}
      - {center: [42.216, 40.341], radius: 1.252}
    oracle: {waypoints: [[42.557, 26.86], [36.125, 11.375], [34.625, 9.875], [32.125, 9.125], [29.875, 9.625], [8.125, 17.375], [6.625, 19.125], [6.125, 20.875], [7.625, 33.625], [8.625, 35.625], [12.278, 39.985]], planned_length: 71.7805, driven_length: 72.1951, optimal_time: 24.065, step_limit: 145, oracle_steps: 77, min_clearance: 2.323, buffer: 1.0}
    metrics: {closest_obstacle: 2.5071, average_visibility: 6.6218, dispersion: 2.7474, characteristic_dimension: 8.7145, tortuosity: 2.1751, score: 0.447}
  - name: forest-easy-027
    dim: 2
    family: forest
    tier: easy
    step_limit: 65
    start: {position: [12.025, 13.316], heading: 1.346}
    target: {center: [28.359, 39.239], radius: 2.0}
    obstacles:
      - {center: [8.265, 42.34], radius: 1.985}
      - {center: [23.981, 37.422], radius: 1.696}
      - {center: [20.397, 23.925], radius: 2.093}
      - {center: [27.773, 10.446], radius: 2.25}
      - {center: [2.406, 30.41], radius: 1.372}
    oracle: {waypoints: [[12.025, 13.316], [16.125, 26.125], [22.875, 33.125], [24.875, 33.125], [26.375, 33.875], [28.375, 35.875], [28.359, 39.239]], planned_length: 33.043, driven_length: 32.3577, optimal_time: 10.7859, step_limit: 65, oracle_steps: 34, min_clearance: 1.9594, buffer: 1.0}
    metrics: {closest_obstacle: 2.5059, average_visibility: 6.644, dispersion: 1.8806, characteristic_dimension: 9.5072, tortuosity: 1.0784, score: 0.3168}
  - name: forest-easy-028
    dim: 2
    family: forest
    tier: easy
    step_limit: 61
    start: {position: [28.55, 18.186], heading: 0.945}
    target: {center: [43.87, 44.108], radius: 2.0}
    obstacles:
      - {center: [18.784, 30.658], radius: 2.258}
      - {center: [44.904, 31.733], radius: 1.252}
      - {center: [31.336, 26.175], radius: 1.929}
      - {center: [43.293, 18.22], radius: 1.367}
      - {center: [31.582, 36.085], radius: 1.439}
      - {center: [21.749, 43.318], radius: 2.084}
      - {center: [49.47, 14.722], radius: 1.01}
      - {center: [36.575, 41.473], radius: 1.264}
      - {center: [47.559, 38.375], radius: 1.373}
      - {center: [29.574, 48.563], radius: 1.97}
      - {center: [41.033, 25.262], radius: 1.3}
    oracle: {waypoints: [[28.55, 18.186], [34.625, 23.125], [41.375, 33.125], [43.87, 44.108]], planned_length: 31.1571, driven_length: 30.1443, optimal_time: 10.0481, step_limit: 61, oracle_steps: 31, min_clearance: 2.3848, buffer: 1.0}
    metrics: {closest_obstacle: 2.5037, average_visibility: 6.551, dispersion: 4.1905, characteristic_dimension: 6.6066, tortuosity: 1.0348, score: 0.4222}
  - name: forest-easy-029
    dim: 2
    family: forest
    tier: easy
    step_limit: 74
    start: {position: [7.009, 8.722], heading: 0.485}
    target: {center: [41.65, 12.396], radius: 2.0}
    obstacles:
      - {center: [29.004, 17.576], radius: 2.274}
      - {center: [14.278, 9.475], radius: 1.48}
      - {center: [18.067, 27.026], radius: 1.624}
      - {center: [37.845, 17.395], radius: 1.427}
      - {center: [33.547, 31.247], radius: 1.195}
      - {center: [15.966, 18.492], radius: 1.745}
      - {center: [26.054, 28.953], radius: 1.832}
      - {center: [27.099, 6.034], radius: 1.413}
      - {center: [38.824, 6.831], radius: 1.868}
      - {center: [12.371, 0.271], radius: 1.522}
      - {center: [21.086, 12.935], radius: 1.268}
    oracle: {waypoints: [[7.009, 8.722], [13.375, 5.375], [15.875, 5.625], [32.125, 12.375], [41.65, 12.396]], planned_length: 36.8259, driven_length: 36.57, optimal_time: 12.19, step_limit: 74, oracle_steps: 39, min_clearance: 2.4614, buffer: 1.0}
    metrics: {closest_obstacle: 2.51, average_visibility: 6.4735, dispersion: 4.6577, characteristic_dimension: 6.527, tortuosity: 1.0571, score: 0.4414}
  - name: forest-easy-030
    dim: 2
    family: forest
    tier: easy
    step_limit: 78
    start: {position: [16.876, 39.997], heading: -1.315}
    target: {center: [26.386, 5.808], radius: 2.0}
    obstacles:
      - {center: [18.64, 34.341], radius: 1.827}
      - {center: [30.199, 21.948], radius: 2.373}
      - {center: [36.648, 14.041], radius: 1.443}
      - {center: [5.782, 32.156], radius: 1.03}
      - {center: [32.347, 39.782], radius: 1.367}
      - {center: [13.385, 18.085], radius: 1.47}
      - {center: [2.512, 17.293], radius: 2.303}
      - {center: [7.224, 9.556], radius: 1.863}
      - {center: [17.859, 25.538], radius: 1.592}
      - {center: [27.189, 10.374], radius: 1.229}
      - {center: [41.452, 22.027], radius: 1.865}
      - {center: [24.726, 29.202], radius: 1.605}
      - {center: [18.314, 7.452], radius: 1.225}
    oracle: {waypoints: [[16.876, 39.997], [14.375, 35.625], [13.625, 24.625], [14.625, 22.875], [23.375, 12.125], [23.375, 9.375], [24.125, 8.125], [26.386, 5.808]], planned_length: 39.3839, driven_length: 38.9482, optimal_time: 12.9827, step_limit: 78, oracle_steps: 42, min_clearance: 1.9579, buffer: 1.0}
    metrics: {closest_obstacle: 2.5129, average_visibility: 6.5185, dispersion: 3.4465, characteristic_dimension: 5.8258, tortuosity: 1.1098, score: 0.4315}
  - name: forest-easy-031
    dim: 2
    family: forest
    tier: easy
    step_limit: 80
    start: {position: [8.95, 35.278], heading: -0.961}
    target: {center: [39.367, 16.282], radius: 2.0}
    obstacles:
      - {center: [13.499, 15.713], radius: 2.201}
      - {center: [11.854, 28.827], radius: 1.889}
      - {center: [19.885, 24.778], radius: 1.054}
      - {center: [14.692, 8.975], radius: 1.255}
      - {center: [25.581, 4.06], radius: 1.093}
      - {center: [41.952, 32.349], radius: 1.641}
      - {center: [7.563, 22.265], radius: 1.281}
      - {center: [20.783, 34.747], radius: 1.746}
      - {center: [30.433, 27.845], radius: 1.539}
      - {center: [36.731, 37.28], radius: 1.869}
      - {center: [26.847, 43.316], radius: 1.856}
      - {center: [19.67, 14.305], radius: 1.049}
      - {center: [28.223, 11.595], radius: 1.04}
      - {center: [31.87, 18.597], radius: 1.139}
      - {center: [28.006, 33.699], radius: 1.087}
      - {center: [19.241, 44.115], radius: 1.353}
      - {center: [38.056, 21.628], radius: 2.425}
      - {center: [6.052, 14.314], radius: 2.051}
    oracle: {waypoints: [[8.95, 35.278], [14.625, 32.375], [22.125, 27.625], [28.125, 20.875], [28.125, 17.625], [29.125, 16.125], [30.375, 15.125], [32.125, 14.875], [39.367, 16.282]], planned_length: 40.082, driven_length: 39.8691, optimal_time: 13.2897, step_limit: 80, oracle_steps: 42, min_clearance: 1.9711, buffer: 1.0}
    metrics: {closest_obstacle: 2.5066, average_visibility: 6.4855, dispersion: 4.284, characteristic_dimension: 5.7978, tortuosity: 1.1177, score: 0.4554}
  - name: forest-easy-032
    dim: 2
    family: forest
    tier: easy
    step_limit: 65
    start: {position: [31.826, 6.163], heading: 1.374}
    target: {center: [36.504, 36.647], radius: 2.0}
    obstacles:
      - {center: [31.259, 26.41], radius: 2.257}
      - {center: [49.077, 14.93], radius: 2.212}
      - {center: [19.054, 32.228], radius: 1.292}
      - {center: [34.248, 12.519], radius: 2.411}
      - {center: [14.216, 16.626], radius: 2.255}
    oracle: {waypoints: [[31.826, 6.163], [29.375, 11.125], [29.125, 13.125], [30.125, 15.375], [36.625, 25.875], [36.504, 36.647]], planned_length: 33.1339, driven_length: 32.2239, optimal_time: 10.7413, step_limit: 65, oracle_steps: 34, min_clearance: 2.4295, buffer: 1.0}
    metrics: {closest_obstacle: 2.5178, average_visibility: 6.5685, dispersion: 2.209, characteristic_dimension: 9.5178, tortuosity: 1.0744, score: 0.3259}
  - name: forest-easy-033
    dim: 2
    family: forest
    tier: easy
    step_limit: 65
    start: {position: [33.037, 41.083], heading: -2.956}
    target: {center: [6.41, 25.797], radius: 2.0}
    obstacles:
      - {center: [12.662, 23.309], radius: 2.026}
      - {center: [19.548, 49.388], radius: 2.171}
      - {center: [20.48, 11.102], radius: 1.145}
      - {center: [4.41, 36.832], radius: 1.694}
      - {center: [34.411, 20.244], radius: 2.319}
      - {center: [18.257, 33.299], radius: 2.35}
      - {center: [22.021, 25.622], radius: 1.015}
      - {center: [25.484, 18.753], radius: 2.07}
      - {center: [12.087, 41.262], radius: 1.825}
      - {center: [5.816, 48.199], radius: 1.117}
      - {center: [31.665, 28.187], radius: 1.176}
      - {center: [26.421, 36.759], radius: 1.436}
    oracle: {waypoints: [[33.037, 41.083], [24.875, 40.625], [15.875, 37.625], [14.625, 36.625], [6.41, 25.797]], planned_length: 32.8541, driven_length: 32.1218, optimal_time: 10.7073, step_limit: 65, oracle_steps: 33, min_clearance: 2.2005, buffer: 1.0}
    metrics: {closest_obstacle: 2.5082, average_visibility: 6.5521, dispersion: 3.4135, characteristic_dimension: 6.0204, tortuosity: 1.0701, score: 0.4197}
  - name: forest-easy-034
    dim: 2
    family: forest
    tier: easy
    step_limit: 108
    start: {position: [34.085, 41.382], heading: -2.67}
    target: {center: [13.539, 12.942], radius: 2.0}
    obstacles:
      - {center: [32.259, 34.96], radius: 1.231}
      - {center: [25.466, 29.384], radius: 1.3}
      - {center: [18.928, 25.709], radius: 1.27}
      - {center: [27.082, 19.09], radius: 1.723}
      - {center: [19.53, 35.074], radius: 2.361}
      - {center: [19.134, 46.272], radius: 2.182}
      - {center: [37.161, 26.635], radius: 1.586}
      - {center: [10.547, 34.398], radius: 1.105}
      - {center: [35.568, 12.572], radius: 2.199}
      - {center: [15.79, 17.522], radius: 2.071}
      - {center: [26.306, 12.645], radius: 1.073}
      - {center: [10.682, 23.793], radius: 1.227}
      - {center: [2.445, 25.203], radius: 1.239}
      - {center: [25.37, 41.166], radius: 1.579}
      - {center: [13.128, 40.863], radius: 2.495}
      - {center: [7.564, 28.868], radius: 1.377}
      - {center: [46.038, 25.955], radius: 2.15}
      - {center: [13.508, 28.979], radius: 1.468}
      - {center: [30.713, 26.388], radius: 1.335}
    oracle: {waypoints: [[34.085, 41.382], [41.375, 27.625], [41.125, 25.125], [39.875, 23.375], [30.125, 13.875], [29.875, 11.375], [28.875, 10.125], [28.125, 9.375], [25.875, 8.875], [13.539, 12.942]], planned_length: 54.3131, driven_length: 53.8923, optimal_time: 17.9641, step_limit: 108, oracle_steps: 59, min_clearance: 1.9482, buffer: 1.0}
    metrics: {closest_obstacle: 2.5074, average_visibility: 6.5054, dispersion: 3.5342, characteristic_dimension: 5.2078, tortuosity: 1.548, score: 0.4965}
  - name: forest-easy-035
    dim: 2
    family: forest
    tier: easy
    step_limit: 116
    start: {position: [41.687, 30.066], heading: -2.424}
    target: {center: [7.197, 23.062], radius: 2.0}
    obstacles:
      - {center: [26.646, 33.583], radius: 2.173}
      - {center: [32.194, 17.099], radius: 1.436}
      - {center: [20.921, 17.935], radius: 1.786}
      - {center: [14.125, 17.175], radius: 1.144}
      - {center: [33.255, 29.547], radius: 1.331}
      - {center: [20.39, 28.843], radius: 1.161}
      - {center: [28.251, 47.465], radius: 2.324}
      - {center: [18.472, 42.127], radius: 1.32}
      - {center: [7.984, 33.573], radius: 1.968}
      - {center: [33.609, 36.857], radius: 1.705}
      - {center: [15.274, 24.348], radius: 1.691}
      - {center: [29.243, 7.276], radius: 2.213}
      - {center: [20.283, 34.906], radius: 1.103}
      - {center: [26.391, 24.174], radius: 1.381}
      - {center: [16.999, 10.272], radius: 2.277}
      - {center: [39.835, 11.453], radius: 1.011}
      - {center: [9.445, 43.905], radius: 1.638}
      - {center: [35.007, 22.532], radius: 1.412}
    oracle: {waypoints: [[41.687, 30.066], [37.125, 39.375], [35.875, 40.625], [33.875, 41.125], [22.375, 43.875], [20.375, 45.625], [18.125, 46.125], [16.125, 45.375], [12.625, 40.875], [12.625, 32.875], [11.875, 31.125], [7.197, 23.062]], planned_length: 58.0453, driven_length: 57.6475, optimal_time: 19.2158, step_limit: 116, oracle_steps: 63, min_clearance: 2.0798, buffer: 1.0}
    metrics: {closest_obstacle: 2.5002, average_visibility: 6.4476, dispersion: 3.7949, characteristic_dimension: 6.5531, tortuosity: 1.6493, score: 0.4884}
  - name: forest-easy-036
    dim: 2
    family: forest
    tier: easy
    step_limit: 64
    start: {position: [5.924, 42.852], heading: -0.885}
    target: {center: [30.197, 22.257], radius: 2.0}
    obstacles:
      - {center: [10.728, 35.85], radius: 1.009}
      - {center: [10.786, 12.568], radius: 2.262}
      - {center: [32.628, 28.699], radius: 1.199}
      - {center: [19.177, 48.283], radius: 1.978}
      - {center: [7.063, 27.317], radius: 2.43}
      - {center: [34.621, 40.332], radius: 2.471}
      - {center: [22.193, 16.735], radius: 1.184}
      - {center: [21.517, 34.121], radius: 1.648}
      - {center: [14.844, 21.762], radius: 1.087}
      - {center: [26.361, 41.103], radius: 1.02}
    oracle: {waypoints: [[5.924, 42.852], [13.375, 38.375], [18.375, 31.375], [28.125, 22.375], [30.197, 22.257]], planned_length: 32.6391, driven_length: 31.8981, optimal_time: 10.6327, step_limit: 64, oracle_steps: 33, min_clearance: 2.7687, buffer: 1.0}
    metrics: {closest_obstacle: 2.5012, average_visibility: 6.754, dispersion: 2.1818, characteristic_dimension: 8.7853, tortuosity: 1.0253, score: 0.3249}
  - name: forest-easy-037
    dim: 2
    family: forest
    tier: easy
    step_limit: 66
    start: {position: [28.556, 44.084], heading: -1.951}
    target: {center: [18.326, 15.385], radius: 2.0}
    obstacles:
      - {center: [34.188, 15.997], radius: 1.179}
      - {center: [29.941, 24.251], radius: 2.414}
      - {center: [35.984, 33.282], radius: 1.481}
      - {center: [43.103, 32.216], radius: 1.076}
      - {center: [7.007, 23.695], radius: 1.094}
      - {center: [18.545, 21.39], radius: 1.697}
      - {center: [25.321, 15.716], radius: 1.435}
      - {center: [5.549, 36.675], radius: 2.425}
      - {center: [25.743, 33.695], radius: 1.693}
      - {center: [40.848, 21.272], radius: 2.394}
      - {center: [14.893, 33.758], radius: 2.182}
      - {center: [12.451, 44.757], radius: 1.765}
    oracle: {waypoints: [[28.556, 44.084], [21.375, 35.125], [22.875, 20.625], [21.875, 18.625], [18.326, 15.385]], planned_length: 33.1007, driven_length: 32.7021, optimal_time: 10.9007, step_limit: 66, oracle_steps: 34, min_clearance: 2.292, buffer: 1.0}
    metrics: {closest_obstacle: 2.5055, average_visibility: 6.5053, dispersion: 3.8955, characteristic_dimension: 5.777, tortuosity: 1.0864, score: 0.4404}
  - name: forest-easy-038
    dim: 2
    family: forest
    tier: easy
    step_limit: 118
    start: {position: [31.229, 31.611], heading: -2.274}
    target: {center: [8.793, 9.665], radius: 2.0}
    obstacles:
      - {center: [28.003, 23.027], radius: 1.512}
      - {center: [16.736, 17.701], radius: 2.383}
      - {center: [9.783, 18.38], radius: 1.101}
      - {center: [0.848, 27.592], radius: 1.975}
      - {center: [12.125, 39.463], radius: 1.567}
      - {center: [11.984, 26.612], radius: 1.888}
      - {center: [37.257, 16.333], radius: 1.041}
      - {center: [6.434, 34.069], radius: 2.288}
      - {center: [16.708, 8.318], radius: 1.451}
      - {center: [20.056, 28.106], radius: 1.858}
      - {center: [31.976, 14.091], radius: 1.168}
      - {center: [23.461, 16.067], radius: 1.265}
      - {center: [5.072, 22.797], radius: 1.146}
      - {center: [34.663, 21.72], radius: 1.18}
      - {center: [22.199, 0.022], radius: 2.394}
      - {center: [20.486, 36.181], radius: 2.376}
      - {center: [26.86, 10.91], radius: 1.612}
      - {center: [36.114, 10.751], radius: 1.058}
    oracle: {waypoints: [[31.229, 31.611], [38.125, 23.375], [40.875, 16.875], [40.875, 15.375], [39.375, 8.875], [38.125, 7.625], [36.375, 7.125], [17.125, 4.375], [16.625, 4.125], [14.625, 4.875], [8.793, 9.665]], planned_length: 59.2456, driven_length: 58.832, optimal_time: 19.6107, step_limit: 118, oracle_steps: 63, min_clearance: 2.3469, buffer: 1.0}
    metrics: {closest_obstacle: 2.5008, average_visibility: 6.5144, dispersion: 3.6807, characteristic_dimension: 6.4314, tortuosity: 1.8877, score: 0.5012}
  - name: forest-easy-039
    dim: 2
    family: forest
    tier: easy
    step_limit: 144
    start: {position: [10.685, 34.356], heading: 0.024}
    target: {center: [41.751, 27.462], radius: 2.0}
    obstacles:
      - {center: [14.439, 26.845], radius: 1.137}
      - {center: [22.011, 40.277], radius: 2.406}
      - {center: [28.255, 19.297], radius: 1.425}
      - {center: [40.164, 34.613], radius: 2.48}
      - {center: [30.304, 49.076], radius: 1.986}
      - {center: [36.658, 27.092], radius: 1.629}
      - {center: [34.697, 10.538], radius: 2.458}
      - {center: [40.136, 43.606], radius: 1.608}
      - {center: [19.006, 32.169], radius: 2.292}
      - {center: [26.476, 30.525], radius: 1.272}
      - {center: [10.843, 15.982], radius: 1.376}
      - {center: [26.164, 11.289], radius: 2.112}
      - {center: [19.222, 13.565], radius: 1.873}
      - {center: [21.865, 48.634], radius: 2.063}
      - {center: [35.534, 20.507], radius: 2.003}
      - {center: [28.236, 35.824], radius: 1.086}
      - {center: [19.73, 22.91], radius: 2.14}
      - {center: [33.814, 40.776], radius: 2.317}
    oracle: {waypoints: [[10.685, 34.356], [10.625, 26.125], [14.875, 16.625], [14.625, 13.125], [15.625, 10.875], [21.375, 5.875], [35.125, 5.375], [37.375, 6.125], [41.875, 10.875], [41.751, 27.462]], planned_length: 71.4909, driven_length: 71.8927, optimal_time: 23.9642, step_limit: 144, oracle_steps: 77, min_clearance: 2.1722, buffer: 1.0}
    metrics: {closest_obstacle: 2.508, average_visibility: 6.5252, dispersion: 4.0279, characteristic_dimension: 5.5675, tortuosity: 2.2466, score: 0.5419}
  - name: forest-easy-040
    dim: 2
    family: forest
    tier: easy
    step_limit: 67
    start: {position: [26.663, 44.872], heading: -1.61}
    target: {center: [23.982, 10.324], radius: 2.0}
    obstacles:
      - {center: [5.365, 26.902], radius: 1.148}
      - {center: [21.288, 25.652], radius: 1.959}
      - {center: [31.811, 39.49], radius: 2.295}
      - {center: [44.96, 32.54], radius: 1.053}
      - {center: [12.32, 40.033], radius: 1.178}
    oracle: {waypoints: [[26.663, 44.872], [25.875, 24.625], [23.982, 10.324]], planned_length: 34.6881, driven_length: 33.4926, optimal_time: 11.1642, step_limit: 67, oracle_steps: 34, min_clearance: 2.6652, buffer: 1.0}
    metrics: {closest_obstacle: 2.6647, average_visibility: 6.753, dispersion: 1.7143, characteristic_dimension: 9.6688, tortuosity: 1.001, score: 0.2865}
  - name: forest-easy-041
    dim: 2
    family: forest
    tier: easy
    step_limit: 63
    start: {position: [6.353, 42.644], heading: -0.4}
    target: {center: [35.999, 29.686], radius: 2.0}
    obstacles:
      - {center: [33.729, 49.837], radius: 2.325}
      - {center: [18.371, 27.044], radius: 1.753}
      - {center: [27.963, 35.607], radius: 1.022}
      - {center: [6.962, 20.768], radius: 1.91}
      - {center: [28.67, 21.218], radius: 1.848}
    oracle: {waypoints: [[6.353, 42.644], [31.875, 29.625], [35.999, 29.686]], planned_length: 32.7752, driven_length: 31.358, optimal_time: 10.4527, step_limit: 63, oracle_steps: 32, min_clearance: 2.5619, buffer: 1.0}
    metrics: {closest_obstacle: 2.5306, average_visibility: 6.9146, dispersion: 0.9474, characteristic_dimension: 9.5384, tortuosity: 1.013, score: 0.2723}
  - name: forest-easy-042
    dim: 2
    family: forest
    tier: easy
    step_limit: 61
    start: {position: [6.269, 6.793], heading: 1.747}
    target: {center: [15.643, 37.14], radius: 2.0}
    obstacles:
      - {center: [1.003, 28.675], radius: 2.496}
      - {center: [16.465, 27.504], radius: 2.287}
      - {center: [30.487, 23.52], radius: 2.165}
      - {center: [23.686, 11.941], radius: 1.73}
    oracle: {waypoints: [[6.269, 6.793], [12.125, 29.875], [15.643, 37.14]], planned_length: 31.8852, driven_length: 30.1953, optimal_time: 10.0651, step_limit: 61, oracle_steps: 31, min_clearance: 2.3645, buffer: 1.0}
    metrics: {closest_obstacle: 2.5036, average_visibility: 6.8183, dispersion: 1.2403, characteristic_dimension: 9.5292, tortuosity: 1.0039, score: 0.2818}
  - name: forest-easy-043
    dim: 2
    family: forest
    tier: easy
    step_limit: 89
    start: {position: [8.063, 14.492], heading: 0.43}
    target: {center: [41.681, 18.389], radius: 2.0}
    obstacles:
      - {center: [32.542, 8.215], radius: 1.925}
      - {center: [30.877, 31.949], radius: 1.306}
      - {center: [19.416, 18.965], radius: 1.276}
      - {center: [31.552, 23.109], radius: 1.078}
      - {center: [26.381, 10.012], radius: 1.164}
      - {center: [38.33, 4.35], radius: 1.214}
      - {center: [12.394, 32.936], radius: 2.136}
      - {center: [23.382, 32.089], radius: 1.175}
      - {center: [11.686, 23.385], radius: 1.551}
      - {center: [20.157, 25.404], radius: 1.25}
      - {center: [37.501, 20.378], radius: 1.362}
      - {center: [14.011, 2.786], radius: 1.885}
      - {center: [18.478, 10.421], radius: 2.087}
      - {center: [39.491, 14.383], radius: 1.064}
      - {center: [38.401, 28.622], radius: 1.41}
      - {center: [28.83, 16.372], radius: 2.253}
    oracle: {waypoints: [[8.063, 14.492], [20.375, 15.125], [22.125, 16.125], [29.125, 25.875], [30.375, 26.625], [32.125, 26.875], [39.875, 23.625], [41.625, 21.375], [41.681, 18.389]], planned_length: 43.8128, driven_length: 44.1042, optimal_time: 14.7014, step_limit: 89, oracle_steps: 46, min_clearance: 2.1792, buffer: 1.0}
    metrics: {closest_obstacle: 2.5054, average_visibility: 6.3623, dispersion: 5.0169, characteristic_dimension: 5.3169, tortuosity: 1.2946, score: 0.5105}
  - name: forest-easy-044
    dim: 2
    family: forest
    tier: easy
    step_limit: 72
    start: {position: [8.702, 7.234], heading: 0.757}
    target: {center: [37.881, 26.996], radius: 2.0}
    obstacles:
      - {center: [13.903, 22.836], radius: 2.338}
      - {center: [25.952, 16.076], radius: 1.197}
      - {center: [29.287, 33.061], radius: 1.033}
      - {center: [38.394, 6.07], radius: 1.138}
      - {center: [21.85, 29.023], radius: 2.423}
      - {center: [14.002, 12.413], radius: 1.168}
      - {center: [20.901, 0.888], radius: 1.897}
      - {center: [43.069, 15.294], radius: 2.188}
      - {center: [29.934, 6.9], radius: 2.421}
      - {center: [33.829, 20.596], radius: 1.208}
      - {center: [3.24, 24.221], radius: 2.326}
    oracle: {waypoints: [[8.702, 7.234], [15.625, 8.875], [22.125, 15.125], [22.375, 17.625], [24.375, 19.875], [37.881, 26.996]], planned_length: 36.9233, driven_length: 35.9978, optimal_time: 11.9993, step_limit: 72, oracle_steps: 38, min_clearance: 1.893, buffer: 1.0}
    metrics: {closest_obstacle: 2.5068, average_visibility: 6.6979, dispersion: 2.4564, characteristic_dimension: 9.5083, tortuosity: 1.0477, score: 0.3242}
  - name: forest-easy-045
    dim: 2
    family: forest
    tier: easy
    step_limit: 136
    start: {position: [27.301, 8.484], heading: 2.414}
    target: {center: [6.754, 34.499], radius: 2.0}
    obstacles:
      - {center: [6.62, 18.922], radius: 1.267}
      - {center: [33.552, 27.014], radius: 1.602}
      - {center: [11.708, 14.988], radius: 2.051}
      - {center: [25.37, 33.897], radius: 1.368}
      - {center: [26.773, 23.131], radius: 2.161}
      - {center: [18.358, 21.258], radius: 1.341}
      - {center: [4.171, 5.849], radius: 1.124}
      - {center: [16.578, 33.502], radius: 2.167}
      - {center: [18.239, 12.821], radius: 1.245}
      - {center: [20.764, 41.246], radius: 1.453}
      - {center: [11.9, 23.94], radius: 1.166}
      - {center: [30.768, 16.523], radius: 1.221}
      - {center: [14.086, 6.516], radius: 1.799}
      - {center: [1.256, 25.393], radius: 1.808}
      - {center: [24.092, 14.663], radius: 1.817}
      - {center: [30.629, 35.704], radius: 1.184}
      - {center: [39.946, 23.685], radius: 2.15}
      - {center: [9.037, 28.758], radius: 1.222}
    oracle: {waypoints: [[27.301, 8.484], [43.625, 20.625], [44.625, 22.625], [44.625, 24.875], [43.625, 26.625], [38.875, 31.125], [28.125, 31.125], [26.875, 30.125], [16.125, 28.625], [14.125, 29.375], [8.125, 34.375], [6.754, 34.499]], planned_length: 67.9165, driven_length: 67.687, optimal_time: 22.5623, step_limit: 136, oracle_steps: 73, min_clearance: 1.9954, buffer: 1.0}
    metrics: {closest_obstacle: 2.5009, average_visibility: 6.4565, dispersion: 4.4176, characteristic_dimension: 5.7427, tortuosity: 2.0487, score: 0.5421}
  - name: forest-easy-046
    dim: 2
    family: forest
    tier: easy
    step_limit: 65
    start: {position: [44.153, 23.866], heading: 2.749}
    target: {center: [15.99, 42.28], radius: 2.0}
    obstacles:
      - {center: [20.829, 27.357], radius: 1.738}
      - {center: [31.628, 38.462], radius: 2.486}
      - {center: [35.272, 24.023], radius: 1.817}
      - {center: [44.112, 35.945], radius: 1.494}
    oracle: {waypoints: [[44.153, 23.866], [15.99, 42.28]], planned_length: 33.6486, driven_length: 32.4603, optimal_time: 10.8201, step_limit: 65, oracle_steps: 33, min_clearance: 2.9564, buffer: 1.0}
    metrics: {closest_obstacle: 2.8763, average_visibility: 6.7469, dispersion: 1.8824, characteristic_dimension: 9.927, tortuosity: 1.0, score: 0.2783}
  - name: forest-easy-047
    dim: 2
    family: forest
    tier: easy
    step_limit: 67
    start: {position: [6.57, 10.0], heading: 0.674}
    target: {center: [33.043, 33.293], radius: 2.0}
    obstacles:
      - {center: [39.84, 18.691], radius: 2.474}
      - {center: [5.396, 23.764], radius: 1.936}
      - {center: [18.913, 26.321], radius: 1.512}
      - {center: [15.235, 13.293], radius: 1.337}
    oracle: {waypoints: [[6.57, 10.0], [14.125, 17.625], [22.375, 23.875], [33.043, 33.293]], planned_length: 35.3145, driven_length: 33.4924, optimal_time: 11.1641, step_limit: 67, oracle_steps: 34, min_clearance: 2.6101, buffer: 1.0}
    metrics: {closest_obstacle: 2.5006, average_visibility: 6.7898, dispersion: 1.6923, characteristic_dimension: 9.5006, tortuosity: 1.0015, score: 0.294}
  - name: forest-easy-048
    dim: 2
    family: forest
    tier: easy
    step_limit: 107
    start: {position: [38.398, 38.859], heading: -2.021}
    target: {center: [25.691, 5.295], radius: 2.0}
    obstacles:
      - {center: [43.822, 19.78], radius: 2.459}
      - {center: [27.139, 15.233], radius: 2.085}
      - {center: [12.238, 18.304], radius: 1.85}
      - {center: [37.188, 23.224], radius: 1.888}
      - {center: [43.715, 5.086], radius: 2.135}
      - {center: [42.213, 29.879], radius: 2.397}
      - {center: [12.555, 26.801], radius: 1.81}
      - {center: [27.714, 37.264], radius: 1.58}
      - {center: [37.479, 14.998], radius: 1.683}
      - {center: [46.202, 11.104], radius: 1.08}
      - {center: [25.821, 23.765], radius: 1.673}
      - {center: [20.51, 19.008], radius: 1.15}
      - {center: [32.216, 9.508], radius: 2.189}
      - {center: [18.711, 31.083], radius: 1.32}
      - {center: [18.076, 39.999], radius: 2.436}
      - {center: [31.31, 28.937], radius: 2.052}
      - {center: [19.664, 9.739], radius: 2.058}
    oracle: {waypoints: [[38.398, 38.859], [28.125, 32.375], [17.125, 20.875], [15.625, 12.125], [14.875, 9.875], [15.375, 7.875], [16.625, 6.125], [18.625, 5.125], [25.691, 5.295]], planned_length: 52.8275, driven_length: 53.1543, optimal_time: 17.7181, step_limit: 107, oracle_steps: 55, min_clearance: 2.0022, buffer: 1.0}
    metrics: {closest_obstacle: 2.5025, average_visibility: 6.3454, dispersion: 4.6948, characteristic_dimension: 5.3603, tortuosity: 1.472, score: 0.5208}
  - name: forest-easy-049
    dim: 2
    family: forest
    tier: easy
    step_limit: 63
    start: {position: [5.96, 38.805], heading: -0.82}
    target: {center: [16.749, 8.471], radius: 2.0}
    obstacles:
      - {center: [11.542, 18.663], radius: 1.139}
      - {center: [29.956, 18.856], radius: 2.208}
      - {center: [14.983, 31.703], radius: 1.899}
      - {center: [21.469, 22.803], radius: 1.966}
      - {center: [3.543, 19.388], radius: 2.064}
      - {center: [6.152, 11.143], radius: 1.347}
      - {center: [3.906, 30.88], radius: 2.361}
      - {center: [20.87, 38.901], radius: 1.987}
      - {center: [28.327, 32.989], radius: 1.938}
    oracle: {waypoints: [[5.96, 38.805], [16.625, 16.625], [16.749, 8.471]], planned_length: 32.7658, driven_length: 31.197, optimal_time: 10.399, step_limit: 63, oracle_steps: 32, min_clearance: 2.4754, buffer: 1.0}
    metrics: {closest_obstacle: 2.5589, average_visibility: 6.6407, dispersion: 3.2632, characteristic_dimension: 6.901, tortuosity: 1.0177, score: 0.3859}
