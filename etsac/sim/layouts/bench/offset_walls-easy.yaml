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
    oracle: {waypoints: [[38.475, 21.776], [6.11, 25.122]], planned_length: 32.5375, driven_length: 31.4966, optimal_time: 10.4989, step_limit: 63, oracle_steps: 32, min_clearance: 4.3196, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 4.4051, average_visibility: 6.7569, dispersion: 3.1364, characteristic_dimension: 9.1228, tortuosity: 1.0, trap_depth: 0.0, score: 0.2237}
  - name: offset_walls-easy-001
    dim: 2
    family: offset_walls
    tier: easy
    step_limit: 65
    start: {position: [5.586, 39.489], heading: -1.461}
    target: {center: [9.791, 5.39], radius: 2.0}
    obstacles:
      - {center: [15.145, 30.917], radius: 3.0}
      - {center: [18.122, 31.284], radius: 3.0}
      - {center: [21.099, 31.652], radius: 3.0}
      - {center: [24.077, 32.019], radius: 3.0}
      - {center: [27.054, 32.386], radius: 3.0}
      - {center: [30.032, 32.753], radius: 3.0}
      - {center: [33.009, 33.12], radius: 3.0}
      - {center: [35.987, 33.488], radius: 3.0}
      - {center: [38.964, 33.855], radius: 3.0}
      - {center: [41.942, 34.222], radius: 3.0}
      - {center: [44.919, 34.589], radius: 3.0}
      - {center: [47.896, 34.956], radius: 3.0}
      - {center: [0.257, 29.081], radius: 3.0}
      - {center: [16.981, 16.03], radius: 3.0}
      - {center: [19.958, 16.397], radius: 3.0}
      - {center: [22.935, 16.764], radius: 3.0}
      - {center: [25.913, 17.132], radius: 3.0}
      - {center: [28.89, 17.499], radius: 3.0}
      - {center: [31.868, 17.866], radius: 3.0}
      - {center: [34.845, 18.233], radius: 3.0}
      - {center: [37.823, 18.6], radius: 3.0}
      - {center: [40.8, 18.968], radius: 3.0}
      - {center: [43.778, 19.335], radius: 3.0}
      - {center: [46.755, 19.702], radius: 3.0}
      - {center: [49.732, 20.069], radius: 3.0}
      - {center: [2.093, 14.194], radius: 3.0}
    oracle: {waypoints: [[5.586, 39.489], [9.791, 5.39]], planned_length: 34.3573, driven_length: 32.4954, optimal_time: 10.8318, step_limit: 65, oracle_steps: 33, min_clearance: 3.573, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.5627, average_visibility: 6.7111, dispersion: 3.1367, characteristic_dimension: 9.1786, tortuosity: 1.0, trap_depth: 0.0, score: 0.2494}
  - name: offset_walls-easy-002
    dim: 2
    family: offset_walls
    tier: easy
    step_limit: 61
    start: {position: [12.044, 37.586], heading: -1.216}
    target: {center: [27.658, 9.83], radius: 2.0}
    obstacles:
      - {center: [22.426, 34.849], radius: 3.0}
      - {center: [25.041, 36.32], radius: 3.0}
      - {center: [27.655, 37.791], radius: 3.0}
      - {center: [30.27, 39.261], radius: 3.0}
      - {center: [32.885, 40.732], radius: 3.0}
      - {center: [35.499, 42.203], radius: 3.0}
      - {center: [38.114, 43.674], radius: 3.0}
      - {center: [40.729, 45.145], radius: 3.0}
      - {center: [43.343, 46.616], radius: 3.0}
      - {center: [45.958, 48.087], radius: 3.0}
      - {center: [48.573, 49.558], radius: 3.0}
      - {center: [9.353, 27.494], radius: 3.0}
      - {center: [6.738, 26.023], radius: 3.0}
      - {center: [4.124, 24.552], radius: 3.0}
      - {center: [1.509, 23.081], radius: 3.0}
      - {center: [29.781, 21.775], radius: 3.0}
      - {center: [32.396, 23.246], radius: 3.0}
      - {center: [35.01, 24.717], radius: 3.0}
      - {center: [37.625, 26.188], radius: 3.0}
      - {center: [40.239, 27.659], radius: 3.0}
      - {center: [42.854, 29.13], radius: 3.0}
      - {center: [45.469, 30.601], radius: 3.0}
      - {center: [48.083, 32.072], radius: 3.0}
      - {center: [16.708, 14.421], radius: 3.0}
      - {center: [14.093, 12.95], radius: 3.0}
      - {center: [11.479, 11.479], radius: 3.0}
      - {center: [8.864, 10.008], radius: 3.0}
      - {center: [6.249, 8.537], radius: 3.0}
      - {center: [3.635, 7.066], radius: 3.0}
      - {center: [1.02, 5.595], radius: 3.0}
    oracle: {waypoints: [[12.044, 37.586], [27.658, 9.83]], planned_length: 31.8464, driven_length: 30.4756, optimal_time: 10.1585, step_limit: 61, oracle_steps: 31, min_clearance: 4.3585, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 4.2931, average_visibility: 6.7507, dispersion: 3.1318, characteristic_dimension: 9.1665, tortuosity: 1.0, trap_depth: 0.0, score: 0.2264}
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
    oracle: {waypoints: [[12.071, 8.661], [23.919, 37.934]], planned_length: 31.5798, driven_length: 30.4962, optimal_time: 10.1654, step_limit: 61, oracle_steps: 31, min_clearance: 4.0891, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 4.0503, average_visibility: 6.7442, dispersion: 3.0938, characteristic_dimension: 9.001, tortuosity: 1.0, trap_depth: 0.0, score: 0.2357}
  - name: offset_walls-easy-004
    dim: 2
    family: offset_walls
    tier: easy
    step_limit: 63
    start: {position: [7.806, 32.724], heading: -0.747}
    target: {center: [36.908, 17.889], radius: 2.0}
    obstacles:
      - {center: [20.752, 35.323], radius: 3.0}
      - {center: [22.115, 37.996], radius: 3.0}
      - {center: [23.477, 40.669], radius: 3.0}
      - {center: [24.839, 43.341], radius: 3.0}
      - {center: [26.202, 46.014], radius: 3.0}
      - {center: [27.564, 48.687], radius: 3.0}
      - {center: [13.94, 21.959], radius: 3.0}
      - {center: [12.578, 19.286], radius: 3.0}
      - {center: [11.215, 16.613], radius: 3.0}
      - {center: [9.853, 13.941], radius: 3.0}
      - {center: [8.49, 11.268], radius: 3.0}
      - {center: [7.128, 8.595], radius: 3.0}
      - {center: [5.766, 5.922], radius: 3.0}
      - {center: [4.403, 3.249], radius: 3.0}
      - {center: [3.041, 0.577], radius: 3.0}
      - {center: [34.116, 28.511], radius: 3.0}
      - {center: [35.479, 31.184], radius: 3.0}
      - {center: [36.841, 33.856], radius: 3.0}
      - {center: [38.203, 36.529], radius: 3.0}
      - {center: [39.566, 39.202], radius: 3.0}
      - {center: [40.928, 41.875], radius: 3.0}
      - {center: [42.291, 44.548], radius: 3.0}
      - {center: [43.653, 47.22], radius: 3.0}
      - {center: [45.016, 49.893], radius: 3.0}
      - {center: [27.304, 15.147], radius: 3.0}
      - {center: [25.942, 12.474], radius: 3.0}
      - {center: [24.579, 9.801], radius: 3.0}
      - {center: [23.217, 7.129], radius: 3.0}
      - {center: [21.854, 4.456], radius: 3.0}
      - {center: [20.492, 1.783], radius: 3.0}
    oracle: {waypoints: [[7.806, 32.724], [36.908, 17.889]], planned_length: 32.665, driven_length: 31.3933, optimal_time: 10.4644, step_limit: 63, oracle_steps: 32, min_clearance: 3.8512, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.8051, average_visibility: 6.74, dispersion: 3.0909, characteristic_dimension: 9.0708, tortuosity: 1.0, trap_depth: 0.0, score: 0.2421}
  - name: offset_walls-easy-005
    dim: 2
    family: offset_walls
    tier: easy
    step_limit: 59
    start: {position: [24.266, 35.822], heading: -1.928}
    target: {center: [25.655, 5.333], radius: 2.0}
    obstacles:
      - {center: [31.065, 30.214], radius: 3.0}
      - {center: [34.062, 30.351], radius: 3.0}
      - {center: [37.059, 30.487], radius: 3.0}
      - {center: [40.056, 30.623], radius: 3.0}
      - {center: [43.053, 30.76], radius: 3.0}
      - {center: [46.049, 30.896], radius: 3.0}
      - {center: [49.046, 31.033], radius: 3.0}
      - {center: [16.081, 29.532], radius: 3.0}
      - {center: [13.084, 29.395], radius: 3.0}
      - {center: [10.087, 29.259], radius: 3.0}
      - {center: [7.09, 29.122], radius: 3.0}
      - {center: [4.093, 28.986], radius: 3.0}
      - {center: [1.096, 28.849], radius: 3.0}
      - {center: [31.747, 15.23], radius: 3.0}
      - {center: [34.744, 15.366], radius: 3.0}
      - {center: [37.741, 15.503], radius: 3.0}
      - {center: [40.738, 15.639], radius: 3.0}
      - {center: [43.735, 15.775], radius: 3.0}
      - {center: [46.732, 15.912], radius: 3.0}
      - {center: [49.729, 16.048], radius: 3.0}
      - {center: [16.763, 14.547], radius: 3.0}
      - {center: [13.766, 14.411], radius: 3.0}
      - {center: [10.769, 14.274], radius: 3.0}
      - {center: [7.772, 14.138], radius: 3.0}
      - {center: [4.775, 14.001], radius: 3.0}
      - {center: [1.778, 13.865], radius: 3.0}
    oracle: {waypoints: [[24.266, 35.822], [25.655, 5.333]], planned_length: 30.5206, driven_length: 29.2576, optimal_time: 9.7525, step_limit: 59, oracle_steps: 30, min_clearance: 3.3812, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.5365, average_visibility: 6.6962, dispersion: 3.2419, characteristic_dimension: 9.0229, tortuosity: 1.0, trap_depth: 0.0, score: 0.2551}
  - name: offset_walls-easy-006
    dim: 2
    family: offset_walls
    tier: easy
    step_limit: 57
    start: {position: [44.862, 7.879], heading: 2.04}
    target: {center: [39.381, 37.432], radius: 2.0}
    obstacles:
      - {center: [35.251, 13.812], radius: 3.0}
      - {center: [32.302, 13.265], radius: 3.0}
      - {center: [29.352, 12.718], radius: 3.0}
      - {center: [26.402, 12.171], radius: 3.0}
      - {center: [23.453, 11.624], radius: 3.0}
      - {center: [20.503, 11.077], radius: 3.0}
      - {center: [17.553, 10.53], radius: 3.0}
      - {center: [14.603, 9.983], radius: 3.0}
      - {center: [11.654, 9.436], radius: 3.0}
      - {center: [8.704, 8.889], radius: 3.0}
      - {center: [5.754, 8.342], radius: 3.0}
      - {center: [2.805, 7.795], radius: 3.0}
      - {center: [50.0, 16.547], radius: 3.0}
      - {center: [33.04, 28.658], radius: 3.0}
      - {center: [30.09, 28.111], radius: 3.0}
      - {center: [27.141, 27.564], radius: 3.0}
      - {center: [24.191, 27.017], radius: 3.0}
      - {center: [21.241, 26.47], radius: 3.0}
      - {center: [18.292, 25.923], radius: 3.0}
      - {center: [15.342, 25.376], radius: 3.0}
      - {center: [12.392, 24.829], radius: 3.0}
      - {center: [9.442, 24.282], radius: 3.0}
      - {center: [6.493, 23.735], radius: 3.0}
      - {center: [3.543, 23.188], radius: 3.0}
      - {center: [0.593, 22.641], radius: 3.0}
      - {center: [47.789, 31.393], radius: 3.0}
    oracle: {waypoints: [[44.862, 7.879], [39.381, 37.432]], planned_length: 30.057, driven_length: 28.3826, optimal_time: 9.4609, step_limit: 57, oracle_steps: 29, min_clearance: 3.4106, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.6335, average_visibility: 6.6879, dispersion: 3.3934, characteristic_dimension: 9.4089, tortuosity: 1.0, trap_depth: 0.0, score: 0.2497}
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
    oracle: {waypoints: [[38.124, 13.079], [8.763, 26.922]], planned_length: 32.4607, driven_length: 31.3258, optimal_time: 10.4419, step_limit: 63, oracle_steps: 32, min_clearance: 3.6039, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.8147, average_visibility: 6.7389, dispersion: 3.0382, characteristic_dimension: 9.0273, tortuosity: 1.0, trap_depth: 0.0, score: 0.2414}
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
    oracle: {waypoints: [[39.626, 40.129], [21.344, 13.065]], planned_length: 32.6602, driven_length: 31.331, optimal_time: 10.4437, step_limit: 63, oracle_steps: 32, min_clearance: 3.6673, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.9474, average_visibility: 6.75, dispersion: 3.0909, characteristic_dimension: 9.4468, tortuosity: 1.0, trap_depth: 0.0, score: 0.2318}
  - name: offset_walls-easy-009
    dim: 2
    family: offset_walls
    tier: easy
    step_limit: 69
    start: {position: [15.854, 11.224], heading: 0.612}
    target: {center: [44.489, 32.858], radius: 2.0}
    obstacles:
      - {center: [18.678, 23.886], radius: 3.0}
      - {center: [16.87, 26.28], radius: 3.0}
      - {center: [15.062, 28.674], radius: 3.0}
      - {center: [13.253, 31.067], radius: 3.0}
      - {center: [11.445, 33.461], radius: 3.0}
      - {center: [9.636, 35.855], radius: 3.0}
      - {center: [7.828, 38.248], radius: 3.0}
      - {center: [6.02, 40.642], radius: 3.0}
      - {center: [4.211, 43.035], radius: 3.0}
      - {center: [2.403, 45.429], radius: 3.0}
      - {center: [0.594, 47.823], radius: 3.0}
      - {center: [27.721, 11.918], radius: 3.0}
      - {center: [29.529, 9.524], radius: 3.0}
      - {center: [31.337, 7.131], radius: 3.0}
      - {center: [33.146, 4.737], radius: 3.0}
      - {center: [34.954, 2.343], radius: 3.0}
      - {center: [30.647, 32.928], radius: 3.0}
      - {center: [28.838, 35.322], radius: 3.0}
      - {center: [27.03, 37.716], radius: 3.0}
      - {center: [25.222, 40.109], radius: 3.0}
      - {center: [23.413, 42.503], radius: 3.0}
      - {center: [21.605, 44.897], radius: 3.0}
      - {center: [19.796, 47.29], radius: 3.0}
      - {center: [17.988, 49.684], radius: 3.0}
      - {center: [39.689, 20.96], radius: 3.0}
      - {center: [41.497, 18.566], radius: 3.0}
      - {center: [43.306, 16.173], radius: 3.0}
      - {center: [45.114, 13.779], radius: 3.0}
      - {center: [46.923, 11.385], radius: 3.0}
      - {center: [48.731, 8.992], radius: 3.0}
    oracle: {waypoints: [[15.854, 11.224], [44.489, 32.858]], planned_length: 35.8886, driven_length: 34.4959, optimal_time: 11.4986, step_limit: 69, oracle_steps: 35, min_clearance: 3.6265, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.5999, average_visibility: 6.7505, dispersion: 2.8966, characteristic_dimension: 9.2255, tortuosity: 1.0, trap_depth: 0.0, score: 0.2417}
  - name: offset_walls-easy-010
    dim: 2
    family: offset_walls
    tier: easy
    step_limit: 69
    start: {position: [23.601, 7.293], heading: 1.792}
    target: {center: [17.351, 42.337], radius: 2.0}
    obstacles:
      - {center: [14.721, 15.432], radius: 3.0}
      - {center: [11.767, 14.905], radius: 3.0}
      - {center: [8.814, 14.378], radius: 3.0}
      - {center: [5.861, 13.851], radius: 3.0}
      - {center: [2.907, 13.325], radius: 3.0}
      - {center: [29.488, 18.065], radius: 3.0}
      - {center: [32.441, 18.592], radius: 3.0}
      - {center: [35.395, 19.119], radius: 3.0}
      - {center: [38.348, 19.646], radius: 3.0}
      - {center: [41.301, 20.172], radius: 3.0}
      - {center: [44.255, 20.699], radius: 3.0}
      - {center: [47.208, 21.226], radius: 3.0}
      - {center: [12.087, 30.199], radius: 3.0}
      - {center: [9.134, 29.672], radius: 3.0}
      - {center: [6.18, 29.145], radius: 3.0}
      - {center: [3.227, 28.618], radius: 3.0}
      - {center: [0.274, 28.092], radius: 3.0}
      - {center: [26.854, 32.832], radius: 3.0}
      - {center: [29.808, 33.359], radius: 3.0}
      - {center: [32.761, 33.886], radius: 3.0}
      - {center: [35.714, 34.413], radius: 3.0}
      - {center: [38.668, 34.939], radius: 3.0}
      - {center: [41.621, 35.466], radius: 3.0}
      - {center: [44.575, 35.993], radius: 3.0}
      - {center: [47.528, 36.52], radius: 3.0}
    oracle: {waypoints: [[23.601, 7.293], [17.351, 42.337]], planned_length: 35.597, driven_length: 34.4961, optimal_time: 11.4987, step_limit: 69, oracle_steps: 35, min_clearance: 4.3475, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 4.3137, average_visibility: 6.775, dispersion: 2.8472, characteristic_dimension: 9.3763, tortuosity: 1.0, trap_depth: 0.0, score: 0.2161}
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
    oracle: {waypoints: [[43.011, 18.131], [12.23, 29.078]], planned_length: 32.6697, driven_length: 31.1914, optimal_time: 10.3971, step_limit: 63, oracle_steps: 32, min_clearance: 4.0271, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.9802, average_visibility: 6.7483, dispersion: 3.1212, characteristic_dimension: 9.03, tortuosity: 1.0, trap_depth: 0.0, score: 0.2378}
  - name: offset_walls-easy-012
    dim: 2
    family: offset_walls
    tier: easy
    step_limit: 57
    start: {position: [29.626, 21.338], heading: 2.302}
    target: {center: [9.494, 43.633], radius: 2.0}
    obstacles:
      - {center: [19.725, 21.923], radius: 3.0}
      - {center: [17.498, 19.912], radius: 3.0}
      - {center: [15.272, 17.902], radius: 3.0}
      - {center: [13.045, 15.891], radius: 3.0}
      - {center: [10.819, 13.881], radius: 3.0}
      - {center: [8.592, 11.87], radius: 3.0}
      - {center: [6.365, 9.859], radius: 3.0}
      - {center: [4.139, 7.849], radius: 3.0}
      - {center: [1.912, 5.838], radius: 3.0}
      - {center: [30.857, 31.976], radius: 3.0}
      - {center: [33.084, 33.987], radius: 3.0}
      - {center: [35.31, 35.997], radius: 3.0}
      - {center: [37.537, 38.008], radius: 3.0}
      - {center: [39.763, 40.019], radius: 3.0}
      - {center: [41.99, 42.029], radius: 3.0}
      - {center: [44.216, 44.04], radius: 3.0}
      - {center: [46.443, 46.05], radius: 3.0}
      - {center: [48.669, 48.061], radius: 3.0}
      - {center: [9.672, 33.056], radius: 3.0}
      - {center: [7.445, 31.045], radius: 3.0}
      - {center: [5.218, 29.034], radius: 3.0}
      - {center: [2.992, 27.024], radius: 3.0}
      - {center: [0.765, 25.013], radius: 3.0}
      - {center: [20.804, 43.109], radius: 3.0}
      - {center: [23.031, 45.119], radius: 3.0}
      - {center: [25.257, 47.13], radius: 3.0}
      - {center: [27.484, 49.141], radius: 3.0}
    oracle: {waypoints: [[29.626, 21.338], [9.494, 43.633]], planned_length: 30.0394, driven_length: 28.4953, optimal_time: 9.4984, step_limit: 57, oracle_steps: 29, min_clearance: 3.9559, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.9565, average_visibility: 6.7247, dispersion: 3.4262, characteristic_dimension: 9.0297, tortuosity: 1.0, trap_depth: 0.0, score: 0.2455}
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
    oracle: {waypoints: [[29.193, 42.78], [19.992, 13.393]], planned_length: 30.7937, driven_length: 29.4481, optimal_time: 9.816, step_limit: 59, oracle_steps: 30, min_clearance: 3.9489, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.8794, average_visibility: 6.7288, dispersion: 3.264, characteristic_dimension: 9.0932, tortuosity: 1.0, trap_depth: 0.0, score: 0.2434}
  - name: offset_walls-easy-014
    dim: 2
    family: offset_walls
    tier: easy
    step_limit: 65
    start: {position: [10.716, 37.923], heading: -0.561}
    target: {center: [43.566, 32.492], radius: 2.0}
    obstacles:
      - {center: [19.807, 43.346], radius: 3.0}
      - {center: [20.296, 46.306], radius: 3.0}
      - {center: [20.786, 49.266], radius: 3.0}
      - {center: [17.36, 28.547], radius: 3.0}
      - {center: [16.871, 25.587], radius: 3.0}
      - {center: [16.382, 22.627], radius: 3.0}
      - {center: [15.893, 19.667], radius: 3.0}
      - {center: [15.403, 16.707], radius: 3.0}
      - {center: [14.914, 13.748], radius: 3.0}
      - {center: [14.425, 10.788], radius: 3.0}
      - {center: [13.935, 7.828], radius: 3.0}
      - {center: [13.446, 4.868], radius: 3.0}
      - {center: [12.957, 1.908], radius: 3.0}
      - {center: [34.606, 40.899], radius: 3.0}
      - {center: [35.095, 43.859], radius: 3.0}
      - {center: [35.585, 46.819], radius: 3.0}
      - {center: [36.074, 49.779], radius: 3.0}
      - {center: [32.16, 26.1], radius: 3.0}
      - {center: [31.67, 23.14], radius: 3.0}
      - {center: [31.181, 20.181], radius: 3.0}
      - {center: [30.692, 17.221], radius: 3.0}
      - {center: [30.202, 14.261], radius: 3.0}
      - {center: [29.713, 11.301], radius: 3.0}
      - {center: [29.224, 8.341], radius: 3.0}
      - {center: [28.734, 5.381], radius: 3.0}
      - {center: [28.245, 2.422], radius: 3.0}
    oracle: {waypoints: [[10.716, 37.923], [43.566, 32.492]], planned_length: 33.2959, driven_length: 32.2649, optimal_time: 10.755, step_limit: 65, oracle_steps: 33, min_clearance: 3.5321, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.833, average_visibility: 6.7499, dispersion: 3.0667, characteristic_dimension: 9.3209, tortuosity: 1.0, trap_depth: 0.0, score: 0.2367}
  - name: offset_walls-easy-015
    dim: 2
    family: offset_walls
    tier: easy
    step_limit: 67
    start: {position: [24.688, 10.538], heading: 1.73}
    target: {center: [19.488, 44.967], radius: 2.0}
    obstacles:
      - {center: [16.47, 19.703], radius: 3.0}
      - {center: [13.503, 19.255], radius: 3.0}
      - {center: [10.537, 18.807], radius: 3.0}
      - {center: [7.571, 18.359], radius: 3.0}
      - {center: [4.604, 17.911], radius: 3.0}
      - {center: [1.638, 17.463], radius: 3.0}
      - {center: [31.302, 21.943], radius: 3.0}
      - {center: [34.268, 22.391], radius: 3.0}
      - {center: [37.234, 22.839], radius: 3.0}
      - {center: [40.201, 23.287], radius: 3.0}
      - {center: [43.167, 23.735], radius: 3.0}
      - {center: [46.133, 24.184], radius: 3.0}
      - {center: [49.1, 24.632], radius: 3.0}
      - {center: [14.23, 34.535], radius: 3.0}
      - {center: [11.263, 34.087], radius: 3.0}
      - {center: [8.297, 33.639], radius: 3.0}
      - {center: [5.33, 33.191], radius: 3.0}
      - {center: [2.364, 32.743], radius: 3.0}
      - {center: [29.061, 36.775], radius: 3.0}
      - {center: [32.028, 37.223], radius: 3.0}
      - {center: [34.994, 37.671], radius: 3.0}
      - {center: [37.96, 38.119], radius: 3.0}
      - {center: [40.927, 38.567], radius: 3.0}
      - {center: [43.893, 39.015], radius: 3.0}
      - {center: [46.859, 39.463], radius: 3.0}
      - {center: [49.826, 39.911], radius: 3.0}
    oracle: {waypoints: [[24.688, 10.538], [19.488, 44.967]], planned_length: 34.8195, driven_length: 33.4954, optimal_time: 11.1651, step_limit: 67, oracle_steps: 34, min_clearance: 3.7645, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.7574, average_visibility: 6.7482, dispersion: 2.9929, characteristic_dimension: 9.2653, tortuosity: 1.0, trap_depth: 0.0, score: 0.2383}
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
    oracle: {waypoints: [[35.727, 8.432], [36.254, 44.053]], planned_length: 35.6249, driven_length: 34.2888, optimal_time: 11.4296, step_limit: 69, oracle_steps: 35, min_clearance: 4.2072, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 4.3629, average_visibility: 6.7792, dispersion: 2.9722, characteristic_dimension: 9.0049, tortuosity: 1.0, trap_depth: 0.0, score: 0.2228}
  - name: offset_walls-easy-017
    dim: 2
    family: offset_walls
    tier: easy
    step_limit: 67
    start: {position: [23.372, 40.694], heading: -1.292}
    target: {center: [30.836, 6.893], radius: 2.0}
    obstacles:
      - {center: [32.45, 33.449], radius: 3.0}
      - {center: [35.38, 34.096], radius: 3.0}
      - {center: [38.309, 34.743], radius: 3.0}
      - {center: [41.239, 35.39], radius: 3.0}
      - {center: [44.168, 36.037], radius: 3.0}
      - {center: [47.098, 36.684], radius: 3.0}
      - {center: [17.803, 30.214], radius: 3.0}
      - {center: [14.874, 29.568], radius: 3.0}
      - {center: [11.945, 28.921], radius: 3.0}
      - {center: [9.015, 28.274], radius: 3.0}
      - {center: [6.086, 27.627], radius: 3.0}
      - {center: [3.156, 26.98], radius: 3.0}
      - {center: [0.227, 26.333], radius: 3.0}
      - {center: [35.685, 18.802], radius: 3.0}
      - {center: [38.615, 19.449], radius: 3.0}
      - {center: [41.544, 20.096], radius: 3.0}
      - {center: [44.473, 20.743], radius: 3.0}
      - {center: [47.403, 21.39], radius: 3.0}
      - {center: [21.038, 15.567], radius: 3.0}
      - {center: [18.109, 14.92], radius: 3.0}
      - {center: [15.179, 14.274], radius: 3.0}
      - {center: [12.25, 13.627], radius: 3.0}
      - {center: [9.32, 12.98], radius: 3.0}
      - {center: [6.391, 12.333], radius: 3.0}
      - {center: [3.462, 11.686], radius: 3.0}
      - {center: [0.532, 11.039], radius: 3.0}
    oracle: {waypoints: [[23.372, 40.694], [30.836, 6.893]], planned_length: 34.6153, driven_length: 33.4965, optimal_time: 11.1655, step_limit: 67, oracle_steps: 34, min_clearance: 4.3466, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 4.3025, average_visibility: 6.7684, dispersion: 2.9429, characteristic_dimension: 9.371, tortuosity: 1.0, trap_depth: 0.0, score: 0.2187}
  - name: offset_walls-easy-018
    dim: 2
    family: offset_walls
    tier: easy
    step_limit: 59
    start: {position: [5.663, 12.664], heading: 1.681}
    target: {center: [6.768, 43.21], radius: 2.0}
    obstacles:
      - {center: [0.0, 20.859], radius: 3.0}
      - {center: [14.99, 20.317], radius: 3.0}
      - {center: [17.988, 20.208], radius: 3.0}
      - {center: [20.986, 20.1], radius: 3.0}
      - {center: [23.984, 19.991], radius: 3.0}
      - {center: [26.982, 19.883], radius: 3.0}
      - {center: [29.98, 19.775], radius: 3.0}
      - {center: [32.978, 19.666], radius: 3.0}
      - {center: [35.976, 19.558], radius: 3.0}
      - {center: [38.975, 19.449], radius: 3.0}
      - {center: [41.973, 19.341], radius: 3.0}
      - {center: [44.971, 19.232], radius: 3.0}
      - {center: [47.969, 19.124], radius: 3.0}
      - {center: [0.0, 35.869], radius: 3.0}
      - {center: [14.99, 35.327], radius: 3.0}
      - {center: [17.988, 35.218], radius: 3.0}
      - {center: [20.986, 35.11], radius: 3.0}
      - {center: [23.984, 35.001], radius: 3.0}
      - {center: [26.982, 34.893], radius: 3.0}
      - {center: [29.98, 34.784], radius: 3.0}
      - {center: [32.978, 34.676], radius: 3.0}
      - {center: [35.976, 34.567], radius: 3.0}
      - {center: [38.975, 34.459], radius: 3.0}
      - {center: [41.973, 34.351], radius: 3.0}
      - {center: [44.971, 34.242], radius: 3.0}
      - {center: [47.969, 34.134], radius: 3.0}
    oracle: {waypoints: [[5.663, 12.664], [6.768, 43.21]], planned_length: 30.566, driven_length: 29.4808, optimal_time: 9.8269, step_limit: 59, oracle_steps: 30, min_clearance: 3.0621, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.9556, average_visibility: 6.6184, dispersion: 3.2903, characteristic_dimension: 9.0147, tortuosity: 1.0, trap_depth: 0.0, score: 0.2757}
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
    oracle: {waypoints: [[40.603, 19.782], [5.62, 23.251]], planned_length: 35.1546, driven_length: 34.0657, optimal_time: 11.3552, step_limit: 69, oracle_steps: 35, min_clearance: 4.3703, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 4.3515, average_visibility: 6.7722, dispersion: 2.9296, characteristic_dimension: 9.1132, tortuosity: 1.0, trap_depth: 0.0, score: 0.2208}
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
    oracle: {waypoints: [[25.33, 39.412], [27.85, 9.048]], planned_length: 30.4684, driven_length: 28.4964, optimal_time: 9.4988, step_limit: 57, oracle_steps: 29, min_clearance: 3.9611, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 4.0019, average_visibility: 6.7326, dispersion: 3.2846, characteristic_dimension: 9.0779, tortuosity: 1.0, trap_depth: 0.0, score: 0.2402}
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
    oracle: {waypoints: [[6.188, 8.705], [39.123, 12.194]], planned_length: 33.1193, driven_length: 31.4004, optimal_time: 10.4668, step_limit: 63, oracle_steps: 32, min_clearance: 4.4016, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 4.375, average_visibility: 6.7606, dispersion: 3.0746, characteristic_dimension: 9.1297, tortuosity: 1.0, trap_depth: 0.0, score: 0.2231}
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
    oracle: {waypoints: [[44.469, 9.225], [13.583, 15.593]], planned_length: 31.5356, driven_length: 30.4939, optimal_time: 10.1646, step_limit: 61, oracle_steps: 31, min_clearance: 4.323, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 4.4629, average_visibility: 6.7416, dispersion: 3.3125, characteristic_dimension: 9.4378, tortuosity: 1.0, trap_depth: 0.0, score: 0.2212}
  - name: offset_walls-easy-023
    dim: 2
    family: offset_walls
    tier: easy
    step_limit: 61
    start: {position: [34.38, 30.168], heading: -2.556}
    target: {center: [14.935, 5.358], radius: 2.0}
    obstacles:
      - {center: [36.15, 20.158], radius: 3.0}
      - {center: [38.511, 18.307], radius: 3.0}
      - {center: [40.873, 16.457], radius: 3.0}
      - {center: [43.234, 14.606], radius: 3.0}
      - {center: [45.595, 12.755], radius: 3.0}
      - {center: [47.956, 10.905], radius: 3.0}
      - {center: [24.344, 29.411], radius: 3.0}
      - {center: [21.983, 31.262], radius: 3.0}
      - {center: [19.622, 33.112], radius: 3.0}
      - {center: [17.261, 34.963], radius: 3.0}
      - {center: [14.9, 36.814], radius: 3.0}
      - {center: [12.539, 38.664], radius: 3.0}
      - {center: [10.177, 40.515], radius: 3.0}
      - {center: [7.816, 42.366], radius: 3.0}
      - {center: [5.455, 44.216], radius: 3.0}
      - {center: [3.094, 46.067], radius: 3.0}
      - {center: [0.733, 47.918], radius: 3.0}
      - {center: [26.897, 8.352], radius: 3.0}
      - {center: [29.258, 6.501], radius: 3.0}
      - {center: [31.619, 4.651], radius: 3.0}
      - {center: [33.981, 2.8], radius: 3.0}
      - {center: [36.342, 0.95], radius: 3.0}
      - {center: [15.091, 17.605], radius: 3.0}
      - {center: [12.73, 19.456], radius: 3.0}
      - {center: [10.369, 21.307], radius: 3.0}
      - {center: [8.008, 23.157], radius: 3.0}
      - {center: [5.647, 25.008], radius: 3.0}
      - {center: [3.285, 26.859], radius: 3.0}
      - {center: [0.924, 28.709], radius: 3.0}
    oracle: {waypoints: [[34.38, 30.168], [14.935, 5.358]], planned_length: 31.5221, driven_length: 30.3501, optimal_time: 10.1167, step_limit: 61, oracle_steps: 31, min_clearance: 4.372, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 4.4322, average_visibility: 6.7415, dispersion: 3.3281, characteristic_dimension: 9.1705, tortuosity: 1.0, trap_depth: 0.0, score: 0.2265}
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
    oracle: {waypoints: [[6.387, 18.08], [38.392, 7.71]], planned_length: 33.6431, driven_length: 32.3284, optimal_time: 10.7761, step_limit: 65, oracle_steps: 33, min_clearance: 4.1404, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 4.4215, average_visibility: 6.767, dispersion: 3.0294, characteristic_dimension: 9.0736, tortuosity: 1.0, trap_depth: 0.0, score: 0.2214}
  - name: offset_walls-easy-025
    dim: 2
    family: offset_walls
    tier: easy
    step_limit: 61
    start: {position: [23.711, 12.069], heading: 0.881}
    target: {center: [36.443, 41.221], radius: 2.0}
    obstacles:
      - {center: [20.106, 21.012], radius: 3.0}
      - {center: [17.357, 22.212], radius: 3.0}
      - {center: [14.608, 23.413], radius: 3.0}
      - {center: [11.859, 24.614], radius: 3.0}
      - {center: [9.11, 25.815], radius: 3.0}
      - {center: [6.36, 27.015], radius: 3.0}
      - {center: [3.611, 28.216], radius: 3.0}
      - {center: [0.862, 29.417], radius: 3.0}
      - {center: [33.853, 15.008], radius: 3.0}
      - {center: [36.602, 13.807], radius: 3.0}
      - {center: [39.351, 12.606], radius: 3.0}
      - {center: [42.1, 11.406], radius: 3.0}
      - {center: [44.849, 10.205], radius: 3.0}
      - {center: [47.599, 9.004], radius: 3.0}
      - {center: [26.11, 34.758], radius: 3.0}
      - {center: [23.361, 35.959], radius: 3.0}
      - {center: [20.612, 37.159], radius: 3.0}
      - {center: [17.863, 38.36], radius: 3.0}
      - {center: [15.113, 39.561], radius: 3.0}
      - {center: [12.364, 40.762], radius: 3.0}
      - {center: [9.615, 41.962], radius: 3.0}
      - {center: [6.866, 43.163], radius: 3.0}
      - {center: [4.117, 44.364], radius: 3.0}
      - {center: [1.367, 45.565], radius: 3.0}
      - {center: [39.856, 28.754], radius: 3.0}
      - {center: [42.606, 27.553], radius: 3.0}
      - {center: [45.355, 26.352], radius: 3.0}
      - {center: [48.104, 25.152], radius: 3.0}
    oracle: {waypoints: [[23.711, 12.069], [36.443, 41.221]], planned_length: 31.8111, driven_length: 30.3907, optimal_time: 10.1302, step_limit: 61, oracle_steps: 31, min_clearance: 3.723, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.8831, average_visibility: 6.7365, dispersion: 3.0853, characteristic_dimension: 9.0053, tortuosity: 1.0, trap_depth: 0.0, score: 0.2407}
  - name: offset_walls-easy-026
    dim: 2
    family: offset_walls
    tier: easy
    step_limit: 65
    start: {position: [36.401, 15.135], heading: 2.727}
    target: {center: [10.552, 37.389], radius: 2.0}
    obstacles:
      - {center: [23.595, 16.844], radius: 3.0}
      - {center: [21.637, 14.571], radius: 3.0}
      - {center: [19.68, 12.297], radius: 3.0}
      - {center: [17.723, 10.024], radius: 3.0}
      - {center: [15.765, 7.75], radius: 3.0}
      - {center: [13.808, 5.477], radius: 3.0}
      - {center: [11.851, 3.203], radius: 3.0}
      - {center: [9.894, 0.929], radius: 3.0}
      - {center: [33.381, 28.212], radius: 3.0}
      - {center: [35.338, 30.486], radius: 3.0}
      - {center: [37.296, 32.759], radius: 3.0}
      - {center: [39.253, 35.033], radius: 3.0}
      - {center: [41.21, 37.306], radius: 3.0}
      - {center: [43.167, 39.58], radius: 3.0}
      - {center: [45.125, 41.853], radius: 3.0}
      - {center: [47.082, 44.127], radius: 3.0}
      - {center: [49.039, 46.4], radius: 3.0}
      - {center: [12.227, 26.631], radius: 3.0}
      - {center: [10.27, 24.357], radius: 3.0}
      - {center: [8.312, 22.084], radius: 3.0}
      - {center: [6.355, 19.81], radius: 3.0}
      - {center: [4.398, 17.536], radius: 3.0}
      - {center: [2.44, 15.263], radius: 3.0}
      - {center: [0.483, 12.989], radius: 3.0}
      - {center: [22.013, 37.998], radius: 3.0}
      - {center: [23.971, 40.272], radius: 3.0}
      - {center: [25.928, 42.546], radius: 3.0}
      - {center: [27.885, 44.819], radius: 3.0}
      - {center: [29.842, 47.093], radius: 3.0}
      - {center: [31.8, 49.366], radius: 3.0}
    oracle: {waypoints: [[36.401, 15.135], [10.552, 37.389]], planned_length: 34.1088, driven_length: 32.3742, optimal_time: 10.7914, step_limit: 65, oracle_steps: 33, min_clearance: 4.0766, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 4.0604, average_visibility: 6.7626, dispersion: 2.9855, characteristic_dimension: 9.063, tortuosity: 1.0, trap_depth: 0.0, score: 0.2317}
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
    oracle: {waypoints: [[43.575, 29.073], [13.811, 44.495]], planned_length: 33.5221, driven_length: 32.343, optimal_time: 10.781, step_limit: 65, oracle_steps: 33, min_clearance: 3.7559, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.6873, average_visibility: 6.7311, dispersion: 3.1912, characteristic_dimension: 9.084, tortuosity: 1.0, trap_depth: 0.0, score: 0.2478}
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
    oracle: {waypoints: [[42.569, 28.246], [8.825, 19.298]], planned_length: 34.9102, driven_length: 33.2562, optimal_time: 11.0854, step_limit: 67, oracle_steps: 34, min_clearance: 3.926, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.9334, average_visibility: 6.7638, dispersion: 2.8936, characteristic_dimension: 9.2085, tortuosity: 1.0, trap_depth: 0.0, score: 0.2314}
  - name: offset_walls-easy-029
    dim: 2
    family: offset_walls
    tier: easy
    step_limit: 61
    start: {position: [43.58, 30.659], heading: 3.011}
    target: {center: [14.314, 42.899], radius: 2.0}
    obstacles:
      - {center: [32.02, 27.288], radius: 3.0}
      - {center: [30.862, 24.521], radius: 3.0}
      - {center: [29.705, 21.753], radius: 3.0}
      - {center: [28.547, 18.985], radius: 3.0}
      - {center: [27.389, 16.218], radius: 3.0}
      - {center: [26.232, 13.45], radius: 3.0}
      - {center: [25.074, 10.682], radius: 3.0}
      - {center: [23.917, 7.915], radius: 3.0}
      - {center: [22.759, 5.147], radius: 3.0}
      - {center: [21.602, 2.379], radius: 3.0}
      - {center: [37.808, 41.127], radius: 3.0}
      - {center: [38.965, 43.894], radius: 3.0}
      - {center: [40.123, 46.662], radius: 3.0}
      - {center: [41.28, 49.43], radius: 3.0}
      - {center: [18.181, 33.076], radius: 3.0}
      - {center: [17.024, 30.309], radius: 3.0}
      - {center: [15.866, 27.541], radius: 3.0}
      - {center: [14.709, 24.773], radius: 3.0}
      - {center: [13.551, 22.006], radius: 3.0}
      - {center: [12.393, 19.238], radius: 3.0}
      - {center: [11.236, 16.47], radius: 3.0}
      - {center: [10.078, 13.703], radius: 3.0}
      - {center: [8.921, 10.935], radius: 3.0}
      - {center: [7.763, 8.167], radius: 3.0}
      - {center: [6.606, 5.399], radius: 3.0}
      - {center: [5.448, 2.632], radius: 3.0}
      - {center: [23.969, 46.915], radius: 3.0}
      - {center: [25.127, 49.682], radius: 3.0}
    oracle: {waypoints: [[43.58, 30.659], [14.314, 42.899]], planned_length: 31.7225, driven_length: 30.4017, optimal_time: 10.1339, step_limit: 61, oracle_steps: 31, min_clearance: 4.1775, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 4.4312, average_visibility: 6.7539, dispersion: 3.3438, characteristic_dimension: 9.0051, tortuosity: 1.0, trap_depth: 0.0, score: 0.229}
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
    oracle: {waypoints: [[39.687, 5.828], [12.326, 24.401]], planned_length: 33.0693, driven_length: 32.1893, optimal_time: 10.7298, step_limit: 65, oracle_steps: 33, min_clearance: 3.6769, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.5343, average_visibility: 6.7285, dispersion: 3.1343, characteristic_dimension: 9.4371, tortuosity: 1.0, trap_depth: 0.0, score: 0.2459}
  - name: offset_walls-easy-031
    dim: 2
    family: offset_walls
    tier: easy
    step_limit: 69
    start: {position: [11.144, 17.329], heading: 0.379}
    target: {center: [41.408, 36.186], radius: 2.0}
    obstacles:
      - {center: [17.154, 30.099], radius: 3.0}
      - {center: [15.567, 32.645], radius: 3.0}
      - {center: [13.981, 35.191], radius: 3.0}
      - {center: [12.394, 37.738], radius: 3.0}
      - {center: [10.808, 40.284], radius: 3.0}
      - {center: [9.221, 42.83], radius: 3.0}
      - {center: [7.635, 45.376], radius: 3.0}
      - {center: [6.048, 47.922], radius: 3.0}
      - {center: [25.086, 17.368], radius: 3.0}
      - {center: [26.673, 14.822], radius: 3.0}
      - {center: [28.259, 12.276], radius: 3.0}
      - {center: [29.846, 9.73], radius: 3.0}
      - {center: [31.432, 7.183], radius: 3.0}
      - {center: [33.019, 4.637], radius: 3.0}
      - {center: [34.605, 2.091], radius: 3.0}
      - {center: [29.885, 38.032], radius: 3.0}
      - {center: [28.298, 40.578], radius: 3.0}
      - {center: [26.712, 43.124], radius: 3.0}
      - {center: [25.125, 45.67], radius: 3.0}
      - {center: [23.539, 48.216], radius: 3.0}
      - {center: [37.817, 25.301], radius: 3.0}
      - {center: [39.404, 22.754], radius: 3.0}
      - {center: [40.99, 20.208], radius: 3.0}
      - {center: [42.577, 17.662], radius: 3.0}
      - {center: [44.163, 15.116], radius: 3.0}
      - {center: [45.75, 12.57], radius: 3.0}
      - {center: [47.336, 10.024], radius: 3.0}
      - {center: [48.923, 7.477], radius: 3.0}
    oracle: {waypoints: [[11.144, 17.329], [41.408, 36.186]], planned_length: 35.658, driven_length: 34.4648, optimal_time: 11.4883, step_limit: 69, oracle_steps: 35, min_clearance: 4.347, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 4.3398, average_visibility: 6.7754, dispersion: 2.8472, characteristic_dimension: 9.3277, tortuosity: 1.0, trap_depth: 0.0, score: 0.2161}
  - name: offset_walls-easy-032
    dim: 2
    family: offset_walls
    tier: easy
    step_limit: 57
    start: {position: [12.507, 13.724], heading: 1.228}
    target: {center: [19.594, 43.132], radius: 2.0}
    obstacles:
      - {center: [6.78, 21.08], radius: 3.0}
      - {center: [3.863, 21.783], radius: 3.0}
      - {center: [0.947, 22.486], radius: 3.0}
      - {center: [21.363, 17.566], radius: 3.0}
      - {center: [24.279, 16.864], radius: 3.0}
      - {center: [27.196, 16.161], radius: 3.0}
      - {center: [30.112, 15.458], radius: 3.0}
      - {center: [33.029, 14.755], radius: 3.0}
      - {center: [35.945, 14.053], radius: 3.0}
      - {center: [38.862, 13.35], radius: 3.0}
      - {center: [41.778, 12.647], radius: 3.0}
      - {center: [44.695, 11.944], radius: 3.0}
      - {center: [47.611, 11.242], radius: 3.0}
      - {center: [10.294, 35.663], radius: 3.0}
      - {center: [7.377, 36.366], radius: 3.0}
      - {center: [4.461, 37.069], radius: 3.0}
      - {center: [1.544, 37.771], radius: 3.0}
      - {center: [24.876, 32.149], radius: 3.0}
      - {center: [27.793, 31.446], radius: 3.0}
      - {center: [30.709, 30.744], radius: 3.0}
      - {center: [33.626, 30.041], radius: 3.0}
      - {center: [36.543, 29.338], radius: 3.0}
      - {center: [39.459, 28.635], radius: 3.0}
      - {center: [42.376, 27.932], radius: 3.0}
      - {center: [45.292, 27.23], radius: 3.0}
      - {center: [48.209, 26.527], radius: 3.0}
    oracle: {waypoints: [[12.507, 13.724], [19.594, 43.132]], planned_length: 30.2499, driven_length: 28.4966, optimal_time: 9.4989, step_limit: 57, oracle_steps: 29, min_clearance: 4.2834, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 4.2912, average_visibility: 6.7362, dispersion: 3.2951, characteristic_dimension: 9.2928, tortuosity: 1.0, trap_depth: 0.0, score: 0.2283}
  - name: offset_walls-easy-033
    dim: 2
    family: offset_walls
    tier: easy
    step_limit: 67
    start: {position: [22.837, 44.537], heading: -0.755}
    target: {center: [32.831, 11.621], radius: 2.0}
    obstacles:
      - {center: [31.534, 38.345], radius: 3.0}
      - {center: [34.405, 39.216], radius: 3.0}
      - {center: [37.275, 40.088], radius: 3.0}
      - {center: [40.146, 40.959], radius: 3.0}
      - {center: [43.017, 41.831], radius: 3.0}
      - {center: [45.887, 42.702], radius: 3.0}
      - {center: [48.758, 43.574], radius: 3.0}
      - {center: [17.181, 33.987], radius: 3.0}
      - {center: [14.311, 33.115], radius: 3.0}
      - {center: [11.44, 32.244], radius: 3.0}
      - {center: [8.569, 31.372], radius: 3.0}
      - {center: [5.699, 30.501], radius: 3.0}
      - {center: [2.828, 29.629], radius: 3.0}
      - {center: [35.892, 23.992], radius: 3.0}
      - {center: [38.763, 24.863], radius: 3.0}
      - {center: [41.633, 25.735], radius: 3.0}
      - {center: [44.504, 26.606], radius: 3.0}
      - {center: [47.374, 27.478], radius: 3.0}
      - {center: [21.539, 19.634], radius: 3.0}
      - {center: [18.668, 18.762], radius: 3.0}
      - {center: [15.798, 17.891], radius: 3.0}
      - {center: [12.927, 17.019], radius: 3.0}
      - {center: [10.056, 16.148], radius: 3.0}
      - {center: [7.186, 15.276], radius: 3.0}
      - {center: [4.315, 14.405], radius: 3.0}
      - {center: [1.445, 13.533], radius: 3.0}
    oracle: {waypoints: [[22.837, 44.537], [32.831, 11.621]], planned_length: 34.3998, driven_length: 33.0592, optimal_time: 11.0197, step_limit: 67, oracle_steps: 34, min_clearance: 3.6154, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.523, average_visibility: 6.7328, dispersion: 2.9209, characteristic_dimension: 9.1122, tortuosity: 1.0, trap_depth: 0.0, score: 0.2466}
  - name: offset_walls-easy-034
    dim: 2
    family: offset_walls
    tier: easy
    step_limit: 61
    start: {position: [5.478, 18.93], heading: 0.364}
    target: {center: [35.787, 29.008], radius: 2.0}
    obstacles:
      - {center: [11.037, 28.298], radius: 3.0}
      - {center: [10.09, 31.144], radius: 3.0}
      - {center: [9.143, 33.991], radius: 3.0}
      - {center: [8.197, 36.838], radius: 3.0}
      - {center: [7.25, 39.685], radius: 3.0}
      - {center: [6.304, 42.531], radius: 3.0}
      - {center: [5.357, 45.378], radius: 3.0}
      - {center: [4.41, 48.225], radius: 3.0}
      - {center: [15.77, 14.064], radius: 3.0}
      - {center: [16.716, 11.217], radius: 3.0}
      - {center: [17.663, 8.371], radius: 3.0}
      - {center: [18.61, 5.524], radius: 3.0}
      - {center: [19.556, 2.677], radius: 3.0}
      - {center: [25.27, 33.031], radius: 3.0}
      - {center: [24.324, 35.877], radius: 3.0}
      - {center: [23.377, 38.724], radius: 3.0}
      - {center: [22.431, 41.571], radius: 3.0}
      - {center: [21.484, 44.418], radius: 3.0}
      - {center: [20.537, 47.264], radius: 3.0}
      - {center: [30.003, 18.797], radius: 3.0}
      - {center: [30.95, 15.95], radius: 3.0}
      - {center: [31.897, 13.104], radius: 3.0}
      - {center: [32.843, 10.257], radius: 3.0}
      - {center: [33.79, 7.41], radius: 3.0}
      - {center: [34.736, 4.563], radius: 3.0}
      - {center: [35.683, 1.717], radius: 3.0}
    oracle: {waypoints: [[5.478, 18.93], [35.787, 29.008]], planned_length: 31.9406, driven_length: 30.496, optimal_time: 10.1653, step_limit: 61, oracle_steps: 31, min_clearance: 4.1617, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 4.1355, average_visibility: 6.7431, dispersion: 3.2713, characteristic_dimension: 9.0587, tortuosity: 1.0, trap_depth: 0.0, score: 0.2359}
  - name: offset_walls-easy-035
    dim: 2
    family: offset_walls
    tier: easy
    step_limit: 67
    start: {position: [12.089, 8.018], heading: 0.111}
    target: {center: [43.668, 23.502], radius: 2.0}
    obstacles:
      - {center: [19.78, 19.136], radius: 3.0}
      - {center: [18.459, 21.83], radius: 3.0}
      - {center: [17.139, 24.524], radius: 3.0}
      - {center: [15.818, 27.217], radius: 3.0}
      - {center: [14.497, 29.911], radius: 3.0}
      - {center: [13.177, 32.605], radius: 3.0}
      - {center: [11.856, 35.298], radius: 3.0}
      - {center: [10.535, 37.992], radius: 3.0}
      - {center: [9.214, 40.686], radius: 3.0}
      - {center: [7.894, 43.379], radius: 3.0}
      - {center: [6.573, 46.073], radius: 3.0}
      - {center: [5.252, 48.766], radius: 3.0}
      - {center: [26.384, 5.668], radius: 3.0}
      - {center: [27.704, 2.975], radius: 3.0}
      - {center: [29.025, 0.281], radius: 3.0}
      - {center: [33.248, 25.74], radius: 3.0}
      - {center: [31.928, 28.434], radius: 3.0}
      - {center: [30.607, 31.127], radius: 3.0}
      - {center: [29.286, 33.821], radius: 3.0}
      - {center: [27.965, 36.515], radius: 3.0}
      - {center: [26.645, 39.208], radius: 3.0}
      - {center: [25.324, 41.902], radius: 3.0}
      - {center: [24.003, 44.596], radius: 3.0}
      - {center: [22.683, 47.289], radius: 3.0}
      - {center: [21.362, 49.983], radius: 3.0}
      - {center: [39.852, 12.272], radius: 3.0}
      - {center: [41.173, 9.578], radius: 3.0}
      - {center: [42.493, 6.885], radius: 3.0}
      - {center: [43.814, 4.191], radius: 3.0}
      - {center: [45.135, 1.497], radius: 3.0}
    oracle: {waypoints: [[12.089, 8.018], [43.668, 23.502]], planned_length: 35.1708, driven_length: 33.3241, optimal_time: 11.108, step_limit: 67, oracle_steps: 34, min_clearance: 3.5099, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.597, average_visibility: 6.745, dispersion: 2.831, characteristic_dimension: 9.0476, tortuosity: 1.0, trap_depth: 0.0, score: 0.2432}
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
    oracle: {waypoints: [[10.445, 7.639], [13.917, 39.167]], planned_length: 31.7186, driven_length: 30.4339, optimal_time: 10.1446, step_limit: 61, oracle_steps: 31, min_clearance: 4.1412, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 4.0246, average_visibility: 6.7433, dispersion: 3.2188, characteristic_dimension: 9.1436, tortuosity: 1.0, trap_depth: 0.0, score: 0.2369}
  - name: offset_walls-easy-037
    dim: 2
    family: offset_walls
    tier: easy
    step_limit: 59
    start: {position: [25.563, 5.099], heading: 1.502}
    target: {center: [17.284, 34.339], radius: 2.0}
    obstacles:
      - {center: [15.718, 9.035], radius: 3.0}
      - {center: [12.831, 8.218], radius: 3.0}
      - {center: [9.945, 7.4], radius: 3.0}
      - {center: [7.058, 6.583], radius: 3.0}
      - {center: [4.172, 5.766], radius: 3.0}
      - {center: [1.285, 4.948], radius: 3.0}
      - {center: [30.151, 13.122], radius: 3.0}
      - {center: [33.037, 13.939], radius: 3.0}
      - {center: [35.924, 14.756], radius: 3.0}
      - {center: [38.81, 15.574], radius: 3.0}
      - {center: [41.697, 16.391], radius: 3.0}
      - {center: [44.583, 17.208], radius: 3.0}
      - {center: [47.47, 18.026], radius: 3.0}
      - {center: [11.631, 23.468], radius: 3.0}
      - {center: [8.745, 22.65], radius: 3.0}
      - {center: [5.858, 21.833], radius: 3.0}
      - {center: [2.972, 21.016], radius: 3.0}
      - {center: [0.085, 20.198], radius: 3.0}
      - {center: [26.064, 27.554], radius: 3.0}
      - {center: [28.95, 28.372], radius: 3.0}
      - {center: [31.837, 29.189], radius: 3.0}
      - {center: [34.723, 30.006], radius: 3.0}
      - {center: [37.61, 30.824], radius: 3.0}
      - {center: [40.496, 31.641], radius: 3.0}
      - {center: [43.383, 32.458], radius: 3.0}
      - {center: [46.269, 33.276], radius: 3.0}
      - {center: [49.156, 34.093], radius: 3.0}
    oracle: {waypoints: [[25.563, 5.099], [17.284, 34.339]], planned_length: 30.3895, driven_length: 29.3239, optimal_time: 9.7746, step_limit: 59, oracle_steps: 30, min_clearance: 3.6516, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.5996, average_visibility: 6.7018, dispersion: 3.3333, characteristic_dimension: 9.1618, tortuosity: 1.0, trap_depth: 0.0, score: 0.2529}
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
    oracle: {waypoints: [[26.333, 14.707], [9.861, 43.794]], planned_length: 33.4272, driven_length: 32.4145, optimal_time: 10.8048, step_limit: 65, oracle_steps: 33, min_clearance: 3.9031, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 4.1075, average_visibility: 6.7573, dispersion: 3.0815, characteristic_dimension: 9.1761, tortuosity: 1.0, trap_depth: 0.0, score: 0.2307}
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
    oracle: {waypoints: [[11.38, 42.708], [43.098, 31.656]], planned_length: 33.5884, driven_length: 32.489, optimal_time: 10.8297, step_limit: 65, oracle_steps: 33, min_clearance: 3.5879, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.7325, average_visibility: 6.7421, dispersion: 2.9412, characteristic_dimension: 9.0377, tortuosity: 1.0, trap_depth: 0.0, score: 0.2416}
  - name: offset_walls-easy-040
    dim: 2
    family: offset_walls
    tier: easy
    step_limit: 65
    start: {position: [43.656, 32.395], heading: -2.784}
    target: {center: [14.619, 15.744], radius: 2.0}
    obstacles:
      - {center: [39.257, 21.084], radius: 3.0}
      - {center: [40.749, 18.482], radius: 3.0}
      - {center: [42.242, 15.88], radius: 3.0}
      - {center: [43.734, 13.277], radius: 3.0}
      - {center: [45.227, 10.675], radius: 3.0}
      - {center: [46.719, 8.072], radius: 3.0}
      - {center: [48.212, 5.47], radius: 3.0}
      - {center: [49.704, 2.867], radius: 3.0}
      - {center: [31.795, 34.097], radius: 3.0}
      - {center: [30.303, 36.699], radius: 3.0}
      - {center: [28.81, 39.302], radius: 3.0}
      - {center: [27.318, 41.904], radius: 3.0}
      - {center: [25.825, 44.506], radius: 3.0}
      - {center: [24.333, 47.109], radius: 3.0}
      - {center: [22.841, 49.711], radius: 3.0}
      - {center: [26.245, 13.622], radius: 3.0}
      - {center: [27.737, 11.02], radius: 3.0}
      - {center: [29.23, 8.417], radius: 3.0}
      - {center: [30.722, 5.815], radius: 3.0}
      - {center: [32.215, 3.213], radius: 3.0}
      - {center: [33.707, 0.61], radius: 3.0}
      - {center: [18.783, 26.635], radius: 3.0}
      - {center: [17.29, 29.237], radius: 3.0}
      - {center: [15.798, 31.839], radius: 3.0}
      - {center: [14.306, 34.442], radius: 3.0}
      - {center: [12.813, 37.044], radius: 3.0}
      - {center: [11.321, 39.647], radius: 3.0}
      - {center: [9.828, 42.249], radius: 3.0}
      - {center: [8.336, 44.852], radius: 3.0}
      - {center: [6.844, 47.454], radius: 3.0}
    oracle: {waypoints: [[43.656, 32.395], [14.619, 15.744]], planned_length: 33.4724, driven_length: 32.4734, optimal_time: 10.8245, step_limit: 65, oracle_steps: 33, min_clearance: 4.4351, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 4.3765, average_visibility: 6.7618, dispersion: 3.0519, characteristic_dimension: 9.1926, tortuosity: 1.0, trap_depth: 0.0, score: 0.2216}
  - name: offset_walls-easy-041
    dim: 2
    family: offset_walls
    tier: easy
    step_limit: 63
    start: {position: [12.846, 6.104], heading: 1.281}
    target: {center: [31.489, 32.943], radius: 2.0}
    obstacles:
      - {center: [12.907, 18.815], radius: 3.0}
      - {center: [10.443, 20.527], radius: 3.0}
      - {center: [7.979, 22.238], radius: 3.0}
      - {center: [5.515, 23.95], radius: 3.0}
      - {center: [3.051, 25.661], radius: 3.0}
      - {center: [0.587, 27.373], radius: 3.0}
      - {center: [25.226, 10.257], radius: 3.0}
      - {center: [27.69, 8.546], radius: 3.0}
      - {center: [30.154, 6.834], radius: 3.0}
      - {center: [32.618, 5.123], radius: 3.0}
      - {center: [35.081, 3.411], radius: 3.0}
      - {center: [37.545, 1.7], radius: 3.0}
      - {center: [21.464, 31.134], radius: 3.0}
      - {center: [19.0, 32.846], radius: 3.0}
      - {center: [16.537, 34.557], radius: 3.0}
      - {center: [14.073, 36.269], radius: 3.0}
      - {center: [11.609, 37.981], radius: 3.0}
      - {center: [9.145, 39.692], radius: 3.0}
      - {center: [6.681, 41.404], radius: 3.0}
      - {center: [4.217, 43.115], radius: 3.0}
      - {center: [1.753, 44.827], radius: 3.0}
      - {center: [33.784, 22.577], radius: 3.0}
      - {center: [36.247, 20.865], radius: 3.0}
      - {center: [38.711, 19.154], radius: 3.0}
      - {center: [41.175, 17.442], radius: 3.0}
      - {center: [43.639, 15.731], radius: 3.0}
      - {center: [46.103, 14.019], radius: 3.0}
      - {center: [48.567, 12.308], radius: 3.0}
    oracle: {waypoints: [[12.846, 6.104], [31.489, 32.943]], planned_length: 32.6786, driven_length: 31.3536, optimal_time: 10.4512, step_limit: 63, oracle_steps: 32, min_clearance: 4.2293, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 4.2015, average_visibility: 6.7526, dispersion: 3.1364, characteristic_dimension: 9.385, tortuosity: 1.0, trap_depth: 0.0, score: 0.226}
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
    oracle: {waypoints: [[41.777, 36.422], [8.523, 28.866]], planned_length: 34.1016, driven_length: 32.4158, optimal_time: 10.8053, step_limit: 65, oracle_steps: 33, min_clearance: 4.2012, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 4.1291, average_visibility: 6.7635, dispersion: 2.9275, characteristic_dimension: 9.3436, tortuosity: 1.0, trap_depth: 0.0, score: 0.2242}
  - name: offset_walls-easy-043
    dim: 2
    family: offset_walls
    tier: easy
    step_limit: 61
    start: {position: [35.398, 19.639], heading: -2.62}
    target: {center: [5.303, 8.449], radius: 2.0}
    obstacles:
      - {center: [30.015, 9.29], radius: 3.0}
      - {center: [31.06, 6.478], radius: 3.0}
      - {center: [32.106, 3.666], radius: 3.0}
      - {center: [33.152, 0.854], radius: 3.0}
      - {center: [24.787, 23.349], radius: 3.0}
      - {center: [23.742, 26.161], radius: 3.0}
      - {center: [22.696, 28.973], radius: 3.0}
      - {center: [21.651, 31.785], radius: 3.0}
      - {center: [20.605, 34.597], radius: 3.0}
      - {center: [19.56, 37.409], radius: 3.0}
      - {center: [18.514, 40.221], radius: 3.0}
      - {center: [17.469, 43.033], radius: 3.0}
      - {center: [16.423, 45.845], radius: 3.0}
      - {center: [15.378, 48.657], radius: 3.0}
      - {center: [15.955, 4.062], radius: 3.0}
      - {center: [17.001, 1.25], radius: 3.0}
      - {center: [10.728, 18.122], radius: 3.0}
      - {center: [9.682, 20.934], radius: 3.0}
      - {center: [8.637, 23.746], radius: 3.0}
      - {center: [7.591, 26.558], radius: 3.0}
      - {center: [6.546, 29.369], radius: 3.0}
      - {center: [5.5, 32.181], radius: 3.0}
      - {center: [4.455, 34.993], radius: 3.0}
      - {center: [3.409, 37.805], radius: 3.0}
      - {center: [2.364, 40.617], radius: 3.0}
      - {center: [1.318, 43.429], radius: 3.0}
      - {center: [0.273, 46.241], radius: 3.0}
    oracle: {waypoints: [[35.398, 19.639], [5.303, 8.449]], planned_length: 32.108, driven_length: 30.4715, optimal_time: 10.1572, step_limit: 61, oracle_steps: 31, min_clearance: 4.0022, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 4.1757, average_visibility: 6.7454, dispersion: 3.2769, characteristic_dimension: 9.0155, tortuosity: 1.0, trap_depth: 0.0, score: 0.2354}
  - name: offset_walls-easy-044
    dim: 2
    family: offset_walls
    tier: easy
    step_limit: 63
    start: {position: [40.506, 39.877], heading: -2.498}
    target: {center: [8.876, 33.793], radius: 2.0}
    obstacles:
      - {center: [34.819, 30.726], radius: 3.0}
      - {center: [35.385, 27.78], radius: 3.0}
      - {center: [35.952, 24.834], radius: 3.0}
      - {center: [36.519, 21.888], radius: 3.0}
      - {center: [37.085, 18.942], radius: 3.0}
      - {center: [37.652, 15.996], radius: 3.0}
      - {center: [38.219, 13.05], radius: 3.0}
      - {center: [38.785, 10.104], radius: 3.0}
      - {center: [39.352, 7.158], radius: 3.0}
      - {center: [39.918, 4.212], radius: 3.0}
      - {center: [40.485, 1.266], radius: 3.0}
      - {center: [31.986, 45.456], radius: 3.0}
      - {center: [31.419, 48.402], radius: 3.0}
      - {center: [20.089, 27.893], radius: 3.0}
      - {center: [20.655, 24.947], radius: 3.0}
      - {center: [21.222, 22.001], radius: 3.0}
      - {center: [21.789, 19.055], radius: 3.0}
      - {center: [22.355, 16.109], radius: 3.0}
      - {center: [22.922, 13.163], radius: 3.0}
      - {center: [23.488, 10.217], radius: 3.0}
      - {center: [24.055, 7.271], radius: 3.0}
      - {center: [24.622, 4.325], radius: 3.0}
      - {center: [25.188, 1.379], radius: 3.0}
      - {center: [17.256, 42.623], radius: 3.0}
      - {center: [16.689, 45.569], radius: 3.0}
      - {center: [16.122, 48.515], radius: 3.0}
    oracle: {waypoints: [[40.506, 39.877], [8.876, 33.793]], planned_length: 32.2098, driven_length: 31.1928, optimal_time: 10.3976, step_limit: 63, oracle_steps: 32, min_clearance: 3.7963, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 4.0882, average_visibility: 6.7488, dispersion: 3.1077, characteristic_dimension: 9.441, tortuosity: 1.0, trap_depth: 0.0, score: 0.228}
  - name: offset_walls-easy-045
    dim: 2
    family: offset_walls
    tier: easy
    step_limit: 61
    start: {position: [8.212, 18.421], heading: 0.274}
    target: {center: [36.458, 32.526], radius: 2.0}
    obstacles:
      - {center: [13.489, 28.427], radius: 3.0}
      - {center: [12.149, 31.111], radius: 3.0}
      - {center: [10.808, 33.795], radius: 3.0}
      - {center: [9.468, 36.479], radius: 3.0}
      - {center: [8.128, 39.163], radius: 3.0}
      - {center: [6.787, 41.847], radius: 3.0}
      - {center: [5.447, 44.531], radius: 3.0}
      - {center: [4.107, 47.215], radius: 3.0}
      - {center: [2.767, 49.899], radius: 3.0}
      - {center: [20.19, 15.007], radius: 3.0}
      - {center: [21.53, 12.323], radius: 3.0}
      - {center: [22.871, 9.639], radius: 3.0}
      - {center: [24.211, 6.955], radius: 3.0}
      - {center: [25.551, 4.271], radius: 3.0}
      - {center: [26.891, 1.587], radius: 3.0}
      - {center: [26.909, 35.128], radius: 3.0}
      - {center: [25.568, 37.812], radius: 3.0}
      - {center: [24.228, 40.496], radius: 3.0}
      - {center: [22.888, 43.18], radius: 3.0}
      - {center: [21.548, 45.864], radius: 3.0}
      - {center: [20.207, 48.548], radius: 3.0}
      - {center: [33.61, 21.708], radius: 3.0}
      - {center: [34.95, 19.024], radius: 3.0}
      - {center: [36.29, 16.34], radius: 3.0}
      - {center: [37.631, 13.656], radius: 3.0}
      - {center: [38.971, 10.973], radius: 3.0}
      - {center: [40.311, 8.289], radius: 3.0}
      - {center: [41.651, 5.605], radius: 3.0}
      - {center: [42.992, 2.921], radius: 3.0}
      - {center: [44.332, 0.237], radius: 3.0}
    oracle: {waypoints: [[8.212, 18.421], [36.458, 32.526]], planned_length: 31.5719, driven_length: 30.4581, optimal_time: 10.1527, step_limit: 61, oracle_steps: 31, min_clearance: 3.3884, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.5944, average_visibility: 6.7178, dispersion: 3.0938, characteristic_dimension: 9.0575, tortuosity: 1.0, trap_depth: 0.0, score: 0.2493}
  - name: offset_walls-easy-046
    dim: 2
    family: offset_walls
    tier: easy
    step_limit: 63
    start: {position: [41.1, 37.359], heading: -1.916}
    target: {center: [23.66, 8.949], radius: 2.0}
    obstacles:
      - {center: [43.113, 27.603], radius: 3.0}
      - {center: [45.669, 26.034], radius: 3.0}
      - {center: [48.226, 24.464], radius: 3.0}
      - {center: [30.329, 35.45], radius: 3.0}
      - {center: [27.772, 37.02], radius: 3.0}
      - {center: [25.216, 38.589], radius: 3.0}
      - {center: [22.659, 40.159], radius: 3.0}
      - {center: [20.102, 41.728], radius: 3.0}
      - {center: [17.545, 43.298], radius: 3.0}
      - {center: [14.989, 44.867], radius: 3.0}
      - {center: [12.432, 46.437], radius: 3.0}
      - {center: [9.875, 48.006], radius: 3.0}
      - {center: [7.319, 49.576], radius: 3.0}
      - {center: [35.265, 14.82], radius: 3.0}
      - {center: [37.822, 13.25], radius: 3.0}
      - {center: [40.379, 11.681], radius: 3.0}
      - {center: [42.935, 10.111], radius: 3.0}
      - {center: [45.492, 8.542], radius: 3.0}
      - {center: [48.049, 6.972], radius: 3.0}
      - {center: [22.482, 22.667], radius: 3.0}
      - {center: [19.925, 24.236], radius: 3.0}
      - {center: [17.368, 25.806], radius: 3.0}
      - {center: [14.812, 27.375], radius: 3.0}
      - {center: [12.255, 28.945], radius: 3.0}
      - {center: [9.698, 30.514], radius: 3.0}
      - {center: [7.141, 32.084], radius: 3.0}
      - {center: [4.585, 33.653], radius: 3.0}
      - {center: [2.028, 35.223], radius: 3.0}
    oracle: {waypoints: [[41.1, 37.359], [23.66, 8.949]], planned_length: 33.3359, driven_length: 31.4482, optimal_time: 10.4827, step_limit: 63, oracle_steps: 32, min_clearance: 3.8947, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.8197, average_visibility: 6.7495, dispersion: 3.0222, characteristic_dimension: 9.2956, tortuosity: 1.0, trap_depth: 0.0, score: 0.2366}
  - name: offset_walls-easy-047
    dim: 2
    family: offset_walls
    tier: easy
    step_limit: 69
    start: {position: [8.687, 11.788], heading: 0.115}
    target: {center: [41.391, 26.773], radius: 2.0}
    obstacles:
      - {center: [15.424, 23.639], radius: 3.0}
      - {center: [14.175, 26.366], radius: 3.0}
      - {center: [12.925, 29.093], radius: 3.0}
      - {center: [11.675, 31.821], radius: 3.0}
      - {center: [10.426, 34.548], radius: 3.0}
      - {center: [9.176, 37.275], radius: 3.0}
      - {center: [7.926, 40.003], radius: 3.0}
      - {center: [6.676, 42.73], radius: 3.0}
      - {center: [5.427, 45.457], radius: 3.0}
      - {center: [4.177, 48.185], radius: 3.0}
      - {center: [21.673, 10.002], radius: 3.0}
      - {center: [22.923, 7.275], radius: 3.0}
      - {center: [24.172, 4.548], radius: 3.0}
      - {center: [25.422, 1.82], radius: 3.0}
      - {center: [29.061, 29.887], radius: 3.0}
      - {center: [27.811, 32.615], radius: 3.0}
      - {center: [26.561, 35.342], radius: 3.0}
      - {center: [25.312, 38.069], radius: 3.0}
      - {center: [24.062, 40.797], radius: 3.0}
      - {center: [22.812, 43.524], radius: 3.0}
      - {center: [21.563, 46.251], radius: 3.0}
      - {center: [20.313, 48.979], radius: 3.0}
      - {center: [35.31, 16.251], radius: 3.0}
      - {center: [36.559, 13.524], radius: 3.0}
      - {center: [37.809, 10.796], radius: 3.0}
      - {center: [39.059, 8.069], radius: 3.0}
      - {center: [40.308, 5.342], radius: 3.0}
      - {center: [41.558, 2.614], radius: 3.0}
    oracle: {waypoints: [[8.687, 11.788], [41.391, 26.773]], planned_length: 35.9736, driven_length: 34.3553, optimal_time: 11.4518, step_limit: 69, oracle_steps: 35, min_clearance: 4.0313, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 4.0331, average_visibility: 6.774, dispersion: 2.8138, characteristic_dimension: 9.0165, tortuosity: 1.0, trap_depth: 0.0, score: 0.2294}
  - name: offset_walls-easy-048
    dim: 2
    family: offset_walls
    tier: easy
    step_limit: 67
    start: {position: [6.363, 24.654], heading: -0.608}
    target: {center: [40.103, 21.483], radius: 2.0}
    obstacles:
      - {center: [15.587, 31.749], radius: 3.0}
      - {center: [15.867, 34.735], radius: 3.0}
      - {center: [16.148, 37.722], radius: 3.0}
      - {center: [16.429, 40.709], radius: 3.0}
      - {center: [16.71, 43.696], radius: 3.0}
      - {center: [16.99, 46.683], radius: 3.0}
      - {center: [17.271, 49.67], radius: 3.0}
      - {center: [14.183, 16.814], radius: 3.0}
      - {center: [13.902, 13.828], radius: 3.0}
      - {center: [13.621, 10.841], radius: 3.0}
      - {center: [13.341, 7.854], radius: 3.0}
      - {center: [13.06, 4.867], radius: 3.0}
      - {center: [12.779, 1.88], radius: 3.0}
      - {center: [30.521, 30.345], radius: 3.0}
      - {center: [30.802, 33.332], radius: 3.0}
      - {center: [31.082, 36.319], radius: 3.0}
      - {center: [31.363, 39.305], radius: 3.0}
      - {center: [31.644, 42.292], radius: 3.0}
      - {center: [31.924, 45.279], radius: 3.0}
      - {center: [32.205, 48.266], radius: 3.0}
      - {center: [29.117, 15.411], radius: 3.0}
      - {center: [28.836, 12.424], radius: 3.0}
      - {center: [28.556, 9.437], radius: 3.0}
      - {center: [28.275, 6.45], radius: 3.0}
      - {center: [27.994, 3.463], radius: 3.0}
      - {center: [27.713, 0.477], radius: 3.0}
    oracle: {waypoints: [[6.363, 24.654], [40.103, 21.483]], planned_length: 33.8887, driven_length: 33.0732, optimal_time: 11.0244, step_limit: 67, oracle_steps: 34, min_clearance: 4.1618, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 4.074, average_visibility: 6.761, dispersion: 3.0657, characteristic_dimension: 9.1043, tortuosity: 1.0, trap_depth: 0.0, score: 0.2324}
  - name: offset_walls-easy-049
    dim: 2
    family: offset_walls
    tier: easy
    step_limit: 61
    start: {position: [40.21, 20.433], heading: 2.714}
    target: {center: [8.657, 25.465], radius: 2.0}
    obstacles:
      - {center: [31.757, 14.541], radius: 3.0}
      - {center: [31.285, 11.578], radius: 3.0}
      - {center: [30.812, 8.616], radius: 3.0}
      - {center: [30.34, 5.653], radius: 3.0}
      - {center: [29.868, 2.691], radius: 3.0}
      - {center: [34.12, 29.354], radius: 3.0}
      - {center: [34.592, 32.316], radius: 3.0}
      - {center: [35.065, 35.279], radius: 3.0}
      - {center: [35.537, 38.241], radius: 3.0}
      - {center: [36.009, 41.204], radius: 3.0}
      - {center: [36.482, 44.166], radius: 3.0}
      - {center: [36.954, 47.129], radius: 3.0}
      - {center: [16.945, 16.903], radius: 3.0}
      - {center: [16.472, 13.94], radius: 3.0}
      - {center: [16.0, 10.978], radius: 3.0}
      - {center: [15.527, 8.015], radius: 3.0}
      - {center: [15.055, 5.053], radius: 3.0}
      - {center: [14.582, 2.09], radius: 3.0}
      - {center: [19.307, 31.716], radius: 3.0}
      - {center: [19.779, 34.678], radius: 3.0}
      - {center: [20.252, 37.641], radius: 3.0}
      - {center: [20.724, 40.604], radius: 3.0}
      - {center: [21.197, 43.566], radius: 3.0}
      - {center: [21.669, 46.529], radius: 3.0}
      - {center: [22.142, 49.491], radius: 3.0}
    oracle: {waypoints: [[40.21, 20.433], [8.657, 25.465]], planned_length: 31.9517, driven_length: 30.3983, optimal_time: 10.1328, step_limit: 61, oracle_steps: 31, min_clearance: 3.9495, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 4.15, average_visibility: 6.749, dispersion: 3.1628, characteristic_dimension: 9.3019, tortuosity: 1.0, trap_depth: 0.0, score: 0.2294}
