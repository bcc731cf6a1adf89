layouts:
  - name: offset_walls-easy-000
    dim: 2
    family: offset_walls
    tier: easy
    step_limit: 63
    start: {position: [38.475, 21.776], heading: 3.108}
    target: {center: [6.11, 25.122], radius: 2.0}
    obstacles:
      - {center: [28.551, 15.166], radius: 3.0}
      - {center: [28.242, 12.182], radius: 3.0}
      - {center: [27.934, 9.198], radius: 3.0}
      - {center: [27.625, 6.214], radius: 3.0}
      - {center: [27.317, 3.23], radius: 3.0}
      - {center: [27.008, 0.246], radius: 3.0}
      - {center: [30.094, 30.087], radius: 3.0}
      - {center: [30.402, 33.071], radius: 3.0}
      - {center: [30.711, 36.055], radius: 3.0}
      - {center: [31.019, 39.039], radius: 3.0}
      - {center: [31.328, 42.023], radius: 3.0}
      - {center: [31.636, 45.007], radius: 3.0}
      - {center: [31.945, 47.991], radius: 3.0}
      - {center: [13.63, 16.709], radius: 3.0}
      - {center: [13.322, 13.725], radius: 3.0}
      - {center: [13.013, 10.741], radius: 3.0}
      - {center: [12.705, 7.757], radius: 3.0}
      - {center: [12.396, 4.773], radius: 3.0}
      - {center: [12.088, 1.788], radius: 3.0}
      - {center: [15.173, 31.629], radius: 3.0}
      - {center: [15.482, 34.613], radius: 3.0}
      - {center: [15.79, 37.598], radius: 3.0}
      - {center: [16.099, 40.582], radius: 3.0}
      - {center: [16.407, 43.566], radius: 3.0}
      - {center: [16.716, 46.55], radius: 3.0}
      - {center: [17.024, 49.534], radius: 3.0}
    oracle: {waypoints: [[38.475, 21.776], [6.11, 25.122]], planned_length: 32.5375, driven_length: 31.4966, optimal_time: 10.4989, step_limit: 63, oracle_steps: 32, min_clearance: 4.3196, buffer: 1.0}
    metrics: {closest_obstacle: 4.4051, average_visibility: 6.7569, dispersion: 3.1364, characteristic_dimension: 9.1228, tortuosity: 1.0, score: 0.2684}
  - name: offset_walls-easy-001
    dim: 2
    family: offset_walls
    tier: easy
    step_limit: 102
    start: {position: [5.586, 39.489], heading: -1.461}
    target: {center: [9.791, 5.39], radius: 2.0}
    obstacles:
      - {center: [10.421, 28.823], radius: 3.0}
      - {center: [13.398, 29.19], radius: 3.0}
      - {center: [16.376, 29.558], radius: 3.0}
      - {center: [19.353, 29.925], radius: 3.0}
      - {center: [22.331, 30.292], radius: 3.0}
      - {center: [25.308, 30.659], radius: 3.0}
      - {center: [28.286, 31.026], radius: 3.0}
      - {center: [31.263, 31.394], radius: 3.0}
      - {center: [34.241, 31.761], radius: 3.0}
      - {center: [37.218, 32.128], radius: 3.0}
      - {center: [40.195, 32.495], radius: 3.0}
      - {center: [43.173, 32.862], radius: 3.0}
      - {center: [46.15, 33.23], radius: 3.0}
      - {center: [49.128, 33.597], radius: 3.0}
      - {center: [0.0, 27.538], radius: 3.0}
      - {center: [26.474, 18.712], radius: 3.0}
      - {center: [29.451, 19.079], radius: 3.0}
      - {center: [32.429, 19.446], radius: 3.0}
      - {center: [35.406, 19.814], radius: 3.0}
      - {center: [38.383, 20.181], radius: 3.0}
      - {center: [41.361, 20.548], radius: 3.0}
      - {center: [44.338, 20.915], radius: 3.0}
      - {center: [47.316, 21.282], radius: 3.0}
      - {center: [16.053, 17.427], radius: 3.0}
      - {center: [13.075, 17.06], radius: 3.0}
      - {center: [10.098, 16.692], radius: 3.0}
      - {center: [7.12, 16.325], radius: 3.0}
      - {center: [4.143, 15.958], radius: 3.0}
      - {center: [1.165, 15.591], radius: 3.0}
    oracle: {waypoints: [[5.586, 39.489], [5.375, 27.625], [6.375, 25.625], [10.125, 22.625], [16.625, 22.625], [18.625, 21.875], [20.125, 20.625], [21.125, 18.375], [21.125, 16.125], [20.125, 14.375], [10.375, 5.375], [9.791, 5.39]], planned_length: 50.0737, driven_length: 50.7214, optimal_time: 16.9071, step_limit: 102, oracle_steps: 52, min_clearance: 1.928, buffer: 0.5}
    metrics: {closest_obstacle: 2.0046, average_visibility: 5.8903, dispersion: 3.7426, characteristic_dimension: 4.5638, tortuosity: 1.4574, score: 0.5413}
  - name: offset_walls-easy-002
    dim: 2
    family: offset_walls
    tier: easy
    step_limit: 92
    start: {position: [12.044, 37.586], heading: -1.216}
    target: {center: [27.658, 9.83], radius: 2.0}
    obstacles:
      - {center: [27.37, 36.769], radius: 3.0}
      - {center: [29.984, 38.24], radius: 3.0}
      - {center: [32.599, 39.711], radius: 3.0}
      - {center: [35.213, 41.182], radius: 3.0}
      - {center: [37.828, 42.653], radius: 3.0}
      - {center: [40.443, 44.124], radius: 3.0}
      - {center: [43.057, 45.595], radius: 3.0}
      - {center: [45.672, 47.066], radius: 3.0}
      - {center: [48.287, 48.537], radius: 3.0}
      - {center: [17.347, 31.131], radius: 3.0}
      - {center: [14.732, 29.66], radius: 3.0}
      - {center: [12.118, 28.189], radius: 3.0}
      - {center: [9.503, 26.718], radius: 3.0}
      - {center: [6.888, 25.247], radius: 3.0}
      - {center: [4.274, 23.776], radius: 3.0}
      - {center: [1.659, 22.305], radius: 3.0}
      - {center: [21.787, 18.139], radius: 3.0}
      - {center: [24.402, 19.61], radius: 3.0}
      - {center: [27.016, 21.081], radius: 3.0}
      - {center: [29.631, 22.552], radius: 3.0}
      - {center: [32.246, 24.023], radius: 3.0}
      - {center: [34.86, 25.494], radius: 3.0}
      - {center: [37.475, 26.965], radius: 3.0}
      - {center: [40.09, 28.436], radius: 3.0}
      - {center: [42.704, 29.906], radius: 3.0}
      - {center: [45.319, 31.377], radius: 3.0}
      - {center: [47.934, 32.848], radius: 3.0}
      - {center: [11.764, 12.5], radius: 3.0}
      - {center: [9.15, 11.029], radius: 3.0}
      - {center: [6.535, 9.558], radius: 3.0}
      - {center: [3.921, 8.087], radius: 3.0}
      - {center: [1.306, 6.616], radius: 3.0}
    oracle: {waypoints: [[12.044, 37.586], [19.625, 36.375], [22.375, 34.125], [22.875, 31.625], [22.875, 27.125], [17.125, 21.375], [16.125, 18.875], [16.375, 16.375], [17.625, 14.375], [23.625, 9.875], [27.658, 9.83]], planned_length: 45.5083, driven_length: 45.8017, optimal_time: 15.2672, step_limit: 92, oracle_steps: 49, min_clearance: 2.3458, buffer: 1.0}
    metrics: {closest_obstacle: 2.5013, average_visibility: 6.1289, dispersion: 3.6087, characteristic_dimension: 5.5778, tortuosity: 1.429, score: 0.4919}
  - name: offset_walls-easy-003
    dim: 2
    family: offset_walls
    tier: easy
    step_limit: 61
    start: {position: [12.071, 8.661], heading: 1.132}
    target: {center: [23.919, 37.934], radius: 2.0}
    obstacles:
      - {center: [8.512, 21.057], radius: 3.0}
      - {center: [5.731, 22.183], radius: 3.0}
      - {center: [2.95, 23.308], radius: 3.0}
      - {center: [0.169, 24.434], radius: 3.0}
      - {center: [22.416, 15.429], radius: 3.0}
      - {center: [25.197, 14.303], radius: 3.0}
      - {center: [27.977, 13.178], radius: 3.0}
      - {center: [30.758, 12.052], radius: 3.0}
      - {center: [33.539, 10.927], radius: 3.0}
      - {center: [36.32, 9.801], radius: 3.0}
      - {center: [39.101, 8.675], radius: 3.0}
      - {center: [41.882, 7.55], radius: 3.0}
      - {center: [44.662, 6.424], radius: 3.0}
      - {center: [47.443, 5.298], radius: 3.0}
      - {center: [14.14, 34.961], radius: 3.0}
      - {center: [11.359, 36.087], radius: 3.0}
      - {center: [8.578, 37.212], radius: 3.0}
      - {center: [5.797, 38.338], radius: 3.0}
      - {center: [3.016, 39.463], radius: 3.0}
      - {center: [0.235, 40.589], radius: 3.0}
      - {center: [28.044, 29.333], radius: 3.0}
      - {center: [30.825, 28.207], radius: 3.0}
      - {center: [33.605, 27.082], radius: 3.0}
      - {center: [36.386, 25.956], radius: 3.0}
      - {center: [39.167, 24.831], radius: 3.0}
      - {center: [41.948, 23.705], radius: 3.0}
      - {center: [44.729, 22.579], radius: 3.0}
      - {center: [47.51, 21.454], radius: 3.0}
    oracle: {waypoints: [[12.071, 8.661], [23.919, 37.934]], planned_length: 31.5798, driven_length: 30.4962, optimal_time: 10.1654, step_limit: 61, oracle_steps: 31, min_clearance: 4.0891, buffer: 1.0}
    metrics: {closest_obstacle: 4.0503, average_visibility: 6.7442, dispersion: 3.0938, characteristic_dimension: 9.001, tortuosity: 1.0, score: 0.2828}
  - name: offset_walls-easy-004
    dim: 2
    family: offset_walls
    tier: easy
    step_limit: 128
    start: {position: [7.806, 32.724], heading: -0.747}
    target: {center: [36.908, 17.889], radius: 2.0}
    obstacles:
      - {center: [26.516, 43.328], radius: 3.0}
      - {center: [27.879, 46.001], radius: 3.0}
      - {center: [29.241, 48.674], radius: 3.0}
      - {center: [21.748, 33.974], radius: 3.0}
      - {center: [20.386, 31.301], radius: 3.0}
      - {center: [19.023, 28.628], radius: 3.0}
      - {center: [17.661, 25.955], radius: 3.0}
      - {center: [16.298, 23.282], radius: 3.0}
      - {center: [14.936, 20.61], radius: 3.0}
      - {center: [13.574, 17.937], radius: 3.0}
      - {center: [12.211, 15.264], radius: 3.0}
      - {center: [10.849, 12.591], radius: 3.0}
      - {center: [9.486, 9.918], radius: 3.0}
      - {center: [8.124, 7.246], radius: 3.0}
      - {center: [6.761, 4.573], radius: 3.0}
      - {center: [5.399, 1.9], radius: 3.0}
      - {center: [26.308, 16.496], radius: 3.0}
      - {center: [27.671, 19.169], radius: 3.0}
      - {center: [29.033, 21.842], radius: 3.0}
      - {center: [30.396, 24.515], radius: 3.0}
      - {center: [31.758, 27.188], radius: 3.0}
      - {center: [33.12, 29.86], radius: 3.0}
      - {center: [34.483, 32.533], radius: 3.0}
      - {center: [35.845, 35.206], radius: 3.0}
      - {center: [37.208, 37.879], radius: 3.0}
      - {center: [38.57, 40.551], radius: 3.0}
      - {center: [39.932, 43.224], radius: 3.0}
      - {center: [41.295, 45.897], radius: 3.0}
      - {center: [42.657, 48.57], radius: 3.0}
      - {center: [21.54, 7.142], radius: 3.0}
      - {center: [20.177, 4.469], radius: 3.0}
      - {center: [18.815, 1.796], radius: 3.0}
    oracle: {waypoints: [[7.806, 32.724], [20.875, 39.125], [23.375, 38.875], [25.375, 37.625], [26.875, 35.375], [26.625, 30.125], [21.125, 17.125], [21.375, 14.875], [22.875, 12.625], [24.625, 11.625], [27.375, 11.375], [29.375, 12.375], [36.908, 17.889]], planned_length: 62.8155, driven_length: 63.5864, optimal_time: 21.1955, step_limit: 128, oracle_steps: 67, min_clearance: 1.803, buffer: 0.5}
    metrics: {closest_obstacle: 2.0038, average_visibility: 5.7576, dispersion: 3.4625, characteristic_dimension: 4.5261, tortuosity: 1.923, score: 0.572}
  - name: offset_walls-easy-005
    dim: 2
    family: offset_walls
    tier: easy
    step_limit: 127
    start: {position: [24.266, 35.822], heading: -1.928}
    target: {center: [25.655, 5.333], radius: 2.0}
    obstacles:
      - {center: [40.873, 29.159], radius: 3.0}
      - {center: [43.87, 29.296], radius: 3.0}
      - {center: [46.867, 29.432], radius: 3.0}
      - {center: [49.864, 29.569], radius: 3.0}
      - {center: [30.384, 28.681], radius: 3.0}
      - {center: [27.387, 28.545], radius: 3.0}
      - {center: [24.39, 28.409], radius: 3.0}
      - {center: [21.393, 28.272], radius: 3.0}
      - {center: [18.396, 28.136], radius: 3.0}
      - {center: [15.4, 27.999], radius: 3.0}
      - {center: [12.403, 27.863], radius: 3.0}
      - {center: [9.406, 27.726], radius: 3.0}
      - {center: [6.409, 27.59], radius: 3.0}
      - {center: [3.412, 27.453], radius: 3.0}
      - {center: [0.415, 27.317], radius: 3.0}
      - {center: [17.444, 16.08], radius: 3.0}
      - {center: [20.441, 16.216], radius: 3.0}
      - {center: [23.438, 16.353], radius: 3.0}
      - {center: [26.435, 16.489], radius: 3.0}
      - {center: [29.431, 16.626], radius: 3.0}
      - {center: [32.428, 16.762], radius: 3.0}
      - {center: [35.425, 16.899], radius: 3.0}
      - {center: [38.422, 17.035], radius: 3.0}
      - {center: [41.419, 17.172], radius: 3.0}
      - {center: [44.416, 17.308], radius: 3.0}
      - {center: [47.413, 17.445], radius: 3.0}
      - {center: [6.955, 15.602], radius: 3.0}
      - {center: [3.958, 15.466], radius: 3.0}
      - {center: [0.961, 15.329], radius: 3.0}
    oracle: {waypoints: [[24.266, 35.822], [33.125, 33.125], [35.125, 30.875], [35.625, 28.625], [34.875, 26.125], [30.875, 21.875], [16.125, 21.125], [14.375, 20.125], [13.125, 18.875], [12.375, 16.875], [12.375, 14.875], [13.625, 12.625], [24.125, 5.375], [25.655, 5.333]], planned_length: 62.5748, driven_length: 63.4388, optimal_time: 21.1463, step_limit: 127, oracle_steps: 68, min_clearance: 1.5816, buffer: 0.5}
    metrics: {closest_obstacle: 2.0012, average_visibility: 5.6803, dispersion: 3.6349, characteristic_dimension: 4.5094, tortuosity: 2.0502, score: 0.5854}
  - name: offset_walls-easy-006
    dim: 2
    family: offset_walls
    tier: easy
    step_limit: 72
    start: {position: [44.862, 7.879], heading: 2.04}
    target: {center: [39.381, 37.432], radius: 2.0}
    obstacles:
      - {center: [38.693, 15.213], radius: 3.0}
      - {center: [35.743, 14.666], radius: 3.0}
      - {center: [32.793, 14.119], radius: 3.0}
      - {center: [29.844, 13.572], radius: 3.0}
      - {center: [26.894, 13.025], radius: 3.0}
      - {center: [23.944, 12.478], radius: 3.0}
      - {center: [20.995, 11.931], radius: 3.0}
      - {center: [18.045, 11.384], radius: 3.0}
      - {center: [15.095, 10.837], radius: 3.0}
      - {center: [12.145, 10.29], radius: 3.0}
      - {center: [9.196, 9.743], radius: 3.0}
      - {center: [6.246, 9.196], radius: 3.0}
      - {center: [3.296, 8.649], radius: 3.0}
      - {center: [0.347, 8.102], radius: 3.0}
      - {center: [50.0, 17.31], radius: 3.0}
      - {center: [28.015, 26.963], radius: 3.0}
      - {center: [25.065, 26.416], radius: 3.0}
      - {center: [22.115, 25.869], radius: 3.0}
      - {center: [19.166, 25.322], radius: 3.0}
      - {center: [16.216, 24.775], radius: 3.0}
      - {center: [13.266, 24.228], radius: 3.0}
      - {center: [10.317, 23.681], radius: 3.0}
      - {center: [7.367, 23.134], radius: 3.0}
      - {center: [4.417, 22.587], radius: 3.0}
      - {center: [1.467, 22.04], radius: 3.0}
      - {center: [39.322, 29.06], radius: 3.0}
      - {center: [42.272, 29.607], radius: 3.0}
      - {center: [45.221, 30.154], radius: 3.0}
      - {center: [48.171, 30.701], radius: 3.0}
    oracle: {waypoints: [[44.862, 7.879], [44.125, 16.875], [43.125, 18.625], [40.125, 21.375], [35.375, 25.125], [34.375, 26.375], [33.625, 28.875], [34.125, 31.375], [36.125, 33.875], [39.381, 37.432]], planned_length: 35.9474, driven_length: 35.9675, optimal_time: 11.9892, step_limit: 72, oracle_steps: 37, min_clearance: 2.3696, buffer: 1.0}
    metrics: {closest_obstacle: 2.5052, average_visibility: 6.0841, dispersion: 3.9034, characteristic_dimension: 5.6854, tortuosity: 1.196, score: 0.4712}
  - name: offset_walls-easy-007
    dim: 2
    family: offset_walls
    tier: easy
    step_limit: 63
    start: {position: [38.124, 13.079], heading: 2.357}
    target: {center: [8.763, 26.922], radius: 2.0}
    obstacles:
      - {center: [25.769, 11.37], radius: 3.0}
      - {center: [24.489, 8.656], radius: 3.0}
      - {center: [23.21, 5.943], radius: 3.0}
      - {center: [21.93, 3.229], radius: 3.0}
      - {center: [20.651, 0.516], radius: 3.0}
      - {center: [32.166, 24.937], radius: 3.0}
      - {center: [33.445, 27.651], radius: 3.0}
      - {center: [34.725, 30.364], radius: 3.0}
      - {center: [36.004, 33.078], radius: 3.0}
      - {center: [37.283, 35.791], radius: 3.0}
      - {center: [38.563, 38.505], radius: 3.0}
      - {center: [39.842, 41.218], radius: 3.0}
      - {center: [41.122, 43.932], radius: 3.0}
      - {center: [42.401, 46.645], radius: 3.0}
      - {center: [43.681, 49.359], radius: 3.0}
      - {center: [12.201, 17.767], radius: 3.0}
      - {center: [10.922, 15.054], radius: 3.0}
      - {center: [9.642, 12.34], radius: 3.0}
      - {center: [8.363, 9.627], radius: 3.0}
      - {center: [7.083, 6.913], radius: 3.0}
      - {center: [5.804, 4.2], radius: 3.0}
      - {center: [4.525, 1.486], radius: 3.0}
      - {center: [18.598, 31.335], radius: 3.0}
      - {center: [19.878, 34.048], radius: 3.0}
      - {center: [21.157, 36.762], radius: 3.0}
      - {center: [22.437, 39.475], radius: 3.0}
      - {center: [23.716, 42.189], radius: 3.0}
      - {center: [24.995, 44.902], radius: 3.0}
      - {center: [26.275, 47.616], radius: 3.0}
    oracle: {waypoints: [[38.124, 13.079], [8.763, 26.922]], planned_length: 32.4607, driven_length: 31.3258, optimal_time: 10.4419, step_limit: 63, oracle_steps: 32, min_clearance: 3.6039, buffer: 1.0}
    metrics: {closest_obstacle: 3.8147, average_visibility: 6.7389, dispersion: 3.0382, characteristic_dimension: 9.0273, tortuosity: 1.0, score: 0.2897}
  - name: offset_walls-easy-008
    dim: 2
    family: offset_walls
    tier: easy
    step_limit: 63
    start: {position: [39.626, 40.129], heading: -2.504}
    target: {center: [21.344, 13.065], radius: 2.0}
    obstacles:
      - {center: [40.57, 29.117], radius: 3.0}
      - {center: [43.056, 27.437], radius: 3.0}
      - {center: [45.542, 25.758], radius: 3.0}
      - {center: [48.028, 24.079], radius: 3.0}
      - {center: [28.141, 37.513], radius: 3.0}
      - {center: [25.655, 39.192], radius: 3.0}
      - {center: [23.169, 40.872], radius: 3.0}
      - {center: [20.683, 42.551], radius: 3.0}
      - {center: [18.197, 44.23], radius: 3.0}
      - {center: [15.711, 45.909], radius: 3.0}
      - {center: [13.225, 47.589], radius: 3.0}
      - {center: [10.739, 49.268], radius: 3.0}
      - {center: [32.174, 16.687], radius: 3.0}
      - {center: [34.66, 15.008], radius: 3.0}
      - {center: [37.146, 13.328], radius: 3.0}
      - {center: [39.632, 11.649], radius: 3.0}
      - {center: [42.118, 9.97], radius: 3.0}
      - {center: [44.604, 8.291], radius: 3.0}
      - {center: [47.09, 6.611], radius: 3.0}
      - {center: [49.576, 4.932], radius: 3.0}
      - {center: [19.744, 25.083], radius: 3.0}
      - {center: [17.258, 26.762], radius: 3.0}
      - {center: [14.772, 28.442], radius: 3.0}
      - {center: [12.286, 30.121], radius: 3.0}
      - {center: [9.8, 31.8], radius: 3.0}
      - {center: [7.314, 33.479], radius: 3.0}
      - {center: [4.828, 35.159], radius: 3.0}
      - {center: [2.342, 36.838], radius: 3.0}
    oracle: {waypoints: [[39.626, 40.129], [21.344, 13.065]], planned_length: 32.6602, driven_length: 31.331, optimal_time: 10.4437, step_limit: 63, oracle_steps: 32, min_clearance: 3.6673, buffer: 1.0}
    metrics: {closest_obstacle: 3.9474, average_visibility: 6.75, dispersion: 3.0909, characteristic_dimension: 9.4468, tortuosity: 1.0, score: 0.2782}
  - name: offset_walls-easy-009
    dim: 2
    family: offset_walls
    tier: easy
    step_limit: 132
    start: {position: [15.854, 11.224], heading: 0.612}
    target: {center: [44.489, 32.858], radius: 2.0}
    obstacles:
      - {center: [13.998, 32.57], radius: 3.0}
      - {center: [12.19, 34.963], radius: 3.0}
      - {center: [10.381, 37.357], radius: 3.0}
      - {center: [8.573, 39.751], radius: 3.0}
      - {center: [6.764, 42.144], radius: 3.0}
      - {center: [4.956, 44.538], radius: 3.0}
      - {center: [3.147, 46.932], radius: 3.0}
      - {center: [1.339, 49.325], radius: 3.0}
      - {center: [20.327, 24.192], radius: 3.0}
      - {center: [22.136, 21.798], radius: 3.0}
      - {center: [23.944, 19.405], radius: 3.0}
      - {center: [25.753, 17.011], radius: 3.0}
      - {center: [27.561, 14.617], radius: 3.0}
      - {center: [29.37, 12.224], radius: 3.0}
      - {center: [31.178, 9.83], radius: 3.0}
      - {center: [32.986, 7.436], radius: 3.0}
      - {center: [34.795, 5.043], radius: 3.0}
      - {center: [36.603, 2.649], radius: 3.0}
      - {center: [38.412, 0.255], radius: 3.0}
      - {center: [38.04, 20.654], radius: 3.0}
      - {center: [36.232, 23.048], radius: 3.0}
      - {center: [34.423, 25.442], radius: 3.0}
      - {center: [32.615, 27.835], radius: 3.0}
      - {center: [30.806, 30.229], radius: 3.0}
      - {center: [28.998, 32.623], radius: 3.0}
      - {center: [27.189, 35.016], radius: 3.0}
      - {center: [25.381, 37.41], radius: 3.0}
      - {center: [23.573, 39.804], radius: 3.0}
      - {center: [21.764, 42.197], radius: 3.0}
      - {center: [19.956, 44.591], radius: 3.0}
      - {center: [18.147, 46.984], radius: 3.0}
      - {center: [16.339, 49.378], radius: 3.0}
      - {center: [44.369, 12.276], radius: 3.0}
      - {center: [46.178, 9.883], radius: 3.0}
      - {center: [47.986, 7.489], radius: 3.0}
      - {center: [49.795, 5.095], radius: 3.0}
    oracle: {waypoints: [[15.854, 11.224], [15.125, 24.875], [16.125, 27.125], [18.375, 29.375], [22.625, 29.125], [35.125, 16.375], [37.125, 15.625], [39.375, 15.625], [41.125, 16.625], [44.375, 20.125], [44.489, 32.858]], planned_length: 65.3386, driven_length: 65.8101, optimal_time: 21.9367, step_limit: 132, oracle_steps: 69, min_clearance: 1.7743, buffer: 0.5}
    metrics: {closest_obstacle: 2.0025, average_visibility: 5.8317, dispersion: 3.7719, characteristic_dimension: 4.5778, tortuosity: 1.8206, score: 0.5709}
  - name: offset_walls-easy-010
    dim: 2
    family: offset_walls
    tier: easy
    step_limit: 95
    start: {position: [23.601, 7.293], heading: 1.792}
    target: {center: [17.351, 42.337], radius: 2.0}
    obstacles:
      - {center: [9.421, 15.248], radius: 3.0}
      - {center: [6.467, 14.722], radius: 3.0}
      - {center: [3.514, 14.195], radius: 3.0}
      - {center: [0.561, 13.668], radius: 3.0}
      - {center: [20.742, 17.267], radius: 3.0}
      - {center: [23.695, 17.794], radius: 3.0}
      - {center: [26.649, 18.321], radius: 3.0}
      - {center: [29.602, 18.848], radius: 3.0}
      - {center: [32.556, 19.374], radius: 3.0}
      - {center: [35.509, 19.901], radius: 3.0}
      - {center: [38.462, 20.428], radius: 3.0}
      - {center: [41.416, 20.955], radius: 3.0}
      - {center: [44.369, 21.481], radius: 3.0}
      - {center: [47.323, 22.008], radius: 3.0}
      - {center: [20.833, 30.997], radius: 3.0}
      - {center: [17.88, 30.47], radius: 3.0}
      - {center: [14.926, 29.943], radius: 3.0}
      - {center: [11.973, 29.416], radius: 3.0}
      - {center: [9.019, 28.89], radius: 3.0}
      - {center: [6.066, 28.363], radius: 3.0}
      - {center: [3.113, 27.836], radius: 3.0}
      - {center: [0.159, 27.309], radius: 3.0}
      - {center: [32.154, 33.016], radius: 3.0}
      - {center: [35.108, 33.543], radius: 3.0}
      - {center: [38.061, 34.069], radius: 3.0}
      - {center: [41.014, 34.596], radius: 3.0}
      - {center: [43.968, 35.123], radius: 3.0}
      - {center: [46.921, 35.65], radius: 3.0}
      - {center: [49.875, 36.176], radius: 3.0}
    oracle: {waypoints: [[23.601, 7.293], [16.375, 13.625], [15.125, 16.125], [15.375, 19.125], [16.625, 21.125], [24.875, 27.125], [26.125, 28.875], [26.375, 30.875], [26.375, 32.375], [25.125, 34.625], [17.351, 42.337]], planned_length: 47.1633, driven_length: 47.491, optimal_time: 15.8303, step_limit: 95, oracle_steps: 49, min_clearance: 2.3737, buffer: 1.0}
    metrics: {closest_obstacle: 2.5029, average_visibility: 6.1776, dispersion: 3.3684, characteristic_dimension: 5.6723, tortuosity: 1.3249, score: 0.4717}
  - name: offset_walls-easy-011
    dim: 2
    family: offset_walls
    tier: easy
    step_limit: 63
    start: {position: [43.011, 18.131], heading: -3.029}
    target: {center: [12.23, 29.078], radius: 2.0}
    obstacles:
      - {center: [31.837, 14.697], radius: 3.0}
      - {center: [30.832, 11.87], radius: 3.0}
      - {center: [29.826, 9.044], radius: 3.0}
      - {center: [28.821, 6.217], radius: 3.0}
      - {center: [27.816, 3.39], radius: 3.0}
      - {center: [26.811, 0.564], radius: 3.0}
      - {center: [36.863, 28.83], radius: 3.0}
      - {center: [37.868, 31.656], radius: 3.0}
      - {center: [38.873, 34.483], radius: 3.0}
      - {center: [39.878, 37.31], radius: 3.0}
      - {center: [40.883, 40.136], radius: 3.0}
      - {center: [41.888, 42.963], radius: 3.0}
      - {center: [42.894, 45.789], radius: 3.0}
      - {center: [43.899, 48.616], radius: 3.0}
      - {center: [17.704, 19.723], radius: 3.0}
      - {center: [16.699, 16.896], radius: 3.0}
      - {center: [15.693, 14.069], radius: 3.0}
      - {center: [14.688, 11.243], radius: 3.0}
      - {center: [13.683, 8.416], radius: 3.0}
      - {center: [12.678, 5.59], radius: 3.0}
      - {center: [11.673, 2.763], radius: 3.0}
      - {center: [22.73, 33.856], radius: 3.0}
      - {center: [23.735, 36.682], radius: 3.0}
      - {center: [24.74, 39.509], radius: 3.0}
      - {center: [25.745, 42.335], radius: 3.0}
      - {center: [26.75, 45.162], radius: 3.0}
      - {center: [27.755, 47.989], radius: 3.0}
    oracle: {waypoints: [[43.011, 18.131], [12.23, 29.078]], planned_length: 32.6697, driven_length: 31.1914, optimal_time: 10.3971, step_limit: 63, oracle_steps: 32, min_clearance: 4.0271, buffer: 1.0}
    metrics: {closest_obstacle: 3.9802, average_visibility: 6.7483, dispersion: 3.1212, characteristic_dimension: 9.03, tortuosity: 1.0, score: 0.2854}
  - name: offset_walls-easy-012
    dim: 2
    family: offset_walls
    tier: easy
    step_limit: 126
    start: {position: [29.626, 21.338], heading: 2.302}
    target: {center: [9.494, 43.633], radius: 2.0}
    obstacles:
      - {center: [11.483, 16.502], radius: 3.0}
      - {center: [9.257, 14.491], radius: 3.0}
      - {center: [7.03, 12.481], radius: 3.0}
      - {center: [4.804, 10.47], radius: 3.0}
      - {center: [2.577, 8.459], radius: 3.0}
      - {center: [0.35, 6.449], radius: 3.0}
      - {center: [19.276, 23.539], radius: 3.0}
      - {center: [21.502, 25.55], radius: 3.0}
      - {center: [23.729, 27.56], radius: 3.0}
      - {center: [25.956, 29.571], radius: 3.0}
      - {center: [28.182, 31.581], radius: 3.0}
      - {center: [30.409, 33.592], radius: 3.0}
      - {center: [32.635, 35.603], radius: 3.0}
      - {center: [34.862, 37.613], radius: 3.0}
      - {center: [37.088, 39.624], radius: 3.0}
      - {center: [39.315, 41.634], radius: 3.0}
      - {center: [41.541, 43.645], radius: 3.0}
      - {center: [43.768, 45.656], radius: 3.0}
      - {center: [45.994, 47.666], radius: 3.0}
      - {center: [48.221, 49.677], radius: 3.0}
      - {center: [21.253, 41.493], radius: 3.0}
      - {center: [19.026, 39.482], radius: 3.0}
      - {center: [16.8, 37.472], radius: 3.0}
      - {center: [14.573, 35.461], radius: 3.0}
      - {center: [12.347, 33.45], radius: 3.0}
      - {center: [10.12, 31.44], radius: 3.0}
      - {center: [7.894, 29.429], radius: 3.0}
      - {center: [5.667, 27.419], radius: 3.0}
      - {center: [3.441, 25.408], radius: 3.0}
      - {center: [1.214, 23.397], radius: 3.0}
      - {center: [29.046, 48.53], radius: 3.0}
    oracle: {waypoints: [[29.626, 21.338], [19.625, 18.375], [17.625, 18.625], [15.375, 20.125], [14.125, 22.625], [14.375, 25.875], [25.875, 39.125], [26.375, 41.375], [26.125, 43.375], [24.375, 45.625], [22.125, 46.625], [19.375, 46.375], [9.494, 43.633]], planned_length: 61.3985, driven_length: 62.8663, optimal_time: 20.9554, step_limit: 126, oracle_steps: 66, min_clearance: 1.8555, buffer: 0.5}
    metrics: {closest_obstacle: 2.0022, average_visibility: 5.5616, dispersion: 3.9676, characteristic_dimension: 4.5103, tortuosity: 2.0439, score: 0.5967}
  - name: offset_walls-easy-013
    dim: 2
    family: offset_walls
    tier: easy
    step_limit: 59
    start: {position: [29.193, 42.78], heading: -1.67}
    target: {center: [19.992, 13.393], radius: 2.0}
    obstacles:
      - {center: [33.601, 33.835], radius: 3.0}
      - {center: [36.464, 32.938], radius: 3.0}
      - {center: [39.326, 32.042], radius: 3.0}
      - {center: [42.189, 31.145], radius: 3.0}
      - {center: [45.052, 30.249], radius: 3.0}
      - {center: [47.915, 29.353], radius: 3.0}
      - {center: [19.286, 38.316], radius: 3.0}
      - {center: [16.423, 39.213], radius: 3.0}
      - {center: [13.56, 40.109], radius: 3.0}
      - {center: [10.697, 41.006], radius: 3.0}
      - {center: [7.834, 41.902], radius: 3.0}
      - {center: [4.971, 42.798], radius: 3.0}
      - {center: [2.108, 43.695], radius: 3.0}
      - {center: [29.119, 19.52], radius: 3.0}
      - {center: [31.982, 18.623], radius: 3.0}
      - {center: [34.845, 17.727], radius: 3.0}
      - {center: [37.708, 16.831], radius: 3.0}
      - {center: [40.571, 15.934], radius: 3.0}
      - {center: [43.433, 15.038], radius: 3.0}
      - {center: [46.296, 14.141], radius: 3.0}
      - {center: [49.159, 13.245], radius: 3.0}
      - {center: [14.804, 24.002], radius: 3.0}
      - {center: [11.941, 24.898], radius: 3.0}
      - {center: [9.078, 25.794], radius: 3.0}
      - {center: [6.215, 26.691], radius: 3.0}
      - {center: [3.352, 27.587], radius: 3.0}
      - {center: [0.489, 28.483], radius: 3.0}
    oracle: {waypoints: [[29.193, 42.78], [19.992, 13.393]], planned_length: 30.7937, driven_length: 29.4481, optimal_time: 9.816, step_limit: 59, oracle_steps: 30, min_clearance: 3.9489, buffer: 1.0}
    metrics: {closest_obstacle: 3.8794, average_visibility: 6.7288, dispersion: 3.264, characteristic_dimension: 9.0932, tortuosity: 1.0, score: 0.292}
  - name: offset_walls-easy-014
    dim: 2
    family: offset_walls
    tier: easy
    step_limit: 92
    start: {position: [10.716, 37.923], heading: -0.561}
    target: {center: [43.566, 32.492], radius: 2.0}
    obstacles:
      - {center: [21.403, 48.403], radius: 3.0}
      - {center: [19.528, 37.057], radius: 3.0}
      - {center: [19.038, 34.097], radius: 3.0}
      - {center: [18.549, 31.138], radius: 3.0}
      - {center: [18.06, 28.178], radius: 3.0}
      - {center: [17.57, 25.218], radius: 3.0}
      - {center: [17.081, 22.258], radius: 3.0}
      - {center: [16.592, 19.298], radius: 3.0}
      - {center: [16.102, 16.338], radius: 3.0}
      - {center: [15.613, 13.379], radius: 3.0}
      - {center: [15.124, 10.419], radius: 3.0}
      - {center: [14.634, 7.459], radius: 3.0}
      - {center: [14.145, 4.499], radius: 3.0}
      - {center: [13.656, 1.539], radius: 3.0}
      - {center: [32.439, 32.389], radius: 3.0}
      - {center: [32.928, 35.349], radius: 3.0}
      - {center: [33.418, 38.308], radius: 3.0}
      - {center: [33.907, 41.268], radius: 3.0}
      - {center: [34.396, 44.228], radius: 3.0}
      - {center: [34.886, 47.188], radius: 3.0}
      - {center: [30.563, 21.043], radius: 3.0}
      - {center: [30.074, 18.083], radius: 3.0}
      - {center: [29.585, 15.123], radius: 3.0}
      - {center: [29.095, 12.163], radius: 3.0}
      - {center: [28.606, 9.204], radius: 3.0}
      - {center: [28.117, 6.244], radius: 3.0}
      - {center: [27.627, 3.284], radius: 3.0}
      - {center: [27.138, 0.324], radius: 3.0}
    oracle: {waypoints: [[10.716, 37.923], [17.625, 42.375], [19.625, 42.625], [21.625, 42.375], [23.625, 40.875], [26.875, 35.875], [26.875, 31.125], [27.875, 29.125], [29.375, 27.625], [31.375, 26.875], [33.875, 26.875], [36.125, 28.125], [43.566, 32.492]], planned_length: 45.6588, driven_length: 45.7976, optimal_time: 15.2659, step_limit: 92, oracle_steps: 49, min_clearance: 2.0204, buffer: 1.0}
    metrics: {closest_obstacle: 2.5013, average_visibility: 6.1157, dispersion: 3.5109, characteristic_dimension: 5.6506, tortuosity: 1.3713, score: 0.4826}
  - name: offset_walls-easy-015
    dim: 2
    family: offset_walls
    tier: easy
    step_limit: 93
    start: {position: [24.688, 10.538], heading: 1.73}
    target: {center: [19.488, 44.967], radius: 2.0}
    obstacles:
      - {center: [11.167, 19.661], radius: 3.0}
      - {center: [8.2, 19.213], radius: 3.0}
      - {center: [5.234, 18.765], radius: 3.0}
      - {center: [2.268, 18.317], radius: 3.0}
      - {center: [22.538, 21.378], radius: 3.0}
      - {center: [25.504, 21.826], radius: 3.0}
      - {center: [28.47, 22.274], radius: 3.0}
      - {center: [31.437, 22.722], radius: 3.0}
      - {center: [34.403, 23.17], radius: 3.0}
      - {center: [37.369, 23.618], radius: 3.0}
      - {center: [40.336, 24.066], radius: 3.0}
      - {center: [43.302, 24.514], radius: 3.0}
      - {center: [46.268, 24.962], radius: 3.0}
      - {center: [49.235, 25.41], radius: 3.0}
      - {center: [22.993, 35.1], radius: 3.0}
      - {center: [20.027, 34.652], radius: 3.0}
      - {center: [17.061, 34.204], radius: 3.0}
      - {center: [14.094, 33.756], radius: 3.0}
      - {center: [11.128, 33.308], radius: 3.0}
      - {center: [8.162, 32.86], radius: 3.0}
      - {center: [5.195, 32.412], radius: 3.0}
      - {center: [2.229, 31.964], radius: 3.0}
      - {center: [34.364, 36.818], radius: 3.0}
      - {center: [37.331, 37.266], radius: 3.0}
      - {center: [40.297, 37.714], radius: 3.0}
      - {center: [43.264, 38.162], radius: 3.0}
      - {center: [46.23, 38.61], radius: 3.0}
      - {center: [49.196, 39.058], radius: 3.0}
    oracle: {waypoints: [[24.688, 10.538], [17.625, 18.625], [16.875, 20.875], [17.125, 23.125], [18.375, 25.125], [24.125, 29.625], [26.125, 30.375], [27.625, 31.875], [28.625, 34.125], [28.375, 36.875], [27.125, 38.875], [19.488, 44.967]], planned_length: 46.6412, driven_length: 46.465, optimal_time: 15.4883, step_limit: 93, oracle_steps: 48, min_clearance: 2.3737, buffer: 1.0}
    metrics: {closest_obstacle: 2.505, average_visibility: 6.145, dispersion: 3.5957, characteristic_dimension: 5.622, tortuosity: 1.3395, score: 0.4808}
  - name: offset_walls-easy-016
    dim: 2
    family: offset_walls
    tier: easy
    step_limit: 69
    start: {position: [35.727, 8.432], heading: 1.18}
    target: {center: [36.254, 44.053], radius: 2.0}
    obstacles:
      - {center: [28.529, 19.594], radius: 3.0}
      - {center: [25.529, 19.638], radius: 3.0}
      - {center: [22.529, 19.683], radius: 3.0}
      - {center: [19.53, 19.727], radius: 3.0}
      - {center: [16.53, 19.771], radius: 3.0}
      - {center: [13.53, 19.816], radius: 3.0}
      - {center: [10.531, 19.86], radius: 3.0}
      - {center: [7.531, 19.904], radius: 3.0}
      - {center: [4.531, 19.949], radius: 3.0}
      - {center: [1.532, 19.993], radius: 3.0}
      - {center: [43.527, 19.372], radius: 3.0}
      - {center: [46.527, 19.328], radius: 3.0}
      - {center: [49.526, 19.283], radius: 3.0}
      - {center: [28.75, 34.592], radius: 3.0}
      - {center: [25.751, 34.637], radius: 3.0}
      - {center: [22.751, 34.681], radius: 3.0}
      - {center: [19.751, 34.725], radius: 3.0}
      - {center: [16.752, 34.77], radius: 3.0}
      - {center: [13.752, 34.814], radius: 3.0}
      - {center: [10.752, 34.858], radius: 3.0}
      - {center: [7.753, 34.903], radius: 3.0}
      - {center: [4.753, 34.947], radius: 3.0}
      - {center: [1.753, 34.991], radius: 3.0}
      - {center: [43.749, 34.37], radius: 3.0}
      - {center: [46.748, 34.326], radius: 3.0}
      - {center: [49.748, 34.282], radius: 3.0}
    oracle: {waypoints: [[35.727, 8.432], [36.254, 44.053]], planned_length: 35.6249, driven_length: 34.2888, optimal_time: 11.4296, step_limit: 69, oracle_steps: 35, min_clearance: 4.2072, buffer: 1.0}
    metrics: {closest_obstacle: 4.3629, average_visibility: 6.7792, dispersion: 2.9722, characteristic_dimension: 9.0049, tortuosity: 1.0, score: 0.2673}
  - name: offset_walls-easy-017
    dim: 2
    family: offset_walls
    tier: easy
    step_limit: 130
    start: {position: [23.372, 40.694], heading: -1.292}
    target: {center: [30.836, 6.893], radius: 2.0}
    obstacles:
      - {center: [18.859, 28.912], radius: 3.0}
      - {center: [21.789, 29.558], radius: 3.0}
      - {center: [24.718, 30.205], radius: 3.0}
      - {center: [27.647, 30.852], radius: 3.0}
      - {center: [30.577, 31.499], radius: 3.0}
      - {center: [33.506, 32.146], radius: 3.0}
      - {center: [36.436, 32.793], radius: 3.0}
      - {center: [39.365, 33.44], radius: 3.0}
      - {center: [42.295, 34.087], radius: 3.0}
      - {center: [45.224, 34.734], radius: 3.0}
      - {center: [48.153, 35.381], radius: 3.0}
      - {center: [8.606, 26.647], radius: 3.0}
      - {center: [5.677, 26.0], radius: 3.0}
      - {center: [2.747, 25.353], radius: 3.0}
      - {center: [44.882, 22.369], radius: 3.0}
      - {center: [47.812, 23.016], radius: 3.0}
      - {center: [34.629, 20.105], radius: 3.0}
      - {center: [31.7, 19.458], radius: 3.0}
      - {center: [28.771, 18.811], radius: 3.0}
      - {center: [25.841, 18.164], radius: 3.0}
      - {center: [22.912, 17.517], radius: 3.0}
      - {center: [19.982, 16.87], radius: 3.0}
      - {center: [17.053, 16.223], radius: 3.0}
      - {center: [14.123, 15.577], radius: 3.0}
      - {center: [11.194, 14.93], radius: 3.0}
      - {center: [8.265, 14.283], radius: 3.0}
      - {center: [5.335, 13.636], radius: 3.0}
      - {center: [2.406, 12.989], radius: 3.0}
    oracle: {waypoints: [[23.372, 40.694], [14.625, 31.875], [13.875, 29.875], [13.625, 28.625], [14.375, 26.375], [16.625, 23.875], [24.625, 23.875], [34.375, 25.125], [36.125, 25.125], [38.375, 23.625], [39.625, 21.625], [39.875, 20.125], [39.125, 17.625], [30.836, 6.893]], planned_length: 63.9006, driven_length: 64.8613, optimal_time: 21.6204, step_limit: 130, oracle_steps: 68, min_clearance: 1.7417, buffer: 0.5}
    metrics: {closest_obstacle: 2.0048, average_visibility: 5.8032, dispersion: 3.393, characteristic_dimension: 4.6263, tortuosity: 1.846, score: 0.5628}
  - name: offset_walls-easy-018
    dim: 2
    family: offset_walls
    tier: easy
    step_limit: 94
    start: {position: [5.663, 12.664], heading: 1.681}
    target: {center: [6.768, 43.21], radius: 2.0}
    obstacles:
      - {center: [13.71, 21.864], radius: 3.0}
      - {center: [10.712, 21.973], radius: 3.0}
      - {center: [7.714, 22.081], radius: 3.0}
      - {center: [4.716, 22.19], radius: 3.0}
      - {center: [1.718, 22.298], radius: 3.0}
      - {center: [24.203, 21.485], radius: 3.0}
      - {center: [27.201, 21.376], radius: 3.0}
      - {center: [30.199, 21.268], radius: 3.0}
      - {center: [33.197, 21.159], radius: 3.0}
      - {center: [36.195, 21.051], radius: 3.0}
      - {center: [39.193, 20.942], radius: 3.0}
      - {center: [42.191, 20.834], radius: 3.0}
      - {center: [45.189, 20.725], radius: 3.0}
      - {center: [48.188, 20.617], radius: 3.0}
      - {center: [0.0, 34.368], radius: 3.0}
      - {center: [10.493, 33.988], radius: 3.0}
      - {center: [13.491, 33.88], radius: 3.0}
      - {center: [16.489, 33.771], radius: 3.0}
      - {center: [19.487, 33.663], radius: 3.0}
      - {center: [22.485, 33.555], radius: 3.0}
      - {center: [25.483, 33.446], radius: 3.0}
      - {center: [28.481, 33.338], radius: 3.0}
      - {center: [31.479, 33.229], radius: 3.0}
      - {center: [34.477, 33.121], radius: 3.0}
      - {center: [37.475, 33.012], radius: 3.0}
      - {center: [40.474, 32.904], radius: 3.0}
      - {center: [43.472, 32.795], radius: 3.0}
      - {center: [46.47, 32.687], radius: 3.0}
      - {center: [49.468, 32.578], radius: 3.0}
    oracle: {waypoints: [[5.663, 12.664], [16.625, 17.625], [18.125, 19.125], [18.875, 21.625], [18.375, 24.125], [16.875, 25.875], [10.875, 28.875], [8.625, 29.125], [6.625, 30.625], [5.375, 32.875], [5.625, 35.875], [6.768, 43.21]], planned_length: 46.098, driven_length: 46.6084, optimal_time: 15.5361, step_limit: 94, oracle_steps: 50, min_clearance: 1.8371, buffer: 0.5}
    metrics: {closest_obstacle: 2.003, average_visibility: 5.8178, dispersion: 3.9462, characteristic_dimension: 4.5079, tortuosity: 1.5081, score: 0.5541}
  - name: offset_walls-easy-019
    dim: 2
    family: offset_walls
    tier: easy
    step_limit: 69
    start: {position: [40.603, 19.782], heading: 2.525}
    target: {center: [5.62, 23.251], radius: 2.0}
    obstacles:
      - {center: [30.274, 13.12], radius: 3.0}
      - {center: [29.978, 10.135], radius: 3.0}
      - {center: [29.682, 7.149], radius: 3.0}
      - {center: [29.386, 4.164], radius: 3.0}
      - {center: [29.09, 1.179], radius: 3.0}
      - {center: [31.754, 28.047], radius: 3.0}
      - {center: [32.05, 31.032], radius: 3.0}
      - {center: [32.346, 34.018], radius: 3.0}
      - {center: [32.642, 37.003], radius: 3.0}
      - {center: [32.938, 39.988], radius: 3.0}
      - {center: [33.234, 42.974], radius: 3.0}
      - {center: [33.53, 45.959], radius: 3.0}
      - {center: [33.826, 48.944], radius: 3.0}
      - {center: [15.347, 14.6], radius: 3.0}
      - {center: [15.051, 11.615], radius: 3.0}
      - {center: [14.755, 8.63], radius: 3.0}
      - {center: [14.459, 5.644], radius: 3.0}
      - {center: [14.163, 2.659], radius: 3.0}
      - {center: [16.827, 29.527], radius: 3.0}
      - {center: [17.123, 32.512], radius: 3.0}
      - {center: [17.419, 35.498], radius: 3.0}
      - {center: [17.715, 38.483], radius: 3.0}
      - {center: [18.011, 41.469], radius: 3.0}
      - {center: [18.307, 44.454], radius: 3.0}
      - {center: [18.603, 47.439], radius: 3.0}
    oracle: {waypoints: [[40.603, 19.782], [5.62, 23.251]], planned_length: 35.1546, driven_length: 34.0657, optimal_time: 11.3552, step_limit: 69, oracle_steps: 35, min_clearance: 4.3703, buffer: 1.0}
    metrics: {closest_obstacle: 4.3515, average_visibility: 6.7722, dispersion: 2.9296, characteristic_dimension: 9.1132, tortuosity: 1.0, score: 0.2649}
  - name: offset_walls-easy-020
    dim: 2
    family: offset_walls
    tier: easy
    step_limit: 57
    start: {position: [25.33, 39.412], heading: -1.548}
    target: {center: [27.85, 9.048], radius: 2.0}
    obstacles:
      - {center: [33.801, 34.039], radius: 3.0}
      - {center: [36.791, 34.287], radius: 3.0}
      - {center: [39.781, 34.535], radius: 3.0}
      - {center: [42.77, 34.783], radius: 3.0}
      - {center: [45.76, 35.031], radius: 3.0}
      - {center: [48.75, 35.279], radius: 3.0}
      - {center: [18.853, 32.798], radius: 3.0}
      - {center: [15.863, 32.55], radius: 3.0}
      - {center: [12.873, 32.301], radius: 3.0}
      - {center: [9.884, 32.053], radius: 3.0}
      - {center: [6.894, 31.805], radius: 3.0}
      - {center: [3.904, 31.557], radius: 3.0}
      - {center: [0.914, 31.309], radius: 3.0}
      - {center: [35.042, 19.09], radius: 3.0}
      - {center: [38.032, 19.338], radius: 3.0}
      - {center: [41.022, 19.586], radius: 3.0}
      - {center: [44.011, 19.835], radius: 3.0}
      - {center: [47.001, 20.083], radius: 3.0}
      - {center: [49.991, 20.331], radius: 3.0}
      - {center: [20.094, 17.849], radius: 3.0}
      - {center: [17.104, 17.601], radius: 3.0}
      - {center: [14.114, 17.353], radius: 3.0}
      - {center: [11.124, 17.105], radius: 3.0}
      - {center: [8.135, 16.857], radius: 3.0}
      - {center: [5.145, 16.608], radius: 3.0}
      - {center: [2.155, 16.36], radius: 3.0}
    oracle: {waypoints: [[25.33, 39.412], [27.85, 9.048]], planned_length: 30.4684, driven_length: 28.4964, optimal_time: 9.4988, step_limit: 57, oracle_steps: 29, min_clearance: 3.9611, buffer: 1.0}
    metrics: {closest_obstacle: 4.0019, average_visibility: 6.7326, dispersion: 3.2846, characteristic_dimension: 9.0779, tortuosity: 1.0, score: 0.2883}
  - name: offset_walls-easy-021
    dim: 2
    family: offset_walls
    tier: easy
    step_limit: 63
    start: {position: [6.188, 8.705], heading: -0.162}
    target: {center: [39.123, 12.194], radius: 2.0}
    obstacles:
      - {center: [16.112, 17.424], radius: 3.0}
      - {center: [15.796, 20.407], radius: 3.0}
      - {center: [15.48, 23.391], radius: 3.0}
      - {center: [15.164, 26.374], radius: 3.0}
      - {center: [14.848, 29.357], radius: 3.0}
      - {center: [14.532, 32.341], radius: 3.0}
      - {center: [14.216, 35.324], radius: 3.0}
      - {center: [13.9, 38.307], radius: 3.0}
      - {center: [13.584, 41.29], radius: 3.0}
      - {center: [13.268, 44.274], radius: 3.0}
      - {center: [12.952, 47.257], radius: 3.0}
      - {center: [17.693, 2.508], radius: 3.0}
      - {center: [31.029, 19.004], radius: 3.0}
      - {center: [30.713, 21.988], radius: 3.0}
      - {center: [30.397, 24.971], radius: 3.0}
      - {center: [30.081, 27.954], radius: 3.0}
      - {center: [29.765, 30.938], radius: 3.0}
      - {center: [29.448, 33.921], radius: 3.0}
      - {center: [29.132, 36.904], radius: 3.0}
      - {center: [28.816, 39.887], radius: 3.0}
      - {center: [28.5, 42.871], radius: 3.0}
      - {center: [28.184, 45.854], radius: 3.0}
      - {center: [27.868, 48.837], radius: 3.0}
      - {center: [32.609, 4.088], radius: 3.0}
      - {center: [32.925, 1.105], radius: 3.0}
    oracle: {waypoints: [[6.188, 8.705], [39.123, 12.194]], planned_length: 33.1193, driven_length: 31.4004, optimal_time: 10.4668, step_limit: 63, oracle_steps: 32, min_clearance: 4.4016, buffer: 1.0}
    metrics: {closest_obstacle: 4.375, average_visibility: 6.7606, dispersion: 3.0746, characteristic_dimension: 9.1297, tortuosity: 1.0, score: 0.2677}
  - name: offset_walls-easy-022
    dim: 2
    family: offset_walls
    tier: easy
    step_limit: 61
    start: {position: [44.469, 9.225], heading: 2.824}
    target: {center: [13.583, 15.593], radius: 2.0}
    obstacles:
      - {center: [32.994, 3.971], radius: 3.0}
      - {center: [32.389, 1.033], radius: 3.0}
      - {center: [36.023, 18.662], radius: 3.0}
      - {center: [36.629, 21.6], radius: 3.0}
      - {center: [37.235, 24.538], radius: 3.0}
      - {center: [37.84, 27.477], radius: 3.0}
      - {center: [38.446, 30.415], radius: 3.0}
      - {center: [39.052, 33.353], radius: 3.0}
      - {center: [39.658, 36.291], radius: 3.0}
      - {center: [40.264, 39.229], radius: 3.0}
      - {center: [40.869, 42.168], radius: 3.0}
      - {center: [41.475, 45.106], radius: 3.0}
      - {center: [42.081, 48.044], radius: 3.0}
      - {center: [18.303, 7.0], radius: 3.0}
      - {center: [17.698, 4.062], radius: 3.0}
      - {center: [17.092, 1.123], radius: 3.0}
      - {center: [21.332, 21.691], radius: 3.0}
      - {center: [21.938, 24.629], radius: 3.0}
      - {center: [22.544, 27.567], radius: 3.0}
      - {center: [23.149, 30.505], radius: 3.0}
      - {center: [23.755, 33.444], radius: 3.0}
      - {center: [24.361, 36.382], radius: 3.0}
      - {center: [24.967, 39.32], radius: 3.0}
      - {center: [25.573, 42.258], radius: 3.0}
      - {center: [26.178, 45.196], radius: 3.0}
      - {center: [26.784, 48.135], radius: 3.0}
    oracle: {waypoints: [[44.469, 9.225], [13.583, 15.593]], planned_length: 31.5356, driven_length: 30.4939, optimal_time: 10.1646, step_limit: 61, oracle_steps: 31, min_clearance: 4.323, buffer: 1.0}
    metrics: {closest_obstacle: 4.4629, average_visibility: 6.7416, dispersion: 3.3125, characteristic_dimension: 9.4378, tortuosity: 1.0, score: 0.2654}
  - name: offset_walls-easy-023
    dim: 2
    family: offset_walls
    tier: easy
    step_limit: 91
    start: {position: [34.38, 30.168], heading: -2.556}
    target: {center: [14.935, 5.358], radius: 2.0}
    obstacles:
      - {center: [39.82, 16.329], radius: 3.0}
      - {center: [42.181, 14.478], radius: 3.0}
      - {center: [44.542, 12.628], radius: 3.0}
      - {center: [46.903, 10.777], radius: 3.0}
      - {center: [49.264, 8.926], radius: 3.0}
      - {center: [30.769, 23.423], radius: 3.0}
      - {center: [28.407, 25.274], radius: 3.0}
      - {center: [26.046, 27.124], radius: 3.0}
      - {center: [23.685, 28.975], radius: 3.0}
      - {center: [21.324, 30.826], radius: 3.0}
      - {center: [18.963, 32.676], radius: 3.0}
      - {center: [16.602, 34.527], radius: 3.0}
      - {center: [14.24, 36.378], radius: 3.0}
      - {center: [11.879, 38.228], radius: 3.0}
      - {center: [9.518, 40.079], radius: 3.0}
      - {center: [7.157, 41.93], radius: 3.0}
      - {center: [4.796, 43.78], radius: 3.0}
      - {center: [2.435, 45.631], radius: 3.0}
      - {center: [0.073, 47.482], radius: 3.0}
      - {center: [20.473, 14.34], radius: 3.0}
      - {center: [22.834, 12.49], radius: 3.0}
      - {center: [25.195, 10.639], radius: 3.0}
      - {center: [27.556, 8.788], radius: 3.0}
      - {center: [29.918, 6.938], radius: 3.0}
      - {center: [32.279, 5.087], radius: 3.0}
      - {center: [34.64, 3.236], radius: 3.0}
      - {center: [37.001, 1.386], radius: 3.0}
      - {center: [11.422, 21.434], radius: 3.0}
      - {center: [9.061, 23.285], radius: 3.0}
      - {center: [6.7, 25.136], radius: 3.0}
      - {center: [4.338, 26.986], radius: 3.0}
      - {center: [1.977, 28.837], radius: 3.0}
    oracle: {waypoints: [[34.38, 30.168], [36.375, 24.125], [36.125, 21.625], [35.125, 19.875], [32.875, 17.875], [24.875, 17.875], [23.125, 19.375], [21.125, 19.875], [19.125, 19.875], [17.125, 18.875], [14.875, 16.375], [14.935, 5.358]], planned_length: 44.8853, driven_length: 45.0034, optimal_time: 15.0011, step_limit: 91, oracle_steps: 49, min_clearance: 2.0191, buffer: 1.0}
    metrics: {closest_obstacle: 2.5094, average_visibility: 6.0812, dispersion: 3.6796, characteristic_dimension: 5.5787, tortuosity: 1.4239, score: 0.4942}
  - name: offset_walls-easy-024
    dim: 2
    family: offset_walls
    tier: easy
    step_limit: 65
    start: {position: [6.387, 18.08], heading: 0.028}
    target: {center: [38.392, 7.71], radius: 2.0}
    obstacles:
      - {center: [16.394, 22.804], radius: 3.0}
      - {center: [17.319, 25.658], radius: 3.0}
      - {center: [18.243, 28.512], radius: 3.0}
      - {center: [19.168, 31.366], radius: 3.0}
      - {center: [20.093, 34.22], radius: 3.0}
      - {center: [21.017, 37.074], radius: 3.0}
      - {center: [21.942, 39.928], radius: 3.0}
      - {center: [22.867, 42.782], radius: 3.0}
      - {center: [23.792, 45.636], radius: 3.0}
      - {center: [24.716, 48.49], radius: 3.0}
      - {center: [11.77, 8.535], radius: 3.0}
      - {center: [10.846, 5.681], radius: 3.0}
      - {center: [9.921, 2.827], radius: 3.0}
      - {center: [30.664, 18.181], radius: 3.0}
      - {center: [31.588, 21.035], radius: 3.0}
      - {center: [32.513, 23.889], radius: 3.0}
      - {center: [33.438, 26.743], radius: 3.0}
      - {center: [34.362, 29.597], radius: 3.0}
      - {center: [35.287, 32.451], radius: 3.0}
      - {center: [36.212, 35.305], radius: 3.0}
      - {center: [37.136, 38.158], radius: 3.0}
      - {center: [38.061, 41.012], radius: 3.0}
      - {center: [38.986, 43.866], radius: 3.0}
      - {center: [39.911, 46.72], radius: 3.0}
      - {center: [40.835, 49.574], radius: 3.0}
      - {center: [26.04, 3.911], radius: 3.0}
      - {center: [25.115, 1.057], radius: 3.0}
    oracle: {waypoints: [[6.387, 18.08], [38.392, 7.71]], planned_length: 33.6431, driven_length: 32.3284, optimal_time: 10.7761, step_limit: 65, oracle_steps: 33, min_clearance: 4.1404, buffer: 1.0}
    metrics: {closest_obstacle: 4.4215, average_visibility: 6.767, dispersion: 3.0294, characteristic_dimension: 9.0736, tortuosity: 1.0, score: 0.2657}
  - name: offset_walls-easy-025
    dim: 2
    family: offset_walls
    tier: easy
    step_limit: 128
    start: {position: [23.711, 12.069], heading: 0.881}
    target: {center: [36.443, 41.221], radius: 2.0}
    obstacles:
      - {center: [33.766, 16.683], radius: 3.0}
      - {center: [31.016, 17.883], radius: 3.0}
      - {center: [28.267, 19.084], radius: 3.0}
      - {center: [25.518, 20.285], radius: 3.0}
      - {center: [22.769, 21.486], radius: 3.0}
      - {center: [20.02, 22.686], radius: 3.0}
      - {center: [17.27, 23.887], radius: 3.0}
      - {center: [14.521, 25.088], radius: 3.0}
      - {center: [11.772, 26.289], radius: 3.0}
      - {center: [9.023, 27.49], radius: 3.0}
      - {center: [6.273, 28.69], radius: 3.0}
      - {center: [3.524, 29.891], radius: 3.0}
      - {center: [0.775, 31.092], radius: 3.0}
      - {center: [43.388, 12.48], radius: 3.0}
      - {center: [46.137, 11.279], radius: 3.0}
      - {center: [48.886, 10.079], radius: 3.0}
      - {center: [16.575, 37.286], radius: 3.0}
      - {center: [13.826, 38.486], radius: 3.0}
      - {center: [11.076, 39.687], radius: 3.0}
      - {center: [8.327, 40.888], radius: 3.0}
      - {center: [5.578, 42.089], radius: 3.0}
      - {center: [2.829, 43.289], radius: 3.0}
      - {center: [0.08, 44.49], radius: 3.0}
      - {center: [26.197, 33.083], radius: 3.0}
      - {center: [28.946, 31.882], radius: 3.0}
      - {center: [31.696, 30.681], radius: 3.0}
      - {center: [34.445, 29.481], radius: 3.0}
      - {center: [37.194, 28.28], radius: 3.0}
      - {center: [39.943, 27.079], radius: 3.0}
      - {center: [42.692, 25.878], radius: 3.0}
      - {center: [45.442, 24.678], radius: 3.0}
      - {center: [48.191, 23.477], radius: 3.0}
    oracle: {waypoints: [[23.711, 12.069], [35.125, 11.625], [37.125, 12.875], [38.375, 14.375], [38.875, 16.375], [38.625, 18.375], [37.375, 20.375], [22.625, 29.375], [21.375, 31.125], [21.125, 33.375], [21.375, 34.875], [22.375, 36.375], [27.625, 41.125], [36.443, 41.221]], planned_length: 63.0846, driven_length: 63.9518, optimal_time: 21.3173, step_limit: 128, oracle_steps: 67, min_clearance: 1.8566, buffer: 0.5}
    metrics: {closest_obstacle: 2.0025, average_visibility: 5.7805, dispersion: 3.4567, characteristic_dimension: 4.5021, tortuosity: 1.9831, score: 0.5748}
  - name: offset_walls-easy-026
    dim: 2
    family: offset_walls
    tier: easy
    step_limit: 94
    start: {position: [36.401, 15.135], heading: 2.727}
    target: {center: [10.552, 37.389], radius: 2.0}
    obstacles:
      - {center: [28.735, 23.965], radius: 3.0}
      - {center: [26.778, 21.691], radius: 3.0}
      - {center: [24.82, 19.418], radius: 3.0}
      - {center: [22.863, 17.144], radius: 3.0}
      - {center: [20.906, 14.871], radius: 3.0}
      - {center: [18.948, 12.597], radius: 3.0}
      - {center: [16.991, 10.323], radius: 3.0}
      - {center: [15.034, 8.05], radius: 3.0}
      - {center: [13.077, 5.776], radius: 3.0}
      - {center: [11.119, 3.503], radius: 3.0}
      - {center: [9.162, 1.229], radius: 3.0}
      - {center: [36.238, 32.68], radius: 3.0}
      - {center: [38.195, 34.954], radius: 3.0}
      - {center: [40.152, 37.227], radius: 3.0}
      - {center: [42.11, 39.501], radius: 3.0}
      - {center: [44.067, 41.774], radius: 3.0}
      - {center: [46.024, 44.048], radius: 3.0}
      - {center: [47.982, 46.321], radius: 3.0}
      - {center: [49.939, 48.595], radius: 3.0}
      - {center: [9.37, 22.163], radius: 3.0}
      - {center: [7.413, 19.889], radius: 3.0}
      - {center: [5.455, 17.616], radius: 3.0}
      - {center: [3.498, 15.342], radius: 3.0}
      - {center: [1.541, 13.068], radius: 3.0}
      - {center: [16.873, 30.878], radius: 3.0}
      - {center: [18.83, 33.151], radius: 3.0}
      - {center: [20.787, 35.425], radius: 3.0}
      - {center: [22.745, 37.699], radius: 3.0}
      - {center: [24.702, 39.972], radius: 3.0}
      - {center: [26.659, 42.246], radius: 3.0}
      - {center: [28.617, 44.519], radius: 3.0}
      - {center: [30.574, 46.793], radius: 3.0}
      - {center: [32.531, 49.066], radius: 3.0}
    oracle: {waypoints: [[36.401, 15.135], [33.875, 26.375], [32.875, 27.625], [30.875, 29.625], [23.125, 29.125], [19.625, 25.875], [17.625, 25.375], [15.375, 25.375], [13.125, 26.625], [10.625, 30.125], [10.552, 37.389]], planned_length: 46.9429, driven_length: 46.7891, optimal_time: 15.5964, step_limit: 94, oracle_steps: 50, min_clearance: 1.9589, buffer: 1.0}
    metrics: {closest_obstacle: 2.5038, average_visibility: 6.1563, dispersion: 3.4815, characteristic_dimension: 5.5323, tortuosity: 1.3763, score: 0.4833}
  - name: offset_walls-easy-027
    dim: 2
    family: offset_walls
    tier: easy
    step_limit: 65
    start: {position: [43.575, 29.073], heading: 2.336}
    target: {center: [13.811, 44.495], radius: 2.0}
    obstacles:
      - {center: [31.169, 26.139], radius: 3.0}
      - {center: [29.789, 23.476], radius: 3.0}
      - {center: [28.409, 20.812], radius: 3.0}
      - {center: [27.029, 18.148], radius: 3.0}
      - {center: [25.648, 15.485], radius: 3.0}
      - {center: [24.268, 12.821], radius: 3.0}
      - {center: [22.888, 10.157], radius: 3.0}
      - {center: [21.508, 7.494], radius: 3.0}
      - {center: [20.128, 4.83], radius: 3.0}
      - {center: [18.747, 2.166], radius: 3.0}
      - {center: [38.07, 39.457], radius: 3.0}
      - {center: [39.45, 42.121], radius: 3.0}
      - {center: [40.831, 44.785], radius: 3.0}
      - {center: [42.211, 47.448], radius: 3.0}
      - {center: [17.851, 33.04], radius: 3.0}
      - {center: [16.471, 30.377], radius: 3.0}
      - {center: [15.091, 27.713], radius: 3.0}
      - {center: [13.71, 25.049], radius: 3.0}
      - {center: [12.33, 22.386], radius: 3.0}
      - {center: [10.95, 19.722], radius: 3.0}
      - {center: [9.57, 17.058], radius: 3.0}
      - {center: [8.19, 14.395], radius: 3.0}
      - {center: [6.809, 11.731], radius: 3.0}
      - {center: [5.429, 9.067], radius: 3.0}
      - {center: [4.049, 6.404], radius: 3.0}
      - {center: [2.669, 3.74], radius: 3.0}
      - {center: [1.288, 1.076], radius: 3.0}
      - {center: [24.752, 46.359], radius: 3.0}
      - {center: [26.132, 49.022], radius: 3.0}
    oracle: {waypoints: [[43.575, 29.073], [13.811, 44.495]], planned_length: 33.5221, driven_length: 32.343, optimal_time: 10.781, step_limit: 65, oracle_steps: 33, min_clearance: 3.7559, buffer: 1.0}
    metrics: {closest_obstacle: 3.6873, average_visibility: 6.7311, dispersion: 3.1912, characteristic_dimension: 9.084, tortuosity: 1.0, score: 0.2973}
  - name: offset_walls-easy-028
    dim: 2
    family: offset_walls
    tier: easy
    step_limit: 67
    start: {position: [42.569, 28.246], heading: 2.997}
    target: {center: [8.825, 19.298], radius: 2.0}
    obstacles:
      - {center: [34.379, 17.728], radius: 3.0}
      - {center: [35.148, 14.828], radius: 3.0}
      - {center: [35.917, 11.929], radius: 3.0}
      - {center: [36.686, 9.029], radius: 3.0}
      - {center: [37.455, 6.129], radius: 3.0}
      - {center: [38.224, 3.229], radius: 3.0}
      - {center: [38.993, 0.329], radius: 3.0}
      - {center: [30.535, 32.227], radius: 3.0}
      - {center: [29.766, 35.127], radius: 3.0}
      - {center: [28.997, 38.027], radius: 3.0}
      - {center: [28.228, 40.927], radius: 3.0}
      - {center: [27.459, 43.826], radius: 3.0}
      - {center: [26.69, 46.726], radius: 3.0}
      - {center: [25.922, 49.626], radius: 3.0}
      - {center: [19.88, 13.884], radius: 3.0}
      - {center: [20.649, 10.984], radius: 3.0}
      - {center: [21.418, 8.084], radius: 3.0}
      - {center: [22.187, 5.184], radius: 3.0}
      - {center: [22.956, 2.285], radius: 3.0}
      - {center: [16.036, 28.383], radius: 3.0}
      - {center: [15.267, 31.282], radius: 3.0}
      - {center: [14.498, 34.182], radius: 3.0}
      - {center: [13.729, 37.082], radius: 3.0}
      - {center: [12.96, 39.982], radius: 3.0}
      - {center: [12.191, 42.882], radius: 3.0}
      - {center: [11.423, 45.781], radius: 3.0}
      - {center: [10.654, 48.681], radius: 3.0}
    oracle: {waypoints: [[42.569, 28.246], [8.825, 19.298]], planned_length: 34.9102, driven_length: 33.2562, optimal_time: 11.0854, step_limit: 67, oracle_steps: 34, min_clearance: 3.926, buffer: 1.0}
    metrics: {closest_obstacle: 3.9334, average_visibility: 6.7638, dispersion: 2.8936, characteristic_dimension: 9.2085, tortuosity: 1.0, score: 0.2777}
  - name: offset_walls-easy-029
    dim: 2
    family: offset_walls
    tier: easy
    step_limit: 106
    start: {position: [43.58, 30.659], heading: 3.011}
    target: {center: [14.314, 42.899], radius: 2.0}
    obstacles:
      - {center: [26.874, 18.872], radius: 3.0}
      - {center: [25.716, 16.105], radius: 3.0}
      - {center: [24.559, 13.337], radius: 3.0}
      - {center: [23.401, 10.569], radius: 3.0}
      - {center: [22.244, 7.802], radius: 3.0}
      - {center: [21.086, 5.034], radius: 3.0}
      - {center: [19.928, 2.266], radius: 3.0}
      - {center: [30.925, 28.559], radius: 3.0}
      - {center: [32.083, 31.327], radius: 3.0}
      - {center: [33.24, 34.094], radius: 3.0}
      - {center: [34.398, 36.862], radius: 3.0}
      - {center: [35.556, 39.63], radius: 3.0}
      - {center: [36.713, 42.398], radius: 3.0}
      - {center: [37.871, 45.165], radius: 3.0}
      - {center: [39.028, 47.933], radius: 3.0}
      - {center: [22.834, 40.313], radius: 3.0}
      - {center: [21.676, 37.545], radius: 3.0}
      - {center: [20.519, 34.778], radius: 3.0}
      - {center: [19.361, 32.01], radius: 3.0}
      - {center: [18.204, 29.242], radius: 3.0}
      - {center: [17.046, 26.475], radius: 3.0}
      - {center: [15.889, 23.707], radius: 3.0}
      - {center: [14.731, 20.939], radius: 3.0}
      - {center: [13.573, 18.172], radius: 3.0}
      - {center: [12.416, 15.404], radius: 3.0}
      - {center: [11.258, 12.636], radius: 3.0}
      - {center: [10.101, 9.869], radius: 3.0}
      - {center: [8.943, 7.101], radius: 3.0}
      - {center: [7.786, 4.333], radius: 3.0}
      - {center: [6.628, 1.566], radius: 3.0}
      - {center: [26.886, 50.0], radius: 3.0}
    oracle: {waypoints: [[43.58, 30.659], [32.625, 23.625], [30.125, 23.375], [27.875, 24.375], [25.875, 26.625], [25.875, 33.875], [27.875, 39.375], [27.875, 41.625], [26.875, 43.375], [25.625, 44.625], [23.625, 45.375], [21.625, 45.375], [14.314, 42.899]], planned_length: 51.9945, driven_length: 52.6041, optimal_time: 17.5347, step_limit: 106, oracle_steps: 55, min_clearance: 1.6445, buffer: 0.5}
    metrics: {closest_obstacle: 2.0174, average_visibility: 5.7464, dispersion: 3.8469, characteristic_dimension: 4.5007, tortuosity: 1.639, score: 0.5639}
  - name: offset_walls-easy-030
    dim: 2
    family: offset_walls
    tier: easy
    step_limit: 65
    start: {position: [39.687, 5.828], heading: 2.09}
    target: {center: [12.326, 24.401], radius: 2.0}
    obstacles:
      - {center: [28.918, 2.906], radius: 3.0}
      - {center: [27.233, 0.424], radius: 3.0}
      - {center: [37.342, 15.317], radius: 3.0}
      - {center: [39.027, 17.799], radius: 3.0}
      - {center: [40.712, 20.281], radius: 3.0}
      - {center: [42.397, 22.764], radius: 3.0}
      - {center: [44.082, 25.246], radius: 3.0}
      - {center: [45.767, 27.728], radius: 3.0}
      - {center: [47.452, 30.21], radius: 3.0}
      - {center: [49.137, 32.692], radius: 3.0}
      - {center: [16.507, 11.331], radius: 3.0}
      - {center: [14.822, 8.849], radius: 3.0}
      - {center: [13.137, 6.367], radius: 3.0}
      - {center: [11.452, 3.885], radius: 3.0}
      - {center: [9.767, 1.402], radius: 3.0}
      - {center: [24.931, 23.742], radius: 3.0}
      - {center: [26.616, 26.224], radius: 3.0}
      - {center: [28.301, 28.706], radius: 3.0}
      - {center: [29.986, 31.188], radius: 3.0}
      - {center: [31.671, 33.67], radius: 3.0}
      - {center: [33.356, 36.152], radius: 3.0}
      - {center: [35.041, 38.635], radius: 3.0}
      - {center: [36.726, 41.117], radius: 3.0}
      - {center: [38.411, 43.599], radius: 3.0}
      - {center: [40.096, 46.081], radius: 3.0}
      - {center: [41.781, 48.563], radius: 3.0}
    oracle: {waypoints: [[39.687, 5.828], [12.326, 24.401]], planned_length: 33.0693, driven_length: 32.1893, optimal_time: 10.7298, step_limit: 65, oracle_steps: 33, min_clearance: 3.6769, buffer: 1.0}
    metrics: {closest_obstacle: 3.5343, average_visibility: 6.7285, dispersion: 3.1343, characteristic_dimension: 9.4371, tortuosity: 1.0, score: 0.2951}
  - name: offset_walls-easy-031
    dim: 2
    family: offset_walls
    tier: easy
    step_limit: 132
    start: {position: [11.144, 17.329], heading: 0.379}
    target: {center: [41.408, 36.186], radius: 2.0}
    obstacles:
      - {center: [13.271, 39.167], radius: 3.0}
      - {center: [11.684, 41.714], radius: 3.0}
      - {center: [10.098, 44.26], radius: 3.0}
      - {center: [8.511, 46.806], radius: 3.0}
      - {center: [6.925, 49.352], radius: 3.0}
      - {center: [18.823, 30.256], radius: 3.0}
      - {center: [20.41, 27.71], radius: 3.0}
      - {center: [21.996, 25.163], radius: 3.0}
      - {center: [23.583, 22.617], radius: 3.0}
      - {center: [25.169, 20.071], radius: 3.0}
      - {center: [26.756, 17.525], radius: 3.0}
      - {center: [28.342, 14.979], radius: 3.0}
      - {center: [29.929, 12.432], radius: 3.0}
      - {center: [31.515, 9.886], radius: 3.0}
      - {center: [33.102, 7.34], radius: 3.0}
      - {center: [34.688, 4.794], radius: 3.0}
      - {center: [36.275, 2.248], radius: 3.0}
      - {center: [36.147, 25.144], radius: 3.0}
      - {center: [34.561, 27.69], radius: 3.0}
      - {center: [32.974, 30.236], radius: 3.0}
      - {center: [31.388, 32.782], radius: 3.0}
      - {center: [29.801, 35.329], radius: 3.0}
      - {center: [28.215, 37.875], radius: 3.0}
      - {center: [26.628, 40.421], radius: 3.0}
      - {center: [25.042, 42.967], radius: 3.0}
      - {center: [23.455, 45.513], radius: 3.0}
      - {center: [21.869, 48.06], radius: 3.0}
      - {center: [41.7, 16.232], radius: 3.0}
      - {center: [43.287, 13.686], radius: 3.0}
      - {center: [44.873, 11.14], radius: 3.0}
      - {center: [46.46, 8.594], radius: 3.0}
      - {center: [48.046, 6.048], radius: 3.0}
      - {center: [49.633, 3.501], radius: 3.0}
    oracle: {waypoints: [[11.144, 17.329], [14.125, 32.375], [15.875, 34.625], [18.375, 35.375], [21.125, 35.125], [29.875, 25.875], [30.625, 24.375], [32.625, 21.375], [34.875, 20.125], [37.625, 20.125], [39.625, 21.375], [41.375, 23.875], [41.408, 36.186]], planned_length: 64.6208, driven_length: 65.8282, optimal_time: 21.9427, step_limit: 132, oracle_steps: 69, min_clearance: 1.5628, buffer: 0.5}
    metrics: {closest_obstacle: 2.0038, average_visibility: 5.826, dispersion: 3.3308, characteristic_dimension: 4.6114, tortuosity: 1.8122, score: 0.5588}
  - name: offset_walls-easy-032
    dim: 2
    family: offset_walls
    tier: easy
    step_limit: 70
    start: {position: [12.507, 13.724], heading: 1.228}
    target: {center: [19.594, 43.132], radius: 2.0}
    obstacles:
      - {center: [9.629, 21.165], radius: 3.0}
      - {center: [6.713, 21.868], radius: 3.0}
      - {center: [3.796, 22.571], radius: 3.0}
      - {center: [0.88, 23.274], radius: 3.0}
      - {center: [26.642, 17.066], radius: 3.0}
      - {center: [29.559, 16.363], radius: 3.0}
      - {center: [32.475, 15.66], radius: 3.0}
      - {center: [35.392, 14.957], radius: 3.0}
      - {center: [38.308, 14.255], radius: 3.0}
      - {center: [41.225, 13.552], radius: 3.0}
      - {center: [44.141, 12.849], radius: 3.0}
      - {center: [47.058, 12.146], radius: 3.0}
      - {center: [49.974, 11.444], radius: 3.0}
      - {center: [5.014, 36.164], radius: 3.0}
      - {center: [2.098, 36.866], radius: 3.0}
      - {center: [16.194, 33.47], radius: 3.0}
      - {center: [19.111, 32.767], radius: 3.0}
      - {center: [22.027, 32.064], radius: 3.0}
      - {center: [24.944, 31.361], radius: 3.0}
      - {center: [27.86, 30.659], radius: 3.0}
      - {center: [30.777, 29.956], radius: 3.0}
      - {center: [33.693, 29.253], radius: 3.0}
      - {center: [36.61, 28.55], radius: 3.0}
      - {center: [39.526, 27.848], radius: 3.0}
      - {center: [42.443, 27.145], radius: 3.0}
      - {center: [45.359, 26.442], radius: 3.0}
      - {center: [48.276, 25.739], radius: 3.0}
    oracle: {waypoints: [[12.507, 13.724], [15.375, 20.625], [13.875, 27.875], [11.625, 30.125], [10.625, 32.375], [10.625, 34.625], [11.625, 36.875], [19.375, 43.125], [19.594, 43.132]], planned_length: 35.4085, driven_length: 34.6478, optimal_time: 11.5493, step_limit: 70, oracle_steps: 36, min_clearance: 2.0422, buffer: 1.0}
    metrics: {closest_obstacle: 2.5133, average_visibility: 6.2634, dispersion: 3.0769, characteristic_dimension: 5.633, tortuosity: 1.1705, score: 0.4424}
  - name: offset_walls-easy-033
    dim: 2
    family: offset_walls
    tier: easy
    step_limit: 94
    start: {position: [22.837, 44.537], heading: -0.755}
    target: {center: [32.831, 11.621], radius: 2.0}
    obstacles:
      - {center: [36.776, 39.152], radius: 3.0}
      - {center: [39.646, 40.024], radius: 3.0}
      - {center: [42.517, 40.895], radius: 3.0}
      - {center: [45.387, 41.767], radius: 3.0}
      - {center: [48.258, 42.638], radius: 3.0}
      - {center: [25.772, 35.811], radius: 3.0}
      - {center: [22.901, 34.94], radius: 3.0}
      - {center: [20.03, 34.068], radius: 3.0}
      - {center: [17.16, 33.197], radius: 3.0}
      - {center: [14.289, 32.325], radius: 3.0}
      - {center: [11.419, 31.454], radius: 3.0}
      - {center: [8.548, 30.582], radius: 3.0}
      - {center: [5.677, 29.711], radius: 3.0}
      - {center: [2.807, 28.839], radius: 3.0}
      - {center: [27.301, 22.167], radius: 3.0}
      - {center: [30.172, 23.039], radius: 3.0}
      - {center: [33.043, 23.91], radius: 3.0}
      - {center: [35.913, 24.782], radius: 3.0}
      - {center: [38.784, 25.653], radius: 3.0}
      - {center: [41.654, 26.525], radius: 3.0}
      - {center: [44.525, 27.397], radius: 3.0}
      - {center: [47.396, 28.268], radius: 3.0}
      - {center: [16.297, 18.826], radius: 3.0}
      - {center: [13.427, 17.955], radius: 3.0}
      - {center: [10.556, 17.083], radius: 3.0}
      - {center: [7.686, 16.212], radius: 3.0}
      - {center: [4.815, 15.34], radius: 3.0}
      - {center: [1.944, 14.469], radius: 3.0}
    oracle: {waypoints: [[22.837, 44.537], [29.625, 39.875], [31.375, 37.625], [31.375, 33.625], [24.875, 27.125], [23.875, 26.625], [22.375, 24.875], [21.625, 22.625], [22.125, 19.875], [23.625, 17.875], [32.831, 11.621]], planned_length: 46.4967, driven_length: 46.8401, optimal_time: 15.6134, step_limit: 94, oracle_steps: 48, min_clearance: 2.1695, buffer: 1.0}
    metrics: {closest_obstacle: 2.5027, average_visibility: 6.1505, dispersion: 3.5615, characteristic_dimension: 5.5524, tortuosity: 1.3517, score: 0.4825}
  - name: offset_walls-easy-034
    dim: 2
    family: offset_walls
    tier: easy
    step_limit: 92
    start: {position: [5.478, 18.93], heading: 0.364}
    target: {center: [35.787, 29.008], radius: 2.0}
    obstacles:
      - {center: [14.509, 20.231], radius: 3.0}
      - {center: [13.563, 23.078], radius: 3.0}
      - {center: [12.616, 25.925], radius: 3.0}
      - {center: [11.669, 28.772], radius: 3.0}
      - {center: [10.723, 31.618], radius: 3.0}
      - {center: [9.776, 34.465], radius: 3.0}
      - {center: [8.83, 37.312], radius: 3.0}
      - {center: [7.883, 40.159], radius: 3.0}
      - {center: [6.936, 43.005], radius: 3.0}
      - {center: [5.99, 45.852], radius: 3.0}
      - {center: [5.043, 48.699], radius: 3.0}
      - {center: [18.138, 9.319], radius: 3.0}
      - {center: [19.085, 6.472], radius: 3.0}
      - {center: [20.031, 3.625], radius: 3.0}
      - {center: [20.978, 0.779], radius: 3.0}
      - {center: [22.902, 37.776], radius: 3.0}
      - {center: [21.956, 40.623], radius: 3.0}
      - {center: [21.009, 43.469], radius: 3.0}
      - {center: [20.062, 46.316], radius: 3.0}
      - {center: [19.116, 49.163], radius: 3.0}
      - {center: [26.531, 26.863], radius: 3.0}
      - {center: [27.477, 24.017], radius: 3.0}
      - {center: [28.424, 21.17], radius: 3.0}
      - {center: [29.371, 18.323], radius: 3.0}
      - {center: [30.317, 15.476], radius: 3.0}
      - {center: [31.264, 12.63], radius: 3.0}
      - {center: [32.21, 9.783], radius: 3.0}
      - {center: [33.157, 6.936], radius: 3.0}
      - {center: [34.104, 4.089], radius: 3.0}
      - {center: [35.05, 1.243], radius: 3.0}
    oracle: {waypoints: [[5.478, 18.93], [12.625, 14.875], [15.375, 14.625], [17.375, 15.375], [20.875, 18.625], [20.875, 27.875], [22.125, 30.375], [23.875, 31.875], [25.875, 32.375], [28.125, 32.375], [35.787, 29.008]], planned_length: 44.9215, driven_length: 45.6793, optimal_time: 15.2264, step_limit: 92, oracle_steps: 48, min_clearance: 2.3838, buffer: 1.0}
    metrics: {closest_obstacle: 2.506, average_visibility: 6.1084, dispersion: 3.7348, characteristic_dimension: 5.5278, tortuosity: 1.4064, score: 0.4941}
  - name: offset_walls-easy-035
    dim: 2
    family: offset_walls
    tier: easy
    step_limit: 122
    start: {position: [12.089, 8.018], heading: 0.111}
    target: {center: [43.668, 23.502], radius: 2.0}
    obstacles:
      - {center: [26.211, 9.428], radius: 3.0}
      - {center: [24.89, 12.121], radius: 3.0}
      - {center: [23.57, 14.815], radius: 3.0}
      - {center: [22.249, 17.509], radius: 3.0}
      - {center: [20.928, 20.202], radius: 3.0}
      - {center: [19.607, 22.896], radius: 3.0}
      - {center: [18.287, 25.59], radius: 3.0}
      - {center: [16.966, 28.283], radius: 3.0}
      - {center: [15.645, 30.977], radius: 3.0}
      - {center: [14.325, 33.67], radius: 3.0}
      - {center: [13.004, 36.364], radius: 3.0}
      - {center: [11.683, 39.058], radius: 3.0}
      - {center: [10.362, 41.751], radius: 3.0}
      - {center: [9.042, 44.445], radius: 3.0}
      - {center: [7.721, 47.139], radius: 3.0}
      - {center: [6.4, 49.832], radius: 3.0}
      - {center: [30.834, 0.0], radius: 3.0}
      - {center: [27.609, 33.834], radius: 3.0}
      - {center: [26.288, 36.528], radius: 3.0}
      - {center: [24.968, 39.221], radius: 3.0}
      - {center: [23.647, 41.915], radius: 3.0}
      - {center: [22.326, 44.609], radius: 3.0}
      - {center: [21.006, 47.302], radius: 3.0}
      - {center: [19.685, 49.996], radius: 3.0}
      - {center: [32.232, 24.406], radius: 3.0}
      - {center: [33.552, 21.713], radius: 3.0}
      - {center: [34.873, 19.019], radius: 3.0}
      - {center: [36.194, 16.325], radius: 3.0}
      - {center: [37.515, 13.632], radius: 3.0}
      - {center: [38.835, 10.938], radius: 3.0}
      - {center: [40.156, 8.244], radius: 3.0}
      - {center: [41.477, 5.551], radius: 3.0}
      - {center: [42.798, 2.857], radius: 3.0}
      - {center: [44.118, 0.164], radius: 3.0}
    oracle: {waypoints: [[12.089, 8.018], [25.625, 4.375], [27.375, 4.375], [29.375, 5.375], [31.375, 7.875], [30.875, 14.125], [27.125, 23.625], [27.375, 26.125], [28.125, 27.375], [29.625, 28.875], [32.125, 29.625], [34.875, 28.875], [43.668, 23.502]], planned_length: 59.5453, driven_length: 60.5256, optimal_time: 20.1752, step_limit: 122, oracle_steps: 62, min_clearance: 1.8598, buffer: 0.5}
    metrics: {closest_obstacle: 2.0026, average_visibility: 5.7792, dispersion: 3.6833, characteristic_dimension: 4.5164, tortuosity: 1.693, score: 0.563}
  - name: offset_walls-easy-036
    dim: 2
    family: offset_walls
    tier: easy
    step_limit: 61
    start: {position: [10.445, 7.639], heading: 1.236}
    target: {center: [13.917, 39.167], radius: 2.0}
    obstacles:
      - {center: [3.427, 16.775], radius: 3.0}
      - {center: [0.445, 17.104], radius: 3.0}
      - {center: [18.337, 15.133], radius: 3.0}
      - {center: [21.319, 14.805], radius: 3.0}
      - {center: [24.301, 14.476], radius: 3.0}
      - {center: [27.283, 14.148], radius: 3.0}
      - {center: [30.265, 13.819], radius: 3.0}
      - {center: [33.247, 13.491], radius: 3.0}
      - {center: [36.229, 13.163], radius: 3.0}
      - {center: [39.211, 12.834], radius: 3.0}
      - {center: [42.193, 12.506], radius: 3.0}
      - {center: [45.175, 12.177], radius: 3.0}
      - {center: [48.157, 11.849], radius: 3.0}
      - {center: [5.069, 31.685], radius: 3.0}
      - {center: [2.087, 32.013], radius: 3.0}
      - {center: [19.979, 30.043], radius: 3.0}
      - {center: [22.961, 29.714], radius: 3.0}
      - {center: [25.943, 29.386], radius: 3.0}
      - {center: [28.925, 29.058], radius: 3.0}
      - {center: [31.907, 28.729], radius: 3.0}
      - {center: [34.889, 28.401], radius: 3.0}
      - {center: [37.871, 28.072], radius: 3.0}
      - {center: [40.853, 27.744], radius: 3.0}
      - {center: [43.835, 27.416], radius: 3.0}
      - {center: [46.817, 27.087], radius: 3.0}
      - {center: [49.799, 26.759], radius: 3.0}
    oracle: {waypoints: [[10.445, 7.639], [13.917, 39.167]], planned_length: 31.7186, driven_length: 30.4339, optimal_time: 10.1446, step_limit: 61, oracle_steps: 31, min_clearance: 4.1412, buffer: 1.0}
    metrics: {closest_obstacle: 4.0246, average_visibility: 6.7433, dispersion: 3.2188, characteristic_dimension: 9.1436, tortuosity: 1.0, score: 0.2843}
  - name: offset_walls-easy-037
    dim: 2
    family: offset_walls
    tier: easy
    step_limit: 127
    start: {position: [25.563, 5.099], heading: 1.502}
    target: {center: [17.284, 34.339], radius: 2.0}
    obstacles:
      - {center: [5.928, 7.822], radius: 3.0}
      - {center: [3.042, 7.005], radius: 3.0}
      - {center: [0.155, 6.187], radius: 3.0}
      - {center: [16.031, 10.683], radius: 3.0}
      - {center: [18.917, 11.5], radius: 3.0}
      - {center: [21.804, 12.317], radius: 3.0}
      - {center: [24.69, 13.135], radius: 3.0}
      - {center: [27.577, 13.952], radius: 3.0}
      - {center: [30.463, 14.769], radius: 3.0}
      - {center: [33.35, 15.587], radius: 3.0}
      - {center: [36.237, 16.404], radius: 3.0}
      - {center: [39.123, 17.221], radius: 3.0}
      - {center: [42.01, 18.039], radius: 3.0}
      - {center: [44.896, 18.856], radius: 3.0}
      - {center: [47.783, 19.673], radius: 3.0}
      - {center: [25.751, 25.907], radius: 3.0}
      - {center: [22.864, 25.089], radius: 3.0}
      - {center: [19.978, 24.272], radius: 3.0}
      - {center: [17.091, 23.455], radius: 3.0}
      - {center: [14.205, 22.637], radius: 3.0}
      - {center: [11.318, 21.82], radius: 3.0}
      - {center: [8.432, 21.003], radius: 3.0}
      - {center: [5.545, 20.185], radius: 3.0}
      - {center: [2.659, 19.368], radius: 3.0}
      - {center: [35.854, 28.767], radius: 3.0}
      - {center: [38.74, 29.585], radius: 3.0}
      - {center: [41.627, 30.402], radius: 3.0}
      - {center: [44.513, 31.219], radius: 3.0}
      - {center: [47.4, 32.037], radius: 3.0}
    oracle: {waypoints: [[25.563, 5.099], [14.875, 5.625], [12.875, 6.625], [11.375, 8.375], [10.875, 10.875], [11.375, 12.875], [12.375, 14.125], [17.125, 18.375], [18.875, 18.625], [28.125, 21.375], [29.625, 22.625], [30.625, 24.125], [30.875, 26.875], [29.875, 28.875], [24.375, 34.375], [17.284, 34.339]], planned_length: 62.8674, driven_length: 63.3818, optimal_time: 21.1273, step_limit: 127, oracle_steps: 68, min_clearance: 1.6639, buffer: 0.5}
    metrics: {closest_obstacle: 2.0022, average_visibility: 5.7008, dispersion: 3.9605, characteristic_dimension: 4.5548, tortuosity: 2.0687, score: 0.5929}
  - name: offset_walls-easy-038
    dim: 2
    family: offset_walls
    tier: easy
    step_limit: 65
    start: {position: [26.333, 14.707], heading: 2.337}
    target: {center: [9.861, 43.794], radius: 2.0}
    obstacles:
      - {center: [14.247, 20.031], radius: 3.0}
      - {center: [11.636, 18.553], radius: 3.0}
      - {center: [9.026, 17.075], radius: 3.0}
      - {center: [6.415, 15.596], radius: 3.0}
      - {center: [3.805, 14.118], radius: 3.0}
      - {center: [1.194, 12.64], radius: 3.0}
      - {center: [27.299, 27.423], radius: 3.0}
      - {center: [29.91, 28.901], radius: 3.0}
      - {center: [32.52, 30.379], radius: 3.0}
      - {center: [35.13, 31.858], radius: 3.0}
      - {center: [37.741, 33.336], radius: 3.0}
      - {center: [40.351, 34.814], radius: 3.0}
      - {center: [42.962, 36.293], radius: 3.0}
      - {center: [45.572, 37.771], radius: 3.0}
      - {center: [48.183, 39.249], radius: 3.0}
      - {center: [6.855, 33.084], radius: 3.0}
      - {center: [4.245, 31.605], radius: 3.0}
      - {center: [1.634, 30.127], radius: 3.0}
      - {center: [19.908, 40.475], radius: 3.0}
      - {center: [22.518, 41.953], radius: 3.0}
      - {center: [25.128, 43.432], radius: 3.0}
      - {center: [27.739, 44.91], radius: 3.0}
      - {center: [30.349, 46.388], radius: 3.0}
      - {center: [32.96, 47.867], radius: 3.0}
      - {center: [35.57, 49.345], radius: 3.0}
    oracle: {waypoints: [[26.333, 14.707], [9.861, 43.794]], planned_length: 33.4272, driven_length: 32.4145, optimal_time: 10.8048, step_limit: 65, oracle_steps: 33, min_clearance: 3.9031, buffer: 1.0}
    metrics: {closest_obstacle: 4.1075, average_visibility: 6.7573, dispersion: 3.0815, characteristic_dimension: 9.1761, tortuosity: 1.0, score: 0.2769}
  - name: offset_walls-easy-039
    dim: 2
    family: offset_walls
    tier: easy
    step_limit: 65
    start: {position: [11.38, 42.708], heading: -0.464}
    target: {center: [43.098, 31.656], radius: 2.0}
    obstacles:
      - {center: [22.015, 46.132], radius: 3.0}
      - {center: [23.002, 48.965], radius: 3.0}
      - {center: [17.079, 31.967], radius: 3.0}
      - {center: [16.092, 29.134], radius: 3.0}
      - {center: [15.105, 26.301], radius: 3.0}
      - {center: [14.118, 23.468], radius: 3.0}
      - {center: [13.131, 20.636], radius: 3.0}
      - {center: [12.143, 17.803], radius: 3.0}
      - {center: [11.156, 14.97], radius: 3.0}
      - {center: [10.169, 12.137], radius: 3.0}
      - {center: [9.182, 9.304], radius: 3.0}
      - {center: [8.195, 6.471], radius: 3.0}
      - {center: [7.208, 3.638], radius: 3.0}
      - {center: [6.22, 0.805], radius: 3.0}
      - {center: [36.18, 41.196], radius: 3.0}
      - {center: [37.167, 44.029], radius: 3.0}
      - {center: [38.154, 46.862], radius: 3.0}
      - {center: [39.141, 49.695], radius: 3.0}
      - {center: [31.244, 27.032], radius: 3.0}
      - {center: [30.257, 24.199], radius: 3.0}
      - {center: [29.27, 21.366], radius: 3.0}
      - {center: [28.282, 18.533], radius: 3.0}
      - {center: [27.295, 15.7], radius: 3.0}
      - {center: [26.308, 12.867], radius: 3.0}
      - {center: [25.321, 10.034], radius: 3.0}
      - {center: [24.334, 7.201], radius: 3.0}
      - {center: [23.347, 4.368], radius: 3.0}
      - {center: [22.359, 1.535], radius: 3.0}
    oracle: {waypoints: [[11.38, 42.708], [43.098, 31.656]], planned_length: 33.5884, driven_length: 32.489, optimal_time: 10.8297, step_limit: 65, oracle_steps: 33, min_clearance: 3.5879, buffer: 1.0}
    metrics: {closest_obstacle: 3.7325, average_visibility: 6.7421, dispersion: 2.9412, characteristic_dimension: 9.0377, tortuosity: 1.0, score: 0.2899}
  - name: offset_walls-easy-040
    dim: 2
    family: offset_walls
    tier: easy
    step_limit: 130
    start: {position: [43.656, 32.395], heading: -2.784}
    target: {center: [14.619, 15.744], radius: 2.0}
    obstacles:
      - {center: [42.806, 11.88], radius: 3.0}
      - {center: [44.299, 9.278], radius: 3.0}
      - {center: [45.791, 6.675], radius: 3.0}
      - {center: [47.283, 4.073], radius: 3.0}
      - {center: [48.776, 1.471], radius: 3.0}
      - {center: [37.583, 20.989], radius: 3.0}
      - {center: [36.09, 23.591], radius: 3.0}
      - {center: [34.598, 26.194], radius: 3.0}
      - {center: [33.106, 28.796], radius: 3.0}
      - {center: [31.613, 31.399], radius: 3.0}
      - {center: [30.121, 34.001], radius: 3.0}
      - {center: [28.628, 36.603], radius: 3.0}
      - {center: [27.136, 39.206], radius: 3.0}
      - {center: [25.643, 41.808], radius: 3.0}
      - {center: [24.151, 44.411], radius: 3.0}
      - {center: [22.659, 47.013], radius: 3.0}
      - {center: [21.166, 49.616], radius: 3.0}
      - {center: [20.457, 26.73], radius: 3.0}
      - {center: [21.95, 24.128], radius: 3.0}
      - {center: [23.442, 21.525], radius: 3.0}
      - {center: [24.934, 18.923], radius: 3.0}
      - {center: [26.427, 16.32], radius: 3.0}
      - {center: [27.919, 13.718], radius: 3.0}
      - {center: [29.412, 11.116], radius: 3.0}
      - {center: [30.904, 8.513], radius: 3.0}
      - {center: [32.396, 5.911], radius: 3.0}
      - {center: [33.889, 3.308], radius: 3.0}
      - {center: [35.381, 0.706], radius: 3.0}
      - {center: [15.234, 35.839], radius: 3.0}
      - {center: [13.741, 38.441], radius: 3.0}
      - {center: [12.249, 41.044], radius: 3.0}
      - {center: [10.756, 43.646], radius: 3.0}
      - {center: [9.264, 46.249], radius: 3.0}
      - {center: [7.772, 48.851], radius: 3.0}
    oracle: {waypoints: [[43.656, 32.395], [42.625, 19.625], [41.625, 17.875], [39.375, 15.875], [35.625, 15.875], [28.125, 23.375], [26.125, 27.125], [24.125, 30.375], [22.125, 31.625], [19.625, 31.875], [17.375, 30.875], [14.625, 27.625], [14.619, 15.744]], planned_length: 63.7317, driven_length: 64.5901, optimal_time: 21.53, step_limit: 130, oracle_steps: 68, min_clearance: 1.5821, buffer: 0.5}
    metrics: {closest_obstacle: 2.0012, average_visibility: 5.8004, dispersion: 3.7422, characteristic_dimension: 4.5659, tortuosity: 1.904, score: 0.5761}
  - name: offset_walls-easy-041
    dim: 2
    family: offset_walls
    tier: easy
    step_limit: 129
    start: {position: [12.846, 6.104], heading: 1.281}
    target: {center: [31.489, 32.943], radius: 2.0}
    obstacles:
      - {center: [5.755, 25.609], radius: 3.0}
      - {center: [3.291, 27.321], radius: 3.0}
      - {center: [0.827, 29.033], radius: 3.0}
      - {center: [14.378, 19.619], radius: 3.0}
      - {center: [16.842, 17.908], radius: 3.0}
      - {center: [19.306, 16.196], radius: 3.0}
      - {center: [21.77, 14.485], radius: 3.0}
      - {center: [24.234, 12.773], radius: 3.0}
      - {center: [26.698, 11.061], radius: 3.0}
      - {center: [29.162, 9.35], radius: 3.0}
      - {center: [31.625, 7.638], radius: 3.0}
      - {center: [34.089, 5.927], radius: 3.0}
      - {center: [36.553, 4.215], radius: 3.0}
      - {center: [39.017, 2.504], radius: 3.0}
      - {center: [41.481, 0.792], radius: 3.0}
      - {center: [32.312, 21.773], radius: 3.0}
      - {center: [29.848, 23.484], radius: 3.0}
      - {center: [27.384, 25.196], radius: 3.0}
      - {center: [24.92, 26.907], radius: 3.0}
      - {center: [22.456, 28.619], radius: 3.0}
      - {center: [19.993, 30.33], radius: 3.0}
      - {center: [17.529, 32.042], radius: 3.0}
      - {center: [15.065, 33.753], radius: 3.0}
      - {center: [12.601, 35.465], radius: 3.0}
      - {center: [10.137, 37.176], radius: 3.0}
      - {center: [7.673, 38.888], radius: 3.0}
      - {center: [5.209, 40.6], radius: 3.0}
      - {center: [2.745, 42.311], radius: 3.0}
      - {center: [0.282, 44.023], radius: 3.0}
      - {center: [40.935, 15.782], radius: 3.0}
      - {center: [43.399, 14.071], radius: 3.0}
      - {center: [45.863, 12.359], radius: 3.0}
      - {center: [48.327, 10.648], radius: 3.0}
    oracle: {waypoints: [[12.846, 6.104], [9.375, 18.875], [9.375, 21.125], [10.625, 23.125], [12.625, 24.625], [17.875, 24.625], [30.625, 16.875], [33.125, 16.625], [35.375, 17.625], [36.875, 19.375], [37.375, 21.375], [37.375, 23.125], [31.489, 32.943]], planned_length: 63.0517, driven_length: 64.1212, optimal_time: 21.3737, step_limit: 129, oracle_steps: 66, min_clearance: 1.7845, buffer: 0.5}
    metrics: {closest_obstacle: 2.003, average_visibility: 5.7454, dispersion: 3.4961, characteristic_dimension: 4.6327, tortuosity: 1.9294, score: 0.5716}
  - name: offset_walls-easy-042
    dim: 2
    family: offset_walls
    tier: easy
    step_limit: 65
    start: {position: [41.777, 36.422], heading: -2.669}
    target: {center: [8.523, 28.866], radius: 2.0}
    obstacles:
      - {center: [33.665, 27.268], radius: 3.0}
      - {center: [34.33, 24.342], radius: 3.0}
      - {center: [34.995, 21.417], radius: 3.0}
      - {center: [35.659, 18.491], radius: 3.0}
      - {center: [36.324, 15.566], radius: 3.0}
      - {center: [36.989, 12.641], radius: 3.0}
      - {center: [37.654, 9.715], radius: 3.0}
      - {center: [38.318, 6.79], radius: 3.0}
      - {center: [38.983, 3.864], radius: 3.0}
      - {center: [39.648, 0.939], radius: 3.0}
      - {center: [30.341, 41.895], radius: 3.0}
      - {center: [29.676, 44.82], radius: 3.0}
      - {center: [29.012, 47.746], radius: 3.0}
      - {center: [19.038, 23.944], radius: 3.0}
      - {center: [19.703, 21.018], radius: 3.0}
      - {center: [20.367, 18.093], radius: 3.0}
      - {center: [21.032, 15.168], radius: 3.0}
      - {center: [21.697, 12.242], radius: 3.0}
      - {center: [22.362, 9.317], radius: 3.0}
      - {center: [23.027, 6.391], radius: 3.0}
      - {center: [23.691, 3.466], radius: 3.0}
      - {center: [24.356, 0.54], radius: 3.0}
      - {center: [15.714, 38.571], radius: 3.0}
      - {center: [15.049, 41.496], radius: 3.0}
      - {center: [14.384, 44.422], radius: 3.0}
      - {center: [13.72, 47.347], radius: 3.0}
    oracle: {waypoints: [[41.777, 36.422], [8.523, 28.866]], planned_length: 34.1016, driven_length: 32.4158, optimal_time: 10.8053, step_limit: 65, oracle_steps: 33, min_clearance: 4.2012, buffer: 1.0}
    metrics: {closest_obstacle: 4.1291, average_visibility: 6.7635, dispersion: 2.9275, characteristic_dimension: 9.3436, tortuosity: 1.0, score: 0.269}
  - name: offset_walls-easy-043
    dim: 2
    family: offset_walls
    tier: easy
    step_limit: 90
    start: {position: [35.398, 19.639], heading: -2.62}
    target: {center: [5.303, 8.449], radius: 2.0}
    obstacles:
      - {center: [26.263, 17.23], radius: 3.0}
      - {center: [27.308, 14.418], radius: 3.0}
      - {center: [28.354, 11.606], radius: 3.0}
      - {center: [29.399, 8.794], radius: 3.0}
      - {center: [30.445, 5.982], radius: 3.0}
      - {center: [31.49, 3.17], radius: 3.0}
      - {center: [32.536, 0.358], radius: 3.0}
      - {center: [22.255, 28.009], radius: 3.0}
      - {center: [21.209, 30.821], radius: 3.0}
      - {center: [20.164, 33.633], radius: 3.0}
      - {center: [19.118, 36.445], radius: 3.0}
      - {center: [18.073, 39.257], radius: 3.0}
      - {center: [17.027, 42.068], radius: 3.0}
      - {center: [15.982, 44.88], radius: 3.0}
      - {center: [14.936, 47.692], radius: 3.0}
      - {center: [18.266, 0.0], radius: 3.0}
      - {center: [14.258, 10.779], radius: 3.0}
      - {center: [13.213, 13.591], radius: 3.0}
      - {center: [12.167, 16.403], radius: 3.0}
      - {center: [11.122, 19.215], radius: 3.0}
      - {center: [10.076, 22.027], radius: 3.0}
      - {center: [9.03, 24.839], radius: 3.0}
      - {center: [7.985, 27.651], radius: 3.0}
      - {center: [6.939, 30.462], radius: 3.0}
      - {center: [5.894, 33.274], radius: 3.0}
      - {center: [4.848, 36.086], radius: 3.0}
      - {center: [3.803, 38.898], radius: 3.0}
      - {center: [2.757, 41.71], radius: 3.0}
      - {center: [1.712, 44.522], radius: 3.0}
      - {center: [0.666, 47.334], radius: 3.0}
    oracle: {waypoints: [[35.398, 19.639], [27.125, 22.875], [24.375, 22.625], [22.875, 21.625], [19.875, 18.625], [19.875, 9.625], [18.875, 7.625], [18.125, 6.625], [15.875, 5.375], [13.375, 5.125], [5.303, 8.449]], planned_length: 43.9922, driven_length: 44.6054, optimal_time: 14.8685, step_limit: 90, oracle_steps: 47, min_clearance: 2.3422, buffer: 1.0}
    metrics: {closest_obstacle: 2.5041, average_visibility: 6.0912, dispersion: 3.8305, characteristic_dimension: 5.5072, tortuosity: 1.3701, score: 0.4937}
  - name: offset_walls-easy-044
    dim: 2
    family: offset_walls
    tier: easy
    step_limit: 110
    start: {position: [40.506, 39.877], heading: -2.498}
    target: {center: [8.876, 33.793], radius: 2.0}
    obstacles:
      - {center: [31.567, 39.689], radius: 3.0}
      - {center: [32.134, 36.743], radius: 3.0}
      - {center: [32.701, 33.797], radius: 3.0}
      - {center: [33.267, 30.851], radius: 3.0}
      - {center: [33.834, 27.905], radius: 3.0}
      - {center: [34.4, 24.959], radius: 3.0}
      - {center: [34.967, 22.013], radius: 3.0}
      - {center: [35.534, 19.067], radius: 3.0}
      - {center: [36.1, 16.121], radius: 3.0}
      - {center: [36.667, 13.175], radius: 3.0}
      - {center: [37.234, 10.229], radius: 3.0}
      - {center: [37.8, 7.283], radius: 3.0}
      - {center: [38.367, 4.337], radius: 3.0}
      - {center: [38.933, 1.391], radius: 3.0}
      - {center: [29.584, 50.0], radius: 3.0}
      - {center: [23.403, 18.601], radius: 3.0}
      - {center: [23.97, 15.655], radius: 3.0}
      - {center: [24.537, 12.709], radius: 3.0}
      - {center: [25.103, 9.763], radius: 3.0}
      - {center: [25.67, 6.817], radius: 3.0}
      - {center: [26.236, 3.871], radius: 3.0}
      - {center: [26.803, 0.925], radius: 3.0}
      - {center: [21.42, 28.912], radius: 3.0}
      - {center: [20.853, 31.858], radius: 3.0}
      - {center: [20.287, 34.804], radius: 3.0}
      - {center: [19.72, 37.75], radius: 3.0}
      - {center: [19.154, 40.696], radius: 3.0}
      - {center: [18.587, 43.642], radius: 3.0}
      - {center: [18.02, 46.588], radius: 3.0}
      - {center: [17.454, 49.534], radius: 3.0}
    oracle: {waypoints: [[40.506, 39.877], [33.625, 44.375], [31.375, 44.875], [28.875, 44.125], [26.375, 41.625], [26.625, 28.375], [25.625, 25.875], [23.875, 24.375], [22.125, 23.875], [20.125, 23.875], [18.375, 24.875], [8.876, 33.793]], planned_length: 53.7859, driven_length: 54.6598, optimal_time: 18.2199, step_limit: 110, oracle_steps: 58, min_clearance: 1.8367, buffer: 0.5}
    metrics: {closest_obstacle: 2.0159, average_visibility: 5.7836, dispersion: 3.6221, characteristic_dimension: 4.651, tortuosity: 1.6699, score: 0.5568}
  - name: offset_walls-easy-045
    dim: 2
    family: offset_walls
    tier: easy
    step_limit: 92
    start: {position: [8.212, 18.421], heading: 0.274}
    target: {center: [36.458, 32.526], radius: 2.0}
    obstacles:
      - {center: [11.814, 33.459], radius: 3.0}
      - {center: [10.474, 36.143], radius: 3.0}
      - {center: [9.134, 38.827], radius: 3.0}
      - {center: [7.794, 41.511], radius: 3.0}
      - {center: [6.453, 44.195], radius: 3.0}
      - {center: [5.113, 46.879], radius: 3.0}
      - {center: [3.773, 49.563], radius: 3.0}
      - {center: [16.952, 23.17], radius: 3.0}
      - {center: [18.292, 20.486], radius: 3.0}
      - {center: [19.632, 17.802], radius: 3.0}
      - {center: [20.973, 15.118], radius: 3.0}
      - {center: [22.313, 12.435], radius: 3.0}
      - {center: [23.653, 9.751], radius: 3.0}
      - {center: [24.994, 7.067], radius: 3.0}
      - {center: [26.334, 4.383], radius: 3.0}
      - {center: [27.674, 1.699], radius: 3.0}
      - {center: [30.147, 26.965], radius: 3.0}
      - {center: [28.806, 29.649], radius: 3.0}
      - {center: [27.466, 32.333], radius: 3.0}
      - {center: [26.126, 35.017], radius: 3.0}
      - {center: [24.786, 37.701], radius: 3.0}
      - {center: [23.445, 40.385], radius: 3.0}
      - {center: [22.105, 43.069], radius: 3.0}
      - {center: [20.765, 45.753], radius: 3.0}
      - {center: [19.425, 48.437], radius: 3.0}
      - {center: [35.284, 16.676], radius: 3.0}
      - {center: [36.625, 13.992], radius: 3.0}
      - {center: [37.965, 11.308], radius: 3.0}
      - {center: [39.305, 8.624], radius: 3.0}
      - {center: [40.645, 5.94], radius: 3.0}
      - {center: [41.986, 3.257], radius: 3.0}
      - {center: [43.326, 0.573], radius: 3.0}
    oracle: {waypoints: [[8.212, 18.421], [12.375, 26.375], [14.875, 28.875], [20.875, 28.375], [27.125, 22.125], [29.625, 21.375], [32.125, 21.625], [33.625, 22.625], [36.375, 25.375], [36.458, 32.526]], planned_length: 45.3386, driven_length: 45.507, optimal_time: 15.169, step_limit: 92, oracle_steps: 48, min_clearance: 2.2756, buffer: 1.0}
    metrics: {closest_obstacle: 2.5027, average_visibility: 6.1154, dispersion: 3.6175, characteristic_dimension: 5.5264, tortuosity: 1.436, score: 0.494}
  - name: offset_walls-easy-046
    dim: 2
    family: offset_walls
    tier: easy
    step_limit: 93
    start: {position: [41.1, 37.359], heading: -1.916}
    target: {center: [23.66, 8.949], radius: 2.0}
    obstacles:
      - {center: [47.194, 24.217], radius: 3.0}
      - {center: [49.751, 22.648], radius: 3.0}
      - {center: [37.394, 30.234], radius: 3.0}
      - {center: [34.837, 31.803], radius: 3.0}
      - {center: [32.28, 33.373], radius: 3.0}
      - {center: [29.724, 34.942], radius: 3.0}
      - {center: [27.167, 36.512], radius: 3.0}
      - {center: [24.61, 38.081], radius: 3.0}
      - {center: [22.053, 39.65], radius: 3.0}
      - {center: [19.497, 41.22], radius: 3.0}
      - {center: [16.94, 42.789], radius: 3.0}
      - {center: [14.383, 44.359], radius: 3.0}
      - {center: [11.827, 45.928], radius: 3.0}
      - {center: [9.27, 47.498], radius: 3.0}
      - {center: [6.713, 49.067], radius: 3.0}
      - {center: [28.201, 20.036], radius: 3.0}
      - {center: [30.757, 18.467], radius: 3.0}
      - {center: [33.314, 16.897], radius: 3.0}
      - {center: [35.871, 15.328], radius: 3.0}
      - {center: [38.427, 13.758], radius: 3.0}
      - {center: [40.984, 12.189], radius: 3.0}
      - {center: [43.541, 10.62], radius: 3.0}
      - {center: [46.098, 9.05], radius: 3.0}
      - {center: [48.654, 7.481], radius: 3.0}
      - {center: [18.4, 26.053], radius: 3.0}
      - {center: [15.843, 27.622], radius: 3.0}
      - {center: [13.286, 29.192], radius: 3.0}
      - {center: [10.73, 30.761], radius: 3.0}
      - {center: [8.173, 32.33], radius: 3.0}
      - {center: [5.616, 33.9], radius: 3.0}
      - {center: [3.06, 35.469], radius: 3.0}
      - {center: [0.503, 37.039], radius: 3.0}
    oracle: {waypoints: [[41.1, 37.359], [43.125, 30.375], [42.625, 28.125], [41.625, 26.625], [39.375, 24.625], [30.875, 24.875], [29.125, 25.625], [27.125, 25.625], [24.875, 24.625], [23.125, 22.625], [22.625, 20.375], [23.66, 8.949]], planned_length: 45.6947, driven_length: 46.0167, optimal_time: 15.3389, step_limit: 93, oracle_steps: 48, min_clearance: 2.2867, buffer: 1.0}
    metrics: {closest_obstacle: 2.5011, average_visibility: 6.1267, dispersion: 3.5217, characteristic_dimension: 5.6367, tortuosity: 1.3707, score: 0.4827}
  - name: offset_walls-easy-047
    dim: 2
    family: offset_walls
    tier: easy
    step_limit: 98
    start: {position: [8.687, 11.788], heading: 0.115}
    target: {center: [41.391, 26.773], radius: 2.0}
    obstacles:
      - {center: [13.919, 28.724], radius: 3.0}
      - {center: [12.669, 31.451], radius: 3.0}
      - {center: [11.42, 34.179], radius: 3.0}
      - {center: [10.17, 36.906], radius: 3.0}
      - {center: [8.92, 39.633], radius: 3.0}
      - {center: [7.671, 42.361], radius: 3.0}
      - {center: [6.421, 45.088], radius: 3.0}
      - {center: [5.171, 47.815], radius: 3.0}
      - {center: [18.71, 18.269], radius: 3.0}
      - {center: [19.96, 15.542], radius: 3.0}
      - {center: [21.209, 12.815], radius: 3.0}
      - {center: [22.459, 10.087], radius: 3.0}
      - {center: [23.709, 7.36], radius: 3.0}
      - {center: [24.958, 4.633], radius: 3.0}
      - {center: [26.208, 1.906], radius: 3.0}
      - {center: [32.024, 21.62], radius: 3.0}
      - {center: [30.774, 24.348], radius: 3.0}
      - {center: [29.525, 27.075], radius: 3.0}
      - {center: [28.275, 29.802], radius: 3.0}
      - {center: [27.025, 32.53], radius: 3.0}
      - {center: [25.776, 35.257], radius: 3.0}
      - {center: [24.526, 37.984], radius: 3.0}
      - {center: [23.276, 40.712], radius: 3.0}
      - {center: [22.026, 43.439], radius: 3.0}
      - {center: [20.777, 46.166], radius: 3.0}
      - {center: [19.527, 48.893], radius: 3.0}
      - {center: [36.815, 11.166], radius: 3.0}
      - {center: [38.064, 8.438], radius: 3.0}
      - {center: [39.314, 5.711], radius: 3.0}
      - {center: [40.564, 2.984], radius: 3.0}
      - {center: [41.814, 0.257], radius: 3.0}
    oracle: {waypoints: [[8.687, 11.788], [14.375, 21.875], [16.875, 23.875], [22.125, 23.625], [28.875, 16.875], [31.625, 15.875], [34.125, 16.375], [35.625, 17.375], [41.375, 23.875], [41.391, 26.773]], planned_length: 48.4384, driven_length: 48.9667, optimal_time: 16.3222, step_limit: 98, oracle_steps: 52, min_clearance: 2.3322, buffer: 1.0}
    metrics: {closest_obstacle: 2.51, average_visibility: 6.2234, dispersion: 3.3333, characteristic_dimension: 5.5108, tortuosity: 1.3465, score: 0.4746}
  - name: offset_walls-easy-048
    dim: 2
    family: offset_walls
    tier: easy
    step_limit: 95
    start: {position: [6.363, 24.654], heading: -0.608}
    target: {center: [40.103, 21.483], radius: 2.0}
    obstacles:
      - {center: [16.825, 36.905], radius: 3.0}
      - {center: [17.105, 39.892], radius: 3.0}
      - {center: [17.386, 42.879], radius: 3.0}
      - {center: [17.667, 45.866], radius: 3.0}
      - {center: [17.948, 48.853], radius: 3.0}
      - {center: [15.748, 25.456], radius: 3.0}
      - {center: [15.468, 22.469], radius: 3.0}
      - {center: [15.187, 19.482], radius: 3.0}
      - {center: [14.906, 16.495], radius: 3.0}
      - {center: [14.626, 13.509], radius: 3.0}
      - {center: [14.345, 10.522], radius: 3.0}
      - {center: [14.064, 7.535], radius: 3.0}
      - {center: [13.783, 4.548], radius: 3.0}
      - {center: [13.503, 1.561], radius: 3.0}
      - {center: [28.955, 21.704], radius: 3.0}
      - {center: [29.236, 24.69], radius: 3.0}
      - {center: [29.517, 27.677], radius: 3.0}
      - {center: [29.797, 30.664], radius: 3.0}
      - {center: [30.078, 33.651], radius: 3.0}
      - {center: [30.359, 36.638], radius: 3.0}
      - {center: [30.64, 39.625], radius: 3.0}
      - {center: [30.92, 42.611], radius: 3.0}
      - {center: [31.201, 45.598], radius: 3.0}
      - {center: [31.482, 48.585], radius: 3.0}
      - {center: [27.879, 10.254], radius: 3.0}
      - {center: [27.598, 7.267], radius: 3.0}
      - {center: [27.318, 4.28], radius: 3.0}
      - {center: [27.037, 1.293], radius: 3.0}
    oracle: {waypoints: [[6.363, 24.654], [12.875, 30.375], [15.625, 31.125], [18.125, 30.625], [19.375, 29.625], [23.375, 25.625], [23.375, 20.375], [24.625, 18.125], [26.375, 16.625], [28.625, 16.125], [30.875, 16.375], [40.103, 21.483]], planned_length: 46.5706, driven_length: 47.1861, optimal_time: 15.7287, step_limit: 95, oracle_steps: 51, min_clearance: 2.0298, buffer: 1.0}
    metrics: {closest_obstacle: 2.502, average_visibility: 6.1316, dispersion: 3.5213, characteristic_dimension: 5.5465, tortuosity: 1.3742, score: 0.4846}
  - name: offset_walls-easy-049
    dim: 2
    family: offset_walls
    tier: easy
    step_limit: 91
    start: {position: [40.21, 20.433], heading: 2.714}
    target: {center: [8.657, 25.465], radius: 2.0}
    obstacles:
      - {center: [32.395, 23.3], radius: 3.0}
      - {center: [31.922, 20.337], radius: 3.0}
      - {center: [31.45, 17.375], radius: 3.0}
      - {center: [30.977, 14.412], radius: 3.0}
      - {center: [30.505, 11.449], radius: 3.0}
      - {center: [30.032, 8.487], radius: 3.0}
      - {center: [29.56, 5.524], radius: 3.0}
      - {center: [29.088, 2.562], radius: 3.0}
      - {center: [34.206, 34.656], radius: 3.0}
      - {center: [34.678, 37.619], radius: 3.0}
      - {center: [35.151, 40.581], radius: 3.0}
      - {center: [35.623, 43.544], radius: 3.0}
      - {center: [36.096, 46.506], radius: 3.0}
      - {center: [36.568, 49.469], radius: 3.0}
      - {center: [16.858, 11.6], radius: 3.0}
      - {center: [16.386, 8.638], radius: 3.0}
      - {center: [15.913, 5.675], radius: 3.0}
      - {center: [15.441, 2.713], radius: 3.0}
      - {center: [18.669, 22.957], radius: 3.0}
      - {center: [19.142, 25.92], radius: 3.0}
      - {center: [19.614, 28.882], radius: 3.0}
      - {center: [20.087, 31.845], radius: 3.0}
      - {center: [20.559, 34.807], radius: 3.0}
      - {center: [21.032, 37.77], radius: 3.0}
      - {center: [21.504, 40.732], radius: 3.0}
      - {center: [21.977, 43.695], radius: 3.0}
      - {center: [22.449, 46.657], radius: 3.0}
      - {center: [22.922, 49.62], radius: 3.0}
    oracle: {waypoints: [[40.21, 20.433], [36.875, 26.625], [35.375, 28.125], [33.125, 28.875], [31.125, 28.875], [29.125, 27.875], [24.375, 22.875], [23.625, 20.125], [21.625, 18.125], [19.375, 17.375], [17.375, 17.375], [15.125, 18.625], [8.657, 25.465]], planned_length: 44.697, driven_length: 45.0415, optimal_time: 15.0138, step_limit: 91, oracle_steps: 47, min_clearance: 2.0975, buffer: 1.0}
    metrics: {closest_obstacle: 2.5071, average_visibility: 6.0879, dispersion: 3.5667, characteristic_dimension: 5.6396, tortuosity: 1.3989, score: 0.4876}
