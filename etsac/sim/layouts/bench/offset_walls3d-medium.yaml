layouts:
  - name: offset_walls3d-medium-000
    dim: 3
    family: offset_walls3d
    tier: medium
    step_limit: 70
    start: {position: [11.588, 19.528, 20.866], heading: 1.094, pitch: 0.0}
    target: {center: [37.419, 37.387, 9.67], radius: 2.0}
    obstacles:
      - {center: [8.965, 33.259, 0.881], radius: 3.7}
      - {center: [11.972, 29.317, 1.531], radius: 3.7}
      - {center: [14.979, 25.376, 2.181], radius: 3.7}
      - {center: [17.986, 21.434, 2.831], radius: 3.7}
      - {center: [20.993, 17.493, 3.481], radius: 3.7}
      - {center: [24.0, 13.551, 4.131], radius: 3.7}
      - {center: [27.007, 9.609, 4.782], radius: 3.7}
      - {center: [9.941, 34.772, 5.545], radius: 3.7}
      - {center: [12.948, 30.831, 6.195], radius: 3.7}
      - {center: [21.968, 19.006, 8.146], radius: 3.7}
      - {center: [24.975, 15.064, 8.796], radius: 3.7}
      - {center: [27.982, 11.123, 9.446], radius: 3.7}
      - {center: [10.916, 36.286, 10.21], radius: 3.7}
      - {center: [13.923, 32.344, 10.86], radius: 3.7}
      - {center: [22.944, 20.519, 12.81], radius: 3.7}
      - {center: [25.951, 16.578, 13.461], radius: 3.7}
      - {center: [28.957, 12.636, 14.111], radius: 3.7}
      - {center: [11.891, 37.799, 14.874], radius: 3.7}
      - {center: [14.898, 33.858, 15.525], radius: 3.7}
      - {center: [23.919, 22.033, 17.475], radius: 3.7}
      - {center: [26.926, 18.091, 18.125], radius: 3.7}
      - {center: [29.933, 14.15, 18.775], radius: 3.7}
      - {center: [12.867, 39.313, 19.539], radius: 3.7}
      - {center: [15.874, 35.371, 20.189], radius: 3.7}
      - {center: [18.881, 31.43, 20.839], radius: 3.7}
      - {center: [21.887, 27.488, 21.489], radius: 3.7}
      - {center: [24.894, 23.546, 22.14], radius: 3.7}
      - {center: [27.901, 19.605, 22.79], radius: 3.7}
      - {center: [30.908, 15.663, 23.44], radius: 3.7}
      - {center: [13.842, 40.826, 24.204], radius: 3.7}
      - {center: [16.849, 36.885, 24.854], radius: 3.7}
      - {center: [19.856, 32.943, 25.504], radius: 3.7}
      - {center: [22.863, 29.001, 26.154], radius: 3.7}
      - {center: [25.87, 25.06, 26.804], radius: 3.7}
      - {center: [28.877, 21.118, 27.454], radius: 3.7}
      - {center: [31.884, 17.177, 28.104], radius: 3.7}
      - {center: [14.817, 42.34, 28.868], radius: 3.7}
      - {center: [17.824, 38.398, 29.518], radius: 3.7}
      - {center: [20.831, 34.456, 30.168], radius: 3.7}
      - {center: [23.838, 30.515, 30.818], radius: 3.7}
      - {center: [26.845, 26.573, 31.469], radius: 3.7}
      - {center: [29.852, 22.632, 32.119], radius: 3.7}
      - {center: [32.859, 18.69, 32.769], radius: 3.7}
      - {center: [33.297, 19.979, 0.102], radius: 3.7}
      - {center: [36.304, 16.037, 0.752], radius: 3.7}
      - {center: [19.238, 41.2, 1.516], radius: 3.7}
      - {center: [22.245, 37.259, 2.166], radius: 3.7}
      - {center: [25.252, 33.317, 2.816], radius: 3.7}
      - {center: [28.259, 29.376, 3.466], radius: 3.7}
      - {center: [31.266, 25.434, 4.116], radius: 3.7}
      - {center: [34.273, 21.492, 4.766], radius: 3.7}
      - {center: [37.279, 17.551, 5.416], radius: 3.7}
      - {center: [20.213, 42.714, 6.18], radius: 3.7}
      - {center: [23.22, 38.772, 6.83], radius: 3.7}
      - {center: [26.227, 34.831, 7.48], radius: 3.7}
      - {center: [29.234, 30.889, 8.131], radius: 3.7}
      - {center: [32.241, 26.947, 8.781], radius: 3.7}
      - {center: [35.248, 23.006, 9.431], radius: 3.7}
      - {center: [38.255, 19.064, 10.081], radius: 3.7}
      - {center: [21.189, 44.227, 10.845], radius: 3.7}
      - {center: [24.196, 40.286, 11.495], radius: 3.7}
      - {center: [27.203, 36.344, 12.145], radius: 3.7}
      - {center: [36.223, 24.519, 14.095], radius: 3.7}
      - {center: [39.23, 20.578, 14.745], radius: 3.7}
      - {center: [22.164, 45.741, 15.509], radius: 3.7}
      - {center: [25.171, 41.799, 16.159], radius: 3.7}
      - {center: [28.178, 37.858, 16.809], radius: 3.7}
      - {center: [37.199, 26.033, 18.76], radius: 3.7}
      - {center: [40.206, 22.091, 19.41], radius: 3.7}
      - {center: [23.139, 47.254, 20.174], radius: 3.7}
      - {center: [26.146, 43.313, 20.824], radius: 3.7}
      - {center: [29.153, 39.371, 21.474], radius: 3.7}
      - {center: [38.174, 27.546, 23.424], radius: 3.7}
      - {center: [41.181, 23.605, 24.075], radius: 3.7}
      - {center: [24.115, 48.768, 24.838], radius: 3.7}
      - {center: [27.122, 44.826, 25.488], radius: 3.7}
      - {center: [30.129, 40.885, 26.139], radius: 3.7}
      - {center: [33.136, 36.943, 26.789], radius: 3.7}
      - {center: [36.142, 33.001, 27.439], radius: 3.7}
      - {center: [39.149, 29.06, 28.089], radius: 3.7}
      - {center: [42.156, 25.118, 28.739], radius: 3.7}
    oracle: {waypoints: [[11.588, 19.528, 20.866], [21.25, 29.25, 14.25], [29.75, 29.75, 14.25], [31.25, 31.25, 14.25], [37.419, 37.387, 9.67]], planned_length: 35.6892, driven_length: 34.7663, optimal_time: 11.5888, step_limit: 70, oracle_steps: 43, min_clearance: 2.4917, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5298, average_visibility: 6.4881, dispersion: 2.6528, characteristic_dimension: 8.2244, tortuosity: 1.0705, trap_depth: 0.0, score: 0.3014}
  - name: offset_walls3d-medium-001
    dim: 3
    family: offset_walls3d
    tier: medium
    step_limit: 72
    start: {position: [9.455, 10.367, 24.786], heading: -0.29, pitch: 0.0}
    target: {center: [44.624, 7.839, 18.742], radius: 2.0}
    obstacles:
      - {center: [19.857, 0.971, 30.109], radius: 3.7}
      - {center: [20.758, 2.03, 34.912], radius: 3.7}
      - {center: [21.66, 3.088, 39.715], radius: 3.7}
      - {center: [16.411, 1.612, 9.794], radius: 3.7}
      - {center: [17.313, 2.67, 14.596], radius: 3.7}
      - {center: [18.214, 3.728, 19.399], radius: 3.7}
      - {center: [21.82, 7.962, 38.611], radius: 3.7}
      - {center: [16.572, 6.486, 8.689], radius: 3.7}
      - {center: [17.473, 7.544, 13.492], radius: 3.7}
      - {center: [18.375, 8.602, 18.295], radius: 3.7}
      - {center: [21.981, 12.836, 37.506], radius: 3.7}
      - {center: [16.732, 11.359, 7.585], radius: 3.7}
      - {center: [17.634, 12.418, 12.388], radius: 3.7}
      - {center: [18.535, 13.476, 17.191], radius: 3.7}
      - {center: [19.437, 14.535, 21.994], radius: 3.7}
      - {center: [21.24, 16.651, 31.599], radius: 3.7}
      - {center: [22.141, 17.71, 36.402], radius: 3.7}
      - {center: [16.893, 16.233, 6.481], radius: 3.7}
      - {center: [17.794, 17.292, 11.284], radius: 3.7}
      - {center: [18.696, 18.35, 16.087], radius: 3.7}
      - {center: [19.597, 19.409, 20.889], radius: 3.7}
      - {center: [20.499, 20.467, 25.692], radius: 3.7}
      - {center: [21.4, 21.525, 30.495], radius: 3.7}
      - {center: [22.302, 22.584, 35.298], radius: 3.7}
      - {center: [17.054, 21.107, 5.377], radius: 3.7}
      - {center: [17.955, 22.166, 10.18], radius: 3.7}
      - {center: [18.857, 23.224, 14.982], radius: 3.7}
      - {center: [19.758, 24.282, 19.785], radius: 3.7}
      - {center: [20.66, 25.341, 24.588], radius: 3.7}
      - {center: [21.561, 26.399, 29.391], radius: 3.7}
      - {center: [22.463, 27.458, 34.194], radius: 3.7}
      - {center: [31.654, 0.123, 28.082], radius: 3.7}
      - {center: [32.555, 1.182, 32.884], radius: 3.7}
      - {center: [33.457, 2.24, 37.687], radius: 3.7}
      - {center: [28.208, 0.764, 7.766], radius: 3.7}
      - {center: [29.11, 1.822, 12.569], radius: 3.7}
      - {center: [30.913, 3.939, 22.175], radius: 3.7}
      - {center: [31.814, 4.997, 26.977], radius: 3.7}
      - {center: [32.716, 6.056, 31.78], radius: 3.7}
      - {center: [33.617, 7.114, 36.583], radius: 3.7}
      - {center: [28.369, 5.638, 6.662], radius: 3.7}
      - {center: [31.975, 9.871, 25.873], radius: 3.7}
      - {center: [32.876, 10.93, 30.676], radius: 3.7}
      - {center: [33.778, 11.988, 35.479], radius: 3.7}
      - {center: [28.529, 10.511, 5.558], radius: 3.7}
      - {center: [32.135, 14.745, 24.769], radius: 3.7}
      - {center: [33.037, 15.803, 29.572], radius: 3.7}
      - {center: [33.938, 16.862, 34.375], radius: 3.7}
      - {center: [28.69, 15.385, 4.454], radius: 3.7}
      - {center: [29.591, 16.444, 9.256], radius: 3.7}
      - {center: [30.493, 17.502, 14.059], radius: 3.7}
      - {center: [31.394, 18.561, 18.862], radius: 3.7}
      - {center: [32.296, 19.619, 23.665], radius: 3.7}
      - {center: [33.197, 20.677, 28.468], radius: 3.7}
      - {center: [34.099, 21.736, 33.27], radius: 3.7}
      - {center: [28.851, 20.259, 3.349], radius: 3.7}
      - {center: [29.752, 21.318, 8.152], radius: 3.7}
      - {center: [30.654, 22.376, 12.955], radius: 3.7}
      - {center: [31.555, 23.434, 17.758], radius: 3.7}
      - {center: [32.457, 24.493, 22.561], radius: 3.7}
      - {center: [33.358, 25.551, 27.363], radius: 3.7}
      - {center: [34.26, 26.61, 32.166], radius: 3.7}
    oracle: {waypoints: [[9.455, 10.367, 24.786], [19.75, 8.75, 24.75], [30.25, 9.25, 18.75], [44.624, 7.839, 18.742]], planned_length: 36.9681, driven_length: 35.9914, optimal_time: 11.9971, step_limit: 72, oracle_steps: 41, min_clearance: 2.4584, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5111, average_visibility: 6.5645, dispersion: 2.1432, characteristic_dimension: 8.2894, tortuosity: 1.0334, trap_depth: 0.0641, score: 0.2845}
  - name: offset_walls3d-medium-002
    dim: 3
    family: offset_walls3d
    tier: medium
    step_limit: 76
    start: {position: [17.705, 39.32, 29.708], heading: -0.731, pitch: 0.0}
    target: {center: [36.516, 13.099, 19.806], radius: 2.0}
    obstacles:
      - {center: [37.98, 32.995, 42.209], radius: 3.7}
      - {center: [37.693, 34.578, 37.475], radius: 3.7}
      - {center: [37.407, 36.16, 32.741], radius: 3.7}
      - {center: [37.121, 37.742, 28.006], radius: 3.7}
      - {center: [36.834, 39.325, 23.272], radius: 3.7}
      - {center: [36.548, 40.907, 18.538], radius: 3.7}
      - {center: [36.262, 42.49, 13.803], radius: 3.7}
      - {center: [33.838, 30.273, 41.55], radius: 3.7}
      - {center: [33.552, 31.855, 36.816], radius: 3.7}
      - {center: [33.265, 33.438, 32.081], radius: 3.7}
      - {center: [32.406, 38.185, 17.878], radius: 3.7}
      - {center: [32.12, 39.767, 13.144], radius: 3.7}
      - {center: [29.696, 27.551, 40.891], radius: 3.7}
      - {center: [29.41, 29.133, 36.156], radius: 3.7}
      - {center: [28.265, 35.463, 17.219], radius: 3.7}
      - {center: [27.978, 37.045, 12.485], radius: 3.7}
      - {center: [25.554, 24.828, 40.231], radius: 3.7}
      - {center: [25.268, 26.411, 35.497], radius: 3.7}
      - {center: [24.982, 27.993, 30.763], radius: 3.7}
      - {center: [24.409, 31.158, 21.294], radius: 3.7}
      - {center: [24.123, 32.74, 16.56], radius: 3.7}
      - {center: [23.836, 34.323, 11.825], radius: 3.7}
      - {center: [21.413, 22.106, 39.572], radius: 3.7}
      - {center: [21.126, 23.688, 34.838], radius: 3.7}
      - {center: [20.84, 25.271, 30.103], radius: 3.7}
      - {center: [20.554, 26.853, 25.369], radius: 3.7}
      - {center: [20.267, 28.436, 20.635], radius: 3.7}
      - {center: [19.981, 30.018, 15.9], radius: 3.7}
      - {center: [19.695, 31.6, 11.166], radius: 3.7}
      - {center: [17.271, 19.384, 38.913], radius: 3.7}
      - {center: [16.985, 20.966, 34.178], radius: 3.7}
      - {center: [16.698, 22.549, 29.444], radius: 3.7}
      - {center: [16.412, 24.131, 24.709], radius: 3.7}
      - {center: [16.126, 25.713, 19.975], radius: 3.7}
      - {center: [15.839, 27.296, 15.241], radius: 3.7}
      - {center: [15.553, 28.878, 10.506], radius: 3.7}
      - {center: [13.129, 16.661, 38.253], radius: 3.7}
      - {center: [12.843, 18.244, 33.519], radius: 3.7}
      - {center: [12.556, 19.826, 28.784], radius: 3.7}
      - {center: [12.27, 21.409, 24.05], radius: 3.7}
      - {center: [11.984, 22.991, 19.316], radius: 3.7}
      - {center: [11.697, 24.573, 14.581], radius: 3.7}
      - {center: [11.411, 26.156, 9.847], radius: 3.7}
      - {center: [44.667, 23.674, 38.689], radius: 3.7}
      - {center: [44.381, 25.256, 33.955], radius: 3.7}
      - {center: [44.094, 26.839, 29.221], radius: 3.7}
      - {center: [43.808, 28.421, 24.486], radius: 3.7}
      - {center: [43.522, 30.003, 19.752], radius: 3.7}
      - {center: [43.235, 31.586, 15.018], radius: 3.7}
      - {center: [42.949, 33.168, 10.283], radius: 3.7}
      - {center: [40.525, 20.951, 38.03], radius: 3.7}
      - {center: [40.239, 22.534, 33.296], radius: 3.7}
      - {center: [39.953, 24.116, 28.561], radius: 3.7}
      - {center: [39.666, 25.699, 23.827], radius: 3.7}
      - {center: [39.38, 27.281, 19.093], radius: 3.7}
      - {center: [39.094, 28.863, 14.358], radius: 3.7}
      - {center: [38.807, 30.446, 9.624], radius: 3.7}
      - {center: [36.383, 18.229, 37.371], radius: 3.7}
      - {center: [36.097, 19.812, 32.636], radius: 3.7}
      - {center: [35.811, 21.394, 27.902], radius: 3.7}
      - {center: [35.524, 22.976, 23.168], radius: 3.7}
      - {center: [35.238, 24.559, 18.433], radius: 3.7}
      - {center: [34.952, 26.141, 13.699], radius: 3.7}
      - {center: [34.665, 27.723, 8.965], radius: 3.7}
      - {center: [32.242, 15.507, 36.711], radius: 3.7}
      - {center: [31.955, 17.089, 31.977], radius: 3.7}
      - {center: [31.669, 18.672, 27.243], radius: 3.7}
      - {center: [31.096, 21.836, 17.774], radius: 3.7}
      - {center: [30.81, 23.419, 13.04], radius: 3.7}
      - {center: [30.524, 25.001, 8.305], radius: 3.7}
      - {center: [28.1, 12.785, 36.052], radius: 3.7}
      - {center: [27.814, 14.367, 31.318], radius: 3.7}
      - {center: [26.668, 20.696, 12.38], radius: 3.7}
      - {center: [26.382, 22.279, 7.646], radius: 3.7}
      - {center: [23.958, 10.062, 35.393], radius: 3.7}
      - {center: [23.672, 11.645, 30.658], radius: 3.7}
      - {center: [22.813, 16.392, 16.455], radius: 3.7}
      - {center: [22.526, 17.974, 11.721], radius: 3.7}
      - {center: [22.24, 19.556, 6.986], radius: 3.7}
      - {center: [19.816, 7.34, 34.733], radius: 3.7}
      - {center: [19.53, 8.922, 29.999], radius: 3.7}
      - {center: [19.244, 10.505, 25.264], radius: 3.7}
      - {center: [18.957, 12.087, 20.53], radius: 3.7}
      - {center: [18.671, 13.669, 15.796], radius: 3.7}
      - {center: [18.385, 15.252, 11.061], radius: 3.7}
      - {center: [18.098, 16.834, 6.327], radius: 3.7}
    oracle: {waypoints: [[17.705, 39.32, 29.708], [27.75, 32.25, 26.75], [28.75, 29.25, 25.75], [27.25, 19.75, 22.75], [29.25, 16.75, 21.25], [36.516, 13.099, 19.806]], planned_length: 38.1901, driven_length: 37.5298, optimal_time: 12.5099, step_limit: 76, oracle_steps: 43, min_clearance: 2.5565, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5151, average_visibility: 6.5182, dispersion: 2.645, characteristic_dimension: 7.1514, tortuosity: 1.1314, trap_depth: 0.0, score: 0.3256}
  - name: offset_walls3d-medium-003
    dim: 3
    family: offset_walls3d
    tier: medium
    step_limit: 69
    start: {position: [8.789, 5.723, 43.38], heading: 1.373, pitch: 0.0}
    target: {center: [21.609, 37.02, 42.036], radius: 2.0}
    obstacles:
      - {center: [26.181, 8.45, 47.836], radius: 3.7}
      - {center: [21.556, 10.347, 47.897], radius: 3.7}
      - {center: [7.679, 16.04, 48.082], radius: 3.7}
      - {center: [3.053, 17.937, 48.144], radius: 3.7}
      - {center: [26.049, 8.29, 42.84], radius: 3.7}
      - {center: [21.423, 10.187, 42.902], radius: 3.7}
      - {center: [7.547, 15.879, 43.087], radius: 3.7}
      - {center: [2.921, 17.777, 43.148], radius: 3.7}
      - {center: [25.917, 8.13, 37.844], radius: 3.7}
      - {center: [21.291, 10.027, 37.906], radius: 3.7}
      - {center: [16.666, 11.924, 37.968], radius: 3.7}
      - {center: [12.04, 13.822, 38.029], radius: 3.7}
      - {center: [7.414, 15.719, 38.091], radius: 3.7}
      - {center: [2.789, 17.617, 38.153], radius: 3.7}
      - {center: [25.784, 7.969, 32.849], radius: 3.7}
      - {center: [21.159, 9.867, 32.91], radius: 3.7}
      - {center: [16.533, 11.764, 32.972], radius: 3.7}
      - {center: [11.908, 13.662, 33.034], radius: 3.7}
      - {center: [7.282, 15.559, 33.095], radius: 3.7}
      - {center: [2.656, 17.456, 33.157], radius: 3.7}
      - {center: [25.652, 7.809, 27.853], radius: 3.7}
      - {center: [21.027, 9.707, 27.915], radius: 3.7}
      - {center: [16.401, 11.604, 27.976], radius: 3.7}
      - {center: [11.775, 13.501, 28.038], radius: 3.7}
      - {center: [7.15, 15.399, 28.1], radius: 3.7}
      - {center: [2.524, 17.296, 28.161], radius: 3.7}
      - {center: [30.726, 19.546, 47.36], radius: 3.7}
      - {center: [26.101, 21.443, 47.421], radius: 3.7}
      - {center: [21.475, 23.34, 47.483], radius: 3.7}
      - {center: [16.85, 25.238, 47.545], radius: 3.7}
      - {center: [12.224, 27.135, 47.606], radius: 3.7}
      - {center: [7.598, 29.033, 47.668], radius: 3.7}
      - {center: [2.973, 30.93, 47.73], radius: 3.7}
      - {center: [30.594, 19.385, 42.364], radius: 3.7}
      - {center: [25.969, 21.283, 42.426], radius: 3.7}
      - {center: [21.343, 23.18, 42.487], radius: 3.7}
      - {center: [7.466, 28.872, 42.672], radius: 3.7}
      - {center: [2.841, 30.77, 42.734], radius: 3.7}
      - {center: [30.462, 19.225, 37.368], radius: 3.7}
      - {center: [25.836, 21.123, 37.43], radius: 3.7}
      - {center: [21.211, 23.02, 37.492], radius: 3.7}
      - {center: [7.334, 28.712, 37.676], radius: 3.7}
      - {center: [2.708, 30.61, 37.738], radius: 3.7}
      - {center: [30.33, 19.065, 32.373], radius: 3.7}
      - {center: [25.704, 20.962, 32.434], radius: 3.7}
      - {center: [21.078, 22.86, 32.496], radius: 3.7}
      - {center: [7.202, 28.552, 32.681], radius: 3.7}
      - {center: [2.576, 30.449, 32.742], radius: 3.7}
      - {center: [30.197, 18.905, 27.377], radius: 3.7}
      - {center: [25.572, 20.802, 27.439], radius: 3.7}
      - {center: [20.946, 22.7, 27.5], radius: 3.7}
      - {center: [16.32, 24.597, 27.562], radius: 3.7}
      - {center: [11.695, 26.494, 27.623], radius: 3.7}
      - {center: [7.069, 28.392, 27.685], radius: 3.7}
      - {center: [2.444, 30.289, 27.747], radius: 3.7}
    oracle: {waypoints: [[8.789, 5.723, 43.38], [14.25, 12.25, 43.75], [14.75, 15.75, 43.75], [15.25, 25.25, 41.25], [21.609, 37.02, 42.036]], planned_length: 35.291, driven_length: 34.2385, optimal_time: 11.4128, step_limit: 69, oracle_steps: 38, min_clearance: 2.313, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5083, average_visibility: 6.4218, dispersion: 2.9324, characteristic_dimension: 7.7585, tortuosity: 1.0426, trap_depth: 0.033, score: 0.3131}
  - name: offset_walls3d-medium-004
    dim: 3
    family: offset_walls3d
    tier: medium
    step_limit: 77
    start: {position: [24.068, 32.493, 26.596], heading: -0.675, pitch: 0.0}
    target: {center: [43.189, 5.4, 21.937], radius: 2.0}
    obstacles:
      - {center: [15.271, 12.24, 34.778], radius: 3.7}
      - {center: [19.283, 14.811, 36.291], radius: 3.7}
      - {center: [23.295, 17.383, 37.804], radius: 3.7}
      - {center: [27.308, 19.954, 39.317], radius: 3.7}
      - {center: [31.32, 22.526, 40.83], radius: 3.7}
      - {center: [35.332, 25.097, 42.343], radius: 3.7}
      - {center: [39.345, 27.668, 43.856], radius: 3.7}
      - {center: [16.137, 13.662, 30.064], radius: 3.7}
      - {center: [20.149, 16.233, 31.577], radius: 3.7}
      - {center: [36.199, 26.519, 37.628], radius: 3.7}
      - {center: [40.211, 29.091, 39.141], radius: 3.7}
      - {center: [17.003, 15.084, 25.349], radius: 3.7}
      - {center: [21.016, 17.655, 26.862], radius: 3.7}
      - {center: [37.065, 27.941, 32.914], radius: 3.7}
      - {center: [41.077, 30.513, 34.426], radius: 3.7}
      - {center: [17.87, 16.506, 20.635], radius: 3.7}
      - {center: [21.882, 19.077, 22.147], radius: 3.7}
      - {center: [25.894, 21.649, 23.66], radius: 3.7}
      - {center: [33.919, 26.792, 26.686], radius: 3.7}
      - {center: [37.931, 29.363, 28.199], radius: 3.7}
      - {center: [41.943, 31.935, 29.712], radius: 3.7}
      - {center: [18.736, 17.928, 15.92], radius: 3.7}
      - {center: [22.748, 20.5, 17.433], radius: 3.7}
      - {center: [26.76, 23.071, 18.946], radius: 3.7}
      - {center: [30.773, 25.643, 20.459], radius: 3.7}
      - {center: [34.785, 28.214, 21.972], radius: 3.7}
      - {center: [38.797, 30.785, 23.484], radius: 3.7}
      - {center: [42.81, 33.357, 24.997], radius: 3.7}
      - {center: [19.602, 19.35, 11.205], radius: 3.7}
      - {center: [23.614, 21.922, 12.718], radius: 3.7}
      - {center: [27.627, 24.493, 14.231], radius: 3.7}
      - {center: [31.639, 27.065, 15.744], radius: 3.7}
      - {center: [35.651, 29.636, 17.257], radius: 3.7}
      - {center: [39.664, 32.208, 18.77], radius: 3.7}
      - {center: [43.676, 34.779, 20.283], radius: 3.7}
      - {center: [20.468, 20.772, 6.491], radius: 3.7}
      - {center: [24.481, 23.344, 8.004], radius: 3.7}
      - {center: [28.493, 25.915, 9.517], radius: 3.7}
      - {center: [32.505, 28.487, 11.03], radius: 3.7}
      - {center: [36.518, 31.058, 12.542], radius: 3.7}
      - {center: [40.53, 33.63, 14.055], radius: 3.7}
      - {center: [44.542, 36.201, 15.568], radius: 3.7}
      - {center: [22.123, 2.531, 33.109], radius: 3.7}
      - {center: [26.135, 5.102, 34.622], radius: 3.7}
      - {center: [30.147, 7.674, 36.134], radius: 3.7}
      - {center: [34.16, 10.245, 37.647], radius: 3.7}
      - {center: [38.172, 12.817, 39.16], radius: 3.7}
      - {center: [42.184, 15.388, 40.673], radius: 3.7}
      - {center: [46.197, 17.96, 42.186], radius: 3.7}
      - {center: [22.989, 3.953, 28.394], radius: 3.7}
      - {center: [27.001, 6.524, 29.907], radius: 3.7}
      - {center: [31.014, 9.096, 31.42], radius: 3.7}
      - {center: [35.026, 11.667, 32.933], radius: 3.7}
      - {center: [39.038, 14.239, 34.446], radius: 3.7}
      - {center: [43.051, 16.81, 35.959], radius: 3.7}
      - {center: [47.063, 19.382, 37.471], radius: 3.7}
      - {center: [23.855, 5.375, 23.68], radius: 3.7}
      - {center: [27.868, 7.946, 25.192], radius: 3.7}
      - {center: [31.88, 10.518, 26.705], radius: 3.7}
      - {center: [35.892, 13.089, 28.218], radius: 3.7}
      - {center: [39.905, 15.661, 29.731], radius: 3.7}
      - {center: [43.917, 18.232, 31.244], radius: 3.7}
      - {center: [47.929, 20.804, 32.757], radius: 3.7}
      - {center: [24.722, 6.797, 18.965], radius: 3.7}
      - {center: [28.734, 9.369, 20.478], radius: 3.7}
      - {center: [32.746, 11.94, 21.991], radius: 3.7}
      - {center: [40.771, 17.083, 25.016], radius: 3.7}
      - {center: [44.783, 19.654, 26.529], radius: 3.7}
      - {center: [48.795, 22.226, 28.042], radius: 3.7}
      - {center: [25.588, 8.219, 14.25], radius: 3.7}
      - {center: [29.6, 10.791, 15.763], radius: 3.7}
      - {center: [45.649, 21.077, 21.815], radius: 3.7}
      - {center: [49.662, 23.648, 23.328], radius: 3.7}
      - {center: [26.454, 9.641, 9.536], radius: 3.7}
      - {center: [30.466, 12.213, 11.049], radius: 3.7}
      - {center: [46.516, 22.499, 17.1], radius: 3.7}
      - {center: [27.32, 11.063, 4.821], radius: 3.7}
      - {center: [31.333, 13.635, 6.334], radius: 3.7}
      - {center: [35.345, 16.206, 7.847], radius: 3.7}
      - {center: [39.357, 18.778, 9.36], radius: 3.7}
      - {center: [43.37, 21.349, 10.873], radius: 3.7}
      - {center: [47.382, 23.921, 12.386], radius: 3.7}
    oracle: {waypoints: [[24.068, 32.493, 26.596], [29.25, 22.75, 29.25], [32.75, 18.75, 25.25], [35.75, 17.75, 21.25], [37.25, 16.25, 19.75], [38.75, 14.25, 19.75], [43.189, 5.4, 21.937]], planned_length: 38.3387, driven_length: 38.2732, optimal_time: 12.7577, step_limit: 77, oracle_steps: 51, min_clearance: 2.0197, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5137, average_visibility: 6.4549, dispersion: 2.6753, characteristic_dimension: 8.3613, tortuosity: 1.1449, trap_depth: 0.0, score: 0.3112}
  - name: offset_walls3d-medium-005
    dim: 3
    family: offset_walls3d
    tier: medium
    step_limit: 78
    start: {position: [33.888, 40.465, 36.135], heading: -1.896, pitch: 0.0}
    target: {center: [10.59, 14.031, 40.763], radius: 2.0}
    obstacles:
      - {center: [42.2, 20.941, 46.551], radius: 3.7}
      - {center: [40.542, 21.583, 41.878], radius: 3.7}
      - {center: [38.885, 22.226, 37.205], radius: 3.7}
      - {center: [37.228, 22.869, 32.531], radius: 3.7}
      - {center: [35.57, 23.511, 27.858], radius: 3.7}
      - {center: [33.913, 24.154, 23.185], radius: 3.7}
      - {center: [32.256, 24.796, 18.511], radius: 3.7}
      - {center: [38.807, 24.22, 48.205], radius: 3.7}
      - {center: [37.15, 24.863, 43.532], radius: 3.7}
      - {center: [35.493, 25.506, 38.859], radius: 3.7}
      - {center: [30.521, 27.433, 24.839], radius: 3.7}
      - {center: [28.863, 28.076, 20.165], radius: 3.7}
      - {center: [35.415, 27.5, 49.859], radius: 3.7}
      - {center: [33.757, 28.142, 45.186], radius: 3.7}
      - {center: [27.128, 30.713, 26.493], radius: 3.7}
      - {center: [25.471, 31.355, 21.819], radius: 3.7}
      - {center: [30.365, 31.422, 46.84], radius: 3.7}
      - {center: [28.708, 32.065, 42.167], radius: 3.7}
      - {center: [25.393, 33.35, 32.82], radius: 3.7}
      - {center: [23.736, 33.992, 28.147], radius: 3.7}
      - {center: [22.078, 34.635, 23.473], radius: 3.7}
      - {center: [26.972, 34.702, 48.494], radius: 3.7}
      - {center: [25.315, 35.344, 43.821], radius: 3.7}
      - {center: [23.658, 35.987, 39.147], radius: 3.7}
      - {center: [22.0, 36.629, 34.474], radius: 3.7}
      - {center: [20.343, 37.272, 29.801], radius: 3.7}
      - {center: [18.686, 37.914, 25.127], radius: 3.7}
      - {center: [21.923, 38.624, 45.475], radius: 3.7}
      - {center: [20.265, 39.266, 40.801], radius: 3.7}
      - {center: [18.608, 39.909, 36.128], radius: 3.7}
      - {center: [16.951, 40.551, 31.455], radius: 3.7}
      - {center: [15.293, 41.194, 26.781], radius: 3.7}
      - {center: [18.53, 41.903, 47.129], radius: 3.7}
      - {center: [16.873, 42.546, 42.455], radius: 3.7}
      - {center: [15.215, 43.188, 37.782], radius: 3.7}
      - {center: [13.558, 43.831, 33.109], radius: 3.7}
      - {center: [11.901, 44.473, 28.435], radius: 3.7}
      - {center: [34.333, 12.015, 48.114], radius: 3.7}
      - {center: [32.675, 12.658, 43.441], radius: 3.7}
      - {center: [31.018, 13.3, 38.767], radius: 3.7}
      - {center: [29.361, 13.943, 34.094], radius: 3.7}
      - {center: [27.704, 14.585, 29.42], radius: 3.7}
      - {center: [26.046, 15.228, 24.747], radius: 3.7}
      - {center: [24.389, 15.87, 20.074], radius: 3.7}
      - {center: [30.94, 15.295, 49.768], radius: 3.7}
      - {center: [29.283, 15.937, 45.095], radius: 3.7}
      - {center: [27.626, 16.58, 40.421], radius: 3.7}
      - {center: [25.968, 17.222, 35.748], radius: 3.7}
      - {center: [24.311, 17.865, 31.074], radius: 3.7}
      - {center: [22.654, 18.507, 26.401], radius: 3.7}
      - {center: [20.996, 19.15, 21.728], radius: 3.7}
      - {center: [25.89, 19.217, 46.749], radius: 3.7}
      - {center: [24.233, 19.859, 42.075], radius: 3.7}
      - {center: [22.576, 20.502, 37.402], radius: 3.7}
      - {center: [20.919, 21.144, 32.728], radius: 3.7}
      - {center: [19.261, 21.787, 28.055], radius: 3.7}
      - {center: [17.604, 22.43, 23.382], radius: 3.7}
      - {center: [22.498, 22.496, 48.403], radius: 3.7}
      - {center: [20.841, 23.139, 43.729], radius: 3.7}
      - {center: [17.526, 24.424, 34.382], radius: 3.7}
      - {center: [15.869, 25.066, 29.709], radius: 3.7}
      - {center: [14.211, 25.709, 25.036], radius: 3.7}
      - {center: [12.476, 28.346, 31.363], radius: 3.7}
      - {center: [10.819, 28.989, 26.69], radius: 3.7}
      - {center: [10.741, 30.983, 37.69], radius: 3.7}
      - {center: [9.084, 31.626, 33.017], radius: 3.7}
      - {center: [7.426, 32.268, 28.344], radius: 3.7}
      - {center: [10.663, 32.977, 48.691], radius: 3.7}
      - {center: [9.006, 33.62, 44.018], radius: 3.7}
      - {center: [7.349, 34.262, 39.344], radius: 3.7}
      - {center: [5.691, 34.905, 34.671], radius: 3.7}
      - {center: [4.034, 35.548, 29.998], radius: 3.7}
    oracle: {waypoints: [[33.888, 40.465, 36.135], [30.25, 30.75, 36.25], [28.75, 29.25, 36.25], [23.75, 27.75, 37.75], [18.25, 27.75, 39.75], [15.25, 25.25, 40.75], [10.59, 14.031, 40.763]], planned_length: 39.959, driven_length: 38.9195, optimal_time: 12.9732, step_limit: 78, oracle_steps: 44, min_clearance: 2.2077, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5231, average_visibility: 6.5565, dispersion: 2.4224, characteristic_dimension: 8.3992, tortuosity: 1.1244, trap_depth: 0.0803, score: 0.3019}
  - name: offset_walls3d-medium-006
    dim: 3
    family: offset_walls3d
    tier: medium
    step_limit: 76
    start: {position: [8.893, 10.232, 40.667], heading: 1.047, pitch: 0.0}
    target: {center: [32.499, 34.028, 37.13], radius: 2.0}
    obstacles:
      - {center: [27.091, 6.542, 48.818], radius: 3.7}
      - {center: [23.566, 10.078, 49.086], radius: 3.7}
      - {center: [20.041, 13.615, 49.355], radius: 3.7}
      - {center: [16.517, 17.151, 49.623], radius: 3.7}
      - {center: [12.992, 20.687, 49.892], radius: 3.7}
      - {center: [26.53, 6.36, 43.853], radius: 3.7}
      - {center: [15.956, 16.969, 44.658], radius: 3.7}
      - {center: [12.432, 20.505, 44.926], radius: 3.7}
      - {center: [8.907, 24.041, 45.195], radius: 3.7}
      - {center: [5.382, 27.578, 45.463], radius: 3.7}
      - {center: [25.969, 6.178, 38.888], radius: 3.7}
      - {center: [11.871, 20.323, 39.961], radius: 3.7}
      - {center: [8.346, 23.86, 40.23], radius: 3.7}
      - {center: [4.822, 27.396, 40.498], radius: 3.7}
      - {center: [25.409, 5.996, 33.923], radius: 3.7}
      - {center: [21.884, 9.533, 34.191], radius: 3.7}
      - {center: [14.835, 16.605, 34.728], radius: 3.7}
      - {center: [11.311, 20.141, 34.996], radius: 3.7}
      - {center: [7.786, 23.678, 35.265], radius: 3.7}
      - {center: [4.261, 27.214, 35.533], radius: 3.7}
      - {center: [24.848, 5.814, 28.958], radius: 3.7}
      - {center: [21.324, 9.351, 29.226], radius: 3.7}
      - {center: [17.799, 12.887, 29.494], radius: 3.7}
      - {center: [14.275, 16.423, 29.763], radius: 3.7}
      - {center: [10.75, 19.959, 30.031], radius: 3.7}
      - {center: [7.225, 23.496, 30.299], radius: 3.7}
      - {center: [3.701, 27.032, 30.568], radius: 3.7}
      - {center: [24.288, 5.632, 23.992], radius: 3.7}
      - {center: [20.763, 9.169, 24.261], radius: 3.7}
      - {center: [17.239, 12.705, 24.529], radius: 3.7}
      - {center: [13.714, 16.241, 24.798], radius: 3.7}
      - {center: [10.189, 19.778, 25.066], radius: 3.7}
      - {center: [6.665, 23.314, 25.334], radius: 3.7}
      - {center: [3.14, 26.85, 25.603], radius: 3.7}
      - {center: [35.495, 15.014, 47.559], radius: 3.7}
      - {center: [31.97, 18.551, 47.827], radius: 3.7}
      - {center: [28.446, 22.087, 48.096], radius: 3.7}
      - {center: [24.921, 25.623, 48.364], radius: 3.7}
      - {center: [21.397, 29.159, 48.632], radius: 3.7}
      - {center: [17.872, 32.696, 48.901], radius: 3.7}
      - {center: [14.348, 36.232, 49.169], radius: 3.7}
      - {center: [34.935, 14.832, 42.594], radius: 3.7}
      - {center: [31.41, 18.369, 42.862], radius: 3.7}
      - {center: [27.885, 21.905, 43.13], radius: 3.7}
      - {center: [24.361, 25.441, 43.399], radius: 3.7}
      - {center: [17.312, 32.514, 43.936], radius: 3.7}
      - {center: [13.787, 36.05, 44.204], radius: 3.7}
      - {center: [34.374, 14.65, 37.629], radius: 3.7}
      - {center: [30.849, 18.187, 37.897], radius: 3.7}
      - {center: [27.325, 21.723, 38.165], radius: 3.7}
      - {center: [13.226, 35.868, 39.239], radius: 3.7}
      - {center: [33.813, 14.469, 32.663], radius: 3.7}
      - {center: [30.289, 18.005, 32.932], radius: 3.7}
      - {center: [26.764, 21.541, 33.2], radius: 3.7}
      - {center: [23.24, 25.077, 33.469], radius: 3.7}
      - {center: [12.666, 35.686, 34.274], radius: 3.7}
      - {center: [33.253, 14.287, 27.698], radius: 3.7}
      - {center: [29.728, 17.823, 27.967], radius: 3.7}
      - {center: [26.204, 21.359, 28.235], radius: 3.7}
      - {center: [22.679, 24.895, 28.503], radius: 3.7}
      - {center: [19.154, 28.432, 28.772], radius: 3.7}
      - {center: [15.63, 31.968, 29.04], radius: 3.7}
      - {center: [12.105, 35.504, 29.308], radius: 3.7}
      - {center: [32.692, 14.105, 22.733], radius: 3.7}
      - {center: [29.168, 17.641, 23.001], radius: 3.7}
      - {center: [25.643, 21.177, 23.27], radius: 3.7}
      - {center: [22.118, 24.714, 23.538], radius: 3.7}
      - {center: [18.594, 28.25, 23.807], radius: 3.7}
      - {center: [15.069, 31.786, 24.075], radius: 3.7}
      - {center: [11.545, 35.322, 24.343], radius: 3.7}
    oracle: {waypoints: [[8.893, 10.232, 40.667], [17.75, 13.25, 39.75], [19.75, 16.25, 38.75], [19.75, 26.25, 38.75], [21.25, 28.25, 38.75], [31.75, 34.25, 37.25], [32.499, 34.028, 37.13]], planned_length: 38.62, driven_length: 37.9553, optimal_time: 12.6518, step_limit: 76, oracle_steps: 44, min_clearance: 2.4366, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5175, average_visibility: 6.5715, dispersion: 2.3761, characteristic_dimension: 8.4432, tortuosity: 1.1458, trap_depth: 0.0, score: 0.3009}
  - name: offset_walls3d-medium-007
    dim: 3
    family: offset_walls3d
    tier: medium
    step_limit: 64
    start: {position: [41.912, 8.189, 10.584], heading: 2.795, pitch: 0.0}
    target: {center: [17.88, 28.868, 13.711], radius: 2.0}
    obstacles:
      - {center: [22.991, 0.982, 8.692], radius: 3.7}
      - {center: [24.93, 3.788, 5.036], radius: 3.7}
      - {center: [26.869, 6.594, 1.381], radius: 3.7}
      - {center: [23.7, 0.743, 15.724], radius: 3.7}
      - {center: [25.639, 3.549, 12.068], radius: 3.7}
      - {center: [31.457, 11.968, 1.101], radius: 3.7}
      - {center: [26.348, 3.31, 19.099], radius: 3.7}
      - {center: [28.288, 6.117, 15.443], radius: 3.7}
      - {center: [34.105, 14.535, 4.476], radius: 3.7}
      - {center: [36.044, 17.342, 0.82], radius: 3.7}
      - {center: [28.997, 5.878, 22.475], radius: 3.7}
      - {center: [30.936, 8.684, 18.819], radius: 3.7}
      - {center: [36.754, 17.103, 7.852], radius: 3.7}
      - {center: [38.693, 19.909, 4.196], radius: 3.7}
      - {center: [40.632, 22.715, 0.54], radius: 3.7}
      - {center: [31.645, 8.445, 25.85], radius: 3.7}
      - {center: [33.584, 11.251, 22.195], radius: 3.7}
      - {center: [35.524, 14.058, 18.539], radius: 3.7}
      - {center: [37.463, 16.864, 14.883], radius: 3.7}
      - {center: [39.402, 19.67, 11.227], radius: 3.7}
      - {center: [41.341, 22.476, 7.572], radius: 3.7}
      - {center: [43.28, 25.283, 3.916], radius: 3.7}
      - {center: [34.294, 11.012, 29.226], radius: 3.7}
      - {center: [36.233, 13.819, 25.57], radius: 3.7}
      - {center: [38.172, 16.625, 21.915], radius: 3.7}
      - {center: [40.111, 19.431, 18.259], radius: 3.7}
      - {center: [42.05, 22.237, 14.603], radius: 3.7}
      - {center: [43.989, 25.044, 10.947], radius: 3.7}
      - {center: [45.929, 27.85, 7.292], radius: 3.7}
      - {center: [36.942, 13.58, 32.602], radius: 3.7}
      - {center: [38.881, 16.386, 28.946], radius: 3.7}
      - {center: [40.82, 19.192, 25.29], radius: 3.7}
      - {center: [42.759, 21.999, 21.634], radius: 3.7}
      - {center: [44.699, 24.805, 17.979], radius: 3.7}
      - {center: [46.638, 27.611, 14.323], radius: 3.7}
      - {center: [48.577, 30.417, 10.667], radius: 3.7}
      - {center: [12.0, 5.965, 13.526], radius: 3.7}
      - {center: [13.939, 8.771, 9.87], radius: 3.7}
      - {center: [15.878, 11.577, 6.214], radius: 3.7}
      - {center: [17.817, 14.384, 2.558], radius: 3.7}
      - {center: [14.648, 8.532, 16.901], radius: 3.7}
      - {center: [16.587, 11.338, 13.246], radius: 3.7}
      - {center: [18.526, 14.145, 9.59], radius: 3.7}
      - {center: [20.465, 16.951, 5.934], radius: 3.7}
      - {center: [22.405, 19.757, 2.278], radius: 3.7}
      - {center: [17.296, 11.1, 20.277], radius: 3.7}
      - {center: [19.236, 13.906, 16.621], radius: 3.7}
      - {center: [21.175, 16.712, 12.965], radius: 3.7}
      - {center: [23.114, 19.518, 9.31], radius: 3.7}
      - {center: [25.053, 22.325, 5.654], radius: 3.7}
      - {center: [26.992, 25.131, 1.998], radius: 3.7}
      - {center: [19.945, 13.667, 23.653], radius: 3.7}
      - {center: [21.884, 16.473, 19.997], radius: 3.7}
      - {center: [23.823, 19.279, 16.341], radius: 3.7}
      - {center: [29.641, 27.698, 5.374], radius: 3.7}
      - {center: [31.58, 30.505, 1.718], radius: 3.7}
      - {center: [22.593, 16.234, 27.028], radius: 3.7}
      - {center: [24.532, 19.041, 23.372], radius: 3.7}
      - {center: [26.471, 21.847, 19.717], radius: 3.7}
      - {center: [32.289, 30.266, 8.749], radius: 3.7}
      - {center: [34.228, 33.072, 5.094], radius: 3.7}
      - {center: [25.242, 18.802, 30.404], radius: 3.7}
      - {center: [27.181, 21.608, 26.748], radius: 3.7}
      - {center: [29.12, 24.414, 23.092], radius: 3.7}
      - {center: [34.937, 32.833, 12.125], radius: 3.7}
      - {center: [36.876, 35.639, 8.469], radius: 3.7}
      - {center: [27.89, 21.369, 33.779], radius: 3.7}
      - {center: [29.829, 24.175, 30.124], radius: 3.7}
      - {center: [31.768, 26.982, 26.468], radius: 3.7}
      - {center: [33.707, 29.788, 22.812], radius: 3.7}
      - {center: [35.647, 32.594, 19.156], radius: 3.7}
      - {center: [37.586, 35.4, 15.501], radius: 3.7}
      - {center: [39.525, 38.207, 11.845], radius: 3.7}
    oracle: {waypoints: [[41.912, 8.189, 10.584], [33.25, 13.25, 11.75], [27.25, 23.25, 12.75], [17.88, 28.868, 13.711]], planned_length: 32.7717, driven_length: 31.9227, optimal_time: 10.6409, step_limit: 64, oracle_steps: 34, min_clearance: 2.3763, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.509, average_visibility: 6.4382, dispersion: 2.401, characteristic_dimension: 7.6589, tortuosity: 1.0287, trap_depth: 0.0, score: 0.3002}
  - name: offset_walls3d-medium-008
    dim: 3
    family: offset_walls3d
    tier: medium
    step_limit: 61
    start: {position: [38.488, 14.986, 36.563], heading: 2.446, pitch: 0.0}
    target: {center: [24.191, 41.841, 33.837], radius: 2.0}
    obstacles:
      - {center: [25.737, 19.856, 48.717], radius: 3.7}
      - {center: [21.555, 17.49, 47.335], radius: 3.7}
      - {center: [17.373, 15.123, 45.953], radius: 3.7}
      - {center: [43.892, 29.596, 49.46], radius: 3.7}
      - {center: [39.71, 27.23, 48.078], radius: 3.7}
      - {center: [35.528, 24.863, 46.696], radius: 3.7}
      - {center: [22.982, 17.763, 42.55], radius: 3.7}
      - {center: [18.8, 15.397, 41.168], radius: 3.7}
      - {center: [45.318, 29.87, 44.676], radius: 3.7}
      - {center: [41.136, 27.503, 43.294], radius: 3.7}
      - {center: [36.954, 25.137, 41.912], radius: 3.7}
      - {center: [20.226, 15.67, 36.384], radius: 3.7}
      - {center: [46.744, 30.143, 39.891], radius: 3.7}
      - {center: [42.562, 27.777, 38.509], radius: 3.7}
      - {center: [38.38, 25.41, 37.127], radius: 3.7}
      - {center: [25.834, 18.31, 32.981], radius: 3.7}
      - {center: [21.652, 15.944, 31.599], radius: 3.7}
      - {center: [48.17, 30.417, 35.107], radius: 3.7}
      - {center: [43.988, 28.05, 33.725], radius: 3.7}
      - {center: [39.806, 25.684, 32.343], radius: 3.7}
      - {center: [35.624, 23.317, 30.961], radius: 3.7}
      - {center: [31.442, 20.951, 29.579], radius: 3.7}
      - {center: [27.26, 18.584, 28.197], radius: 3.7}
      - {center: [23.078, 16.217, 26.815], radius: 3.7}
      - {center: [49.597, 30.691, 30.322], radius: 3.7}
      - {center: [45.415, 28.324, 28.94], radius: 3.7}
      - {center: [41.233, 25.957, 27.558], radius: 3.7}
      - {center: [37.051, 23.591, 26.176], radius: 3.7}
      - {center: [32.869, 21.224, 24.794], radius: 3.7}
      - {center: [28.687, 18.858, 23.412], radius: 3.7}
      - {center: [24.505, 16.491, 22.03], radius: 3.7}
      - {center: [46.841, 28.598, 24.156], radius: 3.7}
      - {center: [42.659, 26.231, 22.774], radius: 3.7}
      - {center: [38.477, 23.864, 21.392], radius: 3.7}
      - {center: [34.295, 21.498, 20.01], radius: 3.7}
      - {center: [30.113, 19.131, 18.628], radius: 3.7}
      - {center: [25.931, 16.765, 17.246], radius: 3.7}
      - {center: [24.303, 32.773, 49.028], radius: 3.7}
      - {center: [20.121, 30.406, 47.646], radius: 3.7}
      - {center: [15.939, 28.04, 46.264], radius: 3.7}
      - {center: [11.757, 25.673, 44.882], radius: 3.7}
      - {center: [38.275, 40.146, 48.389], radius: 3.7}
      - {center: [34.093, 37.78, 47.007], radius: 3.7}
      - {center: [29.911, 35.413, 45.625], radius: 3.7}
      - {center: [25.729, 33.047, 44.243], radius: 3.7}
      - {center: [21.547, 30.68, 42.861], radius: 3.7}
      - {center: [17.365, 28.313, 41.479], radius: 3.7}
      - {center: [13.183, 25.947, 40.097], radius: 3.7}
      - {center: [39.701, 40.42, 43.605], radius: 3.7}
      - {center: [35.519, 38.053, 42.223], radius: 3.7}
      - {center: [31.337, 35.687, 40.841], radius: 3.7}
      - {center: [27.155, 33.32, 39.459], radius: 3.7}
      - {center: [22.973, 30.954, 38.077], radius: 3.7}
      - {center: [18.791, 28.587, 36.695], radius: 3.7}
      - {center: [14.609, 26.22, 35.313], radius: 3.7}
      - {center: [41.128, 40.694, 38.82], radius: 3.7}
      - {center: [36.946, 38.327, 37.438], radius: 3.7}
      - {center: [24.4, 31.227, 33.292], radius: 3.7}
      - {center: [20.218, 28.861, 31.91], radius: 3.7}
      - {center: [16.036, 26.494, 30.528], radius: 3.7}
      - {center: [42.554, 40.967, 34.036], radius: 3.7}
      - {center: [25.826, 31.501, 28.508], radius: 3.7}
      - {center: [21.644, 29.134, 27.126], radius: 3.7}
      - {center: [17.462, 26.768, 25.744], radius: 3.7}
      - {center: [43.98, 41.241, 29.251], radius: 3.7}
      - {center: [39.798, 38.874, 27.869], radius: 3.7}
      - {center: [27.252, 31.774, 23.723], radius: 3.7}
      - {center: [23.07, 29.408, 22.341], radius: 3.7}
      - {center: [18.888, 27.041, 20.959], radius: 3.7}
      - {center: [45.406, 41.514, 24.467], radius: 3.7}
      - {center: [41.224, 39.148, 23.085], radius: 3.7}
      - {center: [37.042, 36.781, 21.703], radius: 3.7}
      - {center: [32.86, 34.415, 20.321], radius: 3.7}
      - {center: [28.678, 32.048, 18.939], radius: 3.7}
      - {center: [24.496, 29.681, 17.557], radius: 3.7}
      - {center: [20.314, 27.315, 16.175], radius: 3.7}
    oracle: {waypoints: [[38.488, 14.986, 36.563], [32.25, 22.25, 36.25], [30.75, 31.25, 34.75], [30.25, 33.75, 33.75], [24.191, 41.841, 33.837]], planned_length: 31.6738, driven_length: 30.4811, optimal_time: 10.1604, step_limit: 61, oracle_steps: 33, min_clearance: 2.4484, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5136, average_visibility: 6.3912, dispersion: 2.4375, characteristic_dimension: 8.6089, tortuosity: 1.0369, trap_depth: 0.1171, score: 0.2916}
  - name: offset_walls3d-medium-009
    dim: 3
    family: offset_walls3d
    tier: medium
    step_limit: 81
    start: {position: [12.894, 36.429, 23.809], heading: -1.041, pitch: 0.0}
    target: {center: [38.109, 11.305, 25.088], radius: 2.0}
    obstacles:
      - {center: [22.253, 27.903, 3.044], radius: 3.7}
      - {center: [19.604, 25.42, 6.482], radius: 3.7}
      - {center: [16.956, 22.936, 9.92], radius: 3.7}
      - {center: [14.307, 20.453, 13.357], radius: 3.7}
      - {center: [11.658, 17.97, 16.795], radius: 3.7}
      - {center: [9.009, 15.487, 20.233], radius: 3.7}
      - {center: [6.361, 13.003, 23.67], radius: 3.7}
      - {center: [24.589, 30.432, 6.671], radius: 3.7}
      - {center: [21.94, 27.948, 10.108], radius: 3.7}
      - {center: [19.291, 25.465, 13.546], radius: 3.7}
      - {center: [11.345, 18.015, 23.859], radius: 3.7}
      - {center: [8.696, 15.532, 27.296], radius: 3.7}
      - {center: [26.924, 32.96, 10.297], radius: 3.7}
      - {center: [24.276, 30.477, 13.735], radius: 3.7}
      - {center: [13.681, 20.544, 27.485], radius: 3.7}
      - {center: [11.032, 18.061, 30.923], radius: 3.7}
      - {center: [29.26, 35.489, 13.923], radius: 3.7}
      - {center: [26.611, 33.006, 17.361], radius: 3.7}
      - {center: [23.962, 30.523, 20.799], radius: 3.7}
      - {center: [18.665, 25.556, 27.674], radius: 3.7}
      - {center: [16.016, 23.073, 31.112], radius: 3.7}
      - {center: [13.367, 20.589, 34.549], radius: 3.7}
      - {center: [31.596, 38.018, 17.55], radius: 3.7}
      - {center: [28.947, 35.535, 20.987], radius: 3.7}
      - {center: [26.298, 33.051, 24.425], radius: 3.7}
      - {center: [23.649, 30.568, 27.863], radius: 3.7}
      - {center: [21.001, 28.085, 31.3], radius: 3.7}
      - {center: [18.352, 25.601, 34.738], radius: 3.7}
      - {center: [15.703, 23.118, 38.176], radius: 3.7}
      - {center: [33.931, 40.547, 21.176], radius: 3.7}
      - {center: [31.283, 38.063, 24.614], radius: 3.7}
      - {center: [28.634, 35.58, 28.051], radius: 3.7}
      - {center: [25.985, 33.097, 31.489], radius: 3.7}
      - {center: [23.336, 30.613, 34.927], radius: 3.7}
      - {center: [20.688, 28.13, 38.364], radius: 3.7}
      - {center: [18.039, 25.647, 41.802], radius: 3.7}
      - {center: [36.267, 43.075, 24.803], radius: 3.7}
      - {center: [33.618, 40.592, 28.24], radius: 3.7}
      - {center: [30.969, 38.109, 31.678], radius: 3.7}
      - {center: [28.321, 35.625, 35.115], radius: 3.7}
      - {center: [25.672, 33.142, 38.553], radius: 3.7}
      - {center: [23.023, 30.659, 41.991], radius: 3.7}
      - {center: [20.374, 28.175, 45.428], radius: 3.7}
      - {center: [30.748, 19.439, 3.475], radius: 3.7}
      - {center: [28.099, 16.955, 6.913], radius: 3.7}
      - {center: [25.451, 14.472, 10.351], radius: 3.7}
      - {center: [22.802, 11.989, 13.788], radius: 3.7}
      - {center: [20.153, 9.505, 17.226], radius: 3.7}
      - {center: [17.504, 7.022, 20.663], radius: 3.7}
      - {center: [14.856, 4.539, 24.101], radius: 3.7}
      - {center: [33.084, 21.967, 7.102], radius: 3.7}
      - {center: [30.435, 19.484, 10.539], radius: 3.7}
      - {center: [27.786, 17.001, 13.977], radius: 3.7}
      - {center: [25.138, 14.517, 17.415], radius: 3.7}
      - {center: [22.489, 12.034, 20.852], radius: 3.7}
      - {center: [19.84, 9.551, 24.29], radius: 3.7}
      - {center: [17.191, 7.067, 27.727], radius: 3.7}
      - {center: [35.419, 24.496, 10.728], radius: 3.7}
      - {center: [32.771, 22.013, 14.166], radius: 3.7}
      - {center: [30.122, 19.529, 17.603], radius: 3.7}
      - {center: [27.473, 17.046, 21.041], radius: 3.7}
      - {center: [24.824, 14.563, 24.479], radius: 3.7}
      - {center: [22.176, 12.079, 27.916], radius: 3.7}
      - {center: [19.527, 9.596, 31.354], radius: 3.7}
      - {center: [37.755, 27.025, 14.354], radius: 3.7}
      - {center: [35.106, 24.541, 17.792], radius: 3.7}
      - {center: [32.458, 22.058, 21.23], radius: 3.7}
      - {center: [27.16, 17.091, 28.105], radius: 3.7}
      - {center: [24.511, 14.608, 31.543], radius: 3.7}
      - {center: [21.863, 12.125, 34.98], radius: 3.7}
      - {center: [40.091, 29.553, 17.981], radius: 3.7}
      - {center: [37.442, 27.07, 21.418], radius: 3.7}
      - {center: [26.847, 17.137, 35.169], radius: 3.7}
      - {center: [24.198, 14.653, 38.606], radius: 3.7}
      - {center: [42.426, 32.082, 21.607], radius: 3.7}
      - {center: [39.778, 29.599, 25.045], radius: 3.7}
      - {center: [31.831, 22.149, 35.358], radius: 3.7}
      - {center: [29.183, 19.665, 38.795], radius: 3.7}
      - {center: [26.534, 17.182, 42.233], radius: 3.7}
      - {center: [44.762, 34.611, 25.233], radius: 3.7}
      - {center: [42.113, 32.127, 28.671], radius: 3.7}
      - {center: [39.464, 29.644, 32.109], radius: 3.7}
      - {center: [36.816, 27.161, 35.546], radius: 3.7}
      - {center: [34.167, 24.677, 38.984], radius: 3.7}
      - {center: [31.518, 22.194, 42.422], radius: 3.7}
      - {center: [28.869, 19.711, 45.859], radius: 3.7}
    oracle: {waypoints: [[12.894, 36.429, 23.809], [19.25, 26.25, 21.25], [21.75, 24.25, 22.25], [30.25, 22.75, 27.25], [32.25, 20.75, 27.75], [38.109, 11.305, 25.088]], planned_length: 39.9006, driven_length: 40.0711, optimal_time: 13.357, step_limit: 81, oracle_steps: 47, min_clearance: 2.5719, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5057, average_visibility: 6.424, dispersion: 2.7371, characteristic_dimension: 6.9094, tortuosity: 1.1202, trap_depth: 0.134, score: 0.3354}
  - name: offset_walls3d-medium-010
    dim: 3
    family: offset_walls3d
    tier: medium
    step_limit: 72
    start: {position: [36.062, 43.829, 30.091], heading: -2.453, pitch: 0.0}
    target: {center: [19.998, 12.873, 24.501], radius: 2.0}
    obstacles:
      - {center: [18.212, 38.216, 44.746], radius: 3.7}
      - {center: [22.663, 36.004, 44.202], radius: 3.7}
      - {center: [27.114, 33.793, 43.659], radius: 3.7}
      - {center: [31.565, 31.581, 43.116], radius: 3.7}
      - {center: [36.016, 29.369, 42.573], radius: 3.7}
      - {center: [40.468, 27.158, 42.03], radius: 3.7}
      - {center: [44.919, 24.946, 41.487], radius: 3.7}
      - {center: [18.086, 39.168, 39.839], radius: 3.7}
      - {center: [22.537, 36.956, 39.295], radius: 3.7}
      - {center: [26.988, 34.744, 38.752], radius: 3.7}
      - {center: [31.439, 32.533, 38.209], radius: 3.7}
      - {center: [35.89, 30.321, 37.666], radius: 3.7}
      - {center: [40.342, 28.109, 37.123], radius: 3.7}
      - {center: [44.793, 25.897, 36.58], radius: 3.7}
      - {center: [17.96, 40.119, 34.932], radius: 3.7}
      - {center: [22.411, 37.907, 34.388], radius: 3.7}
      - {center: [26.862, 35.696, 33.845], radius: 3.7}
      - {center: [31.313, 33.484, 33.302], radius: 3.7}
      - {center: [35.764, 31.272, 32.759], radius: 3.7}
      - {center: [40.216, 29.061, 32.216], radius: 3.7}
      - {center: [44.667, 26.849, 31.673], radius: 3.7}
      - {center: [17.834, 41.071, 30.025], radius: 3.7}
      - {center: [22.285, 38.859, 29.481], radius: 3.7}
      - {center: [26.736, 36.647, 28.938], radius: 3.7}
      - {center: [44.541, 27.8, 26.766], radius: 3.7}
      - {center: [17.708, 42.022, 25.118], radius: 3.7}
      - {center: [22.159, 39.811, 24.574], radius: 3.7}
      - {center: [26.61, 37.599, 24.031], radius: 3.7}
      - {center: [44.415, 28.752, 21.858], radius: 3.7}
      - {center: [17.582, 42.974, 20.211], radius: 3.7}
      - {center: [22.033, 40.762, 19.667], radius: 3.7}
      - {center: [26.484, 38.55, 19.124], radius: 3.7}
      - {center: [30.935, 36.339, 18.581], radius: 3.7}
      - {center: [35.386, 34.127, 18.038], radius: 3.7}
      - {center: [39.838, 31.915, 17.495], radius: 3.7}
      - {center: [44.289, 29.704, 16.951], radius: 3.7}
      - {center: [17.456, 43.925, 15.304], radius: 3.7}
      - {center: [21.907, 41.714, 14.76], radius: 3.7}
      - {center: [26.358, 39.502, 14.217], radius: 3.7}
      - {center: [30.809, 37.29, 13.674], radius: 3.7}
      - {center: [35.26, 35.078, 13.131], radius: 3.7}
      - {center: [39.712, 32.867, 12.588], radius: 3.7}
      - {center: [44.163, 30.655, 12.044], radius: 3.7}
      - {center: [12.754, 27.699, 42.846], radius: 3.7}
      - {center: [17.205, 25.487, 42.303], radius: 3.7}
      - {center: [21.657, 23.276, 41.76], radius: 3.7}
      - {center: [26.108, 21.064, 41.217], radius: 3.7}
      - {center: [30.559, 18.852, 40.674], radius: 3.7}
      - {center: [35.01, 16.64, 40.13], radius: 3.7}
      - {center: [39.461, 14.429, 39.587], radius: 3.7}
      - {center: [12.628, 28.651, 37.939], radius: 3.7}
      - {center: [17.079, 26.439, 37.396], radius: 3.7}
      - {center: [21.531, 24.227, 36.853], radius: 3.7}
      - {center: [25.982, 22.015, 36.31], radius: 3.7}
      - {center: [30.433, 19.804, 35.767], radius: 3.7}
      - {center: [34.884, 17.592, 35.223], radius: 3.7}
      - {center: [39.335, 15.38, 34.68], radius: 3.7}
      - {center: [12.502, 29.602, 33.032], radius: 3.7}
      - {center: [30.307, 20.755, 30.86], radius: 3.7}
      - {center: [34.758, 18.544, 30.316], radius: 3.7}
      - {center: [39.209, 16.332, 29.773], radius: 3.7}
      - {center: [12.376, 30.554, 28.125], radius: 3.7}
      - {center: [30.181, 21.707, 25.953], radius: 3.7}
      - {center: [34.632, 19.495, 25.409], radius: 3.7}
      - {center: [39.083, 17.283, 24.866], radius: 3.7}
      - {center: [12.25, 31.505, 23.218], radius: 3.7}
      - {center: [16.701, 29.293, 22.675], radius: 3.7}
      - {center: [21.153, 27.082, 22.132], radius: 3.7}
      - {center: [25.604, 24.87, 21.589], radius: 3.7}
      - {center: [30.055, 22.658, 21.046], radius: 3.7}
      - {center: [34.506, 20.447, 20.502], radius: 3.7}
      - {center: [38.957, 18.235, 19.959], radius: 3.7}
      - {center: [12.124, 32.457, 18.311], radius: 3.7}
      - {center: [16.575, 30.245, 17.768], radius: 3.7}
      - {center: [21.027, 28.033, 17.225], radius: 3.7}
      - {center: [25.478, 25.822, 16.682], radius: 3.7}
      - {center: [29.929, 23.61, 16.139], radius: 3.7}
      - {center: [34.38, 21.398, 15.595], radius: 3.7}
      - {center: [38.831, 19.186, 15.052], radius: 3.7}
      - {center: [11.998, 33.408, 13.404], radius: 3.7}
      - {center: [16.449, 31.196, 12.861], radius: 3.7}
      - {center: [20.901, 28.985, 12.318], radius: 3.7}
      - {center: [25.352, 26.773, 11.775], radius: 3.7}
      - {center: [29.803, 24.561, 11.232], radius: 3.7}
      - {center: [34.254, 22.35, 10.688], radius: 3.7}
      - {center: [38.705, 20.138, 10.145], radius: 3.7}
    oracle: {waypoints: [[36.062, 43.829, 30.091], [32.75, 34.25, 27.25], [32.75, 32.75, 27.25], [25.25, 25.75, 27.75], [23.75, 24.25, 27.75], [19.998, 12.873, 24.501]], planned_length: 36.8312, driven_length: 35.7944, optimal_time: 11.9315, step_limit: 72, oracle_steps: 40, min_clearance: 2.4855, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5067, average_visibility: 6.4841, dispersion: 2.3043, characteristic_dimension: 8.5887, tortuosity: 1.0428, trap_depth: 0.0, score: 0.2853}
  - name: offset_walls3d-medium-011
    dim: 3
    family: offset_walls3d
    tier: medium
    step_limit: 72
    start: {position: [7.399, 16.101, 23.535], heading: 0.618, pitch: 0.0}
    target: {center: [20.899, 44.756, 24.01], radius: 2.0}
    obstacles:
      - {center: [20.997, 21.864, 42.493], radius: 3.7}
      - {center: [16.689, 23.918, 41.002], radius: 3.7}
      - {center: [12.381, 25.972, 39.511], radius: 3.7}
      - {center: [8.073, 28.026, 38.021], radius: 3.7}
      - {center: [3.765, 30.08, 36.53], radius: 3.7}
      - {center: [22.376, 21.293, 37.721], radius: 3.7}
      - {center: [18.068, 23.347, 36.23], radius: 3.7}
      - {center: [13.76, 25.401, 34.739], radius: 3.7}
      - {center: [9.452, 27.455, 33.249], radius: 3.7}
      - {center: [5.144, 29.51, 31.758], radius: 3.7}
      - {center: [0.836, 31.564, 30.267], radius: 3.7}
      - {center: [23.755, 20.722, 32.949], radius: 3.7}
      - {center: [19.447, 22.776, 31.458], radius: 3.7}
      - {center: [15.139, 24.83, 29.967], radius: 3.7}
      - {center: [10.831, 26.885, 28.477], radius: 3.7}
      - {center: [25.134, 20.151, 28.177], radius: 3.7}
      - {center: [20.826, 22.206, 26.686], radius: 3.7}
      - {center: [16.518, 24.26, 25.195], radius: 3.7}
      - {center: [26.514, 19.581, 23.405], radius: 3.7}
      - {center: [22.206, 21.635, 21.914], radius: 3.7}
      - {center: [17.898, 23.689, 20.423], radius: 3.7}
      - {center: [13.59, 25.743, 18.933], radius: 3.7}
      - {center: [0.666, 31.906, 14.46], radius: 3.7}
      - {center: [27.893, 19.01, 18.633], radius: 3.7}
      - {center: [23.585, 21.064, 17.142], radius: 3.7}
      - {center: [19.277, 23.118, 15.651], radius: 3.7}
      - {center: [14.969, 25.172, 14.161], radius: 3.7}
      - {center: [10.661, 27.227, 12.67], radius: 3.7}
      - {center: [6.353, 29.281, 11.179], radius: 3.7}
      - {center: [2.045, 31.335, 9.688], radius: 3.7}
      - {center: [29.272, 18.439, 13.861], radius: 3.7}
      - {center: [24.964, 20.493, 12.37], radius: 3.7}
      - {center: [20.656, 22.548, 10.879], radius: 3.7}
      - {center: [16.348, 24.602, 9.389], radius: 3.7}
      - {center: [12.04, 26.656, 7.898], radius: 3.7}
      - {center: [7.732, 28.71, 6.407], radius: 3.7}
      - {center: [3.424, 30.764, 4.916], radius: 3.7}
      - {center: [26.11, 32.718, 42.673], radius: 3.7}
      - {center: [21.802, 34.772, 41.182], radius: 3.7}
      - {center: [17.494, 36.826, 39.691], radius: 3.7}
      - {center: [13.187, 38.881, 38.2], radius: 3.7}
      - {center: [8.879, 40.935, 36.71], radius: 3.7}
      - {center: [4.571, 42.989, 35.219], radius: 3.7}
      - {center: [0.263, 45.043, 33.728], radius: 3.7}
      - {center: [27.489, 32.147, 37.901], radius: 3.7}
      - {center: [23.182, 34.201, 36.41], radius: 3.7}
      - {center: [18.874, 36.256, 34.919], radius: 3.7}
      - {center: [14.566, 38.31, 33.428], radius: 3.7}
      - {center: [10.258, 40.364, 31.938], radius: 3.7}
      - {center: [5.95, 42.418, 30.447], radius: 3.7}
      - {center: [1.642, 44.472, 28.956], radius: 3.7}
      - {center: [28.869, 31.577, 33.129], radius: 3.7}
      - {center: [15.945, 37.739, 28.656], radius: 3.7}
      - {center: [11.637, 39.793, 27.166], radius: 3.7}
      - {center: [7.329, 41.847, 25.675], radius: 3.7}
      - {center: [3.021, 43.902, 24.184], radius: 3.7}
      - {center: [30.248, 31.006, 28.357], radius: 3.7}
      - {center: [13.016, 39.223, 22.394], radius: 3.7}
      - {center: [8.708, 41.277, 20.903], radius: 3.7}
      - {center: [4.4, 43.331, 19.412], radius: 3.7}
      - {center: [31.627, 30.435, 23.585], radius: 3.7}
      - {center: [18.703, 36.598, 19.112], radius: 3.7}
      - {center: [14.395, 38.652, 17.622], radius: 3.7}
      - {center: [10.088, 40.706, 16.131], radius: 3.7}
      - {center: [5.78, 42.76, 14.64], radius: 3.7}
      - {center: [33.006, 29.864, 18.813], radius: 3.7}
      - {center: [28.698, 31.919, 17.322], radius: 3.7}
      - {center: [24.39, 33.973, 15.831], radius: 3.7}
      - {center: [20.083, 36.027, 14.34], radius: 3.7}
      - {center: [15.775, 38.081, 12.85], radius: 3.7}
      - {center: [11.467, 40.135, 11.359], radius: 3.7}
      - {center: [7.159, 42.189, 9.868], radius: 3.7}
      - {center: [34.386, 29.294, 14.041], radius: 3.7}
      - {center: [30.078, 31.348, 12.55], radius: 3.7}
      - {center: [25.77, 33.402, 11.059], radius: 3.7}
      - {center: [21.462, 35.456, 9.568], radius: 3.7}
      - {center: [17.154, 37.51, 8.078], radius: 3.7}
      - {center: [12.846, 39.565, 6.587], radius: 3.7}
      - {center: [8.538, 41.619, 5.096], radius: 3.7}
    oracle: {waypoints: [[7.399, 16.101, 23.535], [8.25, 27.75, 22.75], [10.25, 29.75, 22.75], [20.25, 34.25, 25.25], [21.25, 38.25, 24.75], [20.899, 44.756, 24.01]], planned_length: 36.4927, driven_length: 35.8471, optimal_time: 11.949, step_limit: 72, oracle_steps: 44, min_clearance: 2.444, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5167, average_visibility: 6.5333, dispersion: 2.4263, characteristic_dimension: 8.5334, tortuosity: 1.1519, trap_depth: 0.0, score: 0.3023}
  - name: offset_walls3d-medium-012
    dim: 3
    family: offset_walls3d
    tier: medium
    step_limit: 73
    start: {position: [41.732, 38.784, 35.473], heading: -3.128, pitch: 0.0}
    target: {center: [7.482, 39.97, 24.928], radius: 2.0}
    obstacles:
      - {center: [35.978, 39.563, 11.509], radius: 3.7}
      - {center: [35.03, 43.036, 14.979], radius: 3.7}
      - {center: [34.082, 46.508, 18.449], radius: 3.7}
      - {center: [33.133, 49.981, 21.92], radius: 3.7}
      - {center: [34.842, 35.97, 14.795], radius: 3.7}
      - {center: [33.894, 39.442, 18.265], radius: 3.7}
      - {center: [32.945, 42.915, 21.735], radius: 3.7}
      - {center: [31.997, 46.387, 25.205], radius: 3.7}
      - {center: [31.049, 49.86, 28.675], radius: 3.7}
      - {center: [33.706, 32.376, 18.08], radius: 3.7}
      - {center: [32.758, 35.849, 21.551], radius: 3.7}
      - {center: [31.809, 39.321, 25.021], radius: 3.7}
      - {center: [30.861, 42.794, 28.491], radius: 3.7}
      - {center: [28.965, 49.739, 35.431], radius: 3.7}
      - {center: [32.57, 28.782, 21.366], radius: 3.7}
      - {center: [31.621, 32.255, 24.836], radius: 3.7}
      - {center: [30.673, 35.728, 28.306], radius: 3.7}
      - {center: [26.88, 49.618, 42.187], radius: 3.7}
      - {center: [31.434, 25.189, 24.652], radius: 3.7}
      - {center: [30.485, 28.661, 28.122], radius: 3.7}
      - {center: [29.537, 32.134, 31.592], radius: 3.7}
      - {center: [25.744, 46.024, 45.473], radius: 3.7}
      - {center: [30.297, 21.595, 27.937], radius: 3.7}
      - {center: [29.349, 25.068, 31.407], radius: 3.7}
      - {center: [28.401, 28.54, 34.878], radius: 3.7}
      - {center: [27.453, 32.013, 38.348], radius: 3.7}
      - {center: [26.505, 35.485, 41.818], radius: 3.7}
      - {center: [25.556, 38.958, 45.288], radius: 3.7}
      - {center: [24.608, 42.431, 48.758], radius: 3.7}
      - {center: [29.161, 18.002, 31.223], radius: 3.7}
      - {center: [28.213, 21.474, 34.693], radius: 3.7}
      - {center: [27.265, 24.947, 38.163], radius: 3.7}
      - {center: [26.317, 28.419, 41.633], radius: 3.7}
      - {center: [25.369, 31.892, 45.104], radius: 3.7}
      - {center: [24.42, 35.364, 48.574], radius: 3.7}
      - {center: [24.516, 39.96, 7.98], radius: 3.7}
      - {center: [23.567, 43.433, 11.45], radius: 3.7}
      - {center: [22.619, 46.905, 14.92], radius: 3.7}
      - {center: [23.379, 36.367, 11.265], radius: 3.7}
      - {center: [22.431, 39.839, 14.736], radius: 3.7}
      - {center: [21.483, 43.312, 18.206], radius: 3.7}
      - {center: [20.535, 46.784, 21.676], radius: 3.7}
      - {center: [22.243, 32.773, 14.551], radius: 3.7}
      - {center: [18.451, 46.663, 28.432], radius: 3.7}
      - {center: [21.107, 29.179, 17.837], radius: 3.7}
      - {center: [17.314, 43.07, 31.717], radius: 3.7}
      - {center: [16.366, 46.542, 35.188], radius: 3.7}
      - {center: [19.971, 25.586, 21.122], radius: 3.7}
      - {center: [19.023, 29.058, 24.593], radius: 3.7}
      - {center: [17.127, 36.003, 31.533], radius: 3.7}
      - {center: [16.178, 39.476, 35.003], radius: 3.7}
      - {center: [15.23, 42.949, 38.473], radius: 3.7}
      - {center: [14.282, 46.421, 41.943], radius: 3.7}
      - {center: [18.835, 21.992, 24.408], radius: 3.7}
      - {center: [17.887, 25.465, 27.878], radius: 3.7}
      - {center: [16.939, 28.937, 31.348], radius: 3.7}
      - {center: [15.99, 32.41, 34.819], radius: 3.7}
      - {center: [15.042, 35.882, 38.289], radius: 3.7}
      - {center: [14.094, 39.355, 41.759], radius: 3.7}
      - {center: [13.146, 42.828, 45.229], radius: 3.7}
      - {center: [17.699, 18.399, 27.694], radius: 3.7}
      - {center: [16.751, 21.871, 31.164], radius: 3.7}
      - {center: [15.803, 25.344, 34.634], radius: 3.7}
      - {center: [14.854, 28.816, 38.104], radius: 3.7}
      - {center: [13.906, 32.289, 41.574], radius: 3.7}
      - {center: [12.958, 35.761, 45.045], radius: 3.7}
      - {center: [12.01, 39.234, 48.515], radius: 3.7}
    oracle: {waypoints: [[41.732, 38.784, 35.473], [28.75, 39.75, 33.75], [17.25, 39.75, 24.75], [7.482, 39.97, 24.928]], planned_length: 37.5066, driven_length: 36.4526, optimal_time: 12.1509, step_limit: 73, oracle_steps: 42, min_clearance: 2.5569, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5362, average_visibility: 6.6776, dispersion: 1.8289, characteristic_dimension: 8.6481, tortuosity: 1.046, trap_depth: 0.2192, score: 0.2747}
  - name: offset_walls3d-medium-013
    dim: 3
    family: offset_walls3d
    tier: medium
    step_limit: 71
    start: {position: [38.603, 41.339, 7.511], heading: -1.904, pitch: 0.0}
    target: {center: [26.562, 8.777, 5.872], radius: 2.0}
    obstacles:
      - {center: [18.332, 34.146, 20.185], radius: 3.7}
      - {center: [22.986, 32.399, 20.719], radius: 3.7}
      - {center: [27.64, 30.651, 21.253], radius: 3.7}
      - {center: [32.294, 28.903, 21.788], radius: 3.7}
      - {center: [36.948, 27.155, 22.322], radius: 3.7}
      - {center: [41.602, 25.407, 22.856], radius: 3.7}
      - {center: [46.256, 23.659, 23.39], radius: 3.7}
      - {center: [18.915, 34.181, 15.22], radius: 3.7}
      - {center: [23.569, 32.433, 15.754], radius: 3.7}
      - {center: [28.223, 30.685, 16.288], radius: 3.7}
      - {center: [32.877, 28.937, 16.822], radius: 3.7}
      - {center: [37.531, 27.19, 17.356], radius: 3.7}
      - {center: [42.185, 25.442, 17.89], radius: 3.7}
      - {center: [46.839, 23.694, 18.424], radius: 3.7}
      - {center: [19.498, 34.215, 10.254], radius: 3.7}
      - {center: [24.152, 32.468, 10.788], radius: 3.7}
      - {center: [28.806, 30.72, 11.322], radius: 3.7}
      - {center: [33.46, 28.972, 11.856], radius: 3.7}
      - {center: [38.114, 27.224, 12.39], radius: 3.7}
      - {center: [42.768, 25.476, 12.924], radius: 3.7}
      - {center: [47.422, 23.728, 13.458], radius: 3.7}
      - {center: [20.081, 34.25, 5.288], radius: 3.7}
      - {center: [38.697, 27.259, 7.424], radius: 3.7}
      - {center: [43.351, 25.511, 7.958], radius: 3.7}
      - {center: [48.005, 23.763, 8.492], radius: 3.7}
      - {center: [20.664, 34.284, 0.322], radius: 3.7}
      - {center: [39.28, 27.293, 2.458], radius: 3.7}
      - {center: [43.934, 25.545, 2.993], radius: 3.7}
      - {center: [48.588, 23.797, 3.527], radius: 3.7}
      - {center: [14.175, 22.904, 19.619], radius: 3.7}
      - {center: [18.829, 21.156, 20.153], radius: 3.7}
      - {center: [23.483, 19.408, 20.688], radius: 3.7}
      - {center: [28.137, 17.66, 21.222], radius: 3.7}
      - {center: [32.791, 15.913, 21.756], radius: 3.7}
      - {center: [37.445, 14.165, 22.29], radius: 3.7}
      - {center: [42.099, 12.417, 22.824], radius: 3.7}
      - {center: [14.758, 22.938, 14.654], radius: 3.7}
      - {center: [19.412, 21.19, 15.188], radius: 3.7}
      - {center: [24.066, 19.443, 15.722], radius: 3.7}
      - {center: [28.72, 17.695, 16.256], radius: 3.7}
      - {center: [33.374, 15.947, 16.79], radius: 3.7}
      - {center: [38.028, 14.199, 17.324], radius: 3.7}
      - {center: [42.682, 12.451, 17.858], radius: 3.7}
      - {center: [15.341, 22.973, 9.688], radius: 3.7}
      - {center: [19.995, 21.225, 10.222], radius: 3.7}
      - {center: [24.649, 19.477, 10.756], radius: 3.7}
      - {center: [43.265, 12.486, 12.892], radius: 3.7}
      - {center: [15.923, 23.007, 4.722], radius: 3.7}
      - {center: [20.577, 21.259, 5.256], radius: 3.7}
      - {center: [25.232, 19.512, 5.79], radius: 3.7}
      - {center: [43.848, 12.52, 7.926], radius: 3.7}
      - {center: [21.16, 21.294, 0.29], radius: 3.7}
      - {center: [25.814, 19.546, 0.824], radius: 3.7}
      - {center: [30.468, 17.798, 1.358], radius: 3.7}
      - {center: [35.122, 16.05, 1.893], radius: 3.7}
      - {center: [39.776, 14.303, 2.427], radius: 3.7}
      - {center: [44.43, 12.555, 2.961], radius: 3.7}
    oracle: {waypoints: [[38.603, 41.339, 7.511], [32.25, 29.75, 5.75], [32.25, 22.25, 5.75], [31.75, 19.75, 7.25], [30.75, 16.75, 7.75], [26.562, 8.777, 5.872]], planned_length: 36.1922, driven_length: 35.0351, optimal_time: 11.6784, step_limit: 71, oracle_steps: 41, min_clearance: 1.8507, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5022, average_visibility: 6.4322, dispersion: 2.6941, characteristic_dimension: 8.281, tortuosity: 1.0413, trap_depth: 0.0, score: 0.2992}
  - name: offset_walls3d-medium-014
    dim: 3
    family: offset_walls3d
    tier: medium
    step_limit: 72
    start: {position: [34.654, 12.02, 27.83], heading: 1.208, pitch: 0.0}
    target: {center: [42.229, 41.656, 31.923], radius: 2.0}
    obstacles:
      - {center: [37.431, 17.436, 49.983], radius: 3.7}
      - {center: [33.903, 18.79, 46.709], radius: 3.7}
      - {center: [30.375, 20.144, 43.434], radius: 3.7}
      - {center: [26.847, 21.498, 40.16], radius: 3.7}
      - {center: [23.32, 22.852, 36.885], radius: 3.7}
      - {center: [19.792, 24.206, 33.611], radius: 3.7}
      - {center: [16.264, 25.56, 30.336], radius: 3.7}
      - {center: [40.755, 17.1, 46.263], radius: 3.7}
      - {center: [37.227, 18.454, 42.989], radius: 3.7}
      - {center: [33.699, 19.808, 39.714], radius: 3.7}
      - {center: [30.171, 21.162, 36.44], radius: 3.7}
      - {center: [26.643, 22.516, 33.165], radius: 3.7}
      - {center: [23.116, 23.87, 29.891], radius: 3.7}
      - {center: [19.588, 25.224, 26.616], radius: 3.7}
      - {center: [44.078, 16.764, 42.543], radius: 3.7}
      - {center: [33.495, 20.826, 32.72], radius: 3.7}
      - {center: [29.967, 22.18, 29.445], radius: 3.7}
      - {center: [26.44, 23.534, 26.171], radius: 3.7}
      - {center: [22.912, 24.888, 22.896], radius: 3.7}
      - {center: [47.402, 16.429, 38.823], radius: 3.7}
      - {center: [33.291, 21.845, 25.725], radius: 3.7}
      - {center: [29.764, 23.198, 22.451], radius: 3.7}
      - {center: [26.236, 24.552, 19.176], radius: 3.7}
      - {center: [40.143, 20.155, 25.28], radius: 3.7}
      - {center: [36.615, 21.509, 22.005], radius: 3.7}
      - {center: [33.088, 22.863, 18.731], radius: 3.7}
      - {center: [29.56, 24.217, 15.456], radius: 3.7}
      - {center: [46.995, 18.465, 24.834], radius: 3.7}
      - {center: [43.467, 19.819, 21.56], radius: 3.7}
      - {center: [39.939, 21.173, 18.285], radius: 3.7}
      - {center: [36.412, 22.527, 15.011], radius: 3.7}
      - {center: [32.884, 23.881, 11.736], radius: 3.7}
      - {center: [46.791, 19.483, 17.84], radius: 3.7}
      - {center: [43.263, 20.837, 14.565], radius: 3.7}
      - {center: [39.736, 22.191, 11.291], radius: 3.7}
      - {center: [36.208, 23.545, 8.016], radius: 3.7}
      - {center: [36.848, 30.313, 48.3], radius: 3.7}
      - {center: [33.32, 31.667, 45.026], radius: 3.7}
      - {center: [29.793, 33.021, 41.751], radius: 3.7}
      - {center: [26.265, 34.375, 38.477], radius: 3.7}
      - {center: [22.737, 35.729, 35.203], radius: 3.7}
      - {center: [19.209, 37.083, 31.928], radius: 3.7}
      - {center: [43.7, 28.624, 47.855], radius: 3.7}
      - {center: [40.172, 29.978, 44.58], radius: 3.7}
      - {center: [36.644, 31.332, 41.306], radius: 3.7}
      - {center: [33.117, 32.686, 38.031], radius: 3.7}
      - {center: [29.589, 34.04, 34.757], radius: 3.7}
      - {center: [26.061, 35.394, 31.483], radius: 3.7}
      - {center: [22.533, 36.747, 28.208], radius: 3.7}
      - {center: [47.024, 28.288, 44.135], radius: 3.7}
      - {center: [43.496, 29.642, 40.86], radius: 3.7}
      - {center: [39.968, 30.996, 37.586], radius: 3.7}
      - {center: [36.441, 32.35, 34.311], radius: 3.7}
      - {center: [25.857, 36.412, 24.488], radius: 3.7}
      - {center: [46.82, 29.306, 37.14], radius: 3.7}
      - {center: [43.292, 30.66, 33.866], radius: 3.7}
      - {center: [29.181, 36.076, 20.768], radius: 3.7}
      - {center: [46.616, 30.324, 30.146], radius: 3.7}
      - {center: [43.089, 31.678, 26.871], radius: 3.7}
      - {center: [32.505, 35.74, 17.048], radius: 3.7}
      - {center: [49.94, 29.989, 26.426], radius: 3.7}
      - {center: [46.413, 31.343, 23.151], radius: 3.7}
      - {center: [42.885, 32.697, 19.877], radius: 3.7}
      - {center: [39.357, 34.05, 16.603], radius: 3.7}
      - {center: [35.829, 35.404, 13.328], radius: 3.7}
      - {center: [49.737, 31.007, 19.431], radius: 3.7}
      - {center: [46.209, 32.361, 16.157], radius: 3.7}
      - {center: [42.681, 33.715, 12.883], radius: 3.7}
      - {center: [39.153, 35.069, 9.608], radius: 3.7}
    oracle: {waypoints: [[34.654, 12.02, 27.83], [39.75, 19.25, 31.75], [39.25, 26.75, 31.25], [36.75, 29.75, 28.25], [36.75, 33.25, 27.75], [42.229, 41.656, 31.923]], planned_length: 36.5355, driven_length: 35.846, optimal_time: 11.9487, step_limit: 72, oracle_steps: 50, min_clearance: 2.0528, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5347, average_visibility: 6.4698, dispersion: 2.3378, characteristic_dimension: 7.8456, tortuosity: 1.1839, trap_depth: 0.015, score: 0.3161}
  - name: offset_walls3d-medium-015
    dim: 3
    family: offset_walls3d
    tier: medium
    step_limit: 73
    start: {position: [11.127, 7.39, 38.316], heading: 0.638, pitch: 0.0}
    target: {center: [34.058, 35.028, 37.337], radius: 2.0}
    obstacles:
      - {center: [6.613, 24.279, 22.327], radius: 3.7}
      - {center: [10.461, 21.095, 22.569], radius: 3.7}
      - {center: [14.308, 17.911, 22.81], radius: 3.7}
      - {center: [18.156, 14.727, 23.052], radius: 3.7}
      - {center: [22.004, 11.543, 23.293], radius: 3.7}
      - {center: [25.851, 8.36, 23.534], radius: 3.7}
      - {center: [29.699, 5.176, 23.776], radius: 3.7}
      - {center: [6.514, 24.538, 27.32], radius: 3.7}
      - {center: [10.362, 21.354, 27.561], radius: 3.7}
      - {center: [14.209, 18.17, 27.803], radius: 3.7}
      - {center: [18.057, 14.986, 28.044], radius: 3.7}
      - {center: [21.905, 11.802, 28.285], radius: 3.7}
      - {center: [25.752, 8.619, 28.527], radius: 3.7}
      - {center: [29.6, 5.435, 28.768], radius: 3.7}
      - {center: [6.415, 24.797, 32.312], radius: 3.7}
      - {center: [10.263, 21.613, 32.554], radius: 3.7}
      - {center: [14.11, 18.429, 32.795], radius: 3.7}
      - {center: [17.958, 15.245, 33.036], radius: 3.7}
      - {center: [25.654, 8.877, 33.519], radius: 3.7}
      - {center: [29.501, 5.694, 33.76], radius: 3.7}
      - {center: [6.316, 25.056, 37.304], radius: 3.7}
      - {center: [10.164, 21.872, 37.546], radius: 3.7}
      - {center: [14.012, 18.688, 37.787], radius: 3.7}
      - {center: [29.402, 5.952, 38.753], radius: 3.7}
      - {center: [6.217, 25.315, 42.297], radius: 3.7}
      - {center: [10.065, 22.131, 42.538], radius: 3.7}
      - {center: [13.913, 18.947, 42.78], radius: 3.7}
      - {center: [29.303, 6.211, 43.745], radius: 3.7}
      - {center: [6.118, 25.574, 47.289], radius: 3.7}
      - {center: [9.966, 22.39, 47.53], radius: 3.7}
      - {center: [13.814, 19.206, 47.772], radius: 3.7}
      - {center: [17.661, 16.022, 48.013], radius: 3.7}
      - {center: [21.509, 12.838, 48.255], radius: 3.7}
      - {center: [25.357, 9.654, 48.496], radius: 3.7}
      - {center: [29.204, 6.47, 48.737], radius: 3.7}
      - {center: [14.273, 33.511, 22.001], radius: 3.7}
      - {center: [18.12, 30.327, 22.242], radius: 3.7}
      - {center: [21.968, 27.143, 22.483], radius: 3.7}
      - {center: [25.816, 23.959, 22.725], radius: 3.7}
      - {center: [29.663, 20.775, 22.966], radius: 3.7}
      - {center: [33.511, 17.591, 23.208], radius: 3.7}
      - {center: [37.359, 14.407, 23.449], radius: 3.7}
      - {center: [14.174, 33.77, 26.993], radius: 3.7}
      - {center: [18.021, 30.586, 27.234], radius: 3.7}
      - {center: [21.869, 27.402, 27.476], radius: 3.7}
      - {center: [25.717, 24.218, 27.717], radius: 3.7}
      - {center: [29.564, 21.034, 27.958], radius: 3.7}
      - {center: [33.412, 17.85, 28.2], radius: 3.7}
      - {center: [37.26, 14.666, 28.441], radius: 3.7}
      - {center: [14.075, 34.029, 31.985], radius: 3.7}
      - {center: [29.465, 21.293, 32.951], radius: 3.7}
      - {center: [33.313, 18.109, 33.192], radius: 3.7}
      - {center: [37.161, 14.925, 33.434], radius: 3.7}
      - {center: [13.976, 34.287, 36.978], radius: 3.7}
      - {center: [29.366, 21.552, 37.943], radius: 3.7}
      - {center: [33.214, 18.368, 38.184], radius: 3.7}
      - {center: [37.062, 15.184, 38.426], radius: 3.7}
      - {center: [13.877, 34.546, 41.97], radius: 3.7}
      - {center: [17.724, 31.362, 42.211], radius: 3.7}
      - {center: [25.42, 24.995, 42.694], radius: 3.7}
      - {center: [29.267, 21.811, 42.935], radius: 3.7}
      - {center: [33.115, 18.627, 43.177], radius: 3.7}
      - {center: [36.963, 15.443, 43.418], radius: 3.7}
      - {center: [13.778, 34.805, 46.962], radius: 3.7}
      - {center: [17.625, 31.621, 47.204], radius: 3.7}
      - {center: [21.473, 28.437, 47.445], radius: 3.7}
      - {center: [25.321, 25.254, 47.686], radius: 3.7}
      - {center: [29.168, 22.07, 47.928], radius: 3.7}
      - {center: [33.016, 18.886, 48.169], radius: 3.7}
      - {center: [36.864, 15.702, 48.41], radius: 3.7}
    oracle: {waypoints: [[11.127, 7.39, 38.316], [18.75, 14.75, 39.25], [20.75, 16.75, 38.75], [24.25, 25.25, 36.25], [34.058, 35.028, 37.337]], planned_length: 36.9279, driven_length: 36.0711, optimal_time: 12.0237, step_limit: 73, oracle_steps: 39, min_clearance: 2.4113, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5227, average_visibility: 6.4942, dispersion: 2.0671, characteristic_dimension: 8.0995, tortuosity: 1.0279, trap_depth: 0.0, score: 0.2847}
  - name: offset_walls3d-medium-016
    dim: 3
    family: offset_walls3d
    tier: medium
    step_limit: 73
    start: {position: [28.355, 8.194, 36.435], heading: 1.448, pitch: 0.0}
    target: {center: [40.165, 40.985, 43.64], radius: 2.0}
    obstacles:
      - {center: [48.342, 13.201, 44.613], radius: 3.7}
      - {center: [44.421, 13.951, 47.623], radius: 3.7}
      - {center: [49.642, 14.242, 37.741], radius: 3.7}
      - {center: [45.721, 14.993, 40.751], radius: 3.7}
      - {center: [41.8, 15.744, 43.761], radius: 3.7}
      - {center: [37.878, 16.495, 46.771], radius: 3.7}
      - {center: [33.957, 17.246, 49.781], radius: 3.7}
      - {center: [47.021, 16.035, 33.879], radius: 3.7}
      - {center: [43.099, 16.786, 36.889], radius: 3.7}
      - {center: [39.178, 17.537, 39.899], radius: 3.7}
      - {center: [35.257, 18.288, 42.909], radius: 3.7}
      - {center: [31.336, 19.038, 45.919], radius: 3.7}
      - {center: [27.415, 19.789, 48.929], radius: 3.7}
      - {center: [44.399, 17.828, 30.017], radius: 3.7}
      - {center: [28.715, 20.831, 42.057], radius: 3.7}
      - {center: [24.793, 21.582, 45.067], radius: 3.7}
      - {center: [20.872, 22.333, 48.077], radius: 3.7}
      - {center: [41.778, 19.62, 26.155], radius: 3.7}
      - {center: [26.093, 22.624, 38.195], radius: 3.7}
      - {center: [22.172, 23.375, 41.205], radius: 3.7}
      - {center: [18.251, 24.125, 44.215], radius: 3.7}
      - {center: [39.157, 21.413, 22.293], radius: 3.7}
      - {center: [35.235, 22.164, 25.303], radius: 3.7}
      - {center: [27.393, 23.666, 31.323], radius: 3.7}
      - {center: [23.472, 24.416, 34.333], radius: 3.7}
      - {center: [19.551, 25.167, 37.343], radius: 3.7}
      - {center: [15.629, 25.918, 40.353], radius: 3.7}
      - {center: [36.535, 23.206, 18.431], radius: 3.7}
      - {center: [32.614, 23.957, 21.441], radius: 3.7}
      - {center: [28.693, 24.707, 24.451], radius: 3.7}
      - {center: [24.772, 25.458, 27.461], radius: 3.7}
      - {center: [20.851, 26.209, 30.471], radius: 3.7}
      - {center: [16.929, 26.96, 33.481], radius: 3.7}
      - {center: [13.008, 27.711, 36.491], radius: 3.7}
      - {center: [49.703, 26.05, 43.18], radius: 3.7}
      - {center: [45.782, 26.8, 46.19], radius: 3.7}
      - {center: [41.86, 27.551, 49.2], radius: 3.7}
      - {center: [47.081, 27.842, 39.318], radius: 3.7}
      - {center: [43.16, 28.593, 42.328], radius: 3.7}
      - {center: [48.381, 28.884, 32.446], radius: 3.7}
      - {center: [44.46, 29.635, 35.456], radius: 3.7}
      - {center: [40.539, 30.386, 38.466], radius: 3.7}
      - {center: [45.76, 30.677, 28.584], radius: 3.7}
      - {center: [41.839, 31.428, 31.594], radius: 3.7}
      - {center: [37.918, 32.178, 34.604], radius: 3.7}
      - {center: [33.996, 32.929, 37.615], radius: 3.7}
      - {center: [30.075, 33.68, 40.625], radius: 3.7}
      - {center: [26.154, 34.431, 43.635], radius: 3.7}
      - {center: [22.233, 35.182, 46.645], radius: 3.7}
      - {center: [43.139, 32.469, 24.722], radius: 3.7}
      - {center: [39.217, 33.22, 27.732], radius: 3.7}
      - {center: [35.296, 33.971, 30.742], radius: 3.7}
      - {center: [31.375, 34.722, 33.753], radius: 3.7}
      - {center: [27.454, 35.473, 36.763], radius: 3.7}
      - {center: [23.533, 36.224, 39.773], radius: 3.7}
      - {center: [19.611, 36.974, 42.783], radius: 3.7}
      - {center: [40.517, 34.262, 20.86], radius: 3.7}
      - {center: [36.596, 35.013, 23.87], radius: 3.7}
      - {center: [32.675, 35.764, 26.881], radius: 3.7}
      - {center: [28.754, 36.515, 29.891], radius: 3.7}
      - {center: [24.832, 37.265, 32.901], radius: 3.7}
      - {center: [20.911, 38.016, 35.911], radius: 3.7}
      - {center: [16.99, 38.767, 38.921], radius: 3.7}
    oracle: {waypoints: [[28.355, 8.194, 36.435], [32.75, 20.75, 37.25], [35.25, 24.25, 39.75], [36.75, 29.75, 43.75], [40.165, 40.985, 43.64]], planned_length: 37.0101, driven_length: 36.1432, optimal_time: 12.0477, step_limit: 73, oracle_steps: 42, min_clearance: 2.3592, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5029, average_visibility: 6.4829, dispersion: 2.7422, characteristic_dimension: 7.9331, tortuosity: 1.0399, trap_depth: 0.0, score: 0.304}
  - name: offset_walls3d-medium-017
    dim: 3
    family: offset_walls3d
    tier: medium
    step_limit: 72
    start: {position: [8.229, 17.973, 13.45], heading: 0.799, pitch: 0.0}
    target: {center: [35.155, 40.025, 5.193], radius: 2.0}
    obstacles:
      - {center: [13.302, 38.815, 26.685], radius: 3.7}
      - {center: [12.003, 38.596, 21.862], radius: 3.7}
      - {center: [10.703, 38.377, 17.039], radius: 3.7}
      - {center: [9.404, 38.157, 12.216], radius: 3.7}
      - {center: [8.104, 37.938, 7.393], radius: 3.7}
      - {center: [6.805, 37.719, 2.569], radius: 3.7}
      - {center: [16.326, 34.884, 26.049], radius: 3.7}
      - {center: [15.027, 34.665, 21.226], radius: 3.7}
      - {center: [13.727, 34.446, 16.403], radius: 3.7}
      - {center: [12.428, 34.227, 11.58], radius: 3.7}
      - {center: [11.128, 34.007, 6.756], radius: 3.7}
      - {center: [9.829, 33.788, 1.933], radius: 3.7}
      - {center: [19.35, 30.954, 25.413], radius: 3.7}
      - {center: [18.051, 30.735, 20.59], radius: 3.7}
      - {center: [16.751, 30.515, 15.767], radius: 3.7}
      - {center: [22.374, 27.023, 24.777], radius: 3.7}
      - {center: [21.075, 26.804, 19.954], radius: 3.7}
      - {center: [19.775, 26.585, 15.131], radius: 3.7}
      - {center: [25.399, 23.093, 24.141], radius: 3.7}
      - {center: [24.099, 22.873, 19.318], radius: 3.7}
      - {center: [22.8, 22.654, 14.495], radius: 3.7}
      - {center: [21.5, 22.435, 9.671], radius: 3.7}
      - {center: [18.901, 21.996, 0.025], radius: 3.7}
      - {center: [28.423, 19.162, 23.505], radius: 3.7}
      - {center: [27.123, 18.943, 18.682], radius: 3.7}
      - {center: [25.824, 18.723, 13.858], radius: 3.7}
      - {center: [24.524, 18.504, 9.035], radius: 3.7}
      - {center: [23.225, 18.285, 4.212], radius: 3.7}
      - {center: [31.447, 15.231, 22.869], radius: 3.7}
      - {center: [30.147, 15.012, 18.046], radius: 3.7}
      - {center: [28.848, 14.793, 13.222], radius: 3.7}
      - {center: [27.548, 14.573, 8.399], radius: 3.7}
      - {center: [26.249, 14.354, 3.576], radius: 3.7}
      - {center: [22.335, 46.213, 23.915], radius: 3.7}
      - {center: [21.036, 45.994, 19.092], radius: 3.7}
      - {center: [19.736, 45.775, 14.269], radius: 3.7}
      - {center: [18.437, 45.555, 9.446], radius: 3.7}
      - {center: [17.137, 45.336, 4.622], radius: 3.7}
      - {center: [25.359, 42.283, 23.279], radius: 3.7}
      - {center: [24.06, 42.063, 18.456], radius: 3.7}
      - {center: [22.76, 41.844, 13.633], radius: 3.7}
      - {center: [21.461, 41.625, 8.81], radius: 3.7}
      - {center: [20.161, 41.405, 3.986], radius: 3.7}
      - {center: [28.383, 38.352, 22.643], radius: 3.7}
      - {center: [27.084, 38.133, 17.82], radius: 3.7}
      - {center: [24.485, 37.694, 8.173], radius: 3.7}
      - {center: [23.185, 37.475, 3.35], radius: 3.7}
      - {center: [31.407, 34.421, 22.007], radius: 3.7}
      - {center: [26.209, 33.544, 2.714], radius: 3.7}
      - {center: [34.432, 30.491, 21.371], radius: 3.7}
      - {center: [29.234, 29.614, 2.078], radius: 3.7}
      - {center: [37.456, 26.56, 20.735], radius: 3.7}
      - {center: [36.156, 26.341, 15.912], radius: 3.7}
      - {center: [34.857, 26.121, 11.088], radius: 3.7}
      - {center: [33.557, 25.902, 6.265], radius: 3.7}
      - {center: [32.258, 25.683, 1.442], radius: 3.7}
      - {center: [40.48, 22.629, 20.099], radius: 3.7}
      - {center: [39.18, 22.41, 15.275], radius: 3.7}
      - {center: [37.881, 22.191, 10.452], radius: 3.7}
      - {center: [36.581, 21.972, 5.629], radius: 3.7}
      - {center: [35.282, 21.752, 0.806], radius: 3.7}
    oracle: {waypoints: [[8.229, 17.973, 13.45], [17.75, 27.75, 9.25], [24.25, 31.25, 9.25], [27.75, 32.25, 9.25], [28.75, 33.25, 9.25], [35.155, 40.025, 5.193]], planned_length: 36.8831, driven_length: 35.9966, optimal_time: 11.9989, step_limit: 72, oracle_steps: 40, min_clearance: 2.3876, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5075, average_visibility: 6.4977, dispersion: 2.3311, characteristic_dimension: 8.429, tortuosity: 1.0311, trap_depth: 0.0, score: 0.2861}
  - name: offset_walls3d-medium-018
    dim: 3
    family: offset_walls3d
    tier: medium
    step_limit: 62
    start: {position: [32.99, 39.384, 22.504], heading: -2.101, pitch: 0.0}
    target: {center: [15.267, 15.797, 28.246], radius: 2.0}
    obstacles:
      - {center: [11.199, 43.892, 31.172], radius: 3.7}
      - {center: [15.031, 41.548, 33.37], radius: 3.7}
      - {center: [18.862, 39.204, 35.567], radius: 3.7}
      - {center: [22.693, 36.86, 37.765], radius: 3.7}
      - {center: [26.524, 34.517, 39.962], radius: 3.7}
      - {center: [30.355, 32.173, 42.16], radius: 3.7}
      - {center: [34.186, 29.829, 44.358], radius: 3.7}
      - {center: [12.476, 41.864, 26.783], radius: 3.7}
      - {center: [16.307, 39.52, 28.981], radius: 3.7}
      - {center: [27.8, 32.489, 35.574], radius: 3.7}
      - {center: [31.631, 30.145, 37.772], radius: 3.7}
      - {center: [35.463, 27.801, 39.969], radius: 3.7}
      - {center: [13.753, 39.836, 22.395], radius: 3.7}
      - {center: [17.584, 37.493, 24.593], radius: 3.7}
      - {center: [32.908, 28.117, 33.383], radius: 3.7}
      - {center: [36.739, 25.774, 35.581], radius: 3.7}
      - {center: [15.03, 37.809, 18.007], radius: 3.7}
      - {center: [18.861, 35.465, 20.204], radius: 3.7}
      - {center: [30.354, 28.433, 26.797], radius: 3.7}
      - {center: [34.185, 26.09, 28.995], radius: 3.7}
      - {center: [38.016, 23.746, 31.193], radius: 3.7}
      - {center: [16.307, 35.781, 13.618], radius: 3.7}
      - {center: [20.138, 33.437, 15.816], radius: 3.7}
      - {center: [23.969, 31.093, 18.014], radius: 3.7}
      - {center: [27.8, 28.75, 20.211], radius: 3.7}
      - {center: [31.631, 26.406, 22.409], radius: 3.7}
      - {center: [35.462, 24.062, 24.606], radius: 3.7}
      - {center: [39.293, 21.718, 26.804], radius: 3.7}
      - {center: [17.583, 33.753, 9.23], radius: 3.7}
      - {center: [21.414, 31.409, 11.428], radius: 3.7}
      - {center: [25.246, 29.066, 13.625], radius: 3.7}
      - {center: [29.077, 26.722, 15.823], radius: 3.7}
      - {center: [32.908, 24.378, 18.02], radius: 3.7}
      - {center: [36.739, 22.034, 20.218], radius: 3.7}
      - {center: [40.57, 19.69, 22.416], radius: 3.7}
      - {center: [18.86, 31.725, 4.841], radius: 3.7}
      - {center: [22.691, 29.382, 7.039], radius: 3.7}
      - {center: [26.522, 27.038, 9.237], radius: 3.7}
      - {center: [30.353, 24.694, 11.434], radius: 3.7}
      - {center: [34.184, 22.35, 13.632], radius: 3.7}
      - {center: [38.015, 20.006, 15.83], radius: 3.7}
      - {center: [41.846, 17.663, 18.027], radius: 3.7}
      - {center: [4.123, 34.475, 33.464], radius: 3.7}
      - {center: [7.954, 32.131, 35.662], radius: 3.7}
      - {center: [11.785, 29.788, 37.86], radius: 3.7}
      - {center: [15.617, 27.444, 40.057], radius: 3.7}
      - {center: [19.448, 25.1, 42.255], radius: 3.7}
      - {center: [23.279, 22.756, 44.452], radius: 3.7}
      - {center: [27.11, 20.412, 46.65], radius: 3.7}
      - {center: [5.4, 32.448, 29.076], radius: 3.7}
      - {center: [9.231, 30.104, 31.274], radius: 3.7}
      - {center: [13.062, 27.76, 33.471], radius: 3.7}
      - {center: [16.893, 25.416, 35.669], radius: 3.7}
      - {center: [20.724, 23.072, 37.866], radius: 3.7}
      - {center: [24.555, 20.728, 40.064], radius: 3.7}
      - {center: [28.386, 18.385, 42.262], radius: 3.7}
      - {center: [6.677, 30.42, 24.687], radius: 3.7}
      - {center: [10.508, 28.076, 26.885], radius: 3.7}
      - {center: [14.339, 25.732, 29.083], radius: 3.7}
      - {center: [18.17, 23.388, 31.28], radius: 3.7}
      - {center: [22.001, 21.045, 33.478], radius: 3.7}
      - {center: [25.832, 18.701, 35.676], radius: 3.7}
      - {center: [29.663, 16.357, 37.873], radius: 3.7}
      - {center: [7.954, 28.392, 20.299], radius: 3.7}
      - {center: [11.785, 26.048, 22.497], radius: 3.7}
      - {center: [15.616, 23.704, 24.694], radius: 3.7}
      - {center: [27.109, 16.673, 31.287], radius: 3.7}
      - {center: [30.94, 14.329, 33.485], radius: 3.7}
      - {center: [9.231, 26.364, 15.911], radius: 3.7}
      - {center: [13.062, 24.02, 18.108], radius: 3.7}
      - {center: [28.386, 14.645, 26.899], radius: 3.7}
      - {center: [32.217, 12.301, 29.097], radius: 3.7}
      - {center: [10.507, 24.337, 11.522], radius: 3.7}
      - {center: [14.338, 21.993, 13.72], radius: 3.7}
      - {center: [18.169, 19.649, 15.918], radius: 3.7}
      - {center: [29.663, 12.617, 22.51], radius: 3.7}
      - {center: [33.494, 10.274, 24.708], radius: 3.7}
      - {center: [11.784, 22.309, 7.134], radius: 3.7}
      - {center: [15.615, 19.965, 9.332], radius: 3.7}
      - {center: [19.446, 17.621, 11.529], radius: 3.7}
      - {center: [23.277, 15.277, 13.727], radius: 3.7}
      - {center: [27.108, 12.934, 15.924], radius: 3.7}
      - {center: [30.939, 10.59, 18.122], radius: 3.7}
      - {center: [34.77, 8.246, 20.32], radius: 3.7}
    oracle: {waypoints: [[32.99, 39.384, 22.504], [22.25, 28.75, 26.25], [21.75, 21.75, 26.25], [20.25, 19.75, 26.25], [15.267, 15.797, 28.246]], planned_length: 31.7554, driven_length: 30.928, optimal_time: 10.3093, step_limit: 62, oracle_steps: 36, min_clearance: 2.3479, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5136, average_visibility: 6.4609, dispersion: 2.5065, characteristic_dimension: 8.5257, tortuosity: 1.0565, trap_depth: 0.0, score: 0.2929}
  - name: offset_walls3d-medium-019
    dim: 3
    family: offset_walls3d
    tier: medium
    step_limit: 68
    start: {position: [35.203, 10.736, 7.124], heading: 2.063, pitch: 0.0}
    target: {center: [33.789, 42.301, 14.9], radius: 2.0}
    obstacles:
      - {center: [49.555, 22.242, 11.958], radius: 3.7}
      - {center: [48.908, 21.028, 16.765], radius: 3.7}
      - {center: [48.262, 19.815, 21.572], radius: 3.7}
      - {center: [47.615, 18.602, 26.379], radius: 3.7}
      - {center: [45.895, 24.614, 1.663], radius: 3.7}
      - {center: [45.248, 23.4, 6.47], radius: 3.7}
      - {center: [44.601, 22.187, 11.278], radius: 3.7}
      - {center: [43.955, 20.974, 16.085], radius: 3.7}
      - {center: [43.308, 19.761, 20.892], radius: 3.7}
      - {center: [42.662, 18.547, 25.7], radius: 3.7}
      - {center: [40.941, 24.559, 0.983], radius: 3.7}
      - {center: [40.295, 23.346, 5.79], radius: 3.7}
      - {center: [39.648, 22.133, 10.598], radius: 3.7}
      - {center: [39.002, 20.919, 15.405], radius: 3.7}
      - {center: [38.355, 19.706, 20.212], radius: 3.7}
      - {center: [37.708, 18.493, 25.02], radius: 3.7}
      - {center: [35.988, 24.505, 0.303], radius: 3.7}
      - {center: [34.048, 20.865, 14.725], radius: 3.7}
      - {center: [33.402, 19.652, 19.532], radius: 3.7}
      - {center: [32.755, 18.439, 24.34], radius: 3.7}
      - {center: [29.095, 20.811, 14.045], radius: 3.7}
      - {center: [28.449, 19.597, 18.852], radius: 3.7}
      - {center: [27.802, 18.384, 23.66], radius: 3.7}
      - {center: [24.142, 20.756, 13.365], radius: 3.7}
      - {center: [23.495, 19.543, 18.172], radius: 3.7}
      - {center: [22.849, 18.33, 22.98], radius: 3.7}
      - {center: [20.482, 23.128, 3.071], radius: 3.7}
      - {center: [19.835, 21.915, 7.878], radius: 3.7}
      - {center: [19.189, 20.702, 12.685], radius: 3.7}
      - {center: [18.542, 19.488, 17.492], radius: 3.7}
      - {center: [17.895, 18.275, 22.3], radius: 3.7}
      - {center: [49.68, 35.095, 10.018], radius: 3.7}
      - {center: [49.033, 33.882, 14.825], radius: 3.7}
      - {center: [48.386, 32.669, 19.633], radius: 3.7}
      - {center: [47.74, 31.456, 24.44], radius: 3.7}
      - {center: [47.093, 30.243, 29.247], radius: 3.7}
      - {center: [45.373, 36.254, 4.531], radius: 3.7}
      - {center: [44.726, 35.041, 9.338], radius: 3.7}
      - {center: [42.787, 31.401, 23.76], radius: 3.7}
      - {center: [42.14, 30.188, 28.567], radius: 3.7}
      - {center: [40.42, 36.2, 3.851], radius: 3.7}
      - {center: [39.773, 34.987, 8.658], radius: 3.7}
      - {center: [37.833, 31.347, 23.08], radius: 3.7}
      - {center: [37.187, 30.134, 27.887], radius: 3.7}
      - {center: [35.466, 36.145, 3.171], radius: 3.7}
      - {center: [34.82, 34.932, 7.978], radius: 3.7}
      - {center: [32.88, 31.292, 22.4], radius: 3.7}
      - {center: [32.234, 30.079, 27.207], radius: 3.7}
      - {center: [30.513, 36.091, 2.491], radius: 3.7}
      - {center: [29.867, 34.878, 7.298], radius: 3.7}
      - {center: [29.22, 33.664, 12.105], radius: 3.7}
      - {center: [28.573, 32.451, 16.913], radius: 3.7}
      - {center: [27.927, 31.238, 21.72], radius: 3.7}
      - {center: [27.28, 30.025, 26.527], radius: 3.7}
      - {center: [25.56, 36.036, 1.811], radius: 3.7}
      - {center: [24.913, 34.823, 6.618], radius: 3.7}
      - {center: [24.267, 33.61, 11.425], radius: 3.7}
      - {center: [23.62, 32.397, 16.233], radius: 3.7}
      - {center: [22.974, 31.183, 21.04], radius: 3.7}
      - {center: [22.327, 29.97, 25.847], radius: 3.7}
      - {center: [20.607, 35.982, 1.131], radius: 3.7}
      - {center: [19.96, 34.769, 5.938], radius: 3.7}
      - {center: [19.314, 33.555, 10.746], radius: 3.7}
      - {center: [18.667, 32.342, 15.553], radius: 3.7}
      - {center: [18.02, 31.129, 20.36], radius: 3.7}
      - {center: [17.374, 29.916, 25.167], radius: 3.7}
    oracle: {waypoints: [[35.203, 10.736, 7.124], [34.25, 22.75, 7.25], [34.25, 29.75, 12.25], [35.25, 32.25, 13.75], [35.25, 34.25, 14.25], [33.789, 42.301, 14.9]], planned_length: 34.0067, driven_length: 33.7246, optimal_time: 11.2415, step_limit: 68, oracle_steps: 39, min_clearance: 2.2556, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5028, average_visibility: 6.4134, dispersion: 2.4541, characteristic_dimension: 8.0968, tortuosity: 1.0451, trap_depth: 0.0, score: 0.298}
  - name: offset_walls3d-medium-020
    dim: 3
    family: offset_walls3d
    tier: medium
    step_limit: 66
    start: {position: [20.372, 6.778, 17.499], heading: 0.304, pitch: 0.0}
    target: {center: [41.503, 29.066, 25.389], radius: 2.0}
    obstacles:
      - {center: [38.081, 7.469, 2.97], radius: 3.7}
      - {center: [37.823, 6.022, 7.749], radius: 3.7}
      - {center: [37.566, 4.574, 12.528], radius: 3.7}
      - {center: [37.308, 3.127, 17.307], radius: 3.7}
      - {center: [37.05, 1.68, 22.086], radius: 3.7}
      - {center: [36.792, 0.232, 26.865], radius: 3.7}
      - {center: [34.362, 10.718, 3.753], radius: 3.7}
      - {center: [34.104, 9.271, 8.532], radius: 3.7}
      - {center: [33.847, 7.823, 13.311], radius: 3.7}
      - {center: [33.589, 6.376, 18.09], radius: 3.7}
      - {center: [33.331, 4.928, 22.869], radius: 3.7}
      - {center: [33.073, 3.481, 27.648], radius: 3.7}
      - {center: [32.815, 2.033, 32.427], radius: 3.7}
      - {center: [30.643, 13.967, 4.536], radius: 3.7}
      - {center: [30.385, 12.519, 9.315], radius: 3.7}
      - {center: [30.127, 11.072, 14.094], radius: 3.7}
      - {center: [29.87, 9.624, 18.873], radius: 3.7}
      - {center: [29.612, 8.177, 23.652], radius: 3.7}
      - {center: [29.354, 6.73, 28.431], radius: 3.7}
      - {center: [29.096, 5.282, 33.21], radius: 3.7}
      - {center: [26.924, 17.215, 5.32], radius: 3.7}
      - {center: [26.666, 15.768, 10.099], radius: 3.7}
      - {center: [25.893, 11.426, 24.436], radius: 3.7}
      - {center: [25.635, 9.978, 29.215], radius: 3.7}
      - {center: [25.377, 8.531, 33.994], radius: 3.7}
      - {center: [23.205, 20.464, 6.103], radius: 3.7}
      - {center: [22.174, 14.674, 25.219], radius: 3.7}
      - {center: [21.916, 13.227, 29.998], radius: 3.7}
      - {center: [21.658, 11.78, 34.777], radius: 3.7}
      - {center: [19.486, 23.713, 6.886], radius: 3.7}
      - {center: [19.228, 22.265, 11.665], radius: 3.7}
      - {center: [18.454, 17.923, 26.002], radius: 3.7}
      - {center: [18.197, 16.476, 30.781], radius: 3.7}
      - {center: [17.939, 15.028, 35.56], radius: 3.7}
      - {center: [15.766, 26.962, 7.67], radius: 3.7}
      - {center: [15.509, 25.514, 12.449], radius: 3.7}
      - {center: [15.251, 24.067, 17.228], radius: 3.7}
      - {center: [14.993, 22.619, 22.007], radius: 3.7}
      - {center: [14.735, 21.172, 26.786], radius: 3.7}
      - {center: [14.478, 19.725, 31.565], radius: 3.7}
      - {center: [14.22, 18.277, 36.344], radius: 3.7}
      - {center: [46.078, 15.904, 5.956], radius: 3.7}
      - {center: [45.82, 14.456, 10.735], radius: 3.7}
      - {center: [45.562, 13.009, 15.514], radius: 3.7}
      - {center: [45.304, 11.561, 20.293], radius: 3.7}
      - {center: [45.047, 10.114, 25.071], radius: 3.7}
      - {center: [44.789, 8.667, 29.85], radius: 3.7}
      - {center: [44.531, 7.219, 34.629], radius: 3.7}
      - {center: [42.359, 19.152, 6.739], radius: 3.7}
      - {center: [42.101, 17.705, 11.518], radius: 3.7}
      - {center: [41.843, 16.258, 16.297], radius: 3.7}
      - {center: [41.07, 11.915, 30.634], radius: 3.7}
      - {center: [40.812, 10.468, 35.413], radius: 3.7}
      - {center: [38.639, 22.401, 7.522], radius: 3.7}
      - {center: [38.382, 20.954, 12.301], radius: 3.7}
      - {center: [38.124, 19.506, 17.08], radius: 3.7}
      - {center: [37.093, 13.717, 36.196], radius: 3.7}
      - {center: [34.92, 25.65, 8.306], radius: 3.7}
      - {center: [34.663, 24.202, 13.085], radius: 3.7}
      - {center: [34.405, 22.755, 17.864], radius: 3.7}
      - {center: [33.631, 18.413, 32.201], radius: 3.7}
      - {center: [33.374, 16.965, 36.979], radius: 3.7}
      - {center: [31.201, 28.899, 9.089], radius: 3.7}
      - {center: [30.943, 27.451, 13.868], radius: 3.7}
      - {center: [30.686, 26.004, 18.647], radius: 3.7}
      - {center: [30.428, 24.556, 23.426], radius: 3.7}
      - {center: [30.17, 23.109, 28.205], radius: 3.7}
      - {center: [29.912, 21.662, 32.984], radius: 3.7}
      - {center: [29.655, 20.214, 37.763], radius: 3.7}
      - {center: [27.482, 32.147, 9.872], radius: 3.7}
      - {center: [27.224, 30.7, 14.651], radius: 3.7}
      - {center: [26.967, 29.253, 19.43], radius: 3.7}
      - {center: [26.709, 27.805, 24.209], radius: 3.7}
      - {center: [26.451, 26.358, 28.988], radius: 3.7}
      - {center: [26.193, 24.91, 33.767], radius: 3.7}
      - {center: [25.935, 23.463, 38.546], radius: 3.7}
      - {center: [23.763, 35.396, 10.656], radius: 3.7}
      - {center: [23.505, 33.949, 15.435], radius: 3.7}
      - {center: [23.247, 32.501, 20.214], radius: 3.7}
      - {center: [22.99, 31.054, 24.993], radius: 3.7}
      - {center: [22.732, 29.606, 29.772], radius: 3.7}
      - {center: [22.474, 28.159, 34.551], radius: 3.7}
      - {center: [22.216, 26.712, 39.33], radius: 3.7}
    oracle: {waypoints: [[20.372, 6.778, 17.499], [25.25, 13.75, 17.75], [29.75, 18.25, 22.25], [32.25, 18.25, 22.75], [34.25, 19.75, 24.75], [41.75, 27.75, 25.25], [41.503, 29.066, 25.389]], planned_length: 34.3815, driven_length: 32.6322, optimal_time: 10.8774, step_limit: 66, oracle_steps: 42, min_clearance: 2.4992, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5079, average_visibility: 6.3984, dispersion: 2.6619, characteristic_dimension: 7.8822, tortuosity: 1.0842, trap_depth: 0.0, score: 0.3115}
  - name: offset_walls3d-medium-021
    dim: 3
    family: offset_walls3d
    tier: medium
    step_limit: 70
    start: {position: [5.407, 32.77, 42.863], heading: -0.289, pitch: 0.0}
    target: {center: [38.388, 34.592, 35.418], radius: 2.0}
    obstacles:
      - {center: [18.168, 18.101, 49.864], radius: 3.7}
      - {center: [17.061, 18.221, 44.99], radius: 3.7}
      - {center: [16.825, 23.212, 45.165], radius: 3.7}
      - {center: [16.117, 38.186, 45.692], radius: 3.7}
      - {center: [15.881, 43.177, 45.868], radius: 3.7}
      - {center: [15.645, 48.169, 46.043], radius: 3.7}
      - {center: [15.954, 18.34, 40.115], radius: 3.7}
      - {center: [15.718, 23.331, 40.291], radius: 3.7}
      - {center: [15.01, 38.305, 40.818], radius: 3.7}
      - {center: [14.774, 43.296, 40.993], radius: 3.7}
      - {center: [14.538, 48.288, 41.169], radius: 3.7}
      - {center: [14.847, 18.459, 35.241], radius: 3.7}
      - {center: [14.611, 23.45, 35.416], radius: 3.7}
      - {center: [14.375, 28.442, 35.592], radius: 3.7}
      - {center: [14.139, 33.433, 35.768], radius: 3.7}
      - {center: [13.903, 38.424, 35.943], radius: 3.7}
      - {center: [13.667, 43.416, 36.119], radius: 3.7}
      - {center: [13.431, 48.407, 36.295], radius: 3.7}
      - {center: [13.74, 18.578, 30.366], radius: 3.7}
      - {center: [13.504, 23.569, 30.542], radius: 3.7}
      - {center: [13.268, 28.561, 30.718], radius: 3.7}
      - {center: [13.032, 33.552, 30.893], radius: 3.7}
      - {center: [12.796, 38.543, 31.069], radius: 3.7}
      - {center: [12.56, 43.535, 31.244], radius: 3.7}
      - {center: [12.324, 48.526, 31.42], radius: 3.7}
      - {center: [12.633, 18.697, 25.492], radius: 3.7}
      - {center: [12.397, 23.689, 25.668], radius: 3.7}
      - {center: [12.161, 28.68, 25.843], radius: 3.7}
      - {center: [11.925, 33.671, 26.019], radius: 3.7}
      - {center: [11.689, 38.663, 26.194], radius: 3.7}
      - {center: [11.453, 43.654, 26.37], radius: 3.7}
      - {center: [11.217, 48.645, 26.546], radius: 3.7}
      - {center: [29.856, 18.747, 47.226], radius: 3.7}
      - {center: [29.62, 23.738, 47.401], radius: 3.7}
      - {center: [29.384, 28.73, 47.577], radius: 3.7}
      - {center: [29.148, 33.721, 47.752], radius: 3.7}
      - {center: [28.912, 38.712, 47.928], radius: 3.7}
      - {center: [28.676, 43.704, 48.104], radius: 3.7}
      - {center: [28.44, 48.695, 48.279], radius: 3.7}
      - {center: [28.749, 18.866, 42.351], radius: 3.7}
      - {center: [28.513, 23.857, 42.527], radius: 3.7}
      - {center: [28.277, 28.849, 42.702], radius: 3.7}
      - {center: [28.041, 33.84, 42.878], radius: 3.7}
      - {center: [27.805, 38.831, 43.054], radius: 3.7}
      - {center: [27.569, 43.823, 43.229], radius: 3.7}
      - {center: [27.333, 48.814, 43.405], radius: 3.7}
      - {center: [27.642, 18.985, 37.477], radius: 3.7}
      - {center: [27.406, 23.977, 37.652], radius: 3.7}
      - {center: [27.17, 28.968, 37.828], radius: 3.7}
      - {center: [26.462, 43.942, 38.355], radius: 3.7}
      - {center: [26.226, 48.933, 38.53], radius: 3.7}
      - {center: [26.535, 19.104, 32.602], radius: 3.7}
      - {center: [26.299, 24.096, 32.778], radius: 3.7}
      - {center: [26.063, 29.087, 32.953], radius: 3.7}
      - {center: [25.355, 44.061, 33.48], radius: 3.7}
      - {center: [25.119, 49.052, 33.656], radius: 3.7}
      - {center: [25.428, 19.224, 27.728], radius: 3.7}
      - {center: [25.192, 24.215, 27.903], radius: 3.7}
      - {center: [24.956, 29.206, 28.079], radius: 3.7}
      - {center: [24.248, 44.18, 28.606], radius: 3.7}
      - {center: [24.012, 49.172, 28.781], radius: 3.7}
      - {center: [24.321, 19.343, 22.853], radius: 3.7}
      - {center: [24.085, 24.334, 23.029], radius: 3.7}
      - {center: [23.849, 29.325, 23.205], radius: 3.7}
      - {center: [23.613, 34.317, 23.38], radius: 3.7}
      - {center: [23.377, 39.308, 23.556], radius: 3.7}
      - {center: [23.141, 44.299, 23.731], radius: 3.7}
      - {center: [22.905, 49.291, 23.907], radius: 3.7}
    oracle: {waypoints: [[5.407, 32.77, 42.863], [15.25, 32.25, 42.25], [18.25, 32.25, 40.75], [26.25, 35.25, 35.75], [38.388, 34.592, 35.418]], planned_length: 35.2897, driven_length: 34.6976, optimal_time: 11.5659, step_limit: 70, oracle_steps: 39, min_clearance: 2.2947, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5091, average_visibility: 6.4719, dispersion: 2.2704, characteristic_dimension: 7.8079, tortuosity: 1.0422, trap_depth: 0.0, score: 0.2965}
  - name: offset_walls3d-medium-022
    dim: 3
    family: offset_walls3d
    tier: medium
    step_limit: 64
    start: {position: [36.862, 7.39, 37.937], heading: 1.642, pitch: 0.0}
    target: {center: [25.175, 35.928, 36.102], radius: 2.0}
    obstacles:
      - {center: [46.839, 21.349, 48.093], radius: 3.7}
      - {center: [42.222, 19.444, 47.863], radius: 3.7}
      - {center: [37.606, 17.538, 47.633], radius: 3.7}
      - {center: [32.989, 15.633, 47.403], radius: 3.7}
      - {center: [28.372, 13.727, 47.173], radius: 3.7}
      - {center: [23.755, 11.822, 46.943], radius: 3.7}
      - {center: [19.138, 9.916, 46.712], radius: 3.7}
      - {center: [47.165, 21.162, 43.107], radius: 3.7}
      - {center: [42.548, 19.257, 42.877], radius: 3.7}
      - {center: [37.931, 17.351, 42.647], radius: 3.7}
      - {center: [33.314, 15.446, 42.417], radius: 3.7}
      - {center: [28.697, 13.54, 42.187], radius: 3.7}
      - {center: [24.08, 11.635, 41.957], radius: 3.7}
      - {center: [19.463, 9.729, 41.727], radius: 3.7}
      - {center: [47.491, 20.975, 38.121], radius: 3.7}
      - {center: [42.874, 19.07, 37.891], radius: 3.7}
      - {center: [29.023, 13.353, 37.201], radius: 3.7}
      - {center: [24.406, 11.448, 36.971], radius: 3.7}
      - {center: [19.789, 9.542, 36.741], radius: 3.7}
      - {center: [47.816, 20.788, 33.135], radius: 3.7}
      - {center: [43.199, 18.883, 32.905], radius: 3.7}
      - {center: [29.349, 13.166, 32.215], radius: 3.7}
      - {center: [24.732, 11.261, 31.985], radius: 3.7}
      - {center: [20.115, 9.355, 31.755], radius: 3.7}
      - {center: [48.142, 20.601, 28.149], radius: 3.7}
      - {center: [43.525, 18.696, 27.919], radius: 3.7}
      - {center: [29.674, 12.979, 27.229], radius: 3.7}
      - {center: [25.057, 11.074, 26.999], radius: 3.7}
      - {center: [20.441, 9.168, 26.769], radius: 3.7}
      - {center: [48.468, 20.414, 23.164], radius: 3.7}
      - {center: [43.851, 18.509, 22.933], radius: 3.7}
      - {center: [39.234, 16.603, 22.703], radius: 3.7}
      - {center: [34.617, 14.698, 22.473], radius: 3.7}
      - {center: [30.0, 12.792, 22.243], radius: 3.7}
      - {center: [25.383, 10.886, 22.013], radius: 3.7}
      - {center: [20.766, 8.981, 21.783], radius: 3.7}
      - {center: [42.3, 32.435, 47.38], radius: 3.7}
      - {center: [37.683, 30.529, 47.15], radius: 3.7}
      - {center: [33.066, 28.624, 46.92], radius: 3.7}
      - {center: [19.215, 22.907, 46.23], radius: 3.7}
      - {center: [14.598, 21.002, 46.0], radius: 3.7}
      - {center: [42.625, 32.248, 42.395], radius: 3.7}
      - {center: [38.008, 30.342, 42.164], radius: 3.7}
      - {center: [33.391, 28.437, 41.934], radius: 3.7}
      - {center: [19.541, 22.72, 41.244], radius: 3.7}
      - {center: [14.924, 20.814, 41.014], radius: 3.7}
      - {center: [42.951, 32.061, 37.409], radius: 3.7}
      - {center: [38.334, 30.155, 37.179], radius: 3.7}
      - {center: [33.717, 28.25, 36.949], radius: 3.7}
      - {center: [19.866, 22.533, 36.258], radius: 3.7}
      - {center: [15.249, 20.627, 36.028], radius: 3.7}
      - {center: [43.277, 31.874, 32.423], radius: 3.7}
      - {center: [38.66, 29.968, 32.193], radius: 3.7}
      - {center: [34.043, 28.062, 31.963], radius: 3.7}
      - {center: [29.426, 26.157, 31.733], radius: 3.7}
      - {center: [24.809, 24.251, 31.503], radius: 3.7}
      - {center: [20.192, 22.346, 31.272], radius: 3.7}
      - {center: [15.575, 20.44, 31.042], radius: 3.7}
      - {center: [43.602, 31.686, 27.437], radius: 3.7}
      - {center: [38.985, 29.781, 27.207], radius: 3.7}
      - {center: [34.368, 27.875, 26.977], radius: 3.7}
      - {center: [29.752, 25.97, 26.747], radius: 3.7}
      - {center: [25.135, 24.064, 26.517], radius: 3.7}
      - {center: [20.518, 22.159, 26.287], radius: 3.7}
      - {center: [15.901, 20.253, 26.056], radius: 3.7}
      - {center: [43.928, 31.499, 22.451], radius: 3.7}
      - {center: [39.311, 29.594, 22.221], radius: 3.7}
      - {center: [34.694, 27.688, 21.991], radius: 3.7}
      - {center: [30.077, 25.783, 21.761], radius: 3.7}
      - {center: [25.46, 23.877, 21.531], radius: 3.7}
      - {center: [20.843, 21.972, 21.301], radius: 3.7}
      - {center: [16.226, 20.066, 21.071], radius: 3.7}
    oracle: {waypoints: [[36.862, 7.39, 37.937], [36.25, 15.75, 36.75], [34.75, 17.75, 36.75], [26.75, 25.75, 37.75], [25.175, 35.928, 36.102]], planned_length: 32.754, driven_length: 31.5806, optimal_time: 10.5269, step_limit: 64, oracle_steps: 35, min_clearance: 2.379, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5069, average_visibility: 6.3998, dispersion: 2.6917, characteristic_dimension: 7.7946, tortuosity: 1.0602, trap_depth: 0.0, score: 0.31}
  - name: offset_walls3d-medium-023
    dim: 3
    family: offset_walls3d
    tier: medium
    step_limit: 68
    start: {position: [6.666, 34.026, 5.943], heading: -0.066, pitch: 0.0}
    target: {center: [37.312, 42.79, 17.343], radius: 2.0}
    obstacles:
      - {center: [14.973, 24.951, 27.165], radius: 3.7}
      - {center: [14.022, 29.731, 26.047], radius: 3.7}
      - {center: [13.071, 34.511, 24.929], radius: 3.7}
      - {center: [12.12, 39.29, 23.811], radius: 3.7}
      - {center: [11.169, 44.07, 22.693], radius: 3.7}
      - {center: [10.218, 48.85, 21.575], radius: 3.7}
      - {center: [16.872, 24.259, 22.591], radius: 3.7}
      - {center: [15.921, 29.039, 21.474], radius: 3.7}
      - {center: [14.97, 33.819, 20.356], radius: 3.7}
      - {center: [14.019, 38.599, 19.238], radius: 3.7}
      - {center: [13.068, 43.378, 18.12], radius: 3.7}
      - {center: [12.117, 48.158, 17.002], radius: 3.7}
      - {center: [18.772, 23.568, 18.018], radius: 3.7}
      - {center: [17.82, 28.347, 16.9], radius: 3.7}
      - {center: [16.869, 33.127, 15.782], radius: 3.7}
      - {center: [15.918, 37.907, 14.665], radius: 3.7}
      - {center: [14.016, 47.466, 12.429], radius: 3.7}
      - {center: [20.671, 22.876, 13.445], radius: 3.7}
      - {center: [19.72, 27.656, 12.327], radius: 3.7}
      - {center: [18.768, 32.435, 11.209], radius: 3.7}
      - {center: [22.57, 22.184, 8.872], radius: 3.7}
      - {center: [21.619, 26.964, 7.754], radius: 3.7}
      - {center: [20.668, 31.744, 6.636], radius: 3.7}
      - {center: [24.469, 21.493, 4.298], radius: 3.7}
      - {center: [23.518, 26.272, 3.18], radius: 3.7}
      - {center: [22.567, 31.052, 2.062], radius: 3.7}
      - {center: [21.616, 35.832, 0.945], radius: 3.7}
      - {center: [25.837, 28.058, 31.206], radius: 3.7}
      - {center: [24.886, 32.838, 30.088], radius: 3.7}
      - {center: [23.935, 37.617, 28.97], radius: 3.7}
      - {center: [22.984, 42.397, 27.852], radius: 3.7}
      - {center: [22.033, 47.177, 26.734], radius: 3.7}
      - {center: [27.736, 27.366, 26.633], radius: 3.7}
      - {center: [26.785, 32.146, 25.515], radius: 3.7}
      - {center: [25.834, 36.926, 24.397], radius: 3.7}
      - {center: [24.883, 41.705, 23.279], radius: 3.7}
      - {center: [23.932, 46.485, 22.161], radius: 3.7}
      - {center: [29.635, 26.674, 22.059], radius: 3.7}
      - {center: [25.831, 45.793, 17.588], radius: 3.7}
      - {center: [31.534, 25.983, 17.486], radius: 3.7}
      - {center: [27.73, 45.102, 13.015], radius: 3.7}
      - {center: [26.779, 49.881, 11.897], radius: 3.7}
      - {center: [33.433, 25.291, 12.913], radius: 3.7}
      - {center: [32.482, 30.071, 11.795], radius: 3.7}
      - {center: [30.58, 39.63, 9.559], radius: 3.7}
      - {center: [29.629, 44.41, 8.441], radius: 3.7}
      - {center: [28.678, 49.19, 7.323], radius: 3.7}
      - {center: [35.332, 24.599, 8.339], radius: 3.7}
      - {center: [34.381, 29.379, 7.222], radius: 3.7}
      - {center: [33.43, 34.159, 6.104], radius: 3.7}
      - {center: [32.479, 38.938, 4.986], radius: 3.7}
      - {center: [31.528, 43.718, 3.868], radius: 3.7}
      - {center: [30.577, 48.498, 2.75], radius: 3.7}
      - {center: [37.231, 23.908, 3.766], radius: 3.7}
      - {center: [36.28, 28.687, 2.648], radius: 3.7}
      - {center: [35.329, 33.467, 1.53], radius: 3.7}
      - {center: [34.378, 38.247, 0.412], radius: 3.7}
    oracle: {waypoints: [[6.666, 34.026, 5.943], [18.25, 38.25, 8.75], [20.25, 39.25, 10.25], [27.25, 39.25, 15.25], [28.75, 39.75, 16.25], [37.312, 42.79, 17.343]], planned_length: 34.9625, driven_length: 33.9622, optimal_time: 11.3207, step_limit: 68, oracle_steps: 38, min_clearance: 2.4706, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5041, average_visibility: 6.4824, dispersion: 2.5343, characteristic_dimension: 8.1491, tortuosity: 1.0328, trap_depth: 0.0, score: 0.2953}
  - name: offset_walls3d-medium-024
    dim: 3
    family: offset_walls3d
    tier: medium
    step_limit: 69
    start: {position: [37.76, 44.288, 40.497], heading: -2.898, pitch: 0.0}
    target: {center: [5.268, 36.171, 36.342], radius: 2.0}
    obstacles:
      - {center: [24.48, 44.504, 49.628], radius: 3.7}
      - {center: [25.769, 39.731, 48.877], radius: 3.7}
      - {center: [27.057, 34.959, 48.125], radius: 3.7}
      - {center: [28.345, 30.187, 47.374], radius: 3.7}
      - {center: [29.633, 25.414, 46.622], radius: 3.7}
      - {center: [24.887, 45.386, 44.724], radius: 3.7}
      - {center: [26.175, 40.613, 43.972], radius: 3.7}
      - {center: [27.464, 35.841, 43.221], radius: 3.7}
      - {center: [28.752, 31.069, 42.469], radius: 3.7}
      - {center: [30.04, 26.296, 41.718], radius: 3.7}
      - {center: [25.294, 46.268, 39.819], radius: 3.7}
      - {center: [29.159, 31.951, 37.564], radius: 3.7}
      - {center: [30.447, 27.179, 36.813], radius: 3.7}
      - {center: [25.701, 47.15, 34.914], radius: 3.7}
      - {center: [29.566, 32.833, 32.66], radius: 3.7}
      - {center: [30.854, 28.061, 31.908], radius: 3.7}
      - {center: [26.108, 48.032, 30.01], radius: 3.7}
      - {center: [29.973, 33.715, 27.755], radius: 3.7}
      - {center: [31.261, 28.943, 27.003], radius: 3.7}
      - {center: [26.515, 48.915, 25.105], radius: 3.7}
      - {center: [27.803, 44.142, 24.353], radius: 3.7}
      - {center: [29.091, 39.37, 23.602], radius: 3.7}
      - {center: [30.38, 34.598, 22.85], radius: 3.7}
      - {center: [31.668, 29.825, 22.099], radius: 3.7}
      - {center: [11.638, 46.39, 48.902], radius: 3.7}
      - {center: [15.503, 32.073, 46.648], radius: 3.7}
      - {center: [16.792, 27.3, 45.896], radius: 3.7}
      - {center: [18.08, 22.528, 45.145], radius: 3.7}
      - {center: [12.045, 47.272, 43.998], radius: 3.7}
      - {center: [15.91, 32.955, 41.743], radius: 3.7}
      - {center: [17.198, 28.182, 40.992], radius: 3.7}
      - {center: [18.487, 23.41, 40.24], radius: 3.7}
      - {center: [12.452, 48.154, 39.093], radius: 3.7}
      - {center: [16.317, 33.837, 36.838], radius: 3.7}
      - {center: [17.605, 29.065, 36.087], radius: 3.7}
      - {center: [18.894, 24.292, 35.335], radius: 3.7}
      - {center: [12.859, 49.036, 34.188], radius: 3.7}
      - {center: [14.147, 44.264, 33.437], radius: 3.7}
      - {center: [15.436, 39.492, 32.685], radius: 3.7}
      - {center: [16.724, 34.719, 31.934], radius: 3.7}
      - {center: [18.012, 29.947, 31.182], radius: 3.7}
      - {center: [19.3, 25.175, 30.431], radius: 3.7}
      - {center: [13.266, 49.919, 29.284], radius: 3.7}
      - {center: [14.554, 45.146, 28.532], radius: 3.7}
      - {center: [15.842, 40.374, 27.78], radius: 3.7}
      - {center: [17.131, 35.601, 27.029], radius: 3.7}
      - {center: [18.419, 30.829, 26.277], radius: 3.7}
      - {center: [19.707, 26.057, 25.526], radius: 3.7}
      - {center: [14.961, 46.028, 23.627], radius: 3.7}
      - {center: [16.249, 41.256, 22.876], radius: 3.7}
      - {center: [17.538, 36.484, 22.124], radius: 3.7}
      - {center: [18.826, 31.711, 21.373], radius: 3.7}
      - {center: [20.114, 26.939, 20.621], radius: 3.7}
    oracle: {waypoints: [[37.76, 44.288, 40.497], [27.25, 40.25, 37.75], [19.25, 40.25, 37.75], [16.25, 39.75, 39.25], [13.25, 39.25, 39.25], [5.268, 36.171, 36.342]], planned_length: 35.0578, driven_length: 34.0107, optimal_time: 11.3369, step_limit: 69, oracle_steps: 40, min_clearance: 1.9456, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5326, average_visibility: 6.43, dispersion: 2.5493, characteristic_dimension: 8.1841, tortuosity: 1.0388, trap_depth: 0.0, score: 0.2964}
  - name: offset_walls3d-medium-025
    dim: 3
    family: offset_walls3d
    tier: medium
    step_limit: 79
    start: {position: [10.217, 11.951, 19.513], heading: 1.766, pitch: 0.0}
    target: {center: [20.687, 43.868, 29.545], radius: 2.0}
    obstacles:
      - {center: [20.023, 28.016, 3.308], radius: 3.7}
      - {center: [22.257, 26.024, 7.313], radius: 3.7}
      - {center: [24.491, 24.033, 11.318], radius: 3.7}
      - {center: [26.725, 22.041, 15.324], radius: 3.7}
      - {center: [28.959, 20.049, 19.329], radius: 3.7}
      - {center: [31.193, 18.057, 23.334], radius: 3.7}
      - {center: [33.426, 16.065, 27.34], radius: 3.7}
      - {center: [15.807, 28.573, 5.936], radius: 3.7}
      - {center: [18.04, 26.581, 9.942], radius: 3.7}
      - {center: [20.274, 24.589, 13.947], radius: 3.7}
      - {center: [22.508, 22.598, 17.952], radius: 3.7}
      - {center: [24.742, 20.606, 21.958], radius: 3.7}
      - {center: [26.976, 18.614, 25.963], radius: 3.7}
      - {center: [29.21, 16.622, 29.968], radius: 3.7}
      - {center: [11.59, 29.13, 8.565], radius: 3.7}
      - {center: [13.824, 27.138, 12.57], radius: 3.7}
      - {center: [16.058, 25.146, 16.576], radius: 3.7}
      - {center: [18.292, 23.155, 20.581], radius: 3.7}
      - {center: [20.525, 21.163, 24.586], radius: 3.7}
      - {center: [22.759, 19.171, 28.592], radius: 3.7}
      - {center: [24.993, 17.179, 32.597], radius: 3.7}
      - {center: [7.373, 29.687, 11.194], radius: 3.7}
      - {center: [9.607, 27.695, 15.199], radius: 3.7}
      - {center: [11.841, 25.703, 19.204], radius: 3.7}
      - {center: [16.309, 21.72, 27.215], radius: 3.7}
      - {center: [18.543, 19.728, 31.22], radius: 3.7}
      - {center: [20.777, 17.736, 35.226], radius: 3.7}
      - {center: [3.157, 30.244, 13.822], radius: 3.7}
      - {center: [5.391, 28.252, 17.828], radius: 3.7}
      - {center: [14.326, 20.285, 33.849], radius: 3.7}
      - {center: [16.56, 18.293, 37.854], radius: 3.7}
      - {center: [1.174, 28.809, 20.456], radius: 3.7}
      - {center: [10.11, 20.842, 36.478], radius: 3.7}
      - {center: [12.343, 18.85, 40.483], radius: 3.7}
      - {center: [1.425, 25.382, 31.096], radius: 3.7}
      - {center: [3.659, 23.391, 35.101], radius: 3.7}
      - {center: [5.893, 21.399, 39.106], radius: 3.7}
      - {center: [8.127, 19.407, 43.112], radius: 3.7}
      - {center: [23.607, 38.941, 6.742], radius: 3.7}
      - {center: [25.841, 36.95, 10.747], radius: 3.7}
      - {center: [28.075, 34.958, 14.752], radius: 3.7}
      - {center: [30.309, 32.966, 18.758], radius: 3.7}
      - {center: [32.543, 30.974, 22.763], radius: 3.7}
      - {center: [34.776, 28.982, 26.768], radius: 3.7}
      - {center: [37.01, 26.991, 30.774], radius: 3.7}
      - {center: [19.39, 39.498, 9.371], radius: 3.7}
      - {center: [21.624, 37.507, 13.376], radius: 3.7}
      - {center: [30.56, 29.539, 29.397], radius: 3.7}
      - {center: [32.794, 27.548, 33.402], radius: 3.7}
      - {center: [15.174, 40.055, 11.999], radius: 3.7}
      - {center: [17.408, 38.063, 16.005], radius: 3.7}
      - {center: [26.343, 30.096, 32.026], radius: 3.7}
      - {center: [28.577, 28.105, 36.031], radius: 3.7}
      - {center: [10.957, 40.612, 14.628], radius: 3.7}
      - {center: [13.191, 38.62, 18.633], radius: 3.7}
      - {center: [15.425, 36.629, 22.639], radius: 3.7}
      - {center: [19.893, 32.645, 30.649], radius: 3.7}
      - {center: [22.127, 30.653, 34.654], radius: 3.7}
      - {center: [24.361, 28.661, 38.66], radius: 3.7}
      - {center: [6.741, 41.169, 17.257], radius: 3.7}
      - {center: [8.974, 39.177, 21.262], radius: 3.7}
      - {center: [11.208, 37.186, 25.267], radius: 3.7}
      - {center: [13.442, 35.194, 29.273], radius: 3.7}
      - {center: [15.676, 33.202, 33.278], radius: 3.7}
      - {center: [17.91, 31.21, 37.283], radius: 3.7}
      - {center: [20.144, 29.218, 41.288], radius: 3.7}
      - {center: [2.524, 41.726, 19.885], radius: 3.7}
      - {center: [4.758, 39.734, 23.891], radius: 3.7}
      - {center: [6.992, 37.742, 27.896], radius: 3.7}
      - {center: [9.226, 35.751, 31.901], radius: 3.7}
      - {center: [11.46, 33.759, 35.907], radius: 3.7}
      - {center: [13.693, 31.767, 39.912], radius: 3.7}
      - {center: [15.927, 29.775, 43.917], radius: 3.7}
      - {center: [0.541, 40.291, 26.519], radius: 3.7}
      - {center: [2.775, 38.299, 30.525], radius: 3.7}
      - {center: [5.009, 36.308, 34.53], radius: 3.7}
      - {center: [7.243, 34.316, 38.535], radius: 3.7}
      - {center: [9.477, 32.324, 42.541], radius: 3.7}
      - {center: [11.711, 30.332, 46.546], radius: 3.7}
    oracle: {waypoints: [[10.217, 11.951, 19.513], [10.25, 23.25, 24.75], [11.25, 25.25, 25.75], [15.75, 29.75, 25.75], [19.75, 32.25, 24.25], [21.25, 34.75, 24.75], [20.687, 43.868, 29.545]], planned_length: 39.4923, driven_length: 39.2633, optimal_time: 13.0878, step_limit: 79, oracle_steps: 48, min_clearance: 1.9903, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5045, average_visibility: 6.5029, dispersion: 2.1635, characteristic_dimension: 8.6021, tortuosity: 1.1265, trap_depth: 0.1752, score: 0.2978}
  - name: offset_walls3d-medium-026
    dim: 3
    family: offset_walls3d
    tier: medium
    step_limit: 64
    start: {position: [44.114, 38.368, 33.315], heading: -1.695, pitch: 0.0}
    target: {center: [43.93, 7.713, 40.85], radius: 2.0}
    obstacles:
      - {center: [23.282, 29.741, 31.069], radius: 3.7}
      - {center: [26.04, 30.721, 35.123], radius: 3.7}
      - {center: [28.797, 31.701, 39.177], radius: 3.7}
      - {center: [31.555, 32.681, 43.231], radius: 3.7}
      - {center: [34.312, 33.661, 47.285], radius: 3.7}
      - {center: [27.453, 29.059, 28.397], radius: 3.7}
      - {center: [30.211, 30.039, 32.451], radius: 3.7}
      - {center: [32.968, 31.019, 36.505], radius: 3.7}
      - {center: [35.726, 31.999, 40.559], radius: 3.7}
      - {center: [38.483, 32.979, 44.613], radius: 3.7}
      - {center: [41.24, 33.959, 48.668], radius: 3.7}
      - {center: [31.624, 28.377, 25.725], radius: 3.7}
      - {center: [34.381, 29.357, 29.779], radius: 3.7}
      - {center: [37.139, 30.337, 33.833], radius: 3.7}
      - {center: [39.896, 31.317, 37.887], radius: 3.7}
      - {center: [42.654, 32.297, 41.941], radius: 3.7}
      - {center: [45.411, 33.278, 45.996], radius: 3.7}
      - {center: [35.795, 27.695, 23.053], radius: 3.7}
      - {center: [38.552, 28.675, 27.107], radius: 3.7}
      - {center: [41.31, 29.656, 31.161], radius: 3.7}
      - {center: [49.582, 32.596, 43.324], radius: 3.7}
      - {center: [39.966, 27.014, 20.381], radius: 3.7}
      - {center: [42.723, 27.994, 24.435], radius: 3.7}
      - {center: [45.481, 28.974, 28.489], radius: 3.7}
      - {center: [44.136, 26.332, 17.709], radius: 3.7}
      - {center: [46.894, 27.312, 21.763], radius: 3.7}
      - {center: [49.651, 28.292, 25.817], radius: 3.7}
      - {center: [48.307, 25.65, 15.037], radius: 3.7}
      - {center: [23.213, 18.088, 33.933], radius: 3.7}
      - {center: [25.97, 19.068, 37.988], radius: 3.7}
      - {center: [28.727, 20.048, 42.042], radius: 3.7}
      - {center: [31.485, 21.028, 46.096], radius: 3.7}
      - {center: [27.383, 17.406, 31.261], radius: 3.7}
      - {center: [30.141, 18.386, 35.316], radius: 3.7}
      - {center: [35.656, 20.346, 43.424], radius: 3.7}
      - {center: [38.413, 21.326, 47.478], radius: 3.7}
      - {center: [31.554, 16.724, 28.589], radius: 3.7}
      - {center: [42.584, 20.645, 44.806], radius: 3.7}
      - {center: [45.341, 21.625, 48.86], radius: 3.7}
      - {center: [35.725, 16.043, 25.917], radius: 3.7}
      - {center: [38.482, 17.023, 29.972], radius: 3.7}
      - {center: [46.755, 19.963, 42.134], radius: 3.7}
      - {center: [49.512, 20.943, 46.188], radius: 3.7}
      - {center: [39.896, 15.361, 23.246], radius: 3.7}
      - {center: [42.653, 16.341, 27.3], radius: 3.7}
      - {center: [45.411, 17.321, 31.354], radius: 3.7}
      - {center: [48.168, 18.301, 35.408], radius: 3.7}
      - {center: [44.067, 14.679, 20.574], radius: 3.7}
      - {center: [46.824, 15.659, 24.628], radius: 3.7}
      - {center: [49.582, 16.639, 28.682], radius: 3.7}
      - {center: [48.237, 13.997, 17.902], radius: 3.7}
    oracle: {waypoints: [[44.114, 38.368, 33.315], [45.75, 31.25, 35.75], [45.75, 28.75, 35.75], [42.25, 19.75, 37.75], [42.25, 17.75, 38.25], [43.93, 7.713, 40.85]], planned_length: 32.6254, driven_length: 31.8093, optimal_time: 10.6031, step_limit: 64, oracle_steps: 35, min_clearance: 2.6872, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.501, average_visibility: 6.3249, dispersion: 3.3131, characteristic_dimension: 7.0848, tortuosity: 1.0335, trap_depth: 0.0, score: 0.3316}
  - name: offset_walls3d-medium-027
    dim: 3
    family: offset_walls3d
    tier: medium
    step_limit: 69
    start: {position: [26.189, 41.709, 8.122], heading: -1.426, pitch: 0.0}
    target: {center: [33.498, 8.719, 10.133], radius: 2.0}
    obstacles:
      - {center: [12.161, 27.957, 1.865], radius: 3.7}
      - {center: [8.075, 27.222, 4.652], radius: 3.7}
      - {center: [23.005, 30.272, 0.434], radius: 3.7}
      - {center: [18.919, 29.537, 3.22], radius: 3.7}
      - {center: [14.833, 28.802, 6.006], radius: 3.7}
      - {center: [10.747, 28.066, 8.793], radius: 3.7}
      - {center: [29.763, 31.852, 1.789], radius: 3.7}
      - {center: [25.677, 31.117, 4.575], radius: 3.7}
      - {center: [21.591, 30.381, 7.361], radius: 3.7}
      - {center: [17.505, 29.646, 10.147], radius: 3.7}
      - {center: [13.419, 28.91, 12.934], radius: 3.7}
      - {center: [40.607, 34.168, 0.357], radius: 3.7}
      - {center: [36.521, 33.432, 3.143], radius: 3.7}
      - {center: [32.435, 32.697, 5.93], radius: 3.7}
      - {center: [16.091, 29.755, 17.075], radius: 3.7}
      - {center: [43.279, 35.012, 4.498], radius: 3.7}
      - {center: [39.193, 34.277, 7.284], radius: 3.7}
      - {center: [35.107, 33.541, 10.071], radius: 3.7}
      - {center: [18.763, 30.599, 21.216], radius: 3.7}
      - {center: [45.951, 35.856, 8.639], radius: 3.7}
      - {center: [41.865, 35.121, 11.426], radius: 3.7}
      - {center: [37.779, 34.385, 14.212], radius: 3.7}
      - {center: [33.692, 33.65, 16.998], radius: 3.7}
      - {center: [29.606, 32.915, 19.784], radius: 3.7}
      - {center: [25.52, 32.179, 22.571], radius: 3.7}
      - {center: [21.434, 31.444, 25.357], radius: 3.7}
      - {center: [48.622, 36.701, 12.78], radius: 3.7}
      - {center: [44.536, 35.965, 15.567], radius: 3.7}
      - {center: [40.45, 35.23, 18.353], radius: 3.7}
      - {center: [36.364, 34.494, 21.139], radius: 3.7}
      - {center: [32.278, 33.759, 23.925], radius: 3.7}
      - {center: [28.192, 33.023, 26.712], radius: 3.7}
      - {center: [24.106, 32.288, 29.498], radius: 3.7}
      - {center: [14.753, 16.262, 2.578], radius: 3.7}
      - {center: [10.666, 15.527, 5.364], radius: 3.7}
      - {center: [25.596, 18.577, 1.147], radius: 3.7}
      - {center: [21.51, 17.842, 3.933], radius: 3.7}
      - {center: [17.424, 17.106, 6.719], radius: 3.7}
      - {center: [13.338, 16.371, 9.505], radius: 3.7}
      - {center: [24.182, 18.686, 8.074], radius: 3.7}
      - {center: [20.096, 17.951, 10.86], radius: 3.7}
      - {center: [16.01, 17.215, 13.647], radius: 3.7}
      - {center: [43.198, 22.472, 1.07], radius: 3.7}
      - {center: [26.854, 19.531, 12.215], radius: 3.7}
      - {center: [22.768, 18.795, 15.001], radius: 3.7}
      - {center: [18.682, 18.06, 17.788], radius: 3.7}
      - {center: [45.87, 23.317, 5.211], radius: 3.7}
      - {center: [41.784, 22.581, 7.997], radius: 3.7}
      - {center: [37.698, 21.846, 10.784], radius: 3.7}
      - {center: [33.612, 21.11, 13.57], radius: 3.7}
      - {center: [29.526, 20.375, 16.356], radius: 3.7}
      - {center: [25.44, 19.64, 19.142], radius: 3.7}
      - {center: [21.354, 18.904, 21.929], radius: 3.7}
      - {center: [48.542, 24.161, 9.352], radius: 3.7}
      - {center: [44.456, 23.426, 12.138], radius: 3.7}
      - {center: [40.37, 22.69, 14.925], radius: 3.7}
      - {center: [36.284, 21.955, 17.711], radius: 3.7}
      - {center: [32.198, 21.219, 20.497], radius: 3.7}
      - {center: [28.112, 20.484, 23.283], radius: 3.7}
      - {center: [24.026, 19.748, 26.07], radius: 3.7}
      - {center: [47.128, 24.27, 16.279], radius: 3.7}
      - {center: [43.042, 23.535, 19.066], radius: 3.7}
      - {center: [38.955, 22.799, 21.852], radius: 3.7}
      - {center: [34.869, 22.064, 24.638], radius: 3.7}
      - {center: [30.783, 21.328, 27.425], radius: 3.7}
      - {center: [26.697, 20.593, 30.211], radius: 3.7}
    oracle: {waypoints: [[26.189, 41.709, 8.122], [28.25, 30.25, 10.75], [31.25, 21.25, 7.75], [31.25, 18.75, 7.75], [33.498, 8.719, 10.133]], planned_length: 34.9381, driven_length: 34.3772, optimal_time: 11.4591, step_limit: 69, oracle_steps: 40, min_clearance: 2.3597, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5094, average_visibility: 6.4859, dispersion: 2.5768, characteristic_dimension: 8.1862, tortuosity: 1.0322, trap_depth: 0.0, score: 0.2953}
  - name: offset_walls3d-medium-028
    dim: 3
    family: offset_walls3d
    tier: medium
    step_limit: 61
    start: {position: [14.788, 25.506, 19.772], heading: -0.252, pitch: 0.0}
    target: {center: [38.425, 7.579, 25.154], radius: 2.0}
    obstacles:
      - {center: [19.868, 26.329, 41.64], radius: 3.7}
      - {center: [22.18, 28.165, 37.605], radius: 3.7}
      - {center: [24.491, 30.001, 33.569], radius: 3.7}
      - {center: [26.802, 31.837, 29.533], radius: 3.7}
      - {center: [29.114, 33.673, 25.498], radius: 3.7}
      - {center: [31.425, 35.509, 21.462], radius: 3.7}
      - {center: [33.737, 37.345, 17.426], radius: 3.7}
      - {center: [17.796, 22.753, 38.827], radius: 3.7}
      - {center: [20.108, 24.589, 34.791], radius: 3.7}
      - {center: [22.419, 26.425, 30.755], radius: 3.7}
      - {center: [24.73, 28.261, 26.72], radius: 3.7}
      - {center: [27.042, 30.097, 22.684], radius: 3.7}
      - {center: [29.353, 31.933, 18.648], radius: 3.7}
      - {center: [31.665, 33.768, 14.613], radius: 3.7}
      - {center: [15.724, 19.176, 36.013], radius: 3.7}
      - {center: [18.036, 21.012, 31.977], radius: 3.7}
      - {center: [20.347, 22.848, 27.942], radius: 3.7}
      - {center: [29.593, 30.192, 11.799], radius: 3.7}
      - {center: [13.653, 15.6, 33.199], radius: 3.7}
      - {center: [15.964, 17.436, 29.164], radius: 3.7}
      - {center: [18.275, 19.272, 25.128], radius: 3.7}
      - {center: [27.521, 26.616, 8.985], radius: 3.7}
      - {center: [11.581, 12.024, 30.386], radius: 3.7}
      - {center: [13.892, 13.859, 26.35], radius: 3.7}
      - {center: [16.204, 15.695, 22.314], radius: 3.7}
      - {center: [18.515, 17.531, 18.279], radius: 3.7}
      - {center: [20.826, 19.367, 14.243], radius: 3.7}
      - {center: [23.138, 21.203, 10.207], radius: 3.7}
      - {center: [25.449, 23.039, 6.172], radius: 3.7}
      - {center: [9.509, 8.447, 27.572], radius: 3.7}
      - {center: [11.82, 10.283, 23.536], radius: 3.7}
      - {center: [14.132, 12.119, 19.501], radius: 3.7}
      - {center: [16.443, 13.955, 15.465], radius: 3.7}
      - {center: [18.754, 15.791, 11.429], radius: 3.7}
      - {center: [21.066, 17.627, 7.394], radius: 3.7}
      - {center: [23.377, 19.463, 3.358], radius: 3.7}
      - {center: [7.437, 4.871, 24.758], radius: 3.7}
      - {center: [9.748, 6.707, 20.723], radius: 3.7}
      - {center: [12.06, 8.543, 16.687], radius: 3.7}
      - {center: [14.371, 10.379, 12.651], radius: 3.7}
      - {center: [16.683, 12.214, 8.616], radius: 3.7}
      - {center: [18.994, 14.05, 4.58], radius: 3.7}
      - {center: [21.305, 15.886, 0.544], radius: 3.7}
      - {center: [29.276, 19.194, 43.783], radius: 3.7}
      - {center: [31.587, 21.03, 39.747], radius: 3.7}
      - {center: [33.898, 22.866, 35.711], radius: 3.7}
      - {center: [36.21, 24.702, 31.675], radius: 3.7}
      - {center: [38.521, 26.538, 27.64], radius: 3.7}
      - {center: [40.833, 28.374, 23.604], radius: 3.7}
      - {center: [43.144, 30.21, 19.568], radius: 3.7}
      - {center: [27.204, 15.618, 40.969], radius: 3.7}
      - {center: [29.515, 17.454, 36.933], radius: 3.7}
      - {center: [31.827, 19.29, 32.898], radius: 3.7}
      - {center: [34.138, 21.125, 28.862], radius: 3.7}
      - {center: [36.449, 22.961, 24.826], radius: 3.7}
      - {center: [38.761, 24.797, 20.79], radius: 3.7}
      - {center: [41.072, 26.633, 16.755], radius: 3.7}
      - {center: [25.132, 12.041, 38.155], radius: 3.7}
      - {center: [27.443, 13.877, 34.12], radius: 3.7}
      - {center: [29.755, 15.713, 30.084], radius: 3.7}
      - {center: [32.066, 17.549, 26.048], radius: 3.7}
      - {center: [34.378, 19.385, 22.012], radius: 3.7}
      - {center: [36.689, 21.221, 17.977], radius: 3.7}
      - {center: [39.0, 23.057, 13.941], radius: 3.7}
      - {center: [23.06, 8.465, 35.342], radius: 3.7}
      - {center: [32.306, 15.809, 19.199], radius: 3.7}
      - {center: [34.617, 17.645, 15.163], radius: 3.7}
      - {center: [36.929, 19.481, 11.127], radius: 3.7}
      - {center: [20.988, 4.888, 32.528], radius: 3.7}
      - {center: [30.234, 12.232, 16.385], radius: 3.7}
      - {center: [32.545, 14.068, 12.35], radius: 3.7}
      - {center: [34.857, 15.904, 8.314], radius: 3.7}
      - {center: [18.916, 1.312, 29.714], radius: 3.7}
      - {center: [21.228, 3.148, 25.679], radius: 3.7}
      - {center: [23.539, 4.984, 21.643], radius: 3.7}
      - {center: [25.851, 6.82, 17.607], radius: 3.7}
      - {center: [28.162, 8.656, 13.572], radius: 3.7}
      - {center: [30.473, 10.492, 9.536], radius: 3.7}
      - {center: [32.785, 12.328, 5.5], radius: 3.7}
      - {center: [21.467, 1.407, 18.829], radius: 3.7}
      - {center: [23.779, 3.243, 14.794], radius: 3.7}
      - {center: [26.09, 5.079, 10.758], radius: 3.7}
      - {center: [28.402, 6.915, 6.722], radius: 3.7}
      - {center: [30.713, 8.751, 2.687], radius: 3.7}
    oracle: {waypoints: [[14.788, 25.506, 19.772], [21.25, 23.25, 21.25], [22.75, 21.75, 21.25], [28.25, 13.25, 23.25], [35.75, 7.75, 25.25], [38.425, 7.579, 25.154]], planned_length: 31.6388, driven_length: 30.3828, optimal_time: 10.1276, step_limit: 61, oracle_steps: 34, min_clearance: 2.6544, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5188, average_visibility: 6.4126, dispersion: 2.625, characteristic_dimension: 7.7287, tortuosity: 1.0494, trap_depth: 0.0, score: 0.3073}
  - name: offset_walls3d-medium-029
    dim: 3
    family: offset_walls3d
    tier: medium
    step_limit: 69
    start: {position: [36.122, 40.838, 24.108], heading: -2.44, pitch: 0.0}
    target: {center: [9.386, 21.889, 16.163], radius: 2.0}
    obstacles:
      - {center: [39.256, 27.017, 5.612], radius: 3.7}
      - {center: [36.27, 30.985, 6.196], radius: 3.7}
      - {center: [33.284, 34.953, 6.781], radius: 3.7}
      - {center: [30.298, 38.921, 7.365], radius: 3.7}
      - {center: [27.312, 42.888, 7.949], radius: 3.7}
      - {center: [24.327, 46.856, 8.533], radius: 3.7}
      - {center: [38.649, 25.85, 10.436], radius: 3.7}
      - {center: [35.663, 29.818, 11.02], radius: 3.7}
      - {center: [32.677, 33.786, 11.605], radius: 3.7}
      - {center: [29.692, 37.754, 12.189], radius: 3.7}
      - {center: [26.706, 41.722, 12.773], radius: 3.7}
      - {center: [23.72, 45.689, 13.357], radius: 3.7}
      - {center: [20.734, 49.657, 13.941], radius: 3.7}
      - {center: [38.043, 24.684, 15.26], radius: 3.7}
      - {center: [35.057, 28.652, 15.844], radius: 3.7}
      - {center: [32.071, 32.619, 16.429], radius: 3.7}
      - {center: [29.085, 36.587, 17.013], radius: 3.7}
      - {center: [26.099, 40.555, 17.597], radius: 3.7}
      - {center: [23.113, 44.523, 18.181], radius: 3.7}
      - {center: [20.128, 48.491, 18.765], radius: 3.7}
      - {center: [37.436, 23.517, 20.084], radius: 3.7}
      - {center: [34.45, 27.485, 20.668], radius: 3.7}
      - {center: [31.464, 31.453, 21.253], radius: 3.7}
      - {center: [22.507, 43.356, 23.005], radius: 3.7}
      - {center: [19.521, 47.324, 23.589], radius: 3.7}
      - {center: [36.829, 22.35, 24.908], radius: 3.7}
      - {center: [33.843, 26.318, 25.492], radius: 3.7}
      - {center: [21.9, 42.19, 27.829], radius: 3.7}
      - {center: [18.914, 46.157, 28.413], radius: 3.7}
      - {center: [36.223, 21.184, 29.732], radius: 3.7}
      - {center: [33.237, 25.152, 30.316], radius: 3.7}
      - {center: [30.251, 29.119, 30.901], radius: 3.7}
      - {center: [21.293, 41.023, 32.653], radius: 3.7}
      - {center: [18.308, 44.991, 33.237], radius: 3.7}
      - {center: [35.616, 20.017, 34.556], radius: 3.7}
      - {center: [32.63, 23.985, 35.14], radius: 3.7}
      - {center: [29.644, 27.953, 35.725], radius: 3.7}
      - {center: [26.659, 31.921, 36.309], radius: 3.7}
      - {center: [23.673, 35.888, 36.893], radius: 3.7}
      - {center: [20.687, 39.856, 37.477], radius: 3.7}
      - {center: [17.701, 43.824, 38.061], radius: 3.7}
      - {center: [29.741, 20.273, 2.785], radius: 3.7}
      - {center: [26.755, 24.241, 3.369], radius: 3.7}
      - {center: [23.769, 28.209, 3.953], radius: 3.7}
      - {center: [20.784, 32.177, 4.537], radius: 3.7}
      - {center: [17.798, 36.145, 5.121], radius: 3.7}
      - {center: [14.812, 40.112, 5.706], radius: 3.7}
      - {center: [11.826, 44.08, 6.29], radius: 3.7}
      - {center: [29.134, 19.107, 7.609], radius: 3.7}
      - {center: [26.149, 23.075, 8.193], radius: 3.7}
      - {center: [17.191, 34.978, 9.945], radius: 3.7}
      - {center: [14.205, 38.946, 10.53], radius: 3.7}
      - {center: [11.219, 42.914, 11.114], radius: 3.7}
      - {center: [28.528, 17.94, 12.433], radius: 3.7}
      - {center: [25.542, 21.908, 13.017], radius: 3.7}
      - {center: [13.599, 37.779, 15.354], radius: 3.7}
      - {center: [10.613, 41.747, 15.938], radius: 3.7}
      - {center: [27.921, 16.773, 17.257], radius: 3.7}
      - {center: [24.935, 20.741, 17.841], radius: 3.7}
      - {center: [15.978, 32.645, 19.593], radius: 3.7}
      - {center: [12.992, 36.612, 20.178], radius: 3.7}
      - {center: [10.006, 40.58, 20.762], radius: 3.7}
      - {center: [27.315, 15.607, 22.081], radius: 3.7}
      - {center: [24.329, 19.575, 22.665], radius: 3.7}
      - {center: [21.343, 23.542, 23.249], radius: 3.7}
      - {center: [18.357, 27.51, 23.833], radius: 3.7}
      - {center: [15.371, 31.478, 24.417], radius: 3.7}
      - {center: [12.385, 35.446, 25.001], radius: 3.7}
      - {center: [9.4, 39.414, 25.586], radius: 3.7}
      - {center: [26.708, 14.44, 26.905], radius: 3.7}
      - {center: [23.722, 18.408, 27.489], radius: 3.7}
      - {center: [20.736, 22.376, 28.073], radius: 3.7}
      - {center: [17.75, 26.344, 28.657], radius: 3.7}
      - {center: [14.765, 30.311, 29.241], radius: 3.7}
      - {center: [11.779, 34.279, 29.825], radius: 3.7}
      - {center: [8.793, 38.247, 30.41], radius: 3.7}
      - {center: [26.101, 13.273, 31.729], radius: 3.7}
      - {center: [23.116, 17.241, 32.313], radius: 3.7}
      - {center: [20.13, 21.209, 32.897], radius: 3.7}
      - {center: [17.144, 25.177, 33.481], radius: 3.7}
      - {center: [14.158, 29.145, 34.065], radius: 3.7}
      - {center: [11.172, 33.113, 34.649], radius: 3.7}
      - {center: [8.186, 37.08, 35.234], radius: 3.7}
    oracle: {waypoints: [[36.122, 40.838, 24.108], [27.75, 36.25, 23.25], [26.75, 35.25, 22.75], [19.75, 28.25, 16.25], [9.386, 21.889, 16.163]], planned_length: 35.0886, driven_length: 34.0015, optimal_time: 11.3338, step_limit: 69, oracle_steps: 39, min_clearance: 2.6004, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5297, average_visibility: 6.5418, dispersion: 2.3521, characteristic_dimension: 8.2726, tortuosity: 1.0406, trap_depth: 0.0, score: 0.2887}
  - name: offset_walls3d-medium-030
    dim: 3
    family: offset_walls3d
    tier: medium
    step_limit: 67
    start: {position: [43.134, 34.897, 31.297], heading: -2.463, pitch: 0.0}
    target: {center: [26.056, 7.506, 38.033], radius: 2.0}
    obstacles:
      - {center: [28.826, 26.738, 14.179], radius: 3.7}
      - {center: [27.64, 28.583, 18.673], radius: 3.7}
      - {center: [26.455, 30.427, 23.166], radius: 3.7}
      - {center: [25.269, 32.271, 27.66], radius: 3.7}
      - {center: [24.083, 34.116, 32.153], radius: 3.7}
      - {center: [22.897, 35.96, 36.647], radius: 3.7}
      - {center: [21.711, 37.805, 41.14], radius: 3.7}
      - {center: [32.936, 24.653, 16.12], radius: 3.7}
      - {center: [31.75, 26.498, 20.613], radius: 3.7}
      - {center: [28.192, 32.031, 34.094], radius: 3.7}
      - {center: [27.006, 33.875, 38.587], radius: 3.7}
      - {center: [25.82, 35.72, 43.081], radius: 3.7}
      - {center: [37.045, 22.568, 18.06], radius: 3.7}
      - {center: [32.302, 29.946, 36.034], radius: 3.7}
      - {center: [31.116, 31.79, 40.528], radius: 3.7}
      - {center: [29.93, 33.635, 45.021], radius: 3.7}
      - {center: [41.155, 20.483, 20.0], radius: 3.7}
      - {center: [39.969, 22.328, 24.494], radius: 3.7}
      - {center: [36.411, 27.861, 37.974], radius: 3.7}
      - {center: [35.225, 29.705, 42.468], radius: 3.7}
      - {center: [34.039, 31.55, 46.961], radius: 3.7}
      - {center: [45.264, 18.398, 21.941], radius: 3.7}
      - {center: [44.078, 20.243, 26.434], radius: 3.7}
      - {center: [42.893, 22.087, 30.928], radius: 3.7}
      - {center: [41.707, 23.931, 35.421], radius: 3.7}
      - {center: [40.521, 25.776, 39.915], radius: 3.7}
      - {center: [39.335, 27.62, 44.408], radius: 3.7}
      - {center: [38.149, 29.465, 48.902], radius: 3.7}
      - {center: [49.374, 16.313, 23.881], radius: 3.7}
      - {center: [48.188, 18.158, 28.375], radius: 3.7}
      - {center: [47.002, 20.002, 32.868], radius: 3.7}
      - {center: [45.816, 21.846, 37.362], radius: 3.7}
      - {center: [44.63, 23.691, 41.855], radius: 3.7}
      - {center: [43.444, 25.535, 46.349], radius: 3.7}
      - {center: [49.926, 19.761, 39.302], radius: 3.7}
      - {center: [48.74, 21.606, 43.795], radius: 3.7}
      - {center: [47.554, 23.45, 48.289], radius: 3.7}
      - {center: [22.612, 16.77, 16.631], radius: 3.7}
      - {center: [21.426, 18.614, 21.124], radius: 3.7}
      - {center: [20.24, 20.459, 25.618], radius: 3.7}
      - {center: [19.054, 22.303, 30.111], radius: 3.7}
      - {center: [17.868, 24.147, 34.605], radius: 3.7}
      - {center: [16.682, 25.992, 39.098], radius: 3.7}
      - {center: [15.496, 27.836, 43.592], radius: 3.7}
      - {center: [26.721, 14.685, 18.571], radius: 3.7}
      - {center: [25.535, 16.529, 23.064], radius: 3.7}
      - {center: [24.349, 18.374, 27.558], radius: 3.7}
      - {center: [23.163, 20.218, 32.051], radius: 3.7}
      - {center: [21.977, 22.063, 36.545], radius: 3.7}
      - {center: [20.791, 23.907, 41.039], radius: 3.7}
      - {center: [19.606, 25.751, 45.532], radius: 3.7}
      - {center: [30.831, 12.6, 20.511], radius: 3.7}
      - {center: [29.645, 14.444, 25.005], radius: 3.7}
      - {center: [28.459, 16.289, 29.498], radius: 3.7}
      - {center: [27.273, 18.133, 33.992], radius: 3.7}
      - {center: [26.087, 19.978, 38.485], radius: 3.7}
      - {center: [24.901, 21.822, 42.979], radius: 3.7}
      - {center: [23.715, 23.666, 47.472], radius: 3.7}
      - {center: [34.94, 10.515, 22.452], radius: 3.7}
      - {center: [33.754, 12.359, 26.945], radius: 3.7}
      - {center: [32.568, 14.204, 31.439], radius: 3.7}
      - {center: [29.01, 19.737, 44.919], radius: 3.7}
      - {center: [27.825, 21.581, 49.413], radius: 3.7}
      - {center: [39.049, 8.43, 24.392], radius: 3.7}
      - {center: [37.864, 10.274, 28.885], radius: 3.7}
      - {center: [36.678, 12.119, 33.379], radius: 3.7}
      - {center: [43.159, 6.345, 26.332], radius: 3.7}
      - {center: [41.973, 8.189, 30.826], radius: 3.7}
      - {center: [40.787, 10.034, 35.319], radius: 3.7}
      - {center: [37.229, 15.567, 48.8], radius: 3.7}
      - {center: [47.268, 4.26, 28.273], radius: 3.7}
      - {center: [46.083, 6.104, 32.766], radius: 3.7}
      - {center: [44.897, 7.949, 37.26], radius: 3.7}
      - {center: [43.711, 9.793, 41.753], radius: 3.7}
      - {center: [42.525, 11.638, 46.247], radius: 3.7}
    oracle: {waypoints: [[43.134, 34.897, 31.297], [36.75, 25.75, 31.75], [32.25, 16.75, 37.75], [26.056, 7.506, 38.033]], planned_length: 34.01, driven_length: 33.1232, optimal_time: 11.0411, step_limit: 67, oracle_steps: 38, min_clearance: 2.455, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5036, average_visibility: 6.4604, dispersion: 2.5266, characteristic_dimension: 8.3032, tortuosity: 1.0314, trap_depth: 0.0, score: 0.2931}
  - name: offset_walls3d-medium-031
    dim: 3
    family: offset_walls3d
    tier: medium
    step_limit: 69
    start: {position: [23.303, 41.432, 39.777], heading: -1.95, pitch: 0.0}
    target: {center: [15.999, 7.624, 43.82], radius: 2.0}
    obstacles:
      - {center: [9.089, 29.299, 23.458], radius: 3.7}
      - {center: [8.133, 30.084, 28.303], radius: 3.7}
      - {center: [7.177, 30.87, 33.147], radius: 3.7}
      - {center: [6.221, 31.656, 37.992], radius: 3.7}
      - {center: [5.265, 32.442, 42.836], radius: 3.7}
      - {center: [4.309, 33.228, 47.681], radius: 3.7}
      - {center: [13.883, 28.393, 24.551], radius: 3.7}
      - {center: [12.927, 29.179, 29.396], radius: 3.7}
      - {center: [11.971, 29.965, 34.24], radius: 3.7}
      - {center: [11.015, 30.751, 39.085], radius: 3.7}
      - {center: [10.059, 31.537, 43.929], radius: 3.7}
      - {center: [9.103, 32.323, 48.773], radius: 3.7}
      - {center: [18.678, 27.488, 25.644], radius: 3.7}
      - {center: [17.722, 28.274, 30.489], radius: 3.7}
      - {center: [16.766, 29.06, 35.333], radius: 3.7}
      - {center: [15.81, 29.846, 40.178], radius: 3.7}
      - {center: [14.854, 30.632, 45.022], radius: 3.7}
      - {center: [13.898, 31.418, 49.866], radius: 3.7}
      - {center: [23.472, 26.583, 26.737], radius: 3.7}
      - {center: [22.516, 27.369, 31.582], radius: 3.7}
      - {center: [21.56, 28.155, 36.426], radius: 3.7}
      - {center: [28.267, 25.678, 27.83], radius: 3.7}
      - {center: [27.311, 26.464, 32.675], radius: 3.7}
      - {center: [26.355, 27.25, 37.519], radius: 3.7}
      - {center: [33.061, 24.773, 28.923], radius: 3.7}
      - {center: [32.105, 25.559, 33.767], radius: 3.7}
      - {center: [31.149, 26.345, 38.612], radius: 3.7}
      - {center: [37.855, 23.868, 30.016], radius: 3.7}
      - {center: [36.899, 24.654, 34.86], radius: 3.7}
      - {center: [35.943, 25.44, 39.705], radius: 3.7}
      - {center: [34.987, 26.226, 44.549], radius: 3.7}
      - {center: [34.031, 27.012, 49.394], radius: 3.7}
      - {center: [6.572, 17.648, 24.852], radius: 3.7}
      - {center: [5.616, 18.434, 29.696], radius: 3.7}
      - {center: [4.66, 19.22, 34.541], radius: 3.7}
      - {center: [3.704, 20.006, 39.385], radius: 3.7}
      - {center: [2.748, 20.792, 44.229], radius: 3.7}
      - {center: [1.792, 21.578, 49.074], radius: 3.7}
      - {center: [11.366, 16.743, 25.945], radius: 3.7}
      - {center: [10.41, 17.529, 30.789], radius: 3.7}
      - {center: [7.543, 19.887, 45.322], radius: 3.7}
      - {center: [16.161, 15.838, 27.038], radius: 3.7}
      - {center: [15.205, 16.624, 31.882], radius: 3.7}
      - {center: [12.337, 18.982, 46.415], radius: 3.7}
      - {center: [20.955, 14.933, 28.131], radius: 3.7}
      - {center: [19.999, 15.719, 32.975], radius: 3.7}
      - {center: [17.131, 18.077, 47.508], radius: 3.7}
      - {center: [25.75, 14.028, 29.223], radius: 3.7}
      - {center: [24.794, 14.814, 34.068], radius: 3.7}
      - {center: [23.838, 15.6, 38.912], radius: 3.7}
      - {center: [22.882, 16.386, 43.757], radius: 3.7}
      - {center: [21.926, 17.172, 48.601], radius: 3.7}
      - {center: [30.544, 13.123, 30.316], radius: 3.7}
      - {center: [29.588, 13.909, 35.161], radius: 3.7}
      - {center: [28.632, 14.695, 40.005], radius: 3.7}
      - {center: [27.676, 15.481, 44.85], radius: 3.7}
      - {center: [26.72, 16.267, 49.694], radius: 3.7}
      - {center: [35.338, 12.218, 31.409], radius: 3.7}
      - {center: [34.382, 13.004, 36.254], radius: 3.7}
      - {center: [33.427, 13.79, 41.098], radius: 3.7}
      - {center: [32.471, 14.576, 45.943], radius: 3.7}
    oracle: {waypoints: [[23.303, 41.432, 39.777], [21.75, 28.75, 42.75], [18.75, 20.75, 41.75], [17.25, 18.25, 41.25], [16.75, 16.25, 41.25], [15.999, 7.624, 43.82]], planned_length: 35.772, driven_length: 34.4257, optimal_time: 11.4752, step_limit: 69, oracle_steps: 38, min_clearance: 2.4108, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5034, average_visibility: 6.4765, dispersion: 2.0966, characteristic_dimension: 8.5946, tortuosity: 1.0272, trap_depth: 0.0438, score: 0.2798}
  - name: offset_walls3d-medium-032
    dim: 3
    family: offset_walls3d
    tier: medium
    step_limit: 64
    start: {position: [9.816, 28.79, 17.275], heading: -0.952, pitch: 0.0}
    target: {center: [30.81, 8.166, 9.278], radius: 2.0}
    obstacles:
      - {center: [27.209, 26.328, 32.575], radius: 3.7}
      - {center: [27.246, 28.169, 27.926], radius: 3.7}
      - {center: [27.284, 30.01, 23.278], radius: 3.7}
      - {center: [27.322, 31.851, 18.629], radius: 3.7}
      - {center: [27.359, 33.692, 13.98], radius: 3.7}
      - {center: [27.397, 35.533, 9.332], radius: 3.7}
      - {center: [27.435, 37.374, 4.683], radius: 3.7}
      - {center: [23.582, 23.138, 31.282], radius: 3.7}
      - {center: [23.62, 24.979, 26.633], radius: 3.7}
      - {center: [23.733, 30.502, 12.688], radius: 3.7}
      - {center: [23.771, 32.343, 8.039], radius: 3.7}
      - {center: [23.808, 34.183, 3.39], radius: 3.7}
      - {center: [19.956, 19.948, 29.989], radius: 3.7}
      - {center: [19.993, 21.788, 25.341], radius: 3.7}
      - {center: [20.106, 27.311, 11.395], radius: 3.7}
      - {center: [20.144, 29.152, 6.746], radius: 3.7}
      - {center: [20.182, 30.993, 2.098], radius: 3.7}
      - {center: [16.329, 16.757, 28.696], radius: 3.7}
      - {center: [16.367, 18.598, 24.048], radius: 3.7}
      - {center: [16.48, 24.121, 10.102], radius: 3.7}
      - {center: [16.518, 25.962, 5.453], radius: 3.7}
      - {center: [16.555, 27.803, 0.805], radius: 3.7}
      - {center: [12.703, 13.567, 27.404], radius: 3.7}
      - {center: [12.741, 15.408, 22.755], radius: 3.7}
      - {center: [12.778, 17.249, 18.106], radius: 3.7}
      - {center: [12.816, 19.09, 13.458], radius: 3.7}
      - {center: [12.854, 20.931, 8.809], radius: 3.7}
      - {center: [12.891, 22.772, 4.161], radius: 3.7}
      - {center: [9.077, 10.377, 26.111], radius: 3.7}
      - {center: [9.114, 12.218, 21.462], radius: 3.7}
      - {center: [9.152, 14.059, 16.814], radius: 3.7}
      - {center: [9.19, 15.9, 12.165], radius: 3.7}
      - {center: [9.227, 17.741, 7.516], radius: 3.7}
      - {center: [9.265, 19.581, 2.868], radius: 3.7}
      - {center: [5.45, 7.186, 24.818], radius: 3.7}
      - {center: [5.488, 9.027, 20.169], radius: 3.7}
      - {center: [5.525, 10.868, 15.521], radius: 3.7}
      - {center: [5.563, 12.709, 10.872], radius: 3.7}
      - {center: [5.601, 14.55, 6.224], radius: 3.7}
      - {center: [5.638, 16.391, 1.575], radius: 3.7}
      - {center: [35.47, 18.213, 29.428], radius: 3.7}
      - {center: [35.507, 20.054, 24.779], radius: 3.7}
      - {center: [35.545, 21.895, 20.131], radius: 3.7}
      - {center: [35.583, 23.736, 15.482], radius: 3.7}
      - {center: [35.62, 25.577, 10.834], radius: 3.7}
      - {center: [35.658, 27.418, 6.185], radius: 3.7}
      - {center: [35.696, 29.259, 1.536], radius: 3.7}
      - {center: [31.843, 15.023, 28.135], radius: 3.7}
      - {center: [31.881, 16.864, 23.487], radius: 3.7}
      - {center: [31.918, 18.705, 18.838], radius: 3.7}
      - {center: [31.956, 20.546, 14.189], radius: 3.7}
      - {center: [31.994, 22.386, 9.541], radius: 3.7}
      - {center: [32.031, 24.227, 4.892], radius: 3.7}
      - {center: [32.069, 26.068, 0.244], radius: 3.7}
      - {center: [28.217, 11.832, 26.842], radius: 3.7}
      - {center: [28.254, 13.673, 22.194], radius: 3.7}
      - {center: [28.292, 15.514, 17.545], radius: 3.7}
      - {center: [28.33, 17.355, 12.897], radius: 3.7}
      - {center: [28.367, 19.196, 8.248], radius: 3.7}
      - {center: [28.405, 21.037, 3.599], radius: 3.7}
      - {center: [24.59, 8.642, 25.55], radius: 3.7}
      - {center: [24.628, 10.483, 20.901], radius: 3.7}
      - {center: [24.666, 12.324, 16.252], radius: 3.7}
      - {center: [24.779, 17.847, 2.307], radius: 3.7}
      - {center: [20.964, 5.452, 24.257], radius: 3.7}
      - {center: [21.002, 7.293, 19.608], radius: 3.7}
      - {center: [21.039, 9.134, 14.96], radius: 3.7}
      - {center: [21.152, 14.657, 1.014], radius: 3.7}
      - {center: [17.337, 2.262, 22.964], radius: 3.7}
      - {center: [17.375, 4.103, 18.315], radius: 3.7}
      - {center: [17.413, 5.944, 13.667], radius: 3.7}
      - {center: [13.749, 0.912, 17.023], radius: 3.7}
      - {center: [13.786, 2.753, 12.374], radius: 3.7}
      - {center: [13.824, 4.594, 7.725], radius: 3.7}
      - {center: [13.862, 6.435, 3.077], radius: 3.7}
    oracle: {waypoints: [[9.816, 28.79, 17.275], [17.25, 21.75, 17.25], [23.75, 14.25, 9.75], [30.81, 8.166, 9.278]], planned_length: 32.0101, driven_length: 31.5654, optimal_time: 10.5218, step_limit: 64, oracle_steps: 38, min_clearance: 2.6025, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5152, average_visibility: 6.3822, dispersion: 2.7436, characteristic_dimension: 7.8089, tortuosity: 1.0496, trap_depth: 0.0, score: 0.3095}
  - name: offset_walls3d-medium-033
    dim: 3
    family: offset_walls3d
    tier: medium
    step_limit: 65
    start: {position: [9.207, 11.712, 30.249], heading: -0.018, pitch: 0.0}
    target: {center: [38.215, 22.75, 23.767], radius: 2.0}
    obstacles:
      - {center: [9.232, 33.636, 22.976], radius: 3.7}
      - {center: [10.296, 29.404, 20.535], radius: 3.7}
      - {center: [11.361, 25.173, 18.094], radius: 3.7}
      - {center: [12.426, 20.941, 15.653], radius: 3.7}
      - {center: [13.491, 16.709, 13.212], radius: 3.7}
      - {center: [14.556, 12.477, 10.771], radius: 3.7}
      - {center: [15.621, 8.246, 8.33], radius: 3.7}
      - {center: [10.946, 31.621, 27.218], radius: 3.7}
      - {center: [12.011, 27.389, 24.777], radius: 3.7}
      - {center: [13.076, 23.157, 22.336], radius: 3.7}
      - {center: [14.141, 18.925, 19.895], radius: 3.7}
      - {center: [15.206, 14.694, 17.454], radius: 3.7}
      - {center: [16.271, 10.462, 15.013], radius: 3.7}
      - {center: [17.336, 6.23, 12.572], radius: 3.7}
      - {center: [12.661, 29.605, 31.461], radius: 3.7}
      - {center: [13.726, 25.373, 29.02], radius: 3.7}
      - {center: [14.791, 21.142, 26.579], radius: 3.7}
      - {center: [15.856, 16.91, 24.138], radius: 3.7}
      - {center: [16.921, 12.678, 21.697], radius: 3.7}
      - {center: [17.986, 8.446, 19.256], radius: 3.7}
      - {center: [19.051, 4.215, 16.815], radius: 3.7}
      - {center: [14.376, 27.59, 35.703], radius: 3.7}
      - {center: [15.441, 23.358, 33.262], radius: 3.7}
      - {center: [16.506, 19.126, 30.821], radius: 3.7}
      - {center: [19.701, 6.431, 23.498], radius: 3.7}
      - {center: [20.766, 2.199, 21.057], radius: 3.7}
      - {center: [16.091, 25.574, 39.945], radius: 3.7}
      - {center: [17.156, 21.342, 37.504], radius: 3.7}
      - {center: [18.221, 17.111, 35.063], radius: 3.7}
      - {center: [22.481, 0.184, 25.299], radius: 3.7}
      - {center: [17.806, 23.559, 44.187], radius: 3.7}
      - {center: [18.871, 19.327, 41.746], radius: 3.7}
      - {center: [19.936, 15.095, 39.305], radius: 3.7}
      - {center: [23.131, 2.4, 31.983], radius: 3.7}
      - {center: [19.521, 21.543, 48.43], radius: 3.7}
      - {center: [20.586, 17.311, 45.989], radius: 3.7}
      - {center: [21.651, 13.08, 43.548], radius: 3.7}
      - {center: [22.716, 8.848, 41.107], radius: 3.7}
      - {center: [23.781, 4.616, 38.666], radius: 3.7}
      - {center: [24.846, 0.384, 36.225], radius: 3.7}
      - {center: [20.21, 37.814, 20.523], radius: 3.7}
      - {center: [21.275, 33.582, 18.082], radius: 3.7}
      - {center: [22.34, 29.35, 15.641], radius: 3.7}
      - {center: [23.405, 25.119, 13.2], radius: 3.7}
      - {center: [24.47, 20.887, 10.759], radius: 3.7}
      - {center: [25.535, 16.655, 8.318], radius: 3.7}
      - {center: [26.6, 12.423, 5.877], radius: 3.7}
      - {center: [21.925, 35.798, 24.765], radius: 3.7}
      - {center: [22.99, 31.567, 22.324], radius: 3.7}
      - {center: [26.185, 18.871, 15.001], radius: 3.7}
      - {center: [27.25, 14.64, 12.56], radius: 3.7}
      - {center: [28.315, 10.408, 10.119], radius: 3.7}
      - {center: [23.64, 33.783, 29.007], radius: 3.7}
      - {center: [27.9, 16.856, 19.244], radius: 3.7}
      - {center: [28.964, 12.624, 16.803], radius: 3.7}
      - {center: [30.029, 8.392, 14.362], radius: 3.7}
      - {center: [25.355, 31.767, 33.25], radius: 3.7}
      - {center: [26.42, 27.536, 30.809], radius: 3.7}
      - {center: [29.614, 14.84, 23.486], radius: 3.7}
      - {center: [30.679, 10.609, 21.045], radius: 3.7}
      - {center: [31.744, 6.377, 18.604], radius: 3.7}
      - {center: [27.07, 29.752, 37.492], radius: 3.7}
      - {center: [28.135, 25.52, 35.051], radius: 3.7}
      - {center: [29.2, 21.288, 32.61], radius: 3.7}
      - {center: [30.264, 17.057, 30.169], radius: 3.7}
      - {center: [31.329, 12.825, 27.728], radius: 3.7}
      - {center: [32.394, 8.593, 25.287], radius: 3.7}
      - {center: [33.459, 4.361, 22.846], radius: 3.7}
      - {center: [28.785, 27.736, 41.734], radius: 3.7}
      - {center: [29.849, 23.505, 39.293], radius: 3.7}
      - {center: [30.914, 19.273, 36.852], radius: 3.7}
      - {center: [31.979, 15.041, 34.411], radius: 3.7}
      - {center: [33.044, 10.809, 31.97], radius: 3.7}
      - {center: [34.109, 6.578, 29.529], radius: 3.7}
      - {center: [35.174, 2.346, 27.088], radius: 3.7}
      - {center: [30.499, 25.721, 45.977], radius: 3.7}
      - {center: [31.564, 21.489, 43.536], radius: 3.7}
      - {center: [32.629, 17.257, 41.095], radius: 3.7}
      - {center: [33.694, 13.026, 38.654], radius: 3.7}
      - {center: [34.759, 8.794, 36.213], radius: 3.7}
      - {center: [35.824, 4.562, 33.772], radius: 3.7}
      - {center: [36.889, 0.33, 31.331], radius: 3.7}
    oracle: {waypoints: [[9.207, 11.712, 30.249], [18.75, 13.25, 29.25], [29.75, 22.75, 23.75], [38.215, 22.75, 23.767]], planned_length: 33.7229, driven_length: 32.279, optimal_time: 10.7597, step_limit: 65, oracle_steps: 36, min_clearance: 2.416, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5651, average_visibility: 6.4909, dispersion: 2.3284, characteristic_dimension: 8.158, tortuosity: 1.0636, trap_depth: 0.0, score: 0.2935}
  - name: offset_walls3d-medium-034
    dim: 3
    family: offset_walls3d
    tier: medium
    step_limit: 67
    start: {position: [40.733, 7.141, 18.781], heading: 2.264, pitch: 0.0}
    target: {center: [35.291, 36.523, 8.052], radius: 2.0}
    obstacles:
      - {center: [46.974, 14.678, 1.744], radius: 3.7}
      - {center: [40.038, 13.317, 1.536], radius: 3.7}
      - {center: [49.464, 18.82, 11.826], radius: 3.7}
      - {center: [33.102, 11.956, 1.328], radius: 3.7}
      - {center: [45.67, 19.294, 15.048], radius: 3.7}
      - {center: [48.812, 21.129, 18.477], radius: 3.7}
      - {center: [29.308, 12.43, 4.55], radius: 3.7}
      - {center: [32.45, 14.265, 7.98], radius: 3.7}
      - {center: [41.876, 19.768, 18.27], radius: 3.7}
      - {center: [45.018, 21.602, 21.699], radius: 3.7}
      - {center: [48.159, 23.437, 25.129], radius: 3.7}
      - {center: [25.514, 12.904, 7.772], radius: 3.7}
      - {center: [28.656, 14.738, 11.202], radius: 3.7}
      - {center: [31.798, 16.573, 14.632], radius: 3.7}
      - {center: [34.94, 18.407, 18.062], radius: 3.7}
      - {center: [38.082, 20.242, 21.492], radius: 3.7}
      - {center: [41.224, 22.076, 24.921], radius: 3.7}
      - {center: [44.365, 23.911, 28.351], radius: 3.7}
      - {center: [21.72, 13.378, 10.994], radius: 3.7}
      - {center: [24.862, 15.212, 14.424], radius: 3.7}
      - {center: [28.004, 17.047, 17.854], radius: 3.7}
      - {center: [31.146, 18.881, 21.284], radius: 3.7}
      - {center: [34.288, 20.715, 24.714], radius: 3.7}
      - {center: [37.43, 22.55, 28.143], radius: 3.7}
      - {center: [40.572, 24.384, 31.573], radius: 3.7}
      - {center: [17.926, 13.852, 14.216], radius: 3.7}
      - {center: [21.068, 15.686, 17.646], radius: 3.7}
      - {center: [24.21, 17.52, 21.076], radius: 3.7}
      - {center: [27.352, 19.355, 24.506], radius: 3.7}
      - {center: [30.494, 21.189, 27.936], radius: 3.7}
      - {center: [33.636, 23.024, 31.365], radius: 3.7}
      - {center: [36.778, 24.858, 34.795], radius: 3.7}
      - {center: [48.059, 27.617, 1.119], radius: 3.7}
      - {center: [41.123, 26.257, 0.911], radius: 3.7}
      - {center: [44.265, 28.091, 4.341], radius: 3.7}
      - {center: [47.407, 29.926, 7.77], radius: 3.7}
      - {center: [34.187, 24.896, 0.703], radius: 3.7}
      - {center: [37.329, 26.73, 4.133], radius: 3.7}
      - {center: [40.471, 28.565, 7.563], radius: 3.7}
      - {center: [43.613, 30.399, 10.992], radius: 3.7}
      - {center: [46.754, 32.234, 14.422], radius: 3.7}
      - {center: [49.896, 34.068, 17.852], radius: 3.7}
      - {center: [27.251, 23.535, 0.495], radius: 3.7}
      - {center: [30.393, 25.37, 3.925], radius: 3.7}
      - {center: [33.535, 27.204, 7.355], radius: 3.7}
      - {center: [42.961, 32.707, 17.644], radius: 3.7}
      - {center: [46.102, 34.542, 21.074], radius: 3.7}
      - {center: [23.457, 24.009, 3.717], radius: 3.7}
      - {center: [26.599, 25.844, 7.147], radius: 3.7}
      - {center: [29.741, 27.678, 10.577], radius: 3.7}
      - {center: [42.308, 35.016, 24.296], radius: 3.7}
      - {center: [19.663, 24.483, 6.939], radius: 3.7}
      - {center: [22.805, 26.317, 10.369], radius: 3.7}
      - {center: [25.947, 28.152, 13.799], radius: 3.7}
      - {center: [35.373, 33.655, 24.088], radius: 3.7}
      - {center: [38.514, 35.489, 27.518], radius: 3.7}
      - {center: [15.869, 24.957, 10.161], radius: 3.7}
      - {center: [19.011, 26.791, 13.591], radius: 3.7}
      - {center: [22.153, 28.626, 17.021], radius: 3.7}
      - {center: [25.295, 30.46, 20.451], radius: 3.7}
      - {center: [28.437, 32.294, 23.88], radius: 3.7}
      - {center: [31.579, 34.129, 27.31], radius: 3.7}
      - {center: [34.72, 35.963, 30.74], radius: 3.7}
    oracle: {waypoints: [[40.733, 7.141, 18.781], [38.25, 17.25, 12.75], [37.75, 26.25, 12.75], [36.75, 28.25, 12.75], [36.25, 30.25, 12.25], [35.291, 36.523, 8.052]], planned_length: 33.0104, driven_length: 33.0993, optimal_time: 11.0331, step_limit: 67, oracle_steps: 41, min_clearance: 2.6586, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5226, average_visibility: 6.4536, dispersion: 2.4527, characteristic_dimension: 7.9537, tortuosity: 1.0397, trap_depth: 0.1572, score: 0.3015}
  - name: offset_walls3d-medium-035
    dim: 3
    family: offset_walls3d
    tier: medium
    step_limit: 70
    start: {position: [12.555, 21.92, 37.379], heading: 0.268, pitch: 0.0}
    target: {center: [43.181, 35.393, 29.981], radius: 2.0}
    obstacles:
      - {center: [23.375, 31.976, 49.707], radius: 3.7}
      - {center: [21.167, 35.407, 46.818], radius: 3.7}
      - {center: [18.96, 38.839, 43.928], radius: 3.7}
      - {center: [16.752, 42.271, 41.039], radius: 3.7}
      - {center: [14.544, 45.703, 38.15], radius: 3.7}
      - {center: [25.978, 25.485, 48.661], radius: 3.7}
      - {center: [23.77, 28.916, 45.772], radius: 3.7}
      - {center: [21.563, 32.348, 42.883], radius: 3.7}
      - {center: [19.355, 35.78, 39.993], radius: 3.7}
      - {center: [17.147, 39.212, 37.104], radius: 3.7}
      - {center: [14.939, 42.644, 34.214], radius: 3.7}
      - {center: [28.581, 18.994, 47.616], radius: 3.7}
      - {center: [26.373, 22.426, 44.726], radius: 3.7}
      - {center: [24.166, 25.857, 41.837], radius: 3.7}
      - {center: [21.958, 29.289, 38.947], radius: 3.7}
      - {center: [19.75, 32.721, 36.058], radius: 3.7}
      - {center: [17.542, 36.153, 33.168], radius: 3.7}
      - {center: [15.335, 39.585, 30.279], radius: 3.7}
      - {center: [28.976, 15.935, 43.68], radius: 3.7}
      - {center: [26.769, 19.367, 40.791], radius: 3.7}
      - {center: [24.561, 22.798, 37.901], radius: 3.7}
      - {center: [17.938, 33.094, 29.233], radius: 3.7}
      - {center: [15.73, 36.526, 26.344], radius: 3.7}
      - {center: [29.372, 12.876, 39.745], radius: 3.7}
      - {center: [27.164, 16.308, 36.856], radius: 3.7}
      - {center: [18.333, 30.035, 25.298], radius: 3.7}
      - {center: [16.125, 33.467, 22.409], radius: 3.7}
      - {center: [29.767, 9.817, 35.81], radius: 3.7}
      - {center: [27.559, 13.249, 32.92], radius: 3.7}
      - {center: [25.351, 16.68, 30.031], radius: 3.7}
      - {center: [18.728, 26.976, 21.363], radius: 3.7}
      - {center: [16.521, 30.408, 18.473], radius: 3.7}
      - {center: [30.162, 6.758, 31.875], radius: 3.7}
      - {center: [27.954, 10.19, 28.985], radius: 3.7}
      - {center: [25.747, 13.621, 26.096], radius: 3.7}
      - {center: [23.539, 17.053, 23.206], radius: 3.7}
      - {center: [21.331, 20.485, 20.317], radius: 3.7}
      - {center: [19.124, 23.917, 17.427], radius: 3.7}
      - {center: [16.916, 27.349, 14.538], radius: 3.7}
      - {center: [34.1, 36.694, 47.117], radius: 3.7}
      - {center: [31.892, 40.126, 44.227], radius: 3.7}
      - {center: [29.685, 43.558, 41.338], radius: 3.7}
      - {center: [27.477, 46.989, 38.448], radius: 3.7}
      - {center: [38.911, 26.771, 48.96], radius: 3.7}
      - {center: [36.703, 30.203, 46.071], radius: 3.7}
      - {center: [30.08, 40.498, 37.403], radius: 3.7}
      - {center: [27.872, 43.93, 34.513], radius: 3.7}
      - {center: [25.665, 47.362, 31.624], radius: 3.7}
      - {center: [39.306, 23.712, 45.025], radius: 3.7}
      - {center: [37.098, 27.144, 42.136], radius: 3.7}
      - {center: [28.267, 40.871, 30.578], radius: 3.7}
      - {center: [26.06, 44.303, 27.689], radius: 3.7}
      - {center: [39.701, 20.653, 41.09], radius: 3.7}
      - {center: [37.494, 24.085, 38.2], radius: 3.7}
      - {center: [30.87, 34.38, 29.532], radius: 3.7}
      - {center: [28.663, 37.812, 26.643], radius: 3.7}
      - {center: [26.455, 41.244, 23.753], radius: 3.7}
      - {center: [40.097, 17.594, 37.155], radius: 3.7}
      - {center: [37.889, 21.026, 34.265], radius: 3.7}
      - {center: [35.681, 24.458, 31.376], radius: 3.7}
      - {center: [33.473, 27.89, 28.486], radius: 3.7}
      - {center: [31.266, 31.321, 25.597], radius: 3.7}
      - {center: [29.058, 34.753, 22.707], radius: 3.7}
      - {center: [26.85, 38.185, 19.818], radius: 3.7}
      - {center: [40.492, 14.535, 33.219], radius: 3.7}
      - {center: [38.284, 17.967, 30.33], radius: 3.7}
      - {center: [36.076, 21.399, 27.44], radius: 3.7}
      - {center: [33.869, 24.831, 24.551], radius: 3.7}
      - {center: [31.661, 28.262, 21.662], radius: 3.7}
      - {center: [29.453, 31.694, 18.772], radius: 3.7}
      - {center: [27.246, 35.126, 15.883], radius: 3.7}
      - {center: [40.887, 11.476, 29.284], radius: 3.7}
      - {center: [38.679, 14.908, 26.395], radius: 3.7}
      - {center: [36.472, 18.34, 23.505], radius: 3.7}
      - {center: [34.264, 21.772, 20.616], radius: 3.7}
      - {center: [32.056, 25.203, 17.726], radius: 3.7}
      - {center: [29.849, 28.635, 14.837], radius: 3.7}
      - {center: [27.641, 32.067, 11.948], radius: 3.7}
    oracle: {waypoints: [[12.555, 21.92, 37.379], [21.25, 26.75, 33.25], [23.25, 26.75, 33.25], [33.25, 30.75, 34.25], [43.181, 35.393, 29.981]], planned_length: 35.3507, driven_length: 34.7502, optimal_time: 11.5834, step_limit: 70, oracle_steps: 41, min_clearance: 2.564, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5372, average_visibility: 6.5651, dispersion: 2.1305, characteristic_dimension: 8.3118, tortuosity: 1.0316, trap_depth: 0.0575, score: 0.2826}
  - name: offset_walls3d-medium-036
    dim: 3
    family: offset_walls3d
    tier: medium
    step_limit: 71
    start: {position: [42.244, 44.015, 7.214], heading: -2.802, pitch: 0.0}
    target: {center: [7.674, 41.253, 5.265], radius: 2.0}
    obstacles:
      - {center: [32.415, 26.285, 19.437], radius: 3.7}
      - {center: [32.638, 26.981, 14.491], radius: 3.7}
      - {center: [32.861, 27.677, 9.544], radius: 3.7}
      - {center: [33.085, 28.374, 4.598], radius: 3.7}
      - {center: [31.983, 31.22, 20.112], radius: 3.7}
      - {center: [32.206, 31.916, 15.166], radius: 3.7}
      - {center: [32.429, 32.613, 10.22], radius: 3.7}
      - {center: [32.652, 33.309, 5.274], radius: 3.7}
      - {center: [32.875, 34.006, 0.327], radius: 3.7}
      - {center: [31.55, 36.155, 20.788], radius: 3.7}
      - {center: [31.773, 36.852, 15.841], radius: 3.7}
      - {center: [31.997, 37.548, 10.895], radius: 3.7}
      - {center: [32.22, 38.244, 5.949], radius: 3.7}
      - {center: [32.443, 38.941, 1.003], radius: 3.7}
      - {center: [31.118, 41.09, 21.463], radius: 3.7}
      - {center: [31.341, 41.787, 16.517], radius: 3.7}
      - {center: [32.011, 43.876, 1.678], radius: 3.7}
      - {center: [30.686, 46.026, 22.138], radius: 3.7}
      - {center: [31.578, 48.811, 2.354], radius: 3.7}
      - {center: [20.472, 25.33, 18.763], radius: 3.7}
      - {center: [20.695, 26.027, 13.817], radius: 3.7}
      - {center: [20.918, 26.723, 8.871], radius: 3.7}
      - {center: [21.142, 27.42, 3.925], radius: 3.7}
      - {center: [20.039, 30.266, 19.439], radius: 3.7}
      - {center: [20.263, 30.962, 14.493], radius: 3.7}
      - {center: [20.486, 31.659, 9.546], radius: 3.7}
      - {center: [20.709, 32.355, 4.6], radius: 3.7}
      - {center: [19.607, 35.201, 20.114], radius: 3.7}
      - {center: [19.83, 35.897, 15.168], radius: 3.7}
      - {center: [20.054, 36.594, 10.222], radius: 3.7}
      - {center: [19.175, 40.136, 20.79], radius: 3.7}
      - {center: [19.398, 40.833, 15.843], radius: 3.7}
      - {center: [19.621, 41.529, 10.897], radius: 3.7}
      - {center: [18.743, 45.072, 21.465], radius: 3.7}
      - {center: [18.966, 45.768, 16.519], radius: 3.7}
      - {center: [19.189, 46.464, 11.573], radius: 3.7}
      - {center: [19.412, 47.161, 6.626], radius: 3.7}
      - {center: [19.635, 47.857, 1.68], radius: 3.7}
    oracle: {waypoints: [[42.244, 44.015, 7.214], [30.25, 44.25, 8.25], [20.25, 41.25, 4.25], [7.674, 41.253, 5.265]], planned_length: 35.8382, driven_length: 35.4373, optimal_time: 11.8124, step_limit: 71, oracle_steps: 40, min_clearance: 2.5818, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5013, average_visibility: 6.2957, dispersion: 3.2506, characteristic_dimension: 7.2077, tortuosity: 1.0318, trap_depth: 0.0, score: 0.3289}
  - name: offset_walls3d-medium-037
    dim: 3
    family: offset_walls3d
    tier: medium
    step_limit: 74
    start: {position: [38.248, 7.92, 40.248], heading: 2.415, pitch: 0.0}
    target: {center: [8.214, 24.141, 30.908], radius: 2.0}
    obstacles:
      - {center: [37.9, 21.355, 20.042], radius: 3.7}
      - {center: [37.244, 22.859, 24.765], radius: 3.7}
      - {center: [36.587, 24.363, 29.488], radius: 3.7}
      - {center: [35.931, 25.867, 34.211], radius: 3.7}
      - {center: [35.274, 27.371, 38.934], radius: 3.7}
      - {center: [34.618, 28.875, 43.657], radius: 3.7}
      - {center: [33.961, 30.379, 48.38], radius: 3.7}
      - {center: [35.339, 17.174, 21.017], radius: 3.7}
      - {center: [34.682, 18.678, 25.741], radius: 3.7}
      - {center: [34.025, 20.182, 30.464], radius: 3.7}
      - {center: [33.369, 21.686, 35.187], radius: 3.7}
      - {center: [32.712, 23.19, 39.91], radius: 3.7}
      - {center: [32.056, 24.694, 44.633], radius: 3.7}
      - {center: [31.399, 26.198, 49.356], radius: 3.7}
      - {center: [32.777, 12.992, 21.993], radius: 3.7}
      - {center: [32.12, 14.496, 26.716], radius: 3.7}
      - {center: [31.464, 16.0, 31.439], radius: 3.7}
      - {center: [30.807, 17.504, 36.162], radius: 3.7}
      - {center: [29.494, 20.512, 45.608], radius: 3.7}
      - {center: [30.215, 8.811, 22.968], radius: 3.7}
      - {center: [29.559, 10.315, 27.691], radius: 3.7}
      - {center: [28.902, 11.818, 32.414], radius: 3.7}
      - {center: [27.653, 4.629, 23.944], radius: 3.7}
      - {center: [26.997, 6.133, 28.667], radius: 3.7}
      - {center: [26.34, 7.637, 33.39], radius: 3.7}
      - {center: [25.092, 0.447, 24.919], radius: 3.7}
      - {center: [24.435, 1.951, 29.642], radius: 3.7}
      - {center: [23.779, 3.455, 34.365], radius: 3.7}
      - {center: [23.122, 4.959, 39.088], radius: 3.7}
      - {center: [22.465, 6.463, 43.811], radius: 3.7}
      - {center: [21.809, 7.967, 48.535], radius: 3.7}
      - {center: [20.56, 0.778, 40.064], radius: 3.7}
      - {center: [19.904, 2.282, 44.787], radius: 3.7}
      - {center: [19.247, 3.786, 49.51], radius: 3.7}
      - {center: [27.716, 26.856, 16.875], radius: 3.7}
      - {center: [27.06, 28.36, 21.598], radius: 3.7}
      - {center: [26.403, 29.864, 26.321], radius: 3.7}
      - {center: [25.747, 31.368, 31.044], radius: 3.7}
      - {center: [25.09, 32.871, 35.767], radius: 3.7}
      - {center: [24.433, 34.375, 40.49], radius: 3.7}
      - {center: [23.777, 35.879, 45.213], radius: 3.7}
      - {center: [25.154, 22.674, 17.85], radius: 3.7}
      - {center: [24.498, 24.178, 22.573], radius: 3.7}
      - {center: [23.841, 25.682, 27.296], radius: 3.7}
      - {center: [23.185, 27.186, 32.02], radius: 3.7}
      - {center: [22.528, 28.69, 36.743], radius: 3.7}
      - {center: [21.872, 30.194, 41.466], radius: 3.7}
      - {center: [21.215, 31.698, 46.189], radius: 3.7}
      - {center: [22.593, 18.492, 18.826], radius: 3.7}
      - {center: [19.967, 24.508, 37.718], radius: 3.7}
      - {center: [19.31, 26.012, 42.441], radius: 3.7}
      - {center: [18.653, 27.516, 47.164], radius: 3.7}
      - {center: [20.031, 14.311, 19.801], radius: 3.7}
      - {center: [17.405, 20.327, 38.693], radius: 3.7}
      - {center: [16.748, 21.831, 43.417], radius: 3.7}
      - {center: [16.092, 23.335, 48.14], radius: 3.7}
      - {center: [17.469, 10.129, 20.777], radius: 3.7}
      - {center: [16.813, 11.633, 25.5], radius: 3.7}
      - {center: [15.5, 14.641, 34.946], radius: 3.7}
      - {center: [14.843, 16.145, 39.669], radius: 3.7}
      - {center: [14.187, 17.649, 44.392], radius: 3.7}
      - {center: [13.53, 19.153, 49.115], radius: 3.7}
      - {center: [14.907, 5.948, 21.752], radius: 3.7}
      - {center: [14.251, 7.451, 26.475], radius: 3.7}
      - {center: [13.594, 8.955, 31.198], radius: 3.7}
      - {center: [12.938, 10.459, 35.921], radius: 3.7}
      - {center: [12.281, 11.963, 40.644], radius: 3.7}
      - {center: [11.625, 13.467, 45.367], radius: 3.7}
      - {center: [12.346, 1.766, 22.728], radius: 3.7}
      - {center: [11.689, 3.27, 27.451], radius: 3.7}
      - {center: [11.033, 4.774, 32.174], radius: 3.7}
      - {center: [10.376, 6.278, 36.897], radius: 3.7}
      - {center: [9.72, 7.782, 41.62], radius: 3.7}
      - {center: [9.063, 9.286, 46.343], radius: 3.7}
    oracle: {waypoints: [[38.248, 7.92, 40.248], [27.25, 12.75, 38.75], [25.75, 14.25, 37.75], [17.75, 22.25, 30.75], [8.214, 24.141, 30.908]], planned_length: 37.4772, driven_length: 36.5984, optimal_time: 12.1995, step_limit: 74, oracle_steps: 41, min_clearance: 2.5143, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5014, average_visibility: 6.5689, dispersion: 2.2119, characteristic_dimension: 8.665, tortuosity: 1.059, trap_depth: 0.0, score: 0.2828}
  - name: offset_walls3d-medium-038
    dim: 3
    family: offset_walls3d
    tier: medium
    step_limit: 62
    start: {position: [40.754, 24.047, 22.328], heading: 2.975, pitch: 0.0}
    target: {center: [12.606, 34.181, 18.34], radius: 2.0}
    obstacles:
      - {center: [37.672, 37.471, 3.408], radius: 3.7}
      - {center: [37.413, 38.66, 8.258], radius: 3.7}
      - {center: [37.154, 39.849, 13.108], radius: 3.7}
      - {center: [36.895, 41.037, 17.958], radius: 3.7}
      - {center: [36.635, 42.226, 22.807], radius: 3.7}
      - {center: [36.376, 43.414, 27.657], radius: 3.7}
      - {center: [36.117, 44.603, 32.507], radius: 3.7}
      - {center: [35.887, 32.914, 4.43], radius: 3.7}
      - {center: [35.627, 34.103, 9.28], radius: 3.7}
      - {center: [35.368, 35.291, 14.129], radius: 3.7}
      - {center: [35.109, 36.48, 18.979], radius: 3.7}
      - {center: [34.85, 37.668, 23.829], radius: 3.7}
      - {center: [34.591, 38.857, 28.679], radius: 3.7}
      - {center: [34.332, 40.045, 33.528], radius: 3.7}
      - {center: [34.101, 28.357, 5.451], radius: 3.7}
      - {center: [33.842, 29.545, 10.301], radius: 3.7}
      - {center: [33.324, 31.922, 20.001], radius: 3.7}
      - {center: [33.065, 33.111, 24.85], radius: 3.7}
      - {center: [32.805, 34.299, 29.7], radius: 3.7}
      - {center: [32.546, 35.488, 34.55], radius: 3.7}
      - {center: [32.316, 23.8, 6.473], radius: 3.7}
      - {center: [31.279, 28.554, 25.872], radius: 3.7}
      - {center: [31.02, 29.742, 30.722], radius: 3.7}
      - {center: [30.761, 30.931, 35.571], radius: 3.7}
      - {center: [30.53, 19.242, 7.494], radius: 3.7}
      - {center: [29.494, 23.996, 26.893], radius: 3.7}
      - {center: [29.235, 25.185, 31.743], radius: 3.7}
      - {center: [28.975, 26.373, 36.593], radius: 3.7}
      - {center: [28.745, 14.685, 8.516], radius: 3.7}
      - {center: [28.486, 15.874, 13.365], radius: 3.7}
      - {center: [28.227, 17.062, 18.215], radius: 3.7}
      - {center: [27.967, 18.251, 23.065], radius: 3.7}
      - {center: [27.708, 19.439, 27.915], radius: 3.7}
      - {center: [27.449, 20.628, 32.764], radius: 3.7}
      - {center: [27.19, 21.816, 37.614], radius: 3.7}
      - {center: [26.959, 10.128, 9.537], radius: 3.7}
      - {center: [26.7, 11.316, 14.387], radius: 3.7}
      - {center: [26.441, 12.505, 19.237], radius: 3.7}
      - {center: [26.182, 13.693, 24.086], radius: 3.7}
      - {center: [25.923, 14.882, 28.936], radius: 3.7}
      - {center: [25.664, 16.07, 33.786], radius: 3.7}
      - {center: [25.405, 17.259, 38.636], radius: 3.7}
      - {center: [26.48, 41.501, 1.823], radius: 3.7}
      - {center: [26.221, 42.689, 6.673], radius: 3.7}
      - {center: [25.962, 43.878, 11.522], radius: 3.7}
      - {center: [25.703, 45.066, 16.372], radius: 3.7}
      - {center: [25.444, 46.255, 21.222], radius: 3.7}
      - {center: [25.185, 47.443, 26.072], radius: 3.7}
      - {center: [24.926, 48.632, 30.922], radius: 3.7}
      - {center: [24.695, 36.943, 2.844], radius: 3.7}
      - {center: [24.436, 38.132, 7.694], radius: 3.7}
      - {center: [24.177, 39.32, 12.544], radius: 3.7}
      - {center: [23.918, 40.509, 17.394], radius: 3.7}
      - {center: [23.658, 41.697, 22.243], radius: 3.7}
      - {center: [23.399, 42.886, 27.093], radius: 3.7}
      - {center: [23.14, 44.075, 31.943], radius: 3.7}
      - {center: [22.909, 32.386, 3.866], radius: 3.7}
      - {center: [22.65, 33.575, 8.716], radius: 3.7}
      - {center: [22.391, 34.763, 13.565], radius: 3.7}
      - {center: [21.355, 39.517, 32.964], radius: 3.7}
      - {center: [21.124, 27.829, 4.887], radius: 3.7}
      - {center: [20.865, 29.017, 9.737], radius: 3.7}
      - {center: [20.606, 30.206, 14.587], radius: 3.7}
      - {center: [19.569, 34.96, 33.986], radius: 3.7}
      - {center: [19.339, 23.272, 5.909], radius: 3.7}
      - {center: [19.08, 24.46, 10.758], radius: 3.7}
      - {center: [18.82, 25.649, 15.608], radius: 3.7}
      - {center: [18.561, 26.837, 20.458], radius: 3.7}
      - {center: [18.043, 29.214, 30.158], radius: 3.7}
      - {center: [17.784, 30.403, 35.007], radius: 3.7}
      - {center: [17.553, 18.714, 6.93], radius: 3.7}
      - {center: [17.294, 19.903, 11.78], radius: 3.7}
      - {center: [17.035, 21.091, 16.63], radius: 3.7}
      - {center: [16.776, 22.28, 21.479], radius: 3.7}
      - {center: [16.517, 23.468, 26.329], radius: 3.7}
      - {center: [16.258, 24.657, 31.179], radius: 3.7}
      - {center: [15.998, 25.845, 36.029], radius: 3.7}
      - {center: [15.768, 14.157, 7.952], radius: 3.7}
      - {center: [15.509, 15.345, 12.801], radius: 3.7}
      - {center: [15.25, 16.534, 17.651], radius: 3.7}
      - {center: [14.99, 17.722, 22.501], radius: 3.7}
      - {center: [14.731, 18.911, 27.351], radius: 3.7}
      - {center: [14.472, 20.1, 32.2], radius: 3.7}
      - {center: [14.213, 21.288, 37.05], radius: 3.7}
    oracle: {waypoints: [[40.754, 24.047, 22.328], [31.25, 25.75, 20.25], [29.75, 26.25, 20.25], [21.75, 32.75, 20.25], [19.75, 33.75, 19.75], [12.606, 34.181, 18.34]], planned_length: 31.3512, driven_length: 30.5433, optimal_time: 10.1811, step_limit: 62, oracle_steps: 33, min_clearance: 2.3604, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5118, average_visibility: 6.4206, dispersion: 2.5722, characteristic_dimension: 8.2611, tortuosity: 1.0388, trap_depth: 0.0, score: 0.2966}
  - name: offset_walls3d-medium-039
    dim: 3
    family: offset_walls3d
    tier: medium
    step_limit: 74
    start: {position: [7.197, 33.348, 15.744], heading: 0.032, pitch: 0.0}
    target: {center: [42.545, 35.859, 14.237], radius: 2.0}
    obstacles:
      - {center: [19.955, 19.853, 30.866], radius: 3.7}
      - {center: [19.592, 24.835, 30.659], radius: 3.7}
      - {center: [19.229, 29.818, 30.452], radius: 3.7}
      - {center: [18.867, 34.8, 30.245], radius: 3.7}
      - {center: [18.504, 39.783, 30.038], radius: 3.7}
      - {center: [18.141, 44.765, 29.831], radius: 3.7}
      - {center: [17.778, 49.748, 29.624], radius: 3.7}
      - {center: [19.758, 19.631, 25.875], radius: 3.7}
      - {center: [19.395, 24.613, 25.668], radius: 3.7}
      - {center: [19.032, 29.596, 25.461], radius: 3.7}
      - {center: [18.67, 34.579, 25.254], radius: 3.7}
      - {center: [18.307, 39.561, 25.047], radius: 3.7}
      - {center: [17.944, 44.544, 24.84], radius: 3.7}
      - {center: [17.581, 49.526, 24.633], radius: 3.7}
      - {center: [19.561, 19.409, 20.884], radius: 3.7}
      - {center: [19.198, 24.392, 20.677], radius: 3.7}
      - {center: [18.835, 29.374, 20.47], radius: 3.7}
      - {center: [17.384, 49.304, 19.641], radius: 3.7}
      - {center: [19.364, 19.187, 15.893], radius: 3.7}
      - {center: [19.001, 24.17, 15.686], radius: 3.7}
      - {center: [18.638, 29.152, 15.479], radius: 3.7}
      - {center: [17.187, 49.082, 14.65], radius: 3.7}
      - {center: [19.167, 18.966, 10.902], radius: 3.7}
      - {center: [18.804, 23.948, 10.695], radius: 3.7}
      - {center: [18.441, 28.931, 10.487], radius: 3.7}
      - {center: [18.079, 33.913, 10.28], radius: 3.7}
      - {center: [17.353, 43.878, 9.866], radius: 3.7}
      - {center: [16.99, 48.861, 9.659], radius: 3.7}
      - {center: [18.97, 18.744, 5.91], radius: 3.7}
      - {center: [18.607, 23.726, 5.703], radius: 3.7}
      - {center: [18.244, 28.709, 5.496], radius: 3.7}
      - {center: [17.882, 33.691, 5.289], radius: 3.7}
      - {center: [17.519, 38.674, 5.082], radius: 3.7}
      - {center: [17.156, 43.656, 4.875], radius: 3.7}
      - {center: [16.793, 48.639, 4.668], radius: 3.7}
      - {center: [18.773, 18.522, 0.919], radius: 3.7}
      - {center: [18.41, 23.504, 0.712], radius: 3.7}
      - {center: [18.047, 28.487, 0.505], radius: 3.7}
      - {center: [17.685, 33.469, 0.298], radius: 3.7}
      - {center: [17.322, 38.452, 0.091], radius: 3.7}
      - {center: [31.914, 20.702, 30.357], radius: 3.7}
      - {center: [31.551, 25.685, 30.15], radius: 3.7}
      - {center: [31.188, 30.667, 29.942], radius: 3.7}
      - {center: [30.826, 35.65, 29.735], radius: 3.7}
      - {center: [30.463, 40.632, 29.528], radius: 3.7}
      - {center: [30.1, 45.615, 29.321], radius: 3.7}
      - {center: [31.717, 20.48, 25.365], radius: 3.7}
      - {center: [31.354, 25.463, 25.158], radius: 3.7}
      - {center: [30.991, 30.445, 24.951], radius: 3.7}
      - {center: [30.629, 35.428, 24.744], radius: 3.7}
      - {center: [30.266, 40.41, 24.537], radius: 3.7}
      - {center: [29.903, 45.393, 24.33], radius: 3.7}
      - {center: [31.52, 20.258, 20.374], radius: 3.7}
      - {center: [31.157, 25.241, 20.167], radius: 3.7}
      - {center: [30.432, 35.206, 19.753], radius: 3.7}
      - {center: [30.069, 40.189, 19.546], radius: 3.7}
      - {center: [29.706, 45.171, 19.339], radius: 3.7}
      - {center: [31.323, 20.037, 15.383], radius: 3.7}
      - {center: [29.872, 39.967, 14.555], radius: 3.7}
      - {center: [29.509, 44.949, 14.348], radius: 3.7}
      - {center: [29.147, 49.932, 14.14], radius: 3.7}
      - {center: [31.126, 19.815, 10.392], radius: 3.7}
      - {center: [29.675, 39.745, 9.563], radius: 3.7}
      - {center: [29.312, 44.727, 9.356], radius: 3.7}
      - {center: [28.95, 49.71, 9.149], radius: 3.7}
      - {center: [30.929, 19.593, 5.401], radius: 3.7}
      - {center: [30.566, 24.576, 5.194], radius: 3.7}
      - {center: [30.203, 29.558, 4.986], radius: 3.7}
      - {center: [29.841, 34.541, 4.779], radius: 3.7}
      - {center: [29.478, 39.523, 4.572], radius: 3.7}
      - {center: [29.115, 44.506, 4.365], radius: 3.7}
      - {center: [28.753, 49.488, 4.158], radius: 3.7}
      - {center: [30.732, 19.371, 0.41], radius: 3.7}
      - {center: [30.369, 24.354, 0.202], radius: 3.7}
    oracle: {waypoints: [[7.197, 33.348, 15.744], [17.75, 35.25, 16.75], [24.75, 35.25, 16.75], [25.75, 34.25, 15.75], [27.25, 33.75, 14.25], [31.75, 33.75, 13.25], [42.545, 35.859, 14.237]], planned_length: 37.3347, driven_length: 36.534, optimal_time: 12.178, step_limit: 74, oracle_steps: 45, min_clearance: 1.9881, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5292, average_visibility: 6.4901, dispersion: 2.1898, characteristic_dimension: 7.9112, tortuosity: 1.0526, trap_depth: 0.0, score: 0.2938}
  - name: offset_walls3d-medium-040
    dim: 3
    family: offset_walls3d
    tier: medium
    step_limit: 72
    start: {position: [23.323, 34.874, 33.274], heading: -2.017, pitch: 0.0}
    target: {center: [6.34, 5.154, 41.839], radius: 2.0}
    obstacles:
      - {center: [2.66, 34.203, 39.973], radius: 3.7}
      - {center: [6.205, 33.147, 43.337], radius: 3.7}
      - {center: [9.75, 32.091, 46.702], radius: 3.7}
      - {center: [1.693, 32.779, 33.114], radius: 3.7}
      - {center: [5.238, 31.723, 36.479], radius: 3.7}
      - {center: [8.783, 30.667, 39.843], radius: 3.7}
      - {center: [19.417, 27.499, 49.937], radius: 3.7}
      - {center: [4.271, 30.3, 29.621], radius: 3.7}
      - {center: [7.815, 29.244, 32.985], radius: 3.7}
      - {center: [21.994, 25.02, 46.443], radius: 3.7}
      - {center: [25.539, 23.964, 49.807], radius: 3.7}
      - {center: [6.848, 27.82, 26.127], radius: 3.7}
      - {center: [10.393, 26.764, 29.491], radius: 3.7}
      - {center: [13.938, 25.708, 32.856], radius: 3.7}
      - {center: [24.572, 22.54, 42.949], radius: 3.7}
      - {center: [28.117, 21.484, 46.313], radius: 3.7}
      - {center: [9.426, 25.34, 22.633], radius: 3.7}
      - {center: [12.97, 24.284, 25.997], radius: 3.7}
      - {center: [16.515, 23.228, 29.362], radius: 3.7}
      - {center: [20.06, 22.172, 32.726], radius: 3.7}
      - {center: [23.605, 21.116, 36.091], radius: 3.7}
      - {center: [27.149, 20.06, 39.455], radius: 3.7}
      - {center: [30.694, 19.004, 42.819], radius: 3.7}
      - {center: [12.003, 22.86, 19.139], radius: 3.7}
      - {center: [15.548, 21.804, 22.503], radius: 3.7}
      - {center: [19.092, 20.748, 25.868], radius: 3.7}
      - {center: [22.637, 19.692, 29.232], radius: 3.7}
      - {center: [26.182, 18.636, 32.597], radius: 3.7}
      - {center: [29.727, 17.58, 35.961], radius: 3.7}
      - {center: [33.271, 16.524, 39.326], radius: 3.7}
      - {center: [14.58, 20.381, 15.645], radius: 3.7}
      - {center: [18.125, 19.325, 19.009], radius: 3.7}
      - {center: [21.67, 18.269, 22.374], radius: 3.7}
      - {center: [25.215, 17.213, 25.738], radius: 3.7}
      - {center: [28.759, 16.157, 29.103], radius: 3.7}
      - {center: [32.304, 15.101, 32.467], radius: 3.7}
      - {center: [35.849, 14.045, 35.832], radius: 3.7}
      - {center: [0.429, 23.04, 46.25], radius: 3.7}
      - {center: [3.974, 21.984, 49.614], radius: 3.7}
      - {center: [3.007, 20.56, 42.756], radius: 3.7}
      - {center: [6.552, 19.504, 46.121], radius: 3.7}
      - {center: [10.096, 18.448, 49.485], radius: 3.7}
      - {center: [2.04, 19.136, 35.898], radius: 3.7}
      - {center: [5.584, 18.08, 39.262], radius: 3.7}
      - {center: [9.129, 17.024, 42.627], radius: 3.7}
      - {center: [12.674, 15.968, 45.991], radius: 3.7}
      - {center: [16.219, 14.912, 49.356], radius: 3.7}
      - {center: [1.072, 17.713, 29.039], radius: 3.7}
      - {center: [4.617, 16.657, 32.404], radius: 3.7}
      - {center: [15.251, 13.489, 42.497], radius: 3.7}
      - {center: [18.796, 12.432, 45.862], radius: 3.7}
      - {center: [22.341, 11.376, 49.226], radius: 3.7}
      - {center: [3.65, 15.233, 25.545], radius: 3.7}
      - {center: [7.195, 14.177, 28.91], radius: 3.7}
      - {center: [21.374, 9.953, 42.368], radius: 3.7}
      - {center: [24.918, 8.897, 45.732], radius: 3.7}
      - {center: [6.227, 12.753, 22.051], radius: 3.7}
      - {center: [9.772, 11.697, 25.416], radius: 3.7}
      - {center: [20.406, 8.529, 35.509], radius: 3.7}
      - {center: [23.951, 7.473, 38.874], radius: 3.7}
      - {center: [27.496, 6.417, 42.238], radius: 3.7}
      - {center: [8.805, 10.273, 18.558], radius: 3.7}
      - {center: [12.35, 9.217, 21.922], radius: 3.7}
      - {center: [15.894, 8.161, 25.286], radius: 3.7}
      - {center: [19.439, 7.105, 28.651], radius: 3.7}
      - {center: [22.984, 6.049, 32.015], radius: 3.7}
      - {center: [26.529, 4.993, 35.38], radius: 3.7}
      - {center: [30.073, 3.937, 38.744], radius: 3.7}
    oracle: {waypoints: [[23.323, 34.874, 33.274], [17.25, 24.75, 38.25], [12.25, 15.75, 37.25], [10.75, 13.75, 37.25], [6.34, 5.154, 41.839]], planned_length: 36.3514, driven_length: 35.5085, optimal_time: 11.8362, step_limit: 72, oracle_steps: 42, min_clearance: 2.7102, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5713, average_visibility: 6.5693, dispersion: 2.2313, characteristic_dimension: 8.4166, tortuosity: 1.0302, trap_depth: 0.0, score: 0.2804}
  - name: offset_walls3d-medium-041
    dim: 3
    family: offset_walls3d
    tier: medium
    step_limit: 64
    start: {position: [44.049, 23.735, 26.011], heading: -2.808, pitch: 0.0}
    target: {center: [16.938, 8.072, 32.133], radius: 2.0}
    obstacles:
      - {center: [45.98, 2.42, 36.461], radius: 3.7}
      - {center: [44.297, 3.544, 31.889], radius: 3.7}
      - {center: [42.615, 4.669, 27.317], radius: 3.7}
      - {center: [40.933, 5.794, 22.744], radius: 3.7}
      - {center: [39.251, 6.918, 18.172], radius: 3.7}
      - {center: [37.568, 8.043, 13.6], radius: 3.7}
      - {center: [35.886, 9.168, 9.028], radius: 3.7}
      - {center: [43.95, 6.628, 38.243], radius: 3.7}
      - {center: [42.268, 7.753, 33.671], radius: 3.7}
      - {center: [40.586, 8.877, 29.098], radius: 3.7}
      - {center: [38.904, 10.002, 24.526], radius: 3.7}
      - {center: [37.222, 11.127, 19.954], radius: 3.7}
      - {center: [35.539, 12.251, 15.382], radius: 3.7}
      - {center: [33.857, 13.376, 10.809], radius: 3.7}
      - {center: [41.921, 10.836, 40.024], radius: 3.7}
      - {center: [40.239, 11.961, 35.452], radius: 3.7}
      - {center: [38.557, 13.085, 30.88], radius: 3.7}
      - {center: [36.875, 14.21, 26.308], radius: 3.7}
      - {center: [35.193, 15.335, 21.736], radius: 3.7}
      - {center: [33.51, 16.459, 17.163], radius: 3.7}
      - {center: [31.828, 17.584, 12.591], radius: 3.7}
      - {center: [39.892, 15.044, 41.806], radius: 3.7}
      - {center: [38.21, 16.169, 37.234], radius: 3.7}
      - {center: [36.528, 17.294, 32.662], radius: 3.7}
      - {center: [29.799, 21.792, 14.373], radius: 3.7}
      - {center: [37.863, 19.253, 43.588], radius: 3.7}
      - {center: [36.181, 20.377, 39.015], radius: 3.7}
      - {center: [34.499, 21.502, 34.443], radius: 3.7}
      - {center: [27.77, 26.0, 16.154], radius: 3.7}
      - {center: [35.834, 23.461, 45.369], radius: 3.7}
      - {center: [34.152, 24.585, 40.797], radius: 3.7}
      - {center: [32.47, 25.71, 36.225], radius: 3.7}
      - {center: [30.788, 26.835, 31.653], radius: 3.7}
      - {center: [29.105, 27.959, 27.08], radius: 3.7}
      - {center: [27.423, 29.084, 22.508], radius: 3.7}
      - {center: [25.741, 30.209, 17.936], radius: 3.7}
      - {center: [33.805, 27.669, 47.151], radius: 3.7}
      - {center: [32.123, 28.794, 42.579], radius: 3.7}
      - {center: [30.441, 29.918, 38.007], radius: 3.7}
      - {center: [28.759, 31.043, 33.434], radius: 3.7}
      - {center: [27.076, 32.168, 28.862], radius: 3.7}
      - {center: [25.394, 33.292, 24.29], radius: 3.7}
      - {center: [23.712, 34.417, 19.718], radius: 3.7}
      - {center: [29.053, 1.027, 20.475], radius: 3.7}
      - {center: [27.371, 2.151, 15.903], radius: 3.7}
      - {center: [25.689, 3.276, 11.331], radius: 3.7}
      - {center: [33.753, 0.736, 40.545], radius: 3.7}
      - {center: [32.071, 1.861, 35.973], radius: 3.7}
      - {center: [30.389, 2.986, 31.401], radius: 3.7}
      - {center: [28.706, 4.11, 26.829], radius: 3.7}
      - {center: [27.024, 5.235, 22.257], radius: 3.7}
      - {center: [25.342, 6.36, 17.684], radius: 3.7}
      - {center: [23.66, 7.484, 13.112], radius: 3.7}
      - {center: [31.724, 4.944, 42.327], radius: 3.7}
      - {center: [24.995, 9.443, 24.038], radius: 3.7}
      - {center: [23.313, 10.568, 19.466], radius: 3.7}
      - {center: [21.631, 11.692, 14.894], radius: 3.7}
      - {center: [29.695, 9.153, 44.109], radius: 3.7}
      - {center: [22.966, 13.651, 25.82], radius: 3.7}
      - {center: [21.284, 14.776, 21.248], radius: 3.7}
      - {center: [19.602, 15.901, 16.675], radius: 3.7}
      - {center: [27.666, 13.361, 45.89], radius: 3.7}
      - {center: [25.984, 14.486, 41.318], radius: 3.7}
      - {center: [24.302, 15.61, 36.746], radius: 3.7}
      - {center: [22.619, 16.735, 32.174], radius: 3.7}
      - {center: [20.937, 17.859, 27.601], radius: 3.7}
      - {center: [19.255, 18.984, 23.029], radius: 3.7}
      - {center: [17.573, 20.109, 18.457], radius: 3.7}
      - {center: [25.637, 17.569, 47.672], radius: 3.7}
      - {center: [23.955, 18.694, 43.1], radius: 3.7}
      - {center: [22.273, 19.818, 38.528], radius: 3.7}
      - {center: [20.59, 20.943, 33.955], radius: 3.7}
      - {center: [18.908, 22.068, 29.383], radius: 3.7}
      - {center: [17.226, 23.192, 24.811], radius: 3.7}
      - {center: [15.544, 24.317, 20.239], radius: 3.7}
      - {center: [23.608, 21.777, 49.454], radius: 3.7}
      - {center: [21.926, 22.902, 44.881], radius: 3.7}
      - {center: [20.244, 24.027, 40.309], radius: 3.7}
      - {center: [18.561, 25.151, 35.737], radius: 3.7}
      - {center: [16.879, 26.276, 31.165], radius: 3.7}
      - {center: [15.197, 27.401, 26.593], radius: 3.7}
      - {center: [13.515, 28.525, 22.02], radius: 3.7}
    oracle: {waypoints: [[44.049, 23.735, 26.011], [33.75, 19.75, 27.25], [26.75, 12.25, 30.75], [21.75, 8.25, 32.25], [16.938, 8.072, 32.133]], planned_length: 33.3453, driven_length: 31.8504, optimal_time: 10.6168, step_limit: 64, oracle_steps: 35, min_clearance: 2.5932, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5182, average_visibility: 6.4361, dispersion: 2.6025, characteristic_dimension: 7.6065, tortuosity: 1.0452, trap_depth: 0.0, score: 0.3075}
  - name: offset_walls3d-medium-042
    dim: 3
    family: offset_walls3d
    tier: medium
    step_limit: 64
    start: {position: [20.142, 15.469, 39.435], heading: 0.734, pitch: 0.0}
    target: {center: [37.757, 40.231, 29.516], radius: 2.0}
    obstacles:
      - {center: [10.189, 31.473, 24.278], radius: 3.7}
      - {center: [14.044, 28.398, 23.449], radius: 3.7}
      - {center: [17.898, 25.324, 22.619], radius: 3.7}
      - {center: [21.753, 22.249, 21.79], radius: 3.7}
      - {center: [25.608, 19.175, 20.961], radius: 3.7}
      - {center: [29.463, 16.1, 20.131], radius: 3.7}
      - {center: [33.318, 13.026, 19.302], radius: 3.7}
      - {center: [11.785, 32.212, 28.958], radius: 3.7}
      - {center: [15.64, 29.138, 28.129], radius: 3.7}
      - {center: [27.205, 19.914, 25.641], radius: 3.7}
      - {center: [31.059, 16.84, 24.811], radius: 3.7}
      - {center: [34.914, 13.765, 23.982], radius: 3.7}
      - {center: [13.382, 32.951, 33.638], radius: 3.7}
      - {center: [28.801, 20.653, 30.321], radius: 3.7}
      - {center: [32.656, 17.579, 29.492], radius: 3.7}
      - {center: [36.511, 14.504, 28.662], radius: 3.7}
      - {center: [14.978, 33.69, 38.319], radius: 3.7}
      - {center: [18.833, 30.616, 37.489], radius: 3.7}
      - {center: [30.398, 21.392, 35.001], radius: 3.7}
      - {center: [34.252, 18.318, 34.172], radius: 3.7}
      - {center: [38.107, 15.243, 33.343], radius: 3.7}
      - {center: [16.575, 34.43, 42.999], radius: 3.7}
      - {center: [20.429, 31.355, 42.17], radius: 3.7}
      - {center: [24.284, 28.281, 41.34], radius: 3.7}
      - {center: [28.139, 25.206, 40.511], radius: 3.7}
      - {center: [31.994, 22.132, 39.682], radius: 3.7}
      - {center: [35.849, 19.057, 38.852], radius: 3.7}
      - {center: [39.704, 15.983, 38.023], radius: 3.7}
      - {center: [18.171, 35.169, 47.679], radius: 3.7}
      - {center: [22.026, 32.094, 46.85], radius: 3.7}
      - {center: [25.881, 29.02, 46.021], radius: 3.7}
      - {center: [29.736, 25.945, 45.191], radius: 3.7}
      - {center: [33.59, 22.871, 44.362], radius: 3.7}
      - {center: [37.445, 19.796, 43.533], radius: 3.7}
      - {center: [41.3, 16.722, 42.703], radius: 3.7}
      - {center: [31.332, 26.684, 49.871], radius: 3.7}
      - {center: [35.187, 23.61, 49.042], radius: 3.7}
      - {center: [39.042, 20.536, 48.213], radius: 3.7}
      - {center: [42.897, 17.461, 47.383], radius: 3.7}
      - {center: [16.801, 40.768, 20.554], radius: 3.7}
      - {center: [20.656, 37.694, 19.725], radius: 3.7}
      - {center: [24.511, 34.619, 18.896], radius: 3.7}
      - {center: [28.366, 31.545, 18.066], radius: 3.7}
      - {center: [32.221, 28.47, 17.237], radius: 3.7}
      - {center: [36.076, 25.396, 16.407], radius: 3.7}
      - {center: [39.93, 22.321, 15.578], radius: 3.7}
      - {center: [18.398, 41.508, 25.234], radius: 3.7}
      - {center: [22.253, 38.433, 24.405], radius: 3.7}
      - {center: [26.108, 35.359, 23.576], radius: 3.7}
      - {center: [29.962, 32.284, 22.746], radius: 3.7}
      - {center: [33.817, 29.21, 21.917], radius: 3.7}
      - {center: [37.672, 26.135, 21.088], radius: 3.7}
      - {center: [41.527, 23.061, 20.258], radius: 3.7}
      - {center: [19.994, 42.247, 29.915], radius: 3.7}
      - {center: [23.849, 39.172, 29.085], radius: 3.7}
      - {center: [27.704, 36.098, 28.256], radius: 3.7}
      - {center: [31.559, 33.023, 27.427], radius: 3.7}
      - {center: [35.414, 29.949, 26.597], radius: 3.7}
      - {center: [39.269, 26.874, 25.768], radius: 3.7}
      - {center: [43.123, 23.8, 24.939], radius: 3.7}
      - {center: [21.591, 42.986, 34.595], radius: 3.7}
      - {center: [25.446, 39.911, 33.766], radius: 3.7}
      - {center: [29.301, 36.837, 32.936], radius: 3.7}
      - {center: [40.865, 27.613, 30.448], radius: 3.7}
      - {center: [44.72, 24.539, 29.619], radius: 3.7}
      - {center: [23.187, 43.725, 39.275], radius: 3.7}
      - {center: [27.042, 40.651, 38.446], radius: 3.7}
      - {center: [30.897, 37.576, 37.617], radius: 3.7}
      - {center: [46.316, 25.278, 34.299], radius: 3.7}
      - {center: [24.784, 44.464, 43.956], radius: 3.7}
      - {center: [28.639, 41.39, 43.126], radius: 3.7}
      - {center: [32.493, 38.315, 42.297], radius: 3.7}
      - {center: [44.058, 29.092, 39.809], radius: 3.7}
      - {center: [47.913, 26.017, 38.979], radius: 3.7}
      - {center: [26.38, 45.203, 48.636], radius: 3.7}
      - {center: [30.235, 42.129, 47.806], radius: 3.7}
      - {center: [34.09, 39.054, 46.977], radius: 3.7}
      - {center: [37.945, 35.98, 46.148], radius: 3.7}
      - {center: [41.8, 32.906, 45.318], radius: 3.7}
      - {center: [45.654, 29.831, 44.489], radius: 3.7}
      - {center: [49.509, 26.757, 43.66], radius: 3.7}
    oracle: {waypoints: [[20.142, 15.469, 39.435], [25.25, 25.25, 34.75], [34.25, 32.75, 33.25], [37.757, 40.231, 29.516]], planned_length: 32.8657, driven_length: 31.9977, optimal_time: 10.6659, step_limit: 64, oracle_steps: 36, min_clearance: 2.6159, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5225, average_visibility: 6.3819, dispersion: 2.4762, characteristic_dimension: 8.4259, tortuosity: 1.0281, trap_depth: 0.0, score: 0.291}
  - name: offset_walls3d-medium-043
    dim: 3
    family: offset_walls3d
    tier: medium
    step_limit: 71
    start: {position: [30.423, 5.91, 23.564], heading: 1.661, pitch: 0.0}
    target: {center: [40.536, 37.024, 31.578], radius: 2.0}
    obstacles:
      - {center: [14.06, 22.086, 31.464], radius: 3.7}
      - {center: [16.808, 22.267, 27.291], radius: 3.7}
      - {center: [19.556, 22.449, 23.118], radius: 3.7}
      - {center: [22.305, 22.63, 18.945], radius: 3.7}
      - {center: [25.053, 22.812, 14.772], radius: 3.7}
      - {center: [27.801, 22.993, 10.599], radius: 3.7}
      - {center: [30.549, 23.174, 6.426], radius: 3.7}
      - {center: [17.958, 20.179, 33.948], radius: 3.7}
      - {center: [20.706, 20.36, 29.775], radius: 3.7}
      - {center: [23.454, 20.542, 25.602], radius: 3.7}
      - {center: [31.699, 21.086, 13.083], radius: 3.7}
      - {center: [34.447, 21.268, 8.91], radius: 3.7}
      - {center: [21.856, 18.272, 36.432], radius: 3.7}
      - {center: [24.604, 18.454, 32.259], radius: 3.7}
      - {center: [35.597, 19.179, 15.567], radius: 3.7}
      - {center: [38.345, 19.361, 11.394], radius: 3.7}
      - {center: [25.753, 16.365, 38.916], radius: 3.7}
      - {center: [28.502, 16.547, 34.743], radius: 3.7}
      - {center: [31.25, 16.728, 30.57], radius: 3.7}
      - {center: [39.495, 17.273, 18.051], radius: 3.7}
      - {center: [42.243, 17.454, 13.878], radius: 3.7}
      - {center: [29.651, 14.459, 41.4], radius: 3.7}
      - {center: [32.4, 14.64, 37.227], radius: 3.7}
      - {center: [35.148, 14.821, 33.054], radius: 3.7}
      - {center: [37.896, 15.003, 28.881], radius: 3.7}
      - {center: [40.644, 15.184, 24.708], radius: 3.7}
      - {center: [43.392, 15.366, 20.535], radius: 3.7}
      - {center: [46.141, 15.547, 16.362], radius: 3.7}
      - {center: [33.549, 12.552, 43.885], radius: 3.7}
      - {center: [36.297, 12.733, 39.712], radius: 3.7}
      - {center: [39.046, 12.915, 35.539], radius: 3.7}
      - {center: [41.794, 13.096, 31.365], radius: 3.7}
      - {center: [44.542, 13.278, 27.192], radius: 3.7}
      - {center: [47.29, 13.459, 23.019], radius: 3.7}
      - {center: [37.447, 10.645, 46.369], radius: 3.7}
      - {center: [40.195, 10.826, 42.196], radius: 3.7}
      - {center: [42.943, 11.008, 38.023], radius: 3.7}
      - {center: [45.692, 11.189, 33.85], radius: 3.7}
      - {center: [48.44, 11.371, 29.677], radius: 3.7}
      - {center: [17.663, 33.17, 34.319], radius: 3.7}
      - {center: [20.411, 33.352, 30.146], radius: 3.7}
      - {center: [23.159, 33.533, 25.973], radius: 3.7}
      - {center: [25.908, 33.715, 21.8], radius: 3.7}
      - {center: [28.656, 33.896, 17.627], radius: 3.7}
      - {center: [31.404, 34.078, 13.454], radius: 3.7}
      - {center: [34.152, 34.259, 9.281], radius: 3.7}
      - {center: [21.561, 31.264, 36.803], radius: 3.7}
      - {center: [24.309, 31.445, 32.63], radius: 3.7}
      - {center: [27.057, 31.626, 28.457], radius: 3.7}
      - {center: [29.806, 31.808, 24.284], radius: 3.7}
      - {center: [32.554, 31.989, 20.111], radius: 3.7}
      - {center: [35.302, 32.171, 15.938], radius: 3.7}
      - {center: [38.05, 32.352, 11.765], radius: 3.7}
      - {center: [25.459, 29.357, 39.287], radius: 3.7}
      - {center: [28.207, 29.538, 35.114], radius: 3.7}
      - {center: [30.955, 29.72, 30.941], radius: 3.7}
      - {center: [33.703, 29.901, 26.768], radius: 3.7}
      - {center: [36.452, 30.083, 22.595], radius: 3.7}
      - {center: [39.2, 30.264, 18.422], radius: 3.7}
      - {center: [41.948, 30.445, 14.249], radius: 3.7}
      - {center: [29.357, 27.45, 41.771], radius: 3.7}
      - {center: [32.105, 27.631, 37.598], radius: 3.7}
      - {center: [40.349, 28.176, 25.079], radius: 3.7}
      - {center: [43.098, 28.357, 20.906], radius: 3.7}
      - {center: [45.846, 28.539, 16.733], radius: 3.7}
      - {center: [33.254, 25.543, 44.255], radius: 3.7}
      - {center: [36.003, 25.725, 40.082], radius: 3.7}
      - {center: [46.996, 26.45, 23.39], radius: 3.7}
      - {center: [49.744, 26.632, 19.217], radius: 3.7}
      - {center: [37.152, 23.636, 46.739], radius: 3.7}
      - {center: [39.9, 23.818, 42.566], radius: 3.7}
      - {center: [48.145, 24.362, 30.047], radius: 3.7}
      - {center: [41.05, 21.73, 49.224], radius: 3.7}
      - {center: [43.798, 21.911, 45.051], radius: 3.7}
      - {center: [46.547, 22.092, 40.877], radius: 3.7}
      - {center: [49.295, 22.274, 36.704], radius: 3.7}
    oracle: {waypoints: [[30.423, 5.91, 23.564], [33.75, 18.25, 24.75], [40.75, 26.75, 31.75], [40.536, 37.024, 31.578]], planned_length: 36.1612, driven_length: 35.0489, optimal_time: 11.683, step_limit: 71, oracle_steps: 41, min_clearance: 2.411, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5043, average_visibility: 6.578, dispersion: 2.4338, characteristic_dimension: 8.4359, tortuosity: 1.0736, trap_depth: 0.0, score: 0.2927}
  - name: offset_walls3d-medium-044
    dim: 3
    family: offset_walls3d
    tier: medium
    step_limit: 67
    start: {position: [30.935, 43.683, 5.402], heading: -2.427, pitch: 0.0}
    target: {center: [17.03, 15.615, 15.05], radius: 2.0}
    obstacles:
      - {center: [11.824, 38.665, 3.858], radius: 3.7}
      - {center: [12.388, 40.027, 8.635], radius: 3.7}
      - {center: [12.952, 41.39, 13.413], radius: 3.7}
      - {center: [13.516, 42.752, 18.19], radius: 3.7}
      - {center: [14.08, 44.115, 22.968], radius: 3.7}
      - {center: [16.316, 36.472, 3.953], radius: 3.7}
      - {center: [16.88, 37.834, 8.73], radius: 3.7}
      - {center: [17.444, 39.197, 13.508], radius: 3.7}
      - {center: [18.008, 40.559, 18.285], radius: 3.7}
      - {center: [18.573, 41.922, 23.063], radius: 3.7}
      - {center: [20.808, 34.279, 4.048], radius: 3.7}
      - {center: [21.373, 35.641, 8.825], radius: 3.7}
      - {center: [22.501, 38.366, 18.38], radius: 3.7}
      - {center: [23.065, 39.729, 23.158], radius: 3.7}
      - {center: [25.301, 32.086, 4.142], radius: 3.7}
      - {center: [27.558, 37.536, 23.253], radius: 3.7}
      - {center: [29.793, 29.893, 4.237], radius: 3.7}
      - {center: [32.05, 35.343, 23.348], radius: 3.7}
      - {center: [34.286, 27.7, 4.332], radius: 3.7}
      - {center: [34.85, 29.062, 9.11], radius: 3.7}
      - {center: [35.414, 30.425, 13.887], radius: 3.7}
      - {center: [35.978, 31.788, 18.665], radius: 3.7}
      - {center: [36.542, 33.15, 23.443], radius: 3.7}
      - {center: [38.778, 25.507, 4.427], radius: 3.7}
      - {center: [39.342, 26.869, 9.205], radius: 3.7}
      - {center: [39.906, 28.232, 13.982], radius: 3.7}
      - {center: [40.471, 29.595, 18.76], radius: 3.7}
      - {center: [41.035, 30.957, 23.538], radius: 3.7}
      - {center: [6.168, 27.026, 2.612], radius: 3.7}
      - {center: [6.732, 28.388, 7.39], radius: 3.7}
      - {center: [7.297, 29.751, 12.167], radius: 3.7}
      - {center: [7.861, 31.113, 16.945], radius: 3.7}
      - {center: [8.425, 32.476, 21.722], radius: 3.7}
      - {center: [8.989, 33.839, 26.5], radius: 3.7}
      - {center: [10.661, 24.833, 2.707], radius: 3.7}
      - {center: [11.225, 26.195, 7.485], radius: 3.7}
      - {center: [11.789, 27.558, 12.262], radius: 3.7}
      - {center: [12.353, 28.92, 17.04], radius: 3.7}
      - {center: [12.917, 30.283, 21.817], radius: 3.7}
      - {center: [13.482, 31.646, 26.595], radius: 3.7}
      - {center: [16.846, 26.727, 17.135], radius: 3.7}
      - {center: [17.41, 28.09, 21.912], radius: 3.7}
      - {center: [17.974, 29.453, 26.69], radius: 3.7}
      - {center: [21.338, 24.534, 17.23], radius: 3.7}
      - {center: [21.902, 25.897, 22.007], radius: 3.7}
      - {center: [22.466, 27.26, 26.785], radius: 3.7}
      - {center: [24.138, 18.254, 2.992], radius: 3.7}
      - {center: [25.266, 20.979, 12.547], radius: 3.7}
      - {center: [25.831, 22.341, 17.325], radius: 3.7}
      - {center: [26.395, 23.704, 22.102], radius: 3.7}
      - {center: [26.959, 25.067, 26.88], radius: 3.7}
      - {center: [28.63, 16.061, 3.087], radius: 3.7}
      - {center: [29.195, 17.423, 7.864], radius: 3.7}
      - {center: [29.759, 18.786, 12.642], radius: 3.7}
      - {center: [30.323, 20.149, 17.42], radius: 3.7}
      - {center: [30.887, 21.511, 22.197], radius: 3.7}
      - {center: [31.451, 22.874, 26.975], radius: 3.7}
      - {center: [33.123, 13.868, 3.182], radius: 3.7}
      - {center: [33.687, 15.23, 7.959], radius: 3.7}
      - {center: [34.251, 16.593, 12.737], radius: 3.7}
      - {center: [34.815, 17.956, 17.514], radius: 3.7}
      - {center: [35.38, 19.318, 22.292], radius: 3.7}
      - {center: [35.944, 20.681, 27.07], radius: 3.7}
    oracle: {waypoints: [[30.935, 43.683, 5.402], [26.75, 32.75, 10.75], [20.25, 24.25, 10.75], [18.25, 22.25, 12.25], [17.03, 15.615, 15.05]], planned_length: 34.0766, driven_length: 33.4703, optimal_time: 11.1568, step_limit: 67, oracle_steps: 41, min_clearance: 2.4852, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5065, average_visibility: 6.4666, dispersion: 2.7681, characteristic_dimension: 7.9815, tortuosity: 1.0397, trap_depth: 0.0, score: 0.3041}
  - name: offset_walls3d-medium-045
    dim: 3
    family: offset_walls3d
    tier: medium
    step_limit: 67
    start: {position: [31.722, 11.175, 37.455], heading: 2.591, pitch: 0.0}
    target: {center: [6.454, 33.385, 36.349], radius: 2.0}
    obstacles:
      - {center: [36.09, 30.64, 49.131], radius: 3.7}
      - {center: [35.604, 29.843, 44.219], radius: 3.7}
      - {center: [32.337, 26.171, 45.138], radius: 3.7}
      - {center: [29.07, 22.5, 46.058], radius: 3.7}
      - {center: [25.802, 18.828, 46.977], radius: 3.7}
      - {center: [22.535, 15.157, 47.897], radius: 3.7}
      - {center: [19.268, 11.486, 48.816], radius: 3.7}
      - {center: [16.0, 7.814, 49.736], radius: 3.7}
      - {center: [35.118, 29.045, 39.307], radius: 3.7}
      - {center: [31.851, 25.374, 40.226], radius: 3.7}
      - {center: [28.584, 21.702, 41.146], radius: 3.7}
      - {center: [25.316, 18.031, 42.065], radius: 3.7}
      - {center: [22.049, 14.359, 42.985], radius: 3.7}
      - {center: [18.782, 10.688, 43.904], radius: 3.7}
      - {center: [15.514, 7.017, 44.824], radius: 3.7}
      - {center: [34.632, 28.247, 34.395], radius: 3.7}
      - {center: [31.365, 24.576, 35.314], radius: 3.7}
      - {center: [28.098, 20.904, 36.234], radius: 3.7}
      - {center: [18.296, 9.89, 38.992], radius: 3.7}
      - {center: [15.028, 6.219, 39.912], radius: 3.7}
      - {center: [34.146, 27.45, 29.483], radius: 3.7}
      - {center: [30.879, 23.778, 30.402], radius: 3.7}
      - {center: [27.612, 20.107, 31.322], radius: 3.7}
      - {center: [14.542, 5.421, 35.0], radius: 3.7}
      - {center: [33.66, 26.652, 24.571], radius: 3.7}
      - {center: [30.393, 22.981, 25.49], radius: 3.7}
      - {center: [27.126, 19.309, 26.41], radius: 3.7}
      - {center: [23.858, 15.638, 27.329], radius: 3.7}
      - {center: [17.324, 8.295, 29.168], radius: 3.7}
      - {center: [14.056, 4.623, 30.088], radius: 3.7}
      - {center: [33.174, 25.854, 19.659], radius: 3.7}
      - {center: [29.907, 22.183, 20.578], radius: 3.7}
      - {center: [26.64, 18.511, 21.498], radius: 3.7}
      - {center: [23.372, 14.84, 22.417], radius: 3.7}
      - {center: [20.105, 11.169, 23.337], radius: 3.7}
      - {center: [16.838, 7.497, 24.256], radius: 3.7}
      - {center: [13.57, 3.826, 25.176], radius: 3.7}
      - {center: [27.082, 38.558, 48.736], radius: 3.7}
      - {center: [23.815, 34.887, 49.656], radius: 3.7}
      - {center: [26.596, 37.761, 43.824], radius: 3.7}
      - {center: [23.329, 34.089, 44.744], radius: 3.7}
      - {center: [16.794, 26.746, 46.583], radius: 3.7}
      - {center: [13.527, 23.075, 47.502], radius: 3.7}
      - {center: [10.259, 19.404, 48.422], radius: 3.7}
      - {center: [6.992, 15.732, 49.341], radius: 3.7}
      - {center: [26.11, 36.963, 38.912], radius: 3.7}
      - {center: [13.041, 22.277, 42.59], radius: 3.7}
      - {center: [9.773, 18.606, 43.51], radius: 3.7}
      - {center: [6.506, 14.935, 44.429], radius: 3.7}
      - {center: [25.624, 36.165, 34.0], radius: 3.7}
      - {center: [22.357, 32.494, 34.92], radius: 3.7}
      - {center: [12.555, 21.48, 37.678], radius: 3.7}
      - {center: [9.287, 17.808, 38.598], radius: 3.7}
      - {center: [6.02, 14.137, 39.517], radius: 3.7}
      - {center: [25.138, 35.368, 29.088], radius: 3.7}
      - {center: [21.871, 31.696, 30.008], radius: 3.7}
      - {center: [18.603, 28.025, 30.927], radius: 3.7}
      - {center: [15.336, 24.353, 31.847], radius: 3.7}
      - {center: [12.069, 20.682, 32.766], radius: 3.7}
      - {center: [8.801, 17.011, 33.686], radius: 3.7}
      - {center: [5.534, 13.339, 34.605], radius: 3.7}
      - {center: [24.652, 34.57, 24.176], radius: 3.7}
      - {center: [21.385, 30.899, 25.096], radius: 3.7}
      - {center: [18.117, 27.227, 26.015], radius: 3.7}
      - {center: [14.85, 23.556, 26.935], radius: 3.7}
      - {center: [11.583, 19.884, 27.854], radius: 3.7}
      - {center: [8.315, 16.213, 28.774], radius: 3.7}
      - {center: [5.048, 12.541, 29.693], radius: 3.7}
      - {center: [24.166, 33.772, 19.264], radius: 3.7}
      - {center: [20.899, 30.101, 20.184], radius: 3.7}
      - {center: [17.631, 26.429, 21.103], radius: 3.7}
      - {center: [14.364, 22.758, 22.023], radius: 3.7}
      - {center: [11.097, 19.087, 22.942], radius: 3.7}
      - {center: [7.829, 15.415, 23.862], radius: 3.7}
      - {center: [4.562, 11.744, 24.781], radius: 3.7}
    oracle: {waypoints: [[31.722, 11.175, 37.455], [24.25, 15.75, 36.25], [19.75, 21.25, 36.25], [17.75, 25.25, 37.75], [15.75, 27.25, 37.75], [6.454, 33.385, 36.349]], planned_length: 34.7213, driven_length: 33.3509, optimal_time: 11.117, step_limit: 67, oracle_steps: 37, min_clearance: 1.8283, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5351, average_visibility: 6.3917, dispersion: 2.8571, characteristic_dimension: 8.1987, tortuosity: 1.0315, trap_depth: 0.0, score: 0.3023}
  - name: offset_walls3d-medium-046
    dim: 3
    family: offset_walls3d
    tier: medium
    step_limit: 69
    start: {position: [10.726, 44.647, 41.516], heading: -0.817, pitch: 0.0}
    target: {center: [38.482, 25.287, 39.164], radius: 2.0}
    obstacles:
      - {center: [11.405, 27.456, 24.569], radius: 3.7}
      - {center: [11.453, 26.92, 29.54], radius: 3.7}
      - {center: [11.5, 26.384, 34.511], radius: 3.7}
      - {center: [11.548, 25.848, 39.482], radius: 3.7}
      - {center: [11.595, 25.312, 44.453], radius: 3.7}
      - {center: [11.643, 24.776, 49.423], radius: 3.7}
      - {center: [14.279, 31.526, 24.98], radius: 3.7}
      - {center: [14.327, 30.99, 29.951], radius: 3.7}
      - {center: [14.374, 30.454, 34.922], radius: 3.7}
      - {center: [14.422, 29.919, 39.893], radius: 3.7}
      - {center: [14.469, 29.383, 44.864], radius: 3.7}
      - {center: [14.517, 28.847, 49.835], radius: 3.7}
      - {center: [17.154, 35.597, 25.391], radius: 3.7}
      - {center: [17.201, 35.061, 30.362], radius: 3.7}
      - {center: [17.248, 34.525, 35.333], radius: 3.7}
      - {center: [17.296, 33.989, 40.304], radius: 3.7}
      - {center: [17.343, 33.453, 45.275], radius: 3.7}
      - {center: [20.028, 39.668, 25.803], radius: 3.7}
      - {center: [20.075, 39.132, 30.774], radius: 3.7}
      - {center: [20.123, 38.596, 35.745], radius: 3.7}
      - {center: [22.902, 43.738, 26.214], radius: 3.7}
      - {center: [22.949, 43.202, 31.185], radius: 3.7}
      - {center: [22.997, 42.666, 36.156], radius: 3.7}
      - {center: [25.776, 47.809, 26.625], radius: 3.7}
      - {center: [25.823, 47.273, 31.596], radius: 3.7}
      - {center: [25.871, 46.737, 36.567], radius: 3.7}
      - {center: [28.84, 49.736, 46.921], radius: 3.7}
      - {center: [21.224, 20.607, 23.737], radius: 3.7}
      - {center: [21.271, 20.071, 28.708], radius: 3.7}
      - {center: [21.319, 19.535, 33.679], radius: 3.7}
      - {center: [21.366, 18.999, 38.649], radius: 3.7}
      - {center: [21.414, 18.464, 43.62], radius: 3.7}
      - {center: [21.461, 17.928, 48.591], radius: 3.7}
      - {center: [24.098, 24.678, 24.148], radius: 3.7}
      - {center: [24.146, 24.142, 29.119], radius: 3.7}
      - {center: [24.288, 22.534, 44.032], radius: 3.7}
      - {center: [24.335, 21.998, 49.003], radius: 3.7}
      - {center: [26.972, 28.748, 24.559], radius: 3.7}
      - {center: [27.162, 26.605, 44.443], radius: 3.7}
      - {center: [27.21, 26.069, 49.414], radius: 3.7}
      - {center: [29.846, 32.819, 24.971], radius: 3.7}
      - {center: [29.894, 32.283, 29.942], radius: 3.7}
      - {center: [30.036, 30.676, 44.855], radius: 3.7}
      - {center: [30.084, 30.14, 49.826], radius: 3.7}
      - {center: [32.72, 36.89, 25.382], radius: 3.7}
      - {center: [32.768, 36.354, 30.353], radius: 3.7}
      - {center: [32.815, 35.818, 35.324], radius: 3.7}
      - {center: [32.863, 35.282, 40.295], radius: 3.7}
      - {center: [32.91, 34.746, 45.266], radius: 3.7}
      - {center: [35.595, 40.96, 25.793], radius: 3.7}
      - {center: [35.642, 40.424, 30.764], radius: 3.7}
      - {center: [35.69, 39.889, 35.735], radius: 3.7}
      - {center: [35.737, 39.353, 40.706], radius: 3.7}
      - {center: [35.784, 38.817, 45.677], radius: 3.7}
      - {center: [38.469, 45.031, 26.205], radius: 3.7}
      - {center: [38.516, 44.495, 31.176], radius: 3.7}
      - {center: [38.564, 43.959, 36.147], radius: 3.7}
      - {center: [38.611, 43.423, 41.118], radius: 3.7}
      - {center: [38.659, 42.888, 46.089], radius: 3.7}
    oracle: {waypoints: [[10.726, 44.647, 41.516], [21.25, 38.75, 42.25], [28.25, 31.25, 38.75], [29.75, 29.25, 38.75], [38.482, 25.287, 39.164]], planned_length: 35.0238, driven_length: 34.0641, optimal_time: 11.3547, step_limit: 69, oracle_steps: 38, min_clearance: 2.6779, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5016, average_visibility: 6.4414, dispersion: 2.2911, characteristic_dimension: 8.2822, tortuosity: 1.0325, trap_depth: 0.0, score: 0.2892}
  - name: offset_walls3d-medium-047
    dim: 3
    family: offset_walls3d
    tier: medium
    step_limit: 82
    start: {position: [5.599, 18.415, 6.518], heading: -0.178, pitch: 0.0}
    target: {center: [37.89, 28.357, 17.518], radius: 2.0}
    obstacles:
      - {center: [7.104, 39.041, 18.29], radius: 3.7}
      - {center: [9.002, 37.811, 13.831], radius: 3.7}
      - {center: [10.9, 36.582, 9.371], radius: 3.7}
      - {center: [12.797, 35.352, 4.912], radius: 3.7}
      - {center: [14.695, 34.123, 0.452], radius: 3.7}
      - {center: [7.971, 34.401, 19.938], radius: 3.7}
      - {center: [9.869, 33.171, 15.479], radius: 3.7}
      - {center: [11.767, 31.942, 11.019], radius: 3.7}
      - {center: [13.664, 30.712, 6.56], radius: 3.7}
      - {center: [15.562, 29.483, 2.1], radius: 3.7}
      - {center: [8.839, 29.761, 21.587], radius: 3.7}
      - {center: [10.736, 28.531, 17.127], radius: 3.7}
      - {center: [14.532, 26.072, 8.208], radius: 3.7}
      - {center: [16.429, 24.843, 3.749], radius: 3.7}
      - {center: [9.706, 25.121, 23.235], radius: 3.7}
      - {center: [17.297, 20.203, 5.397], radius: 3.7}
      - {center: [19.194, 18.973, 0.938], radius: 3.7}
      - {center: [10.573, 20.48, 24.883], radius: 3.7}
      - {center: [16.266, 16.792, 11.505], radius: 3.7}
      - {center: [18.164, 15.562, 7.045], radius: 3.7}
      - {center: [20.061, 14.333, 2.586], radius: 3.7}
      - {center: [11.44, 15.84, 26.532], radius: 3.7}
      - {center: [13.338, 14.611, 22.072], radius: 3.7}
      - {center: [15.236, 13.381, 17.613], radius: 3.7}
      - {center: [17.133, 12.152, 13.153], radius: 3.7}
      - {center: [19.031, 10.922, 8.694], radius: 3.7}
      - {center: [20.929, 9.693, 4.234], radius: 3.7}
      - {center: [12.308, 11.2, 28.18], radius: 3.7}
      - {center: [14.205, 9.971, 23.721], radius: 3.7}
      - {center: [16.103, 8.741, 19.261], radius: 3.7}
      - {center: [18.001, 7.512, 14.802], radius: 3.7}
      - {center: [19.898, 6.282, 10.342], radius: 3.7}
      - {center: [21.796, 5.053, 5.883], radius: 3.7}
      - {center: [23.694, 3.823, 1.423], radius: 3.7}
      - {center: [18.009, 42.399, 22.005], radius: 3.7}
      - {center: [19.907, 41.169, 17.545], radius: 3.7}
      - {center: [21.805, 39.94, 13.086], radius: 3.7}
      - {center: [23.702, 38.71, 8.626], radius: 3.7}
      - {center: [25.6, 37.481, 4.167], radius: 3.7}
      - {center: [18.877, 37.759, 23.653], radius: 3.7}
      - {center: [20.774, 36.529, 19.194], radius: 3.7}
      - {center: [22.672, 35.3, 14.734], radius: 3.7}
      - {center: [24.57, 34.07, 10.275], radius: 3.7}
      - {center: [26.467, 32.841, 5.815], radius: 3.7}
      - {center: [28.365, 31.611, 1.356], radius: 3.7}
      - {center: [19.744, 33.119, 25.301], radius: 3.7}
      - {center: [21.642, 31.889, 20.842], radius: 3.7}
      - {center: [23.539, 30.66, 16.382], radius: 3.7}
      - {center: [25.437, 29.43, 11.923], radius: 3.7}
      - {center: [20.611, 28.478, 26.95], radius: 3.7}
      - {center: [22.509, 27.249, 22.49], radius: 3.7}
      - {center: [24.407, 26.019, 18.031], radius: 3.7}
      - {center: [31.997, 21.101, 0.193], radius: 3.7}
      - {center: [21.478, 23.838, 28.598], radius: 3.7}
      - {center: [23.376, 22.609, 24.139], radius: 3.7}
      - {center: [25.274, 21.379, 19.679], radius: 3.7}
      - {center: [27.171, 20.15, 15.22], radius: 3.7}
      - {center: [30.967, 17.691, 6.301], radius: 3.7}
      - {center: [32.864, 16.461, 1.841], radius: 3.7}
      - {center: [22.346, 19.198, 30.247], radius: 3.7}
      - {center: [24.243, 17.969, 25.787], radius: 3.7}
      - {center: [26.141, 16.739, 21.328], radius: 3.7}
      - {center: [28.039, 15.51, 16.868], radius: 3.7}
      - {center: [29.936, 14.28, 12.408], radius: 3.7}
      - {center: [31.834, 13.051, 7.949], radius: 3.7}
      - {center: [33.732, 11.821, 3.489], radius: 3.7}
      - {center: [23.213, 14.558, 31.895], radius: 3.7}
      - {center: [25.111, 13.328, 27.435], radius: 3.7}
      - {center: [27.008, 12.099, 22.976], radius: 3.7}
      - {center: [28.906, 10.869, 18.516], radius: 3.7}
      - {center: [30.804, 9.64, 14.057], radius: 3.7}
      - {center: [32.701, 8.41, 9.597], radius: 3.7}
      - {center: [34.599, 7.181, 5.138], radius: 3.7}
    oracle: {waypoints: [[5.599, 18.415, 6.518], [12.75, 23.25, 13.75], [20.75, 23.25, 13.75], [24.25, 23.25, 10.25], [27.25, 23.25, 9.75], [29.75, 24.75, 11.25], [37.89, 28.357, 17.518]], planned_length: 41.4195, driven_length: 40.8624, optimal_time: 13.6208, step_limit: 82, oracle_steps: 60, min_clearance: 2.1155, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5044, average_visibility: 6.5453, dispersion: 2.6307, characteristic_dimension: 8.3684, tortuosity: 1.1657, trap_depth: 0.0267, score: 0.3115}
  - name: offset_walls3d-medium-048
    dim: 3
    family: offset_walls3d
    tier: medium
    step_limit: 72
    start: {position: [7.813, 30.751, 38.946], heading: 0.364, pitch: 0.0}
    target: {center: [40.94, 43.381, 40.028], radius: 2.0}
    obstacles:
      - {center: [13.532, 46.973, 46.559], radius: 3.7}
      - {center: [12.793, 49.285, 42.187], radius: 3.7}
      - {center: [15.898, 40.601, 48.508], radius: 3.7}
      - {center: [13.682, 47.536, 35.394], radius: 3.7}
      - {center: [12.943, 49.848, 31.022], radius: 3.7}
      - {center: [17.525, 36.541, 46.086], radius: 3.7}
      - {center: [15.309, 43.476, 32.972], radius: 3.7}
      - {center: [14.57, 45.788, 28.6], radius: 3.7}
      - {center: [19.891, 30.169, 48.035], radius: 3.7}
      - {center: [19.152, 32.481, 43.664], radius: 3.7}
      - {center: [16.936, 39.416, 30.549], radius: 3.7}
      - {center: [16.197, 41.728, 26.178], radius: 3.7}
      - {center: [22.257, 23.797, 49.985], radius: 3.7}
      - {center: [21.518, 26.109, 45.613], radius: 3.7}
      - {center: [20.779, 28.42, 41.242], radius: 3.7}
      - {center: [20.041, 30.732, 36.87], radius: 3.7}
      - {center: [19.302, 33.044, 32.499], radius: 3.7}
      - {center: [18.563, 35.356, 28.127], radius: 3.7}
      - {center: [17.824, 37.668, 23.756], radius: 3.7}
      - {center: [23.884, 19.737, 47.562], radius: 3.7}
      - {center: [23.145, 22.048, 43.191], radius: 3.7}
      - {center: [22.406, 24.36, 38.82], radius: 3.7}
      - {center: [21.668, 26.672, 34.448], radius: 3.7}
      - {center: [20.929, 28.984, 30.077], radius: 3.7}
      - {center: [20.19, 31.296, 25.705], radius: 3.7}
      - {center: [19.451, 33.607, 21.334], radius: 3.7}
      - {center: [25.511, 15.676, 45.14], radius: 3.7}
      - {center: [24.772, 17.988, 40.769], radius: 3.7}
      - {center: [24.034, 20.3, 36.397], radius: 3.7}
      - {center: [23.295, 22.612, 32.026], radius: 3.7}
      - {center: [22.556, 24.924, 27.654], radius: 3.7}
      - {center: [21.817, 27.235, 23.283], radius: 3.7}
      - {center: [21.079, 29.547, 18.911], radius: 3.7}
      - {center: [27.105, 44.874, 48.874], radius: 3.7}
      - {center: [26.366, 47.186, 44.503], radius: 3.7}
      - {center: [25.628, 49.498, 40.131], radius: 3.7}
      - {center: [28.732, 40.814, 46.452], radius: 3.7}
      - {center: [27.994, 43.126, 42.08], radius: 3.7}
      - {center: [27.255, 45.438, 37.709], radius: 3.7}
      - {center: [26.516, 47.749, 33.337], radius: 3.7}
      - {center: [31.098, 34.442, 48.401], radius: 3.7}
      - {center: [28.882, 41.377, 35.287], radius: 3.7}
      - {center: [28.143, 43.689, 30.915], radius: 3.7}
      - {center: [27.405, 46.001, 26.544], radius: 3.7}
      - {center: [32.725, 30.382, 45.979], radius: 3.7}
      - {center: [30.509, 37.317, 32.865], radius: 3.7}
      - {center: [29.77, 39.629, 28.493], radius: 3.7}
      - {center: [29.032, 41.941, 24.122], radius: 3.7}
      - {center: [35.091, 24.01, 47.928], radius: 3.7}
      - {center: [34.353, 26.322, 43.557], radius: 3.7}
      - {center: [32.136, 33.257, 30.442], radius: 3.7}
      - {center: [31.398, 35.569, 26.071], radius: 3.7}
      - {center: [30.659, 37.881, 21.699], radius: 3.7}
      - {center: [36.718, 19.95, 45.506], radius: 3.7}
      - {center: [35.98, 22.261, 41.135], radius: 3.7}
      - {center: [35.241, 24.573, 36.763], radius: 3.7}
      - {center: [34.502, 26.885, 32.392], radius: 3.7}
      - {center: [33.764, 29.197, 28.02], radius: 3.7}
      - {center: [33.025, 31.509, 23.649], radius: 3.7}
      - {center: [32.286, 33.82, 19.277], radius: 3.7}
    oracle: {waypoints: [[7.813, 30.751, 38.946], [18.25, 36.75, 38.75], [30.25, 37.25, 40.25], [40.94, 43.381, 40.028]], planned_length: 36.4689, driven_length: 35.7106, optimal_time: 11.9035, step_limit: 72, oracle_steps: 38, min_clearance: 2.6906, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.613, average_visibility: 6.5068, dispersion: 2.2177, characteristic_dimension: 8.0896, tortuosity: 1.0282, trap_depth: 0.0206, score: 0.2855}
  - name: offset_walls3d-medium-049
    dim: 3
    family: offset_walls3d
    tier: medium
    step_limit: 65
    start: {position: [38.02, 33.619, 26.4], heading: -2.612, pitch: 0.0}
    target: {center: [7.122, 24.944, 22.421], radius: 2.0}
    obstacles:
      - {center: [35.782, 11.382, 21.209], radius: 3.7}
      - {center: [34.987, 15.478, 18.454], radius: 3.7}
      - {center: [34.191, 19.574, 15.698], radius: 3.7}
      - {center: [33.396, 23.67, 12.943], radius: 3.7}
      - {center: [32.601, 27.766, 10.188], radius: 3.7}
      - {center: [31.806, 31.862, 7.433], radius: 3.7}
      - {center: [31.011, 35.958, 4.678], radius: 3.7}
      - {center: [34.539, 13.917, 25.336], radius: 3.7}
      - {center: [33.744, 18.013, 22.58], radius: 3.7}
      - {center: [32.153, 26.205, 17.07], radius: 3.7}
      - {center: [31.358, 30.301, 14.315], radius: 3.7}
      - {center: [30.563, 34.397, 11.56], radius: 3.7}
      - {center: [29.768, 38.493, 8.805], radius: 3.7}
      - {center: [33.296, 16.451, 29.462], radius: 3.7}
      - {center: [30.115, 32.835, 18.442], radius: 3.7}
      - {center: [29.32, 36.931, 15.687], radius: 3.7}
      - {center: [28.525, 41.027, 12.932], radius: 3.7}
      - {center: [32.053, 18.986, 33.589], radius: 3.7}
      - {center: [31.258, 23.082, 30.834], radius: 3.7}
      - {center: [28.872, 35.37, 22.569], radius: 3.7}
      - {center: [28.077, 39.466, 19.814], radius: 3.7}
      - {center: [27.282, 43.562, 17.059], radius: 3.7}
      - {center: [30.81, 21.52, 37.716], radius: 3.7}
      - {center: [30.015, 25.616, 34.961], radius: 3.7}
      - {center: [29.22, 29.712, 32.206], radius: 3.7}
      - {center: [28.425, 33.808, 29.451], radius: 3.7}
      - {center: [27.629, 37.905, 26.696], radius: 3.7}
      - {center: [26.834, 42.001, 23.941], radius: 3.7}
      - {center: [26.039, 46.097, 21.186], radius: 3.7}
      - {center: [29.567, 24.055, 41.843], radius: 3.7}
      - {center: [28.772, 28.151, 39.088], radius: 3.7}
      - {center: [27.977, 32.247, 36.333], radius: 3.7}
      - {center: [27.182, 36.343, 33.578], radius: 3.7}
      - {center: [26.386, 40.439, 30.823], radius: 3.7}
      - {center: [25.591, 44.535, 28.068], radius: 3.7}
      - {center: [24.796, 48.631, 25.313], radius: 3.7}
      - {center: [28.324, 26.59, 45.97], radius: 3.7}
      - {center: [27.529, 30.686, 43.215], radius: 3.7}
      - {center: [26.734, 34.782, 40.46], radius: 3.7}
      - {center: [25.939, 38.878, 37.705], radius: 3.7}
      - {center: [25.143, 42.974, 34.95], radius: 3.7}
      - {center: [24.348, 47.07, 32.195], radius: 3.7}
      - {center: [24.316, 8.163, 19.732], radius: 3.7}
      - {center: [23.521, 12.259, 16.977], radius: 3.7}
      - {center: [22.726, 16.355, 14.222], radius: 3.7}
      - {center: [21.931, 20.451, 11.467], radius: 3.7}
      - {center: [21.135, 24.547, 8.712], radius: 3.7}
      - {center: [20.34, 28.643, 5.957], radius: 3.7}
      - {center: [19.545, 32.739, 3.202], radius: 3.7}
      - {center: [23.073, 10.698, 23.859], radius: 3.7}
      - {center: [22.278, 14.794, 21.104], radius: 3.7}
      - {center: [21.483, 18.89, 18.349], radius: 3.7}
      - {center: [20.688, 22.986, 15.594], radius: 3.7}
      - {center: [19.893, 27.082, 12.839], radius: 3.7}
      - {center: [19.097, 31.178, 10.084], radius: 3.7}
      - {center: [18.302, 35.274, 7.329], radius: 3.7}
      - {center: [21.83, 13.233, 27.986], radius: 3.7}
      - {center: [21.035, 17.329, 25.231], radius: 3.7}
      - {center: [20.24, 21.425, 22.476], radius: 3.7}
      - {center: [19.445, 25.521, 19.721], radius: 3.7}
      - {center: [18.65, 29.617, 16.966], radius: 3.7}
      - {center: [17.854, 33.713, 14.211], radius: 3.7}
      - {center: [17.059, 37.809, 11.456], radius: 3.7}
      - {center: [20.587, 15.767, 32.113], radius: 3.7}
      - {center: [19.792, 19.863, 29.358], radius: 3.7}
      - {center: [18.997, 23.959, 26.603], radius: 3.7}
      - {center: [16.612, 36.247, 18.338], radius: 3.7}
      - {center: [15.816, 40.343, 15.583], radius: 3.7}
      - {center: [19.344, 18.302, 36.24], radius: 3.7}
      - {center: [18.549, 22.398, 33.485], radius: 3.7}
      - {center: [17.754, 26.494, 30.73], radius: 3.7}
      - {center: [14.573, 42.878, 19.709], radius: 3.7}
      - {center: [18.102, 20.836, 40.367], radius: 3.7}
      - {center: [17.306, 24.932, 37.612], radius: 3.7}
      - {center: [16.511, 29.028, 34.857], radius: 3.7}
      - {center: [15.716, 33.124, 32.102], radius: 3.7}
      - {center: [14.126, 41.316, 26.591], radius: 3.7}
      - {center: [13.33, 45.412, 23.836], radius: 3.7}
      - {center: [16.859, 23.371, 44.494], radius: 3.7}
      - {center: [16.063, 27.467, 41.739], radius: 3.7}
      - {center: [15.268, 31.563, 38.983], radius: 3.7}
      - {center: [14.473, 35.659, 36.228], radius: 3.7}
      - {center: [13.678, 39.755, 33.473], radius: 3.7}
      - {center: [12.883, 43.851, 30.718], radius: 3.7}
      - {center: [12.088, 47.947, 27.963], radius: 3.7}
    oracle: {waypoints: [[38.02, 33.619, 26.4], [30.25, 29.25, 24.25], [19.75, 29.75, 24.25], [19.25, 30.25, 23.75], [17.75, 30.25, 23.75], [7.122, 24.944, 22.421]], planned_length: 34.0006, driven_length: 32.0077, optimal_time: 10.6692, step_limit: 65, oracle_steps: 36, min_clearance: 2.4648, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.4945, average_visibility: 6.4762, dispersion: 2.599, characteristic_dimension: 8.4875, tortuosity: 1.0514, trap_depth: 0.0642, score: 0.2963}
