layouts:
  - name: offset_walls-hard-000
    dim: 2
    family: offset_walls
    tier: hard
    step_limit: 131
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
    oracle: {waypoints: [[11.355, 20.045], [19.75, 11.125], [21.625, 10.625], [25.25, 11.25], [27.0, 11.625], [28.125, 14.0], [27.375, 31.5], [26.625, 33.375], [28.0, 35.75], [29.375, 36.375], [33.25, 37.125], [35.375, 36.875], [38.0, 33.75], [44.388, 26.136]], planned_length: 66.1826, driven_length: 65.3825, optimal_time: 21.7942, step_limit: 131, oracle_steps: 82, min_clearance: 1.8982, buffer: 0.5, swept: false}
    metrics: {closest_obstacle: 2.0002, average_visibility: 5.8519, dispersion: 3.594, characteristic_dimension: 4.6365, tortuosity: 1.9703, trap_depth: 0.6999, score: 0.4943}
  - name: offset_walls-hard-001
    dim: 2
    family: offset_walls
    tier: hard
    step_limit: 133
    start: {position: [5.3, 36.211], heading: -0.269}
    target: {center: [33.367, 20.724], radius: 2.0}
    obstacles:
      - {center: [9.95, 26.881], radius: 3.0}
      - {center: [11.399, 29.508], radius: 3.0}
      - {center: [12.849, 32.135], radius: 3.0}
      - {center: [14.298, 34.761], radius: 3.0}
      - {center: [15.747, 37.388], radius: 3.0}
      - {center: [17.197, 40.015], radius: 3.0}
      - {center: [18.646, 42.641], radius: 3.0}
      - {center: [20.095, 45.268], radius: 3.0}
      - {center: [21.545, 47.895], radius: 3.0}
      - {center: [4.877, 17.688], radius: 3.0}
      - {center: [3.428, 15.061], radius: 3.0}
      - {center: [1.979, 12.434], radius: 3.0}
      - {center: [0.53, 9.808], radius: 3.0}
      - {center: [32.051, 42.097], radius: 3.0}
      - {center: [33.501, 44.724], radius: 3.0}
      - {center: [34.95, 47.351], radius: 3.0}
      - {center: [36.399, 49.978], radius: 3.0}
      - {center: [26.979, 32.904], radius: 3.0}
      - {center: [25.529, 30.277], radius: 3.0}
      - {center: [24.08, 27.651], radius: 3.0}
      - {center: [22.631, 25.024], radius: 3.0}
      - {center: [21.182, 22.397], radius: 3.0}
      - {center: [19.732, 19.771], radius: 3.0}
      - {center: [18.283, 17.144], radius: 3.0}
      - {center: [16.834, 14.517], radius: 3.0}
      - {center: [15.384, 11.891], radius: 3.0}
      - {center: [13.935, 9.264], radius: 3.0}
      - {center: [12.486, 6.637], radius: 3.0}
      - {center: [11.036, 4.011], radius: 3.0}
      - {center: [9.587, 1.384], radius: 3.0}
    oracle: {waypoints: [[5.3, 36.211], [4.125, 25.375], [5.0, 23.625], [8.75, 21.5], [12.375, 21.375], [18.5, 29.875], [22.125, 36.5], [24.0, 38.125], [26.875, 39.0], [30.5, 37.0], [33.375, 33.625], [33.367, 20.724]], planned_length: 65.7833, driven_length: 66.0467, optimal_time: 22.0156, step_limit: 133, oracle_steps: 81, min_clearance: 1.8902, buffer: 0.5, swept: false}
    metrics: {closest_obstacle: 2.1869, average_visibility: 5.7374, dispersion: 3.9849, characteristic_dimension: 4.549, tortuosity: 2.0521, trap_depth: 1.1017, score: 0.5138}
  - name: offset_walls-hard-002
    dim: 2
    family: offset_walls
    tier: hard
    step_limit: 132
    start: {position: [39.901, 20.538], heading: -3.065}
    target: {center: [7.195, 19.646], radius: 2.0}
    obstacles:
      - {center: [31.272, 26.619], radius: 3.0}
      - {center: [31.354, 23.62], radius: 3.0}
      - {center: [31.436, 20.622], radius: 3.0}
      - {center: [31.518, 17.623], radius: 3.0}
      - {center: [31.599, 14.624], radius: 3.0}
      - {center: [31.681, 11.625], radius: 3.0}
      - {center: [31.763, 8.626], radius: 3.0}
      - {center: [31.845, 5.627], radius: 3.0}
      - {center: [31.927, 2.628], radius: 3.0}
      - {center: [30.986, 37.115], radius: 3.0}
      - {center: [30.904, 40.114], radius: 3.0}
      - {center: [30.822, 43.113], radius: 3.0}
      - {center: [30.741, 46.112], radius: 3.0}
      - {center: [30.659, 49.111], radius: 3.0}
      - {center: [19.931, 2.301], radius: 3.0}
      - {center: [19.645, 12.797], radius: 3.0}
      - {center: [19.563, 15.796], radius: 3.0}
      - {center: [19.481, 18.795], radius: 3.0}
      - {center: [19.399, 21.794], radius: 3.0}
      - {center: [19.318, 24.793], radius: 3.0}
      - {center: [19.236, 27.792], radius: 3.0}
      - {center: [19.154, 30.79], radius: 3.0}
      - {center: [19.072, 33.789], radius: 3.0}
      - {center: [18.99, 36.788], radius: 3.0}
      - {center: [18.909, 39.787], radius: 3.0}
      - {center: [18.827, 42.786], radius: 3.0}
      - {center: [18.745, 45.785], radius: 3.0}
      - {center: [18.663, 48.784], radius: 3.0}
    oracle: {waypoints: [[39.901, 20.538], [36.25, 30.0], [34.25, 31.875], [32.75, 31.875], [29.0, 31.75], [27.75, 31.5], [25.125, 26.625], [25.375, 11.0], [24.5, 9.25], [22.75, 7.625], [19.0, 7.5], [16.75, 7.5], [14.375, 9.875], [7.195, 19.646]], planned_length: 66.405, driven_length: 65.5338, optimal_time: 21.8446, step_limit: 132, oracle_steps: 81, min_clearance: 2.0737, buffer: 0.5, swept: false}
    metrics: {closest_obstacle: 2.2042, average_visibility: 5.8396, dispersion: 3.5056, characteristic_dimension: 4.5031, tortuosity: 2.0296, trap_depth: 1.0892, score: 0.5004}
  - name: offset_walls-hard-003
    dim: 2
    family: offset_walls
    tier: hard
    step_limit: 118
    start: {position: [15.107, 5.253], heading: 1.491}
    target: {center: [12.741, 35.643], radius: 2.0}
    obstacles:
      - {center: [21.56, 14.201], radius: 3.0}
      - {center: [18.569, 13.968], radius: 3.0}
      - {center: [15.578, 13.735], radius: 3.0}
      - {center: [12.587, 13.503], radius: 3.0}
      - {center: [9.596, 13.27], radius: 3.0}
      - {center: [6.605, 13.037], radius: 3.0}
      - {center: [3.614, 12.804], radius: 3.0}
      - {center: [0.623, 12.572], radius: 3.0}
      - {center: [32.028, 15.016], radius: 3.0}
      - {center: [35.019, 15.249], radius: 3.0}
      - {center: [38.01, 15.481], radius: 3.0}
      - {center: [41.001, 15.714], radius: 3.0}
      - {center: [43.992, 15.947], radius: 3.0}
      - {center: [46.983, 16.18], radius: 3.0}
      - {center: [49.974, 16.413], radius: 3.0}
      - {center: [0.0, 24.559], radius: 3.0}
      - {center: [10.468, 25.374], radius: 3.0}
      - {center: [13.459, 25.607], radius: 3.0}
      - {center: [16.45, 25.84], radius: 3.0}
      - {center: [19.441, 26.072], radius: 3.0}
      - {center: [22.432, 26.305], radius: 3.0}
      - {center: [25.423, 26.538], radius: 3.0}
      - {center: [28.414, 26.771], radius: 3.0}
      - {center: [31.405, 27.004], radius: 3.0}
      - {center: [34.396, 27.236], radius: 3.0}
      - {center: [37.387, 27.469], radius: 3.0}
      - {center: [40.378, 27.702], radius: 3.0}
      - {center: [43.369, 27.935], radius: 3.0}
      - {center: [46.36, 28.168], radius: 3.0}
      - {center: [49.351, 28.4], radius: 3.0}
    oracle: {waypoints: [[15.107, 5.253], [25.0, 9.25], [26.5, 10.75], [27.0, 12.5], [26.625, 16.375], [26.25, 18.0], [22.125, 20.25], [8.75, 19.625], [6.625, 20.75], [5.5, 22.0], [5.375, 23.625], [5.0, 27.25], [5.5, 28.75], [12.741, 35.643]], planned_length: 59.1991, driven_length: 58.6198, optimal_time: 19.5399, step_limit: 118, oracle_steps: 72, min_clearance: 1.8592, buffer: 0.5, swept: false}
    metrics: {closest_obstacle: 2.246, average_visibility: 5.7895, dispersion: 3.8739, characteristic_dimension: 4.5236, tortuosity: 1.9421, trap_depth: 1.1078, score: 0.5044}
  - name: offset_walls-hard-004
    dim: 2
    family: offset_walls
    tier: hard
    step_limit: 134
    start: {position: [12.378, 10.706], heading: 1.44}
    target: {center: [24.055, 40.946], radius: 2.0}
    obstacles:
      - {center: [22.989, 17.069], radius: 3.0}
      - {center: [20.19, 18.15], radius: 3.0}
      - {center: [17.391, 19.23], radius: 3.0}
      - {center: [14.593, 20.311], radius: 3.0}
      - {center: [11.794, 21.392], radius: 3.0}
      - {center: [8.996, 22.472], radius: 3.0}
      - {center: [6.197, 23.553], radius: 3.0}
      - {center: [3.398, 24.634], radius: 3.0}
      - {center: [0.6, 25.714], radius: 3.0}
      - {center: [32.784, 13.287], radius: 3.0}
      - {center: [35.582, 12.206], radius: 3.0}
      - {center: [38.381, 11.125], radius: 3.0}
      - {center: [41.18, 10.045], radius: 3.0}
      - {center: [43.978, 8.964], radius: 3.0}
      - {center: [46.777, 7.883], radius: 3.0}
      - {center: [49.575, 6.803], radius: 3.0}
      - {center: [4.922, 36.909], radius: 3.0}
      - {center: [2.124, 37.989], radius: 3.0}
      - {center: [14.718, 33.126], radius: 3.0}
      - {center: [17.516, 32.046], radius: 3.0}
      - {center: [20.315, 30.965], radius: 3.0}
      - {center: [23.113, 29.884], radius: 3.0}
      - {center: [25.912, 28.804], radius: 3.0}
      - {center: [28.711, 27.723], radius: 3.0}
      - {center: [31.509, 26.642], radius: 3.0}
      - {center: [34.308, 25.562], radius: 3.0}
      - {center: [37.106, 24.481], radius: 3.0}
      - {center: [39.905, 23.401], radius: 3.0}
      - {center: [42.704, 22.32], radius: 3.0}
      - {center: [45.502, 21.239], radius: 3.0}
      - {center: [48.301, 20.159], radius: 3.0}
    oracle: {waypoints: [[12.378, 10.706], [25.25, 11.5], [26.75, 12.5], [27.25, 13.5], [28.75, 17.375], [28.625, 19.25], [27.25, 21.375], [18.875, 25.125], [11.75, 27.875], [9.75, 29.75], [8.75, 32.25], [9.125, 33.375], [10.625, 37.125], [15.375, 40.875], [24.055, 40.946]], planned_length: 66.5871, driven_length: 66.932, optimal_time: 22.3107, step_limit: 134, oracle_steps: 80, min_clearance: 1.8463, buffer: 0.5, swept: false}
    metrics: {closest_obstacle: 2.2157, average_visibility: 5.8662, dispersion: 3.5522, characteristic_dimension: 4.5037, tortuosity: 2.0541, trap_depth: 1.37, score: 0.508}
  - name: offset_walls-hard-005
    dim: 2
    family: offset_walls
    tier: hard
    step_limit: 133
    start: {position: [12.568, 29.195], heading: -0.159}
    target: {center: [42.556, 39.04], radius: 2.0}
    obstacles:
      - {center: [14.642, 47.921], radius: 3.0}
      - {center: [17.917, 37.945], radius: 3.0}
      - {center: [18.853, 35.094], radius: 3.0}
      - {center: [19.789, 32.244], radius: 3.0}
      - {center: [20.725, 29.394], radius: 3.0}
      - {center: [21.66, 26.543], radius: 3.0}
      - {center: [22.596, 23.693], radius: 3.0}
      - {center: [23.532, 20.843], radius: 3.0}
      - {center: [24.468, 17.992], radius: 3.0}
      - {center: [25.404, 15.142], radius: 3.0}
      - {center: [26.339, 12.292], radius: 3.0}
      - {center: [27.275, 9.442], radius: 3.0}
      - {center: [28.211, 6.591], radius: 3.0}
      - {center: [29.147, 3.741], radius: 3.0}
      - {center: [30.083, 0.891], radius: 3.0}
      - {center: [33.53, 28.861], radius: 3.0}
      - {center: [32.594, 31.712], radius: 3.0}
      - {center: [31.658, 34.562], radius: 3.0}
      - {center: [30.722, 37.412], radius: 3.0}
      - {center: [29.786, 40.263], radius: 3.0}
      - {center: [28.851, 43.113], radius: 3.0}
      - {center: [27.915, 45.963], radius: 3.0}
      - {center: [26.979, 48.814], radius: 3.0}
      - {center: [36.805, 18.885], radius: 3.0}
      - {center: [37.741, 16.035], radius: 3.0}
      - {center: [38.677, 13.185], radius: 3.0}
      - {center: [39.612, 10.334], radius: 3.0}
      - {center: [40.548, 7.484], radius: 3.0}
      - {center: [41.484, 4.634], radius: 3.0}
      - {center: [42.42, 1.783], radius: 3.0}
    oracle: {waypoints: [[12.568, 29.195], [12.0, 39.125], [13.25, 41.75], [14.875, 42.5], [19.0, 43.875], [21.0, 43.125], [24.75, 36.75], [25.875, 32.875], [28.375, 25.75], [30.375, 23.75], [32.875, 23.125], [37.0, 24.5], [42.625, 30.875], [42.556, 39.04]], planned_length: 66.5302, driven_length: 66.2678, optimal_time: 22.0893, step_limit: 133, oracle_steps: 83, min_clearance: 1.9421, buffer: 0.5, swept: false}
    metrics: {closest_obstacle: 2.2168, average_visibility: 5.8493, dispersion: 3.4627, characteristic_dimension: 4.5248, tortuosity: 2.1079, trap_depth: 1.0517, score: 0.5007}
  - name: offset_walls-hard-006
    dim: 2
    family: offset_walls
    tier: hard
    step_limit: 125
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
    oracle: {waypoints: [[5.725, 7.971], [2.75, 20.625], [3.75, 22.125], [6.5, 25.875], [12.875, 25.125], [23.25, 18.625], [26.5, 18.625], [28.125, 19.75], [30.5, 23.5], [30.625, 26.125], [29.5, 28.25], [23.428, 35.89]], planned_length: 62.5707, driven_length: 62.1437, optimal_time: 20.7146, step_limit: 125, oracle_steps: 76, min_clearance: 1.9809, buffer: 0.5, swept: false}
    metrics: {closest_obstacle: 2.177, average_visibility: 5.6981, dispersion: 3.873, characteristic_dimension: 4.6244, tortuosity: 1.8927, trap_depth: 0.3778, score: 0.4875}
  - name: offset_walls-hard-007
    dim: 2
    family: offset_walls
    tier: hard
    step_limit: 99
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
    oracle: {waypoints: [[38.242, 10.634], [28.875, 21.0], [27.0, 21.125], [23.25, 20.75], [21.875, 20.25], [19.875, 16.125], [20.125, 8.75], [19.0, 6.625], [17.75, 5.5], [16.125, 5.375], [12.25, 5.0], [5.435, 7.591]], planned_length: 49.9456, driven_length: 49.4888, optimal_time: 16.4963, step_limit: 99, oracle_steps: 61, min_clearance: 1.9696, buffer: 0.5, swept: false}
    metrics: {closest_obstacle: 2.2078, average_visibility: 5.9099, dispersion: 3.8408, characteristic_dimension: 4.5346, tortuosity: 1.5159, trap_depth: 1.0546, score: 0.4764}
  - name: offset_walls-hard-008
    dim: 2
    family: offset_walls
    tier: hard
    step_limit: 114
    start: {position: [36.532, 31.272], heading: 2.678}
    target: {center: [6.591, 40.967], radius: 2.0}
    obstacles:
      - {center: [22.5, 17.698], radius: 3.0}
      - {center: [21.576, 14.844], radius: 3.0}
      - {center: [20.652, 11.99], radius: 3.0}
      - {center: [19.728, 9.136], radius: 3.0}
      - {center: [18.803, 6.282], radius: 3.0}
      - {center: [17.879, 3.428], radius: 3.0}
      - {center: [16.955, 0.574], radius: 3.0}
      - {center: [25.735, 27.687], radius: 3.0}
      - {center: [26.659, 30.541], radius: 3.0}
      - {center: [27.583, 33.396], radius: 3.0}
      - {center: [28.508, 36.25], radius: 3.0}
      - {center: [29.432, 39.104], radius: 3.0}
      - {center: [30.356, 41.958], radius: 3.0}
      - {center: [31.28, 44.812], radius: 3.0}
      - {center: [32.205, 47.666], radius: 3.0}
      - {center: [17.112, 40.011], radius: 3.0}
      - {center: [16.188, 37.157], radius: 3.0}
      - {center: [15.264, 34.303], radius: 3.0}
      - {center: [14.339, 31.448], radius: 3.0}
      - {center: [13.415, 28.594], radius: 3.0}
      - {center: [12.491, 25.74], radius: 3.0}
      - {center: [11.567, 22.886], radius: 3.0}
      - {center: [10.643, 20.032], radius: 3.0}
      - {center: [9.718, 17.178], radius: 3.0}
      - {center: [8.794, 14.324], radius: 3.0}
      - {center: [7.87, 11.47], radius: 3.0}
      - {center: [6.946, 8.616], radius: 3.0}
      - {center: [6.021, 5.762], radius: 3.0}
      - {center: [5.097, 2.908], radius: 3.0}
      - {center: [4.173, 0.053], radius: 3.0}
      - {center: [20.347, 50.0], radius: 3.0}
    oracle: {waypoints: [[36.532, 31.272], [29.0, 22.625], [27.0, 21.875], [25.5, 22.25], [21.75, 23.5], [20.0, 25.875], [21.75, 34.875], [23.125, 39.375], [22.875, 41.75], [22.0, 43.5], [20.875, 44.375], [16.875, 45.625], [15.25, 45.75], [6.591, 40.967]], planned_length: 57.4091, driven_length: 56.971, optimal_time: 18.9903, step_limit: 114, oracle_steps: 70, min_clearance: 1.9095, buffer: 0.5, swept: false}
    metrics: {closest_obstacle: 2.2117, average_visibility: 5.8024, dispersion: 3.8182, characteristic_dimension: 4.5248, tortuosity: 1.8242, trap_depth: 1.0305, score: 0.4966}
  - name: offset_walls-hard-009
    dim: 2
    family: offset_walls
    tier: hard
    step_limit: 131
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
    oracle: {waypoints: [[34.168, 40.669], [41.125, 32.625], [41.75, 30.625], [40.25, 27.0], [39.0, 24.75], [35.625, 23.75], [18.875, 31.0], [15.75, 30.375], [14.375, 28.75], [12.75, 25.25], [12.625, 23.25], [20.146, 11.761]], planned_length: 65.9094, driven_length: 65.4125, optimal_time: 21.8042, step_limit: 131, oracle_steps: 79, min_clearance: 1.9895, buffer: 0.5, swept: false}
    metrics: {closest_obstacle: 2.2061, average_visibility: 5.8255, dispersion: 3.5472, characteristic_dimension: 4.5145, tortuosity: 2.0514, trap_depth: 0.9606, score: 0.4991}
  - name: offset_walls-hard-010
    dim: 2
    family: offset_walls
    tier: hard
    step_limit: 132
    start: {position: [20.817, 38.47], heading: -1.801}
    target: {center: [18.58, 6.367], radius: 2.0}
    obstacles:
      - {center: [13.5, 28.632], radius: 3.0}
      - {center: [16.493, 28.424], radius: 3.0}
      - {center: [19.485, 28.215], radius: 3.0}
      - {center: [22.478, 28.007], radius: 3.0}
      - {center: [25.471, 27.798], radius: 3.0}
      - {center: [28.463, 27.59], radius: 3.0}
      - {center: [31.456, 27.381], radius: 3.0}
      - {center: [34.449, 27.172], radius: 3.0}
      - {center: [37.442, 26.964], radius: 3.0}
      - {center: [40.434, 26.755], radius: 3.0}
      - {center: [43.427, 26.547], radius: 3.0}
      - {center: [46.42, 26.338], radius: 3.0}
      - {center: [49.413, 26.13], radius: 3.0}
      - {center: [3.025, 29.362], radius: 3.0}
      - {center: [0.032, 29.571], radius: 3.0}
      - {center: [36.608, 14.993], radius: 3.0}
      - {center: [39.6, 14.784], radius: 3.0}
      - {center: [42.593, 14.576], radius: 3.0}
      - {center: [45.586, 14.367], radius: 3.0}
      - {center: [48.579, 14.159], radius: 3.0}
      - {center: [26.133, 15.723], radius: 3.0}
      - {center: [23.14, 15.931], radius: 3.0}
      - {center: [20.148, 16.14], radius: 3.0}
      - {center: [17.155, 16.348], radius: 3.0}
      - {center: [14.162, 16.557], radius: 3.0}
      - {center: [11.169, 16.765], radius: 3.0}
      - {center: [8.177, 16.974], radius: 3.0}
      - {center: [5.184, 17.183], radius: 3.0}
      - {center: [2.191, 17.391], radius: 3.0}
    oracle: {waypoints: [[20.817, 38.47], [9.625, 33.25], [8.5, 32.0], [8.375, 29.875], [8.0, 26.125], [8.875, 24.75], [13.875, 22.625], [28.25, 21.375], [30.25, 20.125], [31.5, 18.5], [31.5, 16.5], [31.125, 12.375], [23.875, 6.375], [18.58, 6.367]], planned_length: 66.6768, driven_length: 65.9899, optimal_time: 21.9966, step_limit: 132, oracle_steps: 82, min_clearance: 2.0044, buffer: 0.5, swept: false}
    metrics: {closest_obstacle: 2.2241, average_visibility: 5.8722, dispersion: 3.791, characteristic_dimension: 4.5199, tortuosity: 2.0719, trap_depth: 1.2668, score: 0.5106}
  - name: offset_walls-hard-011
    dim: 2
    family: offset_walls
    tier: hard
    step_limit: 135
    start: {position: [9.883, 30.268], heading: -0.761}
    target: {center: [43.24, 19.169], radius: 2.0}
    obstacles:
      - {center: [18.359, 19.584], radius: 3.0}
      - {center: [19.306, 22.43], radius: 3.0}
      - {center: [20.253, 25.277], radius: 3.0}
      - {center: [21.201, 28.123], radius: 3.0}
      - {center: [22.148, 30.97], radius: 3.0}
      - {center: [23.095, 33.816], radius: 3.0}
      - {center: [24.042, 36.663], radius: 3.0}
      - {center: [24.989, 39.509], radius: 3.0}
      - {center: [25.936, 42.356], radius: 3.0}
      - {center: [26.884, 45.203], radius: 3.0}
      - {center: [27.831, 48.049], radius: 3.0}
      - {center: [15.044, 9.621], radius: 3.0}
      - {center: [14.097, 6.774], radius: 3.0}
      - {center: [13.15, 3.927], radius: 3.0}
      - {center: [12.203, 1.081], radius: 3.0}
      - {center: [37.323, 38.567], radius: 3.0}
      - {center: [38.27, 41.414], radius: 3.0}
      - {center: [39.217, 44.26], radius: 3.0}
      - {center: [40.164, 47.107], radius: 3.0}
      - {center: [41.111, 49.954], radius: 3.0}
      - {center: [34.008, 28.604], radius: 3.0}
      - {center: [33.06, 25.758], radius: 3.0}
      - {center: [32.113, 22.911], radius: 3.0}
      - {center: [31.166, 20.065], radius: 3.0}
      - {center: [30.219, 17.218], radius: 3.0}
      - {center: [29.272, 14.372], radius: 3.0}
      - {center: [28.325, 11.525], radius: 3.0}
      - {center: [27.377, 8.678], radius: 3.0}
      - {center: [26.43, 5.832], radius: 3.0}
      - {center: [25.483, 2.985], radius: 3.0}
      - {center: [24.536, 0.139], radius: 3.0}
    oracle: {waypoints: [[9.883, 30.268], [13.125, 16.625], [15.5, 15.0], [19.5, 13.625], [21.75, 14.625], [25.25, 21.125], [28.875, 31.75], [30.5, 33.5], [32.875, 34.5], [34.5, 34.0], [38.0, 32.75], [43.125, 25.875], [43.24, 19.169]], planned_length: 67.8651, driven_length: 67.3653, optimal_time: 22.4551, step_limit: 135, oracle_steps: 80, min_clearance: 1.8068, buffer: 0.5, swept: false}
    metrics: {closest_obstacle: 2.2351, average_visibility: 5.9153, dispersion: 3.5531, characteristic_dimension: 4.521, tortuosity: 1.9305, trap_depth: 1.3734, score: 0.5009}
  - name: offset_walls-hard-012
    dim: 2
    family: offset_walls
    tier: hard
    step_limit: 133
    start: {position: [7.241, 37.908], heading: -0.515}
    target: {center: [38.259, 24.325], radius: 2.0}
    obstacles:
      - {center: [14.248, 28.245], radius: 3.0}
      - {center: [15.452, 30.993], radius: 3.0}
      - {center: [16.655, 33.741], radius: 3.0}
      - {center: [17.858, 36.489], radius: 3.0}
      - {center: [19.062, 39.237], radius: 3.0}
      - {center: [20.265, 41.985], radius: 3.0}
      - {center: [21.469, 44.733], radius: 3.0}
      - {center: [22.672, 47.481], radius: 3.0}
      - {center: [10.036, 18.627], radius: 3.0}
      - {center: [8.833, 15.879], radius: 3.0}
      - {center: [7.629, 13.131], radius: 3.0}
      - {center: [6.426, 10.383], radius: 3.0}
      - {center: [5.222, 7.635], radius: 3.0}
      - {center: [4.019, 4.886], radius: 3.0}
      - {center: [2.816, 2.138], radius: 3.0}
      - {center: [34.868, 45.416], radius: 3.0}
      - {center: [36.071, 48.164], radius: 3.0}
      - {center: [30.656, 35.797], radius: 3.0}
      - {center: [29.452, 33.049], radius: 3.0}
      - {center: [28.249, 30.301], radius: 3.0}
      - {center: [27.045, 27.553], radius: 3.0}
      - {center: [25.842, 24.805], radius: 3.0}
      - {center: [24.639, 22.057], radius: 3.0}
      - {center: [23.435, 19.309], radius: 3.0}
      - {center: [22.232, 16.561], radius: 3.0}
      - {center: [21.028, 13.813], radius: 3.0}
      - {center: [19.825, 11.065], radius: 3.0}
      - {center: [18.621, 8.317], radius: 3.0}
      - {center: [17.418, 5.569], radius: 3.0}
      - {center: [16.215, 2.821], radius: 3.0}
      - {center: [15.011, 0.073], radius: 3.0}
    oracle: {waypoints: [[7.241, 37.908], [8.625, 26.125], [9.875, 24.375], [13.875, 22.625], [16.375, 22.625], [18.75, 24.25], [25.875, 39.5], [27.25, 40.75], [29.875, 41.75], [31.125, 41.375], [35.125, 39.625], [38.375, 33.375], [38.259, 24.325]], planned_length: 67.0243, driven_length: 66.4371, optimal_time: 22.1457, step_limit: 133, oracle_steps: 78, min_clearance: 1.7977, buffer: 0.5, swept: false}
    metrics: {closest_obstacle: 2.2016, average_visibility: 5.8898, dispersion: 3.4519, characteristic_dimension: 4.5016, tortuosity: 1.9794, trap_depth: 0.904, score: 0.4917}
  - name: offset_walls-hard-013
    dim: 2
    family: offset_walls
    tier: hard
    step_limit: 107
    start: {position: [8.964, 41.29], heading: -0.393}
    target: {center: [44.53, 39.804], radius: 2.0}
    obstacles:
      - {center: [21.604, 34.535], radius: 3.0}
      - {center: [21.729, 37.532], radius: 3.0}
      - {center: [21.854, 40.53], radius: 3.0}
      - {center: [21.98, 43.527], radius: 3.0}
      - {center: [22.105, 46.525], radius: 3.0}
      - {center: [22.23, 49.522], radius: 3.0}
      - {center: [21.166, 24.044], radius: 3.0}
      - {center: [21.04, 21.047], radius: 3.0}
      - {center: [20.915, 18.049], radius: 3.0}
      - {center: [20.79, 15.052], radius: 3.0}
      - {center: [20.665, 12.055], radius: 3.0}
      - {center: [20.539, 9.057], radius: 3.0}
      - {center: [20.414, 6.06], radius: 3.0}
      - {center: [20.289, 3.063], radius: 3.0}
      - {center: [20.164, 0.065], radius: 3.0}
      - {center: [34.261, 50.0], radius: 3.0}
      - {center: [33.822, 39.509], radius: 3.0}
      - {center: [33.697, 36.512], radius: 3.0}
      - {center: [33.572, 33.514], radius: 3.0}
      - {center: [33.447, 30.517], radius: 3.0}
      - {center: [33.321, 27.52], radius: 3.0}
      - {center: [33.196, 24.522], radius: 3.0}
      - {center: [33.071, 21.525], radius: 3.0}
      - {center: [32.946, 18.527], radius: 3.0}
      - {center: [32.82, 15.53], radius: 3.0}
      - {center: [32.695, 12.533], radius: 3.0}
      - {center: [32.57, 9.535], radius: 3.0}
      - {center: [32.445, 6.538], radius: 3.0}
      - {center: [32.319, 3.541], radius: 3.0}
      - {center: [32.194, 0.543], radius: 3.0}
    oracle: {waypoints: [[8.964, 41.29], [17.625, 30.0], [19.0, 29.375], [23.25, 29.25], [25.25, 29.75], [27.75, 35.0], [28.125, 41.5], [29.75, 44.0], [31.375, 44.875], [35.625, 44.625], [37.5, 44.25], [44.53, 39.804]], planned_length: 53.6936, driven_length: 53.3757, optimal_time: 17.7919, step_limit: 107, oracle_steps: 64, min_clearance: 1.9464, buffer: 0.5, swept: false}
    metrics: {closest_obstacle: 2.2131, average_visibility: 5.9581, dispersion: 3.5278, characteristic_dimension: 4.5092, tortuosity: 1.5084, trap_depth: 1.077, score: 0.469}
  - name: offset_walls-hard-014
    dim: 2
    family: offset_walls
    tier: hard
    step_limit: 130
    start: {position: [41.229, 19.695], heading: -2.922}
    target: {center: [10.402, 22.347], radius: 2.0}
    obstacles:
      - {center: [31.003, 2.376], radius: 3.0}
      - {center: [31.903, 12.837], radius: 3.0}
      - {center: [32.16, 15.826], radius: 3.0}
      - {center: [32.417, 18.815], radius: 3.0}
      - {center: [32.674, 21.804], radius: 3.0}
      - {center: [32.931, 24.793], radius: 3.0}
      - {center: [33.188, 27.782], radius: 3.0}
      - {center: [33.446, 30.771], radius: 3.0}
      - {center: [33.703, 33.76], radius: 3.0}
      - {center: [33.96, 36.749], radius: 3.0}
      - {center: [34.217, 39.738], radius: 3.0}
      - {center: [34.474, 42.727], radius: 3.0}
      - {center: [34.731, 45.716], radius: 3.0}
      - {center: [34.988, 48.705], radius: 3.0}
      - {center: [21.104, 27.316], radius: 3.0}
      - {center: [20.847, 24.327], radius: 3.0}
      - {center: [20.59, 21.338], radius: 3.0}
      - {center: [20.333, 18.349], radius: 3.0}
      - {center: [20.075, 15.36], radius: 3.0}
      - {center: [19.818, 12.371], radius: 3.0}
      - {center: [19.561, 9.382], radius: 3.0}
      - {center: [19.304, 6.393], radius: 3.0}
      - {center: [19.047, 3.404], radius: 3.0}
      - {center: [18.79, 0.415], radius: 3.0}
      - {center: [22.004, 37.777], radius: 3.0}
      - {center: [22.261, 40.766], radius: 3.0}
      - {center: [22.518, 43.755], radius: 3.0}
      - {center: [22.775, 46.744], radius: 3.0}
      - {center: [23.032, 49.733], radius: 3.0}
    oracle: {waypoints: [[41.229, 19.695], [36.625, 9.125], [34.5, 7.375], [30.375, 7.625], [28.5, 7.875], [26.0, 11.75], [26.875, 29.0], [25.75, 31.125], [24.5, 32.25], [20.75, 32.625], [19.0, 32.75], [17.0, 31.75], [10.402, 22.347]], planned_length: 65.5221, driven_length: 64.976, optimal_time: 21.6587, step_limit: 130, oracle_steps: 79, min_clearance: 2.0123, buffer: 0.5, swept: false}
    metrics: {closest_obstacle: 2.2015, average_visibility: 5.8021, dispersion: 3.6288, characteristic_dimension: 4.5318, tortuosity: 2.1177, trap_depth: 1.471, score: 0.516}
  - name: offset_walls-hard-015
    dim: 2
    family: offset_walls
    tier: hard
    step_limit: 133
    start: {position: [40.615, 10.386], heading: 2.627}
    target: {center: [17.606, 32.117], radius: 2.0}
    obstacles:
      - {center: [22.116, 3.199], radius: 3.0}
      - {center: [20.056, 1.018], radius: 3.0}
      - {center: [29.326, 10.833], radius: 3.0}
      - {center: [31.386, 13.014], radius: 3.0}
      - {center: [33.446, 15.195], radius: 3.0}
      - {center: [35.506, 17.376], radius: 3.0}
      - {center: [37.566, 19.557], radius: 3.0}
      - {center: [39.626, 21.738], radius: 3.0}
      - {center: [41.686, 23.919], radius: 3.0}
      - {center: [43.745, 26.1], radius: 3.0}
      - {center: [45.805, 28.281], radius: 3.0}
      - {center: [47.865, 30.462], radius: 3.0}
      - {center: [49.925, 32.643], radius: 3.0}
      - {center: [29.872, 28.887], radius: 3.0}
      - {center: [27.812, 26.706], radius: 3.0}
      - {center: [25.752, 24.525], radius: 3.0}
      - {center: [23.692, 22.344], radius: 3.0}
      - {center: [21.632, 20.163], radius: 3.0}
      - {center: [19.572, 17.982], radius: 3.0}
      - {center: [17.512, 15.801], radius: 3.0}
      - {center: [15.452, 13.62], radius: 3.0}
      - {center: [13.392, 11.439], radius: 3.0}
      - {center: [11.332, 9.258], radius: 3.0}
      - {center: [9.272, 7.077], radius: 3.0}
      - {center: [7.213, 4.896], radius: 3.0}
      - {center: [5.153, 2.715], radius: 3.0}
      - {center: [3.093, 0.534], radius: 3.0}
      - {center: [37.081, 36.52], radius: 3.0}
      - {center: [39.141, 38.701], radius: 3.0}
      - {center: [41.201, 40.882], radius: 3.0}
      - {center: [43.261, 43.063], radius: 3.0}
      - {center: [45.321, 45.244], radius: 3.0}
      - {center: [47.381, 47.425], radius: 3.0}
      - {center: [49.441, 49.606], radius: 3.0}
    oracle: {waypoints: [[40.615, 10.386], [30.75, 5.0], [28.5, 4.875], [27.0, 5.875], [23.5, 9.125], [24.375, 14.25], [35.0, 25.75], [35.875, 28.125], [35.625, 30.625], [34.375, 31.875], [31.5, 34.5], [29.375, 34.875], [17.606, 32.117]], planned_length: 65.8782, driven_length: 66.0168, optimal_time: 22.0056, step_limit: 133, oracle_steps: 81, min_clearance: 2.0723, buffer: 0.5, swept: false}
    metrics: {closest_obstacle: 2.2159, average_visibility: 5.7886, dispersion: 3.7132, characteristic_dimension: 4.5033, tortuosity: 2.0815, trap_depth: 1.5729, score: 0.5191}
  - name: offset_walls-hard-016
    dim: 2
    family: offset_walls
    tier: hard
    step_limit: 132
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
    oracle: {waypoints: [[22.823, 40.265], [35.5, 34.5], [36.25, 33.0], [37.0, 29.25], [37.125, 27.75], [35.75, 25.625], [29.375, 23.375], [27.875, 23.25], [18.0, 21.375], [15.875, 20.0], [14.625, 17.875], [15.25, 14.0], [15.75, 11.75], [21.125, 9.125], [28.249, 9.144]], planned_length: 66.1131, driven_length: 65.9411, optimal_time: 21.9804, step_limit: 132, oracle_steps: 81, min_clearance: 1.9026, buffer: 0.5, swept: false}
    metrics: {closest_obstacle: 2.232, average_visibility: 5.8201, dispersion: 3.5714, characteristic_dimension: 4.624, tortuosity: 2.0928, trap_depth: 0.7928, score: 0.4949}
  - name: offset_walls-hard-017
    dim: 2
    family: offset_walls
    tier: hard
    step_limit: 130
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
    oracle: {waypoints: [[7.946, 43.106], [13.375, 28.625], [14.625, 27.625], [18.875, 26.375], [20.875, 26.625], [24.25, 30.875], [28.375, 43.25], [30.75, 45.375], [32.625, 45.75], [35.875, 44.75], [37.875, 44.125], [41.125, 36.875], [41.156, 32.471]], planned_length: 64.9271, driven_length: 64.7968, optimal_time: 21.5989, step_limit: 130, oracle_steps: 78, min_clearance: 1.8185, buffer: 0.5, swept: false}
    metrics: {closest_obstacle: 2.2169, average_visibility: 5.8729, dispersion: 3.341, characteristic_dimension: 4.5276, tortuosity: 1.8619, trap_depth: 1.019, score: 0.4863}
  - name: offset_walls-hard-018
    dim: 2
    family: offset_walls
    tier: hard
    step_limit: 111
    start: {position: [34.29, 10.461], heading: 1.359}
    target: {center: [41.009, 42.124], radius: 2.0}
    obstacles:
      - {center: [19.312, 25.381], radius: 3.0}
      - {center: [16.378, 26.004], radius: 3.0}
      - {center: [13.443, 26.626], radius: 3.0}
      - {center: [10.508, 27.249], radius: 3.0}
      - {center: [7.574, 27.872], radius: 3.0}
      - {center: [4.639, 28.494], radius: 3.0}
      - {center: [1.704, 29.117], radius: 3.0}
      - {center: [29.584, 23.202], radius: 3.0}
      - {center: [32.518, 22.579], radius: 3.0}
      - {center: [35.453, 21.956], radius: 3.0}
      - {center: [38.388, 21.333], radius: 3.0}
      - {center: [41.322, 20.711], radius: 3.0}
      - {center: [44.257, 20.088], radius: 3.0}
      - {center: [47.192, 19.465], radius: 3.0}
      - {center: [39.729, 33.316], radius: 3.0}
      - {center: [36.794, 33.939], radius: 3.0}
      - {center: [33.859, 34.561], radius: 3.0}
      - {center: [30.925, 35.184], radius: 3.0}
      - {center: [27.99, 35.807], radius: 3.0}
      - {center: [25.055, 36.43], radius: 3.0}
      - {center: [22.121, 37.052], radius: 3.0}
      - {center: [19.186, 37.675], radius: 3.0}
      - {center: [16.251, 38.298], radius: 3.0}
      - {center: [13.317, 38.92], radius: 3.0}
      - {center: [10.382, 39.543], radius: 3.0}
      - {center: [7.447, 40.166], radius: 3.0}
      - {center: [4.513, 40.788], radius: 3.0}
      - {center: [1.578, 41.411], radius: 3.0}
      - {center: [50.0, 31.137], radius: 3.0}
    oracle: {waypoints: [[34.29, 10.461], [24.5, 20.0], [24.0, 22.25], [25.0, 26.75], [27.625, 28.875], [40.625, 27.375], [43.0, 28.25], [44.375, 29.75], [45.25, 33.75], [45.375, 35.375], [41.009, 42.124]], planned_length: 55.3754, driven_length: 55.1086, optimal_time: 18.3695, step_limit: 111, oracle_steps: 67, min_clearance: 1.759, buffer: 0.5, swept: false}
    metrics: {closest_obstacle: 2.1987, average_visibility: 5.8593, dispersion: 3.713, characteristic_dimension: 4.6379, tortuosity: 1.7108, trap_depth: 1.0083, score: 0.4851}
  - name: offset_walls-hard-019
    dim: 2
    family: offset_walls
    tier: hard
    step_limit: 128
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
    oracle: {waypoints: [[40.202, 28.228], [28.75, 19.25], [26.625, 19.25], [22.75, 20.5], [21.0, 22.375], [21.5, 29.125], [24.5, 40.375], [23.625, 43.0], [22.125, 44.375], [17.875, 45.625], [15.875, 45.375], [6.82, 38.065]], planned_length: 64.6096, driven_length: 63.9688, optimal_time: 21.3229, step_limit: 128, oracle_steps: 77, min_clearance: 1.8129, buffer: 0.5, swept: false}
    metrics: {closest_obstacle: 2.1934, average_visibility: 5.8563, dispersion: 3.4769, characteristic_dimension: 4.5463, tortuosity: 1.8565, trap_depth: 1.0364, score: 0.4901}
  - name: offset_walls-hard-020
    dim: 2
    family: offset_walls
    tier: hard
    step_limit: 131
    start: {position: [39.766, 11.004], heading: 1.8}
    target: {center: [24.776, 38.75], radius: 2.0}
    obstacles:
      - {center: [19.481, 12.681], radius: 3.0}
      - {center: [16.841, 11.255], radius: 3.0}
      - {center: [14.202, 9.828], radius: 3.0}
      - {center: [11.562, 8.402], radius: 3.0}
      - {center: [8.923, 6.976], radius: 3.0}
      - {center: [6.284, 5.55], radius: 3.0}
      - {center: [3.644, 4.124], radius: 3.0}
      - {center: [1.005, 2.698], radius: 3.0}
      - {center: [28.719, 17.672], radius: 3.0}
      - {center: [31.358, 19.098], radius: 3.0}
      - {center: [33.997, 20.524], radius: 3.0}
      - {center: [36.637, 21.95], radius: 3.0}
      - {center: [39.276, 23.376], radius: 3.0}
      - {center: [41.916, 24.802], radius: 3.0}
      - {center: [44.555, 26.228], radius: 3.0}
      - {center: [47.194, 27.654], radius: 3.0}
      - {center: [49.834, 29.08], radius: 3.0}
      - {center: [34.892, 34.646], radius: 3.0}
      - {center: [32.252, 33.22], radius: 3.0}
      - {center: [29.613, 31.794], radius: 3.0}
      - {center: [26.974, 30.368], radius: 3.0}
      - {center: [24.334, 28.942], radius: 3.0}
      - {center: [21.695, 27.516], radius: 3.0}
      - {center: [19.055, 26.09], radius: 3.0}
      - {center: [16.416, 24.664], radius: 3.0}
      - {center: [13.777, 23.238], radius: 3.0}
      - {center: [11.137, 21.812], radius: 3.0}
      - {center: [8.498, 20.386], radius: 3.0}
      - {center: [5.858, 18.96], radius: 3.0}
      - {center: [3.219, 17.534], radius: 3.0}
      - {center: [0.579, 16.108], radius: 3.0}
      - {center: [44.13, 39.637], radius: 3.0}
      - {center: [46.769, 41.063], radius: 3.0}
      - {center: [49.409, 42.489], radius: 3.0}
    oracle: {waypoints: [[39.766, 11.004], [26.75, 12.0], [25.375, 12.875], [24.625, 14.125], [22.875, 17.5], [23.125, 19.875], [26.25, 22.875], [39.25, 30.5], [40.625, 32.875], [41.0, 34.5], [39.125, 37.875], [38.125, 39.75], [36.25, 40.5], [34.375, 40.625], [24.776, 38.75]], planned_length: 65.8114, driven_length: 65.0564, optimal_time: 21.6855, step_limit: 131, oracle_steps: 79, min_clearance: 1.8486, buffer: 0.5, swept: false}
    metrics: {closest_obstacle: 2.2309, average_visibility: 5.8177, dispersion: 3.6075, characteristic_dimension: 4.5436, tortuosity: 2.0868, trap_depth: 1.2478, score: 0.5076}
  - name: offset_walls-hard-021
    dim: 2
    family: offset_walls
    tier: hard
    step_limit: 131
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
    oracle: {waypoints: [[13.172, 39.08], [23.125, 42.875], [25.125, 42.75], [27.0, 41.5], [29.5, 37.75], [29.5, 34.875], [14.25, 23.0], [13.25, 20.875], [13.0, 19.125], [14.125, 17.375], [18.125, 13.125], [30.128, 13.173]], planned_length: 65.6556, driven_length: 65.4492, optimal_time: 21.8164, step_limit: 131, oracle_steps: 81, min_clearance: 1.867, buffer: 0.5, swept: false}
    metrics: {closest_obstacle: 2.0276, average_visibility: 5.8084, dispersion: 3.5833, characteristic_dimension: 4.6444, tortuosity: 2.1205, trap_depth: 1.6182, score: 0.5221}
  - name: offset_walls-hard-022
    dim: 2
    family: offset_walls
    tier: hard
    step_limit: 133
    start: {position: [14.696, 18.768], heading: 0.372}
    target: {center: [43.864, 31.5], radius: 2.0}
    obstacles:
      - {center: [17.962, 38.609], radius: 3.0}
      - {center: [16.762, 41.358], radius: 3.0}
      - {center: [15.562, 44.108], radius: 3.0}
      - {center: [14.362, 46.857], radius: 3.0}
      - {center: [13.162, 49.607], radius: 3.0}
      - {center: [22.163, 28.986], radius: 3.0}
      - {center: [23.363, 26.236], radius: 3.0}
      - {center: [24.563, 23.487], radius: 3.0}
      - {center: [25.763, 20.737], radius: 3.0}
      - {center: [26.963, 17.988], radius: 3.0}
      - {center: [28.163, 15.238], radius: 3.0}
      - {center: [29.364, 12.489], radius: 3.0}
      - {center: [30.564, 9.739], radius: 3.0}
      - {center: [31.764, 6.99], radius: 3.0}
      - {center: [32.964, 4.24], radius: 3.0}
      - {center: [34.164, 1.491], radius: 3.0}
      - {center: [38.561, 21.414], radius: 3.0}
      - {center: [37.361, 24.163], radius: 3.0}
      - {center: [36.161, 26.913], radius: 3.0}
      - {center: [34.961, 29.662], radius: 3.0}
      - {center: [33.761, 32.412], radius: 3.0}
      - {center: [32.561, 35.161], radius: 3.0}
      - {center: [31.36, 37.911], radius: 3.0}
      - {center: [30.16, 40.66], radius: 3.0}
      - {center: [28.96, 43.41], radius: 3.0}
      - {center: [27.76, 46.159], radius: 3.0}
      - {center: [26.56, 48.909], radius: 3.0}
      - {center: [42.762, 11.791], radius: 3.0}
      - {center: [43.962, 9.041], radius: 3.0}
      - {center: [45.162, 6.292], radius: 3.0}
      - {center: [46.362, 3.542], radius: 3.0}
      - {center: [47.562, 0.793], radius: 3.0}
    oracle: {waypoints: [[14.696, 18.768], [16.5, 31.0], [17.5, 32.625], [19.0, 33.375], [22.75, 34.875], [24.875, 34.375], [26.25, 33.375], [30.25, 26.0], [30.875, 24.0], [33.625, 18.0], [35.5, 16.25], [37.5, 15.5], [39.125, 15.875], [42.5, 17.375], [44.25, 19.5], [43.864, 31.5]], planned_length: 65.7778, driven_length: 66.1587, optimal_time: 22.0529, step_limit: 133, oracle_steps: 79, min_clearance: 1.9086, buffer: 0.5, swept: false}
    metrics: {closest_obstacle: 2.21, average_visibility: 5.7852, dispersion: 4.0, characteristic_dimension: 4.5026, tortuosity: 2.0668, trap_depth: 1.196, score: 0.5158}
  - name: offset_walls-hard-023
    dim: 2
    family: offset_walls
    tier: hard
    step_limit: 135
    start: {position: [8.848, 17.702], heading: 0.145}
    target: {center: [41.699, 29.794], radius: 2.0}
    obstacles:
      - {center: [13.377, 37.493], radius: 3.0}
      - {center: [12.341, 40.308], radius: 3.0}
      - {center: [11.305, 43.123], radius: 3.0}
      - {center: [10.268, 45.939], radius: 3.0}
      - {center: [9.232, 48.754], radius: 3.0}
      - {center: [17.004, 27.639], radius: 3.0}
      - {center: [18.04, 24.824], radius: 3.0}
      - {center: [19.077, 22.008], radius: 3.0}
      - {center: [20.113, 19.193], radius: 3.0}
      - {center: [21.149, 16.378], radius: 3.0}
      - {center: [22.186, 13.562], radius: 3.0}
      - {center: [23.222, 10.747], radius: 3.0}
      - {center: [24.258, 7.931], radius: 3.0}
      - {center: [25.294, 5.116], radius: 3.0}
      - {center: [26.331, 2.301], radius: 3.0}
      - {center: [32.929, 19.115], radius: 3.0}
      - {center: [31.893, 21.93], radius: 3.0}
      - {center: [30.856, 24.746], radius: 3.0}
      - {center: [29.82, 27.561], radius: 3.0}
      - {center: [28.784, 30.376], radius: 3.0}
      - {center: [27.747, 33.192], radius: 3.0}
      - {center: [26.711, 36.007], radius: 3.0}
      - {center: [25.675, 38.822], radius: 3.0}
      - {center: [24.639, 41.638], radius: 3.0}
      - {center: [23.602, 44.453], radius: 3.0}
      - {center: [22.566, 47.268], radius: 3.0}
      - {center: [36.556, 9.261], radius: 3.0}
      - {center: [37.592, 6.446], radius: 3.0}
      - {center: [38.628, 3.631], radius: 3.0}
      - {center: [39.665, 0.815], radius: 3.0}
    oracle: {waypoints: [[8.848, 17.702], [11.625, 30.375], [12.5, 31.5], [14.0, 32.125], [18.0, 33.625], [20.0, 32.875], [23.875, 26.75], [27.625, 16.25], [29.25, 14.375], [31.625, 13.25], [32.375, 13.25], [36.25, 14.75], [37.75, 15.5], [41.625, 27.375], [41.699, 29.794]], planned_length: 67.4321, driven_length: 67.1562, optimal_time: 22.3854, step_limit: 135, oracle_steps: 82, min_clearance: 1.9299, buffer: 0.5, swept: false}
    metrics: {closest_obstacle: 2.2296, average_visibility: 5.8872, dispersion: 3.4096, characteristic_dimension: 4.507, tortuosity: 1.9263, trap_depth: 1.1149, score: 0.4926}
  - name: offset_walls-hard-024
    dim: 2
    family: offset_walls
    tier: hard
    step_limit: 136
    start: {position: [38.6, 20.185], heading: 2.288}
    target: {center: [12.42, 44.041], radius: 2.0}
    obstacles:
      - {center: [32.976, 33.69], radius: 3.0}
      - {center: [30.956, 31.472], radius: 3.0}
      - {center: [28.935, 29.255], radius: 3.0}
      - {center: [26.914, 27.037], radius: 3.0}
      - {center: [24.894, 24.82], radius: 3.0}
      - {center: [22.873, 22.602], radius: 3.0}
      - {center: [20.853, 20.385], radius: 3.0}
      - {center: [18.832, 18.167], radius: 3.0}
      - {center: [16.811, 15.95], radius: 3.0}
      - {center: [14.791, 13.732], radius: 3.0}
      - {center: [12.77, 11.515], radius: 3.0}
      - {center: [10.75, 9.297], radius: 3.0}
      - {center: [8.729, 7.08], radius: 3.0}
      - {center: [6.708, 4.862], radius: 3.0}
      - {center: [4.688, 2.645], radius: 3.0}
      - {center: [2.667, 0.427], radius: 3.0}
      - {center: [40.048, 41.451], radius: 3.0}
      - {center: [42.069, 43.668], radius: 3.0}
      - {center: [44.089, 45.886], radius: 3.0}
      - {center: [46.11, 48.103], radius: 3.0}
      - {center: [7.942, 24.032], radius: 3.0}
      - {center: [5.921, 21.815], radius: 3.0}
      - {center: [3.9, 19.597], radius: 3.0}
      - {center: [1.88, 17.38], radius: 3.0}
      - {center: [15.014, 31.793], radius: 3.0}
      - {center: [17.034, 34.011], radius: 3.0}
      - {center: [19.055, 36.228], radius: 3.0}
      - {center: [21.075, 38.446], radius: 3.0}
      - {center: [23.096, 40.663], radius: 3.0}
      - {center: [25.117, 42.881], radius: 3.0}
      - {center: [27.137, 45.098], radius: 3.0}
      - {center: [29.158, 47.316], radius: 3.0}
      - {center: [31.178, 49.533], radius: 3.0}
    oracle: {waypoints: [[38.6, 20.185], [38.875, 34.875], [38.0, 36.25], [34.25, 39.625], [29.875, 38.875], [18.125, 26.625], [15.375, 25.75], [13.625, 26.0], [10.375, 28.875], [9.125, 30.625], [9.375, 33.875], [12.42, 44.041]], planned_length: 67.7957, driven_length: 67.7863, optimal_time: 22.5954, step_limit: 136, oracle_steps: 81, min_clearance: 1.9007, buffer: 0.5, swept: false}
    metrics: {closest_obstacle: 2.2366, average_visibility: 5.8918, dispersion: 3.4579, characteristic_dimension: 4.5088, tortuosity: 1.9141, trap_depth: 1.0538, score: 0.4913}
  - name: offset_walls-hard-025
    dim: 2
    family: offset_walls
    tier: hard
    step_limit: 132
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
    oracle: {waypoints: [[30.785, 43.337], [39.0, 36.0], [40.0, 33.75], [40.125, 32.75], [38.375, 29.0], [36.5, 26.875], [29.125, 28.0], [18.25, 33.0], [16.25, 33.125], [13.5, 32.125], [12.625, 30.5], [10.875, 26.625], [11.75, 24.0], [17.165, 13.68]], planned_length: 66.3352, driven_length: 65.6664, optimal_time: 21.8888, step_limit: 132, oracle_steps: 80, min_clearance: 2.0699, buffer: 0.5, swept: false}
    metrics: {closest_obstacle: 2.1277, average_visibility: 5.8376, dispersion: 3.5581, characteristic_dimension: 4.5068, tortuosity: 2.0326, trap_depth: 1.2695, score: 0.5082}
  - name: offset_walls-hard-026
    dim: 2
    family: offset_walls
    tier: hard
    step_limit: 114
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
    oracle: {waypoints: [[15.985, 13.893], [25.375, 19.625], [26.375, 21.375], [26.125, 24.0], [25.75, 27.25], [21.875, 29.625], [9.5, 28.625], [7.0, 29.625], [5.5, 31.25], [5.125, 35.0], [5.0, 36.75], [5.5, 38.0], [12.755, 43.827]], planned_length: 56.9644, driven_length: 56.5536, optimal_time: 18.8512, step_limit: 114, oracle_steps: 71, min_clearance: 1.94, buffer: 0.5, swept: false}
    metrics: {closest_obstacle: 2.245, average_visibility: 5.785, dispersion: 3.8603, characteristic_dimension: 4.5476, tortuosity: 1.892, trap_depth: 0.8068, score: 0.4944}
  - name: offset_walls-hard-027
    dim: 2
    family: offset_walls
    tier: hard
    step_limit: 129
    start: {position: [10.794, 27.023], heading: -0.167}
    target: {center: [43.484, 36.749], radius: 2.0}
    obstacles:
      - {center: [24.991, 25.015], radius: 3.0}
      - {center: [24.136, 27.89], radius: 3.0}
      - {center: [23.28, 30.766], radius: 3.0}
      - {center: [22.425, 33.641], radius: 3.0}
      - {center: [21.569, 36.516], radius: 3.0}
      - {center: [20.714, 39.392], radius: 3.0}
      - {center: [19.858, 42.267], radius: 3.0}
      - {center: [19.003, 45.143], radius: 3.0}
      - {center: [18.147, 48.018], radius: 3.0}
      - {center: [27.986, 14.951], radius: 3.0}
      - {center: [28.842, 12.075], radius: 3.0}
      - {center: [29.697, 9.2], radius: 3.0}
      - {center: [30.553, 6.325], radius: 3.0}
      - {center: [31.408, 3.449], radius: 3.0}
      - {center: [32.264, 0.574], radius: 3.0}
      - {center: [30.077, 50.0], radius: 3.0}
      - {center: [33.072, 39.936], radius: 3.0}
      - {center: [33.927, 37.061], radius: 3.0}
      - {center: [34.783, 34.185], radius: 3.0}
      - {center: [35.638, 31.31], radius: 3.0}
      - {center: [36.494, 28.434], radius: 3.0}
      - {center: [37.349, 25.559], radius: 3.0}
      - {center: [38.205, 22.684], radius: 3.0}
      - {center: [39.061, 19.808], radius: 3.0}
      - {center: [39.916, 16.933], radius: 3.0}
      - {center: [40.772, 14.057], radius: 3.0}
      - {center: [41.627, 11.182], radius: 3.0}
      - {center: [42.483, 8.306], radius: 3.0}
      - {center: [43.338, 5.431], radius: 3.0}
      - {center: [44.194, 2.556], radius: 3.0}
    oracle: {waypoints: [[10.794, 27.023], [23.25, 19.25], [25.0, 19.5], [29.0, 20.75], [30.75, 23.25], [30.0, 29.25], [27.125, 40.75], [27.875, 43.0], [29.375, 44.375], [33.625, 45.625], [35.625, 45.375], [37.5, 44.0], [43.484, 36.749]], planned_length: 64.1718, driven_length: 64.102, optimal_time: 21.3673, step_limit: 129, oracle_steps: 75, min_clearance: 1.8644, buffer: 0.5, swept: false}
    metrics: {closest_obstacle: 2.1988, average_visibility: 5.842, dispersion: 3.5581, characteristic_dimension: 4.5434, tortuosity: 1.8815, trap_depth: 0.811, score: 0.4879}
  - name: offset_walls-hard-028
    dim: 2
    family: offset_walls
    tier: hard
    step_limit: 130
    start: {position: [30.997, 16.007], heading: 1.917}
    target: {center: [12.551, 41.68], radius: 2.0}
    obstacles:
      - {center: [9.952, 14.046], radius: 3.0}
      - {center: [7.516, 12.295], radius: 3.0}
      - {center: [5.079, 10.545], radius: 3.0}
      - {center: [2.643, 8.794], radius: 3.0}
      - {center: [0.206, 7.044], radius: 3.0}
      - {center: [18.479, 20.173], radius: 3.0}
      - {center: [20.916, 21.923], radius: 3.0}
      - {center: [23.352, 23.673], radius: 3.0}
      - {center: [25.788, 25.424], radius: 3.0}
      - {center: [28.225, 27.174], radius: 3.0}
      - {center: [30.661, 28.925], radius: 3.0}
      - {center: [33.097, 30.675], radius: 3.0}
      - {center: [35.534, 32.426], radius: 3.0}
      - {center: [37.97, 34.176], radius: 3.0}
      - {center: [40.406, 35.927], radius: 3.0}
      - {center: [42.843, 37.677], radius: 3.0}
      - {center: [45.279, 39.428], radius: 3.0}
      - {center: [47.715, 41.178], radius: 3.0}
      - {center: [22.441, 37.795], radius: 3.0}
      - {center: [20.005, 36.045], radius: 3.0}
      - {center: [17.568, 34.294], radius: 3.0}
      - {center: [15.132, 32.544], radius: 3.0}
      - {center: [12.695, 30.793], radius: 3.0}
      - {center: [10.259, 29.043], radius: 3.0}
      - {center: [7.823, 27.292], radius: 3.0}
      - {center: [5.386, 25.542], radius: 3.0}
      - {center: [2.95, 23.791], radius: 3.0}
      - {center: [0.514, 22.041], radius: 3.0}
      - {center: [30.968, 43.922], radius: 3.0}
      - {center: [33.404, 45.672], radius: 3.0}
      - {center: [35.841, 47.423], radius: 3.0}
      - {center: [38.277, 49.173], radius: 3.0}
    oracle: {waypoints: [[30.997, 16.007], [18.125, 14.125], [16.5, 14.5], [15.375, 15.5], [12.75, 19.125], [12.625, 21.75], [27.25, 34.25], [28.125, 35.75], [28.5, 38.375], [26.125, 41.625], [25.0, 43.25], [23.25, 43.75], [20.5, 43.5], [12.551, 41.68]], planned_length: 65.6504, driven_length: 64.9142, optimal_time: 21.6381, step_limit: 130, oracle_steps: 80, min_clearance: 1.9081, buffer: 0.5, swept: false}
    metrics: {closest_obstacle: 2.0023, average_visibility: 5.8211, dispersion: 3.8333, characteristic_dimension: 4.6079, tortuosity: 2.0767, trap_depth: 1.8008, score: 0.531}
  - name: offset_walls-hard-029
    dim: 2
    family: offset_walls
    tier: hard
    step_limit: 134
    start: {position: [14.866, 30.52], heading: -0.613}
    target: {center: [39.065, 5.141], radius: 2.0}
    obstacles:
      - {center: [18.813, 17.731], radius: 3.0}
      - {center: [20.984, 19.802], radius: 3.0}
      - {center: [23.155, 21.872], radius: 3.0}
      - {center: [25.327, 23.942], radius: 3.0}
      - {center: [27.498, 26.012], radius: 3.0}
      - {center: [29.669, 28.083], radius: 3.0}
      - {center: [31.84, 30.153], radius: 3.0}
      - {center: [34.011, 32.223], radius: 3.0}
      - {center: [36.183, 34.293], radius: 3.0}
      - {center: [38.354, 36.363], radius: 3.0}
      - {center: [40.525, 38.434], radius: 3.0}
      - {center: [42.696, 40.504], radius: 3.0}
      - {center: [44.867, 42.574], radius: 3.0}
      - {center: [47.038, 44.644], radius: 3.0}
      - {center: [49.21, 46.715], radius: 3.0}
      - {center: [11.214, 10.485], radius: 3.0}
      - {center: [9.043, 8.415], radius: 3.0}
      - {center: [6.871, 6.345], radius: 3.0}
      - {center: [4.7, 4.275], radius: 3.0}
      - {center: [2.529, 2.204], radius: 3.0}
      - {center: [0.358, 0.134], radius: 3.0}
      - {center: [44.463, 25.608], radius: 3.0}
      - {center: [46.635, 27.679], radius: 3.0}
      - {center: [48.806, 29.749], radius: 3.0}
      - {center: [36.864, 18.363], radius: 3.0}
      - {center: [34.693, 16.292], radius: 3.0}
      - {center: [32.522, 14.222], radius: 3.0}
      - {center: [30.351, 12.152], radius: 3.0}
      - {center: [28.18, 10.082], radius: 3.0}
      - {center: [26.008, 8.011], radius: 3.0}
      - {center: [23.837, 5.941], radius: 3.0}
      - {center: [21.666, 3.871], radius: 3.0}
      - {center: [19.495, 1.801], radius: 3.0}
    oracle: {waypoints: [[14.866, 30.52], [12.875, 16.75], [13.625, 15.625], [17.125, 11.875], [21.625, 12.375], [33.75, 23.5], [36.125, 24.375], [38.625, 24.125], [41.375, 21.25], [42.75, 19.75], [42.625, 16.625], [39.065, 5.141]], planned_length: 67.5854, driven_length: 66.7402, optimal_time: 22.2467, step_limit: 134, oracle_steps: 82, min_clearance: 2.0651, buffer: 0.5, swept: false}
    metrics: {closest_obstacle: 2.23, average_visibility: 5.8805, dispersion: 3.4779, characteristic_dimension: 4.5015, tortuosity: 1.9273, trap_depth: 1.0125, score: 0.4919}
  - name: offset_walls-hard-030
    dim: 2
    family: offset_walls
    tier: hard
    step_limit: 99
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
    oracle: {waypoints: [[44.049, 42.324], [32.5, 35.75], [31.75, 34.0], [31.625, 30.375], [31.625, 28.625], [33.125, 26.875], [38.625, 25.375], [42.125, 24.875], [44.0, 23.5], [44.875, 21.875], [44.625, 17.625], [42.491, 8.847]], planned_length: 49.5731, driven_length: 49.1138, optimal_time: 16.3713, step_limit: 99, oracle_steps: 60, min_clearance: 1.9256, buffer: 0.5, swept: false}
    metrics: {closest_obstacle: 2.1886, average_visibility: 5.9494, dispersion: 3.75, characteristic_dimension: 4.5092, tortuosity: 1.4792, trap_depth: 1.1006, score: 0.4729}
  - name: offset_walls-hard-031
    dim: 2
    family: offset_walls
    tier: hard
    step_limit: 131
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
    oracle: {waypoints: [[14.295, 7.736], [7.25, 19.0], [7.375, 20.625], [9.0, 24.5], [11.0, 26.25], [17.625, 25.25], [28.875, 20.75], [31.75, 20.875], [33.875, 22.0], [35.375, 25.625], [35.875, 27.25], [35.625, 29.0], [33.625, 31.5], [26.039, 36.638]], planned_length: 65.6286, driven_length: 65.2412, optimal_time: 21.7471, step_limit: 131, oracle_steps: 79, min_clearance: 1.885, buffer: 0.5, swept: false}
    metrics: {closest_obstacle: 2.2145, average_visibility: 5.8003, dispersion: 3.553, characteristic_dimension: 4.5015, tortuosity: 2.1037, trap_depth: 0.8218, score: 0.4985}
  - name: offset_walls-hard-032
    dim: 2
    family: offset_walls
    tier: hard
    step_limit: 131
    start: {position: [32.155, 9.961], heading: 2.471}
    target: {center: [12.906, 37.58], radius: 2.0}
    obstacles:
      - {center: [13.001, 8.9], radius: 3.0}
      - {center: [10.539, 7.185], radius: 3.0}
      - {center: [8.078, 5.47], radius: 3.0}
      - {center: [5.617, 3.754], radius: 3.0}
      - {center: [3.156, 2.039], radius: 3.0}
      - {center: [0.695, 0.324], radius: 3.0}
      - {center: [21.615, 14.904], radius: 3.0}
      - {center: [24.076, 16.619], radius: 3.0}
      - {center: [26.537, 18.335], radius: 3.0}
      - {center: [28.999, 20.05], radius: 3.0}
      - {center: [31.46, 21.765], radius: 3.0}
      - {center: [33.921, 23.481], radius: 3.0}
      - {center: [36.382, 25.196], radius: 3.0}
      - {center: [38.843, 26.912], radius: 3.0}
      - {center: [41.305, 28.627], radius: 3.0}
      - {center: [43.766, 30.342], radius: 3.0}
      - {center: [46.227, 32.058], radius: 3.0}
      - {center: [48.688, 33.773], radius: 3.0}
      - {center: [25.829, 32.468], radius: 3.0}
      - {center: [23.368, 30.753], radius: 3.0}
      - {center: [20.907, 29.037], radius: 3.0}
      - {center: [18.445, 27.322], radius: 3.0}
      - {center: [15.984, 25.607], radius: 3.0}
      - {center: [13.523, 23.891], radius: 3.0}
      - {center: [11.062, 22.176], radius: 3.0}
      - {center: [8.601, 20.461], radius: 3.0}
      - {center: [6.139, 18.745], radius: 3.0}
      - {center: [3.678, 17.03], radius: 3.0}
      - {center: [1.217, 15.315], radius: 3.0}
      - {center: [34.443, 38.472], radius: 3.0}
      - {center: [36.904, 40.187], radius: 3.0}
      - {center: [39.366, 41.902], radius: 3.0}
      - {center: [41.827, 43.618], radius: 3.0}
      - {center: [44.288, 45.333], radius: 3.0}
      - {center: [46.749, 47.048], radius: 3.0}
      - {center: [49.211, 48.764], radius: 3.0}
    oracle: {waypoints: [[32.155, 9.961], [20.0, 9.125], [18.625, 10.0], [15.75, 14.125], [16.125, 16.75], [31.0, 29.75], [31.75, 31.375], [31.625, 33.25], [29.25, 36.75], [27.5, 38.25], [12.906, 37.58]], planned_length: 66.0612, driven_length: 65.291, optimal_time: 21.7637, step_limit: 131, oracle_steps: 79, min_clearance: 1.9106, buffer: 0.5, swept: false}
    metrics: {closest_obstacle: 2.0027, average_visibility: 5.8543, dispersion: 3.5263, characteristic_dimension: 4.6276, tortuosity: 1.9623, trap_depth: 0.9383, score: 0.4983}
  - name: offset_walls-hard-033
    dim: 2
    family: offset_walls
    tier: hard
    step_limit: 130
    start: {position: [19.714, 38.834], heading: -0.902}
    target: {center: [38.195, 13.416], radius: 2.0}
    obstacles:
      - {center: [18.704, 28.368], radius: 3.0}
      - {center: [21.13, 30.132], radius: 3.0}
      - {center: [23.557, 31.896], radius: 3.0}
      - {center: [25.983, 33.66], radius: 3.0}
      - {center: [28.409, 35.425], radius: 3.0}
      - {center: [30.836, 37.189], radius: 3.0}
      - {center: [33.262, 38.953], radius: 3.0}
      - {center: [35.689, 40.717], radius: 3.0}
      - {center: [38.115, 42.481], radius: 3.0}
      - {center: [40.542, 44.245], radius: 3.0}
      - {center: [42.968, 46.01], radius: 3.0}
      - {center: [45.395, 47.774], radius: 3.0}
      - {center: [47.821, 49.538], radius: 3.0}
      - {center: [10.211, 22.193], radius: 3.0}
      - {center: [7.785, 20.429], radius: 3.0}
      - {center: [5.358, 18.665], radius: 3.0}
      - {center: [2.932, 16.901], radius: 3.0}
      - {center: [0.505, 15.136], radius: 3.0}
      - {center: [45.172, 32.775], radius: 3.0}
      - {center: [47.598, 34.54], radius: 3.0}
      - {center: [36.679, 26.601], radius: 3.0}
      - {center: [34.253, 24.837], radius: 3.0}
      - {center: [31.826, 23.072], radius: 3.0}
      - {center: [29.4, 21.308], radius: 3.0}
      - {center: [26.974, 19.544], radius: 3.0}
      - {center: [24.547, 17.78], radius: 3.0}
      - {center: [22.121, 16.016], radius: 3.0}
      - {center: [19.694, 14.252], radius: 3.0}
      - {center: [17.268, 12.487], radius: 3.0}
      - {center: [14.841, 10.723], radius: 3.0}
      - {center: [12.415, 8.959], radius: 3.0}
      - {center: [9.988, 7.195], radius: 3.0}
      - {center: [7.562, 5.431], radius: 3.0}
      - {center: [5.136, 3.666], radius: 3.0}
      - {center: [2.709, 1.902], radius: 3.0}
      - {center: [0.283, 0.138], radius: 3.0}
    oracle: {waypoints: [[19.714, 38.834], [13.125, 30.625], [12.625, 27.875], [13.5, 26.5], [16.875, 22.625], [22.5, 23.625], [34.25, 32.125], [36.375, 32.625], [38.375, 32.375], [39.75, 31.25], [42.0, 28.125], [42.625, 25.75], [38.195, 13.416]], planned_length: 65.6924, driven_length: 64.9152, optimal_time: 21.6384, step_limit: 130, oracle_steps: 81, min_clearance: 1.9789, buffer: 0.5, swept: false}
    metrics: {closest_obstacle: 2.1512, average_visibility: 5.8008, dispersion: 3.5682, characteristic_dimension: 4.6, tortuosity: 2.0904, trap_depth: 1.3544, score: 0.5114}
  - name: offset_walls-hard-034
    dim: 2
    family: offset_walls
    tier: hard
    step_limit: 128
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
    oracle: {waypoints: [[19.667, 8.53], [29.0, 14.5], [30.0, 16.375], [29.875, 17.75], [29.125, 21.75], [27.375, 23.625], [23.75, 24.375], [10.0, 22.375], [7.0, 23.375], [5.625, 25.0], [5.0, 28.5], [4.75, 30.5], [6.0, 32.5], [14.675, 40.674]], planned_length: 63.9554, driven_length: 63.7133, optimal_time: 21.2378, step_limit: 128, oracle_steps: 75, min_clearance: 1.8528, buffer: 0.5, swept: false}
    metrics: {closest_obstacle: 2.2244, average_visibility: 5.826, dispersion: 3.6265, characteristic_dimension: 4.5964, tortuosity: 1.9661, trap_depth: 0.7137, score: 0.4896}
  - name: offset_walls-hard-035
    dim: 2
    family: offset_walls
    tier: hard
    step_limit: 130
    start: {position: [25.154, 34.694], heading: -1.334}
    target: {center: [40.62, 6.652], radius: 2.0}
    obstacles:
      - {center: [23.636, 24.515], radius: 3.0}
      - {center: [26.263, 25.964], radius: 3.0}
      - {center: [28.89, 27.413], radius: 3.0}
      - {center: [31.517, 28.862], radius: 3.0}
      - {center: [34.144, 30.311], radius: 3.0}
      - {center: [36.771, 31.759], radius: 3.0}
      - {center: [39.398, 33.208], radius: 3.0}
      - {center: [42.025, 34.657], radius: 3.0}
      - {center: [44.652, 36.106], radius: 3.0}
      - {center: [47.279, 37.555], radius: 3.0}
      - {center: [49.906, 39.004], radius: 3.0}
      - {center: [14.442, 19.444], radius: 3.0}
      - {center: [11.815, 17.995], radius: 3.0}
      - {center: [9.188, 16.546], radius: 3.0}
      - {center: [6.561, 15.097], radius: 3.0}
      - {center: [3.934, 13.648], radius: 3.0}
      - {center: [1.307, 12.2], radius: 3.0}
      - {center: [50.0, 25.352], radius: 3.0}
      - {center: [40.806, 20.281], radius: 3.0}
      - {center: [38.179, 18.832], radius: 3.0}
      - {center: [35.552, 17.383], radius: 3.0}
      - {center: [32.925, 15.934], radius: 3.0}
      - {center: [30.298, 14.485], radius: 3.0}
      - {center: [27.671, 13.036], radius: 3.0}
      - {center: [25.044, 11.587], radius: 3.0}
      - {center: [22.417, 10.138], radius: 3.0}
      - {center: [19.79, 8.69], radius: 3.0}
      - {center: [17.163, 7.241], radius: 3.0}
      - {center: [14.536, 5.792], radius: 3.0}
      - {center: [11.91, 4.343], radius: 3.0}
      - {center: [9.283, 2.894], radius: 3.0}
      - {center: [6.656, 1.445], radius: 3.0}
    oracle: {waypoints: [[25.154, 34.694], [18.125, 27.0], [17.625, 24.875], [18.0, 23.875], [19.875, 20.5], [21.5, 18.875], [28.875, 20.375], [39.375, 26.125], [42.25, 26.125], [43.875, 25.375], [44.75, 24.0], [46.625, 20.5], [46.625, 18.75], [40.62, 6.652]], planned_length: 64.8501, driven_length: 64.8564, optimal_time: 21.6188, step_limit: 130, oracle_steps: 80, min_clearance: 1.9897, buffer: 0.5, swept: false}
    metrics: {closest_obstacle: 2.1021, average_visibility: 5.7383, dispersion: 3.7548, characteristic_dimension: 4.5516, tortuosity: 2.025, trap_depth: 1.061, score: 0.5095}
  - name: offset_walls-hard-036
    dim: 2
    family: offset_walls
    tier: hard
    step_limit: 130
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
    oracle: {waypoints: [[40.453, 37.824], [42.625, 26.125], [41.875, 24.125], [37.875, 21.5], [34.0, 21.625], [24.5, 34.25], [23.25, 35.875], [21.125, 37.125], [18.75, 37.5], [15.375, 35.25], [13.75, 34.125], [13.125, 31.875], [13.375, 29.875], [15.05, 20.568]], planned_length: 65.2563, driven_length: 64.7097, optimal_time: 21.5699, step_limit: 130, oracle_steps: 79, min_clearance: 1.9488, buffer: 0.5, swept: false}
    metrics: {closest_obstacle: 2.2241, average_visibility: 5.7959, dispersion: 3.6882, characteristic_dimension: 4.6466, tortuosity: 2.1249, trap_depth: 1.2541, score: 0.51}
  - name: offset_walls-hard-037
    dim: 2
    family: offset_walls
    tier: hard
    step_limit: 120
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
    oracle: {waypoints: [[20.248, 7.41], [28.375, 16.75], [28.75, 18.5], [28.375, 19.875], [26.625, 23.5], [24.375, 25.0], [18.125, 23.625], [10.5, 20.25], [7.875, 20.375], [5.875, 21.5], [5.125, 23.0], [3.5, 26.5], [5.553, 38.768]], planned_length: 59.9604, driven_length: 59.6213, optimal_time: 19.8738, step_limit: 120, oracle_steps: 73, min_clearance: 1.8436, buffer: 0.5, swept: false}
    metrics: {closest_obstacle: 2.1908, average_visibility: 5.7842, dispersion: 3.8257, characteristic_dimension: 4.5093, tortuosity: 1.7314, trap_depth: 1.1132, score: 0.4951}
  - name: offset_walls-hard-038
    dim: 2
    family: offset_walls
    tier: hard
    step_limit: 120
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
    oracle: {waypoints: [[12.836, 26.703], [24.125, 20.625], [26.125, 21.0], [29.5, 23.0], [30.875, 24.75], [29.375, 31.5], [25.125, 39.75], [25.25, 42.375], [26.5, 44.25], [29.875, 46.125], [31.75, 46.75], [43.891, 43.664]], planned_length: 60.4455, driven_length: 59.8822, optimal_time: 19.9607, step_limit: 120, oracle_steps: 72, min_clearance: 1.8842, buffer: 0.5, swept: false}
    metrics: {closest_obstacle: 2.2051, average_visibility: 5.7889, dispersion: 3.8354, characteristic_dimension: 4.5469, tortuosity: 1.7082, trap_depth: 0.8956, score: 0.4877}
  - name: offset_walls-hard-039
    dim: 2
    family: offset_walls
    tier: hard
    step_limit: 134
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
    oracle: {waypoints: [[9.757, 29.894], [16.125, 40.5], [17.25, 41.5], [19.25, 41.75], [23.25, 41.75], [24.5, 41.125], [26.75, 36.625], [26.625, 21.625], [27.625, 19.375], [29.0, 18.0], [30.75, 17.625], [34.75, 17.625], [36.0, 18.0], [44.125, 28.375], [44.145, 29.574]], planned_length: 67.1994, driven_length: 66.6885, optimal_time: 22.2295, step_limit: 134, oracle_steps: 81, min_clearance: 1.9245, buffer: 0.5, swept: false}
    metrics: {closest_obstacle: 2.2272, average_visibility: 5.8777, dispersion: 3.5333, characteristic_dimension: 4.4998, tortuosity: 1.9541, trap_depth: 1.2037, score: 0.4989}
  - name: offset_walls-hard-040
    dim: 2
    family: offset_walls
    tier: hard
    step_limit: 133
    start: {position: [21.961, 7.863], heading: 1.091}
    target: {center: [34.684, 38.754], radius: 2.0}
    obstacles:
      - {center: [10.289, 22.199], radius: 3.0}
      - {center: [7.515, 23.341], radius: 3.0}
      - {center: [4.741, 24.484], radius: 3.0}
      - {center: [1.967, 25.626], radius: 3.0}
      - {center: [19.998, 18.2], radius: 3.0}
      - {center: [22.772, 17.058], radius: 3.0}
      - {center: [25.546, 15.915], radius: 3.0}
      - {center: [28.32, 14.773], radius: 3.0}
      - {center: [31.093, 13.63], radius: 3.0}
      - {center: [33.867, 12.488], radius: 3.0}
      - {center: [36.641, 11.345], radius: 3.0}
      - {center: [39.415, 10.203], radius: 3.0}
      - {center: [42.189, 9.06], radius: 3.0}
      - {center: [44.963, 7.918], radius: 3.0}
      - {center: [47.737, 6.775], radius: 3.0}
      - {center: [37.05, 24.155], radius: 3.0}
      - {center: [34.277, 25.297], radius: 3.0}
      - {center: [31.503, 26.44], radius: 3.0}
      - {center: [28.729, 27.582], radius: 3.0}
      - {center: [25.955, 28.725], radius: 3.0}
      - {center: [23.181, 29.867], radius: 3.0}
      - {center: [20.407, 31.01], radius: 3.0}
      - {center: [17.633, 32.152], radius: 3.0}
      - {center: [14.859, 33.295], radius: 3.0}
      - {center: [12.085, 34.437], radius: 3.0}
      - {center: [9.311, 35.58], radius: 3.0}
      - {center: [6.537, 36.722], radius: 3.0}
      - {center: [3.763, 37.865], radius: 3.0}
      - {center: [0.989, 39.007], radius: 3.0}
      - {center: [46.759, 20.156], radius: 3.0}
      - {center: [49.533, 19.013], radius: 3.0}
    oracle: {waypoints: [[21.961, 7.863], [14.625, 15.5], [14.125, 17.5], [14.75, 19.25], [16.375, 22.875], [18.875, 24.125], [26.5, 22.0], [35.875, 18.25], [38.75, 18.375], [40.75, 19.375], [41.25, 20.5], [42.75, 24.125], [42.875, 25.625], [34.684, 38.754]], planned_length: 66.5376, driven_length: 66.2435, optimal_time: 22.0812, step_limit: 133, oracle_steps: 81, min_clearance: 1.9224, buffer: 0.5, swept: false}
    metrics: {closest_obstacle: 2.2184, average_visibility: 5.8424, dispersion: 3.4851, characteristic_dimension: 4.5018, tortuosity: 1.9916, trap_depth: 0.8991, score: 0.4934}
  - name: offset_walls-hard-041
    dim: 2
    family: offset_walls
    tier: hard
    step_limit: 132
    start: {position: [28.914, 41.568], heading: -1.622}
    target: {center: [42.074, 11.817], radius: 2.0}
    obstacles:
      - {center: [49.11, 38.028], radius: 3.0}
      - {center: [39.507, 33.78], radius: 3.0}
      - {center: [36.764, 32.567], radius: 3.0}
      - {center: [34.02, 31.353], radius: 3.0}
      - {center: [31.277, 30.139], radius: 3.0}
      - {center: [28.533, 28.926], radius: 3.0}
      - {center: [25.79, 27.712], radius: 3.0}
      - {center: [23.046, 26.498], radius: 3.0}
      - {center: [20.302, 25.285], radius: 3.0}
      - {center: [17.559, 24.071], radius: 3.0}
      - {center: [14.815, 22.858], radius: 3.0}
      - {center: [12.072, 21.644], radius: 3.0}
      - {center: [9.328, 20.43], radius: 3.0}
      - {center: [6.585, 19.217], radius: 3.0}
      - {center: [3.841, 18.003], radius: 3.0}
      - {center: [1.098, 16.79], radius: 3.0}
      - {center: [32.016, 17.345], radius: 3.0}
      - {center: [34.759, 18.558], radius: 3.0}
      - {center: [37.503, 19.772], radius: 3.0}
      - {center: [40.247, 20.985], radius: 3.0}
      - {center: [42.99, 22.199], radius: 3.0}
      - {center: [45.734, 23.413], radius: 3.0}
      - {center: [48.477, 24.626], radius: 3.0}
      - {center: [22.413, 13.097], radius: 3.0}
      - {center: [19.67, 11.883], radius: 3.0}
      - {center: [16.926, 10.67], radius: 3.0}
      - {center: [14.183, 9.456], radius: 3.0}
      - {center: [11.439, 8.242], radius: 3.0}
      - {center: [8.696, 7.029], radius: 3.0}
      - {center: [5.952, 5.815], radius: 3.0}
      - {center: [3.208, 4.602], radius: 3.0}
      - {center: [0.465, 3.388], radius: 3.0}
    oracle: {waypoints: [[28.914, 41.568], [42.25, 39.125], [43.5, 37.75], [45.25, 33.875], [45.125, 31.625], [43.0, 28.875], [28.375, 22.125], [26.625, 20.0], [26.125, 18.0], [27.625, 14.25], [28.375, 12.875], [30.625, 11.5], [42.074, 11.817]], planned_length: 66.0142, driven_length: 65.8525, optimal_time: 21.9508, step_limit: 132, oracle_steps: 79, min_clearance: 1.8968, buffer: 0.5, swept: false}
    metrics: {closest_obstacle: 2.2265, average_visibility: 5.8107, dispersion: 3.4135, characteristic_dimension: 4.5029, tortuosity: 2.0292, trap_depth: 1.3159, score: 0.5038}
  - name: offset_walls-hard-042
    dim: 2
    family: offset_walls
    tier: hard
    step_limit: 133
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
    oracle: {waypoints: [[11.261, 43.796], [4.0, 33.625], [3.625, 31.75], [5.375, 28.0], [6.875, 26.0], [9.375, 25.375], [14.375, 26.875], [25.25, 31.75], [27.125, 31.875], [30.0, 30.875], [30.875, 29.25], [32.375, 26.0], [32.375, 24.25], [25.485, 12.145]], planned_length: 66.7887, driven_length: 66.2558, optimal_time: 22.0853, step_limit: 133, oracle_steps: 78, min_clearance: 1.9191, buffer: 0.5, swept: false}
    metrics: {closest_obstacle: 2.2132, average_visibility: 5.8243, dispersion: 3.5836, characteristic_dimension: 4.5032, tortuosity: 1.9247, trap_depth: 0.8842, score: 0.4927}
  - name: offset_walls-hard-043
    dim: 2
    family: offset_walls
    tier: hard
    step_limit: 129
    start: {position: [40.734, 38.767], heading: -2.546}
    target: {center: [7.303, 27.967], radius: 2.0}
    obstacles:
      - {center: [27.934, 40.008], radius: 3.0}
      - {center: [28.857, 37.154], radius: 3.0}
      - {center: [29.779, 34.299], radius: 3.0}
      - {center: [30.701, 31.444], radius: 3.0}
      - {center: [31.623, 28.59], radius: 3.0}
      - {center: [32.545, 25.735], radius: 3.0}
      - {center: [33.468, 22.88], radius: 3.0}
      - {center: [34.39, 20.025], radius: 3.0}
      - {center: [35.312, 17.171], radius: 3.0}
      - {center: [36.234, 14.316], radius: 3.0}
      - {center: [37.157, 11.461], radius: 3.0}
      - {center: [38.079, 8.606], radius: 3.0}
      - {center: [39.001, 5.752], radius: 3.0}
      - {center: [39.923, 2.897], radius: 3.0}
      - {center: [40.846, 0.042], radius: 3.0}
      - {center: [24.707, 50.0], radius: 3.0}
      - {center: [23.439, 14.886], radius: 3.0}
      - {center: [24.362, 12.032], radius: 3.0}
      - {center: [25.284, 9.177], radius: 3.0}
      - {center: [26.206, 6.322], radius: 3.0}
      - {center: [27.128, 3.467], radius: 3.0}
      - {center: [28.051, 0.613], radius: 3.0}
      - {center: [20.212, 24.878], radius: 3.0}
      - {center: [19.289, 27.733], radius: 3.0}
      - {center: [18.367, 30.587], radius: 3.0}
      - {center: [17.445, 33.442], radius: 3.0}
      - {center: [16.523, 36.297], radius: 3.0}
      - {center: [15.601, 39.152], radius: 3.0}
      - {center: [14.678, 42.006], radius: 3.0}
      - {center: [13.756, 44.861], radius: 3.0}
      - {center: [12.834, 47.716], radius: 3.0}
    oracle: {waypoints: [[40.734, 38.767], [29.75, 45.75], [27.75, 45.5], [24.0, 44.25], [22.25, 42.0], [23.375, 34.375], [26.25, 25.125], [25.625, 22.25], [24.25, 20.625], [20.75, 19.5], [18.5, 19.125], [16.375, 20.25], [7.303, 27.967]], planned_length: 64.5715, driven_length: 64.193, optimal_time: 21.3977, step_limit: 129, oracle_steps: 77, min_clearance: 1.8437, buffer: 0.5, swept: false}
    metrics: {closest_obstacle: 2.2157, average_visibility: 5.8665, dispersion: 3.5, characteristic_dimension: 4.5263, tortuosity: 1.838, trap_depth: 0.4785, score: 0.4758}
  - name: offset_walls-hard-044
    dim: 2
    family: offset_walls
    tier: hard
    step_limit: 134
    start: {position: [18.58, 14.033], heading: 1.212}
    target: {center: [38.837, 41.664], radius: 2.0}
    obstacles:
      - {center: [12.571, 33.998], radius: 3.0}
      - {center: [10.152, 35.771], radius: 3.0}
      - {center: [7.732, 37.545], radius: 3.0}
      - {center: [5.313, 39.319], radius: 3.0}
      - {center: [2.893, 41.093], radius: 3.0}
      - {center: [0.474, 42.867], radius: 3.0}
      - {center: [21.039, 27.79], radius: 3.0}
      - {center: [23.459, 26.016], radius: 3.0}
      - {center: [25.878, 24.242], radius: 3.0}
      - {center: [28.298, 22.468], radius: 3.0}
      - {center: [30.717, 20.695], radius: 3.0}
      - {center: [33.137, 18.921], radius: 3.0}
      - {center: [35.556, 17.147], radius: 3.0}
      - {center: [37.975, 15.373], radius: 3.0}
      - {center: [40.395, 13.6], radius: 3.0}
      - {center: [42.814, 11.826], radius: 3.0}
      - {center: [45.234, 10.052], radius: 3.0}
      - {center: [47.653, 8.278], radius: 3.0}
      - {center: [39.022, 29.486], radius: 3.0}
      - {center: [36.602, 31.259], radius: 3.0}
      - {center: [34.183, 33.033], radius: 3.0}
      - {center: [31.763, 34.807], radius: 3.0}
      - {center: [29.344, 36.581], radius: 3.0}
      - {center: [26.925, 38.354], radius: 3.0}
      - {center: [24.505, 40.128], radius: 3.0}
      - {center: [22.086, 41.902], radius: 3.0}
      - {center: [19.666, 43.676], radius: 3.0}
      - {center: [17.247, 45.449], radius: 3.0}
      - {center: [14.827, 47.223], radius: 3.0}
      - {center: [12.408, 48.997], radius: 3.0}
      - {center: [47.49, 23.277], radius: 3.0}
      - {center: [49.909, 21.504], radius: 3.0}
    oracle: {waypoints: [[18.58, 14.033], [15.0, 28.125], [16.0, 29.75], [18.75, 33.375], [23.125, 33.375], [37.25, 23.75], [39.875, 23.5], [41.875, 24.5], [44.25, 27.75], [45.125, 29.375], [44.625, 31.75], [38.837, 41.664]], planned_length: 67.1162, driven_length: 66.5, optimal_time: 22.1667, step_limit: 134, oracle_steps: 80, min_clearance: 1.8952, buffer: 0.5, swept: false}
    metrics: {closest_obstacle: 2.1992, average_visibility: 5.8431, dispersion: 3.6667, characteristic_dimension: 4.5949, tortuosity: 1.959, trap_depth: 1.097, score: 0.4996}
  - name: offset_walls-hard-045
    dim: 2
    family: offset_walls
    tier: hard
    step_limit: 106
    start: {position: [11.128, 43.189], heading: 0.41}
    target: {center: [44.419, 39.768], radius: 2.0}
    obstacles:
      - {center: [22.892, 34.746], radius: 3.0}
      - {center: [23.198, 37.73], radius: 3.0}
      - {center: [23.505, 40.715], radius: 3.0}
      - {center: [23.812, 43.699], radius: 3.0}
      - {center: [24.118, 46.683], radius: 3.0}
      - {center: [24.425, 49.667], radius: 3.0}
      - {center: [21.818, 24.301], radius: 3.0}
      - {center: [21.512, 21.317], radius: 3.0}
      - {center: [21.205, 18.332], radius: 3.0}
      - {center: [20.898, 15.348], radius: 3.0}
      - {center: [20.592, 12.364], radius: 3.0}
      - {center: [20.285, 9.38], radius: 3.0}
      - {center: [19.979, 6.395], radius: 3.0}
      - {center: [19.672, 3.411], radius: 3.0}
      - {center: [19.365, 0.427], radius: 3.0}
      - {center: [36.522, 50.0], radius: 3.0}
      - {center: [35.449, 39.555], radius: 3.0}
      - {center: [35.142, 36.571], radius: 3.0}
      - {center: [34.836, 33.586], radius: 3.0}
      - {center: [34.529, 30.602], radius: 3.0}
      - {center: [34.222, 27.618], radius: 3.0}
      - {center: [33.916, 24.634], radius: 3.0}
      - {center: [33.609, 21.649], radius: 3.0}
      - {center: [33.302, 18.665], radius: 3.0}
      - {center: [32.996, 15.681], radius: 3.0}
      - {center: [32.689, 12.696], radius: 3.0}
      - {center: [32.383, 9.712], radius: 3.0}
      - {center: [32.076, 6.728], radius: 3.0}
      - {center: [31.769, 3.744], radius: 3.0}
      - {center: [31.463, 0.759], radius: 3.0}
    oracle: {waypoints: [[11.128, 43.189], [18.375, 30.75], [19.75, 29.75], [23.75, 29.375], [25.375, 29.25], [26.75, 30.125], [29.0, 35.0], [29.75, 41.5], [30.875, 43.5], [32.0, 44.5], [33.75, 45.0], [37.625, 44.625], [39.5, 44.0], [44.419, 39.768]], planned_length: 53.2641, driven_length: 52.8698, optimal_time: 17.6233, step_limit: 106, oracle_steps: 66, min_clearance: 1.9032, buffer: 0.5, swept: false}
    metrics: {closest_obstacle: 2.2322, average_visibility: 5.9125, dispersion: 3.6093, characteristic_dimension: 4.5426, tortuosity: 1.5916, trap_depth: 1.2729, score: 0.4811}
  - name: offset_walls-hard-046
    dim: 2
    family: offset_walls
    tier: hard
    step_limit: 119
    start: {position: [37.961, 39.281], heading: -1.633}
    target: {center: [34.966, 8.613], radius: 2.0}
    obstacles:
      - {center: [30.263, 31.227], radius: 3.0}
      - {center: [33.249, 30.935], radius: 3.0}
      - {center: [36.235, 30.644], radius: 3.0}
      - {center: [39.221, 30.352], radius: 3.0}
      - {center: [42.206, 30.061], radius: 3.0}
      - {center: [45.192, 29.769], radius: 3.0}
      - {center: [48.178, 29.477], radius: 3.0}
      - {center: [19.813, 32.247], radius: 3.0}
      - {center: [16.827, 32.539], radius: 3.0}
      - {center: [13.841, 32.831], radius: 3.0}
      - {center: [10.855, 33.122], radius: 3.0}
      - {center: [7.87, 33.414], radius: 3.0}
      - {center: [4.884, 33.705], radius: 3.0}
      - {center: [1.898, 33.997], radius: 3.0}
      - {center: [50.0, 17.242], radius: 3.0}
      - {center: [39.55, 18.263], radius: 3.0}
      - {center: [36.564, 18.555], radius: 3.0}
      - {center: [33.578, 18.846], radius: 3.0}
      - {center: [30.592, 19.138], radius: 3.0}
      - {center: [27.607, 19.429], radius: 3.0}
      - {center: [24.621, 19.721], radius: 3.0}
      - {center: [21.635, 20.012], radius: 3.0}
      - {center: [18.649, 20.304], radius: 3.0}
      - {center: [15.663, 20.596], radius: 3.0}
      - {center: [12.678, 20.887], radius: 3.0}
      - {center: [9.692, 21.179], radius: 3.0}
      - {center: [6.706, 21.47], radius: 3.0}
      - {center: [3.72, 21.762], radius: 3.0}
      - {center: [0.734, 22.053], radius: 3.0}
    oracle: {waypoints: [[37.961, 39.281], [27.125, 36.375], [25.375, 34.625], [25.125, 32.625], [24.75, 28.75], [26.25, 26.75], [33.125, 24.875], [35.25, 24.625], [41.75, 23.875], [43.75, 22.625], [45.0, 20.875], [44.875, 18.75], [44.5, 15.0], [42.5, 13.0], [34.966, 8.613]], planned_length: 59.8644, driven_length: 59.1698, optimal_time: 19.7233, step_limit: 119, oracle_steps: 73, min_clearance: 2.0213, buffer: 0.5, swept: false}
    metrics: {closest_obstacle: 2.2498, average_visibility: 5.8037, dispersion: 3.7095, characteristic_dimension: 4.5406, tortuosity: 1.9428, trap_depth: 1.3169, score: 0.5053}
  - name: offset_walls-hard-047
    dim: 2
    family: offset_walls
    tier: hard
    step_limit: 134
    start: {position: [30.488, 13.68], heading: 2.335}
    target: {center: [5.066, 37.826], radius: 2.0}
    obstacles:
      - {center: [9.877, 8.47], radius: 3.0}
      - {center: [7.811, 6.294], radius: 3.0}
      - {center: [5.745, 4.119], radius: 3.0}
      - {center: [3.679, 1.944], radius: 3.0}
      - {center: [17.108, 16.083], radius: 3.0}
      - {center: [19.174, 18.258], radius: 3.0}
      - {center: [21.24, 20.433], radius: 3.0}
      - {center: [23.307, 22.608], radius: 3.0}
      - {center: [25.373, 24.783], radius: 3.0}
      - {center: [27.439, 26.958], radius: 3.0}
      - {center: [29.505, 29.134], radius: 3.0}
      - {center: [31.571, 31.309], radius: 3.0}
      - {center: [33.637, 33.484], radius: 3.0}
      - {center: [35.703, 35.659], radius: 3.0}
      - {center: [37.769, 37.834], radius: 3.0}
      - {center: [39.835, 40.01], radius: 3.0}
      - {center: [41.901, 42.185], radius: 3.0}
      - {center: [43.967, 44.36], radius: 3.0}
      - {center: [46.033, 46.535], radius: 3.0}
      - {center: [48.099, 48.71], radius: 3.0}
      - {center: [17.705, 34.135], radius: 3.0}
      - {center: [15.639, 31.96], radius: 3.0}
      - {center: [13.573, 29.785], radius: 3.0}
      - {center: [11.507, 27.61], radius: 3.0}
      - {center: [9.441, 25.434], radius: 3.0}
      - {center: [7.375, 23.259], radius: 3.0}
      - {center: [5.309, 21.084], radius: 3.0}
      - {center: [3.242, 18.909], radius: 3.0}
      - {center: [1.176, 16.734], radius: 3.0}
      - {center: [24.936, 41.748], radius: 3.0}
      - {center: [27.002, 43.923], radius: 3.0}
      - {center: [29.068, 46.099], radius: 3.0}
      - {center: [31.134, 48.274], radius: 3.0}
    oracle: {waypoints: [[30.488, 13.68], [16.375, 10.125], [14.75, 11.125], [11.25, 14.375], [12.0, 19.25], [23.125, 31.5], [23.75, 34.375], [22.875, 36.5], [20.0, 39.125], [19.0, 40.0], [17.25, 40.125], [5.066, 37.826]], planned_length: 67.3338, driven_length: 66.5281, optimal_time: 22.176, step_limit: 134, oracle_steps: 81, min_clearance: 1.8685, buffer: 0.5, swept: false}
    metrics: {closest_obstacle: 2.2328, average_visibility: 5.8763, dispersion: 3.4834, characteristic_dimension: 4.5029, tortuosity: 1.9205, trap_depth: 1.4225, score: 0.5014}
  - name: offset_walls-hard-048
    dim: 2
    family: offset_walls
    tier: hard
    step_limit: 123
    start: {position: [37.429, 38.922], heading: 2.804}
    target: {center: [6.647, 33.339], radius: 2.0}
    obstacles:
      - {center: [31.773, 20.62], radius: 3.0}
      - {center: [32.309, 17.668], radius: 3.0}
      - {center: [32.844, 14.716], radius: 3.0}
      - {center: [33.379, 11.764], radius: 3.0}
      - {center: [33.915, 8.813], radius: 3.0}
      - {center: [34.45, 5.861], radius: 3.0}
      - {center: [34.985, 2.909], radius: 3.0}
      - {center: [29.9, 30.951], radius: 3.0}
      - {center: [29.364, 33.903], radius: 3.0}
      - {center: [28.829, 36.855], radius: 3.0}
      - {center: [28.293, 39.807], radius: 3.0}
      - {center: [27.758, 42.759], radius: 3.0}
      - {center: [27.223, 45.711], radius: 3.0}
      - {center: [26.687, 48.663], radius: 3.0}
      - {center: [16.123, 39.669], radius: 3.0}
      - {center: [16.658, 36.717], radius: 3.0}
      - {center: [17.194, 33.765], radius: 3.0}
      - {center: [17.729, 30.813], radius: 3.0}
      - {center: [18.264, 27.861], radius: 3.0}
      - {center: [18.8, 24.909], radius: 3.0}
      - {center: [19.335, 21.957], radius: 3.0}
      - {center: [19.87, 19.006], radius: 3.0}
      - {center: [20.406, 16.054], radius: 3.0}
      - {center: [20.941, 13.102], radius: 3.0}
      - {center: [21.476, 10.15], radius: 3.0}
      - {center: [22.012, 7.198], radius: 3.0}
      - {center: [22.547, 4.246], radius: 3.0}
      - {center: [23.083, 1.295], radius: 3.0}
      - {center: [14.249, 50.0], radius: 3.0}
    oracle: {waypoints: [[37.429, 38.922], [35.0, 27.75], [32.875, 26.125], [28.75, 25.5], [27.625, 25.375], [25.875, 26.5], [23.75, 31.125], [21.625, 42.125], [20.0, 44.25], [18.625, 45.125], [16.375, 45.125], [12.25, 44.25], [6.625, 36.375], [6.647, 33.339]], planned_length: 61.2711, driven_length: 61.1074, optimal_time: 20.3691, step_limit: 123, oracle_steps: 77, min_clearance: 1.8825, buffer: 0.5, swept: false}
    metrics: {closest_obstacle: 2.2106, average_visibility: 5.8175, dispersion: 3.6356, characteristic_dimension: 4.631, tortuosity: 1.9585, trap_depth: 1.0546, score: 0.4977}
  - name: offset_walls-hard-049
    dim: 2
    family: offset_walls
    tier: hard
    step_limit: 120
    start: {position: [13.808, 32.112], heading: -0.187}
    target: {center: [43.715, 36.913], radius: 2.0}
    obstacles:
      - {center: [25.166, 27.023], radius: 3.0}
      - {center: [24.69, 29.985], radius: 3.0}
      - {center: [24.215, 32.947], radius: 3.0}
      - {center: [23.739, 35.909], radius: 3.0}
      - {center: [23.264, 38.871], radius: 3.0}
      - {center: [22.788, 41.834], radius: 3.0}
      - {center: [22.313, 44.796], radius: 3.0}
      - {center: [21.837, 47.758], radius: 3.0}
      - {center: [26.83, 16.656], radius: 3.0}
      - {center: [27.306, 13.694], radius: 3.0}
      - {center: [27.781, 10.732], radius: 3.0}
      - {center: [28.257, 7.77], radius: 3.0}
      - {center: [28.733, 4.808], radius: 3.0}
      - {center: [29.208, 1.846], radius: 3.0}
      - {center: [33.631, 50.0], radius: 3.0}
      - {center: [35.295, 39.633], radius: 3.0}
      - {center: [35.771, 36.671], radius: 3.0}
      - {center: [36.246, 33.709], radius: 3.0}
      - {center: [36.722, 30.747], radius: 3.0}
      - {center: [37.197, 27.784], radius: 3.0}
      - {center: [37.673, 24.822], radius: 3.0}
      - {center: [38.149, 21.86], radius: 3.0}
      - {center: [38.624, 18.898], radius: 3.0}
      - {center: [39.1, 15.936], radius: 3.0}
      - {center: [39.575, 12.974], radius: 3.0}
      - {center: [40.051, 10.012], radius: 3.0}
      - {center: [40.526, 7.05], radius: 3.0}
      - {center: [41.002, 4.088], radius: 3.0}
      - {center: [41.477, 1.126], radius: 3.0}
    oracle: {waypoints: [[13.808, 32.112], [21.875, 22.0], [24.0, 21.5], [27.875, 22.125], [29.0, 22.375], [30.875, 25.125], [29.375, 40.625], [30.5, 43.25], [31.5, 44.25], [33.125, 44.625], [36.25, 45.125], [38.25, 44.875], [43.625, 38.375], [43.715, 36.913]], planned_length: 60.1143, driven_length: 59.5147, optimal_time: 19.8382, step_limit: 120, oracle_steps: 73, min_clearance: 1.7663, buffer: 0.5, swept: false}
    metrics: {closest_obstacle: 2.2276, average_visibility: 5.7927, dispersion: 3.8017, characteristic_dimension: 4.6024, tortuosity: 1.9846, trap_depth: 1.1258, score: 0.5044}
