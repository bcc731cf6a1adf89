layouts:
  - name: bay-hard-000
    dim: 2
    family: bay
    tier: hard
    step_limit: 128
    start: {position: [20.012, 8.995], heading: 1.599}
    target: {center: [27.52, 30.471], radius: 2.0}
    obstacles:
      - {center: [30.732, 22.992], radius: 1.5}
      - {center: [31.227, 24.408], radius: 1.5}
      - {center: [31.722, 25.824], radius: 1.5}
      - {center: [32.217, 27.24], radius: 1.5}
      - {center: [32.712, 28.656], radius: 1.5}
      - {center: [33.207, 30.072], radius: 1.5}
      - {center: [33.702, 31.488], radius: 1.5}
      - {center: [34.197, 32.904], radius: 1.5}
      - {center: [34.692, 34.32], radius: 1.5}
      - {center: [20.348, 26.622], radius: 1.5}
      - {center: [20.843, 28.038], radius: 1.5}
      - {center: [21.338, 29.454], radius: 1.5}
      - {center: [21.833, 30.87], radius: 1.5}
      - {center: [22.328, 32.286], radius: 1.5}
      - {center: [22.823, 33.702], radius: 1.5}
      - {center: [23.318, 35.118], radius: 1.5}
      - {center: [23.813, 36.534], radius: 1.5}
      - {center: [24.308, 37.95], radius: 1.5}
      - {center: [40.172, 19.692], radius: 1.5}
      - {center: [38.778, 20.179], radius: 1.5}
      - {center: [37.385, 20.666], radius: 1.5}
      - {center: [35.991, 21.153], radius: 1.5}
      - {center: [34.598, 21.64], radius: 1.5}
      - {center: [33.204, 22.127], radius: 1.5}
      - {center: [31.811, 22.615], radius: 1.5}
      - {center: [30.417, 23.102], radius: 1.5}
      - {center: [29.024, 23.589], radius: 1.5}
      - {center: [27.63, 24.076], radius: 1.5}
      - {center: [26.237, 24.563], radius: 1.5}
      - {center: [24.843, 25.05], radius: 1.5}
      - {center: [23.45, 25.537], radius: 1.5}
      - {center: [22.056, 26.025], radius: 1.5}
      - {center: [20.663, 26.512], radius: 1.5}
      - {center: [19.269, 26.999], radius: 1.5}
      - {center: [17.876, 27.486], radius: 1.5}
      - {center: [16.482, 27.973], radius: 1.5}
      - {center: [15.089, 28.46], radius: 1.5}
      - {center: [13.695, 28.947], radius: 1.5}
      - {center: [12.302, 29.435], radius: 1.5}
      - {center: [10.908, 29.922], radius: 1.5}
    oracle: {waypoints: [[20.012, 8.995], [6.125, 28.375], [6.125, 31.5], [7.125, 33.25], [18.875, 41.375], [25.25, 42.875], [27.25, 42.0], [28.625, 40.5], [29.25, 38.75], [27.625, 30.625], [27.52, 30.471]], planned_length: 64.3655, driven_length: 63.9642, optimal_time: 21.3214, step_limit: 128, oracle_steps: 73, min_clearance: 3.1502, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.0799, average_visibility: 6.6719, dispersion: 1.9459, characteristic_dimension: 8.0475, tortuosity: 2.8292, trap_depth: 10.1062, score: 0.5318}
  - name: bay-hard-001
    dim: 2
    family: bay
    tier: hard
    step_limit: 133
    start: {position: [15.17, 10.737], heading: 1.262}
    target: {center: [29.974, 31.89], radius: 2.0}
    obstacles:
      - {center: [31.04, 23.82], radius: 1.5}
      - {center: [31.9, 25.049], radius: 1.5}
      - {center: [32.76, 26.278], radius: 1.5}
      - {center: [33.62, 27.507], radius: 1.5}
      - {center: [34.48, 28.736], radius: 1.5}
      - {center: [35.34, 29.965], radius: 1.5}
      - {center: [36.2, 31.194], radius: 1.5}
      - {center: [37.06, 32.423], radius: 1.5}
      - {center: [37.921, 33.652], radius: 1.5}
      - {center: [22.028, 30.128], radius: 1.5}
      - {center: [22.888, 31.357], radius: 1.5}
      - {center: [23.748, 32.586], radius: 1.5}
      - {center: [24.608, 33.814], radius: 1.5}
      - {center: [25.468, 35.043], radius: 1.5}
      - {center: [26.328, 36.272], radius: 1.5}
      - {center: [27.188, 37.501], radius: 1.5}
      - {center: [28.048, 38.73], radius: 1.5}
      - {center: [28.908, 39.959], radius: 1.5}
      - {center: [39.233, 18.087], radius: 1.5}
      - {center: [38.023, 18.933], radius: 1.5}
      - {center: [36.814, 19.78], radius: 1.5}
      - {center: [35.605, 20.626], radius: 1.5}
      - {center: [34.395, 21.472], radius: 1.5}
      - {center: [33.186, 22.319], radius: 1.5}
      - {center: [31.976, 23.165], radius: 1.5}
      - {center: [30.767, 24.012], radius: 1.5}
      - {center: [29.557, 24.858], radius: 1.5}
      - {center: [28.348, 25.704], radius: 1.5}
      - {center: [27.139, 26.551], radius: 1.5}
      - {center: [25.929, 27.397], radius: 1.5}
      - {center: [24.72, 28.244], radius: 1.5}
      - {center: [23.51, 29.09], radius: 1.5}
      - {center: [22.301, 29.937], radius: 1.5}
      - {center: [21.091, 30.783], radius: 1.5}
      - {center: [19.882, 31.629], radius: 1.5}
      - {center: [18.673, 32.476], radius: 1.5}
      - {center: [17.463, 33.322], radius: 1.5}
      - {center: [16.254, 34.169], radius: 1.5}
      - {center: [15.044, 35.015], radius: 1.5}
      - {center: [13.835, 35.861], radius: 1.5}
    oracle: {waypoints: [[15.17, 10.737], [41.0, 13.375], [43.375, 15.25], [44.25, 17.625], [42.625, 35.375], [41.625, 37.0], [40.25, 38.125], [37.375, 38.625], [35.0, 37.75], [29.974, 31.89]], planned_length: 66.1995, driven_length: 66.1199, optimal_time: 22.04, step_limit: 133, oracle_steps: 76, min_clearance: 3.3553, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.2933, average_visibility: 6.6672, dispersion: 2.1579, characteristic_dimension: 8.1249, tortuosity: 2.564, trap_depth: 10.3338, score: 0.5225}
  - name: bay-hard-002
    dim: 2
    family: bay
    tier: hard
    step_limit: 128
    start: {position: [38.941, 27.634], heading: -2.738}
    target: {center: [17.308, 20.618], radius: 2.0}
    obstacles:
      - {center: [21.319, 27.701], radius: 1.5}
      - {center: [19.892, 27.238], radius: 1.5}
      - {center: [18.465, 26.775], radius: 1.5}
      - {center: [17.038, 26.312], radius: 1.5}
      - {center: [15.611, 25.85], radius: 1.5}
      - {center: [14.184, 25.387], radius: 1.5}
      - {center: [12.758, 24.924], radius: 1.5}
      - {center: [11.331, 24.461], radius: 1.5}
      - {center: [9.904, 23.998], radius: 1.5}
      - {center: [24.712, 17.237], radius: 1.5}
      - {center: [23.285, 16.774], radius: 1.5}
      - {center: [21.859, 16.312], radius: 1.5}
      - {center: [20.432, 15.849], radius: 1.5}
      - {center: [19.005, 15.386], radius: 1.5}
      - {center: [17.578, 14.923], radius: 1.5}
      - {center: [16.151, 14.461], radius: 1.5}
      - {center: [14.724, 13.998], radius: 1.5}
      - {center: [13.298, 13.535], radius: 1.5}
      - {center: [18.233, 37.213], radius: 1.5}
      - {center: [18.689, 35.809], radius: 1.5}
      - {center: [19.144, 34.404], radius: 1.5}
      - {center: [19.6, 33.0], radius: 1.5}
      - {center: [20.055, 31.596], radius: 1.5}
      - {center: [20.511, 30.192], radius: 1.5}
      - {center: [20.966, 28.788], radius: 1.5}
      - {center: [21.421, 27.384], radius: 1.5}
      - {center: [21.877, 25.979], radius: 1.5}
      - {center: [22.332, 24.575], radius: 1.5}
      - {center: [22.788, 23.171], radius: 1.5}
      - {center: [23.243, 21.767], radius: 1.5}
      - {center: [23.699, 20.363], radius: 1.5}
      - {center: [24.154, 18.958], radius: 1.5}
      - {center: [24.609, 17.554], radius: 1.5}
      - {center: [25.065, 16.15], radius: 1.5}
      - {center: [25.52, 14.746], radius: 1.5}
      - {center: [25.976, 13.342], radius: 1.5}
      - {center: [26.431, 11.938], radius: 1.5}
      - {center: [26.886, 10.533], radius: 1.5}
      - {center: [27.342, 9.129], radius: 1.5}
      - {center: [27.797, 7.725], radius: 1.5}
    oracle: {waypoints: [[38.941, 27.634], [19.75, 42.0], [17.25, 42.125], [15.25, 41.25], [6.875, 30.125], [4.875, 24.375], [5.125, 22.5], [6.5, 20.25], [8.75, 19.125], [17.308, 20.618]], planned_length: 64.4028, driven_length: 63.8926, optimal_time: 21.2975, step_limit: 128, oracle_steps: 75, min_clearance: 3.3688, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.1022, average_visibility: 6.6476, dispersion: 2.0849, characteristic_dimension: 8.0948, tortuosity: 2.8319, trap_depth: 10.2255, score: 0.5339}
  - name: bay-hard-003
    dim: 2
    family: bay
    tier: hard
    step_limit: 131
    start: {position: [37.666, 35.906], heading: -1.949}
    target: {center: [19.154, 19.967], radius: 2.0}
    obstacles:
      - {center: [20.112, 28.049], radius: 1.5}
      - {center: [18.976, 27.071], radius: 1.5}
      - {center: [17.839, 26.092], radius: 1.5}
      - {center: [16.702, 25.113], radius: 1.5}
      - {center: [15.565, 24.135], radius: 1.5}
      - {center: [14.429, 23.156], radius: 1.5}
      - {center: [13.292, 22.177], radius: 1.5}
      - {center: [12.155, 21.198], radius: 1.5}
      - {center: [11.019, 20.22], radius: 1.5}
      - {center: [27.29, 19.714], radius: 1.5}
      - {center: [26.153, 18.735], radius: 1.5}
      - {center: [25.016, 17.756], radius: 1.5}
      - {center: [23.879, 16.777], radius: 1.5}
      - {center: [22.743, 15.799], radius: 1.5}
      - {center: [21.606, 14.82], radius: 1.5}
      - {center: [20.469, 13.841], radius: 1.5}
      - {center: [19.333, 12.863], radius: 1.5}
      - {center: [18.196, 11.884], radius: 1.5}
      - {center: [13.587, 35.627], radius: 1.5}
      - {center: [14.551, 34.509], radius: 1.5}
      - {center: [15.514, 33.39], radius: 1.5}
      - {center: [16.477, 32.271], radius: 1.5}
      - {center: [17.44, 31.153], radius: 1.5}
      - {center: [18.403, 30.034], radius: 1.5}
      - {center: [19.367, 28.916], radius: 1.5}
      - {center: [20.33, 27.797], radius: 1.5}
      - {center: [21.293, 26.678], radius: 1.5}
      - {center: [22.256, 25.56], radius: 1.5}
      - {center: [23.219, 24.441], radius: 1.5}
      - {center: [24.183, 23.322], radius: 1.5}
      - {center: [25.146, 22.204], radius: 1.5}
      - {center: [26.109, 21.085], radius: 1.5}
      - {center: [27.072, 19.966], radius: 1.5}
      - {center: [28.035, 18.848], radius: 1.5}
      - {center: [28.998, 17.729], radius: 1.5}
      - {center: [29.962, 16.61], radius: 1.5}
      - {center: [30.925, 15.492], radius: 1.5}
      - {center: [31.888, 14.373], radius: 1.5}
      - {center: [32.851, 13.254], radius: 1.5}
      - {center: [33.814, 12.136], radius: 1.5}
    oracle: {waypoints: [[37.666, 35.906], [38.625, 10.75], [37.5, 8.75], [35.375, 7.375], [17.625, 6.875], [16.0, 7.375], [14.25, 8.75], [13.25, 11.125], [13.375, 13.25], [14.375, 15.125], [19.154, 19.967]], planned_length: 65.3166, driven_length: 65.3629, optimal_time: 21.7876, step_limit: 131, oracle_steps: 73, min_clearance: 3.3605, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.2553, average_visibility: 6.6729, dispersion: 1.8783, characteristic_dimension: 8.0831, tortuosity: 2.6738, trap_depth: 10.8188, score: 0.521}
  - name: bay-hard-004
    dim: 2
    family: bay
    tier: hard
    step_limit: 130
    start: {position: [13.108, 36.04], heading: -0.614}
    target: {center: [30.297, 20.079], radius: 2.0}
    obstacles:
      - {center: [22.157, 20.131], radius: 1.5}
      - {center: [23.257, 19.11], radius: 1.5}
      - {center: [24.356, 18.09], radius: 1.5}
      - {center: [25.455, 17.069], radius: 1.5}
      - {center: [26.554, 16.048], radius: 1.5}
      - {center: [27.653, 15.028], radius: 1.5}
      - {center: [28.753, 14.007], radius: 1.5}
      - {center: [29.852, 12.986], radius: 1.5}
      - {center: [30.951, 11.966], radius: 1.5}
      - {center: [29.643, 28.192], radius: 1.5}
      - {center: [30.742, 27.171], radius: 1.5}
      - {center: [31.841, 26.15], radius: 1.5}
      - {center: [32.94, 25.13], radius: 1.5}
      - {center: [34.039, 24.109], radius: 1.5}
      - {center: [35.138, 23.088], radius: 1.5}
      - {center: [36.238, 22.068], radius: 1.5}
      - {center: [37.337, 21.047], radius: 1.5}
      - {center: [38.436, 20.026], radius: 1.5}
      - {center: [15.353, 12.803], radius: 1.5}
      - {center: [16.357, 13.885], radius: 1.5}
      - {center: [17.362, 14.967], radius: 1.5}
      - {center: [18.366, 16.048], radius: 1.5}
      - {center: [19.371, 17.13], radius: 1.5}
      - {center: [20.375, 18.212], radius: 1.5}
      - {center: [21.38, 19.294], radius: 1.5}
      - {center: [22.384, 20.375], radius: 1.5}
      - {center: [23.389, 21.457], radius: 1.5}
      - {center: [24.393, 22.539], radius: 1.5}
      - {center: [25.398, 23.621], radius: 1.5}
      - {center: [26.402, 24.702], radius: 1.5}
      - {center: [27.407, 25.784], radius: 1.5}
      - {center: [28.411, 26.866], radius: 1.5}
      - {center: [29.416, 27.947], radius: 1.5}
      - {center: [30.42, 29.029], radius: 1.5}
      - {center: [31.425, 30.111], radius: 1.5}
      - {center: [32.429, 31.193], radius: 1.5}
      - {center: [33.434, 32.274], radius: 1.5}
      - {center: [34.438, 33.356], radius: 1.5}
      - {center: [35.443, 34.438], radius: 1.5}
      - {center: [36.447, 35.52], radius: 1.5}
    oracle: {waypoints: [[13.108, 36.04], [10.375, 12.25], [11.125, 10.125], [11.625, 9.5], [12.0, 9.125], [13.0, 8.375], [15.625, 7.75], [32.25, 7.125], [34.0, 8.0], [35.375, 9.625], [36.0, 12.125], [35.125, 14.75], [30.297, 20.079]], planned_length: 64.7358, driven_length: 64.5016, optimal_time: 21.5005, step_limit: 130, oracle_steps: 74, min_clearance: 3.4276, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.2899, average_visibility: 6.6731, dispersion: 1.7385, characteristic_dimension: 8.0197, tortuosity: 2.7598, trap_depth: 10.8098, score: 0.52}
  - name: bay-hard-005
    dim: 2
    family: bay
    tier: hard
    step_limit: 129
    start: {position: [8.345, 24.457], heading: -0.193}
    target: {center: [31.14, 20.719], radius: 2.0}
    obstacles:
      - {center: [24.329, 16.263], radius: 1.5}
      - {center: [25.809, 16.02], radius: 1.5}
      - {center: [27.29, 15.777], radius: 1.5}
      - {center: [28.77, 15.534], radius: 1.5}
      - {center: [30.25, 15.292], radius: 1.5}
      - {center: [31.73, 15.049], radius: 1.5}
      - {center: [33.211, 14.806], radius: 1.5}
      - {center: [34.691, 14.564], radius: 1.5}
      - {center: [36.171, 14.321], radius: 1.5}
      - {center: [26.109, 27.118], radius: 1.5}
      - {center: [27.589, 26.875], radius: 1.5}
      - {center: [29.069, 26.632], radius: 1.5}
      - {center: [30.55, 26.389], radius: 1.5}
      - {center: [32.03, 26.147], radius: 1.5}
      - {center: [33.51, 25.904], radius: 1.5}
      - {center: [34.99, 25.661], radius: 1.5}
      - {center: [36.471, 25.419], radius: 1.5}
      - {center: [37.951, 25.176], radius: 1.5}
      - {center: [22.711, 6.394], radius: 1.5}
      - {center: [22.95, 7.851], radius: 1.5}
      - {center: [23.189, 9.308], radius: 1.5}
      - {center: [23.428, 10.764], radius: 1.5}
      - {center: [23.667, 12.221], radius: 1.5}
      - {center: [23.905, 13.678], radius: 1.5}
      - {center: [24.144, 15.135], radius: 1.5}
      - {center: [24.383, 16.591], radius: 1.5}
      - {center: [24.622, 18.048], radius: 1.5}
      - {center: [24.861, 19.505], radius: 1.5}
      - {center: [25.1, 20.962], radius: 1.5}
      - {center: [25.339, 22.418], radius: 1.5}
      - {center: [25.577, 23.875], radius: 1.5}
      - {center: [25.816, 25.332], radius: 1.5}
      - {center: [26.055, 26.789], radius: 1.5}
      - {center: [26.294, 28.245], radius: 1.5}
      - {center: [26.533, 29.702], radius: 1.5}
      - {center: [26.772, 31.159], radius: 1.5}
      - {center: [27.01, 32.616], radius: 1.5}
      - {center: [27.249, 34.072], radius: 1.5}
      - {center: [27.488, 35.529], radius: 1.5}
      - {center: [27.727, 36.986], radius: 1.5}
    oracle: {waypoints: [[8.345, 24.457], [25.25, 41.375], [27.875, 42.0], [30.125, 41.375], [31.75, 40.0], [42.25, 27.75], [43.0, 24.875], [42.125, 22.375], [38.875, 20.25], [31.14, 20.719]], planned_length: 64.4651, driven_length: 64.3225, optimal_time: 21.4408, step_limit: 129, oracle_steps: 73, min_clearance: 3.44, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.1291, average_visibility: 6.6712, dispersion: 1.722, characteristic_dimension: 8.1131, tortuosity: 2.7908, trap_depth: 10.5463, score: 0.5238}
  - name: bay-hard-006
    dim: 2
    family: bay
    tier: hard
    step_limit: 132
    start: {position: [27.204, 41.025], heading: -1.306}
    target: {center: [26.261, 15.252], radius: 2.0}
    obstacles:
      - {center: [20.984, 21.449], radius: 1.5}
      - {center: [20.929, 19.95], radius: 1.5}
      - {center: [20.874, 18.451], radius: 1.5}
      - {center: [20.819, 16.952], radius: 1.5}
      - {center: [20.765, 15.453], radius: 1.5}
      - {center: [20.71, 13.954], radius: 1.5}
      - {center: [20.655, 12.455], radius: 1.5}
      - {center: [20.6, 10.956], radius: 1.5}
      - {center: [20.545, 9.457], radius: 1.5}
      - {center: [31.976, 21.047], radius: 1.5}
      - {center: [31.922, 19.548], radius: 1.5}
      - {center: [31.867, 18.049], radius: 1.5}
      - {center: [31.812, 16.55], radius: 1.5}
      - {center: [31.757, 15.051], radius: 1.5}
      - {center: [31.702, 13.552], radius: 1.5}
      - {center: [31.648, 12.053], radius: 1.5}
      - {center: [31.593, 10.554], radius: 1.5}
      - {center: [31.538, 9.055], radius: 1.5}
      - {center: [10.991, 21.815], radius: 1.5}
      - {center: [12.466, 21.761], radius: 1.5}
      - {center: [13.941, 21.707], radius: 1.5}
      - {center: [15.416, 21.653], radius: 1.5}
      - {center: [16.891, 21.599], radius: 1.5}
      - {center: [18.367, 21.545], radius: 1.5}
      - {center: [19.842, 21.491], radius: 1.5}
      - {center: [21.317, 21.437], radius: 1.5}
      - {center: [22.792, 21.383], radius: 1.5}
      - {center: [24.267, 21.329], radius: 1.5}
      - {center: [25.743, 21.275], radius: 1.5}
      - {center: [27.218, 21.221], radius: 1.5}
      - {center: [28.693, 21.167], radius: 1.5}
      - {center: [30.168, 21.113], radius: 1.5}
      - {center: [31.643, 21.059], radius: 1.5}
      - {center: [33.119, 21.005], radius: 1.5}
      - {center: [34.594, 20.951], radius: 1.5}
      - {center: [36.069, 20.898], radius: 1.5}
      - {center: [37.544, 20.844], radius: 1.5}
      - {center: [39.019, 20.79], radius: 1.5}
      - {center: [40.495, 20.736], radius: 1.5}
      - {center: [41.97, 20.682], radius: 1.5}
    oracle: {waypoints: [[27.204, 41.025], [46.125, 23.5], [47.0, 20.875], [46.375, 18.25], [34.5, 5.0], [31.875, 4.0], [29.125, 4.625], [26.375, 8.375], [26.261, 15.252]], planned_length: 66.2055, driven_length: 65.5373, optimal_time: 21.8458, step_limit: 132, oracle_steps: 75, min_clearance: 3.239, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.0669, average_visibility: 6.5044, dispersion: 2.4586, characteristic_dimension: 6.5302, tortuosity: 2.5671, trap_depth: 10.6855, score: 0.5638}
  - name: bay-hard-007
    dim: 2
    family: bay
    tier: hard
    step_limit: 130
    start: {position: [18.86, 11.148], heading: 1.188}
    target: {center: [21.87, 33.773], radius: 2.0}
    obstacles:
      - {center: [26.531, 27.1], radius: 1.5}
      - {center: [26.729, 28.587], radius: 1.5}
      - {center: [26.926, 30.074], radius: 1.5}
      - {center: [27.124, 31.561], radius: 1.5}
      - {center: [27.322, 33.048], radius: 1.5}
      - {center: [27.52, 34.535], radius: 1.5}
      - {center: [27.718, 36.022], radius: 1.5}
      - {center: [27.915, 37.508], radius: 1.5}
      - {center: [28.113, 38.995], radius: 1.5}
      - {center: [15.627, 28.551], radius: 1.5}
      - {center: [15.825, 30.038], radius: 1.5}
      - {center: [16.022, 31.524], radius: 1.5}
      - {center: [16.22, 33.011], radius: 1.5}
      - {center: [16.418, 34.498], radius: 1.5}
      - {center: [16.616, 35.985], radius: 1.5}
      - {center: [16.814, 37.472], radius: 1.5}
      - {center: [17.011, 38.959], radius: 1.5}
      - {center: [17.209, 40.446], radius: 1.5}
      - {center: [36.443, 25.781], radius: 1.5}
      - {center: [34.98, 25.976], radius: 1.5}
      - {center: [33.517, 26.171], radius: 1.5}
      - {center: [32.054, 26.365], radius: 1.5}
      - {center: [30.59, 26.56], radius: 1.5}
      - {center: [29.127, 26.755], radius: 1.5}
      - {center: [27.664, 26.949], radius: 1.5}
      - {center: [26.2, 27.144], radius: 1.5}
      - {center: [24.737, 27.339], radius: 1.5}
      - {center: [23.274, 27.533], radius: 1.5}
      - {center: [21.81, 27.728], radius: 1.5}
      - {center: [20.347, 27.923], radius: 1.5}
      - {center: [18.884, 28.117], radius: 1.5}
      - {center: [17.421, 28.312], radius: 1.5}
      - {center: [15.957, 28.507], radius: 1.5}
      - {center: [14.494, 28.701], radius: 1.5}
      - {center: [13.031, 28.896], radius: 1.5}
      - {center: [11.567, 29.091], radius: 1.5}
      - {center: [10.104, 29.285], radius: 1.5}
      - {center: [8.641, 29.48], radius: 1.5}
      - {center: [7.177, 29.675], radius: 1.5}
      - {center: [5.714, 29.869], radius: 1.5}
    oracle: {waypoints: [[18.86, 11.148], [39.75, 22.0], [41.125, 24.0], [41.375, 26.625], [40.375, 28.875], [31.5, 42.75], [29.25, 43.875], [26.5, 43.75], [24.25, 42.25], [21.875, 34.625], [21.87, 33.773]], planned_length: 64.3482, driven_length: 64.5215, optimal_time: 21.5072, step_limit: 130, oracle_steps: 74, min_clearance: 3.4147, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.1574, average_visibility: 6.6666, dispersion: 1.9459, characteristic_dimension: 8.1022, tortuosity: 2.8193, trap_depth: 10.6211, score: 0.5285}
  - name: bay-hard-008
    dim: 2
    family: bay
    tier: hard
    step_limit: 129
    start: {position: [31.7, 10.574], heading: 1.676}
    target: {center: [22.203, 31.5], radius: 2.0}
    obstacles:
      - {center: [29.691, 28.31], radius: 1.5}
      - {center: [29.071, 29.676], radius: 1.5}
      - {center: [28.451, 31.041], radius: 1.5}
      - {center: [27.831, 32.407], radius: 1.5}
      - {center: [27.211, 33.773], radius: 1.5}
      - {center: [26.592, 35.139], radius: 1.5}
      - {center: [25.972, 36.505], radius: 1.5}
      - {center: [25.352, 37.871], radius: 1.5}
      - {center: [24.732, 39.237], radius: 1.5}
      - {center: [19.674, 23.764], radius: 1.5}
      - {center: [19.054, 25.13], radius: 1.5}
      - {center: [18.434, 26.496], radius: 1.5}
      - {center: [17.815, 27.862], radius: 1.5}
      - {center: [17.195, 29.228], radius: 1.5}
      - {center: [16.575, 30.593], radius: 1.5}
      - {center: [15.955, 31.959], radius: 1.5}
      - {center: [15.335, 33.325], radius: 1.5}
      - {center: [14.715, 34.691], radius: 1.5}
      - {center: [38.797, 32.442], radius: 1.5}
      - {center: [37.453, 31.832], radius: 1.5}
      - {center: [36.109, 31.222], radius: 1.5}
      - {center: [34.764, 30.612], radius: 1.5}
      - {center: [33.42, 30.002], radius: 1.5}
      - {center: [32.076, 29.392], radius: 1.5}
      - {center: [30.732, 28.782], radius: 1.5}
      - {center: [29.387, 28.172], radius: 1.5}
      - {center: [28.043, 27.562], radius: 1.5}
      - {center: [26.699, 26.952], radius: 1.5}
      - {center: [25.355, 26.342], radius: 1.5}
      - {center: [24.01, 25.732], radius: 1.5}
      - {center: [22.666, 25.122], radius: 1.5}
      - {center: [21.322, 24.512], radius: 1.5}
      - {center: [19.978, 23.902], radius: 1.5}
      - {center: [18.634, 23.292], radius: 1.5}
      - {center: [17.289, 22.681], radius: 1.5}
      - {center: [15.945, 22.071], radius: 1.5}
      - {center: [14.601, 21.461], radius: 1.5}
      - {center: [13.257, 20.851], radius: 1.5}
      - {center: [11.912, 20.241], radius: 1.5}
      - {center: [10.568, 19.631], radius: 1.5}
    oracle: {waypoints: [[31.7, 10.574], [8.375, 15.125], [7.125, 16.0], [6.125, 17.25], [5.625, 20.5], [10.375, 37.25], [11.75, 38.75], [14.375, 39.75], [17.125, 39.125], [19.875, 35.5], [22.203, 31.5]], planned_length: 64.4324, driven_length: 64.4923, optimal_time: 21.4974, step_limit: 129, oracle_steps: 75, min_clearance: 3.2925, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.1012, average_visibility: 6.6564, dispersion: 2.0541, characteristic_dimension: 8.0153, tortuosity: 2.8038, trap_depth: 9.8847, score: 0.5337}
  - name: bay-hard-009
    dim: 2
    family: bay
    tier: hard
    step_limit: 131
    start: {position: [7.154, 18.982], heading: 0.196}
    target: {center: [31.458, 21.685], radius: 2.0}
    obstacles:
      - {center: [26.103, 15.555], radius: 1.5}
      - {center: [27.593, 15.721], radius: 1.5}
      - {center: [29.084, 15.887], radius: 1.5}
      - {center: [30.575, 16.053], radius: 1.5}
      - {center: [32.066, 16.218], radius: 1.5}
      - {center: [33.557, 16.384], radius: 1.5}
      - {center: [35.047, 16.55], radius: 1.5}
      - {center: [36.538, 16.716], radius: 1.5}
      - {center: [38.029, 16.881], radius: 1.5}
      - {center: [24.887, 26.488], radius: 1.5}
      - {center: [26.378, 26.654], radius: 1.5}
      - {center: [27.869, 26.819], radius: 1.5}
      - {center: [29.359, 26.985], radius: 1.5}
      - {center: [30.85, 27.151], radius: 1.5}
      - {center: [32.341, 27.317], radius: 1.5}
      - {center: [33.832, 27.483], radius: 1.5}
      - {center: [35.323, 27.648], radius: 1.5}
      - {center: [36.813, 27.814], radius: 1.5}
      - {center: [27.208, 5.617], radius: 1.5}
      - {center: [27.044, 7.084], radius: 1.5}
      - {center: [26.881, 8.551], radius: 1.5}
      - {center: [26.718, 10.018], radius: 1.5}
      - {center: [26.555, 11.485], radius: 1.5}
      - {center: [26.392, 12.952], radius: 1.5}
      - {center: [26.229, 14.419], radius: 1.5}
      - {center: [26.066, 15.887], radius: 1.5}
      - {center: [25.903, 17.354], radius: 1.5}
      - {center: [25.739, 18.821], radius: 1.5}
      - {center: [25.576, 20.288], radius: 1.5}
      - {center: [25.413, 21.755], radius: 1.5}
      - {center: [25.25, 23.222], radius: 1.5}
      - {center: [25.087, 24.689], radius: 1.5}
      - {center: [24.924, 26.157], radius: 1.5}
      - {center: [24.761, 27.624], radius: 1.5}
      - {center: [24.597, 29.091], radius: 1.5}
      - {center: [24.434, 30.558], radius: 1.5}
      - {center: [24.271, 32.025], radius: 1.5}
      - {center: [24.108, 33.492], radius: 1.5}
      - {center: [23.945, 34.96], radius: 1.5}
      - {center: [23.782, 36.427], radius: 1.5}
    oracle: {waypoints: [[7.154, 18.982], [20.25, 40.0], [22.375, 41.25], [24.625, 41.375], [26.875, 40.375], [40.5, 31.25], [41.625, 29.25], [41.625, 26.375], [40.5, 24.375], [35.375, 21.625], [31.458, 21.685]], planned_length: 65.5416, driven_length: 65.4625, optimal_time: 21.8208, step_limit: 131, oracle_steps: 74, min_clearance: 3.4561, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.2749, average_visibility: 6.6779, dispersion: 1.7273, characteristic_dimension: 8.1108, tortuosity: 2.6802, trap_depth: 10.6971, score: 0.5169}
  - name: bay-hard-010
    dim: 2
    family: bay
    tier: hard
    step_limit: 130
    start: {position: [31.86, 42.671], heading: -1.485}
    target: {center: [29.685, 18.583], radius: 2.0}
    obstacles:
      - {center: [24.747, 25.053], radius: 1.5}
      - {center: [24.612, 23.559], radius: 1.5}
      - {center: [24.477, 22.065], radius: 1.5}
      - {center: [24.342, 20.571], radius: 1.5}
      - {center: [24.207, 19.077], radius: 1.5}
      - {center: [24.072, 17.583], radius: 1.5}
      - {center: [23.937, 16.09], radius: 1.5}
      - {center: [23.803, 14.596], radius: 1.5}
      - {center: [23.668, 13.102], radius: 1.5}
      - {center: [35.702, 24.064], radius: 1.5}
      - {center: [35.567, 22.57], radius: 1.5}
      - {center: [35.432, 21.076], radius: 1.5}
      - {center: [35.298, 19.582], radius: 1.5}
      - {center: [35.163, 18.088], radius: 1.5}
      - {center: [35.028, 16.594], radius: 1.5}
      - {center: [34.893, 15.1], radius: 1.5}
      - {center: [34.758, 13.606], radius: 1.5}
      - {center: [34.623, 12.112], radius: 1.5}
      - {center: [14.787, 25.952], radius: 1.5}
      - {center: [16.258, 25.82], radius: 1.5}
      - {center: [17.728, 25.687], radius: 1.5}
      - {center: [19.198, 25.554], radius: 1.5}
      - {center: [20.668, 25.421], radius: 1.5}
      - {center: [22.138, 25.289], radius: 1.5}
      - {center: [23.609, 25.156], radius: 1.5}
      - {center: [25.079, 25.023], radius: 1.5}
      - {center: [26.549, 24.89], radius: 1.5}
      - {center: [28.019, 24.758], radius: 1.5}
      - {center: [29.489, 24.625], radius: 1.5}
      - {center: [30.96, 24.492], radius: 1.5}
      - {center: [32.43, 24.359], radius: 1.5}
      - {center: [33.9, 24.227], radius: 1.5}
      - {center: [35.37, 24.094], radius: 1.5}
      - {center: [36.84, 23.961], radius: 1.5}
      - {center: [38.311, 23.828], radius: 1.5}
      - {center: [39.781, 23.696], radius: 1.5}
      - {center: [41.251, 23.563], radius: 1.5}
      - {center: [42.721, 23.43], radius: 1.5}
      - {center: [44.191, 23.297], radius: 1.5}
      - {center: [45.662, 23.165], radius: 1.5}
    oracle: {waypoints: [[31.86, 42.671], [11.25, 29.5], [10.0, 27.5], [9.875, 25.0], [10.75, 23.0], [19.875, 9.75], [21.375, 8.625], [24.25, 8.125], [26.375, 8.875], [29.625, 13.375], [29.685, 18.583]], planned_length: 65.3978, driven_length: 64.7721, optimal_time: 21.5907, step_limit: 130, oracle_steps: 75, min_clearance: 3.4558, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.1699, average_visibility: 6.6796, dispersion: 1.7338, characteristic_dimension: 8.1231, tortuosity: 2.704, trap_depth: 10.7274, score: 0.5206}
  - name: bay-hard-011
    dim: 2
    family: bay
    tier: hard
    step_limit: 130
    start: {position: [20.873, 8.815], heading: 1.563}
    target: {center: [23.575, 32.143], radius: 2.0}
    obstacles:
      - {center: [28.348, 25.55], radius: 1.5}
      - {center: [28.521, 27.04], radius: 1.5}
      - {center: [28.694, 28.53], radius: 1.5}
      - {center: [28.866, 30.02], radius: 1.5}
      - {center: [29.039, 31.51], radius: 1.5}
      - {center: [29.212, 33.0], radius: 1.5}
      - {center: [29.384, 34.49], radius: 1.5}
      - {center: [29.557, 35.98], radius: 1.5}
      - {center: [29.729, 37.47], radius: 1.5}
      - {center: [17.421, 26.816], radius: 1.5}
      - {center: [17.594, 28.306], radius: 1.5}
      - {center: [17.767, 29.796], radius: 1.5}
      - {center: [17.939, 31.286], radius: 1.5}
      - {center: [18.112, 32.776], radius: 1.5}
      - {center: [18.285, 34.266], radius: 1.5}
      - {center: [18.457, 35.756], radius: 1.5}
      - {center: [18.63, 37.246], radius: 1.5}
      - {center: [18.803, 38.736], radius: 1.5}
      - {center: [38.282, 24.399], radius: 1.5}
      - {center: [36.816, 24.569], radius: 1.5}
      - {center: [35.349, 24.739], radius: 1.5}
      - {center: [33.883, 24.909], radius: 1.5}
      - {center: [32.416, 25.078], radius: 1.5}
      - {center: [30.95, 25.248], radius: 1.5}
      - {center: [29.484, 25.418], radius: 1.5}
      - {center: [28.017, 25.588], radius: 1.5}
      - {center: [26.551, 25.758], radius: 1.5}
      - {center: [25.084, 25.928], radius: 1.5}
      - {center: [23.618, 26.098], radius: 1.5}
      - {center: [22.152, 26.268], radius: 1.5}
      - {center: [20.685, 26.438], radius: 1.5}
      - {center: [19.219, 26.607], radius: 1.5}
      - {center: [17.753, 26.777], radius: 1.5}
      - {center: [16.286, 26.947], radius: 1.5}
      - {center: [14.82, 27.117], radius: 1.5}
      - {center: [13.353, 27.287], radius: 1.5}
      - {center: [11.887, 27.457], radius: 1.5}
      - {center: [10.421, 27.627], radius: 1.5}
      - {center: [8.954, 27.797], radius: 1.5}
      - {center: [7.488, 27.967], radius: 1.5}
    oracle: {waypoints: [[20.873, 8.815], [3.125, 25.5], [2.5, 27.5], [2.875, 30.0], [4.5, 32.0], [15.75, 42.75], [18.375, 43.75], [20.75, 43.375], [22.25, 42.375], [23.875, 39.125], [23.575, 32.143]], planned_length: 64.7583, driven_length: 64.9793, optimal_time: 21.6598, step_limit: 130, oracle_steps: 74, min_clearance: 3.4007, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.2109, average_visibility: 6.512, dispersion: 2.3678, characteristic_dimension: 5.9882, tortuosity: 2.7576, trap_depth: 10.4773, score: 0.5701}
  - name: bay-hard-012
    dim: 2
    family: bay
    tier: hard
    step_limit: 131
    start: {position: [17.421, 40.276], heading: -1.137}
    target: {center: [29.23, 17.699], radius: 2.0}
    obstacles:
      - {center: [21.575, 20.466], radius: 1.5}
      - {center: [22.271, 19.137], radius: 1.5}
      - {center: [22.966, 17.808], radius: 1.5}
      - {center: [23.661, 16.479], radius: 1.5}
      - {center: [24.356, 15.15], radius: 1.5}
      - {center: [25.051, 13.821], radius: 1.5}
      - {center: [25.746, 12.491], radius: 1.5}
      - {center: [26.442, 11.162], radius: 1.5}
      - {center: [27.137, 9.833], radius: 1.5}
      - {center: [31.323, 25.564], radius: 1.5}
      - {center: [32.018, 24.235], radius: 1.5}
      - {center: [32.713, 22.906], radius: 1.5}
      - {center: [33.408, 21.577], radius: 1.5}
      - {center: [34.103, 20.248], radius: 1.5}
      - {center: [34.799, 18.919], radius: 1.5}
      - {center: [35.494, 17.589], radius: 1.5}
      - {center: [36.189, 16.26], radius: 1.5}
      - {center: [36.884, 14.931], radius: 1.5}
      - {center: [12.714, 15.832], radius: 1.5}
      - {center: [14.022, 16.516], radius: 1.5}
      - {center: [15.33, 17.2], radius: 1.5}
      - {center: [16.638, 17.884], radius: 1.5}
      - {center: [17.947, 18.568], radius: 1.5}
      - {center: [19.255, 19.253], radius: 1.5}
      - {center: [20.563, 19.937], radius: 1.5}
      - {center: [21.871, 20.621], radius: 1.5}
      - {center: [23.179, 21.305], radius: 1.5}
      - {center: [24.487, 21.989], radius: 1.5}
      - {center: [25.795, 22.673], radius: 1.5}
      - {center: [27.103, 23.357], radius: 1.5}
      - {center: [28.411, 24.042], radius: 1.5}
      - {center: [29.719, 24.726], radius: 1.5}
      - {center: [31.027, 25.41], radius: 1.5}
      - {center: [32.335, 26.094], radius: 1.5}
      - {center: [33.644, 26.778], radius: 1.5}
      - {center: [34.952, 27.462], radius: 1.5}
      - {center: [36.26, 28.147], radius: 1.5}
      - {center: [37.568, 28.831], radius: 1.5}
      - {center: [38.876, 29.515], radius: 1.5}
      - {center: [40.184, 30.199], radius: 1.5}
    oracle: {waypoints: [[17.421, 40.276], [42.75, 34.5], [44.0, 33.5], [45.125, 31.0], [41.5, 13.0], [39.5, 10.625], [37.75, 10.0], [35.5, 10.125], [33.5, 11.25], [29.23, 17.699]], planned_length: 65.9287, driven_length: 65.383, optimal_time: 21.7943, step_limit: 131, oracle_steps: 75, min_clearance: 3.2643, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.1871, average_visibility: 6.6439, dispersion: 2.1509, characteristic_dimension: 8.1205, tortuosity: 2.5876, trap_depth: 9.8213, score: 0.5268}
  - name: bay-hard-013
    dim: 2
    family: bay
    tier: hard
    step_limit: 130
    start: {position: [18.278, 40.843], heading: -1.299}
    target: {center: [24.937, 18.563], radius: 2.0}
    obstacles:
      - {center: [17.949, 22.737], radius: 1.5}
      - {center: [18.379, 21.3], radius: 1.5}
      - {center: [18.808, 19.862], radius: 1.5}
      - {center: [19.238, 18.425], radius: 1.5}
      - {center: [19.667, 16.988], radius: 1.5}
      - {center: [20.097, 15.551], radius: 1.5}
      - {center: [20.526, 14.114], radius: 1.5}
      - {center: [20.956, 12.676], radius: 1.5}
      - {center: [21.385, 11.239], radius: 1.5}
      - {center: [28.489, 25.887], radius: 1.5}
      - {center: [28.918, 24.449], radius: 1.5}
      - {center: [29.348, 23.012], radius: 1.5}
      - {center: [29.777, 21.575], radius: 1.5}
      - {center: [30.207, 20.138], radius: 1.5}
      - {center: [30.636, 18.701], radius: 1.5}
      - {center: [31.066, 17.264], radius: 1.5}
      - {center: [31.495, 15.826], radius: 1.5}
      - {center: [31.925, 14.389], radius: 1.5}
      - {center: [8.368, 19.873], radius: 1.5}
      - {center: [9.782, 20.296], radius: 1.5}
      - {center: [11.197, 20.719], radius: 1.5}
      - {center: [12.611, 21.141], radius: 1.5}
      - {center: [14.026, 21.564], radius: 1.5}
      - {center: [15.44, 21.987], radius: 1.5}
      - {center: [16.854, 22.41], radius: 1.5}
      - {center: [18.269, 22.832], radius: 1.5}
      - {center: [19.683, 23.255], radius: 1.5}
      - {center: [21.097, 23.678], radius: 1.5}
      - {center: [22.512, 24.1], radius: 1.5}
      - {center: [23.926, 24.523], radius: 1.5}
      - {center: [25.341, 24.946], radius: 1.5}
      - {center: [26.755, 25.368], radius: 1.5}
      - {center: [28.169, 25.791], radius: 1.5}
      - {center: [29.584, 26.214], radius: 1.5}
      - {center: [30.998, 26.637], radius: 1.5}
      - {center: [32.412, 27.059], radius: 1.5}
      - {center: [33.827, 27.482], radius: 1.5}
      - {center: [35.241, 27.905], radius: 1.5}
      - {center: [36.656, 28.327], radius: 1.5}
      - {center: [38.07, 28.75], radius: 1.5}
    oracle: {waypoints: [[18.278, 40.843], [3.875, 22.125], [3.375, 19.5], [4.25, 17.0], [15.375, 8.125], [21.75, 6.25], [23.875, 6.875], [25.5, 8.375], [26.375, 11.625], [24.937, 18.563]], planned_length: 64.6929, driven_length: 64.5806, optimal_time: 21.5269, step_limit: 130, oracle_steps: 74, min_clearance: 3.161, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.1843, average_visibility: 6.5845, dispersion: 2.2846, characteristic_dimension: 6.8694, tortuosity: 2.782, trap_depth: 10.4718, score: 0.5546}
  - name: bay-hard-014
    dim: 2
    family: bay
    tier: hard
    step_limit: 128
    start: {position: [13.317, 14.629], heading: 0.769}
    target: {center: [30.295, 28.788], radius: 2.0}
    obstacles:
      - {center: [29.21, 20.721], radius: 1.5}
      - {center: [30.362, 21.682], radius: 1.5}
      - {center: [31.514, 22.642], radius: 1.5}
      - {center: [32.666, 23.603], radius: 1.5}
      - {center: [33.818, 24.564], radius: 1.5}
      - {center: [34.97, 25.524], radius: 1.5}
      - {center: [36.122, 26.485], radius: 1.5}
      - {center: [37.274, 27.446], radius: 1.5}
      - {center: [38.426, 28.406], radius: 1.5}
      - {center: [22.165, 29.169], radius: 1.5}
      - {center: [23.317, 30.129], radius: 1.5}
      - {center: [24.469, 31.09], radius: 1.5}
      - {center: [25.621, 32.051], radius: 1.5}
      - {center: [26.773, 33.012], radius: 1.5}
      - {center: [27.925, 33.972], radius: 1.5}
      - {center: [29.077, 34.933], radius: 1.5}
      - {center: [30.229, 35.894], radius: 1.5}
      - {center: [31.381, 36.854], radius: 1.5}
      - {center: [35.615, 13.041], radius: 1.5}
      - {center: [34.669, 14.175], radius: 1.5}
      - {center: [33.724, 15.308], radius: 1.5}
      - {center: [32.778, 16.442], radius: 1.5}
      - {center: [31.833, 17.576], radius: 1.5}
      - {center: [30.887, 18.709], radius: 1.5}
      - {center: [29.942, 19.843], radius: 1.5}
      - {center: [28.996, 20.977], radius: 1.5}
      - {center: [28.051, 22.111], radius: 1.5}
      - {center: [27.106, 23.244], radius: 1.5}
      - {center: [26.16, 24.378], radius: 1.5}
      - {center: [25.215, 25.512], radius: 1.5}
      - {center: [24.269, 26.645], radius: 1.5}
      - {center: [23.324, 27.779], radius: 1.5}
      - {center: [22.378, 28.913], radius: 1.5}
      - {center: [21.433, 30.046], radius: 1.5}
      - {center: [20.487, 31.18], radius: 1.5}
      - {center: [19.542, 32.314], radius: 1.5}
      - {center: [18.597, 33.448], radius: 1.5}
      - {center: [17.651, 34.581], radius: 1.5}
      - {center: [16.706, 35.715], radius: 1.5}
      - {center: [15.76, 36.849], radius: 1.5}
    oracle: {waypoints: [[13.317, 14.629], [10.875, 38.0], [11.5, 39.5], [13.625, 41.375], [15.625, 41.875], [33.0, 41.625], [34.75, 40.625], [35.875, 39.125], [36.375, 37.125], [35.5, 34.0], [30.295, 28.788]], planned_length: 63.9588, driven_length: 63.8305, optimal_time: 21.2768, step_limit: 128, oracle_steps: 74, min_clearance: 3.4008, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.236, average_visibility: 6.6609, dispersion: 1.7821, characteristic_dimension: 8.124, tortuosity: 2.8931, trap_depth: 10.7487, score: 0.524}
  - name: bay-hard-015
    dim: 2
    family: bay
    tier: hard
    step_limit: 130
    start: {position: [38.938, 34.559], heading: -2.238}
    target: {center: [18.96, 23.058], radius: 2.0}
    obstacles:
      - {center: [21.415, 30.818], radius: 1.5}
      - {center: [20.115, 30.07], radius: 1.5}
      - {center: [18.815, 29.321], radius: 1.5}
      - {center: [17.515, 28.573], radius: 1.5}
      - {center: [16.215, 27.824], radius: 1.5}
      - {center: [14.916, 27.076], radius: 1.5}
      - {center: [13.616, 26.328], radius: 1.5}
      - {center: [12.316, 25.579], radius: 1.5}
      - {center: [11.016, 24.831], radius: 1.5}
      - {center: [26.904, 21.285], radius: 1.5}
      - {center: [25.604, 20.536], radius: 1.5}
      - {center: [24.304, 19.788], radius: 1.5}
      - {center: [23.004, 19.04], radius: 1.5}
      - {center: [21.704, 18.291], radius: 1.5}
      - {center: [20.404, 17.543], radius: 1.5}
      - {center: [19.104, 16.794], radius: 1.5}
      - {center: [17.804, 16.046], radius: 1.5}
      - {center: [16.504, 15.298], radius: 1.5}
      - {center: [16.426, 39.484], radius: 1.5}
      - {center: [17.163, 38.205], radius: 1.5}
      - {center: [17.899, 36.926], radius: 1.5}
      - {center: [18.636, 35.646], radius: 1.5}
      - {center: [19.372, 34.367], radius: 1.5}
      - {center: [20.109, 33.088], radius: 1.5}
      - {center: [20.845, 31.808], radius: 1.5}
      - {center: [21.582, 30.529], radius: 1.5}
      - {center: [22.318, 29.25], radius: 1.5}
      - {center: [23.055, 27.97], radius: 1.5}
      - {center: [23.791, 26.691], radius: 1.5}
      - {center: [24.528, 25.412], radius: 1.5}
      - {center: [25.264, 24.132], radius: 1.5}
      - {center: [26.001, 22.853], radius: 1.5}
      - {center: [26.737, 21.574], radius: 1.5}
      - {center: [27.474, 20.294], radius: 1.5}
      - {center: [28.21, 19.015], radius: 1.5}
      - {center: [28.947, 17.736], radius: 1.5}
      - {center: [29.683, 16.456], radius: 1.5}
      - {center: [30.42, 15.177], radius: 1.5}
      - {center: [31.156, 13.898], radius: 1.5}
      - {center: [31.893, 12.618], radius: 1.5}
    oracle: {waypoints: [[38.938, 34.559], [36.625, 11.0], [35.5, 9.125], [34.125, 8.125], [31.625, 7.625], [15.0, 10.5], [13.25, 11.5], [11.875, 13.375], [11.625, 16.5], [12.375, 18.125], [18.96, 23.058]], planned_length: 64.4735, driven_length: 64.8717, optimal_time: 21.6239, step_limit: 130, oracle_steps: 73, min_clearance: 3.5111, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.2396, average_visibility: 6.6774, dispersion: 1.7683, characteristic_dimension: 8.1024, tortuosity: 2.7969, trap_depth: 10.0498, score: 0.5216}
  - name: bay-hard-016
    dim: 2
    family: bay
    tier: hard
    step_limit: 130
    start: {position: [37.268, 13.992], heading: 2.358}
    target: {center: [19.424, 30.036], radius: 2.0}
    obstacles:
      - {center: [27.563, 30.114], radius: 1.5}
      - {center: [26.448, 31.117], radius: 1.5}
      - {center: [25.333, 32.12], radius: 1.5}
      - {center: [24.217, 33.123], radius: 1.5}
      - {center: [23.102, 34.125], radius: 1.5}
      - {center: [21.986, 35.128], radius: 1.5}
      - {center: [20.871, 36.131], radius: 1.5}
      - {center: [19.756, 37.134], radius: 1.5}
      - {center: [18.64, 38.137], radius: 1.5}
      - {center: [20.209, 21.934], radius: 1.5}
      - {center: [19.093, 22.937], radius: 1.5}
      - {center: [17.978, 23.94], radius: 1.5}
      - {center: [16.862, 24.943], radius: 1.5}
      - {center: [15.747, 25.946], radius: 1.5}
      - {center: [14.632, 26.949], radius: 1.5}
      - {center: [13.516, 27.952], radius: 1.5}
      - {center: [12.401, 28.954], radius: 1.5}
      - {center: [11.285, 29.957], radius: 1.5}
      - {center: [34.25, 37.55], radius: 1.5}
      - {center: [33.263, 36.452], radius: 1.5}
      - {center: [32.276, 35.354], radius: 1.5}
      - {center: [31.289, 34.257], radius: 1.5}
      - {center: [30.302, 33.159], radius: 1.5}
      - {center: [29.315, 32.061], radius: 1.5}
      - {center: [28.328, 30.964], radius: 1.5}
      - {center: [27.341, 29.866], radius: 1.5}
      - {center: [26.354, 28.768], radius: 1.5}
      - {center: [25.367, 27.67], radius: 1.5}
      - {center: [24.38, 26.573], radius: 1.5}
      - {center: [23.393, 25.475], radius: 1.5}
      - {center: [22.406, 24.377], radius: 1.5}
      - {center: [21.419, 23.28], radius: 1.5}
      - {center: [20.432, 22.182], radius: 1.5}
      - {center: [19.445, 21.084], radius: 1.5}
      - {center: [18.458, 19.986], radius: 1.5}
      - {center: [17.471, 18.889], radius: 1.5}
      - {center: [16.484, 17.791], radius: 1.5}
      - {center: [15.497, 16.693], radius: 1.5}
      - {center: [14.51, 15.596], radius: 1.5}
      - {center: [13.523, 14.498], radius: 1.5}
    oracle: {waypoints: [[37.268, 13.992], [39.125, 38.75], [38.5, 40.25], [37.0, 41.75], [35.0, 42.5], [18.25, 43.125], [15.75, 42.25], [14.375, 40.75], [13.75, 39.25], [13.875, 36.5], [19.424, 30.036]], planned_length: 65.052, driven_length: 64.5669, optimal_time: 21.5223, step_limit: 130, oracle_steps: 74, min_clearance: 3.3577, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.1824, average_visibility: 6.6755, dispersion: 1.8321, characteristic_dimension: 8.0408, tortuosity: 2.7109, trap_depth: 10.8579, score: 0.5237}
  - name: bay-hard-017
    dim: 2
    family: bay
    tier: hard
    step_limit: 130
    start: {position: [36.866, 36.797], heading: -1.843}
    target: {center: [19.517, 19.548], radius: 2.0}
    obstacles:
      - {center: [19.894, 27.679], radius: 1.5}
      - {center: [18.83, 26.621], radius: 1.5}
      - {center: [17.766, 25.564], radius: 1.5}
      - {center: [16.702, 24.506], radius: 1.5}
      - {center: [15.639, 23.448], radius: 1.5}
      - {center: [14.575, 22.391], radius: 1.5}
      - {center: [13.511, 21.333], radius: 1.5}
      - {center: [12.448, 20.276], radius: 1.5}
      - {center: [11.384, 19.218], radius: 1.5}
      - {center: [27.649, 19.878], radius: 1.5}
      - {center: [26.586, 18.821], radius: 1.5}
      - {center: [25.522, 17.763], radius: 1.5}
      - {center: [24.458, 16.705], radius: 1.5}
      - {center: [23.395, 15.648], radius: 1.5}
      - {center: [22.331, 14.59], radius: 1.5}
      - {center: [21.267, 13.533], radius: 1.5}
      - {center: [20.203, 12.475], radius: 1.5}
      - {center: [19.14, 11.417], radius: 1.5}
      - {center: [12.843, 34.77], radius: 1.5}
      - {center: [13.884, 33.723], radius: 1.5}
      - {center: [14.925, 32.677], radius: 1.5}
      - {center: [15.965, 31.63], radius: 1.5}
      - {center: [17.006, 30.583], radius: 1.5}
      - {center: [18.047, 29.536], radius: 1.5}
      - {center: [19.088, 28.489], radius: 1.5}
      - {center: [20.129, 27.442], radius: 1.5}
      - {center: [21.169, 26.396], radius: 1.5}
      - {center: [22.21, 25.349], radius: 1.5}
      - {center: [23.251, 24.302], radius: 1.5}
      - {center: [24.292, 23.255], radius: 1.5}
      - {center: [25.333, 22.208], radius: 1.5}
      - {center: [26.374, 21.161], radius: 1.5}
      - {center: [27.414, 20.115], radius: 1.5}
      - {center: [28.455, 19.068], radius: 1.5}
      - {center: [29.496, 18.021], radius: 1.5}
      - {center: [30.537, 16.974], radius: 1.5}
      - {center: [31.578, 15.927], radius: 1.5}
      - {center: [32.618, 14.881], radius: 1.5}
      - {center: [33.659, 13.834], radius: 1.5}
      - {center: [34.7, 12.787], radius: 1.5}
    oracle: {waypoints: [[36.866, 36.797], [11.625, 39.625], [9.5, 38.5], [8.125, 36.5], [6.375, 19.375], [6.625, 17.625], [8.5, 15.125], [10.75, 14.25], [13.375, 14.625], [19.517, 19.548]], planned_length: 65.2746, driven_length: 64.8894, optimal_time: 21.6298, step_limit: 130, oracle_steps: 76, min_clearance: 3.2602, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.1892, average_visibility: 6.6724, dispersion: 1.9924, characteristic_dimension: 7.9999, tortuosity: 2.6681, trap_depth: 10.8323, score: 0.5266}
  - name: bay-hard-018
    dim: 2
    family: bay
    tier: hard
    step_limit: 130
    start: {position: [10.988, 15.274], heading: 0.908}
    target: {center: [31.323, 27.645], radius: 2.0}
    obstacles:
      - {center: [29.056, 19.828], radius: 1.5}
      - {center: [30.337, 20.607], radius: 1.5}
      - {center: [31.619, 21.387], radius: 1.5}
      - {center: [32.9, 22.167], radius: 1.5}
      - {center: [34.182, 22.946], radius: 1.5}
      - {center: [35.463, 23.726], radius: 1.5}
      - {center: [36.745, 24.505], radius: 1.5}
      - {center: [38.026, 25.285], radius: 1.5}
      - {center: [39.308, 26.065], radius: 1.5}
      - {center: [23.339, 29.225], radius: 1.5}
      - {center: [24.62, 30.005], radius: 1.5}
      - {center: [25.902, 30.785], radius: 1.5}
      - {center: [27.183, 31.564], radius: 1.5}
      - {center: [28.465, 32.344], radius: 1.5}
      - {center: [29.746, 33.123], radius: 1.5}
      - {center: [31.028, 33.903], radius: 1.5}
      - {center: [32.309, 34.683], radius: 1.5}
      - {center: [33.591, 35.462], radius: 1.5}
      - {center: [34.253, 11.284], radius: 1.5}
      - {center: [33.486, 12.546], radius: 1.5}
      - {center: [32.719, 13.807], radius: 1.5}
      - {center: [31.951, 15.068], radius: 1.5}
      - {center: [31.184, 16.329], radius: 1.5}
      - {center: [30.417, 17.59], radius: 1.5}
      - {center: [29.65, 18.851], radius: 1.5}
      - {center: [28.883, 20.113], radius: 1.5}
      - {center: [28.115, 21.374], radius: 1.5}
      - {center: [27.348, 22.635], radius: 1.5}
      - {center: [26.581, 23.896], radius: 1.5}
      - {center: [25.814, 25.157], radius: 1.5}
      - {center: [25.046, 26.418], radius: 1.5}
      - {center: [24.279, 27.679], radius: 1.5}
      - {center: [23.512, 28.941], radius: 1.5}
      - {center: [22.745, 30.202], radius: 1.5}
      - {center: [21.977, 31.463], radius: 1.5}
      - {center: [21.21, 32.724], radius: 1.5}
      - {center: [20.443, 33.985], radius: 1.5}
      - {center: [19.676, 35.246], radius: 1.5}
      - {center: [18.909, 36.507], radius: 1.5}
      - {center: [18.141, 37.769], radius: 1.5}
    oracle: {waypoints: [[10.988, 15.274], [13.25, 38.875], [14.5, 41.25], [16.875, 42.625], [19.375, 42.625], [35.5, 40.125], [37.0, 39.125], [37.75, 38.25], [38.5, 36.5], [38.375, 34.0], [37.25, 32.0], [31.323, 27.645]], planned_length: 64.9669, driven_length: 64.8007, optimal_time: 21.6002, step_limit: 130, oracle_steps: 73, min_clearance: 3.5337, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.3372, average_visibility: 6.6803, dispersion: 1.7471, characteristic_dimension: 8.107, tortuosity: 2.7294, trap_depth: 10.1849, score: 0.5166}
  - name: bay-hard-019
    dim: 2
    family: bay
    tier: hard
    step_limit: 130
    start: {position: [39.58, 27.719], heading: 2.936}
    target: {center: [15.339, 28.076], radius: 2.0}
    obstacles:
      - {center: [21.419, 33.487], radius: 1.5}
      - {center: [19.919, 33.509], radius: 1.5}
      - {center: [18.42, 33.531], radius: 1.5}
      - {center: [16.92, 33.553], radius: 1.5}
      - {center: [15.42, 33.575], radius: 1.5}
      - {center: [13.92, 33.597], radius: 1.5}
      - {center: [12.42, 33.619], radius: 1.5}
      - {center: [10.92, 33.641], radius: 1.5}
      - {center: [9.421, 33.663], radius: 1.5}
      - {center: [21.257, 22.488], radius: 1.5}
      - {center: [19.758, 22.51], radius: 1.5}
      - {center: [18.258, 22.532], radius: 1.5}
      - {center: [16.758, 22.554], radius: 1.5}
      - {center: [15.258, 22.576], radius: 1.5}
      - {center: [13.758, 22.598], radius: 1.5}
      - {center: [12.258, 22.62], radius: 1.5}
      - {center: [10.759, 22.643], radius: 1.5}
      - {center: [9.259, 22.665], radius: 1.5}
      - {center: [21.566, 43.486], radius: 1.5}
      - {center: [21.545, 42.01], radius: 1.5}
      - {center: [21.523, 40.534], radius: 1.5}
      - {center: [21.501, 39.058], radius: 1.5}
      - {center: [21.479, 37.582], radius: 1.5}
      - {center: [21.458, 36.106], radius: 1.5}
      - {center: [21.436, 34.63], radius: 1.5}
      - {center: [21.414, 33.154], radius: 1.5}
      - {center: [21.393, 31.678], radius: 1.5}
      - {center: [21.371, 30.201], radius: 1.5}
      - {center: [21.349, 28.725], radius: 1.5}
      - {center: [21.327, 27.249], radius: 1.5}
      - {center: [21.306, 25.773], radius: 1.5}
      - {center: [21.284, 24.297], radius: 1.5}
      - {center: [21.262, 22.821], radius: 1.5}
      - {center: [21.241, 21.345], radius: 1.5}
      - {center: [21.219, 19.869], radius: 1.5}
      - {center: [21.197, 18.393], radius: 1.5}
      - {center: [21.175, 16.917], radius: 1.5}
      - {center: [21.154, 15.441], radius: 1.5}
      - {center: [21.132, 13.965], radius: 1.5}
      - {center: [21.11, 12.489], radius: 1.5}
    oracle: {waypoints: [[39.58, 27.719], [24.5, 8.75], [21.875, 7.5], [19.5, 7.75], [17.25, 9.25], [6.0, 18.875], [4.875, 20.25], [4.25, 22.625], [4.875, 25.125], [8.375, 27.625], [15.339, 28.076]], planned_length: 65.1272, driven_length: 64.7334, optimal_time: 21.5778, step_limit: 130, oracle_steps: 74, min_clearance: 3.288, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.0508, average_visibility: 6.6287, dispersion: 2.0305, characteristic_dimension: 7.7616, tortuosity: 2.6864, trap_depth: 10.7539, score: 0.5366}
  - name: bay-hard-020
    dim: 2
    family: bay
    tier: hard
    step_limit: 129
    start: {position: [10.559, 33.319], heading: -0.607}
    target: {center: [31.398, 22.437], radius: 2.0}
    obstacles:
      - {center: [23.534, 20.339], radius: 1.5}
      - {center: [24.864, 19.644], radius: 1.5}
      - {center: [26.193, 18.95], radius: 1.5}
      - {center: [27.523, 18.256], radius: 1.5}
      - {center: [28.853, 17.561], radius: 1.5}
      - {center: [30.182, 16.867], radius: 1.5}
      - {center: [31.512, 16.173], radius: 1.5}
      - {center: [32.841, 15.478], radius: 1.5}
      - {center: [34.171, 14.784], radius: 1.5}
      - {center: [28.626, 30.089], radius: 1.5}
      - {center: [29.955, 29.395], radius: 1.5}
      - {center: [31.285, 28.701], radius: 1.5}
      - {center: [32.615, 28.006], radius: 1.5}
      - {center: [33.944, 27.312], radius: 1.5}
      - {center: [35.274, 26.618], radius: 1.5}
      - {center: [36.603, 25.923], radius: 1.5}
      - {center: [37.933, 25.229], radius: 1.5}
      - {center: [39.263, 24.535], radius: 1.5}
      - {center: [18.905, 11.474], radius: 1.5}
      - {center: [19.589, 12.783], radius: 1.5}
      - {center: [20.272, 14.091], radius: 1.5}
      - {center: [20.955, 15.4], radius: 1.5}
      - {center: [21.638, 16.708], radius: 1.5}
      - {center: [22.322, 18.017], radius: 1.5}
      - {center: [23.005, 19.326], radius: 1.5}
      - {center: [23.688, 20.634], radius: 1.5}
      - {center: [24.372, 21.943], radius: 1.5}
      - {center: [25.055, 23.251], radius: 1.5}
      - {center: [25.738, 24.56], radius: 1.5}
      - {center: [26.422, 25.868], radius: 1.5}
      - {center: [27.105, 27.177], radius: 1.5}
      - {center: [27.788, 28.485], radius: 1.5}
      - {center: [28.471, 29.794], radius: 1.5}
      - {center: [29.155, 31.102], radius: 1.5}
      - {center: [29.838, 32.411], radius: 1.5}
      - {center: [30.521, 33.719], radius: 1.5}
      - {center: [31.205, 35.028], radius: 1.5}
      - {center: [31.888, 36.336], radius: 1.5}
      - {center: [32.571, 37.645], radius: 1.5}
      - {center: [33.254, 38.953], radius: 1.5}
    oracle: {waypoints: [[10.559, 33.319], [14.375, 9.25], [15.5, 7.75], [18.125, 6.5], [20.875, 6.875], [36.0, 10.125], [38.0, 11.5], [39.125, 14.0], [38.625, 17.125], [36.875, 19.0], [31.398, 22.437]], planned_length: 64.7619, driven_length: 64.4906, optimal_time: 21.4969, step_limit: 129, oracle_steps: 74, min_clearance: 3.4368, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.2685, average_visibility: 6.6744, dispersion: 1.8851, characteristic_dimension: 8.1188, tortuosity: 2.7547, trap_depth: 9.7507, score: 0.522}
  - name: bay-hard-021
    dim: 2
    family: bay
    tier: hard
    step_limit: 131
    start: {position: [13.327, 13.119], heading: 1.064}
    target: {center: [30.365, 30.461], radius: 2.0}
    obstacles:
      - {center: [30.084, 22.327], radius: 1.5}
      - {center: [31.135, 23.397], radius: 1.5}
      - {center: [32.186, 24.467], radius: 1.5}
      - {center: [33.238, 25.537], radius: 1.5}
      - {center: [34.289, 26.607], radius: 1.5}
      - {center: [35.34, 27.677], radius: 1.5}
      - {center: [36.391, 28.747], radius: 1.5}
      - {center: [37.442, 29.817], radius: 1.5}
      - {center: [38.494, 30.887], radius: 1.5}
      - {center: [22.237, 30.036], radius: 1.5}
      - {center: [23.288, 31.106], radius: 1.5}
      - {center: [24.34, 32.176], radius: 1.5}
      - {center: [25.391, 33.246], radius: 1.5}
      - {center: [26.442, 34.316], radius: 1.5}
      - {center: [27.493, 35.386], radius: 1.5}
      - {center: [28.544, 36.456], radius: 1.5}
      - {center: [29.596, 37.526], radius: 1.5}
      - {center: [30.647, 38.596], radius: 1.5}
      - {center: [37.217, 15.318], radius: 1.5}
      - {center: [36.164, 16.353], radius: 1.5}
      - {center: [35.111, 17.388], radius: 1.5}
      - {center: [34.058, 18.422], radius: 1.5}
      - {center: [33.005, 19.457], radius: 1.5}
      - {center: [31.952, 20.491], radius: 1.5}
      - {center: [30.899, 21.526], radius: 1.5}
      - {center: [29.846, 22.56], radius: 1.5}
      - {center: [28.793, 23.595], radius: 1.5}
      - {center: [27.74, 24.629], radius: 1.5}
      - {center: [26.687, 25.664], radius: 1.5}
      - {center: [25.634, 26.698], radius: 1.5}
      - {center: [24.581, 27.733], radius: 1.5}
      - {center: [23.528, 28.768], radius: 1.5}
      - {center: [22.475, 29.802], radius: 1.5}
      - {center: [21.422, 30.837], radius: 1.5}
      - {center: [20.369, 31.871], radius: 1.5}
      - {center: [19.316, 32.906], radius: 1.5}
      - {center: [18.263, 33.94], radius: 1.5}
      - {center: [17.21, 34.975], radius: 1.5}
      - {center: [16.157, 36.009], radius: 1.5}
      - {center: [15.104, 37.044], radius: 1.5}
    oracle: {waypoints: [[13.327, 13.119], [38.0, 10.375], [40.5, 11.5], [41.875, 13.5], [43.375, 32.0], [42.25, 34.25], [40.125, 35.625], [38.125, 35.875], [36.0, 35.25], [30.365, 30.461]], planned_length: 65.2267, driven_length: 65.3965, optimal_time: 21.7988, step_limit: 131, oracle_steps: 76, min_clearance: 3.3675, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.2756, average_visibility: 6.6715, dispersion: 1.9084, characteristic_dimension: 8.0008, tortuosity: 2.683, trap_depth: 10.7104, score: 0.5226}
  - name: bay-hard-022
    dim: 2
    family: bay
    tier: hard
    step_limit: 129
    start: {position: [12.783, 35.324], heading: -0.361}
    target: {center: [30.429, 19.963], radius: 2.0}
    obstacles:
      - {center: [22.292, 19.754], radius: 1.5}
      - {center: [23.423, 18.769], radius: 1.5}
      - {center: [24.555, 17.784], radius: 1.5}
      - {center: [25.686, 16.799], radius: 1.5}
      - {center: [26.817, 15.814], radius: 1.5}
      - {center: [27.949, 14.83], radius: 1.5}
      - {center: [29.08, 13.845], radius: 1.5}
      - {center: [30.211, 12.86], radius: 1.5}
      - {center: [31.343, 11.875], radius: 1.5}
      - {center: [29.514, 28.051], radius: 1.5}
      - {center: [30.646, 27.066], radius: 1.5}
      - {center: [31.777, 26.081], radius: 1.5}
      - {center: [32.909, 25.096], radius: 1.5}
      - {center: [34.04, 24.111], radius: 1.5}
      - {center: [35.171, 23.126], radius: 1.5}
      - {center: [36.303, 22.141], radius: 1.5}
      - {center: [37.434, 21.156], radius: 1.5}
      - {center: [38.565, 20.172], radius: 1.5}
      - {center: [15.726, 12.212], radius: 1.5}
      - {center: [16.695, 13.325], radius: 1.5}
      - {center: [17.664, 14.438], radius: 1.5}
      - {center: [18.634, 15.552], radius: 1.5}
      - {center: [19.603, 16.665], radius: 1.5}
      - {center: [20.572, 17.779], radius: 1.5}
      - {center: [21.542, 18.892], radius: 1.5}
      - {center: [22.511, 20.005], radius: 1.5}
      - {center: [23.48, 21.119], radius: 1.5}
      - {center: [24.449, 22.232], radius: 1.5}
      - {center: [25.419, 23.346], radius: 1.5}
      - {center: [26.388, 24.459], radius: 1.5}
      - {center: [27.357, 25.572], radius: 1.5}
      - {center: [28.326, 26.686], radius: 1.5}
      - {center: [29.296, 27.799], radius: 1.5}
      - {center: [30.265, 28.913], radius: 1.5}
      - {center: [31.234, 30.026], radius: 1.5}
      - {center: [32.203, 31.14], radius: 1.5}
      - {center: [33.173, 32.253], radius: 1.5}
      - {center: [34.142, 33.366], radius: 1.5}
      - {center: [35.111, 34.48], radius: 1.5}
      - {center: [36.08, 35.593], radius: 1.5}
    oracle: {waypoints: [[12.783, 35.324], [10.875, 11.0], [11.5, 9.5], [13.0, 8.0], [15.0, 7.25], [31.125, 6.875], [33.0, 7.125], [35.25, 8.75], [36.125, 10.375], [36.125, 13.375], [34.75, 15.625], [30.429, 19.963]], planned_length: 64.6828, driven_length: 64.0375, optimal_time: 21.3458, step_limit: 129, oracle_steps: 74, min_clearance: 3.358, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.2421, average_visibility: 6.672, dispersion: 1.9385, characteristic_dimension: 8.0706, tortuosity: 2.7648, trap_depth: 10.7869, score: 0.525}
  - name: bay-hard-023
    dim: 2
    family: bay
    tier: hard
    step_limit: 129
    start: {position: [17.529, 10.27], heading: 1.156}
    target: {center: [22.249, 33.357], radius: 2.0}
    obstacles:
      - {center: [26.436, 26.377], radius: 1.5}
      - {center: [26.736, 27.846], radius: 1.5}
      - {center: [27.037, 29.316], radius: 1.5}
      - {center: [27.337, 30.785], radius: 1.5}
      - {center: [27.637, 32.255], radius: 1.5}
      - {center: [27.938, 33.725], radius: 1.5}
      - {center: [28.238, 35.194], radius: 1.5}
      - {center: [28.539, 36.664], radius: 1.5}
      - {center: [28.839, 38.133], radius: 1.5}
      - {center: [15.659, 28.58], radius: 1.5}
      - {center: [15.959, 30.049], radius: 1.5}
      - {center: [16.259, 31.519], radius: 1.5}
      - {center: [16.56, 32.988], radius: 1.5}
      - {center: [16.86, 34.458], radius: 1.5}
      - {center: [17.161, 35.928], radius: 1.5}
      - {center: [17.461, 37.397], radius: 1.5}
      - {center: [17.762, 38.867], radius: 1.5}
      - {center: [18.062, 40.337], radius: 1.5}
      - {center: [36.233, 24.374], radius: 1.5}
      - {center: [34.787, 24.669], radius: 1.5}
      - {center: [33.341, 24.965], radius: 1.5}
      - {center: [31.894, 25.261], radius: 1.5}
      - {center: [30.448, 25.556], radius: 1.5}
      - {center: [29.002, 25.852], radius: 1.5}
      - {center: [27.555, 26.148], radius: 1.5}
      - {center: [26.109, 26.443], radius: 1.5}
      - {center: [24.663, 26.739], radius: 1.5}
      - {center: [23.217, 27.035], radius: 1.5}
      - {center: [21.77, 27.33], radius: 1.5}
      - {center: [20.324, 27.626], radius: 1.5}
      - {center: [18.878, 27.922], radius: 1.5}
      - {center: [17.431, 28.217], radius: 1.5}
      - {center: [15.985, 28.513], radius: 1.5}
      - {center: [14.539, 28.809], radius: 1.5}
      - {center: [13.093, 29.104], radius: 1.5}
      - {center: [11.646, 29.4], radius: 1.5}
      - {center: [10.2, 29.696], radius: 1.5}
      - {center: [8.754, 29.991], radius: 1.5}
      - {center: [7.308, 30.287], radius: 1.5}
      - {center: [5.861, 30.582], radius: 1.5}
    oracle: {waypoints: [[17.529, 10.27], [39.25, 20.375], [40.875, 22.5], [41.125, 25.5], [32.75, 41.25], [31.125, 42.625], [28.5, 43.125], [26.0, 42.25], [22.5, 36.875], [22.249, 33.357]], planned_length: 64.8709, driven_length: 64.3827, optimal_time: 21.4609, step_limit: 129, oracle_steps: 74, min_clearance: 3.3992, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.126, average_visibility: 6.6718, dispersion: 1.7548, characteristic_dimension: 8.1485, tortuosity: 2.7529, trap_depth: 10.556, score: 0.5232}
  - name: bay-hard-024
    dim: 2
    family: bay
    tier: hard
    step_limit: 131
    start: {position: [40.017, 20.89], heading: -3.129}
    target: {center: [18.061, 30.053], radius: 2.0}
    obstacles:
      - {center: [25.717, 32.818], radius: 1.5}
      - {center: [24.333, 33.395], radius: 1.5}
      - {center: [22.948, 33.973], radius: 1.5}
      - {center: [21.564, 34.551], radius: 1.5}
      - {center: [20.18, 35.128], radius: 1.5}
      - {center: [18.795, 35.706], radius: 1.5}
      - {center: [17.411, 36.284], radius: 1.5}
      - {center: [16.027, 36.862], radius: 1.5}
      - {center: [14.642, 37.439], radius: 1.5}
      - {center: [21.481, 22.666], radius: 1.5}
      - {center: [20.096, 23.244], radius: 1.5}
      - {center: [18.712, 23.822], radius: 1.5}
      - {center: [17.328, 24.399], radius: 1.5}
      - {center: [15.943, 24.977], radius: 1.5}
      - {center: [14.559, 25.555], radius: 1.5}
      - {center: [13.175, 26.132], radius: 1.5}
      - {center: [11.79, 26.71], radius: 1.5}
      - {center: [10.406, 27.288], radius: 1.5}
      - {center: [29.568, 42.046], radius: 1.5}
      - {center: [29.0, 40.684], radius: 1.5}
      - {center: [28.431, 39.322], radius: 1.5}
      - {center: [27.863, 37.959], radius: 1.5}
      - {center: [27.294, 36.597], radius: 1.5}
      - {center: [26.725, 35.235], radius: 1.5}
      - {center: [26.157, 33.872], radius: 1.5}
      - {center: [25.588, 32.51], radius: 1.5}
      - {center: [25.02, 31.148], radius: 1.5}
      - {center: [24.451, 29.785], radius: 1.5}
      - {center: [23.883, 28.423], radius: 1.5}
      - {center: [23.314, 27.061], radius: 1.5}
      - {center: [22.746, 25.699], radius: 1.5}
      - {center: [22.177, 24.336], radius: 1.5}
      - {center: [21.609, 22.974], radius: 1.5}
      - {center: [21.04, 21.612], radius: 1.5}
      - {center: [20.472, 20.249], radius: 1.5}
      - {center: [19.903, 18.887], radius: 1.5}
      - {center: [19.335, 17.525], radius: 1.5}
      - {center: [18.766, 16.162], radius: 1.5}
      - {center: [18.198, 14.8], radius: 1.5}
      - {center: [17.629, 13.438], radius: 1.5}
    oracle: {waypoints: [[40.017, 20.89], [33.875, 44.625], [33.0, 45.75], [30.375, 47.0], [28.25, 46.875], [12.25, 41.875], [10.5, 40.25], [9.75, 38.5], [9.875, 35.875], [11.5, 33.5], [18.061, 30.053]], planned_length: 64.9503, driven_length: 65.0975, optimal_time: 21.6992, step_limit: 131, oracle_steps: 75, min_clearance: 3.4201, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.3172, average_visibility: 6.5148, dispersion: 2.3831, characteristic_dimension: 6.4556, tortuosity: 2.73, trap_depth: 9.9161, score: 0.5594}
  - name: bay-hard-025
    dim: 2
    family: bay
    tier: hard
    step_limit: 131
    start: {position: [41.574, 29.172], heading: -2.898}
    target: {center: [16.709, 25.96], radius: 2.0}
    obstacles:
      - {center: [21.955, 32.183], radius: 1.5}
      - {center: [20.467, 31.991], radius: 1.5}
      - {center: [18.98, 31.799], radius: 1.5}
      - {center: [17.492, 31.607], radius: 1.5}
      - {center: [16.004, 31.414], radius: 1.5}
      - {center: [14.517, 31.222], radius: 1.5}
      - {center: [13.029, 31.03], radius: 1.5}
      - {center: [11.541, 30.838], radius: 1.5}
      - {center: [10.054, 30.646], radius: 1.5}
      - {center: [23.364, 21.274], radius: 1.5}
      - {center: [21.877, 21.082], radius: 1.5}
      - {center: [20.389, 20.889], radius: 1.5}
      - {center: [18.901, 20.697], radius: 1.5}
      - {center: [17.414, 20.505], radius: 1.5}
      - {center: [15.926, 20.313], radius: 1.5}
      - {center: [14.438, 20.121], radius: 1.5}
      - {center: [12.951, 19.929], radius: 1.5}
      - {center: [11.463, 19.736], radius: 1.5}
      - {center: [20.674, 42.101], radius: 1.5}
      - {center: [20.863, 40.637], radius: 1.5}
      - {center: [21.052, 39.173], radius: 1.5}
      - {center: [21.241, 37.709], radius: 1.5}
      - {center: [21.43, 36.245], radius: 1.5}
      - {center: [21.619, 34.781], radius: 1.5}
      - {center: [21.808, 33.317], radius: 1.5}
      - {center: [21.998, 31.853], radius: 1.5}
      - {center: [22.187, 30.389], radius: 1.5}
      - {center: [22.376, 28.925], radius: 1.5}
      - {center: [22.565, 27.46], radius: 1.5}
      - {center: [22.754, 25.996], radius: 1.5}
      - {center: [22.943, 24.532], radius: 1.5}
      - {center: [23.132, 23.068], radius: 1.5}
      - {center: [23.321, 21.604], radius: 1.5}
      - {center: [23.511, 20.14], radius: 1.5}
      - {center: [23.7, 18.676], radius: 1.5}
      - {center: [23.889, 17.212], radius: 1.5}
      - {center: [24.078, 15.748], radius: 1.5}
      - {center: [24.267, 14.284], radius: 1.5}
      - {center: [24.456, 12.82], radius: 1.5}
      - {center: [24.645, 11.356], radius: 1.5}
    oracle: {waypoints: [[41.574, 29.172], [23.5, 46.25], [21.75, 47.0], [19.125, 46.875], [17.0, 45.5], [5.625, 33.0], [5.0, 30.375], [5.875, 27.875], [9.0, 25.75], [16.709, 25.96]], planned_length: 65.6681, driven_length: 65.1111, optimal_time: 21.7037, step_limit: 131, oracle_steps: 75, min_clearance: 3.4424, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.1425, average_visibility: 6.5278, dispersion: 2.4091, characteristic_dimension: 6.4036, tortuosity: 2.6192, trap_depth: 10.6191, score: 0.5631}
  - name: bay-hard-026
    dim: 2
    family: bay
    tier: hard
    step_limit: 130
    start: {position: [15.532, 10.557], heading: 1.458}
    target: {center: [28.057, 31.699], radius: 2.0}
    obstacles:
      - {center: [29.731, 23.734], radius: 1.5}
      - {center: [30.495, 25.024], radius: 1.5}
      - {center: [31.26, 26.315], radius: 1.5}
      - {center: [32.024, 27.606], radius: 1.5}
      - {center: [32.789, 28.896], radius: 1.5}
      - {center: [33.553, 30.187], radius: 1.5}
      - {center: [34.318, 31.477], radius: 1.5}
      - {center: [35.082, 32.768], radius: 1.5}
      - {center: [35.847, 34.058], radius: 1.5}
      - {center: [20.267, 29.341], radius: 1.5}
      - {center: [21.031, 30.631], radius: 1.5}
      - {center: [21.796, 31.922], radius: 1.5}
      - {center: [22.56, 33.212], radius: 1.5}
      - {center: [23.325, 34.503], radius: 1.5}
      - {center: [24.089, 35.793], radius: 1.5}
      - {center: [24.854, 37.084], radius: 1.5}
      - {center: [25.618, 38.374], radius: 1.5}
      - {center: [26.383, 39.665], radius: 1.5}
      - {center: [38.334, 18.637], radius: 1.5}
      - {center: [37.064, 19.389], radius: 1.5}
      - {center: [35.794, 20.142], radius: 1.5}
      - {center: [34.524, 20.894], radius: 1.5}
      - {center: [33.254, 21.647], radius: 1.5}
      - {center: [31.984, 22.399], radius: 1.5}
      - {center: [30.714, 23.151], radius: 1.5}
      - {center: [29.444, 23.904], radius: 1.5}
      - {center: [28.174, 24.656], radius: 1.5}
      - {center: [26.904, 25.409], radius: 1.5}
      - {center: [25.634, 26.161], radius: 1.5}
      - {center: [24.364, 26.913], radius: 1.5}
      - {center: [23.093, 27.666], radius: 1.5}
      - {center: [21.823, 28.418], radius: 1.5}
      - {center: [20.553, 29.171], radius: 1.5}
      - {center: [19.283, 29.923], radius: 1.5}
      - {center: [18.013, 30.675], radius: 1.5}
      - {center: [16.743, 31.428], radius: 1.5}
      - {center: [15.473, 32.18], radius: 1.5}
      - {center: [14.203, 32.933], radius: 1.5}
      - {center: [12.933, 33.685], radius: 1.5}
      - {center: [11.663, 34.438], radius: 1.5}
    oracle: {waypoints: [[15.532, 10.557], [40.5, 14.125], [42.625, 16.0], [43.375, 18.125], [43.125, 20.125], [40.375, 36.25], [39.0, 38.0], [36.625, 39.0], [34.5, 38.875], [32.75, 38.0], [28.057, 31.699]], planned_length: 65.4268, driven_length: 64.8876, optimal_time: 21.6292, step_limit: 130, oracle_steps: 75, min_clearance: 3.3426, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.273, average_visibility: 6.6794, dispersion: 1.8479, characteristic_dimension: 8.1022, tortuosity: 2.6625, trap_depth: 9.8552, score: 0.5192}
  - name: bay-hard-027
    dim: 2
    family: bay
    tier: hard
    step_limit: 128
    start: {position: [13.048, 35.057], heading: -1.063}
    target: {center: [29.967, 20.951], radius: 2.0}
    obstacles:
      - {center: [21.837, 20.569], radius: 1.5}
      - {center: [22.989, 19.608], radius: 1.5}
      - {center: [24.141, 18.648], radius: 1.5}
      - {center: [25.293, 17.687], radius: 1.5}
      - {center: [26.445, 16.727], radius: 1.5}
      - {center: [27.597, 15.766], radius: 1.5}
      - {center: [28.75, 14.806], radius: 1.5}
      - {center: [29.902, 13.845], radius: 1.5}
      - {center: [31.054, 12.885], radius: 1.5}
      - {center: [28.881, 29.018], radius: 1.5}
      - {center: [30.033, 28.057], radius: 1.5}
      - {center: [31.185, 27.097], radius: 1.5}
      - {center: [32.337, 26.136], radius: 1.5}
      - {center: [33.489, 25.176], radius: 1.5}
      - {center: [34.641, 24.215], radius: 1.5}
      - {center: [35.794, 23.254], radius: 1.5}
      - {center: [36.946, 22.294], radius: 1.5}
      - {center: [38.098, 21.333], radius: 1.5}
      - {center: [15.433, 12.888], radius: 1.5}
      - {center: [16.379, 14.022], radius: 1.5}
      - {center: [17.324, 15.156], radius: 1.5}
      - {center: [18.269, 16.29], radius: 1.5}
      - {center: [19.214, 17.424], radius: 1.5}
      - {center: [20.16, 18.557], radius: 1.5}
      - {center: [21.105, 19.691], radius: 1.5}
      - {center: [22.05, 20.825], radius: 1.5}
      - {center: [22.996, 21.959], radius: 1.5}
      - {center: [23.941, 23.093], radius: 1.5}
      - {center: [24.886, 24.226], radius: 1.5}
      - {center: [25.832, 25.36], radius: 1.5}
      - {center: [26.777, 26.494], radius: 1.5}
      - {center: [27.722, 27.628], radius: 1.5}
      - {center: [28.668, 28.762], radius: 1.5}
      - {center: [29.613, 29.896], radius: 1.5}
      - {center: [30.558, 31.029], radius: 1.5}
      - {center: [31.503, 32.163], radius: 1.5}
      - {center: [32.449, 33.297], radius: 1.5}
      - {center: [33.394, 34.431], radius: 1.5}
      - {center: [34.339, 35.565], radius: 1.5}
      - {center: [35.285, 36.698], radius: 1.5}
    oracle: {waypoints: [[13.048, 35.057], [10.5, 12.0], [11.0, 10.5], [12.625, 8.75], [14.875, 7.875], [32.625, 8.125], [35.0, 9.75], [36.0, 12.125], [35.875, 14.25], [34.875, 16.125], [29.967, 20.951]], planned_length: 63.9241, driven_length: 63.9721, optimal_time: 21.324, step_limit: 128, oracle_steps: 72, min_clearance: 3.4145, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.2831, average_visibility: 6.6618, dispersion: 1.7821, characteristic_dimension: 8.1236, tortuosity: 2.9019, trap_depth: 10.7612, score: 0.5228}
  - name: bay-hard-028
    dim: 2
    family: bay
    tier: hard
    step_limit: 129
    start: {position: [12.922, 13.951], heading: 0.508}
    target: {center: [30.378, 29.609], radius: 2.0}
    obstacles:
      - {center: [29.584, 21.508], radius: 1.5}
      - {center: [30.701, 22.51], radius: 1.5}
      - {center: [31.817, 23.511], radius: 1.5}
      - {center: [32.934, 24.513], radius: 1.5}
      - {center: [34.05, 25.514], radius: 1.5}
      - {center: [35.167, 26.516], radius: 1.5}
      - {center: [36.284, 27.517], radius: 1.5}
      - {center: [37.4, 28.519], radius: 1.5}
      - {center: [38.517, 29.521], radius: 1.5}
      - {center: [22.239, 29.697], radius: 1.5}
      - {center: [23.356, 30.698], radius: 1.5}
      - {center: [24.472, 31.7], radius: 1.5}
      - {center: [25.589, 32.701], radius: 1.5}
      - {center: [26.706, 33.703], radius: 1.5}
      - {center: [27.822, 34.704], radius: 1.5}
      - {center: [28.939, 35.706], radius: 1.5}
      - {center: [30.055, 36.708], radius: 1.5}
      - {center: [31.172, 37.709], radius: 1.5}
      - {center: [36.261, 14.064], radius: 1.5}
      - {center: [35.275, 15.163], radius: 1.5}
      - {center: [34.29, 16.262], radius: 1.5}
      - {center: [33.304, 17.36], radius: 1.5}
      - {center: [32.318, 18.459], radius: 1.5}
      - {center: [31.333, 19.558], radius: 1.5}
      - {center: [30.347, 20.657], radius: 1.5}
      - {center: [29.361, 21.756], radius: 1.5}
      - {center: [28.376, 22.855], radius: 1.5}
      - {center: [27.39, 23.954], radius: 1.5}
      - {center: [26.404, 25.053], radius: 1.5}
      - {center: [25.419, 26.152], radius: 1.5}
      - {center: [24.433, 27.251], radius: 1.5}
      - {center: [23.447, 28.35], radius: 1.5}
      - {center: [22.462, 29.448], radius: 1.5}
      - {center: [21.476, 30.547], radius: 1.5}
      - {center: [20.49, 31.646], radius: 1.5}
      - {center: [19.505, 32.745], radius: 1.5}
      - {center: [18.519, 33.844], radius: 1.5}
      - {center: [17.533, 34.943], radius: 1.5}
      - {center: [16.548, 36.042], radius: 1.5}
      - {center: [15.562, 37.141], radius: 1.5}
    oracle: {waypoints: [[12.922, 13.951], [10.625, 38.0], [11.375, 39.875], [13.25, 41.625], [16.75, 42.0], [32.125, 42.625], [34.5, 41.5], [35.875, 39.5], [36.125, 37.0], [35.125, 34.625], [30.378, 29.609]], planned_length: 64.7009, driven_length: 64.1617, optimal_time: 21.3872, step_limit: 129, oracle_steps: 74, min_clearance: 3.4123, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.2056, average_visibility: 6.6677, dispersion: 1.7462, characteristic_dimension: 8.0433, tortuosity: 2.7591, trap_depth: 10.7556, score: 0.5225}
  - name: bay-hard-029
    dim: 2
    family: bay
    tier: hard
    step_limit: 129
    start: {position: [23.41, 41.091], heading: -1.753}
    target: {center: [27.862, 18.673], radius: 2.0}
    obstacles:
      - {center: [21.299, 23.487], radius: 1.5}
      - {center: [21.591, 22.015], radius: 1.5}
      - {center: [21.883, 20.544], radius: 1.5}
      - {center: [22.175, 19.073], radius: 1.5}
      - {center: [22.467, 17.602], radius: 1.5}
      - {center: [22.76, 16.13], radius: 1.5}
      - {center: [23.052, 14.659], radius: 1.5}
      - {center: [23.344, 13.188], radius: 1.5}
      - {center: [23.636, 11.716], radius: 1.5}
      - {center: [32.088, 25.629], radius: 1.5}
      - {center: [32.38, 24.158], radius: 1.5}
      - {center: [32.672, 22.687], radius: 1.5}
      - {center: [32.965, 21.215], radius: 1.5}
      - {center: [33.257, 19.744], radius: 1.5}
      - {center: [33.549, 18.273], radius: 1.5}
      - {center: [33.841, 16.802], radius: 1.5}
      - {center: [34.133, 15.33], radius: 1.5}
      - {center: [34.425, 13.859], radius: 1.5}
      - {center: [11.49, 21.539], radius: 1.5}
      - {center: [12.938, 21.826], radius: 1.5}
      - {center: [14.386, 22.114], radius: 1.5}
      - {center: [15.834, 22.401], radius: 1.5}
      - {center: [17.282, 22.689], radius: 1.5}
      - {center: [18.73, 22.977], radius: 1.5}
      - {center: [20.178, 23.264], radius: 1.5}
      - {center: [21.626, 23.552], radius: 1.5}
      - {center: [23.074, 23.839], radius: 1.5}
      - {center: [24.522, 24.127], radius: 1.5}
      - {center: [25.969, 24.414], radius: 1.5}
      - {center: [27.417, 24.702], radius: 1.5}
      - {center: [28.865, 24.989], radius: 1.5}
      - {center: [30.313, 25.277], radius: 1.5}
      - {center: [31.761, 25.564], radius: 1.5}
      - {center: [33.209, 25.852], radius: 1.5}
      - {center: [34.657, 26.139], radius: 1.5}
      - {center: [36.105, 26.427], radius: 1.5}
      - {center: [37.553, 26.714], radius: 1.5}
      - {center: [39.001, 27.002], radius: 1.5}
      - {center: [40.449, 27.289], radius: 1.5}
      - {center: [41.897, 27.577], radius: 1.5}
    oracle: {waypoints: [[23.41, 41.091], [7.125, 24.0], [6.5, 21.875], [6.875, 19.5], [9.125, 17.125], [21.625, 7.125], [24.25, 6.75], [26.75, 7.75], [28.5, 10.5], [27.862, 18.673]], planned_length: 64.3078, driven_length: 64.4139, optimal_time: 21.4713, step_limit: 129, oracle_steps: 73, min_clearance: 3.4106, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.2526, average_visibility: 6.6632, dispersion: 1.9305, characteristic_dimension: 8.1579, tortuosity: 2.8136, trap_depth: 10.5525, score: 0.5244}
  - name: bay-hard-030
    dim: 2
    family: bay
    tier: hard
    step_limit: 130
    start: {position: [40.549, 28.365], heading: 3.106}
    target: {center: [17.932, 23.173], radius: 2.0}
    obstacles:
      - {center: [22.55, 29.876], radius: 1.5}
      - {center: [21.088, 29.54], radius: 1.5}
      - {center: [19.626, 29.205], radius: 1.5}
      - {center: [18.164, 28.869], radius: 1.5}
      - {center: [16.702, 28.533], radius: 1.5}
      - {center: [15.24, 28.198], radius: 1.5}
      - {center: [13.778, 27.862], radius: 1.5}
      - {center: [12.316, 27.527], radius: 1.5}
      - {center: [10.854, 27.191], radius: 1.5}
      - {center: [25.011, 19.155], radius: 1.5}
      - {center: [23.549, 18.819], radius: 1.5}
      - {center: [22.087, 18.484], radius: 1.5}
      - {center: [20.625, 18.148], radius: 1.5}
      - {center: [19.163, 17.812], radius: 1.5}
      - {center: [17.701, 17.477], radius: 1.5}
      - {center: [16.239, 17.141], radius: 1.5}
      - {center: [14.777, 16.806], radius: 1.5}
      - {center: [13.315, 16.47], radius: 1.5}
      - {center: [20.312, 39.622], radius: 1.5}
      - {center: [20.643, 38.184], radius: 1.5}
      - {center: [20.973, 36.745], radius: 1.5}
      - {center: [21.303, 35.306], radius: 1.5}
      - {center: [21.633, 33.867], radius: 1.5}
      - {center: [21.964, 32.429], radius: 1.5}
      - {center: [22.294, 30.99], radius: 1.5}
      - {center: [22.624, 29.551], radius: 1.5}
      - {center: [22.955, 28.112], radius: 1.5}
      - {center: [23.285, 26.674], radius: 1.5}
      - {center: [23.615, 25.235], radius: 1.5}
      - {center: [23.945, 23.796], radius: 1.5}
      - {center: [24.276, 22.357], radius: 1.5}
      - {center: [24.606, 20.918], radius: 1.5}
      - {center: [24.936, 19.48], radius: 1.5}
      - {center: [25.267, 18.041], radius: 1.5}
      - {center: [25.597, 16.602], radius: 1.5}
      - {center: [25.927, 15.163], radius: 1.5}
      - {center: [26.257, 13.725], radius: 1.5}
      - {center: [26.588, 12.286], radius: 1.5}
      - {center: [26.918, 10.847], radius: 1.5}
      - {center: [27.248, 9.408], radius: 1.5}
    oracle: {waypoints: [[40.549, 28.365], [22.5, 44.125], [20.875, 44.625], [18.75, 44.375], [17.125, 43.5], [15.875, 42.0], [6.125, 28.875], [5.875, 26.625], [6.625, 24.5], [9.0, 22.5], [17.932, 23.173]], planned_length: 64.529, driven_length: 64.6653, optimal_time: 21.5551, step_limit: 130, oracle_steps: 74, min_clearance: 3.171, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.0385, average_visibility: 6.6428, dispersion: 2.2154, characteristic_dimension: 8.1169, tortuosity: 2.7808, trap_depth: 10.5591, score: 0.5372}
  - name: bay-hard-031
    dim: 2
    family: bay
    tier: hard
    step_limit: 130
    start: {position: [9.422, 17.23], heading: 0.7}
    target: {center: [32.462, 25.027], radius: 2.0}
    obstacles:
      - {center: [28.542, 17.894], radius: 1.5}
      - {center: [29.962, 18.375], radius: 1.5}
      - {center: [31.383, 18.855], radius: 1.5}
      - {center: [32.804, 19.336], radius: 1.5}
      - {center: [34.225, 19.817], radius: 1.5}
      - {center: [35.646, 20.298], radius: 1.5}
      - {center: [37.067, 20.779], radius: 1.5}
      - {center: [38.488, 21.259], radius: 1.5}
      - {center: [39.908, 21.74], radius: 1.5}
      - {center: [25.016, 28.313], radius: 1.5}
      - {center: [26.437, 28.794], radius: 1.5}
      - {center: [27.857, 29.275], radius: 1.5}
      - {center: [29.278, 29.756], radius: 1.5}
      - {center: [30.699, 30.237], radius: 1.5}
      - {center: [32.12, 30.717], radius: 1.5}
      - {center: [33.541, 31.198], radius: 1.5}
      - {center: [34.962, 31.679], radius: 1.5}
      - {center: [36.382, 32.16], radius: 1.5}
      - {center: [31.747, 8.421], radius: 1.5}
      - {center: [31.274, 9.82], radius: 1.5}
      - {center: [30.801, 11.218], radius: 1.5}
      - {center: [30.327, 12.616], radius: 1.5}
      - {center: [29.854, 14.015], radius: 1.5}
      - {center: [29.381, 15.413], radius: 1.5}
      - {center: [28.908, 16.811], radius: 1.5}
      - {center: [28.435, 18.21], radius: 1.5}
      - {center: [27.962, 19.608], radius: 1.5}
      - {center: [27.488, 21.006], radius: 1.5}
      - {center: [27.015, 22.404], radius: 1.5}
      - {center: [26.542, 23.803], radius: 1.5}
      - {center: [26.069, 25.201], radius: 1.5}
      - {center: [25.596, 26.599], radius: 1.5}
      - {center: [25.122, 27.998], radius: 1.5}
      - {center: [24.649, 29.396], radius: 1.5}
      - {center: [24.176, 30.794], radius: 1.5}
      - {center: [23.703, 32.193], radius: 1.5}
      - {center: [23.23, 33.591], radius: 1.5}
      - {center: [22.757, 34.989], radius: 1.5}
      - {center: [22.283, 36.388], radius: 1.5}
      - {center: [21.81, 37.786], radius: 1.5}
    oracle: {waypoints: [[9.422, 17.23], [30.25, 3.625], [33.25, 3.625], [34.75, 4.375], [36.125, 6.0], [44.625, 20.0], [44.875, 22.375], [43.75, 25.0], [41.5, 26.5], [38.75, 26.625], [32.462, 25.027]], planned_length: 65.2507, driven_length: 64.9771, optimal_time: 21.659, step_limit: 130, oracle_steps: 74, min_clearance: 3.4153, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.2961, average_visibility: 6.5617, dispersion: 2.4411, characteristic_dimension: 6.9212, tortuosity: 2.6826, trap_depth: 10.1285, score: 0.552}
  - name: bay-hard-032
    dim: 2
    family: bay
    tier: hard
    step_limit: 131
    start: {position: [41.266, 27.193], heading: -3.053}
    target: {center: [16.007, 28.088], radius: 2.0}
    obstacles:
      - {center: [22.198, 33.372], radius: 1.5}
      - {center: [20.698, 33.425], radius: 1.5}
      - {center: [19.199, 33.478], radius: 1.5}
      - {center: [17.7, 33.531], radius: 1.5}
      - {center: [16.201, 33.584], radius: 1.5}
      - {center: [14.702, 33.637], radius: 1.5}
      - {center: [13.203, 33.691], radius: 1.5}
      - {center: [11.704, 33.744], radius: 1.5}
      - {center: [10.205, 33.797], radius: 1.5}
      - {center: [21.808, 22.379], radius: 1.5}
      - {center: [20.309, 22.432], radius: 1.5}
      - {center: [18.81, 22.485], radius: 1.5}
      - {center: [17.311, 22.538], radius: 1.5}
      - {center: [15.812, 22.591], radius: 1.5}
      - {center: [14.313, 22.644], radius: 1.5}
      - {center: [12.814, 22.697], radius: 1.5}
      - {center: [11.315, 22.75], radius: 1.5}
      - {center: [9.816, 22.804], radius: 1.5}
      - {center: [22.551, 43.366], radius: 1.5}
      - {center: [22.499, 41.89], radius: 1.5}
      - {center: [22.447, 40.415], radius: 1.5}
      - {center: [22.395, 38.94], radius: 1.5}
      - {center: [22.342, 37.465], radius: 1.5}
      - {center: [22.29, 35.989], radius: 1.5}
      - {center: [22.238, 34.514], radius: 1.5}
      - {center: [22.186, 33.039], radius: 1.5}
      - {center: [22.133, 31.564], radius: 1.5}
      - {center: [22.081, 30.088], radius: 1.5}
      - {center: [22.029, 28.613], radius: 1.5}
      - {center: [21.977, 27.138], radius: 1.5}
      - {center: [21.925, 25.663], radius: 1.5}
      - {center: [21.872, 24.187], radius: 1.5}
      - {center: [21.82, 22.712], radius: 1.5}
      - {center: [21.768, 21.237], radius: 1.5}
      - {center: [21.716, 19.762], radius: 1.5}
      - {center: [21.663, 18.286], radius: 1.5}
      - {center: [21.611, 16.811], radius: 1.5}
      - {center: [21.559, 15.336], radius: 1.5}
      - {center: [21.507, 13.86], radius: 1.5}
      - {center: [21.454, 12.385], radius: 1.5}
    oracle: {waypoints: [[41.266, 27.193], [24.5, 8.375], [23.0, 7.625], [19.875, 7.625], [17.5, 9.25], [6.0, 19.5], [4.875, 22.0], [5.0, 24.25], [6.125, 26.25], [10.375, 28.125], [16.007, 28.088]], planned_length: 65.8552, driven_length: 65.4232, optimal_time: 21.8077, step_limit: 131, oracle_steps: 74, min_clearance: 3.4116, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.143, average_visibility: 6.6543, dispersion: 1.9774, characteristic_dimension: 8.0183, tortuosity: 2.6056, trap_depth: 10.6922, score: 0.5263}
  - name: bay-hard-033
    dim: 2
    family: bay
    tier: hard
    step_limit: 132
    start: {position: [9.63, 32.077], heading: 0.091}
    target: {center: [32.191, 21.719], radius: 2.0}
    obstacles:
      - {center: [24.443, 19.224], radius: 1.5}
      - {center: [25.806, 18.599], radius: 1.5}
      - {center: [27.17, 17.973], radius: 1.5}
      - {center: [28.533, 17.347], radius: 1.5}
      - {center: [29.896, 16.721], radius: 1.5}
      - {center: [31.259, 16.095], radius: 1.5}
      - {center: [32.622, 15.469], radius: 1.5}
      - {center: [33.986, 14.843], radius: 1.5}
      - {center: [35.349, 14.218], radius: 1.5}
      - {center: [29.033, 29.221], radius: 1.5}
      - {center: [30.396, 28.595], radius: 1.5}
      - {center: [31.759, 27.969], radius: 1.5}
      - {center: [33.122, 27.344], radius: 1.5}
      - {center: [34.486, 26.718], radius: 1.5}
      - {center: [35.849, 26.092], radius: 1.5}
      - {center: [37.212, 25.466], radius: 1.5}
      - {center: [38.575, 24.84], radius: 1.5}
      - {center: [39.938, 24.214], radius: 1.5}
      - {center: [20.271, 10.136], radius: 1.5}
      - {center: [20.887, 11.478], radius: 1.5}
      - {center: [21.503, 12.82], radius: 1.5}
      - {center: [22.119, 14.161], radius: 1.5}
      - {center: [22.734, 15.503], radius: 1.5}
      - {center: [23.35, 16.844], radius: 1.5}
      - {center: [23.966, 18.186], radius: 1.5}
      - {center: [24.582, 19.527], radius: 1.5}
      - {center: [25.198, 20.869], radius: 1.5}
      - {center: [25.814, 22.21], radius: 1.5}
      - {center: [26.43, 23.552], radius: 1.5}
      - {center: [27.046, 24.894], radius: 1.5}
      - {center: [27.662, 26.235], radius: 1.5}
      - {center: [28.278, 27.577], radius: 1.5}
      - {center: [28.894, 28.918], radius: 1.5}
      - {center: [29.51, 30.26], radius: 1.5}
      - {center: [30.126, 31.601], radius: 1.5}
      - {center: [30.741, 32.943], radius: 1.5}
      - {center: [31.357, 34.284], radius: 1.5}
      - {center: [31.973, 35.626], radius: 1.5}
      - {center: [32.589, 36.968], radius: 1.5}
      - {center: [33.205, 38.309], radius: 1.5}
    oracle: {waypoints: [[9.63, 32.077], [15.875, 7.75], [18.0, 5.625], [19.875, 5.125], [21.875, 5.375], [37.875, 9.875], [39.375, 11.25], [40.25, 13.125], [40.125, 15.75], [39.25, 17.375], [33.375, 21.625], [32.191, 21.719]], planned_length: 65.7142, driven_length: 65.706, optimal_time: 21.902, step_limit: 132, oracle_steps: 76, min_clearance: 3.4115, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.2959, average_visibility: 6.6522, dispersion: 2.0833, characteristic_dimension: 8.0214, tortuosity: 2.6471, trap_depth: 9.6845, score: 0.5249}
  - name: bay-hard-034
    dim: 2
    family: bay
    tier: hard
    step_limit: 132
    start: {position: [21.878, 10.168], heading: 1.662}
    target: {center: [22.917, 34.556], radius: 2.0}
    obstacles:
      - {center: [28.156, 28.328], radius: 1.5}
      - {center: [28.22, 29.826], radius: 1.5}
      - {center: [28.284, 31.325], radius: 1.5}
      - {center: [28.348, 32.824], radius: 1.5}
      - {center: [28.412, 34.322], radius: 1.5}
      - {center: [28.475, 35.821], radius: 1.5}
      - {center: [28.539, 37.32], radius: 1.5}
      - {center: [28.603, 38.818], radius: 1.5}
      - {center: [28.667, 40.317], radius: 1.5}
      - {center: [17.166, 28.796], radius: 1.5}
      - {center: [17.23, 30.295], radius: 1.5}
      - {center: [17.294, 31.793], radius: 1.5}
      - {center: [17.358, 33.292], radius: 1.5}
      - {center: [17.422, 34.79], radius: 1.5}
      - {center: [17.485, 36.289], radius: 1.5}
      - {center: [17.549, 37.788], radius: 1.5}
      - {center: [17.613, 39.286], radius: 1.5}
      - {center: [17.677, 40.785], radius: 1.5}
      - {center: [38.147, 27.902], radius: 1.5}
      - {center: [36.672, 27.965], radius: 1.5}
      - {center: [35.197, 28.028], radius: 1.5}
      - {center: [33.723, 28.091], radius: 1.5}
      - {center: [32.248, 28.153], radius: 1.5}
      - {center: [30.773, 28.216], radius: 1.5}
      - {center: [29.298, 28.279], radius: 1.5}
      - {center: [27.823, 28.342], radius: 1.5}
      - {center: [26.348, 28.405], radius: 1.5}
      - {center: [24.873, 28.468], radius: 1.5}
      - {center: [23.399, 28.53], radius: 1.5}
      - {center: [21.924, 28.593], radius: 1.5}
      - {center: [20.449, 28.656], radius: 1.5}
      - {center: [18.974, 28.719], radius: 1.5}
      - {center: [17.499, 28.782], radius: 1.5}
      - {center: [16.024, 28.845], radius: 1.5}
      - {center: [14.55, 28.907], radius: 1.5}
      - {center: [13.075, 28.97], radius: 1.5}
      - {center: [11.6, 29.033], radius: 1.5}
      - {center: [10.125, 29.096], radius: 1.5}
      - {center: [8.65, 29.159], radius: 1.5}
      - {center: [7.175, 29.221], radius: 1.5}
    oracle: {waypoints: [[21.878, 10.168], [3.5, 25.75], [2.25, 28.25], [2.375, 30.625], [3.375, 32.5], [14.25, 44.5], [16.875, 45.75], [19.0, 45.625], [20.75, 44.75], [22.875, 40.625], [22.917, 34.556]], planned_length: 65.2896, driven_length: 65.6248, optimal_time: 21.8749, step_limit: 132, oracle_steps: 74, min_clearance: 3.2947, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.0492, average_visibility: 6.4395, dispersion: 2.5551, characteristic_dimension: 5.6758, tortuosity: 2.6747, trap_depth: 10.826, score: 0.5834}
  - name: bay-hard-035
    dim: 2
    family: bay
    tier: hard
    step_limit: 132
    start: {position: [17.598, 8.635], heading: 1.524}
    target: {center: [25.021, 32.658], radius: 2.0}
    obstacles:
      - {center: [28.504, 25.302], radius: 1.5}
      - {center: [28.947, 26.735], radius: 1.5}
      - {center: [29.39, 28.168], radius: 1.5}
      - {center: [29.833, 29.601], radius: 1.5}
      - {center: [30.276, 31.034], radius: 1.5}
      - {center: [30.719, 32.467], radius: 1.5}
      - {center: [31.161, 33.901], radius: 1.5}
      - {center: [31.604, 35.334], radius: 1.5}
      - {center: [32.047, 36.767], radius: 1.5}
      - {center: [17.995, 28.549], radius: 1.5}
      - {center: [18.438, 29.982], radius: 1.5}
      - {center: [18.88, 31.415], radius: 1.5}
      - {center: [19.323, 32.848], radius: 1.5}
      - {center: [19.766, 34.281], radius: 1.5}
      - {center: [20.209, 35.715], radius: 1.5}
      - {center: [20.652, 37.148], radius: 1.5}
      - {center: [21.094, 38.581], radius: 1.5}
      - {center: [21.537, 40.014], radius: 1.5}
      - {center: [38.059, 22.35], radius: 1.5}
      - {center: [36.648, 22.785], radius: 1.5}
      - {center: [35.238, 23.221], radius: 1.5}
      - {center: [33.828, 23.657], radius: 1.5}
      - {center: [32.417, 24.093], radius: 1.5}
      - {center: [31.007, 24.529], radius: 1.5}
      - {center: [29.596, 24.964], radius: 1.5}
      - {center: [28.186, 25.4], radius: 1.5}
      - {center: [26.776, 25.836], radius: 1.5}
      - {center: [25.365, 26.272], radius: 1.5}
      - {center: [23.955, 26.707], radius: 1.5}
      - {center: [22.544, 27.143], radius: 1.5}
      - {center: [21.134, 27.579], radius: 1.5}
      - {center: [19.724, 28.015], radius: 1.5}
      - {center: [18.313, 28.45], radius: 1.5}
      - {center: [16.903, 28.886], radius: 1.5}
      - {center: [15.492, 29.322], radius: 1.5}
      - {center: [14.082, 29.758], radius: 1.5}
      - {center: [12.672, 30.194], radius: 1.5}
      - {center: [11.261, 30.629], radius: 1.5}
      - {center: [9.851, 31.065], radius: 1.5}
      - {center: [8.44, 31.501], radius: 1.5}
    oracle: {waypoints: [[17.598, 8.635], [3.625, 30.125], [3.625, 32.875], [4.625, 34.75], [6.0, 35.875], [19.875, 44.75], [22.125, 45.0], [24.25, 44.25], [25.75, 42.75], [26.5, 40.625], [25.021, 32.658]], planned_length: 65.7507, driven_length: 65.5249, optimal_time: 21.8416, step_limit: 132, oracle_steps: 73, min_clearance: 3.3137, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.2696, average_visibility: 6.5657, dispersion: 2.4151, characteristic_dimension: 6.9441, tortuosity: 2.615, trap_depth: 10.2173, score: 0.5502}
  - name: bay-hard-036
    dim: 2
    family: bay
    tier: hard
    step_limit: 131
    start: {position: [14.851, 11.273], heading: 0.85}
    target: {center: [29.192, 31.398], radius: 2.0}
    obstacles:
      - {center: [30.189, 23.32], radius: 1.5}
      - {center: [31.059, 24.541], radius: 1.5}
      - {center: [31.93, 25.763], radius: 1.5}
      - {center: [32.8, 26.985], radius: 1.5}
      - {center: [33.671, 28.206], radius: 1.5}
      - {center: [34.541, 29.428], radius: 1.5}
      - {center: [35.412, 30.649], radius: 1.5}
      - {center: [36.282, 31.871], radius: 1.5}
      - {center: [37.153, 33.092], radius: 1.5}
      - {center: [21.231, 29.703], radius: 1.5}
      - {center: [22.101, 30.925], radius: 1.5}
      - {center: [22.972, 32.147], radius: 1.5}
      - {center: [23.842, 33.368], radius: 1.5}
      - {center: [24.713, 34.59], radius: 1.5}
      - {center: [25.583, 35.811], radius: 1.5}
      - {center: [26.454, 37.033], radius: 1.5}
      - {center: [27.324, 38.254], radius: 1.5}
      - {center: [28.195, 39.476], radius: 1.5}
      - {center: [38.333, 17.517], radius: 1.5}
      - {center: [37.131, 18.373], radius: 1.5}
      - {center: [35.928, 19.23], radius: 1.5}
      - {center: [34.726, 20.087], radius: 1.5}
      - {center: [33.524, 20.943], radius: 1.5}
      - {center: [32.322, 21.8], radius: 1.5}
      - {center: [31.12, 22.657], radius: 1.5}
      - {center: [29.917, 23.513], radius: 1.5}
      - {center: [28.715, 24.37], radius: 1.5}
      - {center: [27.513, 25.227], radius: 1.5}
      - {center: [26.311, 26.083], radius: 1.5}
      - {center: [25.109, 26.94], radius: 1.5}
      - {center: [23.907, 27.797], radius: 1.5}
      - {center: [22.704, 28.653], radius: 1.5}
      - {center: [21.502, 29.51], radius: 1.5}
      - {center: [20.3, 30.367], radius: 1.5}
      - {center: [19.098, 31.223], radius: 1.5}
      - {center: [17.896, 32.08], radius: 1.5}
      - {center: [16.693, 32.937], radius: 1.5}
      - {center: [15.491, 33.793], radius: 1.5}
      - {center: [14.289, 34.65], radius: 1.5}
      - {center: [13.087, 35.507], radius: 1.5}
    oracle: {waypoints: [[14.851, 11.273], [40.25, 12.875], [41.75, 13.875], [42.5, 14.75], [43.25, 16.5], [43.125, 19.0], [41.875, 34.75], [40.75, 36.625], [39.0, 37.75], [37.375, 38.125], [35.625, 37.875], [33.375, 36.375], [29.192, 31.398]], planned_length: 65.5193, driven_length: 65.2541, optimal_time: 21.7514, step_limit: 131, oracle_steps: 74, min_clearance: 3.3031, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.2543, average_visibility: 6.6756, dispersion: 1.8409, characteristic_dimension: 8.1155, tortuosity: 2.6513, trap_depth: 10.5733, score: 0.5192}
  - name: bay-hard-037
    dim: 2
    family: bay
    tier: hard
    step_limit: 128
    start: {position: [15.222, 12.582], heading: 1.067}
    target: {center: [29.432, 30.067], radius: 2.0}
    obstacles:
      - {center: [29.916, 21.942], radius: 1.5}
      - {center: [30.862, 23.106], radius: 1.5}
      - {center: [31.808, 24.27], radius: 1.5}
      - {center: [32.754, 25.434], radius: 1.5}
      - {center: [33.7, 26.598], radius: 1.5}
      - {center: [34.646, 27.762], radius: 1.5}
      - {center: [35.592, 28.926], radius: 1.5}
      - {center: [36.538, 30.09], radius: 1.5}
      - {center: [37.484, 31.254], radius: 1.5}
      - {center: [21.379, 28.879], radius: 1.5}
      - {center: [22.325, 30.043], radius: 1.5}
      - {center: [23.271, 31.207], radius: 1.5}
      - {center: [24.217, 32.371], radius: 1.5}
      - {center: [25.163, 33.535], radius: 1.5}
      - {center: [26.109, 34.699], radius: 1.5}
      - {center: [27.055, 35.863], radius: 1.5}
      - {center: [28.001, 37.028], radius: 1.5}
      - {center: [28.948, 38.192], radius: 1.5}
      - {center: [37.676, 15.635], radius: 1.5}
      - {center: [36.53, 16.566], radius: 1.5}
      - {center: [35.385, 17.497], radius: 1.5}
      - {center: [34.239, 18.428], radius: 1.5}
      - {center: [33.094, 19.359], radius: 1.5}
      - {center: [31.948, 20.29], radius: 1.5}
      - {center: [30.802, 21.221], radius: 1.5}
      - {center: [29.657, 22.152], radius: 1.5}
      - {center: [28.511, 23.083], radius: 1.5}
      - {center: [27.366, 24.014], radius: 1.5}
      - {center: [26.22, 24.945], radius: 1.5}
      - {center: [25.075, 25.876], radius: 1.5}
      - {center: [23.929, 26.807], radius: 1.5}
      - {center: [22.783, 27.738], radius: 1.5}
      - {center: [21.638, 28.669], radius: 1.5}
      - {center: [20.492, 29.6], radius: 1.5}
      - {center: [19.347, 30.531], radius: 1.5}
      - {center: [18.201, 31.462], radius: 1.5}
      - {center: [17.056, 32.393], radius: 1.5}
      - {center: [15.91, 33.324], radius: 1.5}
      - {center: [14.764, 34.255], radius: 1.5}
      - {center: [13.619, 35.186], radius: 1.5}
    oracle: {waypoints: [[15.222, 12.582], [37.625, 10.625], [39.25, 10.875], [41.0, 11.875], [42.375, 13.875], [42.625, 16.375], [42.375, 32.375], [41.5, 34.25], [39.5, 35.875], [36.25, 36.125], [34.125, 35.0], [29.432, 30.067]], planned_length: 64.2083, driven_length: 63.78, optimal_time: 21.26, step_limit: 128, oracle_steps: 73, min_clearance: 3.5454, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.2626, average_visibility: 6.67, dispersion: 1.7674, characteristic_dimension: 8.1177, tortuosity: 2.8498, trap_depth: 10.7014, score: 0.5219}
  - name: bay-hard-038
    dim: 2
    family: bay
    tier: hard
    step_limit: 130
    start: {position: [13.216, 36.448], heading: -0.627}
    target: {center: [30.329, 19.823], radius: 2.0}
    obstacles:
      - {center: [22.193, 20.059], radius: 1.5}
      - {center: [23.269, 19.014], radius: 1.5}
      - {center: [24.344, 17.969], radius: 1.5}
      - {center: [25.42, 16.923], radius: 1.5}
      - {center: [26.496, 15.878], radius: 1.5}
      - {center: [27.572, 14.833], radius: 1.5}
      - {center: [28.648, 13.788], radius: 1.5}
      - {center: [29.724, 12.743], radius: 1.5}
      - {center: [30.8, 11.697], radius: 1.5}
      - {center: [29.858, 27.949], radius: 1.5}
      - {center: [30.934, 26.904], radius: 1.5}
      - {center: [32.009, 25.858], radius: 1.5}
      - {center: [33.085, 24.813], radius: 1.5}
      - {center: [34.161, 23.768], radius: 1.5}
      - {center: [35.237, 22.723], radius: 1.5}
      - {center: [36.313, 21.678], radius: 1.5}
      - {center: [37.389, 20.632], radius: 1.5}
      - {center: [38.465, 19.587], radius: 1.5}
      - {center: [15.225, 12.887], radius: 1.5}
      - {center: [16.253, 13.945], radius: 1.5}
      - {center: [17.282, 15.004], radius: 1.5}
      - {center: [18.31, 16.063], radius: 1.5}
      - {center: [19.339, 17.122], radius: 1.5}
      - {center: [20.368, 18.181], radius: 1.5}
      - {center: [21.396, 19.239], radius: 1.5}
      - {center: [22.425, 20.298], radius: 1.5}
      - {center: [23.454, 21.357], radius: 1.5}
      - {center: [24.482, 22.416], radius: 1.5}
      - {center: [25.511, 23.475], radius: 1.5}
      - {center: [26.54, 24.533], radius: 1.5}
      - {center: [27.568, 25.592], radius: 1.5}
      - {center: [28.597, 26.651], radius: 1.5}
      - {center: [29.625, 27.71], radius: 1.5}
      - {center: [30.654, 28.769], radius: 1.5}
      - {center: [31.683, 29.827], radius: 1.5}
      - {center: [32.711, 30.886], radius: 1.5}
      - {center: [33.74, 31.945], radius: 1.5}
      - {center: [34.769, 33.004], radius: 1.5}
      - {center: [35.797, 34.063], radius: 1.5}
      - {center: [36.826, 35.121], radius: 1.5}
    oracle: {waypoints: [[13.216, 36.448], [10.25, 12.125], [11.5, 9.5], [13.625, 8.125], [31.625, 6.75], [34.25, 8.0], [35.625, 10.375], [35.75, 12.625], [34.875, 14.625], [30.329, 19.823]], planned_length: 64.9878, driven_length: 64.7225, optimal_time: 21.5742, step_limit: 130, oracle_steps: 74, min_clearance: 3.4248, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.3195, average_visibility: 6.6725, dispersion: 1.8621, characteristic_dimension: 8.0026, tortuosity: 2.7238, trap_depth: 10.7442, score: 0.5211}
  - name: bay-hard-039
    dim: 2
    family: bay
    tier: hard
    step_limit: 129
    start: {position: [34.917, 11.651], heading: 1.737}
    target: {center: [21.77, 30.915], radius: 2.0}
    obstacles:
      - {center: [29.695, 29.06], radius: 1.5}
      - {center: [28.849, 30.299], radius: 1.5}
      - {center: [28.004, 31.538], radius: 1.5}
      - {center: [27.158, 32.777], radius: 1.5}
      - {center: [26.313, 34.016], radius: 1.5}
      - {center: [25.467, 35.255], radius: 1.5}
      - {center: [24.622, 36.493], radius: 1.5}
      - {center: [23.776, 37.732], radius: 1.5}
      - {center: [22.93, 38.971], radius: 1.5}
      - {center: [20.609, 22.859], radius: 1.5}
      - {center: [19.764, 24.098], radius: 1.5}
      - {center: [18.918, 25.337], radius: 1.5}
      - {center: [18.073, 26.576], radius: 1.5}
      - {center: [17.227, 27.815], radius: 1.5}
      - {center: [16.381, 29.054], radius: 1.5}
      - {center: [15.536, 30.293], radius: 1.5}
      - {center: [14.69, 31.532], radius: 1.5}
      - {center: [13.845, 32.771], radius: 1.5}
      - {center: [37.955, 34.697], radius: 1.5}
      - {center: [36.735, 33.865], radius: 1.5}
      - {center: [35.516, 33.033], radius: 1.5}
      - {center: [34.297, 32.2], radius: 1.5}
      - {center: [33.077, 31.368], radius: 1.5}
      - {center: [31.858, 30.536], radius: 1.5}
      - {center: [30.639, 29.704], radius: 1.5}
      - {center: [29.42, 28.872], radius: 1.5}
      - {center: [28.2, 28.04], radius: 1.5}
      - {center: [26.981, 27.208], radius: 1.5}
      - {center: [25.762, 26.375], radius: 1.5}
      - {center: [24.542, 25.543], radius: 1.5}
      - {center: [23.323, 24.711], radius: 1.5}
      - {center: [22.104, 23.879], radius: 1.5}
      - {center: [20.885, 23.047], radius: 1.5}
      - {center: [19.665, 22.215], radius: 1.5}
      - {center: [18.446, 21.383], radius: 1.5}
      - {center: [17.227, 20.55], radius: 1.5}
      - {center: [16.007, 19.718], radius: 1.5}
      - {center: [14.788, 18.886], radius: 1.5}
      - {center: [13.569, 18.054], radius: 1.5}
      - {center: [12.35, 17.222], radius: 1.5}
    oracle: {waypoints: [[34.917, 11.651], [11.0, 12.375], [9.0, 13.5], [7.625, 15.5], [7.375, 17.75], [9.125, 34.5], [10.5, 36.5], [12.625, 37.625], [15.125, 37.625], [17.5, 36.25], [21.77, 30.915]], planned_length: 64.6639, driven_length: 64.1459, optimal_time: 21.382, step_limit: 129, oracle_steps: 74, min_clearance: 3.4905, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.3421, average_visibility: 6.6742, dispersion: 1.7231, characteristic_dimension: 8.1413, tortuosity: 2.7726, trap_depth: 10.4836, score: 0.5165}
  - name: bay-hard-040
    dim: 2
    family: bay
    tier: hard
    step_limit: 132
    start: {position: [31.642, 40.347], heading: -2.261}
    target: {center: [20.557, 17.734], radius: 2.0}
    obstacles:
      - {center: [18.26, 25.542], radius: 1.5}
      - {center: [17.6, 24.195], radius: 1.5}
      - {center: [16.939, 22.849], radius: 1.5}
      - {center: [16.279, 21.502], radius: 1.5}
      - {center: [15.619, 20.155], radius: 1.5}
      - {center: [14.959, 18.808], radius: 1.5}
      - {center: [14.298, 17.461], radius: 1.5}
      - {center: [13.638, 16.114], radius: 1.5}
      - {center: [12.978, 14.767], radius: 1.5}
      - {center: [28.137, 20.701], radius: 1.5}
      - {center: [27.477, 19.354], radius: 1.5}
      - {center: [26.817, 18.007], radius: 1.5}
      - {center: [26.156, 16.66], radius: 1.5}
      - {center: [25.496, 15.313], radius: 1.5}
      - {center: [24.836, 13.966], radius: 1.5}
      - {center: [24.176, 12.619], radius: 1.5}
      - {center: [23.515, 11.272], radius: 1.5}
      - {center: [22.855, 9.926], radius: 1.5}
      - {center: [9.281, 29.944], radius: 1.5}
      - {center: [10.606, 29.294], radius: 1.5}
      - {center: [11.932, 28.644], radius: 1.5}
      - {center: [13.257, 27.995], radius: 1.5}
      - {center: [14.583, 27.345], radius: 1.5}
      - {center: [15.908, 26.695], radius: 1.5}
      - {center: [17.234, 26.045], radius: 1.5}
      - {center: [18.559, 25.396], radius: 1.5}
      - {center: [19.885, 24.746], radius: 1.5}
      - {center: [21.21, 24.096], radius: 1.5}
      - {center: [22.536, 23.446], radius: 1.5}
      - {center: [23.861, 22.797], radius: 1.5}
      - {center: [25.187, 22.147], radius: 1.5}
      - {center: [26.512, 21.497], radius: 1.5}
      - {center: [27.838, 20.847], radius: 1.5}
      - {center: [29.163, 20.198], radius: 1.5}
      - {center: [30.489, 19.548], radius: 1.5}
      - {center: [31.814, 18.898], radius: 1.5}
      - {center: [33.14, 18.248], radius: 1.5}
      - {center: [34.465, 17.599], radius: 1.5}
      - {center: [35.791, 16.949], radius: 1.5}
      - {center: [37.116, 16.299], radius: 1.5}
    oracle: {waypoints: [[31.642, 40.347], [6.875, 34.375], [5.125, 32.75], [4.25, 30.375], [4.625, 28.0], [8.625, 12.25], [10.5, 10.375], [13.125, 9.75], [15.375, 10.375], [17.0, 11.75], [20.557, 17.734]], planned_length: 65.8257, driven_length: 65.5061, optimal_time: 21.8354, step_limit: 132, oracle_steps: 74, min_clearance: 3.3922, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.339, average_visibility: 6.6179, dispersion: 2.234, characteristic_dimension: 7.7834, tortuosity: 2.6138, trap_depth: 9.8264, score: 0.5303}
  - name: bay-hard-041
    dim: 2
    family: bay
    tier: hard
    step_limit: 131
    start: {position: [11.501, 17.773], heading: 0.394}
    target: {center: [35.711, 18.322], radius: 2.0}
    obstacles:
      - {center: [29.838, 12.687], radius: 1.5}
      - {center: [31.337, 12.721], radius: 1.5}
      - {center: [32.837, 12.755], radius: 1.5}
      - {center: [34.336, 12.789], radius: 1.5}
      - {center: [35.836, 12.823], radius: 1.5}
      - {center: [37.336, 12.857], radius: 1.5}
      - {center: [38.835, 12.891], radius: 1.5}
      - {center: [40.335, 12.925], radius: 1.5}
      - {center: [41.835, 12.96], radius: 1.5}
      - {center: [29.588, 23.684], radius: 1.5}
      - {center: [31.088, 23.718], radius: 1.5}
      - {center: [32.587, 23.753], radius: 1.5}
      - {center: [34.087, 23.787], radius: 1.5}
      - {center: [35.587, 23.821], radius: 1.5}
      - {center: [37.086, 23.855], radius: 1.5}
      - {center: [38.586, 23.889], radius: 1.5}
      - {center: [40.085, 23.923], radius: 1.5}
      - {center: [41.585, 23.957], radius: 1.5}
      - {center: [30.065, 2.69], radius: 1.5}
      - {center: [30.031, 4.166], radius: 1.5}
      - {center: [29.998, 5.641], radius: 1.5}
      - {center: [29.964, 7.117], radius: 1.5}
      - {center: [29.931, 8.593], radius: 1.5}
      - {center: [29.897, 10.069], radius: 1.5}
      - {center: [29.864, 11.545], radius: 1.5}
      - {center: [29.83, 13.021], radius: 1.5}
      - {center: [29.797, 14.496], radius: 1.5}
      - {center: [29.763, 15.972], radius: 1.5}
      - {center: [29.73, 17.448], radius: 1.5}
      - {center: [29.696, 18.924], radius: 1.5}
      - {center: [29.663, 20.4], radius: 1.5}
      - {center: [29.629, 21.875], radius: 1.5}
      - {center: [29.596, 23.351], radius: 1.5}
      - {center: [29.562, 24.827], radius: 1.5}
      - {center: [29.529, 26.303], radius: 1.5}
      - {center: [29.495, 27.779], radius: 1.5}
      - {center: [29.462, 29.254], radius: 1.5}
      - {center: [29.428, 30.73], radius: 1.5}
      - {center: [29.395, 32.206], radius: 1.5}
      - {center: [29.361, 33.682], radius: 1.5}
    oracle: {waypoints: [[11.501, 17.773], [25.625, 37.0], [27.0, 38.125], [30.125, 38.625], [32.125, 37.875], [45.0, 27.625], [46.125, 26.125], [46.625, 24.125], [46.375, 22.5], [45.25, 20.5], [40.125, 18.375], [35.711, 18.322]], planned_length: 65.2291, driven_length: 65.1472, optimal_time: 21.7157, step_limit: 131, oracle_steps: 73, min_clearance: 3.3329, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.0981, average_visibility: 6.5853, dispersion: 2.1145, characteristic_dimension: 6.9151, tortuosity: 2.6936, trap_depth: 10.7266, score: 0.551}
  - name: bay-hard-042
    dim: 2
    family: bay
    tier: hard
    step_limit: 129
    start: {position: [31.865, 10.988], heading: 2.419}
    target: {center: [23.825, 32.311], radius: 2.0}
    obstacles:
      - {center: [31.088, 28.638], radius: 1.5}
      - {center: [30.559, 30.041], radius: 1.5}
      - {center: [30.029, 31.445], radius: 1.5}
      - {center: [29.5, 32.848], radius: 1.5}
      - {center: [28.971, 34.252], radius: 1.5}
      - {center: [28.442, 35.655], radius: 1.5}
      - {center: [27.912, 37.059], radius: 1.5}
      - {center: [27.383, 38.463], radius: 1.5}
      - {center: [26.854, 39.866], radius: 1.5}
      - {center: [20.795, 24.757], radius: 1.5}
      - {center: [20.266, 26.16], radius: 1.5}
      - {center: [19.737, 27.564], radius: 1.5}
      - {center: [19.208, 28.967], radius: 1.5}
      - {center: [18.678, 30.371], radius: 1.5}
      - {center: [18.149, 31.774], radius: 1.5}
      - {center: [17.62, 33.178], radius: 1.5}
      - {center: [17.091, 34.581], radius: 1.5}
      - {center: [16.561, 35.985], radius: 1.5}
      - {center: [40.445, 32.166], radius: 1.5}
      - {center: [39.064, 31.645], radius: 1.5}
      - {center: [37.682, 31.124], radius: 1.5}
      - {center: [36.301, 30.604], radius: 1.5}
      - {center: [34.92, 30.083], radius: 1.5}
      - {center: [33.539, 29.562], radius: 1.5}
      - {center: [32.157, 29.041], radius: 1.5}
      - {center: [30.776, 28.52], radius: 1.5}
      - {center: [29.395, 27.999], radius: 1.5}
      - {center: [28.014, 27.479], radius: 1.5}
      - {center: [26.632, 26.958], radius: 1.5}
      - {center: [25.251, 26.437], radius: 1.5}
      - {center: [23.87, 25.916], radius: 1.5}
      - {center: [22.489, 25.395], radius: 1.5}
      - {center: [21.107, 24.874], radius: 1.5}
      - {center: [19.726, 24.353], radius: 1.5}
      - {center: [18.345, 23.833], radius: 1.5}
      - {center: [16.964, 23.312], radius: 1.5}
      - {center: [15.582, 22.791], radius: 1.5}
      - {center: [14.201, 22.27], radius: 1.5}
      - {center: [12.82, 21.749], radius: 1.5}
      - {center: [11.439, 21.228], radius: 1.5}
    oracle: {waypoints: [[31.865, 10.988], [45.25, 30.75], [45.375, 33.0], [44.25, 35.5], [42.25, 36.875], [28.0, 44.75], [25.25, 44.625], [23.375, 43.5], [22.375, 42.125], [21.875, 39.375], [23.825, 32.311]], planned_length: 64.3344, driven_length: 64.1011, optimal_time: 21.367, step_limit: 129, oracle_steps: 75, min_clearance: 3.4098, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.2734, average_visibility: 6.6051, dispersion: 2.3861, characteristic_dimension: 8.0152, tortuosity: 2.8231, trap_depth: 10.329, score: 0.537}
  - name: bay-hard-043
    dim: 2
    family: bay
    tier: hard
    step_limit: 128
    start: {position: [41.571, 21.426], heading: 2.539}
    target: {center: [17.661, 25.531], radius: 2.0}
    obstacles:
      - {center: [24.505, 29.936], radius: 1.5}
      - {center: [23.026, 30.19], radius: 1.5}
      - {center: [21.548, 30.444], radius: 1.5}
      - {center: [20.07, 30.698], radius: 1.5}
      - {center: [18.591, 30.951], radius: 1.5}
      - {center: [17.113, 31.205], radius: 1.5}
      - {center: [15.635, 31.459], radius: 1.5}
      - {center: [14.156, 31.713], radius: 1.5}
      - {center: [12.678, 31.967], radius: 1.5}
      - {center: [22.643, 19.095], radius: 1.5}
      - {center: [21.165, 19.349], radius: 1.5}
      - {center: [19.687, 19.602], radius: 1.5}
      - {center: [18.208, 19.856], radius: 1.5}
      - {center: [16.73, 20.11], radius: 1.5}
      - {center: [15.252, 20.364], radius: 1.5}
      - {center: [13.773, 20.618], radius: 1.5}
      - {center: [12.295, 20.872], radius: 1.5}
      - {center: [10.817, 21.125], radius: 1.5}
      - {center: [26.197, 39.792], radius: 1.5}
      - {center: [25.947, 38.337], radius: 1.5}
      - {center: [25.697, 36.882], radius: 1.5}
      - {center: [25.448, 35.427], radius: 1.5}
      - {center: [25.198, 33.972], radius: 1.5}
      - {center: [24.948, 32.518], radius: 1.5}
      - {center: [24.698, 31.063], radius: 1.5}
      - {center: [24.448, 29.608], radius: 1.5}
      - {center: [24.199, 28.153], radius: 1.5}
      - {center: [23.949, 26.698], radius: 1.5}
      - {center: [23.699, 25.243], radius: 1.5}
      - {center: [23.449, 23.788], radius: 1.5}
      - {center: [23.199, 22.333], radius: 1.5}
      - {center: [22.95, 20.878], radius: 1.5}
      - {center: [22.7, 19.423], radius: 1.5}
      - {center: [22.45, 17.968], radius: 1.5}
      - {center: [22.2, 16.514], radius: 1.5}
      - {center: [21.951, 15.059], radius: 1.5}
      - {center: [21.701, 13.604], radius: 1.5}
      - {center: [21.451, 12.149], radius: 1.5}
      - {center: [21.201, 10.694], radius: 1.5}
      - {center: [20.951, 9.239], radius: 1.5}
    oracle: {waypoints: [[41.571, 21.426], [23.0, 4.625], [19.75, 4.375], [18.25, 5.0], [8.125, 16.875], [5.75, 20.875], [6.375, 23.5], [9.625, 26.0], [17.661, 25.531]], planned_length: 65.0335, driven_length: 63.8868, optimal_time: 21.2956, step_limit: 128, oracle_steps: 76, min_clearance: 3.2935, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.9846, average_visibility: 6.6081, dispersion: 2.2214, characteristic_dimension: 7.7403, tortuosity: 2.6807, trap_depth: 10.5715, score: 0.5433}
  - name: bay-hard-044
    dim: 2
    family: bay
    tier: hard
    step_limit: 129
    start: {position: [32.891, 10.749], heading: 2.45}
    target: {center: [21.788, 31.145], radius: 2.0}
    obstacles:
      - {center: [29.487, 28.505], radius: 1.5}
      - {center: [28.77, 29.822], radius: 1.5}
      - {center: [28.053, 31.139], radius: 1.5}
      - {center: [27.335, 32.457], radius: 1.5}
      - {center: [26.618, 33.774], radius: 1.5}
      - {center: [25.901, 35.092], radius: 1.5}
      - {center: [25.184, 36.409], radius: 1.5}
      - {center: [24.466, 37.727], radius: 1.5}
      - {center: [23.749, 39.044], radius: 1.5}
      - {center: [19.826, 23.245], radius: 1.5}
      - {center: [19.109, 24.562], radius: 1.5}
      - {center: [18.391, 25.88], radius: 1.5}
      - {center: [17.674, 27.197], radius: 1.5}
      - {center: [16.957, 28.515], radius: 1.5}
      - {center: [16.24, 29.832], radius: 1.5}
      - {center: [15.523, 31.15], radius: 1.5}
      - {center: [14.805, 32.467], radius: 1.5}
      - {center: [14.088, 33.784], radius: 1.5}
      - {center: [38.27, 33.286], radius: 1.5}
      - {center: [36.973, 32.58], radius: 1.5}
      - {center: [35.677, 31.874], radius: 1.5}
      - {center: [34.38, 31.169], radius: 1.5}
      - {center: [33.084, 30.463], radius: 1.5}
      - {center: [31.787, 29.757], radius: 1.5}
      - {center: [30.491, 29.051], radius: 1.5}
      - {center: [29.194, 28.345], radius: 1.5}
      - {center: [27.898, 27.639], radius: 1.5}
      - {center: [26.601, 26.934], radius: 1.5}
      - {center: [25.305, 26.228], radius: 1.5}
      - {center: [24.008, 25.522], radius: 1.5}
      - {center: [22.712, 24.816], radius: 1.5}
      - {center: [21.415, 24.11], radius: 1.5}
      - {center: [20.119, 23.404], radius: 1.5}
      - {center: [18.822, 22.699], radius: 1.5}
      - {center: [17.526, 21.993], radius: 1.5}
      - {center: [16.229, 21.287], radius: 1.5}
      - {center: [14.933, 20.581], radius: 1.5}
      - {center: [13.636, 19.875], radius: 1.5}
      - {center: [12.34, 19.169], radius: 1.5}
      - {center: [11.043, 18.464], radius: 1.5}
    oracle: {waypoints: [[32.891, 10.749], [9.0, 13.875], [7.0, 15.5], [6.0, 18.125], [9.625, 36.125], [11.0, 37.75], [13.375, 38.75], [15.375, 38.625], [17.75, 37.25], [21.788, 31.145]], planned_length: 64.6154, driven_length: 64.3226, optimal_time: 21.4409, step_limit: 129, oracle_steps: 73, min_clearance: 3.4118, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.3154, average_visibility: 6.6656, dispersion: 2.0154, characteristic_dimension: 8.1148, tortuosity: 2.7825, trap_depth: 9.6926, score: 0.5242}
  - name: bay-hard-045
    dim: 2
    family: bay
    tier: hard
    step_limit: 131
    start: {position: [36.974, 13.6], heading: 2.836}
    target: {center: [19.544, 30.195], radius: 2.0}
    obstacles:
      - {center: [27.682, 30.041], radius: 1.5}
      - {center: [26.596, 31.075], radius: 1.5}
      - {center: [25.509, 32.109], radius: 1.5}
      - {center: [24.423, 33.144], radius: 1.5}
      - {center: [23.337, 34.178], radius: 1.5}
      - {center: [22.25, 35.212], radius: 1.5}
      - {center: [21.164, 36.246], radius: 1.5}
      - {center: [20.077, 37.281], radius: 1.5}
      - {center: [18.991, 38.315], radius: 1.5}
      - {center: [20.097, 22.074], radius: 1.5}
      - {center: [19.011, 23.108], radius: 1.5}
      - {center: [17.924, 24.143], radius: 1.5}
      - {center: [16.838, 25.177], radius: 1.5}
      - {center: [15.752, 26.211], radius: 1.5}
      - {center: [14.665, 27.245], radius: 1.5}
      - {center: [13.579, 28.28], radius: 1.5}
      - {center: [12.492, 29.314], radius: 1.5}
      - {center: [11.406, 30.348], radius: 1.5}
      - {center: [34.577, 37.283], radius: 1.5}
      - {center: [33.56, 36.214], radius: 1.5}
      - {center: [32.542, 35.145], radius: 1.5}
      - {center: [31.524, 34.076], radius: 1.5}
      - {center: [30.506, 33.007], radius: 1.5}
      - {center: [29.488, 31.937], radius: 1.5}
      - {center: [28.47, 30.868], radius: 1.5}
      - {center: [27.452, 29.799], radius: 1.5}
      - {center: [26.434, 28.73], radius: 1.5}
      - {center: [25.416, 27.661], radius: 1.5}
      - {center: [24.398, 26.592], radius: 1.5}
      - {center: [23.381, 25.523], radius: 1.5}
      - {center: [22.363, 24.454], radius: 1.5}
      - {center: [21.345, 23.384], radius: 1.5}
      - {center: [20.327, 22.315], radius: 1.5}
      - {center: [19.309, 21.246], radius: 1.5}
      - {center: [18.291, 20.177], radius: 1.5}
      - {center: [17.273, 19.108], radius: 1.5}
      - {center: [16.255, 18.039], radius: 1.5}
      - {center: [15.237, 16.97], radius: 1.5}
      - {center: [14.22, 15.901], radius: 1.5}
      - {center: [13.202, 14.831], radius: 1.5}
    oracle: {waypoints: [[36.974, 13.6], [39.625, 37.625], [39.125, 39.375], [38.0, 41.0], [35.375, 42.25], [18.125, 43.25], [16.25, 42.5], [14.75, 41.0], [14.0, 38.625], [14.375, 36.375], [19.544, 30.195]], planned_length: 65.1228, driven_length: 65.3165, optimal_time: 21.7722, step_limit: 131, oracle_steps: 76, min_clearance: 3.5295, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.2864, average_visibility: 6.6781, dispersion: 1.8779, characteristic_dimension: 8.0085, tortuosity: 2.7059, trap_depth: 10.7906, score: 0.5218}
  - name: bay-hard-046
    dim: 2
    family: bay
    tier: hard
    step_limit: 129
    start: {position: [35.764, 36.715], heading: -1.957}
    target: {center: [21.051, 20.208], radius: 2.0}
    obstacles:
      - {center: [20.937, 28.347], radius: 1.5}
      - {center: [19.939, 27.227], radius: 1.5}
      - {center: [18.941, 26.107], radius: 1.5}
      - {center: [17.943, 24.987], radius: 1.5}
      - {center: [16.945, 23.868], radius: 1.5}
      - {center: [15.947, 22.748], radius: 1.5}
      - {center: [14.949, 21.628], radius: 1.5}
      - {center: [13.951, 20.508], radius: 1.5}
      - {center: [12.953, 19.389], radius: 1.5}
      - {center: [29.149, 21.028], radius: 1.5}
      - {center: [28.151, 19.908], radius: 1.5}
      - {center: [27.153, 18.788], radius: 1.5}
      - {center: [26.155, 17.668], radius: 1.5}
      - {center: [25.157, 16.548], radius: 1.5}
      - {center: [24.159, 15.429], radius: 1.5}
      - {center: [23.161, 14.309], radius: 1.5}
      - {center: [22.163, 13.189], radius: 1.5}
      - {center: [21.165, 12.069], radius: 1.5}
      - {center: [13.472, 35.0], radius: 1.5}
      - {center: [14.574, 34.018], radius: 1.5}
      - {center: [15.676, 33.036], radius: 1.5}
      - {center: [16.778, 32.054], radius: 1.5}
      - {center: [17.88, 31.072], radius: 1.5}
      - {center: [18.982, 30.089], radius: 1.5}
      - {center: [20.084, 29.107], radius: 1.5}
      - {center: [21.186, 28.125], radius: 1.5}
      - {center: [22.288, 27.143], radius: 1.5}
      - {center: [23.39, 26.16], radius: 1.5}
      - {center: [24.492, 25.178], radius: 1.5}
      - {center: [25.594, 24.196], radius: 1.5}
      - {center: [26.696, 23.214], radius: 1.5}
      - {center: [27.798, 22.232], radius: 1.5}
      - {center: [28.9, 21.249], radius: 1.5}
      - {center: [30.002, 20.267], radius: 1.5}
      - {center: [31.104, 19.285], radius: 1.5}
      - {center: [32.206, 18.303], radius: 1.5}
      - {center: [33.308, 17.32], radius: 1.5}
      - {center: [34.41, 16.338], radius: 1.5}
      - {center: [35.512, 15.356], radius: 1.5}
      - {center: [36.614, 14.374], radius: 1.5}
    oracle: {waypoints: [[35.764, 36.715], [12.25, 39.875], [10.125, 38.75], [9.125, 37.5], [8.375, 35.125], [8.125, 18.0], [9.25, 16.0], [11.375, 14.625], [14.5, 14.625], [16.0, 15.375], [21.051, 20.208]], planned_length: 63.9666, driven_length: 64.1641, optimal_time: 21.388, step_limit: 129, oracle_steps: 74, min_clearance: 3.3218, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.1704, average_visibility: 6.662, dispersion: 1.7743, characteristic_dimension: 8.0493, tortuosity: 2.8928, trap_depth: 10.7815, score: 0.5269}
  - name: bay-hard-047
    dim: 2
    family: bay
    tier: hard
    step_limit: 132
    start: {position: [22.15, 43.665], heading: -2.081}
    target: {center: [21.865, 18.158], radius: 2.0}
    obstacles:
      - {center: [16.432, 24.22], radius: 1.5}
      - {center: [16.416, 22.72], radius: 1.5}
      - {center: [16.399, 21.22], radius: 1.5}
      - {center: [16.382, 19.72], radius: 1.5}
      - {center: [16.365, 18.22], radius: 1.5}
      - {center: [16.348, 16.72], radius: 1.5}
      - {center: [16.332, 15.22], radius: 1.5}
      - {center: [16.315, 13.72], radius: 1.5}
      - {center: [16.298, 12.22], radius: 1.5}
      - {center: [27.432, 24.096], radius: 1.5}
      - {center: [27.415, 22.596], radius: 1.5}
      - {center: [27.398, 21.097], radius: 1.5}
      - {center: [27.381, 19.597], radius: 1.5}
      - {center: [27.364, 18.097], radius: 1.5}
      - {center: [27.348, 16.597], radius: 1.5}
      - {center: [27.331, 15.097], radius: 1.5}
      - {center: [27.314, 13.597], radius: 1.5}
      - {center: [27.297, 12.097], radius: 1.5}
      - {center: [6.433, 24.331], radius: 1.5}
      - {center: [7.909, 24.315], radius: 1.5}
      - {center: [9.385, 24.298], radius: 1.5}
      - {center: [10.861, 24.282], radius: 1.5}
      - {center: [12.337, 24.265], radius: 1.5}
      - {center: [13.813, 24.249], radius: 1.5}
      - {center: [15.29, 24.232], radius: 1.5}
      - {center: [16.766, 24.216], radius: 1.5}
      - {center: [18.242, 24.199], radius: 1.5}
      - {center: [19.718, 24.183], radius: 1.5}
      - {center: [21.194, 24.166], radius: 1.5}
      - {center: [22.67, 24.15], radius: 1.5}
      - {center: [24.146, 24.133], radius: 1.5}
      - {center: [25.622, 24.117], radius: 1.5}
      - {center: [27.098, 24.1], radius: 1.5}
      - {center: [28.574, 24.084], radius: 1.5}
      - {center: [30.051, 24.067], radius: 1.5}
      - {center: [31.527, 24.051], radius: 1.5}
      - {center: [33.003, 24.034], radius: 1.5}
      - {center: [34.479, 24.018], radius: 1.5}
      - {center: [35.955, 24.001], radius: 1.5}
      - {center: [37.431, 23.984], radius: 1.5}
    oracle: {waypoints: [[22.15, 43.665], [41.625, 26.75], [42.5, 24.125], [41.875, 21.625], [30.0, 7.875], [27.375, 7.0], [25.0, 7.625], [21.875, 11.625], [21.865, 18.158]], planned_length: 66.139, driven_length: 65.8659, optimal_time: 21.9553, step_limit: 132, oracle_steps: 77, min_clearance: 3.3319, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.0633, average_visibility: 6.6756, dispersion: 1.7293, characteristic_dimension: 8.0015, tortuosity: 2.5928, trap_depth: 10.8107, score: 0.523}
  - name: bay-hard-048
    dim: 2
    family: bay
    tier: hard
    step_limit: 130
    start: {position: [39.706, 27.694], heading: -2.745}
    target: {center: [17.191, 20.761], radius: 2.0}
    obstacles:
      - {center: [21.306, 27.783], radius: 1.5}
      - {center: [19.873, 27.342], radius: 1.5}
      - {center: [18.439, 26.9], radius: 1.5}
      - {center: [17.006, 26.459], radius: 1.5}
      - {center: [15.572, 26.017], radius: 1.5}
      - {center: [14.138, 25.576], radius: 1.5}
      - {center: [12.705, 25.134], radius: 1.5}
      - {center: [11.271, 24.693], radius: 1.5}
      - {center: [9.838, 24.252], radius: 1.5}
      - {center: [24.544, 17.27], radius: 1.5}
      - {center: [23.11, 16.829], radius: 1.5}
      - {center: [21.677, 16.387], radius: 1.5}
      - {center: [20.243, 15.946], radius: 1.5}
      - {center: [18.809, 15.505], radius: 1.5}
      - {center: [17.376, 15.063], radius: 1.5}
      - {center: [15.942, 14.622], radius: 1.5}
      - {center: [14.509, 14.18], radius: 1.5}
      - {center: [13.075, 13.739], radius: 1.5}
      - {center: [18.363, 37.34], radius: 1.5}
      - {center: [18.798, 35.929], radius: 1.5}
      - {center: [19.232, 34.519], radius: 1.5}
      - {center: [19.667, 33.108], radius: 1.5}
      - {center: [20.101, 31.697], radius: 1.5}
      - {center: [20.536, 30.286], radius: 1.5}
      - {center: [20.97, 28.875], radius: 1.5}
      - {center: [21.404, 27.465], radius: 1.5}
      - {center: [21.839, 26.054], radius: 1.5}
      - {center: [22.273, 24.643], radius: 1.5}
      - {center: [22.708, 23.232], radius: 1.5}
      - {center: [23.142, 21.821], radius: 1.5}
      - {center: [23.577, 20.411], radius: 1.5}
      - {center: [24.011, 19.0], radius: 1.5}
      - {center: [24.446, 17.589], radius: 1.5}
      - {center: [24.88, 16.178], radius: 1.5}
      - {center: [25.314, 14.767], radius: 1.5}
      - {center: [25.749, 13.356], radius: 1.5}
      - {center: [26.183, 11.946], radius: 1.5}
      - {center: [26.618, 10.535], radius: 1.5}
      - {center: [27.052, 9.124], radius: 1.5}
      - {center: [27.487, 7.713], radius: 1.5}
    oracle: {waypoints: [[39.706, 27.694], [19.875, 42.125], [16.875, 42.125], [14.625, 40.75], [5.125, 26.0], [4.875, 23.625], [6.0, 21.0], [8.25, 19.5], [11.0, 19.375], [17.191, 20.761]], planned_length: 64.7527, driven_length: 64.8029, optimal_time: 21.601, step_limit: 130, oracle_steps: 74, min_clearance: 3.3538, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.2587, average_visibility: 6.6432, dispersion: 2.0613, characteristic_dimension: 8.1277, tortuosity: 2.7486, trap_depth: 10.3005, score: 0.5265}
  - name: bay-hard-049
    dim: 2
    family: bay
    tier: hard
    step_limit: 131
    start: {position: [10.794, 34.691], heading: -0.898}
    target: {center: [31.542, 21.917], radius: 2.0}
    obstacles:
      - {center: [23.549, 20.379], radius: 1.5}
      - {center: [24.827, 19.592], radius: 1.5}
      - {center: [26.104, 18.806], radius: 1.5}
      - {center: [27.381, 18.019], radius: 1.5}
      - {center: [28.659, 17.233], radius: 1.5}
      - {center: [29.936, 16.447], radius: 1.5}
      - {center: [31.213, 15.66], radius: 1.5}
      - {center: [32.491, 14.874], radius: 1.5}
      - {center: [33.768, 14.087], radius: 1.5}
      - {center: [29.316, 29.746], radius: 1.5}
      - {center: [30.594, 28.959], radius: 1.5}
      - {center: [31.871, 28.173], radius: 1.5}
      - {center: [33.148, 27.386], radius: 1.5}
      - {center: [34.426, 26.6], radius: 1.5}
      - {center: [35.703, 25.814], radius: 1.5}
      - {center: [36.98, 25.027], radius: 1.5}
      - {center: [38.258, 24.241], radius: 1.5}
      - {center: [39.535, 23.454], radius: 1.5}
      - {center: [18.307, 11.863], radius: 1.5}
      - {center: [19.08, 13.12], radius: 1.5}
      - {center: [19.854, 14.377], radius: 1.5}
      - {center: [20.628, 15.634], radius: 1.5}
      - {center: [21.402, 16.891], radius: 1.5}
      - {center: [22.176, 18.149], radius: 1.5}
      - {center: [22.95, 19.406], radius: 1.5}
      - {center: [23.724, 20.663], radius: 1.5}
      - {center: [24.498, 21.92], radius: 1.5}
      - {center: [25.272, 23.177], radius: 1.5}
      - {center: [26.046, 24.434], radius: 1.5}
      - {center: [26.82, 25.691], radius: 1.5}
      - {center: [27.594, 26.948], radius: 1.5}
      - {center: [28.368, 28.205], radius: 1.5}
      - {center: [29.142, 29.462], radius: 1.5}
      - {center: [29.916, 30.719], radius: 1.5}
      - {center: [30.69, 31.976], radius: 1.5}
      - {center: [31.463, 33.233], radius: 1.5}
      - {center: [32.237, 34.49], radius: 1.5}
      - {center: [33.011, 35.747], radius: 1.5}
      - {center: [33.785, 37.004], radius: 1.5}
      - {center: [34.559, 38.261], radius: 1.5}
    oracle: {waypoints: [[10.794, 34.691], [13.625, 10.0], [14.375, 8.75], [16.0, 7.375], [18.75, 6.875], [35.5, 9.375], [37.5, 10.75], [38.625, 12.875], [38.625, 15.375], [37.25, 17.75], [31.542, 21.917]], planned_length: 65.3128, driven_length: 65.4462, optimal_time: 21.8154, step_limit: 131, oracle_steps: 73, min_clearance: 3.452, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.3283, average_visibility: 6.6826, dispersion: 1.7719, characteristic_dimension: 8.1101, tortuosity: 2.6806, trap_depth: 10.38, score: 0.5161}
