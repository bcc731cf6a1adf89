layouts:
  - name: offset_walls-medium-000
    dim: 2
    family: offset_walls
    tier: medium
    step_limit: 106
    start: {position: [43.895, 43.874], heading: -2.582}
    target: {center: [13.469, 31.406], radius: 2.0}
    obstacles:
      - {center: [34.5, 40.284], radius: 3.0}
      - {center: [35.638, 37.508], radius: 3.0}
      - {center: [36.775, 34.732], radius: 3.0}
      - {center: [37.913, 31.956], radius: 3.0}
      - {center: [39.051, 29.18], radius: 3.0}
      - {center: [40.188, 26.404], radius: 3.0}
      - {center: [41.326, 23.628], radius: 3.0}
      - {center: [42.463, 20.852], radius: 3.0}
      - {center: [43.601, 18.076], radius: 3.0}
      - {center: [44.738, 15.3], radius: 3.0}
      - {center: [45.876, 12.525], radius: 3.0}
      - {center: [47.013, 9.749], radius: 3.0}
      - {center: [48.151, 6.973], radius: 3.0}
      - {center: [49.289, 4.197], radius: 3.0}
      - {center: [30.519, 50.0], radius: 3.0}
      - {center: [30.093, 19.392], radius: 3.0}
      - {center: [31.231, 16.616], radius: 3.0}
      - {center: [32.368, 13.84], radius: 3.0}
      - {center: [33.506, 11.064], radius: 3.0}
      - {center: [34.643, 8.288], radius: 3.0}
      - {center: [35.781, 5.512], radius: 3.0}
      - {center: [36.919, 2.736], radius: 3.0}
      - {center: [26.112, 29.108], radius: 3.0}
      - {center: [24.974, 31.884], radius: 3.0}
      - {center: [23.837, 34.66], radius: 3.0}
      - {center: [22.699, 37.436], radius: 3.0}
      - {center: [21.562, 40.212], radius: 3.0}
      - {center: [20.424, 42.988], radius: 3.0}
      - {center: [19.286, 45.764], radius: 3.0}
      - {center: [18.149, 48.54], radius: 3.0}
    oracle: {waypoints: [[43.895, 43.874], [34.375, 45.375], [32.625, 45.125], [30.875, 43.875], [29.375, 41.625], [30.125, 32.125], [31.125, 30.625], [31.125, 27.625], [29.875, 25.625], [28.125, 24.375], [25.875, 23.875], [23.625, 24.625], [13.469, 31.406]], planned_length: 51.9898, driven_length: 52.6738, optimal_time: 17.5579, step_limit: 106, oracle_steps: 55, min_clearance: 1.6275, buffer: 0.5}
    metrics: {closest_obstacle: 2.0036, average_visibility: 5.7622, dispersion: 3.866, characteristic_dimension: 4.5, tortuosity: 1.5811, score: 0.5599}
  - name: offset_walls-medium-001
    dim: 2
    family: offset_walls
    tier: medium
    step_limit: 61
    start: {position: [31.743, 5.168], heading: 1.983}
    target: {center: [27.542, 36.527], radius: 2.0}
    obstacles:
      - {center: [22.418, 11.029], radius: 3.0}
      - {center: [19.445, 10.63], radius: 3.0}
      - {center: [16.471, 10.232], radius: 3.0}
      - {center: [13.498, 9.834], radius: 3.0}
      - {center: [10.525, 9.435], radius: 3.0}
      - {center: [7.551, 9.037], radius: 3.0}
      - {center: [4.578, 8.639], radius: 3.0}
      - {center: [1.604, 8.241], radius: 3.0}
      - {center: [37.286, 13.02], radius: 3.0}
      - {center: [40.259, 13.418], radius: 3.0}
      - {center: [43.232, 13.816], radius: 3.0}
      - {center: [46.206, 14.215], radius: 3.0}
      - {center: [49.179, 14.613], radius: 3.0}
      - {center: [20.427, 25.896], radius: 3.0}
      - {center: [17.454, 25.497], radius: 3.0}
      - {center: [14.48, 25.099], radius: 3.0}
      - {center: [11.507, 24.701], radius: 3.0}
      - {center: [8.533, 24.303], radius: 3.0}
      - {center: [5.56, 23.904], radius: 3.0}
      - {center: [2.586, 23.506], radius: 3.0}
      - {center: [35.294, 27.887], radius: 3.0}
      - {center: [38.268, 28.285], radius: 3.0}
      - {center: [41.241, 28.684], radius: 3.0}
      - {center: [44.215, 29.082], radius: 3.0}
      - {center: [47.188, 29.48], radius: 3.0}
    oracle: {waypoints: [[31.743, 5.168], [27.542, 36.527]], planned_length: 31.6391, driven_length: 30.3898, optimal_time: 10.1299, step_limit: 61, oracle_steps: 31, min_clearance: 3.3559, buffer: 1.0}
    metrics: {closest_obstacle: 3.5369, average_visibility: 6.7112, dispersion: 3.2344, characteristic_dimension: 9.207, tortuosity: 1.0, score: 0.3022}
  - name: offset_walls-medium-002
    dim: 2
    family: offset_walls
    tier: medium
    step_limit: 96
    start: {position: [38.914, 22.363], heading: 2.809}
    target: {center: [10.671, 40.688], radius: 2.0}
    obstacles:
      - {center: [31.701, 28.084], radius: 3.0}
      - {center: [30.068, 25.567], radius: 3.0}
      - {center: [28.435, 23.05], radius: 3.0}
      - {center: [26.802, 20.534], radius: 3.0}
      - {center: [25.169, 18.017], radius: 3.0}
      - {center: [23.536, 15.5], radius: 3.0}
      - {center: [21.903, 12.984], radius: 3.0}
      - {center: [20.27, 10.467], radius: 3.0}
      - {center: [18.638, 7.95], radius: 3.0}
      - {center: [17.005, 5.434], radius: 3.0}
      - {center: [15.372, 2.917], radius: 3.0}
      - {center: [13.739, 0.4], radius: 3.0}
      - {center: [37.96, 37.731], radius: 3.0}
      - {center: [39.593, 40.248], radius: 3.0}
      - {center: [41.226, 42.764], radius: 3.0}
      - {center: [42.859, 45.281], radius: 3.0}
      - {center: [44.492, 47.798], radius: 3.0}
      - {center: [12.755, 23.687], radius: 3.0}
      - {center: [11.123, 21.171], radius: 3.0}
      - {center: [9.49, 18.654], radius: 3.0}
      - {center: [7.857, 16.137], radius: 3.0}
      - {center: [6.224, 13.621], radius: 3.0}
      - {center: [4.591, 11.104], radius: 3.0}
      - {center: [2.958, 8.587], radius: 3.0}
      - {center: [1.325, 6.071], radius: 3.0}
      - {center: [19.015, 33.335], radius: 3.0}
      - {center: [20.648, 35.851], radius: 3.0}
      - {center: [22.281, 38.368], radius: 3.0}
      - {center: [23.914, 40.885], radius: 3.0}
      - {center: [25.546, 43.401], radius: 3.0}
      - {center: [27.179, 45.918], radius: 3.0}
      - {center: [28.812, 48.435], radius: 3.0}
    oracle: {waypoints: [[38.914, 22.363], [36.875, 30.375], [35.375, 32.375], [33.125, 33.625], [27.125, 33.625], [22.125, 28.625], [19.625, 27.625], [16.875, 28.125], [15.375, 29.125], [10.625, 34.625], [10.671, 40.688]], planned_length: 47.0332, driven_length: 47.9006, optimal_time: 15.9669, step_limit: 96, oracle_steps: 51, min_clearance: 2.3829, buffer: 1.0}
    metrics: {closest_obstacle: 2.5072, average_visibility: 6.1752, dispersion: 3.4842, characteristic_dimension: 5.6844, tortuosity: 1.397, score: 0.4821}
  - name: offset_walls-medium-003
    dim: 2
    family: offset_walls
    tier: medium
    step_limit: 109
    start: {position: [43.134, 40.79], heading: -1.393}
    target: {center: [35.805, 11.474], radius: 2.0}
    obstacles:
      - {center: [34.206, 34.948], radius: 3.0}
      - {center: [37.116, 34.221], radius: 3.0}
      - {center: [40.026, 33.493], radius: 3.0}
      - {center: [42.937, 32.766], radius: 3.0}
      - {center: [45.847, 32.038], radius: 3.0}
      - {center: [48.758, 31.311], radius: 3.0}
      - {center: [24.019, 37.495], radius: 3.0}
      - {center: [21.109, 38.222], radius: 3.0}
      - {center: [18.198, 38.95], radius: 3.0}
      - {center: [15.288, 39.678], radius: 3.0}
      - {center: [12.377, 40.405], radius: 3.0}
      - {center: [9.467, 41.133], radius: 3.0}
      - {center: [6.556, 41.86], radius: 3.0}
      - {center: [3.646, 42.588], radius: 3.0}
      - {center: [0.735, 43.315], radius: 3.0}
      - {center: [50.0, 18.631], radius: 3.0}
      - {center: [39.813, 21.177], radius: 3.0}
      - {center: [36.903, 21.905], radius: 3.0}
      - {center: [33.993, 22.632], radius: 3.0}
      - {center: [31.082, 23.36], radius: 3.0}
      - {center: [28.172, 24.088], radius: 3.0}
      - {center: [25.261, 24.815], radius: 3.0}
      - {center: [22.351, 25.543], radius: 3.0}
      - {center: [19.44, 26.27], radius: 3.0}
      - {center: [16.53, 26.998], radius: 3.0}
      - {center: [13.619, 27.725], radius: 3.0}
      - {center: [10.709, 28.453], radius: 3.0}
      - {center: [7.799, 29.18], radius: 3.0}
      - {center: [4.888, 29.908], radius: 3.0}
      - {center: [1.978, 30.635], radius: 3.0}
    oracle: {waypoints: [[43.134, 40.79], [32.625, 39.875], [30.625, 38.625], [29.375, 36.875], [29.125, 34.625], [29.625, 32.625], [30.875, 31.125], [37.625, 26.875], [41.875, 25.875], [43.625, 24.625], [44.875, 22.375], [44.875, 19.875], [43.875, 18.125], [36.625, 11.375], [35.805, 11.474]], planned_length: 53.6502, driven_length: 54.4136, optimal_time: 18.1379, step_limit: 109, oracle_steps: 59, min_clearance: 1.529, buffer: 0.5}
    metrics: {closest_obstacle: 2.0028, average_visibility: 5.719, dispersion: 3.6296, characteristic_dimension: 4.5898, tortuosity: 1.7754, score: 0.5675}
  - name: offset_walls-medium-004
    dim: 2
    family: offset_walls
    tier: medium
    step_limit: 130
    start: {position: [10.319, 7.421], heading: 0.089}
    target: {center: [41.501, 20.712], radius: 2.0}
    obstacles:
      - {center: [14.703, 27.302], radius: 3.0}
      - {center: [13.526, 30.062], radius: 3.0}
      - {center: [12.35, 32.822], radius: 3.0}
      - {center: [11.174, 35.582], radius: 3.0}
      - {center: [9.997, 38.341], radius: 3.0}
      - {center: [8.821, 41.101], radius: 3.0}
      - {center: [7.645, 43.861], radius: 3.0}
      - {center: [6.468, 46.621], radius: 3.0}
      - {center: [5.292, 49.38], radius: 3.0}
      - {center: [18.82, 17.643], radius: 3.0}
      - {center: [19.996, 14.884], radius: 3.0}
      - {center: [21.173, 12.124], radius: 3.0}
      - {center: [22.349, 9.364], radius: 3.0}
      - {center: [23.525, 6.604], radius: 3.0}
      - {center: [24.702, 3.845], radius: 3.0}
      - {center: [25.878, 1.085], radius: 3.0}
      - {center: [35.152, 9.93], radius: 3.0}
      - {center: [33.976, 12.69], radius: 3.0}
      - {center: [32.8, 15.449], radius: 3.0}
      - {center: [31.623, 18.209], radius: 3.0}
      - {center: [30.447, 20.969], radius: 3.0}
      - {center: [29.271, 23.729], radius: 3.0}
      - {center: [28.094, 26.488], radius: 3.0}
      - {center: [26.918, 29.248], radius: 3.0}
      - {center: [25.742, 32.008], radius: 3.0}
      - {center: [24.565, 34.768], radius: 3.0}
      - {center: [23.389, 37.527], radius: 3.0}
      - {center: [22.213, 40.287], radius: 3.0}
      - {center: [21.036, 43.047], radius: 3.0}
      - {center: [19.86, 45.807], radius: 3.0}
      - {center: [18.684, 48.566], radius: 3.0}
      - {center: [39.27, 0.271], radius: 3.0}
    oracle: {waypoints: [[10.319, 7.421], [14.125, 19.875], [15.875, 21.875], [17.625, 22.625], [19.125, 22.875], [21.375, 22.125], [26.625, 17.125], [30.875, 7.125], [32.625, 5.375], [34.625, 4.875], [36.375, 4.875], [38.625, 6.125], [41.625, 10.625], [41.501, 20.712]], planned_length: 63.9485, driven_length: 64.6271, optimal_time: 21.5424, step_limit: 130, oracle_steps: 68, min_clearance: 1.5371, buffer: 0.5}
    metrics: {closest_obstacle: 2.0004, average_visibility: 5.7865, dispersion: 3.3463, characteristic_dimension: 4.5002, tortuosity: 1.8866, score: 0.5668}
  - name: offset_walls-medium-005
    dim: 2
    family: offset_walls
    tier: medium
    step_limit: 131
    start: {position: [42.905, 39.463], heading: -2.716}
    target: {center: [22.094, 11.812], radius: 2.0}
    obstacles:
      - {center: [30.808, 35.343], radius: 3.0}
      - {center: [33.205, 33.539], radius: 3.0}
      - {center: [35.602, 31.735], radius: 3.0}
      - {center: [37.999, 29.931], radius: 3.0}
      - {center: [40.396, 28.127], radius: 3.0}
      - {center: [42.793, 26.323], radius: 3.0}
      - {center: [45.19, 24.519], radius: 3.0}
      - {center: [47.587, 22.715], radius: 3.0}
      - {center: [49.984, 20.911], radius: 3.0}
      - {center: [22.419, 41.657], radius: 3.0}
      - {center: [20.022, 43.461], radius: 3.0}
      - {center: [17.625, 45.265], radius: 3.0}
      - {center: [15.228, 47.069], radius: 3.0}
      - {center: [12.831, 48.873], radius: 3.0}
      - {center: [42.768, 11.323], radius: 3.0}
      - {center: [45.165, 9.519], radius: 3.0}
      - {center: [47.562, 7.715], radius: 3.0}
      - {center: [49.959, 5.911], radius: 3.0}
      - {center: [34.378, 17.637], radius: 3.0}
      - {center: [31.981, 19.441], radius: 3.0}
      - {center: [29.585, 21.245], radius: 3.0}
      - {center: [27.188, 23.049], radius: 3.0}
      - {center: [24.791, 24.853], radius: 3.0}
      - {center: [22.394, 26.657], radius: 3.0}
      - {center: [19.997, 28.461], radius: 3.0}
      - {center: [17.6, 30.265], radius: 3.0}
      - {center: [15.203, 32.069], radius: 3.0}
      - {center: [12.806, 33.873], radius: 3.0}
      - {center: [10.409, 35.677], radius: 3.0}
      - {center: [8.012, 37.482], radius: 3.0}
      - {center: [5.615, 39.286], radius: 3.0}
      - {center: [3.218, 41.09], radius: 3.0}
      - {center: [0.821, 42.894], radius: 3.0}
    oracle: {waypoints: [[42.905, 39.463], [30.625, 40.375], [28.875, 40.125], [27.125, 38.875], [25.625, 36.625], [25.875, 33.125], [38.625, 20.625], [39.375, 18.625], [39.625, 17.625], [38.875, 15.125], [35.875, 11.875], [22.094, 11.812]], planned_length: 64.2815, driven_length: 65.1268, optimal_time: 21.7089, step_limit: 131, oracle_steps: 67, min_clearance: 1.8385, buffer: 0.5}
    metrics: {closest_obstacle: 2.0049, average_visibility: 5.8315, dispersion: 3.3977, characteristic_dimension: 4.5805, tortuosity: 1.8574, score: 0.5636}
  - name: offset_walls-medium-006
    dim: 2
    family: offset_walls
    tier: medium
    step_limit: 120
    start: {position: [36.574, 44.062], heading: -2.698}
    target: {center: [7.97, 25.269], radius: 2.0}
    obstacles:
      - {center: [26.719, 41.225], radius: 3.0}
      - {center: [28.366, 38.717], radius: 3.0}
      - {center: [30.014, 36.21], radius: 3.0}
      - {center: [31.661, 33.703], radius: 3.0}
      - {center: [33.308, 31.195], radius: 3.0}
      - {center: [34.956, 28.688], radius: 3.0}
      - {center: [36.603, 26.181], radius: 3.0}
      - {center: [38.25, 23.674], radius: 3.0}
      - {center: [39.898, 21.166], radius: 3.0}
      - {center: [41.545, 18.659], radius: 3.0}
      - {center: [43.192, 16.152], radius: 3.0}
      - {center: [44.839, 13.645], radius: 3.0}
      - {center: [46.487, 11.137], radius: 3.0}
      - {center: [48.134, 8.63], radius: 3.0}
      - {center: [49.781, 6.123], radius: 3.0}
      - {center: [20.954, 50.0], radius: 3.0}
      - {center: [28.334, 16.913], radius: 3.0}
      - {center: [29.981, 14.406], radius: 3.0}
      - {center: [31.628, 11.899], radius: 3.0}
      - {center: [33.275, 9.391], radius: 3.0}
      - {center: [34.923, 6.884], radius: 3.0}
      - {center: [36.57, 4.377], radius: 3.0}
      - {center: [38.217, 1.87], radius: 3.0}
      - {center: [22.568, 25.689], radius: 3.0}
      - {center: [20.921, 28.196], radius: 3.0}
      - {center: [19.273, 30.703], radius: 3.0}
      - {center: [17.626, 33.211], radius: 3.0}
      - {center: [15.979, 35.718], radius: 3.0}
      - {center: [14.332, 38.225], radius: 3.0}
      - {center: [12.684, 40.732], radius: 3.0}
      - {center: [11.037, 43.24], radius: 3.0}
      - {center: [9.39, 45.747], radius: 3.0}
      - {center: [7.742, 48.254], radius: 3.0}
    oracle: {waypoints: [[36.574, 44.062], [26.875, 46.375], [24.375, 45.875], [21.625, 43.375], [21.875, 36.125], [27.375, 27.625], [27.625, 25.625], [27.375, 23.875], [26.375, 22.375], [25.375, 21.375], [23.375, 20.625], [21.375, 20.625], [7.97, 25.269]], planned_length: 58.9385, driven_length: 59.967, optimal_time: 19.989, step_limit: 120, oracle_steps: 62, min_clearance: 1.5722, buffer: 0.5}
    metrics: {closest_obstacle: 2.0068, average_visibility: 5.7087, dispersion: 3.6962, characteristic_dimension: 4.6474, tortuosity: 1.7221, score: 0.5648}
  - name: offset_walls-medium-007
    dim: 2
    family: offset_walls
    tier: medium
    step_limit: 92
    start: {position: [36.201, 27.092], heading: -3.024}
    target: {center: [5.431, 12.905], radius: 2.0}
    obstacles:
      - {center: [25.286, 24.385], radius: 3.0}
      - {center: [26.543, 21.661], radius: 3.0}
      - {center: [27.799, 18.936], radius: 3.0}
      - {center: [29.055, 16.212], radius: 3.0}
      - {center: [30.311, 13.487], radius: 3.0}
      - {center: [31.567, 10.763], radius: 3.0}
      - {center: [32.823, 8.039], radius: 3.0}
      - {center: [34.079, 5.314], radius: 3.0}
      - {center: [35.335, 2.59], radius: 3.0}
      - {center: [20.471, 34.828], radius: 3.0}
      - {center: [19.215, 37.553], radius: 3.0}
      - {center: [17.959, 40.277], radius: 3.0}
      - {center: [16.703, 43.001], radius: 3.0}
      - {center: [15.447, 45.726], radius: 3.0}
      - {center: [14.191, 48.45], radius: 3.0}
      - {center: [18.889, 6.019], radius: 3.0}
      - {center: [20.145, 3.294], radius: 3.0}
      - {center: [21.401, 0.57], radius: 3.0}
      - {center: [14.074, 16.462], radius: 3.0}
      - {center: [12.817, 19.186], radius: 3.0}
      - {center: [11.561, 21.911], radius: 3.0}
      - {center: [10.305, 24.635], radius: 3.0}
      - {center: [9.049, 27.359], radius: 3.0}
      - {center: [7.793, 30.084], radius: 3.0}
      - {center: [6.537, 32.808], radius: 3.0}
      - {center: [5.281, 35.533], radius: 3.0}
      - {center: [4.025, 38.257], radius: 3.0}
      - {center: [2.768, 40.981], radius: 3.0}
      - {center: [1.512, 43.706], radius: 3.0}
      - {center: [0.256, 46.43], radius: 3.0}
    oracle: {waypoints: [[36.201, 27.092], [25.375, 30.125], [22.625, 29.375], [20.625, 27.625], [19.625, 25.125], [19.625, 15.125], [18.375, 12.875], [16.625, 11.375], [14.375, 10.875], [12.125, 11.125], [5.431, 12.905]], planned_length: 45.8175, driven_length: 45.9639, optimal_time: 15.3213, step_limit: 92, oracle_steps: 47, min_clearance: 2.3511, buffer: 1.0}
    metrics: {closest_obstacle: 2.5025, average_visibility: 6.1502, dispersion: 3.5351, characteristic_dimension: 5.5095, tortuosity: 1.3522, score: 0.4827}
  - name: offset_walls-medium-008
    dim: 2
    family: offset_walls
    tier: medium
    step_limit: 59
    start: {position: [21.653, 8.131], heading: 2.147}
    target: {center: [8.973, 36.595], radius: 2.0}
    obstacles:
      - {center: [11.017, 14.192], radius: 3.0}
      - {center: [8.277, 12.971], radius: 3.0}
      - {center: [5.536, 11.751], radius: 3.0}
      - {center: [2.796, 10.53], radius: 3.0}
      - {center: [0.055, 9.309], radius: 3.0}
      - {center: [24.719, 20.296], radius: 3.0}
      - {center: [27.459, 21.517], radius: 3.0}
      - {center: [30.2, 22.737], radius: 3.0}
      - {center: [32.94, 23.958], radius: 3.0}
      - {center: [35.681, 25.179], radius: 3.0}
      - {center: [38.421, 26.4], radius: 3.0}
      - {center: [41.161, 27.62], radius: 3.0}
      - {center: [43.902, 28.841], radius: 3.0}
      - {center: [46.642, 30.062], radius: 3.0}
      - {center: [49.383, 31.283], radius: 3.0}
      - {center: [4.913, 27.894], radius: 3.0}
      - {center: [2.173, 26.673], radius: 3.0}
      - {center: [18.615, 33.998], radius: 3.0}
      - {center: [21.356, 35.219], radius: 3.0}
      - {center: [24.096, 36.439], radius: 3.0}
      - {center: [26.836, 37.66], radius: 3.0}
      - {center: [29.577, 38.881], radius: 3.0}
      - {center: [32.317, 40.102], radius: 3.0}
      - {center: [35.058, 41.322], radius: 3.0}
      - {center: [37.798, 42.543], radius: 3.0}
      - {center: [40.538, 43.764], radius: 3.0}
      - {center: [43.279, 44.985], radius: 3.0}
      - {center: [46.019, 46.205], radius: 3.0}
      - {center: [48.76, 47.426], radius: 3.0}
    oracle: {waypoints: [[21.653, 8.131], [8.973, 36.595]], planned_length: 31.1606, driven_length: 29.4756, optimal_time: 9.8252, step_limit: 59, oracle_steps: 30, min_clearance: 4.3269, buffer: 1.0}
    metrics: {closest_obstacle: 4.2496, average_visibility: 6.7482, dispersion: 3.2381, characteristic_dimension: 9.0091, tortuosity: 1.0, score: 0.2789}
  - name: offset_walls-medium-009
    dim: 2
    family: offset_walls
    tier: medium
    step_limit: 118
    start: {position: [41.175, 20.653], heading: -2.8}
    target: {center: [9.471, 10.136], radius: 2.0}
    obstacles:
      - {center: [29.792, 23.622], radius: 3.0}
      - {center: [30.736, 20.775], radius: 3.0}
      - {center: [31.681, 17.927], radius: 3.0}
      - {center: [32.625, 15.08], radius: 3.0}
      - {center: [33.57, 12.232], radius: 3.0}
      - {center: [34.515, 9.385], radius: 3.0}
      - {center: [35.459, 6.537], radius: 3.0}
      - {center: [36.404, 3.69], radius: 3.0}
      - {center: [37.348, 0.843], radius: 3.0}
      - {center: [26.486, 33.588], radius: 3.0}
      - {center: [25.541, 36.435], radius: 3.0}
      - {center: [24.597, 39.283], radius: 3.0}
      - {center: [23.652, 42.13], radius: 3.0}
      - {center: [22.708, 44.978], radius: 3.0}
      - {center: [21.763, 47.825], radius: 3.0}
      - {center: [24.985, 0.0], radius: 3.0}
      - {center: [21.679, 9.966], radius: 3.0}
      - {center: [20.734, 12.813], radius: 3.0}
      - {center: [19.79, 15.661], radius: 3.0}
      - {center: [18.845, 18.508], radius: 3.0}
      - {center: [17.901, 21.356], radius: 3.0}
      - {center: [16.956, 24.203], radius: 3.0}
      - {center: [16.012, 27.051], radius: 3.0}
      - {center: [15.067, 29.898], radius: 3.0}
      - {center: [14.122, 32.745], radius: 3.0}
      - {center: [13.178, 35.593], radius: 3.0}
      - {center: [12.233, 38.44], radius: 3.0}
      - {center: [11.289, 41.288], radius: 3.0}
      - {center: [10.344, 44.135], radius: 3.0}
      - {center: [9.4, 46.983], radius: 3.0}
      - {center: [8.455, 49.83], radius: 3.0}
    oracle: {waypoints: [[41.175, 20.653], [32.375, 28.125], [30.625, 28.625], [28.375, 28.625], [26.625, 27.625], [24.625, 25.375], [25.125, 16.875], [26.875, 9.875], [26.125, 7.375], [24.875, 5.875], [22.625, 4.875], [20.625, 4.875], [9.471, 10.136]], planned_length: 57.7277, driven_length: 58.8572, optimal_time: 19.6191, step_limit: 118, oracle_steps: 62, min_clearance: 1.7056, buffer: 0.5}
    metrics: {closest_obstacle: 2.0032, average_visibility: 5.7731, dispersion: 3.5862, characteristic_dimension: 4.5212, tortuosity: 1.7282, score: 0.563}
  - name: offset_walls-medium-010
    dim: 2
    family: offset_walls
    tier: medium
    step_limit: 92
    start: {position: [21.087, 39.108], heading: -1.924}
    target: {center: [21.486, 6.126], radius: 2.0}
    obstacles:
      - {center: [34.563, 28.165], radius: 3.0}
      - {center: [37.563, 28.201], radius: 3.0}
      - {center: [40.563, 28.237], radius: 3.0}
      - {center: [43.563, 28.274], radius: 3.0}
      - {center: [46.562, 28.31], radius: 3.0}
      - {center: [49.562, 28.346], radius: 3.0}
      - {center: [23.064, 28.025], radius: 3.0}
      - {center: [20.064, 27.989], radius: 3.0}
      - {center: [17.065, 27.952], radius: 3.0}
      - {center: [14.065, 27.916], radius: 3.0}
      - {center: [11.065, 27.88], radius: 3.0}
      - {center: [8.065, 27.843], radius: 3.0}
      - {center: [5.065, 27.807], radius: 3.0}
      - {center: [2.066, 27.771], radius: 3.0}
      - {center: [20.728, 14.496], radius: 3.0}
      - {center: [23.728, 14.532], radius: 3.0}
      - {center: [26.727, 14.569], radius: 3.0}
      - {center: [29.727, 14.605], radius: 3.0}
      - {center: [32.727, 14.641], radius: 3.0}
      - {center: [35.727, 14.678], radius: 3.0}
      - {center: [38.727, 14.714], radius: 3.0}
      - {center: [41.726, 14.75], radius: 3.0}
      - {center: [44.726, 14.787], radius: 3.0}
      - {center: [47.726, 14.823], radius: 3.0}
      - {center: [9.229, 14.356], radius: 3.0}
      - {center: [6.229, 14.32], radius: 3.0}
      - {center: [3.229, 14.284], radius: 3.0}
      - {center: [0.229, 14.247], radius: 3.0}
    oracle: {waypoints: [[21.087, 39.108], [28.125, 30.625], [28.625, 28.375], [28.625, 26.625], [27.375, 24.375], [21.875, 20.125], [18.875, 19.875], [16.625, 18.375], [15.375, 16.375], [15.125, 13.625], [15.875, 11.625], [19.875, 7.375], [21.486, 6.126]], planned_length: 45.4471, driven_length: 45.9049, optimal_time: 15.3016, step_limit: 92, oracle_steps: 49, min_clearance: 2.0119, buffer: 1.0}
    metrics: {closest_obstacle: 2.5021, average_visibility: 6.1225, dispersion: 3.5738, characteristic_dimension: 5.5026, tortuosity: 1.3778, score: 0.4873}
  - name: offset_walls-medium-011
    dim: 2
    family: offset_walls
    tier: medium
    step_limit: 93
    start: {position: [32.188, 35.708], heading: -2.262}
    target: {center: [7.904, 13.539], radius: 2.0}
    obstacles:
      - {center: [32.407, 18.907], radius: 3.0}
      - {center: [34.429, 16.691], radius: 3.0}
      - {center: [36.452, 14.476], radius: 3.0}
      - {center: [38.474, 12.26], radius: 3.0}
      - {center: [40.497, 10.044], radius: 3.0}
      - {center: [42.52, 7.829], radius: 3.0}
      - {center: [44.542, 5.613], radius: 3.0}
      - {center: [46.565, 3.397], radius: 3.0}
      - {center: [48.588, 1.182], radius: 3.0}
      - {center: [24.653, 27.4], radius: 3.0}
      - {center: [22.63, 29.616], radius: 3.0}
      - {center: [20.608, 31.831], radius: 3.0}
      - {center: [18.585, 34.047], radius: 3.0}
      - {center: [16.563, 36.262], radius: 3.0}
      - {center: [14.54, 38.478], radius: 3.0}
      - {center: [12.517, 40.694], radius: 3.0}
      - {center: [10.495, 42.909], radius: 3.0}
      - {center: [8.472, 45.125], radius: 3.0}
      - {center: [6.449, 47.34], radius: 3.0}
      - {center: [4.427, 49.556], radius: 3.0}
      - {center: [12.997, 20.144], radius: 3.0}
      - {center: [15.02, 17.929], radius: 3.0}
      - {center: [17.043, 15.713], radius: 3.0}
      - {center: [19.065, 13.498], radius: 3.0}
      - {center: [21.088, 11.282], radius: 3.0}
      - {center: [23.11, 9.066], radius: 3.0}
      - {center: [25.133, 6.851], radius: 3.0}
      - {center: [27.156, 4.635], radius: 3.0}
      - {center: [29.178, 2.42], radius: 3.0}
      - {center: [31.201, 0.204], radius: 3.0}
      - {center: [5.244, 28.638], radius: 3.0}
      - {center: [3.221, 30.853], radius: 3.0}
      - {center: [1.199, 33.069], radius: 3.0}
    oracle: {waypoints: [[32.188, 35.708], [29.875, 25.125], [28.125, 22.875], [25.875, 21.875], [19.125, 21.875], [16.125, 24.875], [13.375, 25.875], [10.875, 25.375], [9.375, 24.375], [7.875, 22.625], [7.375, 20.125], [7.904, 13.539]], planned_length: 45.8782, driven_length: 46.1065, optimal_time: 15.3688, step_limit: 93, oracle_steps: 48, min_clearance: 1.9354, buffer: 1.0}
    metrics: {closest_obstacle: 2.5047, average_visibility: 6.1077, dispersion: 3.5027, characteristic_dimension: 5.5113, tortuosity: 1.3953, score: 0.4875}
  - name: offset_walls-medium-012
    dim: 2
    family: offset_walls
    tier: medium
    step_limit: 81
    start: {position: [6.076, 5.463], heading: 0.38}
    target: {center: [36.528, 12.092], radius: 2.0}
    obstacles:
      - {center: [11.286, 19.237], radius: 3.0}
      - {center: [10.648, 22.169], radius: 3.0}
      - {center: [10.009, 25.1], radius: 3.0}
      - {center: [9.371, 28.031], radius: 3.0}
      - {center: [8.733, 30.963], radius: 3.0}
      - {center: [8.095, 33.894], radius: 3.0}
      - {center: [7.457, 36.825], radius: 3.0}
      - {center: [6.819, 39.757], radius: 3.0}
      - {center: [6.181, 42.688], radius: 3.0}
      - {center: [5.543, 45.619], radius: 3.0}
      - {center: [4.905, 48.551], radius: 3.0}
      - {center: [13.732, 8.0], radius: 3.0}
      - {center: [14.37, 5.069], radius: 3.0}
      - {center: [15.008, 2.138], radius: 3.0}
      - {center: [26.843, 11.237], radius: 3.0}
      - {center: [26.205, 14.168], radius: 3.0}
      - {center: [25.567, 17.1], radius: 3.0}
      - {center: [24.929, 20.031], radius: 3.0}
      - {center: [24.291, 22.962], radius: 3.0}
      - {center: [23.653, 25.894], radius: 3.0}
      - {center: [23.015, 28.825], radius: 3.0}
      - {center: [22.377, 31.756], radius: 3.0}
      - {center: [21.738, 34.688], radius: 3.0}
      - {center: [21.1, 37.619], radius: 3.0}
      - {center: [20.462, 40.55], radius: 3.0}
      - {center: [19.824, 43.482], radius: 3.0}
      - {center: [19.186, 46.413], radius: 3.0}
      - {center: [18.548, 49.344], radius: 3.0}
      - {center: [29.289, 0.0], radius: 3.0}
    oracle: {waypoints: [[6.076, 5.463], [9.375, 11.625], [11.375, 13.125], [13.625, 13.625], [15.625, 13.375], [19.625, 10.625], [23.875, 6.375], [26.375, 5.625], [28.625, 5.875], [30.375, 6.875], [36.528, 12.092]], planned_length: 39.631, driven_length: 40.2541, optimal_time: 13.418, step_limit: 81, oracle_steps: 42, min_clearance: 2.3508, buffer: 1.0}
    metrics: {closest_obstacle: 2.5024, average_visibility: 6.0928, dispersion: 3.9, characteristic_dimension: 5.6753, tortuosity: 1.2716, score: 0.481}
  - name: offset_walls-medium-013
    dim: 2
    family: offset_walls
    tier: medium
    step_limit: 63
    start: {position: [12.628, 39.06], heading: -1.068}
    target: {center: [32.401, 12.152], radius: 2.0}
    obstacles:
      - {center: [24.92, 36.44], radius: 3.0}
      - {center: [27.338, 38.216], radius: 3.0}
      - {center: [29.755, 39.993], radius: 3.0}
      - {center: [32.173, 41.769], radius: 3.0}
      - {center: [34.59, 43.546], radius: 3.0}
      - {center: [37.008, 45.322], radius: 3.0}
      - {center: [39.425, 47.099], radius: 3.0}
      - {center: [41.843, 48.875], radius: 3.0}
      - {center: [12.833, 27.558], radius: 3.0}
      - {center: [10.415, 25.781], radius: 3.0}
      - {center: [7.998, 24.005], radius: 3.0}
      - {center: [5.581, 22.228], radius: 3.0}
      - {center: [3.163, 20.452], radius: 3.0}
      - {center: [0.746, 18.675], radius: 3.0}
      - {center: [33.803, 24.353], radius: 3.0}
      - {center: [36.22, 26.129], radius: 3.0}
      - {center: [38.638, 27.905], radius: 3.0}
      - {center: [41.055, 29.682], radius: 3.0}
      - {center: [43.473, 31.458], radius: 3.0}
      - {center: [45.89, 33.235], radius: 3.0}
      - {center: [48.307, 35.011], radius: 3.0}
      - {center: [21.715, 15.47], radius: 3.0}
      - {center: [19.298, 13.694], radius: 3.0}
      - {center: [16.88, 11.917], radius: 3.0}
      - {center: [14.463, 10.141], radius: 3.0}
      - {center: [12.045, 8.364], radius: 3.0}
      - {center: [9.628, 6.588], radius: 3.0}
      - {center: [7.21, 4.811], radius: 3.0}
      - {center: [4.793, 3.035], radius: 3.0}
      - {center: [2.376, 1.258], radius: 3.0}
    oracle: {waypoints: [[12.628, 39.06], [32.401, 12.152]], planned_length: 33.3918, driven_length: 31.488, optimal_time: 10.496, step_limit: 63, oracle_steps: 32, min_clearance: 3.7274, buffer: 1.0}
    metrics: {closest_obstacle: 3.6462, average_visibility: 6.7425, dispersion: 2.9778, characteristic_dimension: 9.2729, tortuosity: 1.0, score: 0.2897}
  - name: offset_walls-medium-014
    dim: 2
    family: offset_walls
    tier: medium
    step_limit: 94
    start: {position: [42.352, 7.278], heading: 2.902}
    target: {center: [14.555, 26.286], radius: 2.0}
    obstacles:
      - {center: [27.029, 2.036], radius: 3.0}
      - {center: [33.52, 11.529], radius: 3.0}
      - {center: [35.214, 14.005], radius: 3.0}
      - {center: [36.907, 16.482], radius: 3.0}
      - {center: [38.6, 18.958], radius: 3.0}
      - {center: [40.294, 21.434], radius: 3.0}
      - {center: [41.987, 23.911], radius: 3.0}
      - {center: [43.68, 26.387], radius: 3.0}
      - {center: [45.374, 28.864], radius: 3.0}
      - {center: [47.067, 31.34], radius: 3.0}
      - {center: [48.76, 33.817], radius: 3.0}
      - {center: [23.788, 21.212], radius: 3.0}
      - {center: [22.094, 18.736], radius: 3.0}
      - {center: [20.401, 16.26], radius: 3.0}
      - {center: [18.708, 13.783], radius: 3.0}
      - {center: [17.014, 11.307], radius: 3.0}
      - {center: [15.321, 8.83], radius: 3.0}
      - {center: [13.628, 6.354], radius: 3.0}
      - {center: [11.934, 3.878], radius: 3.0}
      - {center: [10.241, 1.401], radius: 3.0}
      - {center: [30.279, 30.705], radius: 3.0}
      - {center: [31.972, 33.182], radius: 3.0}
      - {center: [33.665, 35.658], radius: 3.0}
      - {center: [35.359, 38.135], radius: 3.0}
      - {center: [37.052, 40.611], radius: 3.0}
      - {center: [38.745, 43.087], radius: 3.0}
      - {center: [40.439, 45.564], radius: 3.0}
      - {center: [42.132, 48.04], radius: 3.0}
    oracle: {waypoints: [[42.352, 7.278], [33.125, 5.875], [30.625, 6.625], [27.875, 9.375], [28.375, 18.125], [29.125, 19.375], [29.375, 21.625], [28.875, 23.625], [27.375, 25.625], [24.625, 26.875], [14.555, 26.286]], planned_length: 45.9876, driven_length: 46.5018, optimal_time: 15.5006, step_limit: 94, oracle_steps: 48, min_clearance: 2.161, buffer: 1.0}
    metrics: {closest_obstacle: 2.5023, average_visibility: 6.1219, dispersion: 3.7838, characteristic_dimension: 5.6917, tortuosity: 1.3656, score: 0.4878}
  - name: offset_walls-medium-015
    dim: 2
    family: offset_walls
    tier: medium
    step_limit: 65
    start: {position: [35.563, 26.588], heading: -2.289}
    target: {center: [9.422, 5.22], radius: 2.0}
    obstacles:
      - {center: [32.115, 13.476], radius: 3.0}
      - {center: [34.013, 11.154], radius: 3.0}
      - {center: [35.912, 8.831], radius: 3.0}
      - {center: [37.811, 6.508], radius: 3.0}
      - {center: [39.709, 4.186], radius: 3.0}
      - {center: [41.608, 1.863], radius: 3.0}
      - {center: [22.621, 25.09], radius: 3.0}
      - {center: [20.723, 27.413], radius: 3.0}
      - {center: [18.824, 29.735], radius: 3.0}
      - {center: [16.925, 32.058], radius: 3.0}
      - {center: [15.027, 34.381], radius: 3.0}
      - {center: [13.128, 36.704], radius: 3.0}
      - {center: [11.229, 39.026], radius: 3.0}
      - {center: [9.331, 41.349], radius: 3.0}
      - {center: [7.432, 43.672], radius: 3.0}
      - {center: [5.533, 45.995], radius: 3.0}
      - {center: [3.634, 48.317], radius: 3.0}
      - {center: [20.501, 3.983], radius: 3.0}
      - {center: [22.4, 1.66], radius: 3.0}
      - {center: [11.008, 15.597], radius: 3.0}
      - {center: [9.109, 17.919], radius: 3.0}
      - {center: [7.21, 20.242], radius: 3.0}
      - {center: [5.312, 22.565], radius: 3.0}
      - {center: [3.413, 24.888], radius: 3.0}
      - {center: [1.514, 27.21], radius: 3.0}
    oracle: {waypoints: [[35.563, 26.588], [9.422, 5.22]], planned_length: 33.763, driven_length: 32.4712, optimal_time: 10.8237, step_limit: 65, oracle_steps: 33, min_clearance: 3.8717, buffer: 1.0}
    metrics: {closest_obstacle: 4.0311, average_visibility: 6.7485, dispersion: 3.1971, characteristic_dimension: 9.1164, tortuosity: 1.0, score: 0.2839}
  - name: offset_walls-medium-016
    dim: 2
    family: offset_walls
    tier: medium
    step_limit: 129
    start: {position: [36.827, 27.179], heading: -2.376}
    target: {center: [10.833, 9.311], radius: 2.0}
    obstacles:
      - {center: [26.397, 28.387], radius: 3.0}
      - {center: [28.097, 25.915], radius: 3.0}
      - {center: [29.796, 23.443], radius: 3.0}
      - {center: [31.495, 20.971], radius: 3.0}
      - {center: [33.195, 18.498], radius: 3.0}
      - {center: [34.894, 16.026], radius: 3.0}
      - {center: [36.594, 13.554], radius: 3.0}
      - {center: [38.293, 11.082], radius: 3.0}
      - {center: [39.992, 8.609], radius: 3.0}
      - {center: [41.692, 6.137], radius: 3.0}
      - {center: [43.391, 3.665], radius: 3.0}
      - {center: [45.091, 1.193], radius: 3.0}
      - {center: [20.449, 37.04], radius: 3.0}
      - {center: [18.75, 39.512], radius: 3.0}
      - {center: [17.05, 41.985], radius: 3.0}
      - {center: [15.351, 44.457], radius: 3.0}
      - {center: [13.652, 46.929], radius: 3.0}
      - {center: [11.952, 49.401], radius: 3.0}
      - {center: [30.104, 1.812], radius: 3.0}
      - {center: [24.156, 10.465], radius: 3.0}
      - {center: [22.456, 12.937], radius: 3.0}
      - {center: [20.757, 15.409], radius: 3.0}
      - {center: [19.057, 17.881], radius: 3.0}
      - {center: [17.358, 20.353], radius: 3.0}
      - {center: [15.658, 22.826], radius: 3.0}
      - {center: [13.959, 25.298], radius: 3.0}
      - {center: [12.26, 27.77], radius: 3.0}
      - {center: [10.56, 30.242], radius: 3.0}
      - {center: [8.861, 32.715], radius: 3.0}
      - {center: [7.161, 35.187], radius: 3.0}
      - {center: [5.462, 37.659], radius: 3.0}
      - {center: [3.763, 40.131], radius: 3.0}
      - {center: [2.063, 42.604], radius: 3.0}
      - {center: [0.364, 45.076], radius: 3.0}
    oracle: {waypoints: [[36.827, 27.179], [28.375, 33.125], [26.125, 33.625], [23.875, 32.875], [21.375, 30.625], [21.375, 24.125], [28.875, 12.375], [29.375, 10.125], [28.625, 7.875], [27.625, 6.625], [25.375, 5.375], [23.125, 5.375], [10.833, 9.311]], planned_length: 62.8217, driven_length: 64.121, optimal_time: 21.3737, step_limit: 129, oracle_steps: 68, min_clearance: 1.8062, buffer: 0.5}
    metrics: {closest_obstacle: 2.0054, average_visibility: 5.6994, dispersion: 3.6443, characteristic_dimension: 4.6376, tortuosity: 1.9916, score: 0.5797}
  - name: offset_walls-medium-017
    dim: 2
    family: offset_walls
    tier: medium
    step_limit: 122
    start: {position: [25.239, 35.239], heading: -1.51}
    target: {center: [43.211, 6.17], radius: 2.0}
    obstacles:
      - {center: [25.253, 23.78], radius: 3.0}
      - {center: [27.805, 25.357], radius: 3.0}
      - {center: [30.356, 26.935], radius: 3.0}
      - {center: [32.908, 28.512], radius: 3.0}
      - {center: [35.46, 30.09], radius: 3.0}
      - {center: [38.012, 31.667], radius: 3.0}
      - {center: [40.563, 33.245], radius: 3.0}
      - {center: [43.115, 34.823], radius: 3.0}
      - {center: [45.667, 36.4], radius: 3.0}
      - {center: [48.218, 37.978], radius: 3.0}
      - {center: [16.322, 18.258], radius: 3.0}
      - {center: [13.77, 16.68], radius: 3.0}
      - {center: [11.219, 15.103], radius: 3.0}
      - {center: [8.667, 13.525], radius: 3.0}
      - {center: [6.115, 11.948], radius: 3.0}
      - {center: [3.563, 10.37], radius: 3.0}
      - {center: [1.012, 8.792], radius: 3.0}
      - {center: [50.0, 24.971], radius: 3.0}
      - {center: [41.069, 19.449], radius: 3.0}
      - {center: [38.517, 17.872], radius: 3.0}
      - {center: [35.966, 16.294], radius: 3.0}
      - {center: [33.414, 14.717], radius: 3.0}
      - {center: [30.862, 13.139], radius: 3.0}
      - {center: [28.31, 11.562], radius: 3.0}
      - {center: [25.759, 9.984], radius: 3.0}
      - {center: [23.207, 8.406], radius: 3.0}
      - {center: [20.655, 6.829], radius: 3.0}
      - {center: [18.104, 5.251], radius: 3.0}
      - {center: [15.552, 3.674], radius: 3.0}
      - {center: [13.0, 2.096], radius: 3.0}
      - {center: [10.448, 0.519], radius: 3.0}
    oracle: {waypoints: [[25.239, 35.239], [20.125, 24.875], [20.375, 22.125], [21.625, 20.125], [24.125, 18.625], [29.625, 19.125], [39.625, 24.375], [41.875, 24.625], [44.125, 23.625], [45.625, 21.875], [46.125, 19.875], [46.125, 18.125], [43.211, 6.17]], planned_length: 59.5569, driven_length: 60.5214, optimal_time: 20.1738, step_limit: 122, oracle_steps: 62, min_clearance: 1.8136, buffer: 0.5}
    metrics: {closest_obstacle: 2.0008, average_visibility: 5.7129, dispersion: 3.825, characteristic_dimension: 4.6058, tortuosity: 1.7427, score: 0.5702}
  - name: offset_walls-medium-018
    dim: 2
    family: offset_walls
    tier: medium
    step_limit: 130
    start: {position: [37.844, 22.895], heading: 2.944}
    target: {center: [6.109, 36.544], radius: 2.0}
    obstacles:
      - {center: [19.688, 10.879], radius: 3.0}
      - {center: [18.503, 8.123], radius: 3.0}
      - {center: [17.318, 5.367], radius: 3.0}
      - {center: [16.132, 2.611], radius: 3.0}
      - {center: [23.837, 20.524], radius: 3.0}
      - {center: [25.022, 23.28], radius: 3.0}
      - {center: [26.207, 26.036], radius: 3.0}
      - {center: [27.393, 28.792], radius: 3.0}
      - {center: [28.578, 31.548], radius: 3.0}
      - {center: [29.763, 34.304], radius: 3.0}
      - {center: [30.949, 37.06], radius: 3.0}
      - {center: [32.134, 39.816], radius: 3.0}
      - {center: [33.319, 42.572], radius: 3.0}
      - {center: [34.504, 45.328], radius: 3.0}
      - {center: [35.69, 48.084], radius: 3.0}
      - {center: [18.147, 37.667], radius: 3.0}
      - {center: [16.962, 34.911], radius: 3.0}
      - {center: [15.776, 32.155], radius: 3.0}
      - {center: [14.591, 29.399], radius: 3.0}
      - {center: [13.406, 26.643], radius: 3.0}
      - {center: [12.221, 23.887], radius: 3.0}
      - {center: [11.035, 21.132], radius: 3.0}
      - {center: [9.85, 18.376], radius: 3.0}
      - {center: [8.665, 15.62], radius: 3.0}
      - {center: [7.479, 12.864], radius: 3.0}
      - {center: [6.294, 10.108], radius: 3.0}
      - {center: [5.109, 7.352], radius: 3.0}
      - {center: [3.924, 4.596], radius: 3.0}
      - {center: [2.738, 1.84], radius: 3.0}
      - {center: [22.295, 47.313], radius: 3.0}
    oracle: {waypoints: [[37.844, 22.895], [25.125, 15.375], [22.125, 15.625], [20.625, 16.625], [18.625, 18.625], [19.125, 24.375], [23.375, 37.375], [22.875, 39.875], [21.125, 41.875], [18.625, 42.875], [16.125, 42.375], [6.109, 36.544]], planned_length: 63.905, driven_length: 64.6465, optimal_time: 21.5488, step_limit: 130, oracle_steps: 67, min_clearance: 1.801, buffer: 0.5}
    metrics: {closest_obstacle: 2.0126, average_visibility: 5.8018, dispersion: 3.4319, characteristic_dimension: 4.5012, tortuosity: 1.8499, score: 0.566}
  - name: offset_walls-medium-019
    dim: 2
    family: offset_walls
    tier: medium
    step_limit: 128
    start: {position: [6.185, 24.991], heading: 0.147}
    target: {center: [36.257, 35.524], radius: 2.0}
    obstacles:
      - {center: [9.316, 44.613], radius: 3.0}
      - {center: [8.324, 47.445], radius: 3.0}
      - {center: [12.787, 34.704], radius: 3.0}
      - {center: [13.779, 31.872], radius: 3.0}
      - {center: [14.771, 29.041], radius: 3.0}
      - {center: [15.763, 26.21], radius: 3.0}
      - {center: [16.754, 23.378], radius: 3.0}
      - {center: [17.746, 20.547], radius: 3.0}
      - {center: [18.738, 17.716], radius: 3.0}
      - {center: [19.73, 14.884], radius: 3.0}
      - {center: [20.721, 12.053], radius: 3.0}
      - {center: [21.713, 9.222], radius: 3.0}
      - {center: [22.705, 6.39], radius: 3.0}
      - {center: [23.697, 3.559], radius: 3.0}
      - {center: [24.688, 0.728], radius: 3.0}
      - {center: [28.576, 25.93], radius: 3.0}
      - {center: [27.584, 28.761], radius: 3.0}
      - {center: [26.592, 31.592], radius: 3.0}
      - {center: [25.6, 34.424], radius: 3.0}
      - {center: [24.609, 37.255], radius: 3.0}
      - {center: [23.617, 40.086], radius: 3.0}
      - {center: [22.625, 42.918], radius: 3.0}
      - {center: [21.633, 45.749], radius: 3.0}
      - {center: [20.642, 48.58], radius: 3.0}
      - {center: [32.047, 16.02], radius: 3.0}
      - {center: [33.039, 13.189], radius: 3.0}
      - {center: [34.03, 10.357], radius: 3.0}
      - {center: [35.022, 7.526], radius: 3.0}
      - {center: [36.014, 4.695], radius: 3.0}
      - {center: [37.006, 1.863], radius: 3.0}
    oracle: {waypoints: [[6.185, 24.991], [7.875, 36.625], [9.125, 38.125], [10.125, 39.125], [12.375, 39.875], [14.375, 39.625], [16.375, 38.375], [21.875, 29.875], [24.125, 23.375], [25.375, 21.875], [27.625, 20.875], [29.875, 20.875], [31.625, 21.875], [36.375, 26.875], [36.257, 35.524]], planned_length: 63.098, driven_length: 63.9712, optimal_time: 21.3237, step_limit: 128, oracle_steps: 68, min_clearance: 1.5368, buffer: 0.5}
    metrics: {closest_obstacle: 2.0034, average_visibility: 5.7933, dispersion: 3.6929, characteristic_dimension: 4.5118, tortuosity: 1.9803, score: 0.58}
  - name: offset_walls-medium-020
    dim: 2
    family: offset_walls
    tier: medium
    step_limit: 69
    start: {position: [36.203, 8.751], heading: 2.381}
    target: {center: [18.474, 39.357], radius: 2.0}
    obstacles:
      - {center: [25.46, 12.575], radius: 3.0}
      - {center: [22.864, 11.071], radius: 3.0}
      - {center: [20.268, 9.568], radius: 3.0}
      - {center: [17.672, 8.064], radius: 3.0}
      - {center: [15.076, 6.56], radius: 3.0}
      - {center: [12.48, 5.056], radius: 3.0}
      - {center: [9.884, 3.553], radius: 3.0}
      - {center: [7.289, 2.049], radius: 3.0}
      - {center: [4.693, 0.545], radius: 3.0}
      - {center: [38.44, 20.094], radius: 3.0}
      - {center: [41.035, 21.598], radius: 3.0}
      - {center: [43.631, 23.101], radius: 3.0}
      - {center: [46.227, 24.605], radius: 3.0}
      - {center: [48.823, 26.109], radius: 3.0}
      - {center: [17.941, 25.555], radius: 3.0}
      - {center: [15.345, 24.051], radius: 3.0}
      - {center: [12.749, 22.547], radius: 3.0}
      - {center: [10.153, 21.044], radius: 3.0}
      - {center: [7.558, 19.54], radius: 3.0}
      - {center: [4.962, 18.036], radius: 3.0}
      - {center: [2.366, 16.532], radius: 3.0}
      - {center: [30.921, 33.073], radius: 3.0}
      - {center: [33.517, 34.577], radius: 3.0}
      - {center: [36.113, 36.081], radius: 3.0}
      - {center: [38.709, 37.585], radius: 3.0}
      - {center: [41.304, 39.088], radius: 3.0}
      - {center: [43.9, 40.592], radius: 3.0}
      - {center: [46.496, 42.096], radius: 3.0}
      - {center: [49.092, 43.6], radius: 3.0}
    oracle: {waypoints: [[36.203, 8.751], [18.474, 39.357]], planned_length: 35.3701, driven_length: 34.3838, optimal_time: 11.4613, step_limit: 69, oracle_steps: 35, min_clearance: 4.3641, buffer: 1.0}
    metrics: {closest_obstacle: 4.3793, average_visibility: 6.7753, dispersion: 2.8252, characteristic_dimension: 9.2053, tortuosity: 1.0, score: 0.2595}
  - name: offset_walls-medium-021
    dim: 2
    family: offset_walls
    tier: medium
    step_limit: 57
    start: {position: [25.028, 10.527], heading: 1.496}
    target: {center: [26.045, 40.581], radius: 2.0}
    obstacles:
      - {center: [17.823, 16.453], radius: 3.0}
      - {center: [14.825, 16.554], radius: 3.0}
      - {center: [11.827, 16.656], radius: 3.0}
      - {center: [8.828, 16.757], radius: 3.0}
      - {center: [5.83, 16.859], radius: 3.0}
      - {center: [2.832, 16.96], radius: 3.0}
      - {center: [32.815, 15.945], radius: 3.0}
      - {center: [35.813, 15.844], radius: 3.0}
      - {center: [38.811, 15.742], radius: 3.0}
      - {center: [41.809, 15.641], radius: 3.0}
      - {center: [44.808, 15.539], radius: 3.0}
      - {center: [47.806, 15.438], radius: 3.0}
      - {center: [18.331, 31.444], radius: 3.0}
      - {center: [15.332, 31.546], radius: 3.0}
      - {center: [12.334, 31.647], radius: 3.0}
      - {center: [9.336, 31.749], radius: 3.0}
      - {center: [6.337, 31.85], radius: 3.0}
      - {center: [3.339, 31.952], radius: 3.0}
      - {center: [0.341, 32.053], radius: 3.0}
      - {center: [33.322, 30.937], radius: 3.0}
      - {center: [36.32, 30.835], radius: 3.0}
      - {center: [39.319, 30.734], radius: 3.0}
      - {center: [42.317, 30.632], radius: 3.0}
      - {center: [45.315, 30.531], radius: 3.0}
      - {center: [48.313, 30.429], radius: 3.0}
    oracle: {waypoints: [[25.028, 10.527], [26.045, 40.581]], planned_length: 30.0712, driven_length: 28.496, optimal_time: 9.4987, step_limit: 57, oracle_steps: 29, min_clearance: 4.4093, buffer: 1.0}
    metrics: {closest_obstacle: 4.4008, average_visibility: 6.7418, dispersion: 3.3279, characteristic_dimension: 9.0132, tortuosity: 1.0, score: 0.2758}
  - name: offset_walls-medium-022
    dim: 2
    family: offset_walls
    tier: medium
    step_limit: 93
    start: {position: [33.928, 7.835], heading: 1.622}
    target: {center: [23.307, 39.425], radius: 2.0}
    obstacles:
      - {center: [19.486, 11.795], radius: 3.0}
      - {center: [16.643, 10.839], radius: 3.0}
      - {center: [13.799, 9.883], radius: 3.0}
      - {center: [10.955, 8.927], radius: 3.0}
      - {center: [8.112, 7.971], radius: 3.0}
      - {center: [5.268, 7.015], radius: 3.0}
      - {center: [2.425, 6.059], radius: 3.0}
      - {center: [30.387, 15.46], radius: 3.0}
      - {center: [33.23, 16.416], radius: 3.0}
      - {center: [36.074, 17.372], radius: 3.0}
      - {center: [38.917, 18.329], radius: 3.0}
      - {center: [41.761, 19.285], radius: 3.0}
      - {center: [44.604, 20.241], radius: 3.0}
      - {center: [47.448, 21.197], radius: 3.0}
      - {center: [28.454, 29.053], radius: 3.0}
      - {center: [25.61, 28.097], radius: 3.0}
      - {center: [22.767, 27.141], radius: 3.0}
      - {center: [19.923, 26.185], radius: 3.0}
      - {center: [17.079, 25.229], radius: 3.0}
      - {center: [14.236, 24.273], radius: 3.0}
      - {center: [11.392, 23.317], radius: 3.0}
      - {center: [8.549, 22.36], radius: 3.0}
      - {center: [5.705, 21.404], radius: 3.0}
      - {center: [2.862, 20.448], radius: 3.0}
      - {center: [0.018, 19.492], radius: 3.0}
      - {center: [39.354, 32.718], radius: 3.0}
      - {center: [42.198, 33.674], radius: 3.0}
      - {center: [45.041, 34.63], radius: 3.0}
      - {center: [47.885, 35.586], radius: 3.0}
    oracle: {waypoints: [[33.928, 7.835], [27.125, 10.875], [24.875, 13.125], [24.875, 17.875], [33.125, 25.875], [34.125, 28.375], [33.875, 30.875], [32.375, 33.125], [23.307, 39.425]], planned_length: 45.8261, driven_length: 46.0834, optimal_time: 15.3611, step_limit: 93, oracle_steps: 49, min_clearance: 2.1273, buffer: 1.0}
    metrics: {closest_obstacle: 2.512, average_visibility: 6.1356, dispersion: 3.4919, characteristic_dimension: 5.5252, tortuosity: 1.375, score: 0.4838}
  - name: offset_walls-medium-023
    dim: 2
    family: offset_walls
    tier: medium
    step_limit: 61
    start: {position: [6.811, 18.028], heading: 0.035}
    target: {center: [37.353, 8.281], radius: 2.0}
    obstacles:
      - {center: [16.229, 23.445], radius: 3.0}
      - {center: [17.141, 26.303], radius: 3.0}
      - {center: [18.053, 29.161], radius: 3.0}
      - {center: [18.965, 32.019], radius: 3.0}
      - {center: [19.877, 34.877], radius: 3.0}
      - {center: [20.789, 37.735], radius: 3.0}
      - {center: [21.701, 40.593], radius: 3.0}
      - {center: [22.613, 43.451], radius: 3.0}
      - {center: [23.525, 46.309], radius: 3.0}
      - {center: [24.437, 49.167], radius: 3.0}
      - {center: [11.668, 9.155], radius: 3.0}
      - {center: [10.756, 6.297], radius: 3.0}
      - {center: [9.844, 3.439], radius: 3.0}
      - {center: [8.932, 0.581], radius: 3.0}
      - {center: [30.519, 18.885], radius: 3.0}
      - {center: [31.431, 21.743], radius: 3.0}
      - {center: [32.343, 24.601], radius: 3.0}
      - {center: [33.255, 27.459], radius: 3.0}
      - {center: [34.167, 30.317], radius: 3.0}
      - {center: [35.079, 33.175], radius: 3.0}
      - {center: [35.991, 36.033], radius: 3.0}
      - {center: [36.903, 38.891], radius: 3.0}
      - {center: [37.815, 41.749], radius: 3.0}
      - {center: [38.727, 44.607], radius: 3.0}
      - {center: [39.639, 47.465], radius: 3.0}
      - {center: [25.958, 4.595], radius: 3.0}
      - {center: [25.046, 1.737], radius: 3.0}
    oracle: {waypoints: [[6.811, 18.028], [37.353, 8.281]], planned_length: 32.0596, driven_length: 30.3255, optimal_time: 10.1085, step_limit: 61, oracle_steps: 31, min_clearance: 3.7338, buffer: 1.0}
    metrics: {closest_obstacle: 3.976, average_visibility: 6.7437, dispersion: 3.1846, characteristic_dimension: 9.0822, tortuosity: 1.0, score: 0.2863}
  - name: offset_walls-medium-024
    dim: 2
    family: offset_walls
    tier: medium
    step_limit: 128
    start: {position: [8.014, 29.122], heading: -0.107}
    target: {center: [37.494, 36.881], radius: 2.0}
    obstacles:
      - {center: [12.166, 47.704], radius: 3.0}
      - {center: [14.839, 37.549], radius: 3.0}
      - {center: [15.602, 34.648], radius: 3.0}
      - {center: [16.366, 31.747], radius: 3.0}
      - {center: [17.129, 28.846], radius: 3.0}
      - {center: [17.893, 25.945], radius: 3.0}
      - {center: [18.656, 23.043], radius: 3.0}
      - {center: [19.42, 20.142], radius: 3.0}
      - {center: [20.183, 17.241], radius: 3.0}
      - {center: [20.947, 14.34], radius: 3.0}
      - {center: [21.711, 11.439], radius: 3.0}
      - {center: [22.474, 8.537], radius: 3.0}
      - {center: [23.238, 5.636], radius: 3.0}
      - {center: [24.001, 2.735], radius: 3.0}
      - {center: [29.879, 27.548], radius: 3.0}
      - {center: [29.116, 30.449], radius: 3.0}
      - {center: [28.352, 33.351], radius: 3.0}
      - {center: [27.589, 36.252], radius: 3.0}
      - {center: [26.825, 39.153], radius: 3.0}
      - {center: [26.062, 42.054], radius: 3.0}
      - {center: [25.298, 44.955], radius: 3.0}
      - {center: [24.534, 47.857], radius: 3.0}
      - {center: [32.552, 17.394], radius: 3.0}
      - {center: [33.315, 14.493], radius: 3.0}
      - {center: [34.079, 11.592], radius: 3.0}
      - {center: [34.843, 8.69], radius: 3.0}
      - {center: [35.606, 5.789], radius: 3.0}
      - {center: [36.37, 2.888], radius: 3.0}
    oracle: {waypoints: [[8.014, 29.122], [10.125, 39.625], [11.625, 41.625], [13.875, 42.625], [16.125, 42.625], [17.875, 41.625], [22.125, 37.125], [25.125, 25.625], [26.125, 24.125], [27.625, 22.875], [30.375, 22.375], [32.625, 23.125], [37.375, 28.375], [37.494, 36.881]], planned_length: 62.5243, driven_length: 63.7543, optimal_time: 21.2514, step_limit: 128, oracle_steps: 68, min_clearance: 1.597, buffer: 0.5}
    metrics: {closest_obstacle: 2.0012, average_visibility: 5.753, dispersion: 3.6032, characteristic_dimension: 4.5743, tortuosity: 2.0511, score: 0.5814}
  - name: offset_walls-medium-025
    dim: 2
    family: offset_walls
    tier: medium
    step_limit: 96
    start: {position: [23.822, 43.994], heading: -0.714}
    target: {center: [35.169, 11.309], radius: 2.0}
    obstacles:
      - {center: [38.199, 39.761], radius: 3.0}
      - {center: [41.033, 40.745], radius: 3.0}
      - {center: [43.867, 41.729], radius: 3.0}
      - {center: [46.701, 42.713], radius: 3.0}
      - {center: [49.535, 43.697], radius: 3.0}
      - {center: [27.335, 35.99], radius: 3.0}
      - {center: [24.501, 35.006], radius: 3.0}
      - {center: [21.667, 34.022], radius: 3.0}
      - {center: [18.833, 33.038], radius: 3.0}
      - {center: [15.999, 32.054], radius: 3.0}
      - {center: [13.164, 31.07], radius: 3.0}
      - {center: [10.33, 30.087], radius: 3.0}
      - {center: [7.496, 29.103], radius: 3.0}
      - {center: [4.662, 28.119], radius: 3.0}
      - {center: [1.828, 27.135], radius: 3.0}
      - {center: [29.4, 22.416], radius: 3.0}
      - {center: [32.235, 23.4], radius: 3.0}
      - {center: [35.069, 24.384], radius: 3.0}
      - {center: [37.903, 25.368], radius: 3.0}
      - {center: [40.737, 26.352], radius: 3.0}
      - {center: [43.571, 27.336], radius: 3.0}
      - {center: [46.405, 28.32], radius: 3.0}
      - {center: [49.239, 29.303], radius: 3.0}
      - {center: [18.536, 18.645], radius: 3.0}
      - {center: [15.702, 17.661], radius: 3.0}
      - {center: [12.868, 16.677], radius: 3.0}
      - {center: [10.034, 15.693], radius: 3.0}
      - {center: [7.2, 14.71], radius: 3.0}
      - {center: [4.366, 13.726], radius: 3.0}
      - {center: [1.532, 12.742], radius: 3.0}
    oracle: {waypoints: [[23.822, 43.994], [30.875, 40.375], [32.875, 37.875], [32.875, 33.625], [24.875, 25.875], [23.875, 23.625], [23.875, 20.875], [25.125, 18.875], [33.125, 11.375], [35.169, 11.309]], planned_length: 47.0988, driven_length: 47.5218, optimal_time: 15.8406, step_limit: 96, oracle_steps: 49, min_clearance: 2.241, buffer: 1.0}
    metrics: {closest_obstacle: 2.5021, average_visibility: 6.1791, dispersion: 3.4421, characteristic_dimension: 5.5192, tortuosity: 1.3613, score: 0.4803}
  - name: offset_walls-medium-026
    dim: 2
    family: offset_walls
    tier: medium
    step_limit: 89
    start: {position: [24.977, 33.87], heading: -1.235}
    target: {center: [41.438, 7.97], radius: 2.0}
    obstacles:
      - {center: [29.188, 24.107], radius: 3.0}
      - {center: [31.72, 25.717], radius: 3.0}
      - {center: [34.252, 27.326], radius: 3.0}
      - {center: [36.784, 28.935], radius: 3.0}
      - {center: [39.316, 30.544], radius: 3.0}
      - {center: [41.848, 32.153], radius: 3.0}
      - {center: [44.38, 33.762], radius: 3.0}
      - {center: [46.912, 35.371], radius: 3.0}
      - {center: [49.444, 36.98], radius: 3.0}
      - {center: [19.483, 17.939], radius: 3.0}
      - {center: [16.951, 16.33], radius: 3.0}
      - {center: [14.419, 14.721], radius: 3.0}
      - {center: [11.887, 13.112], radius: 3.0}
      - {center: [9.355, 11.502], radius: 3.0}
      - {center: [6.823, 9.893], radius: 3.0}
      - {center: [4.291, 8.284], radius: 3.0}
      - {center: [1.759, 6.675], radius: 3.0}
      - {center: [48.245, 20.223], radius: 3.0}
      - {center: [38.539, 14.055], radius: 3.0}
      - {center: [36.008, 12.445], radius: 3.0}
      - {center: [33.476, 10.836], radius: 3.0}
      - {center: [30.944, 9.227], radius: 3.0}
      - {center: [28.412, 7.618], radius: 3.0}
      - {center: [25.88, 6.009], radius: 3.0}
      - {center: [23.348, 4.4], radius: 3.0}
      - {center: [20.816, 2.791], radius: 3.0}
      - {center: [18.284, 1.182], radius: 3.0}
    oracle: {waypoints: [[24.977, 33.87], [23.625, 24.125], [23.875, 22.125], [24.875, 20.625], [27.125, 18.375], [36.375, 19.125], [37.625, 19.625], [39.875, 19.625], [42.125, 18.375], [43.625, 16.625], [44.125, 14.375], [43.875, 12.125], [41.438, 7.97]], planned_length: 43.9798, driven_length: 44.4814, optimal_time: 14.8271, step_limit: 89, oracle_steps: 46, min_clearance: 2.3643, buffer: 1.0}
    metrics: {closest_obstacle: 2.5111, average_visibility: 6.0573, dispersion: 3.7062, characteristic_dimension: 5.6652, tortuosity: 1.4331, score: 0.4948}
  - name: offset_walls-medium-027
    dim: 2
    family: offset_walls
    tier: medium
    step_limit: 95
    start: {position: [37.514, 6.988], heading: 1.806}
    target: {center: [34.775, 40.788], radius: 2.0}
    obstacles:
      - {center: [38.178, 16.52], radius: 3.0}
      - {center: [35.187, 16.278], radius: 3.0}
      - {center: [32.197, 16.036], radius: 3.0}
      - {center: [29.207, 15.793], radius: 3.0}
      - {center: [26.217, 15.551], radius: 3.0}
      - {center: [23.227, 15.309], radius: 3.0}
      - {center: [20.236, 15.066], radius: 3.0}
      - {center: [17.246, 14.824], radius: 3.0}
      - {center: [14.256, 14.582], radius: 3.0}
      - {center: [11.266, 14.34], radius: 3.0}
      - {center: [8.276, 14.097], radius: 3.0}
      - {center: [5.285, 13.855], radius: 3.0}
      - {center: [2.295, 13.613], radius: 3.0}
      - {center: [49.64, 17.449], radius: 3.0}
      - {center: [23.133, 28.845], radius: 3.0}
      - {center: [20.143, 28.603], radius: 3.0}
      - {center: [17.153, 28.361], radius: 3.0}
      - {center: [14.163, 28.119], radius: 3.0}
      - {center: [11.172, 27.876], radius: 3.0}
      - {center: [8.182, 27.634], radius: 3.0}
      - {center: [5.192, 27.392], radius: 3.0}
      - {center: [2.202, 27.149], radius: 3.0}
      - {center: [34.596, 29.774], radius: 3.0}
      - {center: [37.586, 30.016], radius: 3.0}
      - {center: [40.576, 30.259], radius: 3.0}
      - {center: [43.566, 30.501], radius: 3.0}
      - {center: [46.556, 30.743], radius: 3.0}
      - {center: [49.547, 30.985], radius: 3.0}
    oracle: {waypoints: [[37.514, 6.988], [43.375, 14.125], [43.875, 17.125], [42.875, 19.625], [38.375, 24.125], [33.625, 24.125], [31.375, 25.125], [29.875, 26.625], [28.875, 29.375], [29.375, 32.125], [34.775, 40.788]], planned_length: 46.5961, driven_length: 47.1655, optimal_time: 15.7218, step_limit: 95, oracle_steps: 50, min_clearance: 2.0875, buffer: 1.0}
    metrics: {closest_obstacle: 2.5142, average_visibility: 6.1328, dispersion: 3.5106, characteristic_dimension: 5.5363, tortuosity: 1.3741, score: 0.484}
  - name: offset_walls-medium-028
    dim: 2
    family: offset_walls
    tier: medium
    step_limit: 78
    start: {position: [40.269, 13.27], heading: -3.008}
    target: {center: [10.014, 14.693], radius: 2.0}
    obstacles:
      - {center: [32.851, 1.685], radius: 3.0}
      - {center: [33.532, 16.169], radius: 3.0}
      - {center: [33.673, 19.166], radius: 3.0}
      - {center: [33.814, 22.163], radius: 3.0}
      - {center: [33.955, 25.159], radius: 3.0}
      - {center: [34.096, 28.156], radius: 3.0}
      - {center: [34.237, 31.153], radius: 3.0}
      - {center: [34.377, 34.15], radius: 3.0}
      - {center: [34.518, 37.146], radius: 3.0}
      - {center: [34.659, 40.143], radius: 3.0}
      - {center: [34.8, 43.14], radius: 3.0}
      - {center: [34.941, 46.136], radius: 3.0}
      - {center: [35.082, 49.133], radius: 3.0}
      - {center: [20.024, 16.304], radius: 3.0}
      - {center: [19.883, 13.307], radius: 3.0}
      - {center: [19.742, 10.311], radius: 3.0}
      - {center: [19.601, 7.314], radius: 3.0}
      - {center: [19.46, 4.317], radius: 3.0}
      - {center: [19.319, 1.321], radius: 3.0}
      - {center: [20.564, 27.791], radius: 3.0}
      - {center: [20.705, 30.788], radius: 3.0}
      - {center: [20.845, 33.785], radius: 3.0}
      - {center: [20.986, 36.781], radius: 3.0}
      - {center: [21.127, 39.778], radius: 3.0}
      - {center: [21.268, 42.775], radius: 3.0}
      - {center: [21.409, 45.771], radius: 3.0}
      - {center: [21.55, 48.768], radius: 3.0}
    oracle: {waypoints: [[40.269, 13.27], [34.875, 10.625], [32.125, 10.625], [29.875, 11.875], [25.375, 17.875], [24.625, 19.625], [22.625, 21.375], [20.375, 21.875], [18.875, 21.875], [16.625, 20.875], [10.014, 14.693]], planned_length: 38.7112, driven_length: 38.8005, optimal_time: 12.9335, step_limit: 78, oracle_steps: 40, min_clearance: 2.3281, buffer: 1.0}
    metrics: {closest_obstacle: 2.5027, average_visibility: 6.2004, dispersion: 3.3333, characteristic_dimension: 5.5124, tortuosity: 1.2781, score: 0.4676}
  - name: offset_walls-medium-029
    dim: 2
    family: offset_walls
    tier: medium
    step_limit: 59
    start: {position: [16.093, 7.574], heading: 0.75}
    target: {center: [40.228, 26.29], radius: 2.0}
    obstacles:
      - {center: [15.828, 17.735], radius: 3.0}
      - {center: [13.99, 20.106], radius: 3.0}
      - {center: [12.151, 22.476], radius: 3.0}
      - {center: [10.313, 24.847], radius: 3.0}
      - {center: [8.474, 27.218], radius: 3.0}
      - {center: [6.636, 29.589], radius: 3.0}
      - {center: [4.798, 31.959], radius: 3.0}
      - {center: [2.959, 34.33], radius: 3.0}
      - {center: [1.121, 36.701], radius: 3.0}
      - {center: [25.02, 5.881], radius: 3.0}
      - {center: [26.858, 3.511], radius: 3.0}
      - {center: [28.697, 1.14], radius: 3.0}
      - {center: [27.682, 26.927], radius: 3.0}
      - {center: [25.843, 29.298], radius: 3.0}
      - {center: [24.005, 31.668], radius: 3.0}
      - {center: [22.166, 34.039], radius: 3.0}
      - {center: [20.328, 36.41], radius: 3.0}
      - {center: [18.49, 38.78], radius: 3.0}
      - {center: [16.651, 41.151], radius: 3.0}
      - {center: [14.813, 43.522], radius: 3.0}
      - {center: [12.974, 45.893], radius: 3.0}
      - {center: [11.136, 48.263], radius: 3.0}
      - {center: [36.873, 15.073], radius: 3.0}
      - {center: [38.712, 12.703], radius: 3.0}
      - {center: [40.55, 10.332], radius: 3.0}
      - {center: [42.389, 7.961], radius: 3.0}
      - {center: [44.227, 5.59], radius: 3.0}
      - {center: [46.065, 3.22], radius: 3.0}
      - {center: [47.904, 0.849], radius: 3.0}
    oracle: {waypoints: [[16.093, 7.574], [40.228, 26.29]], planned_length: 30.5416, driven_length: 29.4968, optimal_time: 9.8323, step_limit: 59, oracle_steps: 30, min_clearance: 3.7995, buffer: 1.0}
    metrics: {closest_obstacle: 3.8086, average_visibility: 6.7259, dispersion: 3.2419, characteristic_dimension: 9.1842, tortuosity: 1.0, score: 0.2925}
  - name: offset_walls-medium-030
    dim: 2
    family: offset_walls
    tier: medium
    step_limit: 65
    start: {position: [6.48, 11.964], heading: 0.379}
    target: {center: [35.046, 29.645], radius: 2.0}
    obstacles:
      - {center: [12.109, 23.265], radius: 3.0}
      - {center: [10.53, 25.816], radius: 3.0}
      - {center: [8.951, 28.367], radius: 3.0}
      - {center: [7.372, 30.917], radius: 3.0}
      - {center: [5.793, 33.468], radius: 3.0}
      - {center: [4.214, 36.019], radius: 3.0}
      - {center: [2.635, 38.57], radius: 3.0}
      - {center: [1.056, 41.121], radius: 3.0}
      - {center: [20.004, 10.51], radius: 3.0}
      - {center: [21.583, 7.96], radius: 3.0}
      - {center: [23.162, 5.409], radius: 3.0}
      - {center: [24.741, 2.858], radius: 3.0}
      - {center: [26.32, 0.307], radius: 3.0}
      - {center: [24.863, 31.16], radius: 3.0}
      - {center: [23.284, 33.71], radius: 3.0}
      - {center: [21.705, 36.261], radius: 3.0}
      - {center: [20.127, 38.812], radius: 3.0}
      - {center: [18.548, 41.363], radius: 3.0}
      - {center: [16.969, 43.914], radius: 3.0}
      - {center: [15.39, 46.465], radius: 3.0}
      - {center: [13.811, 49.016], radius: 3.0}
      - {center: [32.758, 18.405], radius: 3.0}
      - {center: [34.337, 15.854], radius: 3.0}
      - {center: [35.916, 13.303], radius: 3.0}
      - {center: [37.495, 10.753], radius: 3.0}
      - {center: [39.074, 8.202], radius: 3.0}
      - {center: [40.653, 5.651], radius: 3.0}
      - {center: [42.232, 3.1], radius: 3.0}
      - {center: [43.811, 0.549], radius: 3.0}
    oracle: {waypoints: [[6.48, 11.964], [35.046, 29.645]], planned_length: 33.5952, driven_length: 32.4669, optimal_time: 10.8223, step_limit: 65, oracle_steps: 33, min_clearance: 3.4727, buffer: 1.0}
    metrics: {closest_obstacle: 3.6468, average_visibility: 6.7439, dispersion: 3.0, characteristic_dimension: 9.312, tortuosity: 1.0, score: 0.2895}
  - name: offset_walls-medium-031
    dim: 2
    family: offset_walls
    tier: medium
    step_limit: 63
    start: {position: [36.423, 26.439], heading: 2.38}
    target: {center: [6.412, 39.565], radius: 2.0}
    obstacles:
      - {center: [25.293, 22.812], radius: 3.0}
      - {center: [24.091, 20.063], radius: 3.0}
      - {center: [22.889, 17.314], radius: 3.0}
      - {center: [21.687, 14.566], radius: 3.0}
      - {center: [20.485, 11.817], radius: 3.0}
      - {center: [19.282, 9.069], radius: 3.0}
      - {center: [18.08, 6.32], radius: 3.0}
      - {center: [16.878, 3.572], radius: 3.0}
      - {center: [15.676, 0.823], radius: 3.0}
      - {center: [31.304, 36.555], radius: 3.0}
      - {center: [32.506, 39.303], radius: 3.0}
      - {center: [33.709, 42.052], radius: 3.0}
      - {center: [34.911, 44.8], radius: 3.0}
      - {center: [36.113, 47.549], radius: 3.0}
      - {center: [11.55, 28.823], radius: 3.0}
      - {center: [10.348, 26.074], radius: 3.0}
      - {center: [9.146, 23.325], radius: 3.0}
      - {center: [7.944, 20.577], radius: 3.0}
      - {center: [6.742, 17.828], radius: 3.0}
      - {center: [5.54, 15.08], radius: 3.0}
      - {center: [4.337, 12.331], radius: 3.0}
      - {center: [3.135, 9.582], radius: 3.0}
      - {center: [1.933, 6.834], radius: 3.0}
      - {center: [0.731, 4.085], radius: 3.0}
      - {center: [17.561, 42.566], radius: 3.0}
      - {center: [18.764, 45.314], radius: 3.0}
      - {center: [19.966, 48.063], radius: 3.0}
    oracle: {waypoints: [[36.423, 26.439], [6.412, 39.565]], planned_length: 32.7559, driven_length: 31.32, optimal_time: 10.44, step_limit: 63, oracle_steps: 32, min_clearance: 4.3229, buffer: 1.0}
    metrics: {closest_obstacle: 4.2172, average_visibility: 6.7585, dispersion: 3.1579, characteristic_dimension: 9.0058, tortuosity: 1.0, score: 0.2778}
  - name: offset_walls-medium-032
    dim: 2
    family: offset_walls
    tier: medium
    step_limit: 95
    start: {position: [38.387, 24.245], heading: 2.125}
    target: {center: [7.698, 41.517], radius: 2.0}
    obstacles:
      - {center: [20.706, 18.946], radius: 3.0}
      - {center: [19.235, 16.331], radius: 3.0}
      - {center: [17.763, 13.717], radius: 3.0}
      - {center: [16.292, 11.103], radius: 3.0}
      - {center: [14.82, 8.488], radius: 3.0}
      - {center: [13.349, 5.874], radius: 3.0}
      - {center: [11.878, 3.259], radius: 3.0}
      - {center: [10.406, 0.645], radius: 3.0}
      - {center: [26.346, 28.968], radius: 3.0}
      - {center: [27.817, 31.582], radius: 3.0}
      - {center: [29.289, 34.196], radius: 3.0}
      - {center: [30.76, 36.811], radius: 3.0}
      - {center: [32.231, 39.425], radius: 3.0}
      - {center: [33.703, 42.04], radius: 3.0}
      - {center: [35.174, 44.654], radius: 3.0}
      - {center: [36.646, 47.268], radius: 3.0}
      - {center: [38.117, 49.883], radius: 3.0}
      - {center: [15.807, 37.767], radius: 3.0}
      - {center: [14.336, 35.153], radius: 3.0}
      - {center: [12.865, 32.539], radius: 3.0}
      - {center: [11.393, 29.924], radius: 3.0}
      - {center: [9.922, 27.31], radius: 3.0}
      - {center: [8.451, 24.695], radius: 3.0}
      - {center: [6.979, 22.081], radius: 3.0}
      - {center: [5.508, 19.467], radius: 3.0}
      - {center: [4.037, 16.852], radius: 3.0}
      - {center: [2.565, 14.238], radius: 3.0}
      - {center: [1.094, 11.623], radius: 3.0}
      - {center: [21.448, 47.789], radius: 3.0}
    oracle: {waypoints: [[38.387, 24.245], [25.125, 23.375], [23.125, 24.375], [20.625, 26.875], [21.375, 38.625], [20.625, 40.625], [19.125, 42.375], [16.625, 43.375], [13.875, 43.125], [7.698, 41.517]], planned_length: 47.1137, driven_length: 47.0207, optimal_time: 15.6736, step_limit: 95, oracle_steps: 50, min_clearance: 2.3193, buffer: 1.0}
    metrics: {closest_obstacle: 2.5011, average_visibility: 6.1703, dispersion: 3.5053, characteristic_dimension: 5.5778, tortuosity: 1.3379, score: 0.4786}
  - name: offset_walls-medium-033
    dim: 2
    family: offset_walls
    tier: medium
    step_limit: 91
    start: {position: [44.262, 32.846], heading: -2.542}
    target: {center: [20.021, 12.658], radius: 2.0}
    obstacles:
      - {center: [37.027, 28.786], radius: 3.0}
      - {center: [38.947, 26.481], radius: 3.0}
      - {center: [40.867, 24.176], radius: 3.0}
      - {center: [42.787, 21.871], radius: 3.0}
      - {center: [44.707, 19.565], radius: 3.0}
      - {center: [46.627, 17.26], radius: 3.0}
      - {center: [48.547, 14.955], radius: 3.0}
      - {center: [29.668, 37.623], radius: 3.0}
      - {center: [27.748, 39.928], radius: 3.0}
      - {center: [25.828, 42.234], radius: 3.0}
      - {center: [23.908, 44.539], radius: 3.0}
      - {center: [21.989, 46.844], radius: 3.0}
      - {center: [20.069, 49.149], radius: 3.0}
      - {center: [35.613, 9.389], radius: 3.0}
      - {center: [37.533, 7.084], radius: 3.0}
      - {center: [39.453, 4.779], radius: 3.0}
      - {center: [41.373, 2.473], radius: 3.0}
      - {center: [43.293, 0.168], radius: 3.0}
      - {center: [28.254, 18.226], radius: 3.0}
      - {center: [26.334, 20.531], radius: 3.0}
      - {center: [24.414, 22.836], radius: 3.0}
      - {center: [22.494, 25.142], radius: 3.0}
      - {center: [20.574, 27.447], radius: 3.0}
      - {center: [18.654, 29.752], radius: 3.0}
      - {center: [16.735, 32.057], radius: 3.0}
      - {center: [14.815, 34.363], radius: 3.0}
      - {center: [12.895, 36.668], radius: 3.0}
      - {center: [10.975, 38.973], radius: 3.0}
      - {center: [9.055, 41.278], radius: 3.0}
      - {center: [7.135, 43.584], radius: 3.0}
      - {center: [5.215, 45.889], radius: 3.0}
      - {center: [3.296, 48.194], radius: 3.0}
    oracle: {waypoints: [[44.262, 32.846], [37.375, 34.375], [35.125, 34.125], [33.125, 32.875], [31.375, 30.375], [31.875, 22.625], [33.375, 20.625], [33.875, 18.375], [33.625, 16.375], [32.375, 14.375], [29.875, 12.625], [20.021, 12.658]], planned_length: 44.5794, driven_length: 45.4016, optimal_time: 15.1339, step_limit: 91, oracle_steps: 48, min_clearance: 2.0029, buffer: 1.0}
    metrics: {closest_obstacle: 2.5166, average_visibility: 6.0827, dispersion: 3.6778, characteristic_dimension: 5.5442, tortuosity: 1.4131, score: 0.4934}
  - name: offset_walls-medium-034
    dim: 2
    family: offset_walls
    tier: medium
    step_limit: 90
    start: {position: [34.072, 11.921], heading: 2.799}
    target: {center: [8.348, 27.609], radius: 2.0}
    obstacles:
      - {center: [28.32, 17.504], radius: 3.0}
      - {center: [26.758, 14.943], radius: 3.0}
      - {center: [25.196, 12.382], radius: 3.0}
      - {center: [23.634, 9.82], radius: 3.0}
      - {center: [22.072, 7.259], radius: 3.0}
      - {center: [20.51, 4.698], radius: 3.0}
      - {center: [18.948, 2.137], radius: 3.0}
      - {center: [34.308, 27.323], radius: 3.0}
      - {center: [35.87, 29.884], radius: 3.0}
      - {center: [37.432, 32.445], radius: 3.0}
      - {center: [38.994, 35.007], radius: 3.0}
      - {center: [40.556, 37.568], radius: 3.0}
      - {center: [42.118, 40.129], radius: 3.0}
      - {center: [43.68, 42.69], radius: 3.0}
      - {center: [45.242, 45.252], radius: 3.0}
      - {center: [46.803, 47.813], radius: 3.0}
      - {center: [9.505, 12.581], radius: 3.0}
      - {center: [7.943, 10.019], radius: 3.0}
      - {center: [6.381, 7.458], radius: 3.0}
      - {center: [4.819, 4.897], radius: 3.0}
      - {center: [3.257, 2.335], radius: 3.0}
      - {center: [15.493, 22.399], radius: 3.0}
      - {center: [17.055, 24.96], radius: 3.0}
      - {center: [18.617, 27.521], radius: 3.0}
      - {center: [20.179, 30.083], radius: 3.0}
      - {center: [21.741, 32.644], radius: 3.0}
      - {center: [23.303, 35.205], radius: 3.0}
      - {center: [24.865, 37.767], radius: 3.0}
      - {center: [26.426, 40.328], radius: 3.0}
      - {center: [27.988, 42.889], radius: 3.0}
      - {center: [29.55, 45.45], radius: 3.0}
      - {center: [31.112, 48.012], radius: 3.0}
    oracle: {waypoints: [[34.072, 11.921], [33.875, 18.875], [32.625, 21.125], [30.125, 23.125], [23.875, 22.875], [18.875, 17.875], [16.625, 16.875], [14.125, 16.875], [12.125, 17.875], [8.375, 22.125], [8.348, 27.609]], planned_length: 44.4086, driven_length: 44.5076, optimal_time: 14.8359, step_limit: 90, oracle_steps: 48, min_clearance: 2.4146, buffer: 1.0}
    metrics: {closest_obstacle: 2.5089, average_visibility: 6.0873, dispersion: 3.6872, characteristic_dimension: 5.6331, tortuosity: 1.4739, score: 0.498}
  - name: offset_walls-medium-035
    dim: 2
    family: offset_walls
    tier: medium
    step_limit: 129
    start: {position: [41.866, 16.759], heading: 2.989}
    target: {center: [13.601, 34.824], radius: 2.0}
    obstacles:
      - {center: [21.617, 8.382], radius: 3.0}
      - {center: [20.002, 5.854], radius: 3.0}
      - {center: [18.386, 3.327], radius: 3.0}
      - {center: [16.771, 0.799], radius: 3.0}
      - {center: [27.272, 17.23], radius: 3.0}
      - {center: [28.888, 19.757], radius: 3.0}
      - {center: [30.503, 22.285], radius: 3.0}
      - {center: [32.119, 24.813], radius: 3.0}
      - {center: [33.734, 27.341], radius: 3.0}
      - {center: [35.35, 29.869], radius: 3.0}
      - {center: [36.965, 32.397], radius: 3.0}
      - {center: [38.581, 34.924], radius: 3.0}
      - {center: [40.197, 37.452], radius: 3.0}
      - {center: [41.812, 39.98], radius: 3.0}
      - {center: [43.428, 42.508], radius: 3.0}
      - {center: [45.043, 45.036], radius: 3.0}
      - {center: [46.659, 47.564], radius: 3.0}
      - {center: [24.431, 35.067], radius: 3.0}
      - {center: [22.815, 32.539], radius: 3.0}
      - {center: [21.2, 30.012], radius: 3.0}
      - {center: [19.584, 27.484], radius: 3.0}
      - {center: [17.968, 24.956], radius: 3.0}
      - {center: [16.353, 22.428], radius: 3.0}
      - {center: [14.737, 19.9], radius: 3.0}
      - {center: [13.122, 17.372], radius: 3.0}
      - {center: [11.506, 14.845], radius: 3.0}
      - {center: [9.891, 12.317], radius: 3.0}
      - {center: [8.275, 9.789], radius: 3.0}
      - {center: [6.659, 7.261], radius: 3.0}
      - {center: [5.044, 4.733], radius: 3.0}
      - {center: [3.428, 2.205], radius: 3.0}
      - {center: [30.085, 43.915], radius: 3.0}
      - {center: [31.701, 46.442], radius: 3.0}
      - {center: [33.316, 48.97], radius: 3.0}
    oracle: {waypoints: [[41.866, 16.759], [27.875, 12.125], [25.375, 12.375], [23.375, 13.875], [22.125, 16.125], [22.625, 21.125], [29.375, 33.625], [29.625, 35.625], [28.625, 38.125], [26.875, 39.625], [24.875, 40.125], [23.125, 40.125], [13.601, 34.824]], planned_length: 63.2803, driven_length: 64.3921, optimal_time: 21.464, step_limit: 129, oracle_steps: 66, min_clearance: 1.7901, buffer: 0.5}
    metrics: {closest_obstacle: 2.0115, average_visibility: 5.7754, dispersion: 3.4353, characteristic_dimension: 4.6278, tortuosity: 1.8864, score: 0.5667}
  - name: offset_walls-medium-036
    dim: 2
    family: offset_walls
    tier: medium
    step_limit: 126
    start: {position: [23.66, 13.123], heading: 0.484}
    target: {center: [41.162, 39.075], radius: 2.0}
    obstacles:
      - {center: [14.976, 30.669], radius: 3.0}
      - {center: [12.489, 32.346], radius: 3.0}
      - {center: [10.002, 34.024], radius: 3.0}
      - {center: [7.514, 35.701], radius: 3.0}
      - {center: [5.027, 37.379], radius: 3.0}
      - {center: [2.54, 39.056], radius: 3.0}
      - {center: [0.053, 40.733], radius: 3.0}
      - {center: [23.681, 24.798], radius: 3.0}
      - {center: [26.169, 23.121], radius: 3.0}
      - {center: [28.656, 21.443], radius: 3.0}
      - {center: [31.143, 19.766], radius: 3.0}
      - {center: [33.63, 18.088], radius: 3.0}
      - {center: [36.118, 16.411], radius: 3.0}
      - {center: [38.605, 14.734], radius: 3.0}
      - {center: [41.092, 13.056], radius: 3.0}
      - {center: [43.579, 11.379], radius: 3.0}
      - {center: [46.066, 9.701], radius: 3.0}
      - {center: [48.554, 8.024], radius: 3.0}
      - {center: [41.295, 27.393], radius: 3.0}
      - {center: [38.807, 29.071], radius: 3.0}
      - {center: [36.32, 30.748], radius: 3.0}
      - {center: [33.833, 32.426], radius: 3.0}
      - {center: [31.346, 34.103], radius: 3.0}
      - {center: [28.859, 35.78], radius: 3.0}
      - {center: [26.371, 37.458], radius: 3.0}
      - {center: [23.884, 39.135], radius: 3.0}
      - {center: [21.397, 40.813], radius: 3.0}
      - {center: [18.91, 42.49], radius: 3.0}
      - {center: [16.422, 44.167], radius: 3.0}
      - {center: [13.935, 45.845], radius: 3.0}
      - {center: [11.448, 47.522], radius: 3.0}
      - {center: [8.961, 49.2], radius: 3.0}
      - {center: [50.0, 21.522], radius: 3.0}
    oracle: {waypoints: [[23.66, 13.123], [18.625, 23.625], [18.625, 26.125], [19.625, 27.875], [21.625, 29.875], [27.875, 29.875], [39.875, 22.375], [42.625, 22.375], [44.375, 23.375], [45.625, 24.625], [46.375, 26.625], [46.375, 28.625], [41.162, 39.075]], planned_length: 61.739, driven_length: 62.7903, optimal_time: 20.9301, step_limit: 126, oracle_steps: 67, min_clearance: 1.8025, buffer: 0.5}
    metrics: {closest_obstacle: 2.0082, average_visibility: 5.6373, dispersion: 3.7903, characteristic_dimension: 4.6539, tortuosity: 1.9724, score: 0.5837}
  - name: offset_walls-medium-037
    dim: 2
    family: offset_walls
    tier: medium
    step_limit: 69
    start: {position: [15.301, 8.554], heading: 0.733}
    target: {center: [37.694, 36.569], radius: 2.0}
    obstacles:
      - {center: [16.65, 21.242], radius: 3.0}
      - {center: [14.307, 23.115], radius: 3.0}
      - {center: [11.964, 24.988], radius: 3.0}
      - {center: [9.62, 26.861], radius: 3.0}
      - {center: [7.277, 28.734], radius: 3.0}
      - {center: [4.934, 30.607], radius: 3.0}
      - {center: [2.59, 32.48], radius: 3.0}
      - {center: [0.247, 34.353], radius: 3.0}
      - {center: [28.367, 11.876], radius: 3.0}
      - {center: [30.711, 10.003], radius: 3.0}
      - {center: [33.054, 8.13], radius: 3.0}
      - {center: [35.398, 6.257], radius: 3.0}
      - {center: [37.741, 4.384], radius: 3.0}
      - {center: [40.084, 2.511], radius: 3.0}
      - {center: [42.428, 0.638], radius: 3.0}
      - {center: [26.016, 32.959], radius: 3.0}
      - {center: [23.673, 34.832], radius: 3.0}
      - {center: [21.329, 36.705], radius: 3.0}
      - {center: [18.986, 38.578], radius: 3.0}
      - {center: [16.642, 40.451], radius: 3.0}
      - {center: [14.299, 42.324], radius: 3.0}
      - {center: [11.956, 44.197], radius: 3.0}
      - {center: [9.612, 46.07], radius: 3.0}
      - {center: [7.269, 47.944], radius: 3.0}
      - {center: [4.925, 49.817], radius: 3.0}
      - {center: [37.733, 23.593], radius: 3.0}
      - {center: [40.076, 21.72], radius: 3.0}
      - {center: [42.42, 19.847], radius: 3.0}
      - {center: [44.763, 17.974], radius: 3.0}
      - {center: [47.106, 16.101], radius: 3.0}
      - {center: [49.45, 14.228], radius: 3.0}
    oracle: {waypoints: [[15.301, 8.554], [37.694, 36.569]], planned_length: 35.8648, driven_length: 34.4729, optimal_time: 11.491, step_limit: 69, oracle_steps: 35, min_clearance: 3.701, buffer: 1.0}
    metrics: {closest_obstacle: 3.8684, average_visibility: 6.7674, dispersion: 2.8138, characteristic_dimension: 9.1451, tortuosity: 1.0, score: 0.2791}
  - name: offset_walls-medium-038
    dim: 2
    family: offset_walls
    tier: medium
    step_limit: 95
    start: {position: [10.491, 17.075], heading: 0.703}
    target: {center: [31.328, 43.93], radius: 2.0}
    obstacles:
      - {center: [18.194, 24.84], radius: 3.0}
      - {center: [15.824, 26.679], radius: 3.0}
      - {center: [13.453, 28.518], radius: 3.0}
      - {center: [11.083, 30.357], radius: 3.0}
      - {center: [8.713, 32.196], radius: 3.0}
      - {center: [6.343, 34.035], radius: 3.0}
      - {center: [3.973, 35.874], radius: 3.0}
      - {center: [1.602, 37.713], radius: 3.0}
      - {center: [27.28, 17.791], radius: 3.0}
      - {center: [29.65, 15.952], radius: 3.0}
      - {center: [32.02, 14.113], radius: 3.0}
      - {center: [34.391, 12.274], radius: 3.0}
      - {center: [36.761, 10.435], radius: 3.0}
      - {center: [39.131, 8.596], radius: 3.0}
      - {center: [41.501, 6.757], radius: 3.0}
      - {center: [43.871, 4.918], radius: 3.0}
      - {center: [46.242, 3.079], radius: 3.0}
      - {center: [48.612, 1.24], radius: 3.0}
      - {center: [15.408, 44.088], radius: 3.0}
      - {center: [13.038, 45.927], radius: 3.0}
      - {center: [10.668, 47.766], radius: 3.0}
      - {center: [8.298, 49.605], radius: 3.0}
      - {center: [24.494, 37.039], radius: 3.0}
      - {center: [26.865, 35.2], radius: 3.0}
      - {center: [29.235, 33.361], radius: 3.0}
      - {center: [31.605, 31.522], radius: 3.0}
      - {center: [33.975, 29.683], radius: 3.0}
      - {center: [36.346, 27.844], radius: 3.0}
      - {center: [38.716, 26.005], radius: 3.0}
      - {center: [41.086, 24.166], radius: 3.0}
      - {center: [43.456, 22.327], radius: 3.0}
      - {center: [45.826, 20.488], radius: 3.0}
      - {center: [48.197, 18.649], radius: 3.0}
    oracle: {waypoints: [[10.491, 17.075], [20.375, 19.625], [22.125, 20.875], [23.875, 23.125], [23.375, 30.375], [19.625, 34.125], [18.875, 36.625], [19.125, 38.875], [20.375, 40.875], [24.625, 43.875], [31.328, 43.93]], planned_length: 46.917, driven_length: 47.1019, optimal_time: 15.7006, step_limit: 95, oracle_steps: 49, min_clearance: 1.9354, buffer: 1.0}
    metrics: {closest_obstacle: 2.5011, average_visibility: 6.1459, dispersion: 3.8624, characteristic_dimension: 5.5851, tortuosity: 1.3803, score: 0.4927}
  - name: offset_walls-medium-039
    dim: 2
    family: offset_walls
    tier: medium
    step_limit: 129
    start: {position: [44.284, 22.484], heading: 2.449}
    target: {center: [13.15, 34.567], radius: 2.0}
    obstacles:
      - {center: [29.389, 10.517], radius: 3.0}
      - {center: [28.303, 7.72], radius: 3.0}
      - {center: [27.218, 4.924], radius: 3.0}
      - {center: [26.132, 2.127], radius: 3.0}
      - {center: [33.187, 20.306], radius: 3.0}
      - {center: [34.273, 23.103], radius: 3.0}
      - {center: [35.358, 25.899], radius: 3.0}
      - {center: [36.444, 28.696], radius: 3.0}
      - {center: [37.529, 31.493], radius: 3.0}
      - {center: [38.614, 34.29], radius: 3.0}
      - {center: [39.7, 37.087], radius: 3.0}
      - {center: [40.785, 39.883], radius: 3.0}
      - {center: [41.871, 42.68], radius: 3.0}
      - {center: [42.956, 45.477], radius: 3.0}
      - {center: [44.041, 48.274], radius: 3.0}
      - {center: [26.885, 37.233], radius: 3.0}
      - {center: [25.799, 34.436], radius: 3.0}
      - {center: [24.714, 31.639], radius: 3.0}
      - {center: [23.628, 28.843], radius: 3.0}
      - {center: [22.543, 26.046], radius: 3.0}
      - {center: [21.458, 23.249], radius: 3.0}
      - {center: [20.372, 20.452], radius: 3.0}
      - {center: [19.287, 17.656], radius: 3.0}
      - {center: [18.201, 14.859], radius: 3.0}
      - {center: [17.116, 12.062], radius: 3.0}
      - {center: [16.031, 9.265], radius: 3.0}
      - {center: [14.945, 6.469], radius: 3.0}
      - {center: [13.86, 3.672], radius: 3.0}
      - {center: [12.774, 0.875], radius: 3.0}
      - {center: [30.684, 47.022], radius: 3.0}
      - {center: [31.769, 49.818], radius: 3.0}
    oracle: {waypoints: [[44.284, 22.484], [35.375, 15.625], [32.875, 15.125], [30.625, 15.875], [28.125, 18.125], [28.125, 25.875], [31.875, 36.125], [32.125, 37.375], [31.375, 39.875], [29.625, 41.625], [27.375, 42.375], [25.125, 42.125], [13.15, 34.567]], planned_length: 63.3485, driven_length: 64.2648, optimal_time: 21.4216, step_limit: 129, oracle_steps: 68, min_clearance: 1.7067, buffer: 0.5}
    metrics: {closest_obstacle: 2.0074, average_visibility: 5.7608, dispersion: 3.5294, characteristic_dimension: 4.5047, tortuosity: 1.8969, score: 0.5724}
  - name: offset_walls-medium-040
    dim: 2
    family: offset_walls
    tier: medium
    step_limit: 127
    start: {position: [35.556, 10.104], heading: 1.998}
    target: {center: [12.387, 32.018], radius: 2.0}
    obstacles:
      - {center: [32.38, 21.502], radius: 3.0}
      - {center: [30.318, 19.322], radius: 3.0}
      - {center: [28.257, 17.142], radius: 3.0}
      - {center: [26.195, 14.963], radius: 3.0}
      - {center: [24.134, 12.783], radius: 3.0}
      - {center: [22.073, 10.604], radius: 3.0}
      - {center: [20.011, 8.424], radius: 3.0}
      - {center: [17.95, 6.245], radius: 3.0}
      - {center: [15.888, 4.065], radius: 3.0}
      - {center: [13.827, 1.886], radius: 3.0}
      - {center: [39.595, 29.13], radius: 3.0}
      - {center: [41.656, 31.31], radius: 3.0}
      - {center: [43.718, 33.489], radius: 3.0}
      - {center: [45.779, 35.669], radius: 3.0}
      - {center: [47.841, 37.848], radius: 3.0}
      - {center: [49.902, 40.028], radius: 3.0}
      - {center: [7.17, 12.311], radius: 3.0}
      - {center: [5.109, 10.131], radius: 3.0}
      - {center: [3.047, 7.952], radius: 3.0}
      - {center: [0.986, 5.772], radius: 3.0}
      - {center: [14.385, 19.939], radius: 3.0}
      - {center: [16.446, 22.119], radius: 3.0}
      - {center: [18.508, 24.298], radius: 3.0}
      - {center: [20.569, 26.478], radius: 3.0}
      - {center: [22.631, 28.658], radius: 3.0}
      - {center: [24.692, 30.837], radius: 3.0}
      - {center: [26.754, 33.017], radius: 3.0}
      - {center: [28.815, 35.196], radius: 3.0}
      - {center: [30.877, 37.376], radius: 3.0}
      - {center: [32.938, 39.555], radius: 3.0}
      - {center: [35.0, 41.735], radius: 3.0}
      - {center: [37.061, 43.914], radius: 3.0}
      - {center: [39.122, 46.094], radius: 3.0}
      - {center: [41.184, 48.273], radius: 3.0}
    oracle: {waypoints: [[35.556, 10.104], [37.625, 21.625], [36.875, 24.125], [34.375, 26.625], [29.875, 26.375], [16.875, 15.375], [14.875, 14.875], [13.125, 14.875], [11.375, 15.875], [9.875, 17.375], [9.375, 19.125], [9.375, 21.375], [12.387, 32.018]], planned_length: 62.4667, driven_length: 63.1065, optimal_time: 21.0355, step_limit: 127, oracle_steps: 65, min_clearance: 1.8165, buffer: 0.5}
    metrics: {closest_obstacle: 2.0021, average_visibility: 5.7499, dispersion: 3.5936, characteristic_dimension: 4.5033, tortuosity: 1.9588, score: 0.5779}
  - name: offset_walls-medium-041
    dim: 2
    family: offset_walls
    tier: medium
    step_limit: 59
    start: {position: [44.653, 29.419], heading: -1.954}
    target: {center: [24.687, 6.315], radius: 2.0}
    obstacles:
      - {center: [44.729, 18.848], radius: 3.0}
      - {center: [46.999, 16.886], radius: 3.0}
      - {center: [49.269, 14.925], radius: 3.0}
      - {center: [33.38, 28.656], radius: 3.0}
      - {center: [31.11, 30.617], radius: 3.0}
      - {center: [28.84, 32.579], radius: 3.0}
      - {center: [26.57, 34.54], radius: 3.0}
      - {center: [24.3, 36.502], radius: 3.0}
      - {center: [22.03, 38.464], radius: 3.0}
      - {center: [19.76, 40.425], radius: 3.0}
      - {center: [17.491, 42.387], radius: 3.0}
      - {center: [15.221, 44.348], radius: 3.0}
      - {center: [12.951, 46.31], radius: 3.0}
      - {center: [10.681, 48.271], radius: 3.0}
      - {center: [34.921, 7.499], radius: 3.0}
      - {center: [37.191, 5.537], radius: 3.0}
      - {center: [39.461, 3.575], radius: 3.0}
      - {center: [41.731, 1.614], radius: 3.0}
      - {center: [23.572, 17.306], radius: 3.0}
      - {center: [21.302, 19.268], radius: 3.0}
      - {center: [19.032, 21.23], radius: 3.0}
      - {center: [16.762, 23.191], radius: 3.0}
      - {center: [14.492, 25.153], radius: 3.0}
      - {center: [12.222, 27.114], radius: 3.0}
      - {center: [9.953, 29.076], radius: 3.0}
      - {center: [7.683, 31.037], radius: 3.0}
      - {center: [5.413, 32.999], radius: 3.0}
      - {center: [3.143, 34.961], radius: 3.0}
      - {center: [0.873, 36.922], radius: 3.0}
    oracle: {waypoints: [[44.653, 29.419], [24.687, 6.315]], planned_length: 30.5358, driven_length: 29.3401, optimal_time: 9.78, step_limit: 59, oracle_steps: 30, min_clearance: 4.1013, buffer: 1.0}
    metrics: {closest_obstacle: 3.9694, average_visibility: 6.7205, dispersion: 3.5484, characteristic_dimension: 9.0607, tortuosity: 1.0, score: 0.2967}
  - name: offset_walls-medium-042
    dim: 2
    family: offset_walls
    tier: medium
    step_limit: 126
    start: {position: [5.175, 21.804], heading: 0.437}
    target: {center: [34.531, 31.161], radius: 2.0}
    obstacles:
      - {center: [18.065, 18.211], radius: 3.0}
      - {center: [17.154, 21.069], radius: 3.0}
      - {center: [16.243, 23.928], radius: 3.0}
      - {center: [15.332, 26.786], radius: 3.0}
      - {center: [14.421, 29.644], radius: 3.0}
      - {center: [13.51, 32.503], radius: 3.0}
      - {center: [12.599, 35.361], radius: 3.0}
      - {center: [11.688, 38.219], radius: 3.0}
      - {center: [10.777, 41.078], radius: 3.0}
      - {center: [9.866, 43.936], radius: 3.0}
      - {center: [8.955, 46.794], radius: 3.0}
      - {center: [8.044, 49.653], radius: 3.0}
      - {center: [21.254, 8.207], radius: 3.0}
      - {center: [22.165, 5.349], radius: 3.0}
      - {center: [23.076, 2.49], radius: 3.0}
      - {center: [22.21, 44.722], radius: 3.0}
      - {center: [21.299, 47.58], radius: 3.0}
      - {center: [25.399, 34.718], radius: 3.0}
      - {center: [26.31, 31.859], radius: 3.0}
      - {center: [27.221, 29.001], radius: 3.0}
      - {center: [28.132, 26.143], radius: 3.0}
      - {center: [29.043, 23.284], radius: 3.0}
      - {center: [29.954, 20.426], radius: 3.0}
      - {center: [30.865, 17.568], radius: 3.0}
      - {center: [31.776, 14.71], radius: 3.0}
      - {center: [32.687, 11.851], radius: 3.0}
      - {center: [33.598, 8.993], radius: 3.0}
      - {center: [34.509, 6.135], radius: 3.0}
      - {center: [35.42, 3.276], radius: 3.0}
      - {center: [36.332, 0.418], radius: 3.0}
    oracle: {waypoints: [[5.175, 21.804], [16.125, 13.375], [18.625, 13.125], [20.875, 13.875], [23.125, 16.125], [23.125, 23.125], [20.375, 34.125], [20.375, 36.125], [21.625, 38.125], [23.125, 39.375], [25.625, 39.875], [28.125, 39.125], [34.625, 32.375], [34.531, 31.161]], planned_length: 62.2823, driven_length: 62.7268, optimal_time: 20.9089, step_limit: 126, oracle_steps: 66, min_clearance: 1.8189, buffer: 0.5}
    metrics: {closest_obstacle: 2.0022, average_visibility: 5.72, dispersion: 3.6016, characteristic_dimension: 4.5283, tortuosity: 2.0214, score: 0.5816}
  - name: offset_walls-medium-043
    dim: 2
    family: offset_walls
    tier: medium
    step_limit: 124
    start: {position: [44.155, 21.69], heading: 2.959}
    target: {center: [13.358, 14.843], radius: 2.0}
    obstacles:
      - {center: [33.403, 25.674], radius: 3.0}
      - {center: [34.054, 22.745], radius: 3.0}
      - {center: [34.706, 19.817], radius: 3.0}
      - {center: [35.357, 16.888], radius: 3.0}
      - {center: [36.008, 13.96], radius: 3.0}
      - {center: [36.659, 11.031], radius: 3.0}
      - {center: [37.31, 8.103], radius: 3.0}
      - {center: [37.961, 5.174], radius: 3.0}
      - {center: [38.612, 2.246], radius: 3.0}
      - {center: [31.125, 35.923], radius: 3.0}
      - {center: [30.473, 38.852], radius: 3.0}
      - {center: [29.822, 41.78], radius: 3.0}
      - {center: [29.171, 44.709], radius: 3.0}
      - {center: [28.52, 47.637], radius: 3.0}
      - {center: [26.818, 0.0], radius: 3.0}
      - {center: [24.54, 10.25], radius: 3.0}
      - {center: [23.889, 13.178], radius: 3.0}
      - {center: [23.237, 16.107], radius: 3.0}
      - {center: [22.586, 19.035], radius: 3.0}
      - {center: [21.935, 21.964], radius: 3.0}
      - {center: [21.284, 24.892], radius: 3.0}
      - {center: [20.633, 27.821], radius: 3.0}
      - {center: [19.982, 30.749], radius: 3.0}
      - {center: [19.331, 33.678], radius: 3.0}
      - {center: [18.68, 36.606], radius: 3.0}
      - {center: [18.029, 39.535], radius: 3.0}
      - {center: [17.377, 42.463], radius: 3.0}
      - {center: [16.726, 45.392], radius: 3.0}
      - {center: [16.075, 48.32], radius: 3.0}
    oracle: {waypoints: [[44.155, 21.69], [36.375, 29.875], [33.875, 30.875], [31.375, 30.375], [29.625, 29.125], [28.375, 27.125], [28.375, 18.875], [29.625, 10.125], [29.375, 8.375], [28.125, 6.625], [26.375, 5.375], [23.625, 5.125], [21.875, 5.875], [15.375, 12.125], [13.358, 14.843]], planned_length: 61.2688, driven_length: 61.9934, optimal_time: 20.6645, step_limit: 124, oracle_steps: 64, min_clearance: 1.8304, buffer: 0.5}
    metrics: {closest_obstacle: 2.0015, average_visibility: 5.7291, dispersion: 3.6356, characteristic_dimension: 4.6255, tortuosity: 1.942, score: 0.5764}
  - name: offset_walls-medium-044
    dim: 2
    family: offset_walls
    tier: medium
    step_limit: 67
    start: {position: [38.715, 10.523], heading: 1.829}
    target: {center: [23.589, 42.519], radius: 2.0}
    obstacles:
      - {center: [27.695, 16.391], radius: 3.0}
      - {center: [24.983, 15.108], radius: 3.0}
      - {center: [22.271, 13.826], radius: 3.0}
      - {center: [19.559, 12.544], radius: 3.0}
      - {center: [16.847, 11.262], radius: 3.0}
      - {center: [14.134, 9.98], radius: 3.0}
      - {center: [11.422, 8.698], radius: 3.0}
      - {center: [8.71, 7.416], radius: 3.0}
      - {center: [5.998, 6.133], radius: 3.0}
      - {center: [3.285, 4.851], radius: 3.0}
      - {center: [0.573, 3.569], radius: 3.0}
      - {center: [41.256, 22.801], radius: 3.0}
      - {center: [43.969, 24.083], radius: 3.0}
      - {center: [46.681, 25.366], radius: 3.0}
      - {center: [49.393, 26.648], radius: 3.0}
      - {center: [21.285, 29.952], radius: 3.0}
      - {center: [18.572, 28.669], radius: 3.0}
      - {center: [15.86, 27.387], radius: 3.0}
      - {center: [13.148, 26.105], radius: 3.0}
      - {center: [10.436, 24.823], radius: 3.0}
      - {center: [7.724, 23.541], radius: 3.0}
      - {center: [5.011, 22.259], radius: 3.0}
      - {center: [2.299, 20.977], radius: 3.0}
      - {center: [34.846, 36.362], radius: 3.0}
      - {center: [37.558, 37.644], radius: 3.0}
      - {center: [40.27, 38.927], radius: 3.0}
      - {center: [42.982, 40.209], radius: 3.0}
      - {center: [45.695, 41.491], radius: 3.0}
      - {center: [48.407, 42.773], radius: 3.0}
    oracle: {waypoints: [[38.715, 10.523], [23.589, 42.519]], planned_length: 35.3912, driven_length: 33.462, optimal_time: 11.154, step_limit: 67, oracle_steps: 34, min_clearance: 4.2601, buffer: 1.0}
    metrics: {closest_obstacle: 4.4546, average_visibility: 6.7801, dispersion: 2.8951, characteristic_dimension: 9.0274, tortuosity: 1.0, score: 0.2616}
  - name: offset_walls-medium-045
    dim: 2
    family: offset_walls
    tier: medium
    step_limit: 61
    start: {position: [9.123, 10.136], heading: 0.24}
    target: {center: [31.719, 31.715], radius: 2.0}
    obstacles:
      - {center: [10.219, 20.582], radius: 3.0}
      - {center: [8.147, 22.752], radius: 3.0}
      - {center: [6.075, 24.921], radius: 3.0}
      - {center: [4.004, 27.091], radius: 3.0}
      - {center: [1.932, 29.26], radius: 3.0}
      - {center: [20.579, 9.734], radius: 3.0}
      - {center: [22.651, 7.564], radius: 3.0}
      - {center: [24.723, 5.395], radius: 3.0}
      - {center: [26.794, 3.225], radius: 3.0}
      - {center: [28.866, 1.055], radius: 3.0}
      - {center: [21.067, 30.941], radius: 3.0}
      - {center: [18.995, 33.111], radius: 3.0}
      - {center: [16.923, 35.281], radius: 3.0}
      - {center: [14.852, 37.45], radius: 3.0}
      - {center: [12.78, 39.62], radius: 3.0}
      - {center: [10.708, 41.789], radius: 3.0}
      - {center: [8.636, 43.959], radius: 3.0}
      - {center: [6.564, 46.129], radius: 3.0}
      - {center: [4.492, 48.298], radius: 3.0}
      - {center: [31.427, 20.093], radius: 3.0}
      - {center: [33.499, 17.924], radius: 3.0}
      - {center: [35.571, 15.754], radius: 3.0}
      - {center: [37.642, 13.585], radius: 3.0}
      - {center: [39.714, 11.415], radius: 3.0}
      - {center: [41.786, 9.245], radius: 3.0}
      - {center: [43.858, 7.076], radius: 3.0}
      - {center: [45.93, 4.906], radius: 3.0}
      - {center: [48.002, 2.736], radius: 3.0}
    oracle: {waypoints: [[9.123, 10.136], [31.719, 31.715]], planned_length: 31.2447, driven_length: 30.0576, optimal_time: 10.0192, step_limit: 61, oracle_steps: 31, min_clearance: 3.453, buffer: 1.0}
    metrics: {closest_obstacle: 3.797, average_visibility: 6.7259, dispersion: 3.1746, characteristic_dimension: 9.0063, tortuosity: 1.0, score: 0.2945}
  - name: offset_walls-medium-046
    dim: 2
    family: offset_walls
    tier: medium
    step_limit: 87
    start: {position: [25.416, 30.06], heading: -1.721}
    target: {center: [6.65, 6.473], radius: 2.0}
    obstacles:
      - {center: [30.019, 16.248], radius: 3.0}
      - {center: [32.367, 14.38], radius: 3.0}
      - {center: [34.714, 12.512], radius: 3.0}
      - {center: [37.062, 10.644], radius: 3.0}
      - {center: [39.41, 8.777], radius: 3.0}
      - {center: [41.757, 6.909], radius: 3.0}
      - {center: [44.105, 5.041], radius: 3.0}
      - {center: [46.452, 3.173], radius: 3.0}
      - {center: [48.8, 1.306], radius: 3.0}
      - {center: [21.02, 23.407], radius: 3.0}
      - {center: [18.672, 25.275], radius: 3.0}
      - {center: [16.324, 27.143], radius: 3.0}
      - {center: [13.977, 29.011], radius: 3.0}
      - {center: [11.629, 30.879], radius: 3.0}
      - {center: [9.281, 32.746], radius: 3.0}
      - {center: [6.934, 34.614], radius: 3.0}
      - {center: [4.586, 36.482], radius: 3.0}
      - {center: [2.238, 38.35], radius: 3.0}
      - {center: [10.658, 14.4], radius: 3.0}
      - {center: [13.006, 12.532], radius: 3.0}
      - {center: [15.354, 10.664], radius: 3.0}
      - {center: [17.701, 8.796], radius: 3.0}
      - {center: [20.049, 6.928], radius: 3.0}
      - {center: [22.397, 5.061], radius: 3.0}
      - {center: [24.744, 3.193], radius: 3.0}
      - {center: [27.092, 1.325], radius: 3.0}
      - {center: [1.659, 21.559], radius: 3.0}
    oracle: {waypoints: [[25.416, 30.06], [26.625, 23.375], [26.125, 20.875], [24.375, 18.875], [22.125, 17.875], [15.125, 17.875], [13.375, 19.375], [10.625, 20.125], [7.875, 19.375], [6.375, 18.125], [5.125, 15.875], [5.125, 12.875], [6.65, 6.473]], planned_length: 43.5761, driven_length: 43.4148, optimal_time: 14.4716, step_limit: 87, oracle_steps: 45, min_clearance: 1.9994, buffer: 1.0}
    metrics: {closest_obstacle: 2.5035, average_visibility: 5.9927, dispersion: 4.0568, characteristic_dimension: 5.5693, tortuosity: 1.4457, score: 0.5087}
  - name: offset_walls-medium-047
    dim: 2
    family: offset_walls
    tier: medium
    step_limit: 91
    start: {position: [36.149, 11.533], heading: 2.504}
    target: {center: [19.049, 38.84], radius: 2.0}
    obstacles:
      - {center: [19.466, 13.691], radius: 3.0}
      - {center: [16.923, 12.099], radius: 3.0}
      - {center: [14.381, 10.507], radius: 3.0}
      - {center: [11.838, 8.915], radius: 3.0}
      - {center: [9.295, 7.323], radius: 3.0}
      - {center: [6.753, 5.731], radius: 3.0}
      - {center: [4.21, 4.139], radius: 3.0}
      - {center: [1.667, 2.546], radius: 3.0}
      - {center: [29.213, 19.795], radius: 3.0}
      - {center: [31.756, 21.387], radius: 3.0}
      - {center: [34.298, 22.979], radius: 3.0}
      - {center: [36.841, 24.571], radius: 3.0}
      - {center: [39.383, 26.163], radius: 3.0}
      - {center: [41.926, 27.755], radius: 3.0}
      - {center: [44.469, 29.348], radius: 3.0}
      - {center: [47.011, 30.94], radius: 3.0}
      - {center: [49.554, 32.532], radius: 3.0}
      - {center: [24.167, 32.563], radius: 3.0}
      - {center: [21.624, 30.971], radius: 3.0}
      - {center: [19.082, 29.379], radius: 3.0}
      - {center: [16.539, 27.787], radius: 3.0}
      - {center: [13.996, 26.195], radius: 3.0}
      - {center: [11.454, 24.603], radius: 3.0}
      - {center: [8.911, 23.011], radius: 3.0}
      - {center: [6.369, 21.418], radius: 3.0}
      - {center: [3.826, 19.826], radius: 3.0}
      - {center: [1.283, 18.234], radius: 3.0}
      - {center: [33.914, 38.667], radius: 3.0}
      - {center: [36.457, 40.259], radius: 3.0}
      - {center: [38.999, 41.851], radius: 3.0}
      - {center: [41.542, 43.443], radius: 3.0}
      - {center: [44.085, 45.035], radius: 3.0}
      - {center: [46.627, 46.627], radius: 3.0}
      - {center: [49.17, 48.219], radius: 3.0}
    oracle: {waypoints: [[36.149, 11.533], [26.375, 14.875], [23.625, 17.375], [23.625, 24.125], [28.875, 29.375], [29.875, 32.125], [29.375, 34.875], [27.375, 37.375], [22.125, 38.875], [19.049, 38.84]], planned_length: 45.6798, driven_length: 45.4843, optimal_time: 15.1614, step_limit: 91, oracle_steps: 47, min_clearance: 2.2161, buffer: 1.0}
    metrics: {closest_obstacle: 2.5083, average_visibility: 6.1094, dispersion: 3.5652, characteristic_dimension: 5.6558, tortuosity: 1.4178, score: 0.4886}
  - name: offset_walls-medium-048
    dim: 2
    family: offset_walls
    tier: medium
    step_limit: 127
    start: {position: [36.564, 39.962], heading: -2.209}
    target: {center: [17.736, 15.692], radius: 2.0}
    obstacles:
      - {center: [46.263, 22.946], radius: 3.0}
      - {center: [48.633, 21.107], radius: 3.0}
      - {center: [37.967, 29.382], radius: 3.0}
      - {center: [35.596, 31.221], radius: 3.0}
      - {center: [33.226, 33.06], radius: 3.0}
      - {center: [30.856, 34.898], radius: 3.0}
      - {center: [28.485, 36.737], radius: 3.0}
      - {center: [26.115, 38.576], radius: 3.0}
      - {center: [23.745, 40.415], radius: 3.0}
      - {center: [21.374, 42.254], radius: 3.0}
      - {center: [19.004, 44.093], radius: 3.0}
      - {center: [16.633, 45.932], radius: 3.0}
      - {center: [14.263, 47.77], radius: 3.0}
      - {center: [11.893, 49.609], radius: 3.0}
      - {center: [19.945, 28.175], radius: 3.0}
      - {center: [22.315, 26.336], radius: 3.0}
      - {center: [24.685, 24.498], radius: 3.0}
      - {center: [27.056, 22.659], radius: 3.0}
      - {center: [29.426, 20.82], radius: 3.0}
      - {center: [31.797, 18.981], radius: 3.0}
      - {center: [34.167, 17.142], radius: 3.0}
      - {center: [36.537, 15.303], radius: 3.0}
      - {center: [38.908, 13.464], radius: 3.0}
      - {center: [41.278, 11.626], radius: 3.0}
      - {center: [43.648, 9.787], radius: 3.0}
      - {center: [46.019, 7.948], radius: 3.0}
      - {center: [48.389, 6.109], radius: 3.0}
      - {center: [11.648, 34.611], radius: 3.0}
      - {center: [9.278, 36.45], radius: 3.0}
      - {center: [6.908, 38.289], radius: 3.0}
      - {center: [4.537, 40.128], radius: 3.0}
      - {center: [2.167, 41.967], radius: 3.0}
    oracle: {waypoints: [[36.564, 39.962], [42.875, 31.125], [43.125, 28.625], [42.125, 26.375], [39.875, 24.375], [34.375, 24.375], [21.625, 33.125], [19.375, 33.375], [17.375, 32.625], [15.875, 31.375], [14.875, 29.125], [14.875, 26.875], [17.736, 15.692]], planned_length: 62.4157, driven_length: 63.4127, optimal_time: 21.1376, step_limit: 127, oracle_steps: 67, min_clearance: 1.8851, buffer: 0.5}
    metrics: {closest_obstacle: 2.0071, average_visibility: 5.6973, dispersion: 3.5936, characteristic_dimension: 4.5631, tortuosity: 2.032, score: 0.5818}
  - name: offset_walls-medium-049
    dim: 2
    family: offset_walls
    tier: medium
    step_limit: 93
    start: {position: [9.059, 17.179], heading: -0.225}
    target: {center: [42.553, 14.314], radius: 2.0}
    obstacles:
      - {center: [19.672, 15.549], radius: 3.0}
      - {center: [19.928, 18.538], radius: 3.0}
      - {center: [20.184, 21.527], radius: 3.0}
      - {center: [20.44, 24.516], radius: 3.0}
      - {center: [20.695, 27.505], radius: 3.0}
      - {center: [20.951, 30.494], radius: 3.0}
      - {center: [21.207, 33.483], radius: 3.0}
      - {center: [21.463, 36.472], radius: 3.0}
      - {center: [21.718, 39.461], radius: 3.0}
      - {center: [21.974, 42.45], radius: 3.0}
      - {center: [22.23, 45.44], radius: 3.0}
      - {center: [22.486, 48.429], radius: 3.0}
      - {center: [18.692, 4.091], radius: 3.0}
      - {center: [18.436, 1.102], radius: 3.0}
      - {center: [34.317, 28.347], radius: 3.0}
      - {center: [34.572, 31.336], radius: 3.0}
      - {center: [34.828, 34.325], radius: 3.0}
      - {center: [35.084, 37.314], radius: 3.0}
      - {center: [35.34, 40.303], radius: 3.0}
      - {center: [35.595, 43.292], radius: 3.0}
      - {center: [35.851, 46.281], radius: 3.0}
      - {center: [36.107, 49.27], radius: 3.0}
      - {center: [33.336, 16.889], radius: 3.0}
      - {center: [33.081, 13.9], radius: 3.0}
      - {center: [32.825, 10.911], radius: 3.0}
      - {center: [32.569, 7.922], radius: 3.0}
      - {center: [32.313, 4.932], radius: 3.0}
      - {center: [32.058, 1.943], radius: 3.0}
    oracle: {waypoints: [[9.059, 17.179], [16.875, 10.625], [19.375, 9.875], [21.875, 10.375], [23.375, 11.375], [27.625, 16.625], [28.125, 19.125], [29.625, 21.125], [31.875, 22.375], [33.625, 22.625], [36.125, 21.875], [42.625, 15.625], [42.553, 14.314]], planned_length: 46.2488, driven_length: 46.3886, optimal_time: 15.4629, step_limit: 93, oracle_steps: 48, min_clearance: 2.1345, buffer: 1.0}
    metrics: {closest_obstacle: 2.505, average_visibility: 6.1565, dispersion: 3.4839, characteristic_dimension: 5.5389, tortuosity: 1.3758, score: 0.4831}
