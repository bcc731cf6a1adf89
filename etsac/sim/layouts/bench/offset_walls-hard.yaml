layouts:
  - name: offset_walls-hard-000
    dim: 2
    family: offset_walls
    tier: hard
    step_limit: 129
    start: {position: [11.355, 20.045], heading: 0.493}
    target: {center: [44.388, 26.136], radius: 2.0}
    obstacles:
      - {center: [23.027, 16.179], radius: 3.0}
      - {center: [22.483, 19.129], radius: 3.0}
      - {center: [21.939, 22.079], radius: 3.0}
      - {center: [21.395, 25.03], radius: 3.0}
      - {center: [20.851, 27.98], radius: 3.0}
      - {center: [20.307, 30.93], radius: 3.0}
      - {center: [19.763, 33.88], radius: 3.0}
      - {center: [19.219, 36.831], radius: 3.0}
      - {center: [18.675, 39.781], radius: 3.0}
      - {center: [18.131, 42.731], radius: 3.0}
      - {center: [17.587, 45.681], radius: 3.0}
      - {center: [17.042, 48.632], radius: 3.0}
      - {center: [24.932, 5.853], radius: 3.0}
      - {center: [25.476, 2.903], radius: 3.0}
      - {center: [30.476, 41.957], radius: 3.0}
      - {center: [29.932, 44.908], radius: 3.0}
      - {center: [29.388, 47.858], radius: 3.0}
      - {center: [32.38, 31.631], radius: 3.0}
      - {center: [32.924, 28.681], radius: 3.0}
      - {center: [33.468, 25.731], radius: 3.0}
      - {center: [34.012, 22.781], radius: 3.0}
      - {center: [34.556, 19.83], radius: 3.0}
      - {center: [35.1, 16.88], radius: 3.0}
      - {center: [35.644, 13.93], radius: 3.0}
      - {center: [36.188, 10.98], radius: 3.0}
      - {center: [36.733, 8.029], radius: 3.0}
      - {center: [37.277, 5.079], radius: 3.0}
      - {center: [37.821, 2.129], radius: 3.0}
    oracle: {waypoints: [[11.355, 20.045], [20.125, 11.875], [22.375, 11.125], [24.375, 11.125], [26.375, 12.375], [28.125, 14.375], [27.375, 31.625], [27.375, 33.125], [28.625, 35.125], [30.375, 36.375], [32.375, 36.875], [34.875, 36.125], [37.625, 33.625], [44.388, 26.136]], planned_length: 63.1279, driven_length: 64.4794, optimal_time: 21.4931, step_limit: 129, oracle_steps: 68, min_clearance: 1.7741, buffer: 0.5}
    metrics: {closest_obstacle: 2.0005, average_visibility: 5.7859, dispersion: 3.5039, characteristic_dimension: 4.6365, tortuosity: 1.8794, score: 0.5679}
  - name: offset_walls-hard-001
    dim: 2
    family: offset_walls
    tier: hard
    step_limit: 92
    start: {position: [5.3, 36.211], heading: -0.269}
    target: {center: [33.367, 20.724], radius: 2.0}
    obstacles:
      - {center: [11.951, 32.059], radius: 3.0}
      - {center: [13.4, 34.686], radius: 3.0}
      - {center: [14.849, 37.313], radius: 3.0}
      - {center: [16.298, 39.939], radius: 3.0}
      - {center: [17.748, 42.566], radius: 3.0}
      - {center: [19.197, 45.193], radius: 3.0}
      - {center: [20.646, 47.819], radius: 3.0}
      - {center: [6.395, 21.99], radius: 3.0}
      - {center: [4.945, 19.364], radius: 3.0}
      - {center: [3.496, 16.737], radius: 3.0}
      - {center: [2.047, 14.11], radius: 3.0}
      - {center: [0.598, 11.483], radius: 3.0}
      - {center: [30.534, 37.795], radius: 3.0}
      - {center: [31.983, 40.422], radius: 3.0}
      - {center: [33.433, 43.048], radius: 3.0}
      - {center: [34.882, 45.675], radius: 3.0}
      - {center: [36.331, 48.302], radius: 3.0}
      - {center: [24.978, 27.726], radius: 3.0}
      - {center: [23.529, 25.099], radius: 3.0}
      - {center: [22.08, 22.473], radius: 3.0}
      - {center: [20.63, 19.846], radius: 3.0}
      - {center: [19.181, 17.219], radius: 3.0}
      - {center: [17.732, 14.593], radius: 3.0}
      - {center: [16.282, 11.966], radius: 3.0}
      - {center: [14.833, 9.339], radius: 3.0}
      - {center: [13.384, 6.713], radius: 3.0}
      - {center: [11.934, 4.086], radius: 3.0}
      - {center: [10.485, 1.459], radius: 3.0}
    oracle: {waypoints: [[5.3, 36.211], [6.875, 29.625], [8.625, 27.375], [11.375, 26.375], [16.375, 27.125], [22.125, 32.625], [24.625, 33.375], [26.875, 33.125], [28.375, 32.125], [33.375, 27.125], [33.367, 20.724]], planned_length: 45.7099, driven_length: 45.7893, optimal_time: 15.2631, step_limit: 92, oracle_steps: 49, min_clearance: 2.3045, buffer: 1.0}
    metrics: {closest_obstacle: 2.5011, average_visibility: 6.1381, dispersion: 3.8043, characteristic_dimension: 5.567, tortuosity: 1.4259, score: 0.4964}
  - name: offset_walls-hard-002
    dim: 2
    family: offset_walls
    tier: hard
    step_limit: 92
    start: {position: [39.901, 20.538], heading: -3.065}
    target: {center: [7.195, 19.646], radius: 2.0}
    obstacles:
      - {center: [32.172, 21.142], radius: 3.0}
      - {center: [32.254, 18.143], radius: 3.0}
      - {center: [32.336, 15.144], radius: 3.0}
      - {center: [32.417, 12.145], radius: 3.0}
      - {center: [32.499, 9.146], radius: 3.0}
      - {center: [32.581, 6.147], radius: 3.0}
      - {center: [32.663, 3.148], radius: 3.0}
      - {center: [32.745, 0.15], radius: 3.0}
      - {center: [31.858, 32.638], radius: 3.0}
      - {center: [31.777, 35.636], radius: 3.0}
      - {center: [31.695, 38.635], radius: 3.0}
      - {center: [31.613, 41.634], radius: 3.0}
      - {center: [31.531, 44.633], radius: 3.0}
      - {center: [31.449, 47.632], radius: 3.0}
      - {center: [19.059, 6.779], radius: 3.0}
      - {center: [19.14, 3.78], radius: 3.0}
      - {center: [19.222, 0.781], radius: 3.0}
      - {center: [18.745, 18.275], radius: 3.0}
      - {center: [18.663, 21.274], radius: 3.0}
      - {center: [18.582, 24.272], radius: 3.0}
      - {center: [18.5, 27.271], radius: 3.0}
      - {center: [18.418, 30.27], radius: 3.0}
      - {center: [18.336, 33.269], radius: 3.0}
      - {center: [18.254, 36.268], radius: 3.0}
      - {center: [18.173, 39.267], radius: 3.0}
      - {center: [18.091, 42.266], radius: 3.0}
      - {center: [18.009, 45.265], radius: 3.0}
      - {center: [17.927, 48.263], radius: 3.0}
    oracle: {waypoints: [[39.901, 20.538], [35.625, 25.625], [33.625, 26.625], [31.875, 26.875], [29.375, 26.125], [24.375, 21.125], [24.375, 17.375], [23.375, 15.125], [21.625, 13.375], [19.125, 12.625], [16.875, 12.875], [14.625, 14.375], [7.195, 19.646]], planned_length: 45.7054, driven_length: 45.9148, optimal_time: 15.3049, step_limit: 92, oracle_steps: 49, min_clearance: 2.0042, buffer: 1.0}
    metrics: {closest_obstacle: 2.5017, average_visibility: 6.106, dispersion: 3.4891, characteristic_dimension: 5.5043, tortuosity: 1.3969, score: 0.4876}
  - name: offset_walls-hard-003
    dim: 2
    family: offset_walls
    tier: hard
    step_limit: 59
    start: {position: [15.107, 5.253], heading: 1.491}
    target: {center: [12.741, 35.643], radius: 2.0}
    obstacles:
      - {center: [7.469, 11.6], radius: 3.0}
      - {center: [4.478, 11.367], radius: 3.0}
      - {center: [1.488, 11.134], radius: 3.0}
      - {center: [22.424, 12.764], radius: 3.0}
      - {center: [25.415, 12.997], radius: 3.0}
      - {center: [28.406, 13.229], radius: 3.0}
      - {center: [31.397, 13.462], radius: 3.0}
      - {center: [34.388, 13.695], radius: 3.0}
      - {center: [37.379, 13.928], radius: 3.0}
      - {center: [40.37, 14.161], radius: 3.0}
      - {center: [43.361, 14.393], radius: 3.0}
      - {center: [46.352, 14.626], radius: 3.0}
      - {center: [49.343, 14.859], radius: 3.0}
      - {center: [6.305, 26.555], radius: 3.0}
      - {center: [3.315, 26.322], radius: 3.0}
      - {center: [0.324, 26.089], radius: 3.0}
      - {center: [21.26, 27.719], radius: 3.0}
      - {center: [24.251, 27.951], radius: 3.0}
      - {center: [27.242, 28.184], radius: 3.0}
      - {center: [30.233, 28.417], radius: 3.0}
      - {center: [33.224, 28.65], radius: 3.0}
      - {center: [36.215, 28.883], radius: 3.0}
      - {center: [39.206, 29.115], radius: 3.0}
      - {center: [42.197, 29.348], radius: 3.0}
      - {center: [45.188, 29.581], radius: 3.0}
      - {center: [48.179, 29.814], radius: 3.0}
    oracle: {waypoints: [[15.107, 5.253], [12.741, 35.643]], planned_length: 30.482, driven_length: 29.4754, optimal_time: 9.8251, step_limit: 59, oracle_steps: 30, min_clearance: 4.0481, buffer: 1.0}
    metrics: {closest_obstacle: 4.1223, average_visibility: 6.7291, dispersion: 3.4472, characteristic_dimension: 9.0695, tortuosity: 1.0, score: 0.2882}
  - name: offset_walls-hard-004
    dim: 2
    family: offset_walls
    tier: hard
    step_limit: 94
    start: {position: [12.378, 10.706], heading: 1.44}
    target: {center: [24.055, 40.946], radius: 2.0}
    obstacles:
      - {center: [17.588, 18.351], radius: 3.0}
      - {center: [14.789, 19.431], radius: 3.0}
      - {center: [11.991, 20.512], radius: 3.0}
      - {center: [9.192, 21.592], radius: 3.0}
      - {center: [6.393, 22.673], radius: 3.0}
      - {center: [3.595, 23.754], radius: 3.0}
      - {center: [0.796, 24.834], radius: 3.0}
      - {center: [28.316, 14.208], radius: 3.0}
      - {center: [31.114, 13.127], radius: 3.0}
      - {center: [33.913, 12.047], radius: 3.0}
      - {center: [36.712, 10.966], radius: 3.0}
      - {center: [39.51, 9.885], radius: 3.0}
      - {center: [42.309, 8.805], radius: 3.0}
      - {center: [45.107, 7.724], radius: 3.0}
      - {center: [47.906, 6.644], radius: 3.0}
      - {center: [9.39, 35.987], radius: 3.0}
      - {center: [6.592, 37.068], radius: 3.0}
      - {center: [3.793, 38.149], radius: 3.0}
      - {center: [0.995, 39.229], radius: 3.0}
      - {center: [20.118, 31.845], radius: 3.0}
      - {center: [22.917, 30.764], radius: 3.0}
      - {center: [25.716, 29.684], radius: 3.0}
      - {center: [28.514, 28.603], radius: 3.0}
      - {center: [31.313, 27.522], radius: 3.0}
      - {center: [34.112, 26.442], radius: 3.0}
      - {center: [36.91, 25.361], radius: 3.0}
      - {center: [39.709, 24.28], radius: 3.0}
      - {center: [42.507, 23.2], radius: 3.0}
      - {center: [45.306, 22.119], radius: 3.0}
      - {center: [48.105, 21.038], radius: 3.0}
    oracle: {waypoints: [[12.378, 10.706], [20.375, 13.375], [22.875, 15.625], [23.125, 18.375], [22.875, 21.125], [15.625, 28.375], [14.625, 30.625], [14.375, 31.875], [15.125, 34.625], [21.125, 40.875], [24.055, 40.946]], planned_length: 45.7519, driven_length: 46.5507, optimal_time: 15.5169, step_limit: 94, oracle_steps: 50, min_clearance: 2.2053, buffer: 1.0}
    metrics: {closest_obstacle: 2.5131, average_visibility: 6.1529, dispersion: 3.6, characteristic_dimension: 5.5033, tortuosity: 1.4114, score: 0.4901}
  - name: offset_walls-hard-005
    dim: 2
    family: offset_walls
    tier: hard
    step_limit: 61
    start: {position: [12.568, 29.195], heading: -0.159}
    target: {center: [42.556, 39.04], radius: 2.0}
    obstacles:
      - {center: [16.258, 38.189], radius: 3.0}
      - {center: [15.322, 41.04], radius: 3.0}
      - {center: [14.387, 43.89], radius: 3.0}
      - {center: [13.451, 46.74], radius: 3.0}
      - {center: [12.515, 49.591], radius: 3.0}
      - {center: [20.937, 23.938], radius: 3.0}
      - {center: [21.873, 21.087], radius: 3.0}
      - {center: [22.809, 18.237], radius: 3.0}
      - {center: [23.745, 15.387], radius: 3.0}
      - {center: [24.68, 12.537], radius: 3.0}
      - {center: [25.616, 9.686], radius: 3.0}
      - {center: [26.552, 6.836], radius: 3.0}
      - {center: [27.488, 3.986], radius: 3.0}
      - {center: [28.424, 1.135], radius: 3.0}
      - {center: [30.51, 42.868], radius: 3.0}
      - {center: [29.574, 45.719], radius: 3.0}
      - {center: [28.638, 48.569], radius: 3.0}
      - {center: [35.189, 28.617], radius: 3.0}
      - {center: [36.125, 25.766], radius: 3.0}
      - {center: [37.06, 22.916], radius: 3.0}
      - {center: [37.996, 20.066], radius: 3.0}
      - {center: [38.932, 17.215], radius: 3.0}
      - {center: [39.868, 14.365], radius: 3.0}
      - {center: [40.804, 11.515], radius: 3.0}
      - {center: [41.739, 8.665], radius: 3.0}
      - {center: [42.675, 5.814], radius: 3.0}
      - {center: [43.611, 2.964], radius: 3.0}
      - {center: [44.547, 0.114], radius: 3.0}
    oracle: {waypoints: [[12.568, 29.195], [42.556, 39.04]], planned_length: 31.5627, driven_length: 30.1503, optimal_time: 10.0501, step_limit: 61, oracle_steps: 31, min_clearance: 4.1408, buffer: 1.0}
    metrics: {closest_obstacle: 4.3946, average_visibility: 6.7522, dispersion: 3.1719, characteristic_dimension: 9.066, tortuosity: 1.0, score: 0.2708}
  - name: offset_walls-hard-006
    dim: 2
    family: offset_walls
    tier: hard
    step_limit: 121
    start: {position: [5.725, 7.971], heading: 1.198}
    target: {center: [23.428, 35.89], radius: 2.0}
    obstacles:
      - {center: [0.0, 25.972], radius: 3.0}
      - {center: [8.867, 20.349], radius: 3.0}
      - {center: [11.401, 18.743], radius: 3.0}
      - {center: [13.935, 17.136], radius: 3.0}
      - {center: [16.468, 15.53], radius: 3.0}
      - {center: [19.002, 13.923], radius: 3.0}
      - {center: [21.535, 12.317], radius: 3.0}
      - {center: [24.069, 10.71], radius: 3.0}
      - {center: [26.602, 9.103], radius: 3.0}
      - {center: [29.136, 7.497], radius: 3.0}
      - {center: [31.67, 5.89], radius: 3.0}
      - {center: [34.203, 4.284], radius: 3.0}
      - {center: [36.737, 2.677], radius: 3.0}
      - {center: [39.27, 1.071], radius: 3.0}
      - {center: [24.872, 24.41], radius: 3.0}
      - {center: [22.339, 26.016], radius: 3.0}
      - {center: [19.805, 27.623], radius: 3.0}
      - {center: [17.272, 29.229], radius: 3.0}
      - {center: [14.738, 30.836], radius: 3.0}
      - {center: [12.204, 32.443], radius: 3.0}
      - {center: [9.671, 34.049], radius: 3.0}
      - {center: [7.137, 35.656], radius: 3.0}
      - {center: [4.604, 37.262], radius: 3.0}
      - {center: [2.07, 38.869], radius: 3.0}
      - {center: [33.74, 18.787], radius: 3.0}
      - {center: [36.273, 17.18], radius: 3.0}
      - {center: [38.807, 15.574], radius: 3.0}
      - {center: [41.34, 13.967], radius: 3.0}
      - {center: [43.874, 12.36], radius: 3.0}
      - {center: [46.408, 10.754], radius: 3.0}
      - {center: [48.941, 9.147], radius: 3.0}
    oracle: {waypoints: [[5.725, 7.971], [3.625, 20.625], [4.375, 22.875], [6.625, 25.375], [12.875, 25.375], [23.625, 19.375], [26.125, 19.375], [28.375, 20.625], [29.875, 22.875], [29.875, 25.875], [28.625, 27.875], [23.428, 35.89]], planned_length: 59.8123, driven_length: 60.2523, optimal_time: 20.0841, step_limit: 121, oracle_steps: 62, min_clearance: 1.8394, buffer: 0.5}
    metrics: {closest_obstacle: 2.0037, average_visibility: 5.6509, dispersion: 3.8174, characteristic_dimension: 4.6217, tortuosity: 1.8093, score: 0.5756}
  - name: offset_walls-hard-007
    dim: 2
    family: offset_walls
    tier: hard
    step_limit: 97
    start: {position: [38.242, 10.634], heading: -3.008}
    target: {center: [5.435, 7.591], radius: 2.0}
    obstacles:
      - {center: [25.908, 15.782], radius: 3.0}
      - {center: [26.185, 12.795], radius: 3.0}
      - {center: [26.462, 9.808], radius: 3.0}
      - {center: [26.739, 6.821], radius: 3.0}
      - {center: [27.016, 3.833], radius: 3.0}
      - {center: [27.293, 0.846], radius: 3.0}
      - {center: [24.938, 26.237], radius: 3.0}
      - {center: [24.661, 29.224], radius: 3.0}
      - {center: [24.384, 32.212], radius: 3.0}
      - {center: [24.106, 35.199], radius: 3.0}
      - {center: [23.829, 38.186], radius: 3.0}
      - {center: [23.552, 41.173], radius: 3.0}
      - {center: [23.275, 44.16], radius: 3.0}
      - {center: [22.998, 47.148], radius: 3.0}
      - {center: [15.32, 0.0], radius: 3.0}
      - {center: [14.35, 10.455], radius: 3.0}
      - {center: [14.073, 13.442], radius: 3.0}
      - {center: [13.796, 16.429], radius: 3.0}
      - {center: [13.519, 19.417], radius: 3.0}
      - {center: [13.242, 22.404], radius: 3.0}
      - {center: [12.965, 25.391], radius: 3.0}
      - {center: [12.688, 28.378], radius: 3.0}
      - {center: [12.411, 31.365], radius: 3.0}
      - {center: [12.133, 34.353], radius: 3.0}
      - {center: [11.856, 37.34], radius: 3.0}
      - {center: [11.579, 40.327], radius: 3.0}
      - {center: [11.302, 43.314], radius: 3.0}
      - {center: [11.025, 46.301], radius: 3.0}
      - {center: [10.748, 49.288], radius: 3.0}
    oracle: {waypoints: [[38.242, 10.634], [28.375, 20.375], [26.125, 20.875], [24.125, 20.625], [22.625, 19.625], [19.375, 16.125], [19.375, 9.125], [18.375, 7.375], [17.125, 6.125], [15.125, 5.375], [13.125, 5.375], [5.435, 7.591]], planned_length: 47.687, driven_length: 48.1907, optimal_time: 16.0636, step_limit: 97, oracle_steps: 51, min_clearance: 1.6752, buffer: 0.5}
    metrics: {closest_obstacle: 2.0025, average_visibility: 5.8633, dispersion: 3.7917, characteristic_dimension: 4.5341, tortuosity: 1.4473, score: 0.5429}
  - name: offset_walls-hard-008
    dim: 2
    family: offset_walls
    tier: hard
    step_limit: 91
    start: {position: [36.532, 31.272], heading: 2.678}
    target: {center: [6.591, 40.967], radius: 2.0}
    obstacles:
      - {center: [24.6, 21.748], radius: 3.0}
      - {center: [23.676, 18.894], radius: 3.0}
      - {center: [22.752, 16.04], radius: 3.0}
      - {center: [21.827, 13.186], radius: 3.0}
      - {center: [20.903, 10.332], radius: 3.0}
      - {center: [19.979, 7.478], radius: 3.0}
      - {center: [19.055, 4.624], radius: 3.0}
      - {center: [18.131, 1.77], radius: 3.0}
      - {center: [28.143, 32.689], radius: 3.0}
      - {center: [29.067, 35.543], radius: 3.0}
      - {center: [29.991, 38.397], radius: 3.0}
      - {center: [30.916, 41.251], radius: 3.0}
      - {center: [31.84, 44.105], radius: 3.0}
      - {center: [32.764, 46.959], radius: 3.0}
      - {center: [33.688, 49.813], radius: 3.0}
      - {center: [16.016, 39.059], radius: 3.0}
      - {center: [15.091, 36.205], radius: 3.0}
      - {center: [14.167, 33.351], radius: 3.0}
      - {center: [13.243, 30.497], radius: 3.0}
      - {center: [12.319, 27.643], radius: 3.0}
      - {center: [11.395, 24.789], radius: 3.0}
      - {center: [10.47, 21.935], radius: 3.0}
      - {center: [9.546, 19.081], radius: 3.0}
      - {center: [8.622, 16.227], radius: 3.0}
      - {center: [7.698, 13.373], radius: 3.0}
      - {center: [6.773, 10.518], radius: 3.0}
      - {center: [5.849, 7.664], radius: 3.0}
      - {center: [4.925, 4.81], radius: 3.0}
      - {center: [4.001, 1.956], radius: 3.0}
      - {center: [19.559, 50.0], radius: 3.0}
    oracle: {waypoints: [[36.532, 31.272], [30.125, 27.375], [27.875, 27.125], [26.125, 27.375], [24.625, 28.375], [21.625, 31.625], [21.625, 40.125], [20.625, 42.375], [18.625, 44.125], [16.375, 44.625], [13.875, 44.375], [6.591, 40.967]], planned_length: 44.2354, driven_length: 45.377, optimal_time: 15.1257, step_limit: 91, oracle_steps: 48, min_clearance: 2.3995, buffer: 1.0}
    metrics: {closest_obstacle: 2.5016, average_visibility: 6.0778, dispersion: 3.7079, characteristic_dimension: 5.534, tortuosity: 1.4056, score: 0.4943}
  - name: offset_walls-hard-009
    dim: 2
    family: offset_walls
    tier: hard
    step_limit: 127
    start: {position: [34.168, 40.669], heading: -1.55}
    target: {center: [20.146, 11.761], radius: 2.0}
    obstacles:
      - {center: [45.24, 25.263], radius: 3.0}
      - {center: [47.94, 23.953], radius: 3.0}
      - {center: [35.793, 29.845], radius: 3.0}
      - {center: [33.094, 31.154], radius: 3.0}
      - {center: [30.395, 32.463], radius: 3.0}
      - {center: [27.695, 33.773], radius: 3.0}
      - {center: [24.996, 35.082], radius: 3.0}
      - {center: [22.297, 36.391], radius: 3.0}
      - {center: [19.598, 37.7], radius: 3.0}
      - {center: [16.898, 39.01], radius: 3.0}
      - {center: [14.199, 40.319], radius: 3.0}
      - {center: [11.5, 41.628], radius: 3.0}
      - {center: [8.801, 42.937], radius: 3.0}
      - {center: [6.101, 44.247], radius: 3.0}
      - {center: [3.402, 45.556], radius: 3.0}
      - {center: [0.703, 46.865], radius: 3.0}
      - {center: [18.41, 24.94], radius: 3.0}
      - {center: [21.109, 23.63], radius: 3.0}
      - {center: [23.808, 22.321], radius: 3.0}
      - {center: [26.507, 21.012], radius: 3.0}
      - {center: [29.206, 19.703], radius: 3.0}
      - {center: [31.906, 18.393], radius: 3.0}
      - {center: [34.605, 17.084], radius: 3.0}
      - {center: [37.304, 15.775], radius: 3.0}
      - {center: [40.003, 14.466], radius: 3.0}
      - {center: [42.703, 13.156], radius: 3.0}
      - {center: [45.402, 11.847], radius: 3.0}
      - {center: [48.101, 10.538], radius: 3.0}
      - {center: [8.962, 29.522], radius: 3.0}
      - {center: [6.263, 30.831], radius: 3.0}
      - {center: [3.564, 32.14], radius: 3.0}
      - {center: [0.864, 33.45], radius: 3.0}
    oracle: {waypoints: [[34.168, 40.669], [40.375, 32.125], [40.875, 30.375], [40.625, 27.875], [38.625, 25.375], [35.625, 24.625], [18.875, 30.125], [16.125, 29.625], [14.125, 27.875], [13.375, 25.875], [13.375, 23.625], [20.146, 11.761]], planned_length: 62.3157, driven_length: 63.1261, optimal_time: 21.042, step_limit: 127, oracle_steps: 65, min_clearance: 1.7702, buffer: 0.5}
    metrics: {closest_obstacle: 2.0043, average_visibility: 5.7459, dispersion: 3.5299, characteristic_dimension: 4.5138, tortuosity: 1.9395, score: 0.5751}
  - name: offset_walls-hard-010
    dim: 2
    family: offset_walls
    tier: hard
    step_limit: 92
    start: {position: [20.817, 38.47], heading: -1.801}
    target: {center: [18.58, 6.367], radius: 2.0}
    obstacles:
      - {center: [19.039, 28.998], radius: 3.0}
      - {center: [22.031, 28.79], radius: 3.0}
      - {center: [25.024, 28.581], radius: 3.0}
      - {center: [28.017, 28.372], radius: 3.0}
      - {center: [31.01, 28.164], radius: 3.0}
      - {center: [34.002, 27.955], radius: 3.0}
      - {center: [36.995, 27.747], radius: 3.0}
      - {center: [39.988, 27.538], radius: 3.0}
      - {center: [42.981, 27.33], radius: 3.0}
      - {center: [45.973, 27.121], radius: 3.0}
      - {center: [48.966, 26.913], radius: 3.0}
      - {center: [7.566, 29.797], radius: 3.0}
      - {center: [4.574, 30.006], radius: 3.0}
      - {center: [1.581, 30.214], radius: 3.0}
      - {center: [32.066, 14.558], radius: 3.0}
      - {center: [35.059, 14.349], radius: 3.0}
      - {center: [38.052, 14.141], radius: 3.0}
      - {center: [41.045, 13.932], radius: 3.0}
      - {center: [44.037, 13.723], radius: 3.0}
      - {center: [47.03, 13.515], radius: 3.0}
      - {center: [20.594, 15.357], radius: 3.0}
      - {center: [17.601, 15.565], radius: 3.0}
      - {center: [14.609, 15.774], radius: 3.0}
      - {center: [11.616, 15.983], radius: 3.0}
      - {center: [8.623, 16.191], radius: 3.0}
      - {center: [5.63, 16.4], radius: 3.0}
      - {center: [2.638, 16.608], radius: 3.0}
    oracle: {waypoints: [[20.817, 38.47], [14.375, 32.125], [13.375, 29.875], [13.625, 27.125], [14.625, 25.625], [19.375, 20.875], [22.125, 20.875], [23.875, 19.875], [25.375, 18.375], [26.125, 16.375], [26.125, 13.875], [24.625, 11.375], [18.58, 6.367]], planned_length: 45.0742, driven_length: 45.9468, optimal_time: 15.3156, step_limit: 92, oracle_steps: 48, min_clearance: 1.9473, buffer: 1.0}
    metrics: {closest_obstacle: 2.5009, average_visibility: 6.1009, dispersion: 3.6484, characteristic_dimension: 5.5268, tortuosity: 1.4007, score: 0.4918}
  - name: offset_walls-hard-011
    dim: 2
    family: offset_walls
    tier: hard
    step_limit: 69
    start: {position: [9.883, 30.268], heading: -0.761}
    target: {center: [43.24, 19.169], radius: 2.0}
    obstacles:
      - {center: [21.435, 33.578], radius: 3.0}
      - {center: [22.382, 36.425], radius: 3.0}
      - {center: [23.329, 39.271], radius: 3.0}
      - {center: [24.276, 42.118], radius: 3.0}
      - {center: [25.224, 44.964], radius: 3.0}
      - {center: [26.171, 47.811], radius: 3.0}
      - {center: [16.699, 19.345], radius: 3.0}
      - {center: [15.752, 16.499], radius: 3.0}
      - {center: [14.805, 13.652], radius: 3.0}
      - {center: [13.858, 10.806], radius: 3.0}
      - {center: [12.91, 7.959], radius: 3.0}
      - {center: [11.963, 5.113], radius: 3.0}
      - {center: [11.016, 2.266], radius: 3.0}
      - {center: [35.668, 28.842], radius: 3.0}
      - {center: [36.615, 31.689], radius: 3.0}
      - {center: [37.562, 34.536], radius: 3.0}
      - {center: [38.509, 37.382], radius: 3.0}
      - {center: [39.456, 40.229], radius: 3.0}
      - {center: [40.403, 43.075], radius: 3.0}
      - {center: [41.351, 45.922], radius: 3.0}
      - {center: [42.298, 48.768], radius: 3.0}
      - {center: [30.932, 14.61], radius: 3.0}
      - {center: [29.985, 11.763], radius: 3.0}
      - {center: [29.038, 8.917], radius: 3.0}
      - {center: [28.09, 6.07], radius: 3.0}
      - {center: [27.143, 3.223], radius: 3.0}
      - {center: [26.196, 0.377], radius: 3.0}
    oracle: {waypoints: [[9.883, 30.268], [43.24, 19.169]], planned_length: 35.155, driven_length: 34.211, optimal_time: 11.4037, step_limit: 69, oracle_steps: 35, min_clearance: 3.5566, buffer: 1.0}
    metrics: {closest_obstacle: 3.7877, average_visibility: 6.7579, dispersion: 2.8732, characteristic_dimension: 9.0578, tortuosity: 1.0, score: 0.2854}
  - name: offset_walls-hard-012
    dim: 2
    family: offset_walls
    tier: hard
    step_limit: 65
    start: {position: [7.241, 37.908], heading: -0.515}
    target: {center: [38.259, 24.325], radius: 2.0}
    obstacles:
      - {center: [18.59, 41.9], radius: 3.0}
      - {center: [19.794, 44.648], radius: 3.0}
      - {center: [20.997, 47.396], radius: 3.0}
      - {center: [12.573, 28.16], radius: 3.0}
      - {center: [11.37, 25.412], radius: 3.0}
      - {center: [10.166, 22.663], radius: 3.0}
      - {center: [8.963, 19.915], radius: 3.0}
      - {center: [7.76, 17.167], radius: 3.0}
      - {center: [6.556, 14.419], radius: 3.0}
      - {center: [5.353, 11.671], radius: 3.0}
      - {center: [4.149, 8.923], radius: 3.0}
      - {center: [2.946, 6.175], radius: 3.0}
      - {center: [1.742, 3.427], radius: 3.0}
      - {center: [0.539, 0.679], radius: 3.0}
      - {center: [32.331, 35.883], radius: 3.0}
      - {center: [33.534, 38.631], radius: 3.0}
      - {center: [34.737, 41.379], radius: 3.0}
      - {center: [35.941, 44.127], radius: 3.0}
      - {center: [37.144, 46.875], radius: 3.0}
      - {center: [38.348, 49.623], radius: 3.0}
      - {center: [26.313, 22.142], radius: 3.0}
      - {center: [25.11, 19.394], radius: 3.0}
      - {center: [23.907, 16.646], radius: 3.0}
      - {center: [22.703, 13.898], radius: 3.0}
      - {center: [21.5, 11.15], radius: 3.0}
      - {center: [20.296, 8.402], radius: 3.0}
      - {center: [19.093, 5.654], radius: 3.0}
      - {center: [17.889, 2.906], radius: 3.0}
      - {center: [16.686, 0.158], radius: 3.0}
    oracle: {waypoints: [[7.241, 37.908], [38.259, 24.325]], planned_length: 33.8617, driven_length: 32.4973, optimal_time: 10.8324, step_limit: 65, oracle_steps: 33, min_clearance: 3.8596, buffer: 1.0}
    metrics: {closest_obstacle: 3.791, average_visibility: 6.7474, dispersion: 2.9051, characteristic_dimension: 9.0072, tortuosity: 1.0, score: 0.2873}
  - name: offset_walls-hard-013
    dim: 2
    family: offset_walls
    tier: hard
    step_limit: 85
    start: {position: [8.964, 41.29], heading: -0.393}
    target: {center: [44.53, 39.804], radius: 2.0}
    obstacles:
      - {center: [21.084, 40.062], radius: 3.0}
      - {center: [21.209, 43.059], radius: 3.0}
      - {center: [21.335, 46.056], radius: 3.0}
      - {center: [21.46, 49.054], radius: 3.0}
      - {center: [20.604, 28.572], radius: 3.0}
      - {center: [20.479, 25.574], radius: 3.0}
      - {center: [20.354, 22.577], radius: 3.0}
      - {center: [20.228, 19.579], radius: 3.0}
      - {center: [20.103, 16.582], radius: 3.0}
      - {center: [19.978, 13.585], radius: 3.0}
      - {center: [19.853, 10.587], radius: 3.0}
      - {center: [19.727, 7.59], radius: 3.0}
      - {center: [19.602, 4.593], radius: 3.0}
      - {center: [19.477, 1.595], radius: 3.0}
      - {center: [35.011, 50.0], radius: 3.0}
      - {center: [34.531, 38.51], radius: 3.0}
      - {center: [34.406, 35.513], radius: 3.0}
      - {center: [34.281, 32.515], radius: 3.0}
      - {center: [34.155, 29.518], radius: 3.0}
      - {center: [34.03, 26.52], radius: 3.0}
      - {center: [33.905, 23.523], radius: 3.0}
      - {center: [33.78, 20.526], radius: 3.0}
      - {center: [33.654, 17.528], radius: 3.0}
      - {center: [33.529, 14.531], radius: 3.0}
      - {center: [33.404, 11.534], radius: 3.0}
      - {center: [33.279, 8.536], radius: 3.0}
      - {center: [33.153, 5.539], radius: 3.0}
      - {center: [33.028, 2.541], radius: 3.0}
    oracle: {waypoints: [[8.964, 41.29], [19.375, 34.625], [21.875, 34.375], [24.625, 35.625], [30.625, 42.625], [32.625, 43.875], [35.625, 44.125], [44.53, 39.804]], planned_length: 42.3813, driven_length: 42.1097, optimal_time: 14.0366, step_limit: 85, oracle_steps: 43, min_clearance: 2.359, buffer: 1.0}
    metrics: {closest_obstacle: 2.5014, average_visibility: 6.2255, dispersion: 3.4971, characteristic_dimension: 5.5096, tortuosity: 1.1906, score: 0.4595}
  - name: offset_walls-hard-014
    dim: 2
    family: offset_walls
    tier: hard
    step_limit: 89
    start: {position: [41.229, 19.695], heading: -2.922}
    target: {center: [10.402, 22.347], radius: 2.0}
    obstacles:
      - {center: [32.136, 6.795], radius: 3.0}
      - {center: [31.879, 3.806], radius: 3.0}
      - {center: [31.621, 0.817], radius: 3.0}
      - {center: [33.121, 18.253], radius: 3.0}
      - {center: [33.379, 21.242], radius: 3.0}
      - {center: [33.636, 24.231], radius: 3.0}
      - {center: [33.893, 27.22], radius: 3.0}
      - {center: [34.15, 30.208], radius: 3.0}
      - {center: [34.407, 33.197], radius: 3.0}
      - {center: [34.664, 36.186], radius: 3.0}
      - {center: [34.921, 39.175], radius: 3.0}
      - {center: [35.178, 42.164], radius: 3.0}
      - {center: [35.436, 45.153], radius: 3.0}
      - {center: [35.693, 48.142], radius: 3.0}
      - {center: [19.885, 21.901], radius: 3.0}
      - {center: [19.628, 18.912], radius: 3.0}
      - {center: [19.371, 15.923], radius: 3.0}
      - {center: [19.114, 12.934], radius: 3.0}
      - {center: [18.857, 9.945], radius: 3.0}
      - {center: [18.6, 6.956], radius: 3.0}
      - {center: [18.343, 3.967], radius: 3.0}
      - {center: [18.085, 0.978], radius: 3.0}
      - {center: [20.871, 33.358], radius: 3.0}
      - {center: [21.128, 36.347], radius: 3.0}
      - {center: [21.385, 39.336], radius: 3.0}
      - {center: [21.642, 42.325], radius: 3.0}
      - {center: [21.899, 45.314], radius: 3.0}
      - {center: [22.157, 48.303], radius: 3.0}
    oracle: {waypoints: [[41.229, 19.695], [37.125, 14.375], [35.625, 13.125], [33.125, 12.625], [30.625, 13.125], [28.625, 14.875], [25.625, 21.125], [25.125, 24.125], [23.375, 26.375], [21.125, 27.375], [19.375, 27.625], [16.875, 26.625], [10.402, 22.347]], planned_length: 43.9342, driven_length: 44.1093, optimal_time: 14.7031, step_limit: 89, oracle_steps: 46, min_clearance: 2.3573, buffer: 1.0}
    metrics: {closest_obstacle: 2.5024, average_visibility: 6.0686, dispersion: 3.6158, characteristic_dimension: 5.5387, tortuosity: 1.4199, score: 0.4935}
  - name: offset_walls-hard-015
    dim: 2
    family: offset_walls
    tier: hard
    step_limit: 93
    start: {position: [40.615, 10.386], heading: 2.627}
    target: {center: [17.606, 32.117], radius: 2.0}
    obstacles:
      - {center: [25.751, 5.956], radius: 3.0}
      - {center: [23.692, 3.775], radius: 3.0}
      - {center: [21.632, 1.594], radius: 3.0}
      - {center: [33.648, 14.316], radius: 3.0}
      - {center: [35.708, 16.497], radius: 3.0}
      - {center: [37.768, 18.678], radius: 3.0}
      - {center: [39.828, 20.859], radius: 3.0}
      - {center: [41.887, 23.04], radius: 3.0}
      - {center: [43.947, 25.221], radius: 3.0}
      - {center: [46.007, 27.402], radius: 3.0}
      - {center: [48.067, 29.583], radius: 3.0}
      - {center: [25.55, 25.403], radius: 3.0}
      - {center: [23.49, 23.222], radius: 3.0}
      - {center: [21.43, 21.041], radius: 3.0}
      - {center: [19.37, 18.86], radius: 3.0}
      - {center: [17.31, 16.679], radius: 3.0}
      - {center: [15.25, 14.498], radius: 3.0}
      - {center: [13.19, 12.317], radius: 3.0}
      - {center: [11.13, 10.136], radius: 3.0}
      - {center: [9.071, 7.955], radius: 3.0}
      - {center: [7.011, 5.774], radius: 3.0}
      - {center: [4.951, 3.593], radius: 3.0}
      - {center: [2.891, 1.412], radius: 3.0}
      - {center: [33.446, 33.764], radius: 3.0}
      - {center: [35.506, 35.945], radius: 3.0}
      - {center: [37.566, 38.126], radius: 3.0}
      - {center: [39.626, 40.307], radius: 3.0}
      - {center: [41.686, 42.488], radius: 3.0}
      - {center: [43.746, 44.669], radius: 3.0}
      - {center: [45.806, 46.85], radius: 3.0}
      - {center: [47.866, 49.031], radius: 3.0}
    oracle: {waypoints: [[40.615, 10.386], [33.625, 8.625], [31.375, 9.125], [29.375, 10.625], [28.125, 12.875], [28.125, 20.125], [30.375, 22.375], [31.125, 24.625], [31.125, 26.625], [30.125, 28.625], [26.625, 32.125], [17.606, 32.117]], planned_length: 45.5957, driven_length: 46.161, optimal_time: 15.387, step_limit: 93, oracle_steps: 49, min_clearance: 1.9344, buffer: 1.0}
    metrics: {closest_obstacle: 2.5133, average_visibility: 6.1063, dispersion: 3.587, characteristic_dimension: 5.5046, tortuosity: 1.4407, score: 0.494}
  - name: offset_walls-hard-016
    dim: 2
    family: offset_walls
    tier: hard
    step_limit: 129
    start: {position: [22.823, 40.265], heading: -1.816}
    target: {center: [28.249, 9.144], radius: 2.0}
    obstacles:
      - {center: [41.841, 31.749], radius: 3.0}
      - {center: [44.796, 32.264], radius: 3.0}
      - {center: [47.752, 32.78], radius: 3.0}
      - {center: [31.497, 29.946], radius: 3.0}
      - {center: [28.541, 29.431], radius: 3.0}
      - {center: [25.586, 28.915], radius: 3.0}
      - {center: [22.631, 28.4], radius: 3.0}
      - {center: [19.675, 27.885], radius: 3.0}
      - {center: [16.72, 27.37], radius: 3.0}
      - {center: [13.764, 26.854], radius: 3.0}
      - {center: [10.809, 26.339], radius: 3.0}
      - {center: [7.853, 25.824], radius: 3.0}
      - {center: [4.898, 25.309], radius: 3.0}
      - {center: [1.943, 24.793], radius: 3.0}
      - {center: [20.258, 15.805], radius: 3.0}
      - {center: [23.214, 16.321], radius: 3.0}
      - {center: [26.169, 16.836], radius: 3.0}
      - {center: [29.125, 17.351], radius: 3.0}
      - {center: [32.08, 17.866], radius: 3.0}
      - {center: [35.036, 18.382], radius: 3.0}
      - {center: [37.991, 18.897], radius: 3.0}
      - {center: [40.946, 19.412], radius: 3.0}
      - {center: [43.902, 19.927], radius: 3.0}
      - {center: [46.857, 20.443], radius: 3.0}
      - {center: [49.813, 20.958], radius: 3.0}
      - {center: [9.914, 14.002], radius: 3.0}
      - {center: [6.959, 13.487], radius: 3.0}
      - {center: [4.004, 12.972], radius: 3.0}
      - {center: [1.048, 12.456], radius: 3.0}
    oracle: {waypoints: [[22.823, 40.265], [34.875, 33.875], [36.125, 32.125], [36.625, 30.125], [36.375, 28.125], [35.125, 26.375], [29.375, 22.375], [27.875, 22.375], [18.375, 20.625], [16.625, 19.375], [15.375, 17.625], [15.125, 14.875], [16.375, 12.375], [21.125, 9.125], [28.249, 9.144]], planned_length: 62.9208, driven_length: 64.2055, optimal_time: 21.4018, step_limit: 129, oracle_steps: 68, min_clearance: 1.6925, buffer: 0.5}
    metrics: {closest_obstacle: 2.0033, average_visibility: 5.7538, dispersion: 3.4941, characteristic_dimension: 4.6216, tortuosity: 1.9918, score: 0.5748}
  - name: offset_walls-hard-017
    dim: 2
    family: offset_walls
    tier: hard
    step_limit: 126
    start: {position: [7.946, 43.106], heading: -0.151}
    target: {center: [41.156, 32.471], radius: 2.0}
    obstacles:
      - {center: [18.306, 32.048], radius: 3.0}
      - {center: [19.221, 34.905], radius: 3.0}
      - {center: [20.136, 37.762], radius: 3.0}
      - {center: [21.051, 40.619], radius: 3.0}
      - {center: [21.966, 43.476], radius: 3.0}
      - {center: [22.881, 46.333], radius: 3.0}
      - {center: [23.796, 49.19], radius: 3.0}
      - {center: [15.103, 22.048], radius: 3.0}
      - {center: [14.188, 19.191], radius: 3.0}
      - {center: [13.273, 16.334], radius: 3.0}
      - {center: [12.358, 13.477], radius: 3.0}
      - {center: [11.443, 10.62], radius: 3.0}
      - {center: [10.528, 7.763], radius: 3.0}
      - {center: [9.613, 4.906], radius: 3.0}
      - {center: [8.698, 2.049], radius: 3.0}
      - {center: [36.655, 50.0], radius: 3.0}
      - {center: [33.453, 40.0], radius: 3.0}
      - {center: [32.538, 37.143], radius: 3.0}
      - {center: [31.623, 34.286], radius: 3.0}
      - {center: [30.708, 31.429], radius: 3.0}
      - {center: [29.793, 28.572], radius: 3.0}
      - {center: [28.878, 25.715], radius: 3.0}
      - {center: [27.963, 22.858], radius: 3.0}
      - {center: [27.048, 20.001], radius: 3.0}
      - {center: [26.133, 17.144], radius: 3.0}
      - {center: [25.218, 14.287], radius: 3.0}
      - {center: [24.303, 11.43], radius: 3.0}
      - {center: [23.388, 8.573], radius: 3.0}
      - {center: [22.473, 5.716], radius: 3.0}
      - {center: [21.558, 2.859], radius: 3.0}
      - {center: [20.643, 0.002], radius: 3.0}
    oracle: {waypoints: [[7.946, 43.106], [14.125, 29.125], [15.625, 27.625], [18.125, 26.875], [20.625, 27.375], [24.125, 30.625], [29.125, 42.875], [31.125, 44.625], [33.375, 45.125], [35.125, 44.875], [37.125, 43.625], [41.125, 36.875], [41.156, 32.471]], planned_length: 61.9128, driven_length: 62.9201, optimal_time: 20.9734, step_limit: 126, oracle_steps: 66, min_clearance: 1.7644, buffer: 0.5}
    metrics: {closest_obstacle: 2.003, average_visibility: 5.8306, dispersion: 3.3494, characteristic_dimension: 4.5274, tortuosity: 1.7755, score: 0.5584}
  - name: offset_walls-hard-018
    dim: 2
    family: offset_walls
    tier: hard
    step_limit: 88
    start: {position: [34.29, 10.461], heading: 1.359}
    target: {center: [41.009, 42.124], radius: 2.0}
    obstacles:
      - {center: [23.559, 23.713], radius: 3.0}
      - {center: [20.624, 24.336], radius: 3.0}
      - {center: [17.689, 24.959], radius: 3.0}
      - {center: [14.755, 25.581], radius: 3.0}
      - {center: [11.82, 26.204], radius: 3.0}
      - {center: [8.885, 26.827], radius: 3.0}
      - {center: [5.951, 27.449], radius: 3.0}
      - {center: [3.016, 28.072], radius: 3.0}
      - {center: [0.081, 28.695], radius: 3.0}
      - {center: [34.808, 21.326], radius: 3.0}
      - {center: [37.743, 20.704], radius: 3.0}
      - {center: [40.678, 20.081], radius: 3.0}
      - {center: [43.612, 19.458], radius: 3.0}
      - {center: [46.547, 18.836], radius: 3.0}
      - {center: [49.482, 18.213], radius: 3.0}
      - {center: [38.75, 34.29], radius: 3.0}
      - {center: [35.816, 34.913], radius: 3.0}
      - {center: [32.881, 35.536], radius: 3.0}
      - {center: [29.946, 36.158], radius: 3.0}
      - {center: [27.012, 36.781], radius: 3.0}
      - {center: [24.077, 37.404], radius: 3.0}
      - {center: [21.142, 38.026], radius: 3.0}
      - {center: [18.208, 38.649], radius: 3.0}
      - {center: [15.273, 39.272], radius: 3.0}
      - {center: [12.338, 39.895], radius: 3.0}
      - {center: [9.404, 40.517], radius: 3.0}
      - {center: [6.469, 41.14], radius: 3.0}
      - {center: [3.534, 41.763], radius: 3.0}
      - {center: [0.6, 42.385], radius: 3.0}
      - {center: [50.0, 31.903], radius: 3.0}
    oracle: {waypoints: [[34.29, 10.461], [29.375, 19.625], [29.125, 22.125], [30.375, 24.875], [35.125, 28.625], [39.625, 28.625], [41.875, 29.625], [43.625, 31.375], [44.375, 33.875], [44.125, 36.125], [41.009, 42.124]], planned_length: 43.0549, driven_length: 43.84, optimal_time: 14.6133, step_limit: 88, oracle_steps: 46, min_clearance: 2.1052, buffer: 1.0}
    metrics: {closest_obstacle: 2.5052, average_visibility: 6.1102, dispersion: 3.6092, characteristic_dimension: 5.6872, tortuosity: 1.3302, score: 0.4799}
  - name: offset_walls-hard-019
    dim: 2
    family: offset_walls
    tier: hard
    step_limit: 125
    start: {position: [40.202, 28.228], heading: 2.53}
    target: {center: [6.82, 38.065], radius: 2.0}
    obstacles:
      - {center: [23.526, 14.753], radius: 3.0}
      - {center: [22.678, 11.875], radius: 3.0}
      - {center: [21.83, 8.997], radius: 3.0}
      - {center: [20.982, 6.12], radius: 3.0}
      - {center: [20.134, 3.242], radius: 3.0}
      - {center: [19.286, 0.364], radius: 3.0}
      - {center: [26.494, 24.824], radius: 3.0}
      - {center: [27.342, 27.702], radius: 3.0}
      - {center: [28.19, 30.58], radius: 3.0}
      - {center: [29.038, 33.457], radius: 3.0}
      - {center: [29.886, 36.335], radius: 3.0}
      - {center: [30.734, 39.213], radius: 3.0}
      - {center: [31.582, 42.09], radius: 3.0}
      - {center: [32.43, 44.968], radius: 3.0}
      - {center: [33.278, 47.846], radius: 3.0}
      - {center: [18.435, 39.928], radius: 3.0}
      - {center: [17.587, 37.051], radius: 3.0}
      - {center: [16.739, 34.173], radius: 3.0}
      - {center: [15.891, 31.295], radius: 3.0}
      - {center: [15.043, 28.418], radius: 3.0}
      - {center: [14.195, 25.54], radius: 3.0}
      - {center: [13.347, 22.662], radius: 3.0}
      - {center: [12.499, 19.785], radius: 3.0}
      - {center: [11.651, 16.907], radius: 3.0}
      - {center: [10.803, 14.029], radius: 3.0}
      - {center: [9.955, 11.152], radius: 3.0}
      - {center: [9.107, 8.274], radius: 3.0}
      - {center: [8.259, 5.396], radius: 3.0}
      - {center: [7.411, 2.519], radius: 3.0}
      - {center: [21.403, 50.0], radius: 3.0}
    oracle: {waypoints: [[40.202, 28.228], [28.625, 20.125], [25.875, 19.625], [23.625, 20.625], [21.375, 22.625], [21.625, 29.125], [23.625, 40.375], [22.875, 42.625], [21.125, 44.375], [18.625, 45.125], [16.375, 44.625], [6.82, 38.065]], planned_length: 61.6816, driven_length: 62.4051, optimal_time: 20.8017, step_limit: 125, oracle_steps: 66, min_clearance: 1.7844, buffer: 0.5}
    metrics: {closest_obstacle: 2.0023, average_visibility: 5.8041, dispersion: 3.4113, characteristic_dimension: 4.5453, tortuosity: 1.7724, score: 0.5602}
  - name: offset_walls-hard-020
    dim: 2
    family: offset_walls
    tier: hard
    step_limit: 61
    start: {position: [39.766, 11.004], heading: 1.8}
    target: {center: [24.776, 38.75], radius: 2.0}
    obstacles:
      - {center: [28.772, 15.995], radius: 3.0}
      - {center: [26.132, 14.569], radius: 3.0}
      - {center: [23.493, 13.143], radius: 3.0}
      - {center: [20.853, 11.717], radius: 3.0}
      - {center: [18.214, 10.291], radius: 3.0}
      - {center: [15.575, 8.865], radius: 3.0}
      - {center: [12.935, 7.439], radius: 3.0}
      - {center: [10.296, 6.013], radius: 3.0}
      - {center: [7.656, 4.587], radius: 3.0}
      - {center: [5.017, 3.161], radius: 3.0}
      - {center: [2.378, 1.735], radius: 3.0}
      - {center: [41.969, 23.125], radius: 3.0}
      - {center: [44.608, 24.551], radius: 3.0}
      - {center: [47.248, 25.977], radius: 3.0}
      - {center: [49.887, 27.404], radius: 3.0}
      - {center: [21.642, 29.192], radius: 3.0}
      - {center: [19.002, 27.766], radius: 3.0}
      - {center: [16.363, 26.34], radius: 3.0}
      - {center: [13.723, 24.914], radius: 3.0}
      - {center: [11.084, 23.488], radius: 3.0}
      - {center: [8.445, 22.062], radius: 3.0}
      - {center: [5.805, 20.636], radius: 3.0}
      - {center: [3.166, 19.21], radius: 3.0}
      - {center: [0.526, 17.784], radius: 3.0}
      - {center: [34.839, 36.323], radius: 3.0}
      - {center: [37.478, 37.749], radius: 3.0}
      - {center: [40.117, 39.175], radius: 3.0}
      - {center: [42.757, 40.601], radius: 3.0}
      - {center: [45.396, 42.027], radius: 3.0}
      - {center: [48.036, 43.453], radius: 3.0}
    oracle: {waypoints: [[39.766, 11.004], [24.776, 38.75]], planned_length: 31.5363, driven_length: 30.4011, optimal_time: 10.1337, step_limit: 61, oracle_steps: 31, min_clearance: 4.0531, buffer: 1.0}
    metrics: {closest_obstacle: 4.3006, average_visibility: 6.7495, dispersion: 3.1719, characteristic_dimension: 9.122, tortuosity: 1.0, score: 0.2733}
  - name: offset_walls-hard-021
    dim: 2
    family: offset_walls
    tier: hard
    step_limit: 128
    start: {position: [13.172, 39.08], heading: -0.47}
    target: {center: [30.128, 13.173], radius: 2.0}
    obstacles:
      - {center: [32.601, 42.618], radius: 3.0}
      - {center: [35.111, 44.261], radius: 3.0}
      - {center: [37.621, 45.904], radius: 3.0}
      - {center: [40.131, 47.547], radius: 3.0}
      - {center: [42.642, 49.189], radius: 3.0}
      - {center: [23.815, 36.868], radius: 3.0}
      - {center: [21.305, 35.225], radius: 3.0}
      - {center: [18.795, 33.582], radius: 3.0}
      - {center: [16.285, 31.939], radius: 3.0}
      - {center: [13.775, 30.296], radius: 3.0}
      - {center: [11.265, 28.653], radius: 3.0}
      - {center: [8.754, 27.011], radius: 3.0}
      - {center: [6.244, 25.368], radius: 3.0}
      - {center: [3.734, 23.725], radius: 3.0}
      - {center: [1.224, 22.082], radius: 3.0}
      - {center: [19.091, 19.434], radius: 3.0}
      - {center: [21.601, 21.077], radius: 3.0}
      - {center: [24.112, 22.72], radius: 3.0}
      - {center: [26.622, 24.363], radius: 3.0}
      - {center: [29.132, 26.006], radius: 3.0}
      - {center: [31.642, 27.649], radius: 3.0}
      - {center: [34.152, 29.292], radius: 3.0}
      - {center: [36.662, 30.934], radius: 3.0}
      - {center: [39.173, 32.577], radius: 3.0}
      - {center: [41.683, 34.22], radius: 3.0}
      - {center: [44.193, 35.863], radius: 3.0}
      - {center: [46.703, 37.506], radius: 3.0}
      - {center: [49.213, 39.149], radius: 3.0}
      - {center: [10.306, 13.684], radius: 3.0}
      - {center: [7.795, 12.041], radius: 3.0}
      - {center: [5.285, 10.398], radius: 3.0}
      - {center: [2.775, 8.755], radius: 3.0}
      - {center: [0.265, 7.113], radius: 3.0}
    oracle: {waypoints: [[13.172, 39.08], [23.125, 41.875], [25.125, 41.875], [27.375, 40.625], [28.875, 38.375], [28.875, 34.625], [15.125, 22.625], [14.125, 20.875], [13.875, 18.875], [14.625, 16.875], [18.125, 13.125], [30.128, 13.173]], planned_length: 62.9159, driven_length: 63.5619, optimal_time: 21.1873, step_limit: 128, oracle_steps: 66, min_clearance: 1.8468, buffer: 0.5}
    metrics: {closest_obstacle: 2.0072, average_visibility: 5.7472, dispersion: 3.5099, characteristic_dimension: 4.644, tortuosity: 2.032, score: 0.5768}
  - name: offset_walls-hard-022
    dim: 2
    family: offset_walls
    tier: hard
    step_limit: 93
    start: {position: [14.696, 18.768], heading: 0.372}
    target: {center: [43.864, 31.5], radius: 2.0}
    obstacles:
      - {center: [19.075, 34.185], radius: 3.0}
      - {center: [17.875, 36.934], radius: 3.0}
      - {center: [16.675, 39.684], radius: 3.0}
      - {center: [15.475, 42.433], radius: 3.0}
      - {center: [14.274, 45.183], radius: 3.0}
      - {center: [13.074, 47.932], radius: 3.0}
      - {center: [23.676, 23.645], radius: 3.0}
      - {center: [24.876, 20.896], radius: 3.0}
      - {center: [26.076, 18.146], radius: 3.0}
      - {center: [27.276, 15.397], radius: 3.0}
      - {center: [28.476, 12.647], radius: 3.0}
      - {center: [29.676, 9.898], radius: 3.0}
      - {center: [30.877, 7.148], radius: 3.0}
      - {center: [32.077, 4.399], radius: 3.0}
      - {center: [33.277, 1.649], radius: 3.0}
      - {center: [37.048, 26.754], radius: 3.0}
      - {center: [35.848, 29.504], radius: 3.0}
      - {center: [34.648, 32.253], radius: 3.0}
      - {center: [33.448, 35.003], radius: 3.0}
      - {center: [32.248, 37.752], radius: 3.0}
      - {center: [31.048, 40.502], radius: 3.0}
      - {center: [29.848, 43.251], radius: 3.0}
      - {center: [28.647, 46.001], radius: 3.0}
      - {center: [27.447, 48.75], radius: 3.0}
      - {center: [41.649, 16.215], radius: 3.0}
      - {center: [42.849, 13.465], radius: 3.0}
      - {center: [44.049, 10.716], radius: 3.0}
      - {center: [45.249, 7.966], radius: 3.0}
      - {center: [46.45, 5.217], radius: 3.0}
      - {center: [47.65, 2.467], radius: 3.0}
    oracle: {waypoints: [[14.696, 18.768], [19.125, 26.875], [21.375, 29.125], [26.625, 29.375], [34.125, 21.875], [36.625, 21.125], [38.875, 21.375], [40.875, 22.625], [43.875, 26.875], [43.864, 31.5]], planned_length: 45.3421, driven_length: 46.0279, optimal_time: 15.3426, step_limit: 93, oracle_steps: 48, min_clearance: 2.2925, buffer: 1.0}
    metrics: {closest_obstacle: 2.5022, average_visibility: 6.1192, dispersion: 3.8579, characteristic_dimension: 5.5015, tortuosity: 1.4247, score: 0.4993}
  - name: offset_walls-hard-023
    dim: 2
    family: offset_walls
    tier: hard
    step_limit: 97
    start: {position: [8.848, 17.702], heading: 0.145}
    target: {center: [41.699, 29.794], radius: 2.0}
    obstacles:
      - {center: [14.228, 33.01], radius: 3.0}
      - {center: [13.191, 35.826], radius: 3.0}
      - {center: [12.155, 38.641], radius: 3.0}
      - {center: [11.119, 41.456], radius: 3.0}
      - {center: [10.083, 44.272], radius: 3.0}
      - {center: [9.046, 47.087], radius: 3.0}
      - {center: [8.01, 49.902], radius: 3.0}
      - {center: [18.2, 22.218], radius: 3.0}
      - {center: [19.236, 19.403], radius: 3.0}
      - {center: [20.273, 16.588], radius: 3.0}
      - {center: [21.309, 13.772], radius: 3.0}
      - {center: [22.345, 10.957], radius: 3.0}
      - {center: [23.382, 8.142], radius: 3.0}
      - {center: [24.418, 5.326], radius: 3.0}
      - {center: [25.454, 2.511], radius: 3.0}
      - {center: [31.733, 24.536], radius: 3.0}
      - {center: [30.697, 27.351], radius: 3.0}
      - {center: [29.66, 30.166], radius: 3.0}
      - {center: [28.624, 32.982], radius: 3.0}
      - {center: [27.588, 35.797], radius: 3.0}
      - {center: [26.551, 38.612], radius: 3.0}
      - {center: [25.515, 41.428], radius: 3.0}
      - {center: [24.479, 44.243], radius: 3.0}
      - {center: [23.442, 47.058], radius: 3.0}
      - {center: [22.406, 49.874], radius: 3.0}
      - {center: [35.705, 13.743], radius: 3.0}
      - {center: [36.742, 10.928], radius: 3.0}
      - {center: [37.778, 8.113], radius: 3.0}
      - {center: [38.814, 5.297], radius: 3.0}
      - {center: [39.85, 2.482], radius: 3.0}
    oracle: {waypoints: [[8.848, 17.702], [14.125, 26.125], [16.625, 27.875], [20.625, 27.625], [28.875, 19.625], [31.375, 18.875], [34.125, 19.375], [35.375, 20.375], [41.625, 26.875], [41.699, 29.794]], planned_length: 47.434, driven_length: 48.2285, optimal_time: 16.0762, step_limit: 97, oracle_steps: 51, min_clearance: 2.3124, buffer: 1.0}
    metrics: {closest_obstacle: 2.5057, average_visibility: 6.1998, dispersion: 3.3403, characteristic_dimension: 5.5083, tortuosity: 1.355, score: 0.4766}
  - name: offset_walls-hard-024
    dim: 2
    family: offset_walls
    tier: hard
    step_limit: 98
    start: {position: [38.6, 20.185], heading: 2.288}
    target: {center: [12.42, 44.041], radius: 2.0}
    obstacles:
      - {center: [29.826, 29.119], radius: 3.0}
      - {center: [27.806, 26.902], radius: 3.0}
      - {center: [25.785, 24.684], radius: 3.0}
      - {center: [23.764, 22.467], radius: 3.0}
      - {center: [21.744, 20.249], radius: 3.0}
      - {center: [19.723, 18.032], radius: 3.0}
      - {center: [17.703, 15.814], radius: 3.0}
      - {center: [15.682, 13.597], radius: 3.0}
      - {center: [13.661, 11.379], radius: 3.0}
      - {center: [11.641, 9.162], radius: 3.0}
      - {center: [9.62, 6.944], radius: 3.0}
      - {center: [7.6, 4.727], radius: 3.0}
      - {center: [5.579, 2.509], radius: 3.0}
      - {center: [3.558, 0.292], radius: 3.0}
      - {center: [37.572, 37.619], radius: 3.0}
      - {center: [39.592, 39.837], radius: 3.0}
      - {center: [41.613, 42.054], radius: 3.0}
      - {center: [43.634, 44.272], radius: 3.0}
      - {center: [45.654, 46.489], radius: 3.0}
      - {center: [47.675, 48.707], radius: 3.0}
      - {center: [10.418, 27.863], radius: 3.0}
      - {center: [8.397, 25.646], radius: 3.0}
      - {center: [6.377, 23.428], radius: 3.0}
      - {center: [4.356, 21.211], radius: 3.0}
      - {center: [2.336, 18.994], radius: 3.0}
      - {center: [0.315, 16.776], radius: 3.0}
      - {center: [18.164, 36.364], radius: 3.0}
      - {center: [20.184, 38.581], radius: 3.0}
      - {center: [22.205, 40.799], radius: 3.0}
      - {center: [24.225, 43.016], radius: 3.0}
      - {center: [26.246, 45.234], radius: 3.0}
      - {center: [28.267, 47.451], radius: 3.0}
      - {center: [30.287, 49.669], radius: 3.0}
    oracle: {waypoints: [[38.6, 20.185], [34.625, 32.125], [32.125, 34.625], [24.375, 34.625], [20.875, 31.375], [18.125, 30.625], [15.375, 31.375], [14.375, 32.375], [14.125, 32.625], [12.375, 34.625], [12.42, 44.041]], planned_length: 48.1884, driven_length: 48.9074, optimal_time: 16.3025, step_limit: 98, oracle_steps: 51, min_clearance: 1.9091, buffer: 1.0}
    metrics: {closest_obstacle: 2.5001, average_visibility: 6.1686, dispersion: 3.4227, characteristic_dimension: 5.5138, tortuosity: 1.3605, score: 0.4802}
  - name: offset_walls-hard-025
    dim: 2
    family: offset_walls
    tier: hard
    step_limit: 129
    start: {position: [30.785, 43.337], heading: -1.794}
    target: {center: [17.165, 13.68], radius: 2.0}
    obstacles:
      - {center: [43.686, 28.039], radius: 3.0}
      - {center: [46.412, 26.787], radius: 3.0}
      - {center: [49.138, 25.535], radius: 3.0}
      - {center: [34.144, 32.421], radius: 3.0}
      - {center: [31.418, 33.673], radius: 3.0}
      - {center: [28.691, 34.925], radius: 3.0}
      - {center: [25.965, 36.177], radius: 3.0}
      - {center: [23.239, 37.429], radius: 3.0}
      - {center: [20.513, 38.681], radius: 3.0}
      - {center: [17.786, 39.933], radius: 3.0}
      - {center: [15.06, 41.185], radius: 3.0}
      - {center: [12.334, 42.437], radius: 3.0}
      - {center: [9.608, 43.689], radius: 3.0}
      - {center: [6.881, 44.941], radius: 3.0}
      - {center: [4.155, 46.193], radius: 3.0}
      - {center: [1.429, 47.445], radius: 3.0}
      - {center: [16.868, 27.15], radius: 3.0}
      - {center: [19.594, 25.898], radius: 3.0}
      - {center: [22.32, 24.646], radius: 3.0}
      - {center: [25.046, 23.394], radius: 3.0}
      - {center: [27.773, 22.142], radius: 3.0}
      - {center: [30.499, 20.89], radius: 3.0}
      - {center: [33.225, 19.638], radius: 3.0}
      - {center: [35.951, 18.386], radius: 3.0}
      - {center: [38.678, 17.134], radius: 3.0}
      - {center: [41.404, 15.882], radius: 3.0}
      - {center: [44.13, 14.63], radius: 3.0}
      - {center: [46.856, 13.378], radius: 3.0}
      - {center: [49.583, 12.126], radius: 3.0}
      - {center: [7.326, 31.532], radius: 3.0}
      - {center: [4.599, 32.784], radius: 3.0}
      - {center: [1.873, 34.036], radius: 3.0}
    oracle: {waypoints: [[30.785, 43.337], [38.375, 35.375], [39.125, 33.625], [39.375, 32.125], [38.625, 29.875], [36.375, 27.375], [28.875, 27.375], [18.125, 32.125], [16.375, 32.375], [13.875, 31.375], [12.375, 29.625], [11.625, 27.125], [12.375, 24.625], [17.165, 13.68]], planned_length: 63.3451, driven_length: 64.0783, optimal_time: 21.3594, step_limit: 129, oracle_steps: 67, min_clearance: 1.6975, buffer: 0.5}
    metrics: {closest_obstacle: 2.0162, average_visibility: 5.7428, dispersion: 3.5059, characteristic_dimension: 4.5083, tortuosity: 1.941, score: 0.5743}
  - name: offset_walls-hard-026
    dim: 2
    family: offset_walls
    tier: hard
    step_limit: 110
    start: {position: [15.985, 13.893], heading: 1.488}
    target: {center: [12.755, 43.827], radius: 2.0}
    obstacles:
      - {center: [20.889, 23.616], radius: 3.0}
      - {center: [17.906, 23.294], radius: 3.0}
      - {center: [14.924, 22.973], radius: 3.0}
      - {center: [11.941, 22.651], radius: 3.0}
      - {center: [8.958, 22.329], radius: 3.0}
      - {center: [5.975, 22.007], radius: 3.0}
      - {center: [2.993, 21.685], radius: 3.0}
      - {center: [0.01, 21.363], radius: 3.0}
      - {center: [31.328, 24.743], radius: 3.0}
      - {center: [34.311, 25.064], radius: 3.0}
      - {center: [37.294, 25.386], radius: 3.0}
      - {center: [40.276, 25.708], radius: 3.0}
      - {center: [43.259, 26.03], radius: 3.0}
      - {center: [46.242, 26.352], radius: 3.0}
      - {center: [49.224, 26.673], radius: 3.0}
      - {center: [0.0, 33.432], radius: 3.0}
      - {center: [10.439, 34.558], radius: 3.0}
      - {center: [13.422, 34.88], radius: 3.0}
      - {center: [16.405, 35.202], radius: 3.0}
      - {center: [19.387, 35.524], radius: 3.0}
      - {center: [22.37, 35.846], radius: 3.0}
      - {center: [25.353, 36.167], radius: 3.0}
      - {center: [28.336, 36.489], radius: 3.0}
      - {center: [31.318, 36.811], radius: 3.0}
      - {center: [34.301, 37.133], radius: 3.0}
      - {center: [37.284, 37.455], radius: 3.0}
      - {center: [40.266, 37.777], radius: 3.0}
      - {center: [43.249, 38.098], radius: 3.0}
      - {center: [46.232, 38.42], radius: 3.0}
      - {center: [49.214, 38.742], radius: 3.0}
    oracle: {waypoints: [[15.985, 13.893], [24.625, 20.125], [25.875, 22.125], [26.125, 23.875], [25.125, 26.625], [21.875, 29.375], [9.625, 29.375], [7.375, 30.375], [5.875, 32.125], [5.375, 34.125], [5.375, 35.875], [6.375, 37.625], [12.755, 43.827]], planned_length: 53.7048, driven_length: 54.5686, optimal_time: 18.1895, step_limit: 110, oracle_steps: 57, min_clearance: 1.7548, buffer: 0.5}
    metrics: {closest_obstacle: 2.0101, average_visibility: 5.7177, dispersion: 3.7593, characteristic_dimension: 4.5467, tortuosity: 1.7838, score: 0.5718}
  - name: offset_walls-hard-027
    dim: 2
    family: offset_walls
    tier: hard
    step_limit: 67
    start: {position: [10.794, 27.023], heading: -0.167}
    target: {center: [43.484, 36.749], radius: 2.0}
    obstacles:
      - {center: [19.49, 38.245], radius: 3.0}
      - {center: [18.634, 41.121], radius: 3.0}
      - {center: [17.779, 43.996], radius: 3.0}
      - {center: [16.923, 46.871], radius: 3.0}
      - {center: [16.068, 49.747], radius: 3.0}
      - {center: [23.768, 23.868], radius: 3.0}
      - {center: [24.623, 20.993], radius: 3.0}
      - {center: [25.479, 18.117], radius: 3.0}
      - {center: [26.334, 15.242], radius: 3.0}
      - {center: [27.19, 12.366], radius: 3.0}
      - {center: [28.045, 9.491], radius: 3.0}
      - {center: [28.901, 6.616], radius: 3.0}
      - {center: [29.757, 3.74], radius: 3.0}
      - {center: [30.612, 0.865], radius: 3.0}
      - {center: [33.867, 42.523], radius: 3.0}
      - {center: [33.011, 45.398], radius: 3.0}
      - {center: [32.156, 48.274], radius: 3.0}
      - {center: [38.145, 28.146], radius: 3.0}
      - {center: [39.0, 25.271], radius: 3.0}
      - {center: [39.856, 22.395], radius: 3.0}
      - {center: [40.711, 19.52], radius: 3.0}
      - {center: [41.567, 16.644], radius: 3.0}
      - {center: [42.423, 13.769], radius: 3.0}
      - {center: [43.278, 10.893], radius: 3.0}
      - {center: [44.134, 8.018], radius: 3.0}
      - {center: [44.989, 5.143], radius: 3.0}
      - {center: [45.845, 2.267], radius: 3.0}
    oracle: {waypoints: [[10.794, 27.023], [43.484, 36.749]], planned_length: 34.1062, driven_length: 33.1869, optimal_time: 11.0623, step_limit: 67, oracle_steps: 34, min_clearance: 3.6578, buffer: 1.0}
    metrics: {closest_obstacle: 3.724, average_visibility: 6.7477, dispersion: 2.9855, characteristic_dimension: 9.1234, tortuosity: 1.0, score: 0.2896}
  - name: offset_walls-hard-028
    dim: 2
    family: offset_walls
    tier: hard
    step_limit: 61
    start: {position: [30.997, 16.007], heading: 1.917}
    target: {center: [12.551, 41.68], radius: 2.0}
    obstacles:
      - {center: [18.745, 18.517], radius: 3.0}
      - {center: [16.309, 16.766], radius: 3.0}
      - {center: [13.873, 15.016], radius: 3.0}
      - {center: [11.436, 13.265], radius: 3.0}
      - {center: [9.0, 11.515], radius: 3.0}
      - {center: [6.564, 9.764], radius: 3.0}
      - {center: [4.127, 8.014], radius: 3.0}
      - {center: [1.691, 6.263], radius: 3.0}
      - {center: [30.927, 27.269], radius: 3.0}
      - {center: [33.363, 29.02], radius: 3.0}
      - {center: [35.8, 30.77], radius: 3.0}
      - {center: [38.236, 32.521], radius: 3.0}
      - {center: [40.673, 34.271], radius: 3.0}
      - {center: [43.109, 36.021], radius: 3.0}
      - {center: [45.545, 37.772], radius: 3.0}
      - {center: [47.982, 39.522], radius: 3.0}
      - {center: [9.993, 30.699], radius: 3.0}
      - {center: [7.557, 28.948], radius: 3.0}
      - {center: [5.12, 27.198], radius: 3.0}
      - {center: [2.684, 25.447], radius: 3.0}
      - {center: [0.248, 23.697], radius: 3.0}
      - {center: [22.175, 39.451], radius: 3.0}
      - {center: [24.611, 41.201], radius: 3.0}
      - {center: [27.047, 42.952], radius: 3.0}
      - {center: [29.484, 44.702], radius: 3.0}
      - {center: [31.92, 46.453], radius: 3.0}
      - {center: [34.357, 48.203], radius: 3.0}
      - {center: [36.793, 49.954], radius: 3.0}
    oracle: {waypoints: [[30.997, 16.007], [12.551, 41.68]], planned_length: 31.6126, driven_length: 30.3918, optimal_time: 10.1306, step_limit: 61, oracle_steps: 31, min_clearance: 3.6138, buffer: 1.0}
    metrics: {closest_obstacle: 3.5146, average_visibility: 6.7183, dispersion: 3.1094, characteristic_dimension: 9.3155, tortuosity: 1.0, score: 0.2977}
  - name: offset_walls-hard-029
    dim: 2
    family: offset_walls
    tier: hard
    step_limit: 95
    start: {position: [14.866, 30.52], heading: -0.613}
    target: {center: [39.065, 5.141], radius: 2.0}
    obstacles:
      - {center: [22.276, 22.07], radius: 3.0}
      - {center: [24.447, 24.14], radius: 3.0}
      - {center: [26.618, 26.21], radius: 3.0}
      - {center: [28.789, 28.28], radius: 3.0}
      - {center: [30.961, 30.351], radius: 3.0}
      - {center: [33.132, 32.421], radius: 3.0}
      - {center: [35.303, 34.491], radius: 3.0}
      - {center: [37.474, 36.561], radius: 3.0}
      - {center: [39.645, 38.632], radius: 3.0}
      - {center: [41.817, 40.702], radius: 3.0}
      - {center: [43.988, 42.772], radius: 3.0}
      - {center: [46.159, 44.842], radius: 3.0}
      - {center: [48.33, 46.912], radius: 3.0}
      - {center: [13.953, 14.134], radius: 3.0}
      - {center: [11.782, 12.063], radius: 3.0}
      - {center: [9.611, 9.993], radius: 3.0}
      - {center: [7.439, 7.923], radius: 3.0}
      - {center: [5.268, 5.853], radius: 3.0}
      - {center: [3.097, 3.782], radius: 3.0}
      - {center: [0.926, 1.712], radius: 3.0}
      - {center: [41.724, 21.96], radius: 3.0}
      - {center: [43.895, 24.031], radius: 3.0}
      - {center: [46.067, 26.101], radius: 3.0}
      - {center: [48.238, 28.171], radius: 3.0}
      - {center: [33.401, 14.024], radius: 3.0}
      - {center: [31.23, 11.954], radius: 3.0}
      - {center: [29.059, 9.884], radius: 3.0}
      - {center: [26.888, 7.814], radius: 3.0}
      - {center: [24.717, 5.743], radius: 3.0}
      - {center: [22.545, 3.673], radius: 3.0}
      - {center: [20.374, 1.603], radius: 3.0}
    oracle: {waypoints: [[14.866, 30.52], [17.125, 19.625], [18.625, 17.875], [20.875, 16.375], [28.625, 17.125], [30.125, 18.625], [32.375, 19.625], [34.625, 19.625], [36.625, 18.625], [39.125, 16.125], [39.065, 5.141]], planned_length: 47.5113, driven_length: 47.3841, optimal_time: 15.7947, step_limit: 95, oracle_steps: 50, min_clearance: 1.961, buffer: 1.0}
    metrics: {closest_obstacle: 2.5025, average_visibility: 6.171, dispersion: 3.5104, characteristic_dimension: 5.5033, tortuosity: 1.3549, score: 0.4819}
  - name: offset_walls-hard-030
    dim: 2
    family: offset_walls
    tier: hard
    step_limit: 94
    start: {position: [44.049, 42.324], heading: -1.819}
    target: {center: [42.491, 8.847], radius: 2.0}
    obstacles:
      - {center: [36.858, 31.574], radius: 3.0}
      - {center: [39.855, 31.434], radius: 3.0}
      - {center: [42.852, 31.295], radius: 3.0}
      - {center: [45.849, 31.155], radius: 3.0}
      - {center: [48.845, 31.016], radius: 3.0}
      - {center: [26.37, 32.062], radius: 3.0}
      - {center: [23.373, 32.201], radius: 3.0}
      - {center: [20.376, 32.341], radius: 3.0}
      - {center: [17.379, 32.48], radius: 3.0}
      - {center: [14.383, 32.62], radius: 3.0}
      - {center: [11.386, 32.759], radius: 3.0}
      - {center: [8.389, 32.899], radius: 3.0}
      - {center: [5.392, 33.038], radius: 3.0}
      - {center: [2.396, 33.178], radius: 3.0}
      - {center: [50.0, 18.949], radius: 3.0}
      - {center: [39.511, 19.437], radius: 3.0}
      - {center: [36.515, 19.577], radius: 3.0}
      - {center: [33.518, 19.716], radius: 3.0}
      - {center: [30.521, 19.856], radius: 3.0}
      - {center: [27.524, 19.995], radius: 3.0}
      - {center: [24.528, 20.135], radius: 3.0}
      - {center: [21.531, 20.274], radius: 3.0}
      - {center: [18.534, 20.414], radius: 3.0}
      - {center: [15.537, 20.553], radius: 3.0}
      - {center: [12.541, 20.692], radius: 3.0}
      - {center: [9.544, 20.832], radius: 3.0}
      - {center: [6.547, 20.971], radius: 3.0}
      - {center: [3.55, 21.111], radius: 3.0}
      - {center: [0.554, 21.25], radius: 3.0}
    oracle: {waypoints: [[44.049, 42.324], [33.125, 35.125], [31.875, 33.125], [31.625, 31.375], [32.375, 29.125], [33.625, 27.625], [39.125, 24.625], [41.625, 24.125], [43.375, 22.875], [44.375, 21.125], [44.625, 18.625], [42.491, 8.847]], planned_length: 47.0346, driven_length: 46.8769, optimal_time: 15.6256, step_limit: 94, oracle_steps: 49, min_clearance: 1.6895, buffer: 0.5}
    metrics: {closest_obstacle: 2.0093, average_visibility: 5.9001, dispersion: 3.7368, characteristic_dimension: 4.5104, tortuosity: 1.4035, score: 0.5364}
  - name: offset_walls-hard-031
    dim: 2
    family: offset_walls
    tier: hard
    step_limit: 127
    start: {position: [14.295, 7.736], heading: 0.719}
    target: {center: [26.039, 36.638], radius: 2.0}
    obstacles:
      - {center: [3.32, 24.553], radius: 3.0}
      - {center: [0.541, 25.682], radius: 3.0}
      - {center: [13.048, 20.601], radius: 3.0}
      - {center: [15.827, 19.471], radius: 3.0}
      - {center: [18.607, 18.342], radius: 3.0}
      - {center: [21.386, 17.213], radius: 3.0}
      - {center: [24.165, 16.084], radius: 3.0}
      - {center: [26.945, 14.954], radius: 3.0}
      - {center: [29.724, 13.825], radius: 3.0}
      - {center: [32.503, 12.696], radius: 3.0}
      - {center: [35.283, 11.566], radius: 3.0}
      - {center: [38.062, 10.437], radius: 3.0}
      - {center: [40.841, 9.308], radius: 3.0}
      - {center: [43.621, 8.178], radius: 3.0}
      - {center: [46.4, 7.049], radius: 3.0}
      - {center: [49.179, 5.92], radius: 3.0}
      - {center: [30.072, 26.636], radius: 3.0}
      - {center: [27.293, 27.766], radius: 3.0}
      - {center: [24.514, 28.895], radius: 3.0}
      - {center: [21.734, 30.024], radius: 3.0}
      - {center: [18.955, 31.153], radius: 3.0}
      - {center: [16.176, 32.283], radius: 3.0}
      - {center: [13.396, 33.412], radius: 3.0}
      - {center: [10.617, 34.541], radius: 3.0}
      - {center: [7.838, 35.671], radius: 3.0}
      - {center: [5.058, 36.8], radius: 3.0}
      - {center: [2.279, 37.929], radius: 3.0}
      - {center: [39.8, 22.684], radius: 3.0}
      - {center: [42.579, 21.554], radius: 3.0}
      - {center: [45.359, 20.425], radius: 3.0}
      - {center: [48.138, 19.296], radius: 3.0}
    oracle: {waypoints: [[14.295, 7.736], [8.125, 19.125], [7.875, 21.375], [8.875, 23.625], [11.125, 25.625], [17.625, 25.625], [29.125, 21.625], [31.375, 21.625], [33.625, 22.875], [34.875, 24.875], [35.125, 26.625], [34.875, 28.625], [33.125, 30.875], [26.039, 36.638]], planned_length: 62.315, driven_length: 63.3421, optimal_time: 21.114, step_limit: 127, oracle_steps: 67, min_clearance: 1.7727, buffer: 0.5}
    metrics: {closest_obstacle: 2.0038, average_visibility: 5.7082, dispersion: 3.5219, characteristic_dimension: 4.5003, tortuosity: 1.9975, score: 0.5792}
  - name: offset_walls-hard-032
    dim: 2
    family: offset_walls
    tier: hard
    step_limit: 65
    start: {position: [32.155, 9.961], heading: 2.471}
    target: {center: [12.906, 37.58], radius: 2.0}
    obstacles:
      - {center: [21.857, 13.245], radius: 3.0}
      - {center: [19.396, 11.529], radius: 3.0}
      - {center: [16.935, 9.814], radius: 3.0}
      - {center: [14.474, 8.099], radius: 3.0}
      - {center: [12.012, 6.383], radius: 3.0}
      - {center: [9.551, 4.668], radius: 3.0}
      - {center: [7.09, 2.953], radius: 3.0}
      - {center: [4.629, 1.237], radius: 3.0}
      - {center: [34.163, 21.821], radius: 3.0}
      - {center: [36.625, 23.537], radius: 3.0}
      - {center: [39.086, 25.252], radius: 3.0}
      - {center: [41.547, 26.967], radius: 3.0}
      - {center: [44.008, 28.683], radius: 3.0}
      - {center: [46.469, 30.398], radius: 3.0}
      - {center: [48.931, 32.113], radius: 3.0}
      - {center: [13.281, 25.551], radius: 3.0}
      - {center: [10.819, 23.835], radius: 3.0}
      - {center: [8.358, 22.12], radius: 3.0}
      - {center: [5.897, 20.405], radius: 3.0}
      - {center: [3.436, 18.689], radius: 3.0}
      - {center: [0.975, 16.974], radius: 3.0}
      - {center: [25.587, 34.127], radius: 3.0}
      - {center: [28.048, 35.843], radius: 3.0}
      - {center: [30.509, 37.558], radius: 3.0}
      - {center: [32.97, 39.274], radius: 3.0}
      - {center: [35.432, 40.989], radius: 3.0}
      - {center: [37.893, 42.704], radius: 3.0}
      - {center: [40.354, 44.42], radius: 3.0}
      - {center: [42.815, 46.135], radius: 3.0}
      - {center: [45.276, 47.85], radius: 3.0}
      - {center: [47.738, 49.566], radius: 3.0}
    oracle: {waypoints: [[32.155, 9.961], [12.906, 37.58]], planned_length: 33.665, driven_length: 32.3787, optimal_time: 10.7929, step_limit: 65, oracle_steps: 33, min_clearance: 3.6866, buffer: 1.0}
    metrics: {closest_obstacle: 3.5712, average_visibility: 6.7405, dispersion: 2.9412, characteristic_dimension: 9.3769, tortuosity: 1.0, score: 0.2897}
  - name: offset_walls-hard-033
    dim: 2
    family: offset_walls
    tier: hard
    step_limit: 92
    start: {position: [19.714, 38.834], heading: -0.902}
    target: {center: [38.195, 13.416], radius: 2.0}
    obstacles:
      - {center: [22.711, 32.209], radius: 3.0}
      - {center: [25.138, 33.973], radius: 3.0}
      - {center: [27.564, 35.737], radius: 3.0}
      - {center: [29.99, 37.501], radius: 3.0}
      - {center: [32.417, 39.265], radius: 3.0}
      - {center: [34.843, 41.03], radius: 3.0}
      - {center: [37.27, 42.794], radius: 3.0}
      - {center: [39.696, 44.558], radius: 3.0}
      - {center: [42.123, 46.322], radius: 3.0}
      - {center: [44.549, 48.086], radius: 3.0}
      - {center: [46.976, 49.851], radius: 3.0}
      - {center: [13.41, 25.446], radius: 3.0}
      - {center: [10.983, 23.682], radius: 3.0}
      - {center: [8.557, 21.918], radius: 3.0}
      - {center: [6.13, 20.154], radius: 3.0}
      - {center: [3.704, 18.389], radius: 3.0}
      - {center: [1.277, 16.625], radius: 3.0}
      - {center: [41.973, 29.523], radius: 3.0}
      - {center: [44.4, 31.287], radius: 3.0}
      - {center: [46.826, 33.051], radius: 3.0}
      - {center: [49.253, 34.815], radius: 3.0}
      - {center: [32.672, 22.76], radius: 3.0}
      - {center: [30.245, 20.996], radius: 3.0}
      - {center: [27.819, 19.232], radius: 3.0}
      - {center: [25.393, 17.467], radius: 3.0}
      - {center: [22.966, 15.703], radius: 3.0}
      - {center: [20.54, 13.939], radius: 3.0}
      - {center: [18.113, 12.175], radius: 3.0}
      - {center: [15.687, 10.411], radius: 3.0}
      - {center: [13.26, 8.646], radius: 3.0}
      - {center: [10.834, 6.882], radius: 3.0}
      - {center: [8.407, 5.118], radius: 3.0}
      - {center: [5.981, 3.354], radius: 3.0}
      - {center: [3.555, 1.59], radius: 3.0}
    oracle: {waypoints: [[19.714, 38.834], [17.125, 33.375], [17.125, 31.125], [18.125, 28.875], [20.625, 26.625], [28.875, 26.875], [30.875, 28.125], [33.625, 28.375], [35.875, 27.375], [38.125, 25.125], [38.375, 22.125], [38.195, 13.416]], planned_length: 44.8565, driven_length: 45.5614, optimal_time: 15.1871, step_limit: 92, oracle_steps: 49, min_clearance: 2.027, buffer: 1.0}
    metrics: {closest_obstacle: 2.5019, average_visibility: 6.0894, dispersion: 3.5801, characteristic_dimension: 5.6339, tortuosity: 1.4273, score: 0.4911}
  - name: offset_walls-hard-034
    dim: 2
    family: offset_walls
    tier: hard
    step_limit: 123
    start: {position: [19.667, 8.53], heading: 1.276}
    target: {center: [14.675, 40.674], radius: 2.0}
    obstacles:
      - {center: [24.39, 18.398], radius: 3.0}
      - {center: [21.426, 17.938], radius: 3.0}
      - {center: [18.461, 17.477], radius: 3.0}
      - {center: [15.497, 17.017], radius: 3.0}
      - {center: [12.532, 16.557], radius: 3.0}
      - {center: [9.568, 16.096], radius: 3.0}
      - {center: [6.603, 15.636], radius: 3.0}
      - {center: [3.639, 15.175], radius: 3.0}
      - {center: [0.674, 14.715], radius: 3.0}
      - {center: [34.766, 20.01], radius: 3.0}
      - {center: [37.73, 20.47], radius: 3.0}
      - {center: [40.695, 20.931], radius: 3.0}
      - {center: [43.659, 21.391], radius: 3.0}
      - {center: [46.624, 21.852], radius: 3.0}
      - {center: [49.588, 22.312], radius: 3.0}
      - {center: [0.0, 26.754], radius: 3.0}
      - {center: [10.376, 28.365], radius: 3.0}
      - {center: [13.34, 28.826], radius: 3.0}
      - {center: [16.305, 29.286], radius: 3.0}
      - {center: [19.269, 29.747], radius: 3.0}
      - {center: [22.233, 30.207], radius: 3.0}
      - {center: [25.198, 30.668], radius: 3.0}
      - {center: [28.162, 31.128], radius: 3.0}
      - {center: [31.127, 31.589], radius: 3.0}
      - {center: [34.091, 32.049], radius: 3.0}
      - {center: [37.056, 32.509], radius: 3.0}
      - {center: [40.02, 32.97], radius: 3.0}
      - {center: [42.985, 33.43], radius: 3.0}
      - {center: [45.949, 33.891], radius: 3.0}
      - {center: [48.914, 34.351], radius: 3.0}
    oracle: {waypoints: [[19.667, 8.53], [28.375, 15.125], [29.375, 17.125], [29.625, 18.625], [28.875, 20.875], [27.125, 22.875], [24.125, 23.625], [10.125, 23.125], [7.375, 24.125], [5.875, 25.875], [5.375, 27.625], [5.375, 29.875], [6.625, 31.875], [14.675, 40.674]], planned_length: 60.3962, driven_length: 61.1916, optimal_time: 20.3972, step_limit: 123, oracle_steps: 63, min_clearance: 1.74, buffer: 0.5}
    metrics: {closest_obstacle: 2.0015, average_visibility: 5.7586, dispersion: 3.5309, characteristic_dimension: 4.5981, tortuosity: 1.8567, score: 0.5687}
  - name: offset_walls-hard-035
    dim: 2
    family: offset_walls
    tier: hard
    step_limit: 91
    start: {position: [25.154, 34.694], heading: -1.334}
    target: {center: [40.62, 6.652], radius: 2.0}
    obstacles:
      - {center: [28.09, 27.828], radius: 3.0}
      - {center: [30.717, 29.277], radius: 3.0}
      - {center: [33.344, 30.726], radius: 3.0}
      - {center: [35.971, 32.175], radius: 3.0}
      - {center: [38.598, 33.624], radius: 3.0}
      - {center: [41.225, 35.072], radius: 3.0}
      - {center: [43.852, 36.521], radius: 3.0}
      - {center: [46.479, 37.97], radius: 3.0}
      - {center: [49.106, 39.419], radius: 3.0}
      - {center: [18.02, 22.274], radius: 3.0}
      - {center: [15.393, 20.825], radius: 3.0}
      - {center: [12.766, 19.376], radius: 3.0}
      - {center: [10.14, 17.927], radius: 3.0}
      - {center: [7.513, 16.479], radius: 3.0}
      - {center: [4.886, 15.03], radius: 3.0}
      - {center: [2.259, 13.581], radius: 3.0}
      - {center: [46.869, 22.768], radius: 3.0}
      - {center: [49.496, 24.217], radius: 3.0}
      - {center: [36.799, 17.214], radius: 3.0}
      - {center: [34.172, 15.765], radius: 3.0}
      - {center: [31.545, 14.317], radius: 3.0}
      - {center: [28.918, 12.868], radius: 3.0}
      - {center: [26.292, 11.419], radius: 3.0}
      - {center: [23.665, 9.97], radius: 3.0}
      - {center: [21.038, 8.521], radius: 3.0}
      - {center: [18.411, 7.072], radius: 3.0}
      - {center: [15.784, 5.623], radius: 3.0}
      - {center: [13.157, 4.174], radius: 3.0}
      - {center: [10.53, 2.726], radius: 3.0}
      - {center: [7.903, 1.277], radius: 3.0}
    oracle: {waypoints: [[25.154, 34.694], [22.625, 29.125], [22.375, 27.375], [23.375, 24.625], [26.125, 22.125], [37.625, 22.875], [39.875, 21.875], [41.125, 20.875], [42.375, 18.375], [42.375, 15.875], [40.62, 6.652]], planned_length: 44.7978, driven_length: 45.1485, optimal_time: 15.0495, step_limit: 91, oracle_steps: 47, min_clearance: 2.3658, buffer: 1.0}
    metrics: {closest_obstacle: 2.5074, average_visibility: 6.11, dispersion: 3.5691, characteristic_dimension: 5.5694, tortuosity: 1.3989, score: 0.4883}
  - name: offset_walls-hard-036
    dim: 2
    family: offset_walls
    tier: hard
    step_limit: 126
    start: {position: [40.453, 37.824], heading: -2.169}
    target: {center: [15.05, 20.568], radius: 2.0}
    obstacles:
      - {center: [42.582, 18.329], radius: 3.0}
      - {center: [44.268, 15.848], radius: 3.0}
      - {center: [45.953, 13.366], radius: 3.0}
      - {center: [47.639, 10.885], radius: 3.0}
      - {center: [49.325, 8.403], radius: 3.0}
      - {center: [36.682, 27.015], radius: 3.0}
      - {center: [34.996, 29.497], radius: 3.0}
      - {center: [33.311, 31.978], radius: 3.0}
      - {center: [31.625, 34.46], radius: 3.0}
      - {center: [29.939, 36.942], radius: 3.0}
      - {center: [28.254, 39.423], radius: 3.0}
      - {center: [26.568, 41.905], radius: 3.0}
      - {center: [24.882, 44.386], radius: 3.0}
      - {center: [23.196, 46.868], radius: 3.0}
      - {center: [21.511, 49.35], radius: 3.0}
      - {center: [19.17, 31.439], radius: 3.0}
      - {center: [20.856, 28.958], radius: 3.0}
      - {center: [22.541, 26.476], radius: 3.0}
      - {center: [24.227, 23.995], radius: 3.0}
      - {center: [25.913, 21.513], radius: 3.0}
      - {center: [27.599, 19.031], radius: 3.0}
      - {center: [29.284, 16.55], radius: 3.0}
      - {center: [30.97, 14.068], radius: 3.0}
      - {center: [32.656, 11.587], radius: 3.0}
      - {center: [34.341, 9.105], radius: 3.0}
      - {center: [36.027, 6.623], radius: 3.0}
      - {center: [37.713, 4.142], radius: 3.0}
      - {center: [39.398, 1.66], radius: 3.0}
      - {center: [13.27, 40.125], radius: 3.0}
      - {center: [11.584, 42.607], radius: 3.0}
      - {center: [9.899, 45.088], radius: 3.0}
      - {center: [8.213, 47.57], radius: 3.0}
    oracle: {waypoints: [[40.453, 37.824], [41.875, 26.375], [40.875, 24.125], [38.625, 21.875], [34.375, 22.125], [23.625, 33.875], [22.625, 35.125], [20.875, 36.375], [18.375, 36.625], [16.125, 35.625], [14.625, 33.875], [14.125, 31.875], [14.125, 30.125], [15.05, 20.568]], planned_length: 61.8083, driven_length: 62.7774, optimal_time: 20.9258, step_limit: 126, oracle_steps: 65, min_clearance: 1.7921, buffer: 0.5}
    metrics: {closest_obstacle: 2.0005, average_visibility: 5.7128, dispersion: 3.5984, characteristic_dimension: 4.6471, tortuosity: 2.0127, score: 0.5792}
  - name: offset_walls-hard-037
    dim: 2
    family: offset_walls
    tier: hard
    step_limit: 115
    start: {position: [20.248, 7.41], heading: 2.209}
    target: {center: [5.553, 38.768], radius: 2.0}
    obstacles:
      - {center: [22.85, 19.169], radius: 3.0}
      - {center: [20.133, 17.896], radius: 3.0}
      - {center: [17.417, 16.623], radius: 3.0}
      - {center: [14.7, 15.35], radius: 3.0}
      - {center: [11.984, 14.077], radius: 3.0}
      - {center: [9.268, 12.804], radius: 3.0}
      - {center: [6.551, 11.531], radius: 3.0}
      - {center: [3.835, 10.258], radius: 3.0}
      - {center: [1.118, 8.985], radius: 3.0}
      - {center: [32.358, 23.625], radius: 3.0}
      - {center: [35.074, 24.898], radius: 3.0}
      - {center: [37.791, 26.171], radius: 3.0}
      - {center: [40.507, 27.444], radius: 3.0}
      - {center: [43.224, 28.717], radius: 3.0}
      - {center: [45.94, 29.99], radius: 3.0}
      - {center: [48.657, 31.263], radius: 3.0}
      - {center: [0.0, 21.713], radius: 3.0}
      - {center: [9.508, 26.169], radius: 3.0}
      - {center: [12.224, 27.442], radius: 3.0}
      - {center: [14.941, 28.715], radius: 3.0}
      - {center: [17.657, 29.988], radius: 3.0}
      - {center: [20.374, 31.261], radius: 3.0}
      - {center: [23.09, 32.534], radius: 3.0}
      - {center: [25.807, 33.807], radius: 3.0}
      - {center: [28.523, 35.08], radius: 3.0}
      - {center: [31.24, 36.353], radius: 3.0}
      - {center: [33.956, 37.626], radius: 3.0}
      - {center: [36.673, 38.899], radius: 3.0}
      - {center: [39.389, 40.172], radius: 3.0}
      - {center: [42.106, 41.445], radius: 3.0}
      - {center: [44.822, 42.718], radius: 3.0}
      - {center: [47.539, 43.992], radius: 3.0}
    oracle: {waypoints: [[20.248, 7.41], [27.625, 17.125], [27.875, 18.875], [27.875, 20.625], [26.625, 22.625], [24.375, 24.375], [17.625, 23.625], [10.375, 21.125], [8.125, 21.125], [6.125, 22.375], [4.875, 23.875], [4.375, 26.125], [5.553, 38.768]], planned_length: 56.9493, driven_length: 57.3718, optimal_time: 19.1239, step_limit: 115, oracle_steps: 61, min_clearance: 1.7686, buffer: 0.5}
    metrics: {closest_obstacle: 2.0059, average_visibility: 5.7488, dispersion: 3.7729, characteristic_dimension: 4.5097, tortuosity: 1.6445, score: 0.5626}
  - name: offset_walls-hard-038
    dim: 2
    family: offset_walls
    tier: hard
    step_limit: 117
    start: {position: [12.836, 26.703], heading: 0.361}
    target: {center: [43.891, 43.664], radius: 2.0}
    obstacles:
      - {center: [25.145, 26.541], radius: 3.0}
      - {center: [23.707, 29.174], radius: 3.0}
      - {center: [22.269, 31.807], radius: 3.0}
      - {center: [20.831, 34.44], radius: 3.0}
      - {center: [19.393, 37.073], radius: 3.0}
      - {center: [17.955, 39.706], radius: 3.0}
      - {center: [16.517, 42.339], radius: 3.0}
      - {center: [15.079, 44.972], radius: 3.0}
      - {center: [13.641, 47.605], radius: 3.0}
      - {center: [30.178, 17.326], radius: 3.0}
      - {center: [31.616, 14.693], radius: 3.0}
      - {center: [33.054, 12.06], radius: 3.0}
      - {center: [34.492, 9.427], radius: 3.0}
      - {center: [35.93, 6.795], radius: 3.0}
      - {center: [37.368, 4.162], radius: 3.0}
      - {center: [38.806, 1.529], radius: 3.0}
      - {center: [26.006, 50.0], radius: 3.0}
      - {center: [31.039, 40.785], radius: 3.0}
      - {center: [32.477, 38.152], radius: 3.0}
      - {center: [33.915, 35.519], radius: 3.0}
      - {center: [35.353, 32.886], radius: 3.0}
      - {center: [36.791, 30.253], radius: 3.0}
      - {center: [38.229, 27.62], radius: 3.0}
      - {center: [39.667, 24.987], radius: 3.0}
      - {center: [41.105, 22.354], radius: 3.0}
      - {center: [42.543, 19.722], radius: 3.0}
      - {center: [43.981, 17.089], radius: 3.0}
      - {center: [45.419, 14.456], radius: 3.0}
      - {center: [46.857, 11.823], radius: 3.0}
      - {center: [48.295, 9.19], radius: 3.0}
      - {center: [49.733, 6.557], radius: 3.0}
    oracle: {waypoints: [[12.836, 26.703], [24.375, 21.375], [26.875, 21.625], [28.625, 22.875], [30.375, 24.875], [29.625, 31.625], [25.875, 39.875], [26.125, 42.375], [27.375, 44.375], [29.125, 45.625], [31.625, 45.875], [43.891, 43.664]], planned_length: 57.8818, driven_length: 58.487, optimal_time: 19.4957, step_limit: 117, oracle_steps: 61, min_clearance: 1.8183, buffer: 0.5}
    metrics: {closest_obstacle: 2.0061, average_visibility: 5.761, dispersion: 3.7854, characteristic_dimension: 4.5478, tortuosity: 1.6358, score: 0.5612}
  - name: offset_walls-hard-039
    dim: 2
    family: offset_walls
    tier: hard
    step_limit: 130
    start: {position: [9.757, 29.894], heading: -0.024}
    target: {center: [44.145, 29.574], radius: 2.0}
    obstacles:
      - {center: [20.727, 47.008], radius: 3.0}
      - {center: [20.63, 36.508], radius: 3.0}
      - {center: [20.602, 33.508], radius: 3.0}
      - {center: [20.574, 30.508], radius: 3.0}
      - {center: [20.546, 27.509], radius: 3.0}
      - {center: [20.518, 24.509], radius: 3.0}
      - {center: [20.49, 21.509], radius: 3.0}
      - {center: [20.462, 18.509], radius: 3.0}
      - {center: [20.434, 15.509], radius: 3.0}
      - {center: [20.406, 12.509], radius: 3.0}
      - {center: [20.378, 9.509], radius: 3.0}
      - {center: [20.35, 6.509], radius: 3.0}
      - {center: [20.323, 3.51], radius: 3.0}
      - {center: [20.295, 0.51], radius: 3.0}
      - {center: [32.503, 22.897], radius: 3.0}
      - {center: [32.531, 25.897], radius: 3.0}
      - {center: [32.559, 28.897], radius: 3.0}
      - {center: [32.587, 31.897], radius: 3.0}
      - {center: [32.615, 34.897], radius: 3.0}
      - {center: [32.643, 37.896], radius: 3.0}
      - {center: [32.671, 40.896], radius: 3.0}
      - {center: [32.699, 43.896], radius: 3.0}
      - {center: [32.727, 46.896], radius: 3.0}
      - {center: [32.755, 49.896], radius: 3.0}
      - {center: [32.406, 12.398], radius: 3.0}
      - {center: [32.378, 9.398], radius: 3.0}
      - {center: [32.35, 6.398], radius: 3.0}
      - {center: [32.322, 3.398], radius: 3.0}
      - {center: [32.294, 0.398], radius: 3.0}
    oracle: {waypoints: [[9.757, 29.894], [16.875, 39.875], [17.875, 40.875], [20.125, 41.625], [22.375, 41.375], [23.875, 40.375], [27.375, 36.625], [27.375, 21.875], [28.375, 19.875], [29.625, 18.625], [31.625, 17.875], [33.875, 17.875], [35.625, 18.875], [44.125, 28.375], [44.145, 29.574]], planned_length: 64.3434, driven_length: 64.842, optimal_time: 21.614, step_limit: 130, oracle_steps: 68, min_clearance: 1.6256, buffer: 0.5}
    metrics: {closest_obstacle: 2.0089, average_visibility: 5.7828, dispersion: 3.4826, characteristic_dimension: 4.5016, tortuosity: 1.871, score: 0.5691}
  - name: offset_walls-hard-040
    dim: 2
    family: offset_walls
    tier: hard
    step_limit: 94
    start: {position: [21.961, 7.863], heading: 1.091}
    target: {center: [34.684, 38.754], radius: 2.0}
    obstacles:
      - {center: [14.164, 19.792], radius: 3.0}
      - {center: [11.39, 20.934], radius: 3.0}
      - {center: [8.616, 22.077], radius: 3.0}
      - {center: [5.843, 23.219], radius: 3.0}
      - {center: [3.069, 24.362], radius: 3.0}
      - {center: [0.295, 25.504], radius: 3.0}
      - {center: [24.798, 15.412], radius: 3.0}
      - {center: [27.572, 14.27], radius: 3.0}
      - {center: [30.346, 13.127], radius: 3.0}
      - {center: [33.119, 11.985], radius: 3.0}
      - {center: [35.893, 10.842], radius: 3.0}
      - {center: [38.667, 9.699], radius: 3.0}
      - {center: [41.441, 8.557], radius: 3.0}
      - {center: [44.215, 7.414], radius: 3.0}
      - {center: [46.989, 6.272], radius: 3.0}
      - {center: [49.763, 5.129], radius: 3.0}
      - {center: [32.251, 26.943], radius: 3.0}
      - {center: [29.477, 28.085], radius: 3.0}
      - {center: [26.703, 29.228], radius: 3.0}
      - {center: [23.929, 30.37], radius: 3.0}
      - {center: [21.155, 31.513], radius: 3.0}
      - {center: [18.381, 32.655], radius: 3.0}
      - {center: [15.607, 33.798], radius: 3.0}
      - {center: [12.833, 34.94], radius: 3.0}
      - {center: [10.059, 36.083], radius: 3.0}
      - {center: [7.285, 37.225], radius: 3.0}
      - {center: [4.511, 38.368], radius: 3.0}
      - {center: [1.737, 39.51], radius: 3.0}
      - {center: [42.884, 22.563], radius: 3.0}
      - {center: [45.658, 21.42], radius: 3.0}
      - {center: [48.432, 20.278], radius: 3.0}
    oracle: {waypoints: [[21.961, 7.863], [19.125, 14.625], [19.375, 17.125], [20.625, 19.125], [23.375, 21.375], [33.625, 21.375], [35.875, 22.625], [37.125, 24.125], [37.875, 26.375], [37.625, 28.875], [34.684, 38.754]], planned_length: 45.7249, driven_length: 46.768, optimal_time: 15.5893, step_limit: 94, oracle_steps: 49, min_clearance: 2.3294, buffer: 1.0}
    metrics: {closest_obstacle: 2.5066, average_visibility: 6.1454, dispersion: 3.4674, characteristic_dimension: 5.5007, tortuosity: 1.3687, score: 0.4829}
  - name: offset_walls-hard-041
    dim: 2
    family: offset_walls
    tier: hard
    step_limit: 92
    start: {position: [28.914, 41.568], heading: -1.622}
    target: {center: [42.074, 11.817], radius: 2.0}
    obstacles:
      - {center: [44.691, 36.893], radius: 3.0}
      - {center: [47.435, 38.107], radius: 3.0}
      - {center: [34.174, 32.241], radius: 3.0}
      - {center: [31.431, 31.027], radius: 3.0}
      - {center: [28.687, 29.814], radius: 3.0}
      - {center: [25.943, 28.6], radius: 3.0}
      - {center: [23.2, 27.387], radius: 3.0}
      - {center: [20.456, 26.173], radius: 3.0}
      - {center: [17.713, 24.959], radius: 3.0}
      - {center: [14.969, 23.746], radius: 3.0}
      - {center: [12.226, 22.532], radius: 3.0}
      - {center: [9.482, 21.319], radius: 3.0}
      - {center: [6.738, 20.105], radius: 3.0}
      - {center: [3.995, 18.891], radius: 3.0}
      - {center: [1.251, 17.678], radius: 3.0}
      - {center: [37.349, 18.884], radius: 3.0}
      - {center: [40.093, 20.097], radius: 3.0}
      - {center: [42.836, 21.311], radius: 3.0}
      - {center: [45.58, 22.525], radius: 3.0}
      - {center: [48.323, 23.738], radius: 3.0}
      - {center: [26.832, 14.231], radius: 3.0}
      - {center: [24.089, 13.018], radius: 3.0}
      - {center: [21.345, 11.804], radius: 3.0}
      - {center: [18.601, 10.591], radius: 3.0}
      - {center: [15.858, 9.377], radius: 3.0}
      - {center: [13.114, 8.163], radius: 3.0}
      - {center: [10.371, 6.95], radius: 3.0}
      - {center: [7.627, 5.736], radius: 3.0}
      - {center: [4.884, 4.523], radius: 3.0}
      - {center: [2.14, 3.309], radius: 3.0}
    oracle: {waypoints: [[28.914, 41.568], [37.625, 36.625], [39.625, 34.625], [39.875, 29.375], [32.875, 22.375], [31.625, 19.625], [32.125, 16.625], [33.875, 14.375], [39.625, 11.875], [42.074, 11.817]], planned_length: 45.6318, driven_length: 45.9308, optimal_time: 15.3103, step_limit: 92, oracle_steps: 49, min_clearance: 2.2438, buffer: 1.0}
    metrics: {closest_obstacle: 2.511, average_visibility: 6.1345, dispersion: 3.5652, characteristic_dimension: 5.5041, tortuosity: 1.4027, score: 0.489}
  - name: offset_walls-hard-042
    dim: 2
    family: offset_walls
    tier: hard
    step_limit: 129
    start: {position: [11.261, 43.796], heading: -1.463}
    target: {center: [25.485, 12.145], radius: 2.0}
    obstacles:
      - {center: [9.577, 31.402], radius: 3.0}
      - {center: [12.314, 32.632], radius: 3.0}
      - {center: [15.05, 33.861], radius: 3.0}
      - {center: [17.787, 35.091], radius: 3.0}
      - {center: [20.523, 36.321], radius: 3.0}
      - {center: [23.259, 37.551], radius: 3.0}
      - {center: [25.996, 38.78], radius: 3.0}
      - {center: [28.732, 40.01], radius: 3.0}
      - {center: [31.468, 41.24], radius: 3.0}
      - {center: [34.205, 42.469], radius: 3.0}
      - {center: [36.941, 43.699], radius: 3.0}
      - {center: [39.678, 44.929], radius: 3.0}
      - {center: [42.414, 46.158], radius: 3.0}
      - {center: [45.15, 47.388], radius: 3.0}
      - {center: [47.887, 48.618], radius: 3.0}
      - {center: [0.0, 27.098], radius: 3.0}
      - {center: [36.178, 30.2], radius: 3.0}
      - {center: [38.915, 31.43], radius: 3.0}
      - {center: [41.651, 32.66], radius: 3.0}
      - {center: [44.387, 33.889], radius: 3.0}
      - {center: [47.124, 35.119], radius: 3.0}
      - {center: [49.86, 36.349], radius: 3.0}
      - {center: [26.601, 25.896], radius: 3.0}
      - {center: [23.865, 24.666], radius: 3.0}
      - {center: [21.128, 23.437], radius: 3.0}
      - {center: [18.392, 22.207], radius: 3.0}
      - {center: [15.655, 20.977], radius: 3.0}
      - {center: [12.919, 19.748], radius: 3.0}
      - {center: [10.183, 18.518], radius: 3.0}
      - {center: [7.446, 17.288], radius: 3.0}
      - {center: [4.71, 16.059], radius: 3.0}
      - {center: [1.973, 14.829], radius: 3.0}
    oracle: {waypoints: [[11.261, 43.796], [4.875, 33.375], [4.375, 31.125], [5.125, 28.875], [7.125, 26.625], [9.375, 26.375], [14.375, 26.625], [25.625, 30.875], [26.875, 31.125], [29.625, 30.125], [31.125, 28.375], [31.625, 26.625], [31.625, 24.625], [25.485, 12.145]], planned_length: 63.4396, driven_length: 64.0298, optimal_time: 21.3433, step_limit: 129, oracle_steps: 66, min_clearance: 1.8233, buffer: 0.5}
    metrics: {closest_obstacle: 2.0037, average_visibility: 5.7686, dispersion: 3.5216, characteristic_dimension: 4.5044, tortuosity: 1.8282, score: 0.5682}
  - name: offset_walls-hard-043
    dim: 2
    family: offset_walls
    tier: hard
    step_limit: 96
    start: {position: [40.734, 38.767], heading: -2.546}
    target: {center: [7.303, 27.967], radius: 2.0}
    obstacles:
      - {center: [29.885, 36.41], radius: 3.0}
      - {center: [30.807, 33.555], radius: 3.0}
      - {center: [31.729, 30.701], radius: 3.0}
      - {center: [32.652, 27.846], radius: 3.0}
      - {center: [33.574, 24.991], radius: 3.0}
      - {center: [34.496, 22.136], radius: 3.0}
      - {center: [35.418, 19.282], radius: 3.0}
      - {center: [36.341, 16.427], radius: 3.0}
      - {center: [37.263, 13.572], radius: 3.0}
      - {center: [38.185, 10.717], radius: 3.0}
      - {center: [39.107, 7.863], radius: 3.0}
      - {center: [40.029, 5.008], radius: 3.0}
      - {center: [40.952, 2.153], radius: 3.0}
      - {center: [26.35, 47.353], radius: 3.0}
      - {center: [21.342, 18.938], radius: 3.0}
      - {center: [22.265, 16.083], radius: 3.0}
      - {center: [23.187, 13.228], radius: 3.0}
      - {center: [24.109, 10.374], radius: 3.0}
      - {center: [25.031, 7.519], radius: 3.0}
      - {center: [25.954, 4.664], radius: 3.0}
      - {center: [26.876, 1.809], radius: 3.0}
      - {center: [17.807, 29.881], radius: 3.0}
      - {center: [16.885, 32.736], radius: 3.0}
      - {center: [15.963, 35.59], radius: 3.0}
      - {center: [15.041, 38.445], radius: 3.0}
      - {center: [14.118, 41.3], radius: 3.0}
      - {center: [13.196, 44.155], radius: 3.0}
      - {center: [12.274, 47.009], radius: 3.0}
      - {center: [11.352, 49.864], radius: 3.0}
    oracle: {waypoints: [[40.734, 38.767], [30.125, 42.125], [27.625, 41.625], [25.375, 39.875], [23.375, 35.125], [23.375, 28.625], [22.375, 26.625], [20.875, 25.125], [18.875, 24.375], [16.375, 24.375], [7.303, 27.967]], planned_length: 46.9322, driven_length: 47.596, optimal_time: 15.8653, step_limit: 96, oracle_steps: 50, min_clearance: 2.3384, buffer: 1.0}
    metrics: {closest_obstacle: 2.5012, average_visibility: 6.1748, dispersion: 3.4074, characteristic_dimension: 5.5355, tortuosity: 1.3359, score: 0.4765}
  - name: offset_walls-hard-044
    dim: 2
    family: offset_walls
    tier: hard
    step_limit: 94
    start: {position: [18.58, 14.033], heading: 1.212}
    target: {center: [38.837, 41.664], radius: 2.0}
    obstacles:
      - {center: [15.757, 30.732], radius: 3.0}
      - {center: [13.337, 32.506], radius: 3.0}
      - {center: [10.918, 34.28], radius: 3.0}
      - {center: [8.499, 36.053], radius: 3.0}
      - {center: [6.079, 37.827], radius: 3.0}
      - {center: [3.66, 39.601], radius: 3.0}
      - {center: [1.24, 41.375], radius: 3.0}
      - {center: [25.032, 23.933], radius: 3.0}
      - {center: [27.451, 22.159], radius: 3.0}
      - {center: [29.87, 20.385], radius: 3.0}
      - {center: [32.29, 18.612], radius: 3.0}
      - {center: [34.709, 16.838], radius: 3.0}
      - {center: [37.129, 15.064], radius: 3.0}
      - {center: [39.548, 13.29], radius: 3.0}
      - {center: [41.968, 11.517], radius: 3.0}
      - {center: [44.387, 9.743], radius: 3.0}
      - {center: [46.807, 7.969], radius: 3.0}
      - {center: [49.226, 6.195], radius: 3.0}
      - {center: [35.03, 33.342], radius: 3.0}
      - {center: [32.61, 35.116], radius: 3.0}
      - {center: [30.191, 36.89], radius: 3.0}
      - {center: [27.771, 38.664], radius: 3.0}
      - {center: [25.352, 40.437], radius: 3.0}
      - {center: [22.932, 42.211], radius: 3.0}
      - {center: [20.513, 43.985], radius: 3.0}
      - {center: [18.093, 45.759], radius: 3.0}
      - {center: [15.674, 47.532], radius: 3.0}
      - {center: [13.254, 49.306], radius: 3.0}
      - {center: [44.304, 26.543], radius: 3.0}
      - {center: [46.724, 24.769], radius: 3.0}
      - {center: [49.143, 22.995], radius: 3.0}
    oracle: {waypoints: [[18.58, 14.033], [19.625, 25.625], [20.625, 27.375], [23.125, 29.625], [31.625, 28.875], [33.625, 27.875], [35.625, 27.625], [38.125, 28.625], [39.875, 30.375], [40.625, 32.625], [40.375, 35.375], [38.837, 41.664]], planned_length: 46.5775, driven_length: 46.6016, optimal_time: 15.5339, step_limit: 94, oracle_steps: 48, min_clearance: 2.1947, buffer: 1.0}
    metrics: {closest_obstacle: 2.5024, average_visibility: 6.1454, dispersion: 3.4681, characteristic_dimension: 5.6272, tortuosity: 1.3595, score: 0.4798}
  - name: offset_walls-hard-045
    dim: 2
    family: offset_walls
    tier: hard
    step_limit: 83
    start: {position: [11.128, 43.189], heading: 0.41}
    target: {center: [44.419, 39.768], radius: 2.0}
    obstacles:
      - {center: [22.708, 40.294], radius: 3.0}
      - {center: [23.014, 43.278], radius: 3.0}
      - {center: [23.321, 46.262], radius: 3.0}
      - {center: [23.628, 49.247], radius: 3.0}
      - {center: [21.532, 28.854], radius: 3.0}
      - {center: [21.226, 25.87], radius: 3.0}
      - {center: [20.919, 22.886], radius: 3.0}
      - {center: [20.612, 19.901], radius: 3.0}
      - {center: [20.306, 16.917], radius: 3.0}
      - {center: [19.999, 13.933], radius: 3.0}
      - {center: [19.692, 10.948], radius: 3.0}
      - {center: [19.386, 7.964], radius: 3.0}
      - {center: [19.079, 4.98], radius: 3.0}
      - {center: [18.772, 1.996], radius: 3.0}
      - {center: [37.276, 50.0], radius: 3.0}
      - {center: [36.101, 38.56], radius: 3.0}
      - {center: [35.794, 35.576], radius: 3.0}
      - {center: [35.487, 32.592], radius: 3.0}
      - {center: [35.181, 29.607], radius: 3.0}
      - {center: [34.874, 26.623], radius: 3.0}
      - {center: [34.567, 23.639], radius: 3.0}
      - {center: [34.261, 20.655], radius: 3.0}
      - {center: [33.954, 17.67], radius: 3.0}
      - {center: [33.648, 14.686], radius: 3.0}
      - {center: [33.341, 11.702], radius: 3.0}
      - {center: [33.034, 8.717], radius: 3.0}
      - {center: [32.728, 5.733], radius: 3.0}
      - {center: [32.421, 2.749], radius: 3.0}
    oracle: {waypoints: [[11.128, 43.189], [19.875, 35.375], [22.375, 34.625], [25.125, 35.125], [26.625, 36.375], [32.125, 42.375], [33.125, 43.375], [35.375, 44.125], [37.375, 44.125], [39.375, 43.125], [44.419, 39.768]], planned_length: 41.3071, driven_length: 41.147, optimal_time: 13.7157, step_limit: 83, oracle_steps: 44, min_clearance: 2.3207, buffer: 1.0}
    metrics: {closest_obstacle: 2.5089, average_visibility: 6.1696, dispersion: 3.6048, characteristic_dimension: 5.5564, tortuosity: 1.2343, score: 0.4686}
  - name: offset_walls-hard-046
    dim: 2
    family: offset_walls
    tier: hard
    step_limit: 90
    start: {position: [37.961, 39.281], heading: -1.633}
    target: {center: [34.966, 8.613], radius: 2.0}
    obstacles:
      - {center: [35.81, 31.439], radius: 3.0}
      - {center: [38.796, 31.147], radius: 3.0}
      - {center: [41.782, 30.856], radius: 3.0}
      - {center: [44.767, 30.564], radius: 3.0}
      - {center: [47.753, 30.273], radius: 3.0}
      - {center: [24.364, 32.556], radius: 3.0}
      - {center: [21.379, 32.848], radius: 3.0}
      - {center: [18.393, 33.14], radius: 3.0}
      - {center: [15.407, 33.431], radius: 3.0}
      - {center: [12.421, 33.723], radius: 3.0}
      - {center: [9.435, 34.014], radius: 3.0}
      - {center: [6.45, 34.306], radius: 3.0}
      - {center: [3.464, 34.597], radius: 3.0}
      - {center: [0.478, 34.889], radius: 3.0}
      - {center: [48.432, 16.642], radius: 3.0}
      - {center: [36.986, 17.76], radius: 3.0}
      - {center: [34.0, 18.051], radius: 3.0}
      - {center: [31.015, 18.343], radius: 3.0}
      - {center: [28.029, 18.634], radius: 3.0}
      - {center: [25.043, 18.926], radius: 3.0}
      - {center: [22.057, 19.218], radius: 3.0}
      - {center: [19.071, 19.509], radius: 3.0}
      - {center: [16.086, 19.801], radius: 3.0}
      - {center: [13.1, 20.092], radius: 3.0}
      - {center: [10.114, 20.384], radius: 3.0}
      - {center: [7.128, 20.675], radius: 3.0}
      - {center: [4.142, 20.967], radius: 3.0}
      - {center: [1.157, 21.259], radius: 3.0}
    oracle: {waypoints: [[37.961, 39.281], [32.125, 35.625], [30.875, 34.125], [30.125, 31.875], [30.625, 29.125], [32.375, 26.875], [40.875, 21.875], [42.375, 19.625], [42.625, 16.875], [41.625, 14.625], [35.875, 8.625], [34.966, 8.613]], planned_length: 43.8651, driven_length: 44.6233, optimal_time: 14.8744, step_limit: 90, oracle_steps: 47, min_clearance: 2.3511, buffer: 1.0}
    metrics: {closest_obstacle: 2.5037, average_visibility: 6.0777, dispersion: 3.6271, characteristic_dimension: 5.5518, tortuosity: 1.4235, score: 0.4936}
  - name: offset_walls-hard-047
    dim: 2
    family: offset_walls
    tier: hard
    step_limit: 97
    start: {position: [30.488, 13.68], heading: 2.335}
    target: {center: [5.066, 37.826], radius: 2.0}
    obstacles:
      - {center: [13.52, 11.216], radius: 3.0}
      - {center: [11.454, 9.041], radius: 3.0}
      - {center: [9.388, 6.865], radius: 3.0}
      - {center: [7.322, 4.69], radius: 3.0}
      - {center: [5.256, 2.515], radius: 3.0}
      - {center: [3.19, 0.34], radius: 3.0}
      - {center: [21.44, 19.554], radius: 3.0}
      - {center: [23.506, 21.729], radius: 3.0}
      - {center: [25.572, 23.904], radius: 3.0}
      - {center: [27.638, 26.079], radius: 3.0}
      - {center: [29.704, 28.255], radius: 3.0}
      - {center: [31.77, 30.43], radius: 3.0}
      - {center: [33.836, 32.605], radius: 3.0}
      - {center: [35.902, 34.78], radius: 3.0}
      - {center: [37.968, 36.955], radius: 3.0}
      - {center: [40.034, 39.13], radius: 3.0}
      - {center: [42.101, 41.306], radius: 3.0}
      - {center: [44.167, 43.481], radius: 3.0}
      - {center: [46.233, 45.656], radius: 3.0}
      - {center: [48.299, 47.831], radius: 3.0}
      - {center: [13.373, 30.664], radius: 3.0}
      - {center: [11.307, 28.489], radius: 3.0}
      - {center: [9.241, 26.314], radius: 3.0}
      - {center: [7.175, 24.138], radius: 3.0}
      - {center: [5.109, 21.963], radius: 3.0}
      - {center: [3.043, 19.788], radius: 3.0}
      - {center: [0.977, 17.613], radius: 3.0}
      - {center: [21.293, 39.002], radius: 3.0}
      - {center: [23.359, 41.177], radius: 3.0}
      - {center: [25.425, 43.352], radius: 3.0}
      - {center: [27.491, 45.528], radius: 3.0}
      - {center: [29.558, 47.703], radius: 3.0}
      - {center: [31.624, 49.878], radius: 3.0}
    oracle: {waypoints: [[30.488, 13.68], [20.625, 13.875], [17.875, 15.125], [15.875, 17.625], [16.125, 25.625], [18.125, 27.625], [18.875, 29.625], [18.875, 32.125], [17.625, 34.375], [12.875, 37.875], [5.066, 37.826]], planned_length: 47.8389, driven_length: 48.1829, optimal_time: 16.061, step_limit: 97, oracle_steps: 51, min_clearance: 1.9137, buffer: 1.0}
    metrics: {closest_obstacle: 2.502, average_visibility: 6.1882, dispersion: 3.5233, characteristic_dimension: 5.5038, tortuosity: 1.3644, score: 0.4827}
  - name: offset_walls-hard-048
    dim: 2
    family: offset_walls
    tier: hard
    step_limit: 61
    start: {position: [37.429, 38.922], heading: 2.804}
    target: {center: [6.647, 33.339], radius: 2.0}
    obstacles:
      - {center: [31.509, 30.481], radius: 3.0}
      - {center: [32.045, 27.529], radius: 3.0}
      - {center: [32.58, 24.577], radius: 3.0}
      - {center: [33.115, 21.626], radius: 3.0}
      - {center: [33.651, 18.674], radius: 3.0}
      - {center: [34.186, 15.722], radius: 3.0}
      - {center: [34.721, 12.77], radius: 3.0}
      - {center: [35.257, 9.818], radius: 3.0}
      - {center: [35.792, 6.866], radius: 3.0}
      - {center: [36.328, 3.915], radius: 3.0}
      - {center: [36.863, 0.963], radius: 3.0}
      - {center: [28.833, 45.24], radius: 3.0}
      - {center: [28.297, 48.192], radius: 3.0}
      - {center: [16.75, 27.804], radius: 3.0}
      - {center: [17.285, 24.853], radius: 3.0}
      - {center: [17.821, 21.901], radius: 3.0}
      - {center: [18.356, 18.949], radius: 3.0}
      - {center: [18.892, 15.997], radius: 3.0}
      - {center: [19.427, 13.045], radius: 3.0}
      - {center: [19.962, 10.093], radius: 3.0}
      - {center: [20.498, 7.141], radius: 3.0}
      - {center: [21.033, 4.19], radius: 3.0}
      - {center: [21.568, 1.238], radius: 3.0}
      - {center: [14.073, 42.564], radius: 3.0}
      - {center: [13.538, 45.515], radius: 3.0}
      - {center: [13.003, 48.467], radius: 3.0}
    oracle: {waypoints: [[37.429, 38.922], [6.647, 33.339]], planned_length: 31.2842, driven_length: 30.0688, optimal_time: 10.0229, step_limit: 61, oracle_steps: 31, min_clearance: 3.9229, buffer: 1.0}
    metrics: {closest_obstacle: 4.2491, average_visibility: 6.7434, dispersion: 3.2756, characteristic_dimension: 9.3907, tortuosity: 1.0, score: 0.2731}
  - name: offset_walls-hard-049
    dim: 2
    family: offset_walls
    tier: hard
    step_limit: 59
    start: {position: [13.808, 32.112], heading: -0.187}
    target: {center: [43.715, 36.913], radius: 2.0}
    obstacles:
      - {center: [21.426, 40.855], radius: 3.0}
      - {center: [20.951, 43.817], radius: 3.0}
      - {center: [20.475, 46.779], radius: 3.0}
      - {center: [20.0, 49.741], radius: 3.0}
      - {center: [23.804, 26.045], radius: 3.0}
      - {center: [24.279, 23.083], radius: 3.0}
      - {center: [24.755, 20.121], radius: 3.0}
      - {center: [25.23, 17.159], radius: 3.0}
      - {center: [25.706, 14.197], radius: 3.0}
      - {center: [26.182, 11.235], radius: 3.0}
      - {center: [26.657, 8.272], radius: 3.0}
      - {center: [27.133, 5.31], radius: 3.0}
      - {center: [27.608, 2.348], radius: 3.0}
      - {center: [36.237, 43.233], radius: 3.0}
      - {center: [35.761, 46.195], radius: 3.0}
      - {center: [35.285, 49.157], radius: 3.0}
      - {center: [38.614, 28.423], radius: 3.0}
      - {center: [39.09, 25.46], radius: 3.0}
      - {center: [39.565, 22.498], radius: 3.0}
      - {center: [40.041, 19.536], radius: 3.0}
      - {center: [40.516, 16.574], radius: 3.0}
      - {center: [40.992, 13.612], radius: 3.0}
      - {center: [41.467, 10.65], radius: 3.0}
      - {center: [41.943, 7.688], radius: 3.0}
      - {center: [42.418, 4.726], radius: 3.0}
      - {center: [42.894, 1.764], radius: 3.0}
    oracle: {waypoints: [[13.808, 32.112], [43.715, 36.913]], planned_length: 30.2899, driven_length: 29.3223, optimal_time: 9.7741, step_limit: 59, oracle_steps: 30, min_clearance: 4.1464, buffer: 1.0}
    metrics: {closest_obstacle: 4.4251, average_visibility: 6.7358, dispersion: 3.3821, characteristic_dimension: 9.3015, tortuosity: 1.0, score: 0.2712}
