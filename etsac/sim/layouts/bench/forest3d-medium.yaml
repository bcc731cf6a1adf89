layouts:
  - name: forest3d-medium-000
    dim: 3
    family: forest3d
    tier: medium
    step_limit: 66
    start: {position: [17.225, 29.076, 11.27], heading: -1.138, pitch: 0.0}
    target: {center: [43.313, 8.317, 12.21], radius: 2.0}
    obstacles:
      - {center: [21.858, 12.337, 2.347], radius: 1.678}
      - {center: [25.576, 19.384, 0.032], radius: 1.928}
      - {center: [45.059, 23.941, 11.868], radius: 2.938}
      - {center: [20.544, 23.799, 18.617], radius: 2.16}
      - {center: [33.746, 33.974, 17.542], radius: 2.554}
      - {center: [23.372, 15.722, 10.902], radius: 2.28}
      - {center: [40.106, 16.133, 18.331], radius: 1.767}
      - {center: [26.576, 6.805, 17.065], radius: 1.933}
      - {center: [35.173, 13.249, 9.724], radius: 2.168}
      - {center: [22.672, 3.101, 7.58], radius: 2.508}
      - {center: [36.961, 4.268, 19.489], radius: 2.633}
      - {center: [26.3, 29.941, 13.911], radius: 1.911}
      - {center: [36.178, 21.289, 5.65], radius: 2.128}
      - {center: [21.943, 14.873, 21.713], radius: 1.731}
      - {center: [22.322, 27.535, 6.957], radius: 1.643}
      - {center: [39.399, 23.748, 21.477], radius: 1.798}
      - {center: [32.596, 14.419, 24.318], radius: 2.059}
      - {center: [30.995, 23.881, 21.641], radius: 1.881}
    oracle: {waypoints: [[17.225, 29.076, 11.27], [36.75, 15.25, 13.75], [43.25, 8.75, 12.25], [43.313, 8.317, 12.21]], planned_length: 33.8061, driven_length: 32.6447, optimal_time: 10.8816, step_limit: 66, oracle_steps: 34, min_clearance: 2.609, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5032, average_visibility: 6.9096, dispersion: 1.1338, characteristic_dimension: 7.6379, tortuosity: 1.0136, trap_depth: 0.0, score: 0.2607}
  - name: forest3d-medium-001
    dim: 3
    family: forest3d
    tier: medium
    step_limit: 67
    start: {position: [36.244, 11.953, 30.634], heading: 1.048, pitch: 0.0}
    target: {center: [41.506, 44.427, 41.709], radius: 2.0}
    obstacles:
      - {center: [36.465, 34.065, 47.587], radius: 1.7}
      - {center: [43.2, 32.934, 36.987], radius: 2.523}
      - {center: [26.182, 38.454, 44.992], radius: 1.893}
      - {center: [43.283, 14.442, 32.543], radius: 2.582}
      - {center: [36.754, 44.092, 27.341], radius: 2.526}
      - {center: [37.214, 24.547, 41.076], radius: 2.493}
      - {center: [32.129, 23.77, 20.866], radius: 2.93}
      - {center: [43.432, 15.384, 45.67], radius: 2.211}
      - {center: [30.174, 30.596, 30.635], radius: 1.816}
      - {center: [42.953, 30.526, 26.421], radius: 2.841}
      - {center: [47.723, 21.299, 25.722], radius: 2.134}
      - {center: [49.44, 38.219, 30.848], radius: 2.231}
      - {center: [31.43, 34.175, 23.631], radius: 1.53}
      - {center: [35.139, 15.22, 46.474], radius: 1.619}
      - {center: [33.585, 22.062, 31.58], radius: 1.596}
      - {center: [29.51, 45.247, 37.307], radius: 2.711}
      - {center: [24.432, 30.431, 43.03], radius: 1.799}
    oracle: {waypoints: [[36.244, 11.953, 30.634], [38.25, 34.25, 38.25], [41.506, 44.427, 41.709]], planned_length: 34.8782, driven_length: 33.4196, optimal_time: 11.1399, step_limit: 67, oracle_steps: 35, min_clearance: 2.4734, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.6075, average_visibility: 6.8376, dispersion: 1.234, characteristic_dimension: 9.3765, tortuosity: 1.0048, trap_depth: 0.0, score: 0.2335}
  - name: forest3d-medium-002
    dim: 3
    family: forest3d
    tier: medium
    step_limit: 68
    start: {position: [44.545, 40.418, 18.595], heading: -1.578, pitch: 0.0}
    target: {center: [33.967, 10.367, 9.146], radius: 2.0}
    obstacles:
      - {center: [38.674, 30.584, 3.817], radius: 2.841}
      - {center: [23.512, 17.932, 12.598], radius: 2.287}
      - {center: [45.35, 26.856, 29.67], radius: 2.217}
      - {center: [46.737, 17.659, 18.558], radius: 2.775}
      - {center: [36.822, 13.235, 25.688], radius: 2.436}
      - {center: [40.732, 24.241, 21.57], radius: 1.641}
      - {center: [35.607, 31.188, 24.209], radius: 1.69}
      - {center: [32.698, 21.949, 11.357], radius: 1.502}
      - {center: [35.954, 43.487, 3.439], radius: 1.765}
      - {center: [27.045, 32.171, 24.487], radius: 1.642}
      - {center: [39.809, 31.5, 14.741], radius: 2.246}
      - {center: [39.976, 16.604, 2.822], radius: 2.997}
      - {center: [31.666, 24.805, 22.073], radius: 1.554}
      - {center: [36.23, 14.455, 14.514], radius: 2.033}
      - {center: [32.698, 40.637, 15.488], radius: 2.479}
      - {center: [45.05, 25.892, 10.771], radius: 1.807}
    oracle: {waypoints: [[44.545, 40.418, 18.595], [43.25, 29.75, 17.75], [42.25, 28.25, 17.75], [33.75, 14.75, 9.25], [33.967, 10.367, 9.146]], planned_length: 35.0481, driven_length: 33.7513, optimal_time: 11.2504, step_limit: 68, oracle_steps: 38, min_clearance: 2.4793, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5274, average_visibility: 6.8552, dispersion: 1.6244, characteristic_dimension: 8.6328, tortuosity: 1.0547, trap_depth: 0.0, score: 0.2628}
  - name: forest3d-medium-003
    dim: 3
    family: forest3d
    tier: medium
    step_limit: 66
    start: {position: [15.242, 34.18, 17.718], heading: -1.079, pitch: 0.0}
    target: {center: [28.975, 5.219, 26.967], radius: 2.0}
    obstacles:
      - {center: [42.545, 16.995, 25.54], radius: 1.717}
      - {center: [26.018, 23.283, 31.172], radius: 2.887}
      - {center: [24.53, 9.92, 33.478], radius: 1.603}
      - {center: [23.174, 19.523, 9.653], radius: 2.075}
      - {center: [24.208, 9.551, 8.3], radius: 1.723}
      - {center: [16.169, 1.927, 23.777], radius: 2.429}
      - {center: [32.331, 28.321, 18.523], radius: 1.713}
      - {center: [34.301, 12.771, 20.462], radius: 2.381}
      - {center: [20.007, 27.451, 23.134], radius: 2.554}
      - {center: [14.702, 14.967, 21.522], radius: 1.644}
      - {center: [17.4, 10.499, 12.265], radius: 1.71}
      - {center: [21.217, 35.759, 29.347], radius: 2.385}
      - {center: [6.465, 21.246, 24.559], radius: 2.219}
      - {center: [13.903, 18.298, 10.578], radius: 1.875}
      - {center: [24.878, 15.064, 43.378], radius: 2.719}
      - {center: [23.866, 29.268, 10.741], radius: 2.495}
      - {center: [35.947, 14.073, 34.747], radius: 2.971}
      - {center: [13.712, 30.232, 34.997], radius: 2.822}
      - {center: [13.69, 17.772, 31.802], radius: 1.801}
      - {center: [23.316, 4.744, 18.294], radius: 1.787}
      - {center: [36.408, 21.852, 28.357], radius: 2.024}
      - {center: [14.169, 26.612, 10.745], radius: 1.644}
    oracle: {waypoints: [[15.242, 34.18, 17.718], [17.25, 25.25, 19.25], [28.975, 5.219, 26.967]], planned_length: 33.7398, driven_length: 32.9674, optimal_time: 10.9891, step_limit: 66, oracle_steps: 34, min_clearance: 2.9334, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.6195, average_visibility: 6.9479, dispersion: 0.5196, characteristic_dimension: 9.7756, tortuosity: 1.0114, trap_depth: 0.0, score: 0.2107}
  - name: forest3d-medium-004
    dim: 3
    family: forest3d
    tier: medium
    step_limit: 68
    start: {position: [32.984, 22.358, 40.775], heading: 2.992, pitch: 0.0}
    target: {center: [5.104, 40.52, 36.18], radius: 2.0}
    obstacles:
      - {center: [6.067, 26.262, 36.407], radius: 1.681}
      - {center: [12.921, 30.278, 23.618], radius: 1.661}
      - {center: [19.706, 33.942, 44.967], radius: 1.694}
      - {center: [22.242, 16.41, 49.798], radius: 1.574}
      - {center: [17.488, 47.477, 26.265], radius: 2.525}
      - {center: [33.1, 34.741, 39.448], radius: 2.413}
      - {center: [24.652, 29.135, 39.661], radius: 1.739}
      - {center: [10.068, 42.78, 36.051], radius: 1.523}
      - {center: [15.709, 34.765, 33.083], radius: 2.09}
      - {center: [19.822, 41.573, 39.315], radius: 2.211}
      - {center: [15.166, 26.871, 40.862], radius: 2.313}
      - {center: [23.383, 25.839, 24.722], radius: 1.907}
      - {center: [24.732, 16.287, 27.34], radius: 1.738}
      - {center: [7.361, 38.336, 28.502], radius: 1.811}
      - {center: [22.377, 15.034, 37.122], radius: 2.832}
      - {center: [7.24, 35.147, 49.157], radius: 2.28}
      - {center: [31.487, 26.226, 34.818], radius: 1.901}
      - {center: [25.878, 34.155, 32.732], radius: 1.949}
    oracle: {waypoints: [[32.984, 22.358, 40.775], [23.25, 25.25, 38.25], [14.75, 31.75, 36.75], [5.104, 40.52, 36.18]], planned_length: 34.3181, driven_length: 33.5292, optimal_time: 11.1764, step_limit: 68, oracle_steps: 35, min_clearance: 2.459, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5008, average_visibility: 6.8546, dispersion: 1.3621, characteristic_dimension: 6.7347, tortuosity: 1.0217, trap_depth: 0.0, score: 0.2818}
  - name: forest3d-medium-005
    dim: 3
    family: forest3d
    tier: medium
    step_limit: 70
    start: {position: [5.924, 36.868, 26.706], heading: 0.059, pitch: 0.0}
    target: {center: [40.451, 44.325, 26.024], radius: 2.0}
    obstacles:
      - {center: [34.435, 36.112, 28.849], radius: 2.797}
      - {center: [32.482, 38.077, 39.948], radius: 1.874}
      - {center: [32.971, 47.194, 38.963], radius: 2.18}
      - {center: [15.806, 36.177, 19.255], radius: 2.152}
      - {center: [26.942, 43.16, 16.645], radius: 2.886}
      - {center: [23.361, 38.134, 24.743], radius: 2.461}
      - {center: [15.848, 25.34, 17.429], radius: 2.765}
      - {center: [14.291, 42.018, 10.081], radius: 2.186}
      - {center: [19.411, 49.517, 22.803], radius: 1.593}
      - {center: [24.729, 25.693, 23.839], radius: 2.367}
      - {center: [31.437, 30.652, 16.366], radius: 2.342}
      - {center: [40.382, 34.12, 17.744], radius: 2.494}
      - {center: [23.781, 36.721, 34.882], radius: 1.894}
      - {center: [27.129, 47.174, 31.461], radius: 2.158}
      - {center: [35.004, 46.051, 24.008], radius: 2.717}
      - {center: [16.973, 31.877, 42.352], radius: 2.075}
      - {center: [9.264, 43.304, 21.728], radius: 2.114}
      - {center: [16.344, 33.5, 31.612], radius: 1.511}
      - {center: [13.247, 41.549, 31.918], radius: 2.308}
    oracle: {waypoints: [[5.924, 36.868, 26.706], [22.75, 42.25, 27.75], [36.25, 42.25, 27.75], [39.25, 43.75, 26.75], [40.451, 44.325, 26.024]], planned_length: 36.2132, driven_length: 34.9805, optimal_time: 11.6602, step_limit: 70, oracle_steps: 37, min_clearance: 2.5245, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5134, average_visibility: 6.846, dispersion: 1.2237, characteristic_dimension: 6.7781, tortuosity: 1.025, trap_depth: 0.0, score: 0.2786}
  - name: forest3d-medium-006
    dim: 3
    family: forest3d
    tier: medium
    step_limit: 64
    start: {position: [6.701, 30.1, 34.01], heading: 0.571, pitch: 0.0}
    target: {center: [37.22, 39.319, 28.281], radius: 2.0}
    obstacles:
      - {center: [34.234, 25.288, 28.406], radius: 2.05}
      - {center: [20.612, 27.184, 43.264], radius: 2.522}
      - {center: [30.066, 34.327, 15.833], radius: 2.801}
      - {center: [19.427, 47.653, 41.567], radius: 1.699}
      - {center: [16.262, 29.659, 31.317], radius: 1.535}
      - {center: [28.992, 20.605, 23.876], radius: 1.706}
      - {center: [14.502, 46.68, 28.935], radius: 2.735}
      - {center: [31.127, 35.04, 38.007], radius: 2.966}
      - {center: [22.858, 43.396, 24.045], radius: 2.279}
      - {center: [35.112, 35.087, 25.996], radius: 2.247}
      - {center: [9.332, 37.871, 30.599], radius: 1.989}
      - {center: [11.59, 35.364, 19.119], radius: 2.201}
      - {center: [18.775, 19.395, 26.232], radius: 2.072}
      - {center: [21.022, 37.886, 43.742], radius: 2.169}
      - {center: [22.921, 26.133, 20.191], radius: 2.493}
      - {center: [36.206, 26.216, 18.638], radius: 2.074}
      - {center: [19.669, 43.852, 14.801], radius: 1.678}
      - {center: [26.852, 29.39, 30.184], radius: 1.621}
      - {center: [15.695, 22.504, 36.782], radius: 2.267}
      - {center: [10.691, 40.986, 42.029], radius: 2.391}
    oracle: {waypoints: [[6.701, 30.1, 34.01], [27.75, 38.75, 28.75], [37.22, 39.319, 28.281]], planned_length: 32.8557, driven_length: 31.695, optimal_time: 10.565, step_limit: 64, oracle_steps: 33, min_clearance: 2.2554, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5013, average_visibility: 6.9349, dispersion: 0.6216, characteristic_dimension: 8.5459, tortuosity: 1.0143, trap_depth: 0.0, score: 0.2358}
  - name: forest3d-medium-007
    dim: 3
    family: forest3d
    tier: medium
    step_limit: 68
    start: {position: [41.928, 22.725, 31.018], heading: -3.127, pitch: 0.0}
    target: {center: [12.552, 38.304, 24.145], radius: 2.0}
    obstacles:
      - {center: [26.981, 40.392, 18.304], radius: 1.739}
      - {center: [18.55, 27.108, 34.323], radius: 2.71}
      - {center: [16.959, 34.942, 13.208], radius: 2.711}
      - {center: [37.104, 31.094, 39.296], radius: 2.502}
      - {center: [28.146, 29.757, 32.293], radius: 2.676}
      - {center: [19.81, 44.31, 34.574], radius: 2.305}
      - {center: [35.263, 19.645, 26.588], radius: 2.608}
      - {center: [31.348, 25.857, 17.898], radius: 1.942}
      - {center: [21.328, 29.437, 20.962], radius: 2.898}
      - {center: [44.326, 33.62, 20.826], radius: 1.946}
      - {center: [15.308, 39.53, 40.153], radius: 1.722}
      - {center: [20.66, 15.507, 35.045], radius: 1.833}
      - {center: [26.79, 40.284, 29.159], radius: 1.558}
      - {center: [35.041, 43.603, 25.42], radius: 2.659}
      - {center: [13.924, 27.54, 7.917], radius: 2.009}
      - {center: [31.435, 14.665, 36.325], radius: 2.175}
      - {center: [21.029, 18.026, 27.195], radius: 1.844}
      - {center: [15.991, 21.902, 21.216], radius: 1.503}
      - {center: [11.893, 31.991, 24.474], radius: 2.477}
      - {center: [25.818, 22.589, 38.515], radius: 2.243}
      - {center: [41.17, 34.177, 30.761], radius: 1.761}
    oracle: {waypoints: [[41.928, 22.725, 31.018], [18.75, 38.25, 24.25], [12.552, 38.304, 24.145]], planned_length: 34.9054, driven_length: 33.7171, optimal_time: 11.239, step_limit: 68, oracle_steps: 36, min_clearance: 2.6154, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5181, average_visibility: 6.9078, dispersion: 0.7518, characteristic_dimension: 9.5812, tortuosity: 1.028, trap_depth: 0.0, score: 0.2252}
  - name: forest3d-medium-008
    dim: 3
    family: forest3d
    tier: medium
    step_limit: 68
    start: {position: [40.067, 13.568, 9.849], heading: 2.472, pitch: 0.0}
    target: {center: [14.275, 34.512, 16.819], radius: 2.0}
    obstacles:
      - {center: [26.174, 24.771, 11.8], radius: 2.093}
      - {center: [10.429, 18.248, 7.75], radius: 1.515}
      - {center: [32.692, 16.438, 25.847], radius: 2.039}
      - {center: [37.173, 25.461, 6.756], radius: 1.969}
      - {center: [43.852, 22.091, 22.774], radius: 2.009}
      - {center: [17.284, 27.808, 14.49], radius: 1.711}
      - {center: [21.837, 35.728, 18.138], radius: 2.847}
      - {center: [23.76, 31.421, 27.297], radius: 1.547}
      - {center: [18.787, 24.941, 3.605], radius: 1.723}
      - {center: [19.447, 18.553, 24.458], radius: 2.948}
      - {center: [28.871, 7.53, 8.504], radius: 2.98}
      - {center: [39.513, 33.146, 15.29], radius: 1.847}
      - {center: [16.399, 33.331, 7.009], radius: 2.611}
      - {center: [29.865, 42.54, 25.166], radius: 2.403}
      - {center: [28.471, 27.945, 1.572], radius: 2.246}
      - {center: [31.718, 32.692, 10.418], radius: 1.59}
      - {center: [14.289, 27.409, 26.717], radius: 2.852}
      - {center: [31.151, 32.708, 24.735], radius: 1.531}
      - {center: [17.539, 11.685, 3.296], radius: 2.396}
      - {center: [27.261, 37.539, 1.026], radius: 1.969}
      - {center: [25.828, 17.046, 1.438], radius: 1.848}
    oracle: {waypoints: [[40.067, 13.568, 9.849], [26.75, 27.25, 16.75], [18.25, 31.75, 16.75], [14.275, 34.512, 16.819]], planned_length: 34.7604, driven_length: 33.5483, optimal_time: 11.1828, step_limit: 68, oracle_steps: 36, min_clearance: 2.6705, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5296, average_visibility: 6.8721, dispersion: 0.7896, characteristic_dimension: 9.6972, tortuosity: 1.0239, trap_depth: 0.0, score: 0.2241}
  - name: forest3d-medium-009
    dim: 3
    family: forest3d
    tier: medium
    step_limit: 67
    start: {position: [11.821, 25.062, 33.723], heading: 0.404, pitch: 0.0}
    target: {center: [44.927, 35.572, 27.92], radius: 2.0}
    obstacles:
      - {center: [35.57, 33.571, 40.248], radius: 2.749}
      - {center: [20.592, 20.496, 32.495], radius: 1.579}
      - {center: [18.092, 32.595, 22.491], radius: 1.529}
      - {center: [33.581, 23.687, 31.169], radius: 2.799}
      - {center: [24.65, 45.634, 27.339], radius: 2.68}
      - {center: [38.022, 29.419, 19.912], radius: 1.689}
      - {center: [20.226, 18.695, 24.23], radius: 2.005}
      - {center: [46.5, 21.543, 32.993], radius: 2.189}
      - {center: [25.004, 25.641, 37.638], radius: 1.801}
      - {center: [11.91, 40.567, 33.504], radius: 2.034}
      - {center: [27.996, 30.678, 13.417], radius: 2.91}
      - {center: [25.909, 36.785, 38.818], radius: 2.459}
      - {center: [28.684, 14.874, 31.656], radius: 2.015}
      - {center: [15.567, 25.328, 15.054], radius: 2.919}
      - {center: [18.466, 31.611, 40.77], radius: 1.562}
      - {center: [39.88, 40.099, 34.273], radius: 2.538}
      - {center: [38.114, 40.643, 23.562], radius: 1.83}
      - {center: [29.488, 30.254, 47.854], radius: 2.749}
      - {center: [28.303, 36.647, 23.435], radius: 1.758}
      - {center: [35.344, 49.49, 26.312], radius: 1.962}
      - {center: [23.627, 18.25, 41.418], radius: 1.644}
    oracle: {waypoints: [[11.821, 25.062, 33.723], [44.927, 35.572, 27.92]], planned_length: 35.2157, driven_length: 33.4059, optimal_time: 11.1353, step_limit: 67, oracle_steps: 34, min_clearance: 5.0664, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 5.0801, average_visibility: 6.9706, dispersion: 0.7042, characteristic_dimension: 12.073, tortuosity: 1.0, trap_depth: 0.0, score: 0.1027}
  - name: forest3d-medium-010
    dim: 3
    family: forest3d
    tier: medium
    step_limit: 65
    start: {position: [40.938, 33.245, 7.807], heading: -2.339, pitch: 0.0}
    target: {center: [10.993, 21.41, 17.753], radius: 2.0}
    obstacles:
      - {center: [26.257, 30.36, 8.999], radius: 1.901}
      - {center: [13.209, 29.053, 19.153], radius: 2.732}
      - {center: [42.525, 20.041, 15.563], radius: 2.59}
      - {center: [11.58, 26.253, 5.745], radius: 2.837}
      - {center: [32.946, 42.49, 18.674], radius: 2.929}
      - {center: [34.436, 32.984, 13.697], radius: 1.538}
      - {center: [23.046, 16.147, 8.213], radius: 2.577}
      - {center: [15.057, 33.338, 27.588], radius: 1.977}
      - {center: [20.175, 40.586, 18.256], radius: 2.5}
      - {center: [26.061, 40.126, 4.914], radius: 2.034}
      - {center: [27.293, 20.596, 17.865], radius: 2.005}
      - {center: [35.941, 19.513, 1.53], radius: 2.904}
      - {center: [13.104, 36.458, 12.721], radius: 1.725}
      - {center: [18.565, 22.2, 28.717], radius: 1.907}
      - {center: [25.333, 23.501, 1.419], radius: 1.506}
      - {center: [39.238, 22.059, 26.068], radius: 1.549}
      - {center: [33.952, 33.399, 2.33], radius: 1.937}
      - {center: [14.161, 14.485, 4.527], radius: 1.629}
      - {center: [16.369, 19.501, 16.065], radius: 1.608}
      - {center: [27.37, 27.086, 25.141], radius: 2.525}
      - {center: [42.241, 28.946, 20.327], radius: 2.973}
    oracle: {waypoints: [[40.938, 33.245, 7.807], [18.25, 23.75, 15.75], [14.75, 23.75, 15.75], [10.993, 21.41, 17.753]], planned_length: 34.2038, driven_length: 32.4001, optimal_time: 10.8, step_limit: 65, oracle_steps: 36, min_clearance: 2.2547, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.6159, average_visibility: 6.8914, dispersion: 1.0193, characteristic_dimension: 9.6722, tortuosity: 1.0149, trap_depth: 0.0, score: 0.2247}
  - name: forest3d-medium-011
    dim: 3
    family: forest3d
    tier: medium
    step_limit: 62
    start: {position: [8.823, 18.242, 13.221], heading: 0.591, pitch: 0.0}
    target: {center: [35.872, 31.239, 5.049], radius: 2.0}
    obstacles:
      - {center: [27.375, 12.467, 10.784], radius: 2.132}
      - {center: [34.873, 32.896, 19.668], radius: 1.635}
      - {center: [28.494, 26.685, 3.734], radius: 2.502}
      - {center: [35.921, 22.713, 7.686], radius: 1.999}
      - {center: [11.67, 37.513, 9.02], radius: 2.295}
      - {center: [33.613, 22.855, 17.507], radius: 2.963}
      - {center: [7.986, 32.373, 17.592], radius: 2.302}
      - {center: [22.569, 23.182, 20.344], radius: 2.768}
      - {center: [26.594, 38.828, 13.222], radius: 2.129}
      - {center: [11.428, 26.731, 11.142], radius: 1.979}
      - {center: [15.124, 16.239, 3.692], radius: 1.947}
      - {center: [19.263, 24.644, 5.29], radius: 2.0}
      - {center: [21.528, 13.548, 18.937], radius: 1.597}
      - {center: [26.107, 40.477, 2.355], radius: 1.671}
      - {center: [37.899, 14.092, 8.716], radius: 1.892}
      - {center: [18.569, 32.406, 16.534], radius: 2.123}
    oracle: {waypoints: [[8.823, 18.242, 13.221], [29.75, 27.75, 8.75], [35.872, 31.239, 5.049]], planned_length: 31.3757, driven_length: 30.6422, optimal_time: 10.2141, step_limit: 62, oracle_steps: 32, min_clearance: 2.7285, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.7009, average_visibility: 6.8731, dispersion: 1.2546, characteristic_dimension: 9.8197, tortuosity: 1.0088, trap_depth: 0.0, score: 0.2242}
  - name: forest3d-medium-012
    dim: 3
    family: forest3d
    tier: medium
    step_limit: 62
    start: {position: [36.811, 9.567, 27.367], heading: 2.868, pitch: 0.0}
    target: {center: [13.067, 29.766, 33.752], radius: 2.0}
    obstacles:
      - {center: [25.237, 16.355, 20.986], radius: 2.519}
      - {center: [25.67, 22.3, 42.492], radius: 1.664}
      - {center: [37.795, 15.354, 35.428], radius: 2.712}
      - {center: [16.174, 30.534, 16.671], radius: 2.33}
      - {center: [25.577, 17.7, 34.083], radius: 2.458}
      - {center: [26.719, 29.414, 21.274], radius: 2.296}
      - {center: [24.793, 6.796, 31.344], radius: 2.904}
      - {center: [20.163, 25.652, 49.885], radius: 2.249}
      - {center: [29.709, 10.414, 40.681], radius: 2.753}
      - {center: [11.648, 24.048, 24.749], radius: 1.896}
      - {center: [34.838, 21.435, 22.573], radius: 2.067}
      - {center: [22.485, 31.995, 40.594], radius: 2.249}
      - {center: [18.2, 14.841, 40.337], radius: 2.133}
      - {center: [32.794, 25.252, 39.187], radius: 2.094}
      - {center: [17.919, 32.471, 30.251], radius: 1.762}
      - {center: [10.064, 17.78, 30.144], radius: 1.64}
      - {center: [31.708, 32.912, 30.391], radius: 1.558}
      - {center: [15.997, 10.125, 25.65], radius: 2.85}
    oracle: {waypoints: [[36.811, 9.567, 27.367], [25.75, 20.75, 29.75], [13.067, 29.766, 33.752]], planned_length: 31.9761, driven_length: 30.846, optimal_time: 10.282, step_limit: 62, oracle_steps: 32, min_clearance: 2.4476, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.6625, average_visibility: 6.9416, dispersion: 0.4393, characteristic_dimension: 9.787, tortuosity: 1.0049, trap_depth: 0.0, score: 0.2066}
  - name: forest3d-medium-013
    dim: 3
    family: forest3d
    tier: medium
    step_limit: 68
    start: {position: [23.488, 36.638, 20.532], heading: -1.028, pitch: 0.0}
    target: {center: [41.542, 8.006, 23.294], radius: 2.0}
    obstacles:
      - {center: [39.151, 24.901, 17.292], radius: 2.039}
      - {center: [34.58, 12.27, 17.943], radius: 2.766}
      - {center: [26.269, 27.251, 20.426], radius: 2.451}
      - {center: [45.488, 27.266, 26.785], radius: 2.502}
      - {center: [27.088, 12.259, 25.248], radius: 2.576}
      - {center: [39.926, 10.357, 32.377], radius: 1.678}
      - {center: [34.376, 22.48, 37.223], radius: 2.437}
      - {center: [17.661, 26.24, 29.658], radius: 2.973}
      - {center: [20.769, 20.726, 16.516], radius: 1.59}
      - {center: [34.178, 21.327, 27.649], radius: 1.899}
      - {center: [35.263, 34.133, 17.21], radius: 2.804}
      - {center: [37.109, 16.9, 10.607], radius: 1.615}
      - {center: [28.163, 21.876, 7.615], radius: 2.625}
      - {center: [43.742, 32.488, 20.151], radius: 1.613}
      - {center: [31.016, 31.783, 6.785], radius: 2.236}
      - {center: [24.148, 3.429, 19.249], radius: 1.846}
      - {center: [45.868, 13.679, 26.187], radius: 2.038}
      - {center: [29.139, 32.439, 27.499], radius: 1.598}
      - {center: [43.252, 10.583, 13.245], radius: 1.863}
      - {center: [46.669, 16.767, 17.454], radius: 1.795}
    oracle: {waypoints: [[23.488, 36.638, 20.532], [32.75, 27.25, 23.25], [41.542, 8.006, 23.294]], planned_length: 34.6224, driven_length: 33.7044, optimal_time: 11.2348, step_limit: 68, oracle_steps: 35, min_clearance: 2.224, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.518, average_visibility: 6.8758, dispersion: 1.1571, characteristic_dimension: 9.7061, tortuosity: 1.0195, trap_depth: 0.0, score: 0.2311}
  - name: forest3d-medium-014
    dim: 3
    family: forest3d
    tier: medium
    step_limit: 62
    start: {position: [27.95, 42.589, 24.773], heading: -1.402, pitch: 0.0}
    target: {center: [33.229, 12.325, 32.377], radius: 2.0}
    obstacles:
      - {center: [25.85, 24.633, 32.415], radius: 2.544}
      - {center: [33.241, 31.19, 31.412], radius: 2.847}
      - {center: [36.841, 21.165, 39.753], radius: 2.553}
      - {center: [39.677, 25.432, 19.631], radius: 2.185}
      - {center: [12.78, 35.69, 26.999], radius: 2.37}
      - {center: [43.954, 19.881, 32.02], radius: 2.595}
      - {center: [31.868, 23.093, 14.687], radius: 2.646}
      - {center: [25.985, 17.231, 44.574], radius: 2.77}
      - {center: [42.265, 35.203, 33.805], radius: 2.153}
      - {center: [25.58, 29.856, 18.767], radius: 2.115}
      - {center: [30.368, 14.125, 21.643], radius: 2.88}
      - {center: [26.757, 29.031, 41.77], radius: 2.128}
      - {center: [15.556, 19.057, 27.173], radius: 2.266}
      - {center: [22.015, 33.442, 30.792], radius: 2.457}
      - {center: [28.652, 16.36, 34.395], radius: 1.695}
      - {center: [30.419, 37.215, 41.903], radius: 1.784}
      - {center: [37.512, 39.922, 25.83], radius: 2.068}
      - {center: [29.201, 36.308, 23.251], radius: 1.965}
      - {center: [35.464, 31.231, 14.786], radius: 1.568}
    oracle: {waypoints: [[27.95, 42.589, 24.773], [29.25, 37.75, 27.75], [29.25, 29.75, 27.75], [33.229, 12.325, 32.377]], planned_length: 32.291, driven_length: 30.7706, optimal_time: 10.2569, step_limit: 62, oracle_steps: 38, min_clearance: 2.0282, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5348, average_visibility: 6.8537, dispersion: 0.9873, characteristic_dimension: 9.5357, tortuosity: 1.0203, trap_depth: 0.0269, score: 0.231}
  - name: forest3d-medium-015
    dim: 3
    family: forest3d
    tier: medium
    step_limit: 67
    start: {position: [6.713, 16.196, 23.99], heading: -0.534, pitch: 0.0}
    target: {center: [37.352, 9.225, 17.162], radius: 2.0}
    obstacles:
      - {center: [20.791, 21.107, 18.507], radius: 2.658}
      - {center: [36.337, 19.45, 26.921], radius: 2.123}
      - {center: [28.426, 0.186, 19.113], radius: 2.779}
      - {center: [8.859, 17.723, 7.253], radius: 2.345}
      - {center: [20.132, 23.437, 29.269], radius: 2.717}
      - {center: [26.155, 16.388, 12.199], radius: 2.019}
      - {center: [15.756, 3.56, 26.504], radius: 2.479}
      - {center: [24.522, 10.736, 34.007], radius: 2.438}
      - {center: [26.702, 29.255, 19.672], radius: 2.577}
      - {center: [31.91, 9.015, 11.791], radius: 2.367}
      - {center: [28.444, 12.382, 25.439], radius: 1.988}
      - {center: [21.427, 6.558, 13.052], radius: 2.647}
      - {center: [18.343, 14.578, 25.515], radius: 1.994}
      - {center: [34.18, 17.046, 8.209], radius: 1.776}
      - {center: [11.033, 25.32, 13.633], radius: 2.92}
      - {center: [12.046, 8.518, 34.056], radius: 2.558}
      - {center: [34.661, 2.465, 27.569], radius: 2.273}
      - {center: [17.904, 10.716, 4.882], radius: 1.953}
      - {center: [35.106, 9.516, 34.862], radius: 1.782}
      - {center: [9.985, 2.514, 16.0], radius: 2.6}
      - {center: [10.072, 12.164, 20.745], radius: 2.147}
      - {center: [35.088, 17.643, 17.594], radius: 2.601}
    oracle: {waypoints: [[6.713, 16.196, 23.99], [12.25, 15.75, 23.75], [24.25, 9.25, 17.25], [37.352, 9.225, 17.162]], planned_length: 33.7787, driven_length: 33.0806, optimal_time: 11.0269, step_limit: 67, oracle_steps: 37, min_clearance: 2.0227, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.547, average_visibility: 6.8489, dispersion: 1.3187, characteristic_dimension: 8.4322, tortuosity: 1.0505, trap_depth: 0.0, score: 0.2584}
  - name: forest3d-medium-016
    dim: 3
    family: forest3d
    tier: medium
    step_limit: 59
    start: {position: [7.144, 20.123, 20.308], heading: 0.247, pitch: 0.0}
    target: {center: [37.687, 19.95, 23.758], radius: 2.0}
    obstacles:
      - {center: [34.213, 17.819, 33.43], radius: 2.562}
      - {center: [19.298, 27.409, 13.098], radius: 2.521}
      - {center: [23.684, 31.672, 30.884], radius: 1.871}
      - {center: [12.148, 14.703, 23.033], radius: 2.052}
      - {center: [26.55, 8.692, 31.237], radius: 1.568}
      - {center: [19.456, 10.782, 16.596], radius: 2.305}
      - {center: [28.664, 20.282, 26.133], radius: 1.595}
      - {center: [34.317, 17.363, 12.271], radius: 2.51}
      - {center: [13.505, 6.358, 8.238], radius: 2.505}
      - {center: [19.232, 19.955, 25.914], radius: 2.237}
      - {center: [11.291, 23.83, 23.558], radius: 1.581}
      - {center: [17.04, 23.768, 34.47], radius: 2.469}
      - {center: [15.989, 32.048, 21.246], radius: 2.737}
      - {center: [29.878, 30.386, 18.57], radius: 2.82}
      - {center: [32.557, 12.572, 21.796], radius: 1.834}
      - {center: [17.949, 6.603, 29.007], radius: 1.581}
      - {center: [24.033, 7.939, 23.638], radius: 1.896}
      - {center: [24.871, 18.903, 8.979], radius: 1.985}
      - {center: [36.825, 5.962, 12.188], radius: 1.657}
      - {center: [12.241, 20.807, 14.664], radius: 1.701}
      - {center: [32.295, 28.012, 31.62], radius: 1.524}
      - {center: [16.954, 15.941, 7.536], radius: 1.813}
    oracle: {waypoints: [[7.144, 20.123, 20.308], [29.75, 19.75, 21.75], [37.687, 19.95, 23.758]], planned_length: 30.8445, driven_length: 29.2162, optimal_time: 9.7387, step_limit: 59, oracle_steps: 30, min_clearance: 2.5699, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5883, average_visibility: 6.8287, dispersion: 1.488, characteristic_dimension: 9.5947, tortuosity: 1.0035, trap_depth: 0.0, score: 0.2361}
  - name: forest3d-medium-017
    dim: 3
    family: forest3d
    tier: medium
    step_limit: 64
    start: {position: [14.397, 14.689, 21.511], heading: 1.65, pitch: 0.0}
    target: {center: [26.95, 44.605, 17.883], radius: 2.0}
    obstacles:
      - {center: [20.988, 21.807, 32.834], radius: 2.558}
      - {center: [15.753, 37.288, 16.488], radius: 1.973}
      - {center: [12.642, 38.349, 27.653], radius: 1.787}
      - {center: [24.287, 26.432, 11.657], radius: 1.722}
      - {center: [21.106, 20.058, 7.052], radius: 1.992}
      - {center: [34.166, 12.614, 23.215], radius: 1.796}
      - {center: [25.697, 26.036, 21.752], radius: 2.653}
      - {center: [15.978, 25.064, 23.455], radius: 1.771}
      - {center: [29.029, 33.727, 26.737], radius: 2.444}
      - {center: [7.111, 38.502, 20.276], radius: 2.621}
      - {center: [16.347, 31.451, 8.712], radius: 1.578}
      - {center: [27.663, 15.995, 28.74], radius: 2.263}
      - {center: [24.487, 31.645, 4.414], radius: 2.63}
      - {center: [37.022, 34.543, 17.695], radius: 1.921}
      - {center: [23.71, 42.041, 30.914], radius: 2.977}
      - {center: [25.403, 14.205, 14.99], radius: 2.529}
      - {center: [18.665, 40.142, 5.822], radius: 1.779}
      - {center: [12.079, 21.657, 6.761], radius: 2.201}
      - {center: [36.602, 22.722, 22.562], radius: 2.746}
      - {center: [20.752, 44.621, 19.184], radius: 1.952}
      - {center: [27.84, 36.513, 14.936], radius: 1.622}
      - {center: [9.215, 28.419, 18.663], radius: 2.007}
    oracle: {waypoints: [[14.397, 14.689, 21.511], [26.75, 41.75, 17.75], [26.95, 44.605, 17.883]], planned_length: 32.8491, driven_length: 31.5135, optimal_time: 10.5045, step_limit: 64, oracle_steps: 33, min_clearance: 2.605, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5243, average_visibility: 6.9177, dispersion: 0.9223, characteristic_dimension: 9.7367, tortuosity: 1.0062, trap_depth: 0.0, score: 0.2224}
  - name: forest3d-medium-018
    dim: 3
    family: forest3d
    tier: medium
    step_limit: 66
    start: {position: [32.052, 44.634, 11.488], heading: -1.228, pitch: 0.0}
    target: {center: [32.687, 12.096, 6.183], radius: 2.0}
    obstacles:
      - {center: [42.942, 27.488, 17.594], radius: 2.778}
      - {center: [26.068, 38.97, 12.126], radius: 2.26}
      - {center: [41.823, 15.663, 15.098], radius: 2.175}
      - {center: [43.826, 32.144, 5.384], radius: 2.765}
      - {center: [36.026, 18.443, 6.387], radius: 2.37}
      - {center: [26.745, 23.187, 1.987], radius: 1.748}
      - {center: [22.377, 30.175, 15.907], radius: 1.677}
      - {center: [31.98, 24.459, 15.576], radius: 2.988}
      - {center: [20.561, 16.581, 17.065], radius: 2.467}
      - {center: [40.802, 40.177, 1.562], radius: 1.948}
      - {center: [21.576, 15.743, 0.35], radius: 1.884}
      - {center: [35.742, 28.847, 22.692], radius: 1.618}
      - {center: [41.111, 38.918, 11.785], radius: 2.265}
      - {center: [31.676, 14.198, 19.078], radius: 2.844}
      - {center: [34.267, 29.94, 4.89], radius: 1.685}
      - {center: [32.731, 38.077, 20.028], radius: 1.684}
    oracle: {waypoints: [[32.052, 44.634, 11.488], [32.25, 19.75, 9.75], [32.25, 16.75, 9.25], [32.687, 12.096, 6.183]], planned_length: 33.5776, driven_length: 32.751, optimal_time: 10.917, step_limit: 66, oracle_steps: 35, min_clearance: 2.5634, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5009, average_visibility: 6.8253, dispersion: 1.1912, characteristic_dimension: 9.5131, tortuosity: 1.0183, trap_depth: 0.0, score: 0.2363}
  - name: forest3d-medium-019
    dim: 3
    family: forest3d
    tier: medium
    step_limit: 71
    start: {position: [6.344, 44.349, 34.374], heading: -0.937, pitch: 0.0}
    target: {center: [33.807, 22.652, 31.171], radius: 2.0}
    obstacles:
      - {center: [20.01, 38.194, 45.129], radius: 1.559}
      - {center: [13.728, 23.637, 41.585], radius: 2.771}
      - {center: [30.262, 36.513, 48.631], radius: 2.696}
      - {center: [28.509, 23.814, 24.715], radius: 2.434}
      - {center: [24.553, 33.214, 31.726], radius: 2.039}
      - {center: [21.414, 34.872, 20.283], radius: 2.803}
      - {center: [10.135, 29.264, 34.453], radius: 2.22}
      - {center: [35.908, 35.999, 36.405], radius: 2.134}
      - {center: [6.742, 35.193, 26.74], radius: 2.551}
      - {center: [16.327, 26.529, 23.663], radius: 2.25}
      - {center: [26.807, 43.358, 34.926], radius: 2.078}
      - {center: [15.824, 49.115, 23.482], radius: 1.904}
      - {center: [23.081, 15.258, 27.79], radius: 2.451}
      - {center: [19.334, 20.248, 34.245], radius: 1.647}
      - {center: [12.062, 33.359, 44.557], radius: 2.581}
      - {center: [22.153, 29.552, 45.334], radius: 2.233}
      - {center: [37.642, 34.536, 24.593], radius: 1.998}
      - {center: [14.901, 43.58, 40.162], radius: 2.784}
      - {center: [35.436, 43.275, 22.986], radius: 2.008}
      - {center: [26.759, 22.312, 41.207], radius: 2.154}
      - {center: [20.076, 42.666, 29.191], radius: 1.745}
    oracle: {waypoints: [[6.344, 44.349, 34.374], [28.75, 22.75, 31.25], [33.807, 22.652, 31.171]], planned_length: 36.3364, driven_length: 35.3867, optimal_time: 11.7956, step_limit: 71, oracle_steps: 38, min_clearance: 2.5631, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.6157, average_visibility: 6.9139, dispersion: 0.9841, characteristic_dimension: 9.6607, tortuosity: 1.0339, trap_depth: 0.0, score: 0.2266}
  - name: forest3d-medium-020
    dim: 3
    family: forest3d
    tier: medium
    step_limit: 63
    start: {position: [36.483, 19.903, 28.889], heading: 2.257, pitch: 0.0}
    target: {center: [12.158, 39.624, 38.889], radius: 2.0}
    obstacles:
      - {center: [18.595, 36.801, 31.171], radius: 2.63}
      - {center: [38.778, 23.392, 45.051], radius: 2.324}
      - {center: [24.855, 21.614, 16.681], radius: 2.313}
      - {center: [28.985, 30.632, 46.941], radius: 2.068}
      - {center: [13.283, 28.123, 35.304], radius: 2.097}
      - {center: [41.202, 32.8, 33.034], radius: 1.8}
      - {center: [10.096, 23.588, 42.466], radius: 1.837}
      - {center: [26.86, 42.073, 27.416], radius: 2.576}
      - {center: [25.66, 24.367, 39.664], radius: 1.652}
      - {center: [31.849, 34.185, 30.043], radius: 1.858}
      - {center: [24.241, 12.93, 30.509], radius: 2.247}
      - {center: [29.386, 26.589, 23.944], radius: 1.988}
      - {center: [17.081, 19.194, 38.898], radius: 1.613}
      - {center: [22.643, 45.69, 44.73], radius: 2.362}
      - {center: [19.823, 19.97, 24.094], radius: 1.756}
      - {center: [12.9, 42.819, 24.708], radius: 2.727}
      - {center: [32.401, 22.56, 34.154], radius: 1.938}
      - {center: [14.263, 32.793, 20.561], radius: 1.967}
      - {center: [29.114, 39.763, 38.359], radius: 2.833}
    oracle: {waypoints: [[36.483, 19.903, 28.889], [31.75, 24.25, 29.75], [12.158, 39.624, 38.889]], planned_length: 33.0116, driven_length: 31.197, optimal_time: 10.399, step_limit: 63, oracle_steps: 32, min_clearance: 2.7581, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5759, average_visibility: 6.8961, dispersion: 0.8109, characteristic_dimension: 8.8455, tortuosity: 1.0042, trap_depth: 0.0, score: 0.2322}
  - name: forest3d-medium-021
    dim: 3
    family: forest3d
    tier: medium
    step_limit: 66
    start: {position: [14.774, 28.937, 9.062], heading: -0.485, pitch: 0.0}
    target: {center: [41.131, 7.608, 15.353], radius: 2.0}
    obstacles:
      - {center: [26.889, 17.162, 21.716], radius: 1.923}
      - {center: [15.409, 17.803, 22.263], radius: 2.392}
      - {center: [13.224, 12.67, 9.303], radius: 2.355}
      - {center: [35.442, 21.827, 22.879], radius: 2.374}
      - {center: [35.391, 9.612, 24.587], radius: 2.343}
      - {center: [34.349, 1.004, 0.852], radius: 2.448}
      - {center: [41.252, 21.664, 10.305], radius: 2.482}
      - {center: [19.464, 13.635, 1.163], radius: 2.259}
      - {center: [20.368, 8.307, 22.664], radius: 2.245}
      - {center: [27.289, 22.145, 2.096], radius: 2.114}
      - {center: [38.762, 11.344, 5.555], radius: 1.808}
      - {center: [28.467, 8.068, 4.415], radius: 2.476}
      - {center: [19.743, 25.668, 3.978], radius: 1.83}
      - {center: [29.376, 29.242, 14.127], radius: 1.697}
      - {center: [42.511, 18.685, 27.688], radius: 1.816}
      - {center: [25.79, 15.602, 8.934], radius: 2.065}
      - {center: [31.219, 10.103, 14.484], radius: 2.041}
      - {center: [30.912, 32.939, 4.685], radius: 2.51}
      - {center: [37.48, 23.403, 0.868], radius: 2.699}
      - {center: [28.93, 0.495, 18.154], radius: 2.04}
      - {center: [22.765, 24.188, 24.557], radius: 2.189}
      - {center: [24.227, 37.076, 22.312], radius: 2.355}
    oracle: {waypoints: [[14.774, 28.937, 9.062], [35.25, 12.75, 15.25], [41.131, 7.608, 15.353]], planned_length: 34.6375, driven_length: 32.8977, optimal_time: 10.9659, step_limit: 66, oracle_steps: 34, min_clearance: 2.4972, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5523, average_visibility: 6.907, dispersion: 0.8762, characteristic_dimension: 9.6071, tortuosity: 1.0044, trap_depth: 0.0, score: 0.2225}
  - name: forest3d-medium-022
    dim: 3
    family: forest3d
    tier: medium
    step_limit: 69
    start: {position: [43.713, 25.351, 36.512], heading: -2.933, pitch: 0.0}
    target: {center: [10.704, 35.545, 34.082], radius: 2.0}
    obstacles:
      - {center: [18.566, 16.43, 38.136], radius: 1.672}
      - {center: [38.328, 36.933, 35.556], radius: 1.53}
      - {center: [28.554, 20.947, 32.284], radius: 2.258}
      - {center: [30.003, 38.579, 46.685], radius: 2.137}
      - {center: [20.645, 30.693, 35.866], radius: 1.854}
      - {center: [12.82, 33.99, 44.716], radius: 1.809}
      - {center: [28.604, 20.385, 43.4], radius: 2.775}
      - {center: [26.22, 29.097, 25.939], radius: 1.879}
      - {center: [15.812, 44.693, 38.052], radius: 2.366}
      - {center: [10.396, 25.513, 25.82], radius: 1.747}
      - {center: [36.621, 21.451, 27.722], radius: 1.974}
      - {center: [28.035, 40.391, 27.623], radius: 2.137}
      - {center: [34.036, 12.319, 39.892], radius: 2.153}
      - {center: [37.04, 28.275, 42.609], radius: 2.265}
      - {center: [15.296, 36.112, 27.069], radius: 2.608}
      - {center: [36.475, 46.175, 31.086], radius: 1.627}
      - {center: [28.688, 32.996, 37.914], radius: 1.773}
      - {center: [37.065, 34.39, 49.858], radius: 1.856}
      - {center: [15.28, 25.216, 41.072], radius: 2.534}
      - {center: [42.112, 34.779, 27.998], radius: 1.984}
      - {center: [21.204, 39.018, 34.588], radius: 1.619}
    oracle: {waypoints: [[43.713, 25.351, 36.512], [27.75, 30.75, 34.25], [22.25, 34.75, 34.25], [10.704, 35.545, 34.082]], planned_length: 35.3777, driven_length: 34.49, optimal_time: 11.4967, step_limit: 69, oracle_steps: 37, min_clearance: 2.2055, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5778, average_visibility: 6.8487, dispersion: 1.4592, characteristic_dimension: 5.9402, tortuosity: 1.0215, trap_depth: 0.0, score: 0.2936}
  - name: forest3d-medium-023
    dim: 3
    family: forest3d
    tier: medium
    step_limit: 61
    start: {position: [9.673, 28.53, 22.986], heading: -0.548, pitch: 0.0}
    target: {center: [36.654, 14.011, 23.299], radius: 2.0}
    obstacles:
      - {center: [32.121, 21.569, 17.309], radius: 2.478}
      - {center: [21.072, 23.219, 17.354], radius: 1.847}
      - {center: [6.487, 13.309, 22.951], radius: 1.932}
      - {center: [30.476, 12.164, 36.356], radius: 2.382}
      - {center: [31.091, 23.01, 35.902], radius: 1.86}
      - {center: [30.064, 7.951, 20.191], radius: 2.178}
      - {center: [18.863, 29.393, 30.507], radius: 1.71}
      - {center: [24.615, 12.382, 11.767], radius: 2.072}
      - {center: [23.657, 23.476, 6.325], radius: 2.263}
      - {center: [32.468, 16.196, 5.789], radius: 2.057}
      - {center: [38.997, 30.154, 19.357], radius: 1.986}
      - {center: [23.686, 20.469, 26.674], radius: 1.636}
      - {center: [12.556, 19.984, 18.179], radius: 2.001}
      - {center: [15.468, 30.466, 8.295], radius: 1.567}
      - {center: [31.511, 29.172, 26.937], radius: 2.9}
      - {center: [19.158, 8.549, 21.826], radius: 2.731}
      - {center: [12.772, 18.122, 32.556], radius: 2.126}
      - {center: [32.015, 16.559, 27.685], radius: 1.503}
      - {center: [17.019, 18.051, 10.746], radius: 2.067}
      - {center: [21.905, 38.955, 26.163], radius: 2.146}
    oracle: {waypoints: [[9.673, 28.53, 22.986], [27.75, 14.25, 23.25], [36.654, 14.011, 23.299]], planned_length: 31.9457, driven_length: 30.1475, optimal_time: 10.0492, step_limit: 61, oracle_steps: 32, min_clearance: 2.5223, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.59, average_visibility: 6.95, dispersion: 0.6253, characteristic_dimension: 9.8875, tortuosity: 1.0426, trap_depth: 0.0, score: 0.217}
  - name: forest3d-medium-024
    dim: 3
    family: forest3d
    tier: medium
    step_limit: 59
    start: {position: [20.84, 38.411, 18.224], heading: -0.726, pitch: 0.0}
    target: {center: [36.593, 12.121, 18.41], radius: 2.0}
    obstacles:
      - {center: [47.392, 21.071, 21.432], radius: 2.265}
      - {center: [17.636, 21.404, 14.923], radius: 2.977}
      - {center: [27.73, 17.912, 14.701], radius: 2.175}
      - {center: [34.353, 22.895, 20.391], radius: 2.404}
      - {center: [38.621, 32.334, 13.254], radius: 2.059}
      - {center: [36.157, 16.926, 35.101], radius: 1.957}
      - {center: [36.178, 17.98, 7.439], radius: 2.798}
      - {center: [23.369, 20.669, 30.466], radius: 2.951}
      - {center: [47.977, 25.763, 14.037], radius: 1.979}
      - {center: [30.753, 38.158, 24.755], radius: 2.847}
      - {center: [37.707, 24.165, 28.8], radius: 1.692}
      - {center: [16.544, 30.564, 22.697], radius: 2.675}
      - {center: [20.982, 8.836, 24.796], radius: 2.246}
      - {center: [26.184, 21.934, 3.366], radius: 2.905}
      - {center: [29.115, 30.439, 17.979], radius: 1.696}
      - {center: [37.076, 15.491, 26.245], radius: 2.259}
      - {center: [20.777, 33.362, 32.76], radius: 2.281}
      - {center: [28.201, 28.3, 34.588], radius: 2.008}
      - {center: [12.502, 17.358, 22.982], radius: 2.142}
      - {center: [28.112, 37.02, 11.17], radius: 2.351}
      - {center: [39.202, 31.409, 23.054], radius: 2.992}
    oracle: {waypoints: [[20.84, 38.411, 18.224], [25.25, 28.25, 18.25], [30.75, 20.25, 18.25], [36.593, 12.121, 18.41]], planned_length: 30.7973, driven_length: 29.1083, optimal_time: 9.7028, step_limit: 59, oracle_steps: 30, min_clearance: 2.4466, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5501, average_visibility: 6.8594, dispersion: 1.4187, characteristic_dimension: 9.7472, tortuosity: 1.0048, trap_depth: 0.0, score: 0.233}
  - name: forest3d-medium-025
    dim: 3
    family: forest3d
    tier: medium
    step_limit: 65
    start: {position: [40.992, 40.357, 5.907], heading: -2.424, pitch: 0.0}
    target: {center: [23.012, 13.962, 13.46], radius: 2.0}
    obstacles:
      - {center: [12.871, 24.557, 10.805], radius: 1.553}
      - {center: [22.619, 27.936, 2.3], radius: 2.149}
      - {center: [28.881, 15.973, 7.375], radius: 2.084}
      - {center: [36.436, 17.993, 18.223], radius: 2.122}
      - {center: [38.362, 16.056, 5.927], radius: 1.72}
      - {center: [42.596, 25.074, 14.011], radius: 2.487}
      - {center: [36.062, 36.626, 9.929], radius: 1.869}
      - {center: [33.82, 24.013, 6.498], radius: 2.431}
      - {center: [34.46, 8.822, 12.408], radius: 2.336}
      - {center: [24.357, 44.082, 5.228], radius: 2.44}
      - {center: [23.34, 22.876, 14.178], radius: 1.922}
      - {center: [27.11, 29.752, 18.84], radius: 1.575}
      - {center: [41.496, 36.411, 24.3], radius: 2.942}
      - {center: [32.082, 22.184, 27.761], radius: 1.916}
      - {center: [49.128, 19.544, 6.828], radius: 2.206}
      - {center: [23.26, 21.087, 25.922], radius: 1.803}
      - {center: [21.824, 34.61, 14.995], radius: 1.639}
      - {center: [45.434, 30.992, 7.384], radius: 1.938}
      - {center: [36.048, 32.724, 1.237], radius: 1.568}
    oracle: {waypoints: [[40.992, 40.357, 5.907], [38.25, 34.25, 6.75], [27.25, 20.75, 13.25], [23.012, 13.962, 13.46]], planned_length: 33.3399, driven_length: 32.3261, optimal_time: 10.7754, step_limit: 65, oracle_steps: 34, min_clearance: 2.4184, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5805, average_visibility: 6.8526, dispersion: 1.7037, characteristic_dimension: 9.7591, tortuosity: 1.0159, trap_depth: 0.0, score: 0.2398}
  - name: forest3d-medium-026
    dim: 3
    family: forest3d
    tier: medium
    step_limit: 73
    start: {position: [32.676, 43.509, 42.499], heading: -1.195, pitch: 0.0}
    target: {center: [30.98, 8.006, 36.894], radius: 2.0}
    obstacles:
      - {center: [44.54, 13.927, 39.368], radius: 1.944}
      - {center: [29.036, 30.645, 39.928], radius: 2.148}
      - {center: [36.077, 17.903, 31.137], radius: 2.55}
      - {center: [46.475, 29.451, 45.824], radius: 2.522}
      - {center: [39.274, 28.78, 38.518], radius: 2.467}
      - {center: [30.502, 39.98, 33.038], radius: 2.73}
      - {center: [21.335, 38.815, 45.474], radius: 1.82}
      - {center: [29.61, 26.299, 30.037], radius: 2.612}
      - {center: [21.615, 14.306, 41.559], radius: 2.424}
      - {center: [17.325, 12.564, 31.655], radius: 1.984}
      - {center: [23.613, 33.842, 31.373], radius: 1.967}
      - {center: [27.948, 21.252, 37.641], radius: 2.063}
      - {center: [16.401, 31.005, 41.79], radius: 2.362}
      - {center: [40.302, 38.912, 30.431], radius: 2.14}
      - {center: [34.97, 37.514, 45.492], radius: 2.865}
      - {center: [35.434, 10.151, 44.011], radius: 2.366}
      - {center: [29.71, 16.291, 23.095], radius: 1.723}
      - {center: [22.042, 19.911, 28.576], radius: 2.646}
    oracle: {waypoints: [[32.676, 43.509, 42.499], [32.75, 30.75, 36.75], [32.75, 20.25, 36.75], [30.98, 8.006, 36.894]], planned_length: 36.8667, driven_length: 36.2145, optimal_time: 12.0715, step_limit: 73, oracle_steps: 40, min_clearance: 2.2987, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5845, average_visibility: 6.8317, dispersion: 1.6555, characteristic_dimension: 8.3205, tortuosity: 1.0246, trap_depth: 0.0, score: 0.2623}
  - name: forest3d-medium-027
    dim: 3
    family: forest3d
    tier: medium
    step_limit: 71
    start: {position: [14.482, 28.602, 15.189], heading: -0.896, pitch: 0.0}
    target: {center: [42.579, 6.387, 11.683], radius: 2.0}
    obstacles:
      - {center: [17.772, 13.835, 11.064], radius: 2.976}
      - {center: [29.161, 12.771, 20.727], radius: 2.102}
      - {center: [29.465, 23.325, 3.981], radius: 1.732}
      - {center: [22.915, 21.912, 25.837], radius: 2.186}
      - {center: [32.486, 22.158, 16.155], radius: 2.991}
      - {center: [12.724, 8.524, 19.268], radius: 2.43}
      - {center: [23.494, 31.467, 24.285], radius: 1.508}
      - {center: [30.664, 9.686, 7.599], radius: 1.805}
      - {center: [40.336, 20.424, 11.525], radius: 1.625}
      - {center: [32.065, 1.14, 18.411], radius: 2.359}
      - {center: [21.683, 29.889, 15.957], radius: 2.331}
      - {center: [37.81, 13.197, 15.973], radius: 2.627}
      - {center: [37.766, 25.518, 5.56], radius: 1.638}
      - {center: [40.763, 18.352, 23.266], radius: 1.835}
      - {center: [16.723, 24.114, 4.481], radius: 1.654}
      - {center: [44.775, 13.247, 8.233], radius: 1.672}
      - {center: [38.933, 8.67, 1.313], radius: 2.795}
      - {center: [32.164, 22.184, 31.285], radius: 2.722}
      - {center: [49.616, 20.694, 9.172], radius: 2.739}
      - {center: [32.617, 36.199, 8.688], radius: 2.739}
    oracle: {waypoints: [[14.482, 28.602, 15.189], [39.75, 6.25, 11.75], [42.579, 6.387, 11.683]], planned_length: 36.7434, driven_length: 35.1707, optimal_time: 11.7236, step_limit: 71, oracle_steps: 38, min_clearance: 2.6458, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.6851, average_visibility: 6.9237, dispersion: 1.1306, characteristic_dimension: 8.5968, tortuosity: 1.021, trap_depth: 0.0, score: 0.2414}
  - name: forest3d-medium-028
    dim: 3
    family: forest3d
    tier: medium
    step_limit: 64
    start: {position: [8.865, 24.641, 7.493], heading: 0.347, pitch: 0.0}
    target: {center: [40.335, 33.907, 9.483], radius: 2.0}
    obstacles:
      - {center: [28.094, 25.602, 7.471], radius: 1.596}
      - {center: [27.862, 28.09, 18.717], radius: 2.243}
      - {center: [33.396, 46.422, 8.366], radius: 1.527}
      - {center: [13.031, 24.884, 23.551], radius: 1.933}
      - {center: [17.386, 32.037, 1.255], radius: 2.074}
      - {center: [14.983, 42.112, 11.035], radius: 2.892}
      - {center: [36.122, 20.155, 3.724], radius: 2.566}
      - {center: [39.185, 17.031, 14.774], radius: 2.236}
      - {center: [26.26, 15.624, 15.034], radius: 1.596}
      - {center: [18.511, 31.355, 14.401], radius: 1.874}
      - {center: [24.004, 17.642, 7.386], radius: 1.605}
      - {center: [16.064, 14.732, 11.002], radius: 1.66}
      - {center: [23.896, 44.835, 2.396], radius: 2.223}
      - {center: [36.898, 34.261, 16.752], radius: 2.897}
      - {center: [25.238, 39.15, 11.912], radius: 2.356}
      - {center: [10.187, 32.681, 15.286], radius: 1.595}
      - {center: [31.324, 35.539, 24.858], radius: 1.761}
      - {center: [35.493, 30.295, 7.401], radius: 1.783}
    oracle: {waypoints: [[8.865, 24.641, 7.493], [34.75, 34.25, 9.25], [40.335, 33.907, 9.483]], planned_length: 33.2672, driven_length: 31.9663, optimal_time: 10.6554, step_limit: 64, oracle_steps: 33, min_clearance: 2.5678, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.552, average_visibility: 6.9384, dispersion: 0.8938, characteristic_dimension: 9.5655, tortuosity: 1.0122, trap_depth: 0.0, score: 0.2241}
  - name: forest3d-medium-029
    dim: 3
    family: forest3d
    tier: medium
    step_limit: 66
    start: {position: [40.394, 22.17, 25.649], heading: 2.085, pitch: 0.0}
    target: {center: [16.835, 43.542, 19.941], radius: 2.0}
    obstacles:
      - {center: [28.976, 34.351, 35.986], radius: 2.849}
      - {center: [18.77, 37.223, 10.437], radius: 2.587}
      - {center: [23.786, 23.026, 21.537], radius: 1.771}
      - {center: [21.841, 27.941, 32.411], radius: 2.006}
      - {center: [30.943, 21.408, 32.354], radius: 2.014}
      - {center: [27.401, 15.674, 24.072], radius: 1.966}
      - {center: [29.112, 42.11, 10.219], radius: 2.188}
      - {center: [19.172, 42.578, 32.288], radius: 2.627}
      - {center: [32.384, 44.215, 24.483], radius: 2.543}
      - {center: [32.667, 28.315, 12.846], radius: 2.906}
      - {center: [17.365, 22.424, 14.644], radius: 2.912}
      - {center: [31.071, 48.124, 16.319], radius: 2.018}
      - {center: [38.433, 36.859, 17.551], radius: 1.713}
      - {center: [14.087, 30.798, 16.25], radius: 1.524}
      - {center: [43.442, 32.673, 22.928], radius: 2.072}
      - {center: [21.0, 37.423, 22.987], radius: 1.868}
      - {center: [25.422, 49.632, 26.74], radius: 2.008}
      - {center: [35.136, 21.849, 21.951], radius: 1.897}
      - {center: [10.982, 34.219, 24.96], radius: 2.103}
      - {center: [42.446, 26.042, 8.659], radius: 2.771}
      - {center: [33.671, 30.65, 25.344], radius: 1.981}
    oracle: {waypoints: [[40.394, 22.17, 25.649], [36.25, 26.25, 23.25], [32.25, 30.25, 19.75], [19.25, 43.75, 19.75], [16.835, 43.542, 19.941]], planned_length: 34.116, driven_length: 32.9168, optimal_time: 10.9723, step_limit: 66, oracle_steps: 41, min_clearance: 2.242, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.537, average_visibility: 6.8772, dispersion: 1.1449, characteristic_dimension: 8.3987, tortuosity: 1.0557, trap_depth: 0.0, score: 0.2557}
  - name: forest3d-medium-030
    dim: 3
    family: forest3d
    tier: medium
    step_limit: 64
    start: {position: [24.545, 9.12, 38.281], heading: 1.159, pitch: 0.0}
    target: {center: [23.277, 41.484, 43.876], radius: 2.0}
    obstacles:
      - {center: [20.854, 12.583, 45.275], radius: 2.993}
      - {center: [16.097, 22.788, 35.451], radius: 1.913}
      - {center: [41.35, 30.033, 43.294], radius: 2.896}
      - {center: [31.694, 21.945, 29.353], radius: 2.255}
      - {center: [28.922, 23.918, 38.023], radius: 1.93}
      - {center: [34.365, 14.231, 36.142], radius: 2.545}
      - {center: [12.078, 38.293, 44.521], radius: 1.92}
      - {center: [16.958, 32.372, 30.587], radius: 1.944}
      - {center: [28.316, 33.63, 35.036], radius: 2.385}
      - {center: [22.642, 29.585, 45.664], radius: 2.83}
      - {center: [31.397, 33.89, 45.107], radius: 1.677}
      - {center: [21.297, 16.421, 24.706], radius: 1.772}
      - {center: [6.493, 34.213, 39.736], radius: 1.745}
      - {center: [10.337, 17.175, 41.409], radius: 2.854}
      - {center: [22.299, 27.857, 23.927], radius: 2.158}
      - {center: [39.273, 39.491, 41.296], radius: 2.104}
      - {center: [35.02, 19.265, 44.349], radius: 2.366}
      - {center: [18.881, 41.625, 29.983], radius: 1.734}
      - {center: [15.164, 14.337, 30.468], radius: 2.111}
    oracle: {waypoints: [[24.545, 9.12, 38.281], [23.25, 31.25, 40.25], [23.277, 41.484, 43.876]], planned_length: 33.1125, driven_length: 31.7904, optimal_time: 10.5968, step_limit: 64, oracle_steps: 33, min_clearance: 2.6841, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.7515, average_visibility: 6.876, dispersion: 1.0448, characteristic_dimension: 9.8071, tortuosity: 1.0074, trap_depth: 0.0, score: 0.2182}
  - name: forest3d-medium-031
    dim: 3
    family: forest3d
    tier: medium
    step_limit: 73
    start: {position: [42.895, 41.643, 16.469], heading: -1.722, pitch: 0.0}
    target: {center: [32.558, 9.674, 25.688], radius: 2.0}
    obstacles:
      - {center: [38.807, 15.833, 18.721], radius: 1.914}
      - {center: [35.199, 15.88, 36.061], radius: 2.419}
      - {center: [29.957, 28.836, 19.652], radius: 2.786}
      - {center: [31.41, 30.744, 31.999], radius: 2.222}
      - {center: [31.281, 39.187, 21.802], radius: 1.913}
      - {center: [39.932, 28.63, 21.583], radius: 1.96}
      - {center: [41.461, 39.306, 23.813], radius: 2.54}
      - {center: [28.259, 11.747, 13.088], radius: 2.251}
      - {center: [49.611, 28.624, 30.06], radius: 2.506}
      - {center: [26.836, 21.972, 32.126], radius: 2.22}
      - {center: [43.882, 27.0, 13.688], radius: 2.293}
      - {center: [42.251, 13.172, 30.573], radius: 1.833}
      - {center: [47.156, 18.875, 22.078], radius: 2.088}
      - {center: [25.899, 20.551, 15.307], radius: 2.586}
      - {center: [47.641, 12.246, 13.011], radius: 2.175}
      - {center: [36.014, 34.656, 11.078], radius: 1.58}
      - {center: [27.933, 26.58, 8.988], radius: 1.512}
      - {center: [31.334, 15.961, 24.423], radius: 1.734}
      - {center: [41.03, 22.864, 34.548], radius: 1.763}
      - {center: [28.734, 35.145, 3.6], radius: 2.338}
    oracle: {waypoints: [[42.895, 41.643, 16.469], [35.75, 30.25, 23.25], [35.75, 15.25, 23.25], [34.75, 13.25, 23.75], [32.558, 9.674, 25.688]], planned_length: 36.9727, driven_length: 36.2907, optimal_time: 12.0969, step_limit: 73, oracle_steps: 42, min_clearance: 2.5798, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5424, average_visibility: 6.8225, dispersion: 1.2215, characteristic_dimension: 9.5433, tortuosity: 1.0612, trap_depth: 0.0, score: 0.2419}
  - name: forest3d-medium-032
    dim: 3
    family: forest3d
    tier: medium
    step_limit: 68
    start: {position: [14.13, 26.888, 16.548], heading: -0.067, pitch: 0.0}
    target: {center: [44.908, 14.94, 18.929], radius: 2.0}
    obstacles:
      - {center: [37.756, 13.397, 27.078], radius: 2.996}
      - {center: [22.057, 31.311, 23.236], radius: 1.513}
      - {center: [26.099, 18.167, 29.104], radius: 2.533}
      - {center: [24.206, 25.137, 8.393], radius: 2.87}
      - {center: [39.124, 17.781, 17.591], radius: 1.947}
      - {center: [32.139, 5.242, 13.637], radius: 2.03}
      - {center: [37.158, 19.224, 9.029], radius: 1.859}
      - {center: [33.222, 24.012, 2.958], radius: 1.575}
      - {center: [40.049, 22.534, 30.689], radius: 2.37}
      - {center: [31.742, 29.442, 17.838], radius: 2.799}
      - {center: [25.224, 10.731, 22.326], radius: 2.445}
      - {center: [21.04, 16.312, 14.865], radius: 1.595}
      - {center: [14.174, 17.895, 30.695], radius: 2.483}
      - {center: [36.736, 4.774, 21.946], radius: 2.308}
      - {center: [41.393, 32.609, 18.292], radius: 2.709}
      - {center: [27.004, 37.809, 22.091], radius: 1.523}
      - {center: [29.739, 14.684, 13.79], radius: 2.673}
      - {center: [15.611, 14.723, 7.941], radius: 1.622}
      - {center: [44.661, 24.804, 7.467], radius: 2.965}
      - {center: [40.242, 9.263, 13.172], radius: 1.991}
    oracle: {waypoints: [[14.13, 26.888, 16.548], [38.25, 13.25, 18.75], [41.25, 13.75, 18.75], [44.908, 14.94, 18.929]], planned_length: 34.6883, driven_length: 33.7412, optimal_time: 11.2471, step_limit: 68, oracle_steps: 36, min_clearance: 2.494, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5315, average_visibility: 6.8619, dispersion: 1.2238, characteristic_dimension: 9.618, tortuosity: 1.0479, trap_depth: 0.0, score: 0.2382}
  - name: forest3d-medium-033
    dim: 3
    family: forest3d
    tier: medium
    step_limit: 66
    start: {position: [8.195, 43.822, 23.944], heading: -0.344, pitch: 0.0}
    target: {center: [40.391, 36.387, 19.508], radius: 2.0}
    obstacles:
      - {center: [28.806, 40.807, 20.522], radius: 2.887}
      - {center: [37.65, 42.678, 31.439], radius: 2.868}
      - {center: [29.312, 43.75, 36.61], radius: 1.563}
      - {center: [9.483, 35.483, 17.097], radius: 1.659}
      - {center: [21.004, 42.9, 28.493], radius: 1.938}
      - {center: [27.453, 33.956, 12.929], radius: 1.628}
      - {center: [25.46, 28.1, 26.993], radius: 2.749}
      - {center: [23.115, 34.21, 4.003], radius: 1.839}
      - {center: [14.661, 28.742, 23.024], radius: 2.455}
      - {center: [25.018, 46.763, 11.869], radius: 1.624}
      - {center: [12.82, 35.782, 34.017], radius: 1.545}
      - {center: [36.392, 44.306, 9.612], radius: 1.563}
      - {center: [14.439, 32.647, 10.55], radius: 1.944}
      - {center: [21.86, 33.229, 18.863], radius: 1.745}
      - {center: [23.024, 49.603, 36.901], radius: 2.515}
      - {center: [14.562, 45.546, 20.556], radius: 1.826}
      - {center: [34.792, 31.295, 19.302], radius: 2.836}
      - {center: [36.722, 31.428, 29.587], radius: 2.882}
      - {center: [16.208, 49.869, 11.683], radius: 1.766}
    oracle: {waypoints: [[8.195, 43.822, 23.944], [28.25, 36.25, 23.75], [35.75, 36.25, 21.25], [40.391, 36.387, 19.508]], planned_length: 34.3025, driven_length: 32.6796, optimal_time: 10.8932, step_limit: 66, oracle_steps: 34, min_clearance: 2.6133, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5086, average_visibility: 6.8722, dispersion: 0.9448, characteristic_dimension: 9.5894, tortuosity: 1.0289, trap_depth: 0.0, score: 0.2303}
  - name: forest3d-medium-034
    dim: 3
    family: forest3d
    tier: medium
    step_limit: 73
    start: {position: [24.331, 6.263, 38.469], heading: 0.808, pitch: 0.0}
    target: {center: [42.611, 35.235, 28.683], radius: 2.0}
    obstacles:
      - {center: [23.903, 17.304, 47.731], radius: 1.612}
      - {center: [38.778, 31.34, 33.474], radius: 2.852}
      - {center: [25.516, 27.134, 35.788], radius: 2.627}
      - {center: [38.975, 6.662, 42.575], radius: 2.076}
      - {center: [37.131, 24.264, 41.108], radius: 2.492}
      - {center: [44.487, 15.115, 36.281], radius: 2.291}
      - {center: [41.468, 30.232, 22.164], radius: 1.88}
      - {center: [33.364, 25.711, 16.259], radius: 2.889}
      - {center: [27.083, 17.226, 39.31], radius: 2.342}
      - {center: [25.967, 11.452, 28.976], radius: 2.985}
      - {center: [36.613, 8.068, 26.274], radius: 2.284}
      - {center: [23.748, 25.023, 24.017], radius: 2.081}
      - {center: [45.856, 27.302, 28.959], radius: 1.702}
      - {center: [49.007, 31.225, 38.919], radius: 1.812}
      - {center: [15.937, 22.795, 44.284], radius: 2.978}
      - {center: [39.36, 2.011, 32.594], radius: 1.909}
      - {center: [27.438, 39.29, 34.008], radius: 2.896}
      - {center: [45.593, 28.258, 45.812], radius: 1.861}
      - {center: [15.887, 17.777, 35.376], radius: 1.78}
      - {center: [35.43, 20.906, 31.312], radius: 1.687}
    oracle: {waypoints: [[24.331, 6.263, 38.469], [36.75, 22.75, 35.25], [41.75, 27.75, 30.25], [42.75, 32.25, 28.75], [42.611, 35.235, 28.683]], planned_length: 37.3875, driven_length: 36.4359, optimal_time: 12.1453, step_limit: 73, oracle_steps: 41, min_clearance: 2.2112, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5451, average_visibility: 6.7879, dispersion: 1.8234, characteristic_dimension: 6.6128, tortuosity: 1.0494, trap_depth: 0.0, score: 0.2978}
  - name: forest3d-medium-035
    dim: 3
    family: forest3d
    tier: medium
    step_limit: 71
    start: {position: [43.846, 35.051, 40.269], heading: 3.041, pitch: 0.0}
    target: {center: [13.433, 41.087, 30.433], radius: 2.0}
    obstacles:
      - {center: [14.161, 43.334, 44.531], radius: 1.664}
      - {center: [29.292, 41.744, 27.047], radius: 2.006}
      - {center: [21.141, 46.77, 32.932], radius: 1.579}
      - {center: [33.166, 38.002, 35.85], radius: 1.935}
      - {center: [33.51, 45.239, 47.38], radius: 1.706}
      - {center: [27.87, 46.252, 17.613], radius: 2.809}
      - {center: [33.684, 24.07, 38.748], radius: 2.241}
      - {center: [11.229, 34.272, 44.633], radius: 2.901}
      - {center: [38.64, 48.757, 36.891], radius: 2.478}
      - {center: [21.431, 40.266, 21.406], radius: 1.739}
      - {center: [24.649, 33.978, 41.85], radius: 1.959}
      - {center: [22.07, 39.164, 34.231], radius: 1.531}
      - {center: [16.569, 33.411, 28.955], radius: 1.699}
      - {center: [30.515, 49.843, 30.311], radius: 2.008}
      - {center: [42.877, 42.75, 27.54], radius: 2.68}
      - {center: [37.777, 33.346, 30.42], radius: 1.945}
      - {center: [22.111, 23.849, 26.381], radius: 2.463}
      - {center: [13.771, 27.428, 35.648], radius: 2.315}
    oracle: {waypoints: [[43.846, 35.051, 40.269], [34.75, 41.25, 31.75], [27.75, 41.25, 31.75], [19.75, 41.25, 30.25], [13.433, 41.087, 30.433]], planned_length: 35.3801, driven_length: 35.2227, optimal_time: 11.7409, step_limit: 71, oracle_steps: 44, min_clearance: 1.9803, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5325, average_visibility: 6.8825, dispersion: 0.9883, characteristic_dimension: 9.6414, tortuosity: 1.0877, trap_depth: 0.0, score: 0.2382}
  - name: forest3d-medium-036
    dim: 3
    family: forest3d
    tier: medium
    step_limit: 64
    start: {position: [43.789, 43.193, 9.234], heading: 2.727, pitch: 0.0}
    target: {center: [11.921, 41.852, 12.94], radius: 2.0}
    obstacles:
      - {center: [20.029, 41.859, 23.582], radius: 2.332}
      - {center: [25.955, 35.635, 13.811], radius: 2.51}
      - {center: [41.077, 41.895, 25.941], radius: 1.713}
      - {center: [30.425, 44.43, 22.177], radius: 1.768}
      - {center: [14.342, 32.74, 11.537], radius: 1.975}
      - {center: [17.514, 47.456, 10.609], radius: 2.943}
      - {center: [37.316, 35.214, 1.181], radius: 1.714}
      - {center: [20.839, 24.809, 11.672], radius: 2.178}
      - {center: [32.475, 25.639, 13.314], radius: 1.903}
      - {center: [28.538, 32.206, 3.817], radius: 2.653}
      - {center: [35.874, 43.658, 6.331], radius: 2.894}
      - {center: [39.558, 32.193, 9.688], radius: 1.564}
    oracle: {waypoints: [[43.789, 43.193, 9.234], [33.25, 41.75, 12.75], [11.921, 41.852, 12.94]], planned_length: 32.5334, driven_length: 31.5686, optimal_time: 10.5229, step_limit: 64, oracle_steps: 34, min_clearance: 2.2114, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5254, average_visibility: 6.8278, dispersion: 1.2879, characteristic_dimension: 9.6737, tortuosity: 1.0132, trap_depth: 0.0, score: 0.2342}
  - name: forest3d-medium-037
    dim: 3
    family: forest3d
    tier: medium
    step_limit: 75
    start: {position: [36.737, 24.553, 24.97], heading: -3.02, pitch: 0.0}
    target: {center: [5.96, 10.818, 33.12], radius: 2.0}
    obstacles:
      - {center: [10.293, 21.533, 21.787], radius: 2.071}
      - {center: [26.94, 22.36, 14.179], radius: 2.347}
      - {center: [35.778, 16.607, 37.584], radius: 2.423}
      - {center: [21.419, 29.102, 35.437], radius: 2.174}
      - {center: [6.058, 16.61, 28.494], radius: 1.701}
      - {center: [29.662, 11.942, 27.505], radius: 2.269}
      - {center: [19.155, 14.56, 29.469], radius: 2.23}
      - {center: [15.391, 12.778, 41.252], radius: 2.693}
      - {center: [18.396, 21.688, 20.788], radius: 1.508}
      - {center: [18.432, 4.031, 27.887], radius: 2.253}
      - {center: [6.345, 25.931, 38.123], radius: 2.387}
      - {center: [19.505, 31.482, 19.241], radius: 2.091}
      - {center: [30.852, 6.343, 17.379], radius: 1.545}
      - {center: [12.996, 13.435, 22.563], radius: 1.623}
      - {center: [23.108, 19.761, 36.067], radius: 1.975}
      - {center: [29.058, 30.806, 25.562], radius: 2.47}
      - {center: [32.912, 22.989, 30.052], radius: 1.845}
      - {center: [23.599, 6.981, 38.158], radius: 2.823}
      - {center: [7.355, 26.307, 28.711], radius: 1.894}
      - {center: [13.094, 1.396, 19.025], radius: 2.672}
      - {center: [16.57, 4.123, 45.789], radius: 2.598}
    oracle: {waypoints: [[36.737, 24.553, 24.97], [32.25, 20.25, 26.25], [20.75, 10.75, 33.25], [5.96, 10.818, 33.12]], planned_length: 37.6152, driven_length: 37.1153, optimal_time: 12.3718, step_limit: 75, oracle_steps: 41, min_clearance: 2.9283, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.6239, average_visibility: 6.8781, dispersion: 1.2895, characteristic_dimension: 9.3247, tortuosity: 1.0848, trap_depth: 0.0, score: 0.2462}
  - name: forest3d-medium-038
    dim: 3
    family: forest3d
    tier: medium
    step_limit: 63
    start: {position: [33.965, 41.445, 22.239], heading: -1.27, pitch: 0.0}
    target: {center: [34.011, 8.991, 27.793], radius: 2.0}
    obstacles:
      - {center: [41.013, 25.597, 19.99], radius: 2.433}
      - {center: [43.054, 17.687, 30.837], radius: 2.546}
      - {center: [31.991, 20.206, 19.138], radius: 2.101}
      - {center: [27.875, 17.26, 35.628], radius: 2.625}
      - {center: [36.53, 36.206, 33.987], radius: 2.236}
      - {center: [31.119, 10.534, 18.307], radius: 1.618}
      - {center: [24.257, 31.076, 25.899], radius: 2.646}
      - {center: [30.837, 27.869, 12.712], radius: 2.237}
      - {center: [23.48, 38.4, 33.109], radius: 2.565}
      - {center: [43.388, 16.998, 14.383], radius: 1.969}
      - {center: [23.923, 13.893, 23.571], radius: 1.958}
      - {center: [45.293, 15.624, 41.951], radius: 1.612}
      - {center: [24.58, 14.071, 12.265], radius: 2.176}
      - {center: [38.809, 32.873, 13.028], radius: 1.99}
      - {center: [41.199, 26.081, 37.78], radius: 2.237}
      - {center: [28.004, 22.287, 26.762], radius: 2.206}
      - {center: [41.368, 34.957, 24.664], radius: 1.547}
      - {center: [23.674, 32.671, 15.398], radius: 2.064}
      - {center: [46.321, 31.725, 33.779], radius: 1.726}
      - {center: [48.752, 28.283, 14.309], radius: 2.789}
    oracle: {waypoints: [[33.965, 41.445, 22.239], [34.011, 8.991, 27.793]], planned_length: 32.9258, driven_length: 31.2856, optimal_time: 10.4285, step_limit: 63, oracle_steps: 32, min_clearance: 3.843, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.9071, average_visibility: 6.9635, dispersion: 0.5764, characteristic_dimension: 11.1218, tortuosity: 1.0, trap_depth: 0.0, score: 0.1502}
  - name: forest3d-medium-039
    dim: 3
    family: forest3d
    tier: medium
    step_limit: 69
    start: {position: [13.917, 39.395, 19.666], heading: -1.201, pitch: 0.0}
    target: {center: [34.859, 10.357, 18.752], radius: 2.0}
    obstacles:
      - {center: [15.926, 26.899, 23.619], radius: 2.185}
      - {center: [24.183, 29.903, 7.28], radius: 2.687}
      - {center: [24.076, 5.542, 28.98], radius: 1.968}
      - {center: [30.738, 24.239, 15.077], radius: 2.284}
      - {center: [22.217, 12.28, 21.234], radius: 2.387}
      - {center: [27.099, 44.192, 12.226], radius: 1.949}
      - {center: [25.346, 7.683, 12.772], radius: 2.896}
      - {center: [44.468, 20.298, 12.389], radius: 2.465}
      - {center: [13.881, 28.384, 5.439], radius: 2.187}
      - {center: [33.472, 23.613, 35.07], radius: 2.672}
      - {center: [28.16, 40.508, 20.125], radius: 1.828}
      - {center: [9.339, 19.547, 21.171], radius: 2.458}
      - {center: [8.549, 28.221, 27.897], radius: 1.685}
      - {center: [24.976, 16.451, 2.669], radius: 2.001}
      - {center: [29.624, 30.04, 26.047], radius: 2.531}
      - {center: [34.534, 14.048, 11.452], radius: 1.974}
      - {center: [38.324, 24.551, 20.588], radius: 2.214}
      - {center: [22.024, 34.96, 18.814], radius: 1.689}
      - {center: [14.436, 34.15, 13.1], radius: 2.351}
      - {center: [30.601, 15.81, 23.531], radius: 2.174}
      - {center: [21.959, 17.682, 12.39], radius: 2.915}
    oracle: {waypoints: [[13.917, 39.395, 19.666], [18.75, 32.25, 18.75], [34.859, 10.357, 18.752]], planned_length: 35.8555, driven_length: 34.3011, optimal_time: 11.4337, step_limit: 69, oracle_steps: 35, min_clearance: 2.3322, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5415, average_visibility: 6.8702, dispersion: 1.246, characteristic_dimension: 9.1434, tortuosity: 1.0012, trap_depth: 0.0, score: 0.2379}
  - name: forest3d-medium-040
    dim: 3
    family: forest3d
    tier: medium
    step_limit: 65
    start: {position: [22.529, 39.77, 7.389], heading: -1.556, pitch: 0.0}
    target: {center: [8.539, 13.111, 17.792], radius: 2.0}
    obstacles:
      - {center: [19.332, 24.697, 12.165], radius: 2.005}
      - {center: [9.214, 26.348, 0.764], radius: 2.899}
      - {center: [9.082, 34.601, 18.08], radius: 2.629}
      - {center: [5.139, 25.501, 25.585], radius: 2.785}
      - {center: [13.626, 37.642, 3.138], radius: 2.935}
      - {center: [4.64, 24.624, 12.469], radius: 1.557}
      - {center: [29.953, 20.927, 10.767], radius: 2.332}
      - {center: [19.935, 16.054, 7.404], radius: 2.123}
      - {center: [17.705, 36.239, 12.799], radius: 2.682}
      - {center: [22.311, 20.983, 22.531], radius: 1.514}
      - {center: [7.057, 32.21, 8.72], radius: 2.7}
      - {center: [17.996, 29.152, 22.204], radius: 1.908}
      - {center: [20.628, 9.904, 16.934], radius: 2.528}
      - {center: [12.696, 16.671, 2.218], radius: 1.771}
      - {center: [25.828, 39.018, 22.965], radius: 2.526}
      - {center: [27.113, 27.438, 16.386], radius: 1.6}
      - {center: [15.976, 39.686, 21.209], radius: 1.503}
      - {center: [11.905, 19.77, 29.71], radius: 2.119}
      - {center: [34.1, 30.547, 12.956], radius: 2.088}
    oracle: {waypoints: [[22.529, 39.77, 7.389], [19.75, 33.25, 8.75], [8.75, 17.75, 17.75], [8.539, 13.111, 17.792]], planned_length: 32.8908, driven_length: 32.2354, optimal_time: 10.7451, step_limit: 65, oracle_steps: 35, min_clearance: 2.5847, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.6041, average_visibility: 6.8866, dispersion: 0.8371, characteristic_dimension: 9.6528, tortuosity: 1.0326, trap_depth: 0.0, score: 0.2245}
  - name: forest3d-medium-041
    dim: 3
    family: forest3d
    tier: medium
    step_limit: 69
    start: {position: [13.275, 27.886, 35.895], heading: -1.08, pitch: 0.0}
    target: {center: [40.95, 8.213, 33.759], radius: 2.0}
    obstacles:
      - {center: [12.2, 16.872, 37.35], radius: 2.419}
      - {center: [15.984, 22.796, 25.472], radius: 2.54}
      - {center: [31.56, 14.365, 30.802], radius: 1.589}
      - {center: [26.67, 23.393, 32.209], radius: 2.388}
      - {center: [27.077, 19.704, 42.744], radius: 1.569}
      - {center: [32.792, 6.001, 30.48], radius: 1.789}
      - {center: [18.175, 8.207, 34.913], radius: 1.639}
      - {center: [32.026, 26.983, 23.159], radius: 2.929}
      - {center: [17.21, 18.945, 46.266], radius: 2.671}
      - {center: [40.57, 20.054, 42.479], radius: 2.843}
      - {center: [25.72, 32.066, 42.77], radius: 2.218}
      - {center: [33.87, 30.634, 32.239], radius: 2.239}
      - {center: [18.233, 12.983, 19.038], radius: 1.913}
      - {center: [40.431, 19.102, 31.811], radius: 1.669}
      - {center: [31.84, 10.22, 46.321], radius: 2.182}
      - {center: [19.05, 4.957, 44.521], radius: 1.674}
      - {center: [43.778, 25.196, 25.215], radius: 1.8}
      - {center: [28.178, 12.112, 19.257], radius: 1.886}
      - {center: [39.26, 13.34, 24.164], radius: 2.499}
    oracle: {waypoints: [[13.275, 27.886, 35.895], [34.75, 8.25, 33.75], [40.95, 8.213, 33.759]], planned_length: 35.378, driven_length: 34.368, optimal_time: 11.456, step_limit: 69, oracle_steps: 37, min_clearance: 2.4765, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5635, average_visibility: 6.9615, dispersion: 0.3776, characteristic_dimension: 9.8311, tortuosity: 1.0399, trap_depth: 0.0, score: 0.2128}
  - name: forest3d-medium-042
    dim: 3
    family: forest3d
    tier: medium
    step_limit: 63
    start: {position: [31.41, 41.648, 30.91], heading: -2.309, pitch: 0.0}
    target: {center: [5.456, 22.16, 30.727], radius: 2.0}
    obstacles:
      - {center: [25.814, 32.434, 29.475], radius: 2.827}
      - {center: [19.528, 28.32, 41.724], radius: 2.829}
      - {center: [14.575, 33.94, 18.921], radius: 2.484}
      - {center: [17.598, 36.799, 33.46], radius: 1.805}
      - {center: [3.242, 35.572, 34.12], radius: 2.995}
      - {center: [19.137, 14.256, 29.444], radius: 1.555}
      - {center: [9.889, 22.652, 17.616], radius: 2.29}
      - {center: [14.896, 23.485, 33.874], radius: 2.618}
      - {center: [33.244, 26.062, 21.195], radius: 2.652}
      - {center: [21.244, 44.234, 22.142], radius: 1.766}
      - {center: [2.773, 31.59, 21.284], radius: 2.255}
      - {center: [25.389, 38.762, 40.377], radius: 1.96}
      - {center: [26.767, 22.614, 30.223], radius: 2.376}
      - {center: [31.466, 33.889, 42.807], radius: 1.582}
      - {center: [19.924, 15.057, 19.839], radius: 1.582}
      - {center: [10.386, 43.101, 40.253], radius: 1.832}
      - {center: [34.52, 28.508, 36.009], radius: 2.351}
      - {center: [21.073, 48.361, 35.115], radius: 2.102}
      - {center: [14.028, 16.54, 43.82], radius: 2.325}
      - {center: [7.56, 25.909, 44.407], radius: 1.651}
      - {center: [8.569, 28.515, 28.11], radius: 1.955}
      - {center: [20.878, 24.32, 19.144], radius: 2.255}
    oracle: {waypoints: [[31.41, 41.648, 30.91], [22.75, 36.75, 30.75], [7.25, 22.25, 30.75], [5.456, 22.16, 30.727]], planned_length: 32.9718, driven_length: 31.3296, optimal_time: 10.4432, step_limit: 63, oracle_steps: 33, min_clearance: 2.4587, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5694, average_visibility: 6.8163, dispersion: 1.3283, characteristic_dimension: 9.7234, tortuosity: 1.0159, trap_depth: 0.0, score: 0.2337}
  - name: forest3d-medium-043
    dim: 3
    family: forest3d
    tier: medium
    step_limit: 69
    start: {position: [12.579, 42.796, 30.641], heading: -1.182, pitch: 0.0}
    target: {center: [12.785, 8.286, 25.659], radius: 2.0}
    obstacles:
      - {center: [8.64, 28.026, 14.628], radius: 1.835}
      - {center: [9.94, 16.851, 36.168], radius: 2.812}
      - {center: [10.119, 35.486, 39.319], radius: 2.929}
      - {center: [21.69, 25.607, 37.348], radius: 2.446}
      - {center: [14.691, 15.307, 44.64], radius: 2.183}
      - {center: [24.334, 16.106, 29.949], radius: 2.583}
      - {center: [17.54, 38.187, 21.257], radius: 2.01}
      - {center: [23.745, 32.858, 30.103], radius: 2.061}
      - {center: [6.637, 17.637, 13.229], radius: 2.91}
      - {center: [3.898, 36.557, 30.574], radius: 2.829}
      - {center: [29.905, 38.786, 26.209], radius: 2.74}
      - {center: [13.834, 29.646, 30.285], radius: 1.763}
      - {center: [19.352, 36.313, 38.959], radius: 1.742}
      - {center: [4.333, 34.87, 19.528], radius: 2.257}
      - {center: [1.361, 9.631, 32.522], radius: 2.069}
      - {center: [17.056, 14.007, 23.249], radius: 2.301}
      - {center: [2.96, 18.414, 21.595], radius: 1.648}
      - {center: [1.845, 27.509, 37.663], radius: 2.438}
      - {center: [8.847, 23.876, 42.21], radius: 1.927}
      - {center: [24.649, 26.869, 20.463], radius: 2.04}
      - {center: [6.314, 26.237, 25.221], radius: 1.952}
    oracle: {waypoints: [[12.579, 42.796, 30.641], [12.75, 29.25, 25.75], [12.785, 8.286, 25.659]], planned_length: 35.3672, driven_length: 34.4134, optimal_time: 11.4711, step_limit: 69, oracle_steps: 37, min_clearance: 2.6764, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5139, average_visibility: 6.9176, dispersion: 0.8298, characteristic_dimension: 9.6682, tortuosity: 1.0143, trap_depth: 0.0, score: 0.2232}
  - name: forest3d-medium-044
    dim: 3
    family: forest3d
    tier: medium
    step_limit: 63
    start: {position: [34.845, 43.326, 16.153], heading: -2.587, pitch: 0.0}
    target: {center: [11.609, 24.207, 25.985], radius: 2.0}
    obstacles:
      - {center: [17.732, 48.181, 9.541], radius: 2.29}
      - {center: [37.232, 32.235, 27.109], radius: 2.91}
      - {center: [22.252, 31.679, 35.264], radius: 1.532}
      - {center: [24.977, 29.125, 8.745], radius: 2.661}
      - {center: [27.161, 22.246, 20.267], radius: 1.743}
      - {center: [26.339, 30.171, 27.624], radius: 2.368}
      - {center: [26.859, 20.363, 29.242], radius: 2.862}
      - {center: [5.141, 34.838, 19.231], radius: 1.68}
      - {center: [18.146, 18.799, 11.616], radius: 1.916}
      - {center: [17.962, 23.805, 18.773], radius: 1.804}
      - {center: [13.973, 43.094, 17.107], radius: 1.91}
      - {center: [14.622, 32.202, 31.855], radius: 1.575}
      - {center: [24.357, 45.178, 27.301], radius: 2.22}
      - {center: [7.516, 28.43, 12.339], radius: 1.666}
      - {center: [21.417, 33.041, 19.928], radius: 2.3}
      - {center: [10.833, 37.148, 26.079], radius: 1.835}
      - {center: [37.174, 32.328, 14.007], radius: 2.743}
      - {center: [26.743, 40.79, 11.959], radius: 2.1}
      - {center: [33.595, 42.5, 30.918], radius: 2.892}
      - {center: [34.929, 25.503, 21.114], radius: 1.704}
      - {center: [21.798, 46.583, 18.69], radius: 1.68}
    oracle: {waypoints: [[34.845, 43.326, 16.153], [22.25, 31.75, 25.25], [11.609, 24.207, 25.985]], planned_length: 32.4391, driven_length: 31.1552, optimal_time: 10.3851, step_limit: 63, oracle_steps: 35, min_clearance: 2.4986, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5212, average_visibility: 6.9134, dispersion: 0.7939, characteristic_dimension: 9.5745, tortuosity: 1.0247, trap_depth: 0.0, score: 0.2254}
  - name: forest3d-medium-045
    dim: 3
    family: forest3d
    tier: medium
    step_limit: 68
    start: {position: [11.154, 26.671, 39.451], heading: 0.79, pitch: 0.0}
    target: {center: [40.659, 40.558, 39.36], radius: 2.0}
    obstacles:
      - {center: [17.545, 37.316, 42.021], radius: 2.206}
      - {center: [23.138, 20.504, 40.005], radius: 2.466}
      - {center: [27.307, 38.978, 40.32], radius: 2.344}
      - {center: [37.83, 30.179, 36.888], radius: 1.701}
      - {center: [30.973, 24.848, 44.499], radius: 1.549}
      - {center: [20.907, 40.353, 27.654], radius: 1.93}
      - {center: [25.12, 30.607, 36.524], radius: 2.537}
      - {center: [14.832, 30.262, 27.754], radius: 1.733}
      - {center: [20.704, 46.713, 39.842], radius: 2.545}
      - {center: [29.385, 45.461, 31.757], radius: 2.957}
      - {center: [29.036, 19.499, 29.112], radius: 1.913}
      - {center: [28.18, 49.028, 48.157], radius: 2.138}
      - {center: [37.468, 38.231, 26.354], radius: 2.055}
      - {center: [29.493, 32.388, 26.931], radius: 2.687}
      - {center: [14.764, 40.532, 33.666], radius: 2.043}
      - {center: [37.267, 26.887, 28.648], radius: 1.64}
      - {center: [35.24, 43.288, 49.735], radius: 2.135}
    oracle: {waypoints: [[11.154, 26.671, 39.451], [26.75, 26.25, 39.25], [27.75, 27.25, 39.25], [28.25, 27.75, 39.25], [40.659, 40.558, 39.36]], planned_length: 35.558, driven_length: 33.7866, optimal_time: 11.2622, step_limit: 68, oracle_steps: 38, min_clearance: 2.3521, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.4997, average_visibility: 6.91, dispersion: 0.8426, characteristic_dimension: 6.8779, tortuosity: 1.0904, trap_depth: 0.0, score: 0.2778}
  - name: forest3d-medium-046
    dim: 3
    family: forest3d
    tier: medium
    step_limit: 59
    start: {position: [6.786, 38.981, 5.692], heading: -0.711, pitch: 0.0}
    target: {center: [24.546, 13.922, 6.843], radius: 2.0}
    obstacles:
      - {center: [11.985, 13.607, 12.46], radius: 2.657}
      - {center: [26.869, 32.836, 12.176], radius: 1.923}
      - {center: [17.411, 40.008, 18.489], radius: 2.283}
      - {center: [34.337, 23.964, 1.807], radius: 2.612}
      - {center: [13.582, 20.334, 19.972], radius: 2.032}
      - {center: [17.756, 36.161, 4.709], radius: 2.516}
      - {center: [11.521, 22.573, 4.914], radius: 2.824}
      - {center: [9.461, 30.605, 16.163], radius: 2.972}
      - {center: [27.372, 20.355, 8.657], radius: 2.467}
      - {center: [5.151, 29.485, 4.801], radius: 1.987}
      - {center: [30.577, 24.993, 20.235], radius: 2.956}
      - {center: [22.972, 30.124, 19.424], radius: 1.607}
      - {center: [12.852, 7.993, 2.257], radius: 2.234}
      - {center: [3.829, 22.641, 10.983], radius: 2.28}
    oracle: {waypoints: [[6.786, 38.981, 5.692], [24.546, 13.922, 6.843]], planned_length: 30.7359, driven_length: 29.4154, optimal_time: 9.8051, step_limit: 59, oracle_steps: 30, min_clearance: 3.1413, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.9683, average_visibility: 6.8414, dispersion: 2.7527, characteristic_dimension: 10.1962, tortuosity: 1.0, trap_depth: 0.0, score: 0.2409}
  - name: forest3d-medium-047
    dim: 3
    family: forest3d
    tier: medium
    step_limit: 67
    start: {position: [39.492, 27.713, 14.179], heading: -3.004, pitch: 0.0}
    target: {center: [6.588, 30.503, 7.422], radius: 2.0}
    obstacles:
      - {center: [24.621, 35.163, 11.802], radius: 2.752}
      - {center: [27.88, 40.75, 4.29], radius: 1.638}
      - {center: [31.583, 17.94, 0.98], radius: 2.754}
      - {center: [17.703, 23.255, 5.675], radius: 2.508}
      - {center: [20.864, 21.847, 20.96], radius: 1.995}
      - {center: [33.665, 40.512, 20.326], radius: 1.85}
      - {center: [23.932, 42.679, 19.38], radius: 2.509}
      - {center: [8.672, 38.719, 16.173], radius: 1.953}
      - {center: [12.53, 31.968, 21.582], radius: 2.54}
      - {center: [19.35, 31.723, 1.138], radius: 2.017}
      - {center: [14.495, 41.315, 4.464], radius: 2.898}
      - {center: [27.127, 18.645, 10.465], radius: 2.107}
      - {center: [7.22, 22.715, 17.345], radius: 2.969}
      - {center: [30.805, 20.367, 21.763], radius: 2.234}
      - {center: [32.92, 31.436, 11.503], radius: 1.677}
      - {center: [11.542, 31.134, 10.345], radius: 1.921}
      - {center: [30.45, 29.046, 22.88], radius: 1.527}
      - {center: [9.263, 17.262, 2.638], radius: 2.693}
      - {center: [18.434, 18.009, 13.686], radius: 1.595}
    oracle: {waypoints: [[39.492, 27.713, 14.179], [32.25, 27.75, 13.75], [11.25, 27.75, 7.25], [9.25, 28.75, 7.25], [6.588, 30.503, 7.422]], planned_length: 34.6658, driven_length: 33.2201, optimal_time: 11.0734, step_limit: 67, oracle_steps: 35, min_clearance: 2.5824, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5007, average_visibility: 6.9105, dispersion: 0.8619, characteristic_dimension: 9.5861, tortuosity: 1.0285, trap_depth: 0.0, score: 0.2279}
  - name: forest3d-medium-048
    dim: 3
    family: forest3d
    tier: medium
    step_limit: 65
    start: {position: [35.913, 26.155, 14.534], heading: -2.301, pitch: 0.0}
    target: {center: [8.875, 12.608, 13.159], radius: 2.0}
    obstacles:
      - {center: [13.677, 8.672, 12.374], radius: 1.924}
      - {center: [33.894, 14.013, 16.832], radius: 2.021}
      - {center: [10.545, 25.715, 4.552], radius: 2.262}
      - {center: [23.912, 12.487, 20.686], radius: 2.757}
      - {center: [28.61, 31.097, 6.928], radius: 2.843}
      - {center: [7.838, 26.598, 16.035], radius: 2.183}
      - {center: [30.145, 23.775, 14.987], radius: 2.244}
      - {center: [21.26, 23.306, 11.465], radius: 2.612}
      - {center: [22.003, 4.309, 13.656], radius: 1.793}
      - {center: [18.647, 31.903, 21.539], radius: 2.581}
      - {center: [24.496, 16.031, 3.2], radius: 2.544}
      - {center: [7.865, 20.879, 24.779], radius: 1.973}
      - {center: [19.363, 21.114, 21.077], radius: 2.374}
      - {center: [32.05, 18.078, 7.932], radius: 1.879}
      - {center: [13.659, 10.034, 2.328], radius: 2.718}
      - {center: [29.904, 22.602, 25.537], radius: 1.5}
      - {center: [36.762, 8.718, 9.133], radius: 1.617}
      - {center: [28.79, 7.751, 3.809], radius: 2.209}
    oracle: {waypoints: [[35.913, 26.155, 14.534], [34.25, 21.25, 13.25], [22.75, 13.25, 13.25], [12.25, 13.25, 13.25], [8.875, 12.608, 13.159]], planned_length: 33.2817, driven_length: 32.3314, optimal_time: 10.7771, step_limit: 65, oracle_steps: 36, min_clearance: 2.324, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5027, average_visibility: 6.8265, dispersion: 1.3481, characteristic_dimension: 9.8158, tortuosity: 1.0994, trap_depth: 0.0, score: 0.247}
  - name: forest3d-medium-049
    dim: 3
    family: forest3d
    tier: medium
    step_limit: 63
    start: {position: [34.79, 20.236, 21.27], heading: -2.468, pitch: 0.0}
    target: {center: [7.993, 5.489, 18.641], radius: 2.0}
    obstacles:
      - {center: [20.116, 28.552, 20.956], radius: 2.95}
      - {center: [16.698, 10.591, 18.44], radius: 2.296}
      - {center: [7.377, 13.247, 27.72], radius: 1.899}
      - {center: [12.281, 4.602, 32.949], radius: 1.846}
      - {center: [17.122, 12.486, 7.47], radius: 2.67}
      - {center: [29.399, 11.765, 20.235], radius: 1.621}
      - {center: [33.049, 5.196, 24.682], radius: 2.229}
      - {center: [3.044, 21.597, 15.909], radius: 1.516}
      - {center: [24.473, 25.062, 29.68], radius: 2.892}
      - {center: [21.458, 10.006, 30.929], radius: 2.487}
      - {center: [28.536, 18.226, 36.159], radius: 2.339}
      - {center: [31.91, 14.588, 5.756], radius: 1.933}
      - {center: [23.757, 4.085, 17.172], radius: 1.772}
      - {center: [10.026, 20.071, 21.534], radius: 2.7}
      - {center: [28.88, 22.052, 17.729], radius: 2.488}
      - {center: [28.383, 25.267, 8.782], radius: 2.015}
      - {center: [15.976, 17.964, 29.418], radius: 2.063}
    oracle: {waypoints: [[34.79, 20.236, 21.27], [25.75, 14.25, 21.25], [19.75, 7.75, 21.25], [17.75, 5.75, 19.75], [7.993, 5.489, 18.641]], planned_length: 32.713, driven_length: 31.2999, optimal_time: 10.4333, step_limit: 63, oracle_steps: 36, min_clearance: 2.6934, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5198, average_visibility: 6.8213, dispersion: 1.4899, characteristic_dimension: 8.6262, tortuosity: 1.0656, trap_depth: 0.0, score: 0.2627}
