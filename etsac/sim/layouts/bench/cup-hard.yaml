layouts:
  - name: cup-hard-000
    dim: 2
    family: cup
    tier: hard
    step_limit: 87
    start: {position: [10.036, 19.728], heading: 0.644}
    target: {center: [38.119, 33.411], radius: 2.0}
    obstacles:
      - {center: [28.781, 22.319], radius: 1.5}
      - {center: [27.482, 21.686], radius: 1.5}
      - {center: [26.184, 21.054], radius: 1.5}
      - {center: [24.885, 20.421], radius: 1.5}
      - {center: [23.587, 19.788], radius: 1.5}
      - {center: [22.288, 19.156], radius: 1.5}
      - {center: [20.99, 18.523], radius: 1.5}
      - {center: [19.691, 17.89], radius: 1.5}
      - {center: [18.393, 17.257], radius: 1.5}
      - {center: [22.648, 34.905], radius: 1.5}
      - {center: [21.35, 34.272], radius: 1.5}
      - {center: [20.051, 33.639], radius: 1.5}
      - {center: [18.753, 33.006], radius: 1.5}
      - {center: [17.454, 32.374], radius: 1.5}
      - {center: [16.156, 31.741], radius: 1.5}
      - {center: [14.857, 31.108], radius: 1.5}
      - {center: [13.559, 30.476], radius: 1.5}
      - {center: [12.26, 29.843], radius: 1.5}
      - {center: [30.079, 22.952], radius: 1.5}
      - {center: [29.466, 24.21], radius: 1.5}
      - {center: [28.853, 25.469], radius: 1.5}
      - {center: [28.24, 26.727], radius: 1.5}
      - {center: [27.626, 27.986], radius: 1.5}
      - {center: [27.013, 29.244], radius: 1.5}
      - {center: [26.4, 30.503], radius: 1.5}
      - {center: [25.787, 31.762], radius: 1.5}
      - {center: [25.173, 33.02], radius: 1.5}
      - {center: [24.56, 34.279], radius: 1.5}
      - {center: [23.947, 35.537], radius: 1.5}
    oracle: {waypoints: [[10.036, 19.728], [15.75, 13.0], [18.375, 12.25], [20.875, 12.875], [33.5, 19.25], [38.125, 28.125], [38.119, 33.411]], planned_length: 43.571, driven_length: 43.0814, optimal_time: 14.3605, step_limit: 87, oracle_steps: 50, min_clearance: 3.1898, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.2457, average_visibility: 6.5949, dispersion: 1.6136, characteristic_dimension: 10.2612, tortuosity: 1.3948, trap_depth: 13.0101, score: 0.4275}
  - name: cup-hard-001
    dim: 2
    family: cup
    tier: hard
    step_limit: 90
    start: {position: [38.115, 18.056], heading: -2.84}
    target: {center: [7.123, 23.917], radius: 2.0}
    obstacles:
      - {center: [20.562, 28.554], radius: 1.5}
      - {center: [21.982, 28.285], radius: 1.5}
      - {center: [23.401, 28.017], radius: 1.5}
      - {center: [24.82, 27.748], radius: 1.5}
      - {center: [26.24, 27.48], radius: 1.5}
      - {center: [27.659, 27.212], radius: 1.5}
      - {center: [29.078, 26.943], radius: 1.5}
      - {center: [30.497, 26.675], radius: 1.5}
      - {center: [31.917, 26.406], radius: 1.5}
      - {center: [17.961, 14.797], radius: 1.5}
      - {center: [19.38, 14.529], radius: 1.5}
      - {center: [20.8, 14.261], radius: 1.5}
      - {center: [22.219, 13.992], radius: 1.5}
      - {center: [23.638, 13.724], radius: 1.5}
      - {center: [25.057, 13.455], radius: 1.5}
      - {center: [26.477, 13.187], radius: 1.5}
      - {center: [27.896, 12.919], radius: 1.5}
      - {center: [29.315, 12.65], radius: 1.5}
      - {center: [19.143, 28.822], radius: 1.5}
      - {center: [18.883, 27.446], radius: 1.5}
      - {center: [18.623, 26.071], radius: 1.5}
      - {center: [18.363, 24.695], radius: 1.5}
      - {center: [18.103, 23.32], radius: 1.5}
      - {center: [17.842, 21.944], radius: 1.5}
      - {center: [17.582, 20.568], radius: 1.5}
      - {center: [17.322, 19.193], radius: 1.5}
      - {center: [17.062, 17.817], radius: 1.5}
      - {center: [16.802, 16.442], radius: 1.5}
      - {center: [16.542, 15.066], radius: 1.5}
    oracle: {waypoints: [[38.115, 18.056], [36.375, 28.75], [34.25, 30.875], [19.375, 33.875], [17.75, 33.625], [15.75, 32.5], [7.123, 23.917]], planned_length: 45.1225, driven_length: 44.6852, optimal_time: 14.8951, step_limit: 90, oracle_steps: 52, min_clearance: 3.1674, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.2766, average_visibility: 6.5906, dispersion: 1.6923, characteristic_dimension: 10.3141, tortuosity: 1.4306, trap_depth: 13.8328, score: 0.4305}
  - name: cup-hard-002
    dim: 2
    family: cup
    tier: hard
    step_limit: 91
    start: {position: [37.846, 17.75], heading: 2.631}
    target: {center: [11.04, 35.317], radius: 2.0}
    obstacles:
      - {center: [26.961, 33.372], radius: 1.5}
      - {center: [28.169, 32.58], radius: 1.5}
      - {center: [29.377, 31.789], radius: 1.5}
      - {center: [30.585, 30.997], radius: 1.5}
      - {center: [31.793, 30.205], radius: 1.5}
      - {center: [33.002, 29.414], radius: 1.5}
      - {center: [34.21, 28.622], radius: 1.5}
      - {center: [35.418, 27.83], radius: 1.5}
      - {center: [36.626, 27.038], radius: 1.5}
      - {center: [19.287, 21.663], radius: 1.5}
      - {center: [20.495, 20.871], radius: 1.5}
      - {center: [21.703, 20.079], radius: 1.5}
      - {center: [22.912, 19.287], radius: 1.5}
      - {center: [24.12, 18.496], radius: 1.5}
      - {center: [25.328, 17.704], radius: 1.5}
      - {center: [26.536, 16.912], radius: 1.5}
      - {center: [27.744, 16.12], radius: 1.5}
      - {center: [28.952, 15.329], radius: 1.5}
      - {center: [25.753, 34.164], radius: 1.5}
      - {center: [24.985, 32.993], radius: 1.5}
      - {center: [24.218, 31.822], radius: 1.5}
      - {center: [23.451, 30.651], radius: 1.5}
      - {center: [22.683, 29.48], radius: 1.5}
      - {center: [21.916, 28.309], radius: 1.5}
      - {center: [21.149, 27.138], radius: 1.5}
      - {center: [20.381, 25.967], radius: 1.5}
      - {center: [19.614, 24.796], radius: 1.5}
      - {center: [18.846, 23.625], radius: 1.5}
      - {center: [18.079, 22.454], radius: 1.5}
    oracle: {waypoints: [[37.846, 17.75], [31.25, 10.875], [28.25, 10.375], [25.5, 11.625], [15.0, 18.5], [11.125, 25.125], [11.04, 35.317]], planned_length: 46.0075, driven_length: 45.3225, optimal_time: 15.1075, step_limit: 91, oracle_steps: 52, min_clearance: 3.2947, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.155, average_visibility: 6.626, dispersion: 1.5591, characteristic_dimension: 10.1866, tortuosity: 1.4355, trap_depth: 13.8016, score: 0.4329}
  - name: cup-hard-003
    dim: 2
    family: cup
    tier: hard
    step_limit: 88
    start: {position: [14.448, 11.881], heading: 1.192}
    target: {center: [32.355, 38.52], radius: 2.0}
    obstacles:
      - {center: [28.924, 22.734], radius: 1.5}
      - {center: [28.118, 21.535], radius: 1.5}
      - {center: [27.312, 20.336], radius: 1.5}
      - {center: [26.507, 19.138], radius: 1.5}
      - {center: [25.701, 17.939], radius: 1.5}
      - {center: [24.895, 16.74], radius: 1.5}
      - {center: [24.089, 15.541], radius: 1.5}
      - {center: [23.283, 14.342], radius: 1.5}
      - {center: [22.477, 13.144], radius: 1.5}
      - {center: [17.305, 30.544], radius: 1.5}
      - {center: [16.499, 29.346], radius: 1.5}
      - {center: [15.694, 28.147], radius: 1.5}
      - {center: [14.888, 26.948], radius: 1.5}
      - {center: [14.082, 25.749], radius: 1.5}
      - {center: [13.276, 24.55], radius: 1.5}
      - {center: [12.47, 23.352], radius: 1.5}
      - {center: [11.664, 22.153], radius: 1.5}
      - {center: [10.859, 20.954], radius: 1.5}
      - {center: [29.73, 23.933], radius: 1.5}
      - {center: [28.568, 24.714], radius: 1.5}
      - {center: [27.406, 25.495], radius: 1.5}
      - {center: [26.244, 26.276], radius: 1.5}
      - {center: [25.082, 27.057], radius: 1.5}
      - {center: [23.92, 27.838], radius: 1.5}
      - {center: [22.759, 28.619], radius: 1.5}
      - {center: [21.597, 29.4], radius: 1.5}
      - {center: [20.435, 30.181], radius: 1.5}
      - {center: [19.273, 30.962], radius: 1.5}
      - {center: [18.111, 31.743], radius: 1.5}
    oracle: {waypoints: [[14.448, 11.881], [21.375, 8.25], [24.0, 8.375], [25.5, 9.125], [32.375, 17.375], [34.75, 24.125], [32.355, 38.52]], planned_length: 44.6136, driven_length: 43.7047, optimal_time: 14.5682, step_limit: 88, oracle_steps: 51, min_clearance: 3.2596, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.1717, average_visibility: 6.6446, dispersion: 1.6333, characteristic_dimension: 10.1789, tortuosity: 1.3899, trap_depth: 13.6617, score: 0.4298}
  - name: cup-hard-004
    dim: 2
    family: cup
    tier: hard
    step_limit: 90
    start: {position: [35.503, 36.94], heading: -1.829}
    target: {center: [13.282, 12.481], radius: 2.0}
    obstacles:
      - {center: [18.015, 29.338], radius: 1.5}
      - {center: [18.986, 30.407], radius: 1.5}
      - {center: [19.957, 31.476], radius: 1.5}
      - {center: [20.928, 32.545], radius: 1.5}
      - {center: [21.9, 33.614], radius: 1.5}
      - {center: [22.871, 34.683], radius: 1.5}
      - {center: [23.842, 35.753], radius: 1.5}
      - {center: [24.814, 36.822], radius: 1.5}
      - {center: [25.785, 37.891], radius: 1.5}
      - {center: [28.377, 19.924], radius: 1.5}
      - {center: [29.348, 20.993], radius: 1.5}
      - {center: [30.319, 22.062], radius: 1.5}
      - {center: [31.291, 23.131], radius: 1.5}
      - {center: [32.262, 24.2], radius: 1.5}
      - {center: [33.233, 25.269], radius: 1.5}
      - {center: [34.204, 26.338], radius: 1.5}
      - {center: [35.176, 27.408], radius: 1.5}
      - {center: [36.147, 28.477], radius: 1.5}
      - {center: [17.043, 28.269], radius: 1.5}
      - {center: [18.079, 27.327], radius: 1.5}
      - {center: [19.116, 26.386], radius: 1.5}
      - {center: [20.152, 25.445], radius: 1.5}
      - {center: [21.188, 24.503], radius: 1.5}
      - {center: [22.224, 23.562], radius: 1.5}
      - {center: [23.261, 22.62], radius: 1.5}
      - {center: [24.297, 21.679], radius: 1.5}
      - {center: [25.333, 20.737], radius: 1.5}
      - {center: [26.369, 19.796], radius: 1.5}
      - {center: [27.405, 18.855], radius: 1.5}
    oracle: {waypoints: [[35.503, 36.94], [40.875, 30.125], [41.125, 28.0], [40.0, 25.25], [30.5, 14.875], [23.625, 12.375], [13.282, 12.481]], planned_length: 45.5149, driven_length: 44.6076, optimal_time: 14.8692, step_limit: 90, oracle_steps: 50, min_clearance: 3.2144, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.234, average_visibility: 6.6227, dispersion: 1.5761, characteristic_dimension: 10.2569, tortuosity: 1.3773, trap_depth: 13.9124, score: 0.425}
  - name: cup-hard-005
    dim: 2
    family: cup
    tier: hard
    step_limit: 87
    start: {position: [38.657, 18.676], heading: -3.077}
    target: {center: [9.634, 31.149], radius: 2.0}
    obstacles:
      - {center: [23.866, 31.525], radius: 1.5}
      - {center: [25.193, 30.955], radius: 1.5}
      - {center: [26.52, 30.385], radius: 1.5}
      - {center: [27.848, 29.814], radius: 1.5}
      - {center: [29.175, 29.244], radius: 1.5}
      - {center: [30.502, 28.674], radius: 1.5}
      - {center: [31.829, 28.103], radius: 1.5}
      - {center: [33.156, 27.533], radius: 1.5}
      - {center: [34.483, 26.963], radius: 1.5}
      - {center: [18.339, 18.663], radius: 1.5}
      - {center: [19.666, 18.092], radius: 1.5}
      - {center: [20.993, 17.522], radius: 1.5}
      - {center: [22.32, 16.952], radius: 1.5}
      - {center: [23.647, 16.381], radius: 1.5}
      - {center: [24.974, 15.811], radius: 1.5}
      - {center: [26.301, 15.241], radius: 1.5}
      - {center: [27.628, 14.671], radius: 1.5}
      - {center: [28.956, 14.1], radius: 1.5}
      - {center: [22.539, 32.096], radius: 1.5}
      - {center: [21.986, 30.809], radius: 1.5}
      - {center: [21.434, 29.523], radius: 1.5}
      - {center: [20.881, 28.237], radius: 1.5}
      - {center: [20.328, 26.951], radius: 1.5}
      - {center: [19.775, 25.664], radius: 1.5}
      - {center: [19.223, 24.378], radius: 1.5}
      - {center: [18.67, 23.092], radius: 1.5}
      - {center: [18.117, 21.806], radius: 1.5}
      - {center: [17.564, 20.519], radius: 1.5}
      - {center: [17.012, 19.233], radius: 1.5}
    oracle: {waypoints: [[38.657, 18.676], [39.375, 28.0], [38.375, 30.125], [36.0, 31.75], [23.625, 37.0], [21.0, 36.875], [9.634, 31.149]], planned_length: 43.3753, driven_length: 43.1345, optimal_time: 14.3782, step_limit: 87, oracle_steps: 50, min_clearance: 3.2877, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.2981, average_visibility: 6.5871, dispersion: 1.68, characteristic_dimension: 10.308, tortuosity: 1.3731, trap_depth: 13.592, score: 0.4249}
  - name: cup-hard-006
    dim: 2
    family: cup
    tier: hard
    step_limit: 87
    start: {position: [25.782, 9.586], heading: 1.549}
    target: {center: [30.62, 39.728], radius: 2.0}
    obstacles:
      - {center: [34.057, 24.376], radius: 1.5}
      - {center: [33.828, 22.95], radius: 1.5}
      - {center: [33.599, 21.524], radius: 1.5}
      - {center: [33.37, 20.098], radius: 1.5}
      - {center: [33.141, 18.672], radius: 1.5}
      - {center: [32.912, 17.245], radius: 1.5}
      - {center: [32.683, 15.819], radius: 1.5}
      - {center: [32.454, 14.393], radius: 1.5}
      - {center: [32.225, 12.967], radius: 1.5}
      - {center: [20.234, 26.595], radius: 1.5}
      - {center: [20.005, 25.169], radius: 1.5}
      - {center: [19.776, 23.743], radius: 1.5}
      - {center: [19.547, 22.316], radius: 1.5}
      - {center: [19.318, 20.89], radius: 1.5}
      - {center: [19.089, 19.464], radius: 1.5}
      - {center: [18.86, 18.038], radius: 1.5}
      - {center: [18.631, 16.612], radius: 1.5}
      - {center: [18.402, 15.185], radius: 1.5}
      - {center: [34.286, 25.802], radius: 1.5}
      - {center: [32.903, 26.024], radius: 1.5}
      - {center: [31.521, 26.246], radius: 1.5}
      - {center: [30.139, 26.468], radius: 1.5}
      - {center: [28.756, 26.69], radius: 1.5}
      - {center: [27.374, 26.912], radius: 1.5}
      - {center: [25.992, 27.134], radius: 1.5}
      - {center: [24.61, 27.356], radius: 1.5}
      - {center: [23.227, 27.577], radius: 1.5}
      - {center: [21.845, 27.799], radius: 1.5}
      - {center: [20.463, 28.021], radius: 1.5}
    oracle: {waypoints: [[25.782, 9.586], [32.875, 8.0], [35.125, 8.875], [36.625, 10.5], [37.75, 15.625], [39.25, 26.5], [38.5, 28.5], [30.62, 39.728]], planned_length: 43.972, driven_length: 43.4832, optimal_time: 14.4944, step_limit: 87, oracle_steps: 52, min_clearance: 3.2692, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.2058, average_visibility: 6.5844, dispersion: 1.6949, characteristic_dimension: 10.2539, tortuosity: 1.4404, trap_depth: 13.6049, score: 0.4346}
  - name: cup-hard-007
    dim: 2
    family: cup
    tier: hard
    step_limit: 88
    start: {position: [15.832, 38.724], heading: -0.816}
    target: {center: [32.765, 12.435], radius: 2.0}
    obstacles:
      - {center: [19.753, 20.813], radius: 1.5}
      - {center: [18.971, 22.027], radius: 1.5}
      - {center: [18.189, 23.241], radius: 1.5}
      - {center: [17.407, 24.456], radius: 1.5}
      - {center: [16.625, 25.67], radius: 1.5}
      - {center: [15.842, 26.884], radius: 1.5}
      - {center: [15.06, 28.099], radius: 1.5}
      - {center: [14.278, 29.313], radius: 1.5}
      - {center: [13.496, 30.527], radius: 1.5}
      - {center: [31.523, 28.394], radius: 1.5}
      - {center: [30.741, 29.608], radius: 1.5}
      - {center: [29.959, 30.822], radius: 1.5}
      - {center: [29.177, 32.037], radius: 1.5}
      - {center: [28.394, 33.251], radius: 1.5}
      - {center: [27.612, 34.465], radius: 1.5}
      - {center: [26.83, 35.68], radius: 1.5}
      - {center: [26.048, 36.894], radius: 1.5}
      - {center: [25.266, 38.108], radius: 1.5}
      - {center: [20.535, 19.598], radius: 1.5}
      - {center: [21.712, 20.356], radius: 1.5}
      - {center: [22.889, 21.115], radius: 1.5}
      - {center: [24.066, 21.873], radius: 1.5}
      - {center: [25.243, 22.631], radius: 1.5}
      - {center: [26.42, 23.389], radius: 1.5}
      - {center: [27.597, 24.147], radius: 1.5}
      - {center: [28.774, 24.905], radius: 1.5}
      - {center: [29.951, 25.663], radius: 1.5}
      - {center: [31.128, 26.421], radius: 1.5}
      - {center: [32.305, 27.179], radius: 1.5}
    oracle: {waypoints: [[15.832, 38.724], [9.125, 33.0], [8.5, 30.75], [9.25, 27.875], [17.25, 15.75], [27.375, 12.375], [32.765, 12.435]], planned_length: 44.7133, driven_length: 43.8363, optimal_time: 14.6121, step_limit: 88, oracle_steps: 52, min_clearance: 3.1665, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.1899, average_visibility: 6.5955, dispersion: 1.6111, characteristic_dimension: 10.2006, tortuosity: 1.4299, trap_depth: 13.6745, score: 0.433}
  - name: cup-hard-008
    dim: 2
    family: cup
    tier: hard
    step_limit: 86
    start: {position: [37.157, 34.023], heading: -2.844}
    target: {center: [12.604, 16.054], radius: 2.0}
    obstacles:
      - {center: [18.909, 30.335], radius: 1.5}
      - {center: [20.075, 31.188], radius: 1.5}
      - {center: [21.241, 32.041], radius: 1.5}
      - {center: [22.406, 32.894], radius: 1.5}
      - {center: [23.572, 33.747], radius: 1.5}
      - {center: [24.738, 34.6], radius: 1.5}
      - {center: [25.903, 35.453], radius: 1.5}
      - {center: [27.069, 36.306], radius: 1.5}
      - {center: [28.234, 37.159], radius: 1.5}
      - {center: [27.178, 19.037], radius: 1.5}
      - {center: [28.343, 19.89], radius: 1.5}
      - {center: [29.509, 20.743], radius: 1.5}
      - {center: [30.675, 21.596], radius: 1.5}
      - {center: [31.84, 22.449], radius: 1.5}
      - {center: [33.006, 23.302], radius: 1.5}
      - {center: [34.171, 24.155], radius: 1.5}
      - {center: [35.337, 25.009], radius: 1.5}
      - {center: [36.503, 25.862], radius: 1.5}
      - {center: [17.744, 29.482], radius: 1.5}
      - {center: [18.571, 28.352], radius: 1.5}
      - {center: [19.397, 27.222], radius: 1.5}
      - {center: [20.224, 26.092], radius: 1.5}
      - {center: [21.051, 24.963], radius: 1.5}
      - {center: [21.878, 23.833], radius: 1.5}
      - {center: [22.705, 22.703], radius: 1.5}
      - {center: [23.532, 21.573], radius: 1.5}
      - {center: [24.358, 20.444], radius: 1.5}
      - {center: [25.185, 19.314], radius: 1.5}
      - {center: [26.012, 18.184], radius: 1.5}
    oracle: {waypoints: [[37.157, 34.023], [41.375, 27.0], [41.25, 24.25], [39.75, 22.0], [28.125, 13.625], [26.125, 13.125], [12.604, 16.054]], planned_length: 43.8731, driven_length: 42.9849, optimal_time: 14.3283, step_limit: 86, oracle_steps: 51, min_clearance: 3.2076, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.2631, average_visibility: 6.5881, dispersion: 1.7401, characteristic_dimension: 10.301, tortuosity: 1.442, trap_depth: 13.7569, score: 0.4331}
  - name: cup-hard-009
    dim: 2
    family: cup
    tier: hard
    step_limit: 88
    start: {position: [10.58, 31.125], heading: 0.383}
    target: {center: [42.207, 29.622], radius: 2.0}
    obstacles:
      - {center: [28.347, 22.41], radius: 1.5}
      - {center: [26.904, 22.479], radius: 1.5}
      - {center: [25.462, 22.547], radius: 1.5}
      - {center: [24.019, 22.616], radius: 1.5}
      - {center: [22.576, 22.684], radius: 1.5}
      - {center: [21.133, 22.753], radius: 1.5}
      - {center: [19.69, 22.822], radius: 1.5}
      - {center: [18.247, 22.89], radius: 1.5}
      - {center: [16.805, 22.959], radius: 1.5}
      - {center: [29.012, 36.394], radius: 1.5}
      - {center: [27.569, 36.463], radius: 1.5}
      - {center: [26.126, 36.531], radius: 1.5}
      - {center: [24.683, 36.6], radius: 1.5}
      - {center: [23.241, 36.669], radius: 1.5}
      - {center: [21.798, 36.737], radius: 1.5}
      - {center: [20.355, 36.806], radius: 1.5}
      - {center: [18.912, 36.874], radius: 1.5}
      - {center: [17.469, 36.943], radius: 1.5}
      - {center: [29.79, 22.341], radius: 1.5}
      - {center: [29.856, 23.74], radius: 1.5}
      - {center: [29.923, 25.138], radius: 1.5}
      - {center: [29.989, 26.537], radius: 1.5}
      - {center: [30.056, 27.935], radius: 1.5}
      - {center: [30.122, 29.334], radius: 1.5}
      - {center: [30.189, 30.732], radius: 1.5}
      - {center: [30.255, 32.13], radius: 1.5}
      - {center: [30.322, 33.529], radius: 1.5}
      - {center: [30.388, 34.927], radius: 1.5}
      - {center: [30.455, 36.326], radius: 1.5}
    oracle: {waypoints: [[10.58, 31.125], [13.5, 40.0], [15.125, 41.375], [17.625, 42.0], [31.875, 41.125], [33.75, 40.125], [42.207, 29.622]], planned_length: 43.9351, driven_length: 43.5562, optimal_time: 14.5187, step_limit: 88, oracle_steps: 49, min_clearance: 3.1751, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.226, average_visibility: 6.5934, dispersion: 1.6723, characteristic_dimension: 10.2361, tortuosity: 1.3876, trap_depth: 13.9479, score: 0.4291}
  - name: cup-hard-010
    dim: 2
    family: cup
    tier: hard
    step_limit: 90
    start: {position: [41.09, 33.457], heading: 2.905}
    target: {center: [10.194, 32.351], radius: 2.0}
    obstacles:
      - {center: [24.51, 39.524], radius: 1.5}
      - {center: [25.954, 39.576], radius: 1.5}
      - {center: [27.397, 39.628], radius: 1.5}
      - {center: [28.841, 39.679], radius: 1.5}
      - {center: [30.284, 39.731], radius: 1.5}
      - {center: [31.728, 39.783], radius: 1.5}
      - {center: [33.171, 39.834], radius: 1.5}
      - {center: [34.615, 39.886], radius: 1.5}
      - {center: [36.059, 39.938], radius: 1.5}
      - {center: [25.011, 25.533], radius: 1.5}
      - {center: [26.455, 25.585], radius: 1.5}
      - {center: [27.898, 25.637], radius: 1.5}
      - {center: [29.342, 25.688], radius: 1.5}
      - {center: [30.785, 25.74], radius: 1.5}
      - {center: [32.229, 25.792], radius: 1.5}
      - {center: [33.672, 25.843], radius: 1.5}
      - {center: [35.116, 25.895], radius: 1.5}
      - {center: [36.559, 25.947], radius: 1.5}
      - {center: [23.067, 39.473], radius: 1.5}
      - {center: [23.117, 38.074], radius: 1.5}
      - {center: [23.167, 36.674], radius: 1.5}
      - {center: [23.217, 35.275], radius: 1.5}
      - {center: [23.267, 33.876], radius: 1.5}
      - {center: [23.317, 32.477], radius: 1.5}
      - {center: [23.367, 31.078], radius: 1.5}
      - {center: [23.417, 29.679], radius: 1.5}
      - {center: [23.468, 28.28], radius: 1.5}
      - {center: [23.518, 26.881], radius: 1.5}
      - {center: [23.568, 25.482], radius: 1.5}
    oracle: {waypoints: [[41.09, 33.457], [40.625, 42.0], [39.0, 44.0], [37.5, 44.75], [34.25, 44.875], [22.0, 44.375], [19.75, 43.25], [10.194, 32.351]], planned_length: 45.3328, driven_length: 44.9465, optimal_time: 14.9822, step_limit: 90, oracle_steps: 52, min_clearance: 3.2832, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.1714, average_visibility: 6.495, dispersion: 2.623, characteristic_dimension: 8.563, tortuosity: 1.4663, trap_depth: 13.9796, score: 0.4847}
  - name: cup-hard-011
    dim: 2
    family: cup
    tier: hard
    step_limit: 90
    start: {position: [42.27, 27.221], heading: 2.867}
    target: {center: [10.605, 27.517], radius: 2.0}
    obstacles:
      - {center: [25.31, 34.807], radius: 1.5}
      - {center: [26.754, 34.793], radius: 1.5}
      - {center: [28.199, 34.78], radius: 1.5}
      - {center: [29.643, 34.766], radius: 1.5}
      - {center: [31.087, 34.753], radius: 1.5}
      - {center: [32.532, 34.739], radius: 1.5}
      - {center: [33.976, 34.726], radius: 1.5}
      - {center: [35.42, 34.712], radius: 1.5}
      - {center: [36.865, 34.699], radius: 1.5}
      - {center: [25.179, 20.807], radius: 1.5}
      - {center: [26.623, 20.794], radius: 1.5}
      - {center: [28.068, 20.78], radius: 1.5}
      - {center: [29.512, 20.767], radius: 1.5}
      - {center: [30.956, 20.753], radius: 1.5}
      - {center: [32.401, 20.74], radius: 1.5}
      - {center: [33.845, 20.726], radius: 1.5}
      - {center: [35.29, 20.713], radius: 1.5}
      - {center: [36.734, 20.699], radius: 1.5}
      - {center: [23.865, 34.82], radius: 1.5}
      - {center: [23.852, 33.42], radius: 1.5}
      - {center: [23.839, 32.02], radius: 1.5}
      - {center: [23.826, 30.62], radius: 1.5}
      - {center: [23.813, 29.22], radius: 1.5}
      - {center: [23.8, 27.82], radius: 1.5}
      - {center: [23.787, 26.42], radius: 1.5}
      - {center: [23.774, 25.021], radius: 1.5}
      - {center: [23.761, 23.621], radius: 1.5}
      - {center: [23.748, 22.221], radius: 1.5}
      - {center: [23.735, 20.821], radius: 1.5}
    oracle: {waypoints: [[42.27, 27.221], [41.125, 18.25], [39.25, 16.375], [37.5, 15.75], [23.0, 15.875], [20.5, 17.0], [10.605, 27.517]], planned_length: 45.2359, driven_length: 44.6458, optimal_time: 14.8819, step_limit: 90, oracle_steps: 52, min_clearance: 3.1901, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.1664, average_visibility: 6.5968, dispersion: 1.6813, characteristic_dimension: 10.1915, tortuosity: 1.4285, trap_depth: 13.9186, score: 0.4352}
  - name: cup-hard-012
    dim: 2
    family: cup
    tier: hard
    step_limit: 95
    start: {position: [40.181, 17.844], heading: 2.749}
    target: {center: [9.738, 32.175], radius: 2.0}
    obstacles:
      - {center: [27.39, 31.73], radius: 1.5}
      - {center: [28.697, 31.114], radius: 1.5}
      - {center: [30.004, 30.499], radius: 1.5}
      - {center: [31.31, 29.884], radius: 1.5}
      - {center: [32.617, 29.269], radius: 1.5}
      - {center: [33.924, 28.653], radius: 1.5}
      - {center: [35.231, 28.038], radius: 1.5}
      - {center: [36.538, 27.423], radius: 1.5}
      - {center: [37.845, 26.808], radius: 1.5}
      - {center: [21.427, 19.063], radius: 1.5}
      - {center: [22.734, 18.448], radius: 1.5}
      - {center: [24.041, 17.832], radius: 1.5}
      - {center: [25.347, 17.217], radius: 1.5}
      - {center: [26.654, 16.602], radius: 1.5}
      - {center: [27.961, 15.987], radius: 1.5}
      - {center: [29.268, 15.372], radius: 1.5}
      - {center: [30.575, 14.756], radius: 1.5}
      - {center: [31.882, 14.141], radius: 1.5}
      - {center: [26.083, 32.345], radius: 1.5}
      - {center: [25.487, 31.078], radius: 1.5}
      - {center: [24.89, 29.811], radius: 1.5}
      - {center: [24.294, 28.545], radius: 1.5}
      - {center: [23.698, 27.278], radius: 1.5}
      - {center: [23.101, 26.011], radius: 1.5}
      - {center: [22.505, 24.745], radius: 1.5}
      - {center: [21.909, 23.478], radius: 1.5}
      - {center: [21.313, 22.211], radius: 1.5}
      - {center: [20.716, 20.945], radius: 1.5}
      - {center: [20.12, 19.678], radius: 1.5}
    oracle: {waypoints: [[40.181, 17.844], [34.875, 10.125], [33.0, 9.25], [30.25, 9.375], [17.0, 15.75], [9.625, 26.375], [9.738, 32.175]], planned_length: 47.6274, driven_length: 47.4989, optimal_time: 15.833, step_limit: 95, oracle_steps: 55, min_clearance: 3.1465, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.2415, average_visibility: 6.6335, dispersion: 1.5312, characteristic_dimension: 10.3018, tortuosity: 1.4155, trap_depth: 13.5515, score: 0.4261}
  - name: cup-hard-013
    dim: 2
    family: cup
    tier: hard
    step_limit: 92
    start: {position: [19.005, 39.141], heading: -0.746}
    target: {center: [29.676, 8.799], radius: 2.0}
    obstacles:
      - {center: [18.522, 21.106], radius: 1.5}
      - {center: [18.043, 22.469], radius: 1.5}
      - {center: [17.563, 23.831], radius: 1.5}
      - {center: [17.084, 25.194], radius: 1.5}
      - {center: [16.605, 26.557], radius: 1.5}
      - {center: [16.126, 27.919], radius: 1.5}
      - {center: [15.646, 29.282], radius: 1.5}
      - {center: [15.167, 30.645], radius: 1.5}
      - {center: [14.688, 32.007], radius: 1.5}
      - {center: [31.729, 25.751], radius: 1.5}
      - {center: [31.25, 27.114], radius: 1.5}
      - {center: [30.77, 28.476], radius: 1.5}
      - {center: [30.291, 29.839], radius: 1.5}
      - {center: [29.812, 31.202], radius: 1.5}
      - {center: [29.333, 32.564], radius: 1.5}
      - {center: [28.853, 33.927], radius: 1.5}
      - {center: [28.374, 35.29], radius: 1.5}
      - {center: [27.895, 36.652], radius: 1.5}
      - {center: [19.001, 19.744], radius: 1.5}
      - {center: [20.322, 20.208], radius: 1.5}
      - {center: [21.642, 20.673], radius: 1.5}
      - {center: [22.963, 21.137], radius: 1.5}
      - {center: [24.284, 21.602], radius: 1.5}
      - {center: [25.604, 22.066], radius: 1.5}
      - {center: [26.925, 22.531], radius: 1.5}
      - {center: [28.246, 22.995], radius: 1.5}
      - {center: [29.567, 23.46], radius: 1.5}
      - {center: [30.887, 23.924], radius: 1.5}
      - {center: [32.208, 24.389], radius: 1.5}
    oracle: {waypoints: [[19.005, 39.141], [12.0, 36.25], [10.5, 34.75], [9.625, 32.375], [9.875, 30.625], [14.625, 17.25], [24.875, 8.875], [29.676, 8.799]], planned_length: 46.2297, driven_length: 45.5105, optimal_time: 15.1702, step_limit: 92, oracle_steps: 55, min_clearance: 3.2732, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.2001, average_visibility: 6.6224, dispersion: 1.5699, characteristic_dimension: 10.2174, tortuosity: 1.4373, trap_depth: 13.4147, score: 0.4315}
  - name: cup-hard-014
    dim: 2
    family: cup
    tier: hard
    step_limit: 89
    start: {position: [34.856, 38.826], heading: -2.049}
    target: {center: [17.002, 10.956], radius: 2.0}
    obstacles:
      - {center: [19.305, 26.541], radius: 1.5}
      - {center: [20.084, 27.757], radius: 1.5}
      - {center: [20.863, 28.974], radius: 1.5}
      - {center: [21.642, 30.19], radius: 1.5}
      - {center: [22.422, 31.406], radius: 1.5}
      - {center: [23.201, 32.623], radius: 1.5}
      - {center: [23.98, 33.839], radius: 1.5}
      - {center: [24.759, 35.055], radius: 1.5}
      - {center: [25.538, 36.271], radius: 1.5}
      - {center: [31.094, 18.989], radius: 1.5}
      - {center: [31.873, 20.206], radius: 1.5}
      - {center: [32.652, 21.422], radius: 1.5}
      - {center: [33.431, 22.638], radius: 1.5}
      - {center: [34.21, 23.855], radius: 1.5}
      - {center: [34.989, 25.071], radius: 1.5}
      - {center: [35.768, 26.287], radius: 1.5}
      - {center: [36.548, 27.503], radius: 1.5}
      - {center: [37.327, 28.72], radius: 1.5}
      - {center: [18.526, 25.325], radius: 1.5}
      - {center: [19.705, 24.57], radius: 1.5}
      - {center: [20.884, 23.814], radius: 1.5}
      - {center: [22.062, 23.059], radius: 1.5}
      - {center: [23.241, 22.304], radius: 1.5}
      - {center: [24.42, 21.549], radius: 1.5}
      - {center: [25.599, 20.794], radius: 1.5}
      - {center: [26.778, 20.039], radius: 1.5}
      - {center: [27.957, 19.283], radius: 1.5}
      - {center: [29.136, 18.528], radius: 1.5}
      - {center: [30.314, 17.773], radius: 1.5}
    oracle: {waypoints: [[34.856, 38.826], [25.0, 41.25], [23.0, 40.625], [17.125, 32.875], [13.5, 25.875], [13.75, 23.75], [17.002, 10.956]], planned_length: 45.1936, driven_length: 44.0514, optimal_time: 14.6838, step_limit: 89, oracle_steps: 51, min_clearance: 3.3608, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.1531, average_visibility: 6.6096, dispersion: 1.6374, characteristic_dimension: 10.1826, tortuosity: 1.3654, trap_depth: 13.7982, score: 0.4291}
  - name: cup-hard-015
    dim: 2
    family: cup
    tier: hard
    step_limit: 90
    start: {position: [38.271, 35.31], heading: -2.729}
    target: {center: [11.44, 17.182], radius: 2.0}
    obstacles:
      - {center: [18.879, 30.851], radius: 1.5}
      - {center: [20.076, 31.66], radius: 1.5}
      - {center: [21.273, 32.468], radius: 1.5}
      - {center: [22.47, 33.277], radius: 1.5}
      - {center: [23.667, 34.085], radius: 1.5}
      - {center: [24.864, 34.894], radius: 1.5}
      - {center: [26.061, 35.703], radius: 1.5}
      - {center: [27.257, 36.511], radius: 1.5}
      - {center: [28.454, 37.32], radius: 1.5}
      - {center: [26.717, 19.25], radius: 1.5}
      - {center: [27.914, 20.059], radius: 1.5}
      - {center: [29.111, 20.868], radius: 1.5}
      - {center: [30.308, 21.676], radius: 1.5}
      - {center: [31.504, 22.485], radius: 1.5}
      - {center: [32.701, 23.294], radius: 1.5}
      - {center: [33.898, 24.102], radius: 1.5}
      - {center: [35.095, 24.911], radius: 1.5}
      - {center: [36.292, 25.719], radius: 1.5}
      - {center: [17.682, 30.042], radius: 1.5}
      - {center: [18.466, 28.882], radius: 1.5}
      - {center: [19.25, 27.722], radius: 1.5}
      - {center: [20.034, 26.562], radius: 1.5}
      - {center: [20.817, 25.402], radius: 1.5}
      - {center: [21.601, 24.242], radius: 1.5}
      - {center: [22.385, 23.082], radius: 1.5}
      - {center: [23.169, 21.922], radius: 1.5}
      - {center: [23.953, 20.762], radius: 1.5}
      - {center: [24.736, 19.602], radius: 1.5}
      - {center: [25.52, 18.442], radius: 1.5}
    oracle: {waypoints: [[38.271, 35.31], [41.375, 25.875], [41.0, 24.0], [40.125, 22.5], [33.125, 17.125], [26.375, 13.5], [24.125, 13.625], [11.44, 17.182]], planned_length: 45.4963, driven_length: 44.6355, optimal_time: 14.8785, step_limit: 90, oracle_steps: 51, min_clearance: 3.4229, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.2584, average_visibility: 6.6265, dispersion: 1.6393, characteristic_dimension: 10.2762, tortuosity: 1.405, trap_depth: 13.7805, score: 0.4276}
  - name: cup-hard-016
    dim: 2
    family: cup
    tier: hard
    step_limit: 89
    start: {position: [15.975, 11.69], heading: 1.504}
    target: {center: [31.174, 39.44], radius: 2.0}
    obstacles:
      - {center: [31.305, 24.578], radius: 1.5}
      - {center: [30.611, 23.311], radius: 1.5}
      - {center: [29.917, 22.044], radius: 1.5}
      - {center: [29.223, 20.777], radius: 1.5}
      - {center: [28.529, 19.51], radius: 1.5}
      - {center: [27.835, 18.243], radius: 1.5}
      - {center: [27.141, 16.977], radius: 1.5}
      - {center: [26.447, 15.71], radius: 1.5}
      - {center: [25.754, 14.443], radius: 1.5}
      - {center: [19.026, 31.303], radius: 1.5}
      - {center: [18.332, 30.036], radius: 1.5}
      - {center: [17.638, 28.769], radius: 1.5}
      - {center: [16.944, 27.503], radius: 1.5}
      - {center: [16.25, 26.236], radius: 1.5}
      - {center: [15.556, 24.969], radius: 1.5}
      - {center: [14.863, 23.702], radius: 1.5}
      - {center: [14.169, 22.435], radius: 1.5}
      - {center: [13.475, 21.168], radius: 1.5}
      - {center: [31.999, 25.845], radius: 1.5}
      - {center: [30.771, 26.517], radius: 1.5}
      - {center: [29.543, 27.19], radius: 1.5}
      - {center: [28.315, 27.862], radius: 1.5}
      - {center: [27.087, 28.535], radius: 1.5}
      - {center: [25.859, 29.207], radius: 1.5}
      - {center: [24.631, 29.88], radius: 1.5}
      - {center: [23.403, 30.552], radius: 1.5}
      - {center: [22.176, 31.225], radius: 1.5}
      - {center: [20.948, 31.897], radius: 1.5}
      - {center: [19.72, 32.57], radius: 1.5}
    oracle: {waypoints: [[15.975, 11.69], [9.125, 18.625], [8.5, 20.625], [8.875, 23.25], [16.0, 36.0], [23.125, 39.375], [31.174, 39.44]], planned_length: 45.0336, driven_length: 44.2671, optimal_time: 14.7557, step_limit: 89, oracle_steps: 50, min_clearance: 3.1921, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.1935, average_visibility: 6.616, dispersion: 1.6154, characteristic_dimension: 10.1972, tortuosity: 1.4233, trap_depth: 13.5645, score: 0.432}
  - name: cup-hard-017
    dim: 2
    family: cup
    tier: hard
    step_limit: 86
    start: {position: [38.145, 32.52], heading: -2.84}
    target: {center: [11.509, 14.706], radius: 2.0}
    obstacles:
      - {center: [18.375, 29.002], radius: 1.5}
      - {center: [19.576, 29.805], radius: 1.5}
      - {center: [20.776, 30.608], radius: 1.5}
      - {center: [21.977, 31.411], radius: 1.5}
      - {center: [23.178, 32.214], radius: 1.5}
      - {center: [24.378, 33.017], radius: 1.5}
      - {center: [25.579, 33.82], radius: 1.5}
      - {center: [26.78, 34.623], radius: 1.5}
      - {center: [27.98, 35.426], radius: 1.5}
      - {center: [26.158, 17.365], radius: 1.5}
      - {center: [27.358, 18.168], radius: 1.5}
      - {center: [28.559, 18.971], radius: 1.5}
      - {center: [29.76, 19.774], radius: 1.5}
      - {center: [30.96, 20.577], radius: 1.5}
      - {center: [32.161, 21.38], radius: 1.5}
      - {center: [33.362, 22.183], radius: 1.5}
      - {center: [34.562, 22.986], radius: 1.5}
      - {center: [35.763, 23.789], radius: 1.5}
      - {center: [17.174, 28.199], radius: 1.5}
      - {center: [17.953, 27.036], radius: 1.5}
      - {center: [18.731, 25.872], radius: 1.5}
      - {center: [19.509, 24.708], radius: 1.5}
      - {center: [20.287, 23.544], radius: 1.5}
      - {center: [21.066, 22.381], radius: 1.5}
      - {center: [21.844, 21.217], radius: 1.5}
      - {center: [22.622, 20.053], radius: 1.5}
      - {center: [23.4, 18.889], radius: 1.5}
      - {center: [24.179, 17.726], radius: 1.5}
      - {center: [24.957, 16.562], radius: 1.5}
    oracle: {waypoints: [[38.145, 32.52], [40.75, 23.375], [40.0, 21.125], [31.375, 14.625], [25.75, 11.625], [11.509, 14.706]], planned_length: 43.626, driven_length: 42.6279, optimal_time: 14.2093, step_limit: 86, oracle_steps: 50, min_clearance: 3.2336, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.1578, average_visibility: 6.5788, dispersion: 1.6932, characteristic_dimension: 10.2076, tortuosity: 1.3614, trap_depth: 13.7217, score: 0.4301}
  - name: cup-hard-018
    dim: 2
    family: cup
    tier: hard
    step_limit: 91
    start: {position: [38.991, 30.534], heading: -2.241}
    target: {center: [10.47, 14.918], radius: 2.0}
    obstacles:
      - {center: [20.178, 28.807], radius: 1.5}
      - {center: [21.445, 29.501], radius: 1.5}
      - {center: [22.712, 30.194], radius: 1.5}
      - {center: [23.979, 30.888], radius: 1.5}
      - {center: [25.246, 31.582], radius: 1.5}
      - {center: [26.513, 32.275], radius: 1.5}
      - {center: [27.78, 32.969], radius: 1.5}
      - {center: [29.047, 33.663], radius: 1.5}
      - {center: [30.314, 34.356], radius: 1.5}
      - {center: [26.902, 16.527], radius: 1.5}
      - {center: [28.169, 17.221], radius: 1.5}
      - {center: [29.436, 17.914], radius: 1.5}
      - {center: [30.703, 18.608], radius: 1.5}
      - {center: [31.97, 19.302], radius: 1.5}
      - {center: [33.237, 19.996], radius: 1.5}
      - {center: [34.504, 20.689], radius: 1.5}
      - {center: [35.771, 21.383], radius: 1.5}
      - {center: [37.038, 22.077], radius: 1.5}
      - {center: [18.911, 28.113], radius: 1.5}
      - {center: [19.584, 26.885], radius: 1.5}
      - {center: [20.256, 25.657], radius: 1.5}
      - {center: [20.928, 24.429], radius: 1.5}
      - {center: [21.601, 23.201], radius: 1.5}
      - {center: [22.273, 21.973], radius: 1.5}
      - {center: [22.945, 20.745], radius: 1.5}
      - {center: [23.618, 19.517], radius: 1.5}
      - {center: [24.29, 18.289], radius: 1.5}
      - {center: [24.962, 17.061], radius: 1.5}
      - {center: [25.635, 15.833], radius: 1.5}
    oracle: {waypoints: [[38.991, 30.534], [42.0, 22.75], [41.625, 20.0], [39.375, 17.625], [27.0, 11.0], [24.875, 10.875], [10.47, 14.918]], planned_length: 45.5194, driven_length: 45.0571, optimal_time: 15.019, step_limit: 91, oracle_steps: 51, min_clearance: 3.2252, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.2591, average_visibility: 6.6077, dispersion: 1.6304, characteristic_dimension: 10.2616, tortuosity: 1.3999, trap_depth: 13.6522, score: 0.4276}
  - name: cup-hard-019
    dim: 2
    family: cup
    tier: hard
    step_limit: 87
    start: {position: [9.533, 30.415], heading: 0.072}
    target: {center: [38.814, 21.629], radius: 2.0}
    obstacles:
      - {center: [24.999, 19.315], radius: 1.5}
      - {center: [23.616, 19.73], radius: 1.5}
      - {center: [22.232, 20.145], radius: 1.5}
      - {center: [20.849, 20.56], radius: 1.5}
      - {center: [19.465, 20.975], radius: 1.5}
      - {center: [18.082, 21.391], radius: 1.5}
      - {center: [16.698, 21.806], radius: 1.5}
      - {center: [15.315, 22.221], radius: 1.5}
      - {center: [13.931, 22.636], radius: 1.5}
      - {center: [29.023, 32.724], radius: 1.5}
      - {center: [27.64, 33.139], radius: 1.5}
      - {center: [26.256, 33.554], radius: 1.5}
      - {center: [24.873, 33.97], radius: 1.5}
      - {center: [23.489, 34.385], radius: 1.5}
      - {center: [22.106, 34.8], radius: 1.5}
      - {center: [20.722, 35.215], radius: 1.5}
      - {center: [19.339, 35.63], radius: 1.5}
      - {center: [17.955, 36.045], radius: 1.5}
      - {center: [26.383, 18.9], radius: 1.5}
      - {center: [26.785, 20.241], radius: 1.5}
      - {center: [27.188, 21.582], radius: 1.5}
      - {center: [27.59, 22.922], radius: 1.5}
      - {center: [27.992, 24.263], radius: 1.5}
      - {center: [28.395, 25.604], radius: 1.5}
      - {center: [28.797, 26.945], radius: 1.5}
      - {center: [29.199, 28.286], radius: 1.5}
      - {center: [29.602, 29.627], radius: 1.5}
      - {center: [30.004, 30.968], radius: 1.5}
      - {center: [30.407, 32.309], radius: 1.5}
    oracle: {waypoints: [[9.533, 30.415], [9.125, 21.25], [10.25, 19.25], [12.375, 17.875], [25.875, 13.875], [27.875, 14.125], [38.814, 21.629]], planned_length: 43.361, driven_length: 43.2299, optimal_time: 14.41, step_limit: 87, oracle_steps: 51, min_clearance: 3.2532, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.2407, average_visibility: 6.582, dispersion: 1.7257, characteristic_dimension: 10.2428, tortuosity: 1.4184, trap_depth: 13.5175, score: 0.4326}
  - name: cup-hard-020
    dim: 2
    family: cup
    tier: hard
    step_limit: 84
    start: {position: [22.988, 39.436], heading: -1.697}
    target: {center: [32.448, 9.901], radius: 2.0}
    obstacles:
      - {center: [20.735, 19.257], radius: 1.5}
      - {center: [20.294, 20.633], radius: 1.5}
      - {center: [19.854, 22.009], radius: 1.5}
      - {center: [19.413, 23.384], radius: 1.5}
      - {center: [18.973, 24.76], radius: 1.5}
      - {center: [18.532, 26.135], radius: 1.5}
      - {center: [18.091, 27.511], radius: 1.5}
      - {center: [17.651, 28.887], radius: 1.5}
      - {center: [17.21, 30.262], radius: 1.5}
      - {center: [34.068, 23.528], radius: 1.5}
      - {center: [33.627, 24.903], radius: 1.5}
      - {center: [33.187, 26.279], radius: 1.5}
      - {center: [32.746, 27.655], radius: 1.5}
      - {center: [32.305, 29.03], radius: 1.5}
      - {center: [31.865, 30.406], radius: 1.5}
      - {center: [31.424, 31.781], radius: 1.5}
      - {center: [30.984, 33.157], radius: 1.5}
      - {center: [30.543, 34.533], radius: 1.5}
      - {center: [21.176, 17.882], radius: 1.5}
      - {center: [22.509, 18.309], radius: 1.5}
      - {center: [23.842, 18.736], radius: 1.5}
      - {center: [25.176, 19.163], radius: 1.5}
      - {center: [26.509, 19.59], radius: 1.5}
      - {center: [27.842, 20.017], radius: 1.5}
      - {center: [29.175, 20.444], radius: 1.5}
      - {center: [30.509, 20.871], radius: 1.5}
      - {center: [31.842, 21.298], radius: 1.5}
      - {center: [33.175, 21.725], radius: 1.5}
      - {center: [34.508, 22.152], radius: 1.5}
    oracle: {waypoints: [[22.988, 39.436], [31.875, 39.375], [33.75, 38.375], [34.75, 37.25], [39.5, 22.625], [39.25, 20.5], [32.448, 9.901]], planned_length: 42.628, driven_length: 41.8231, optimal_time: 13.941, step_limit: 84, oracle_steps: 49, min_clearance: 3.1336, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.3414, average_visibility: 6.5682, dispersion: 1.7442, characteristic_dimension: 10.3529, tortuosity: 1.3745, trap_depth: 13.527, score: 0.4248}
  - name: cup-hard-021
    dim: 2
    family: cup
    tier: hard
    step_limit: 85
    start: {position: [15.704, 12.613], heading: 1.312}
    target: {center: [35.136, 37.549], radius: 2.0}
    obstacles:
      - {center: [33.889, 22.749], radius: 1.5}
      - {center: [33.001, 21.609], radius: 1.5}
      - {center: [32.113, 20.47], radius: 1.5}
      - {center: [31.225, 19.331], radius: 1.5}
      - {center: [30.338, 18.191], radius: 1.5}
      - {center: [29.45, 17.052], radius: 1.5}
      - {center: [28.562, 15.913], radius: 1.5}
      - {center: [27.674, 14.773], radius: 1.5}
      - {center: [26.786, 13.634], radius: 1.5}
      - {center: [22.846, 31.354], radius: 1.5}
      - {center: [21.958, 30.215], radius: 1.5}
      - {center: [21.07, 29.075], radius: 1.5}
      - {center: [20.182, 27.936], radius: 1.5}
      - {center: [19.295, 26.797], radius: 1.5}
      - {center: [18.407, 25.657], radius: 1.5}
      - {center: [17.519, 24.518], radius: 1.5}
      - {center: [16.631, 23.379], radius: 1.5}
      - {center: [15.743, 22.239], radius: 1.5}
      - {center: [34.777, 23.888], radius: 1.5}
      - {center: [33.673, 24.749], radius: 1.5}
      - {center: [32.568, 25.609], radius: 1.5}
      - {center: [31.464, 26.47], radius: 1.5}
      - {center: [30.36, 27.33], radius: 1.5}
      - {center: [29.255, 28.191], radius: 1.5}
      - {center: [28.151, 29.051], radius: 1.5}
      - {center: [27.047, 29.912], radius: 1.5}
      - {center: [25.943, 30.772], radius: 1.5}
      - {center: [24.838, 31.633], radius: 1.5}
      - {center: [23.734, 32.494], radius: 1.5}
    oracle: {waypoints: [[15.704, 12.613], [10.75, 21.625], [11.125, 24.25], [20.125, 36.0], [23.875, 37.625], [35.136, 37.549]], planned_length: 43.0845, driven_length: 42.1321, optimal_time: 14.044, step_limit: 85, oracle_steps: 47, min_clearance: 3.1733, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.1519, average_visibility: 6.5864, dispersion: 1.7241, characteristic_dimension: 10.1539, tortuosity: 1.3629, trap_depth: 13.7847, score: 0.4317}
  - name: cup-hard-022
    dim: 2
    family: cup
    tier: hard
    step_limit: 90
    start: {position: [10.848, 29.864], heading: -0.861}
    target: {center: [40.068, 19.191], radius: 2.0}
    obstacles:
      - {center: [24.6, 17.649], radius: 1.5}
      - {center: [23.243, 18.145], radius: 1.5}
      - {center: [21.886, 18.64], radius: 1.5}
      - {center: [20.529, 19.136], radius: 1.5}
      - {center: [19.173, 19.632], radius: 1.5}
      - {center: [17.816, 20.127], radius: 1.5}
      - {center: [16.459, 20.623], radius: 1.5}
      - {center: [15.102, 21.118], radius: 1.5}
      - {center: [13.746, 21.614], radius: 1.5}
      - {center: [29.403, 30.799], radius: 1.5}
      - {center: [28.046, 31.295], radius: 1.5}
      - {center: [26.69, 31.791], radius: 1.5}
      - {center: [25.333, 32.286], radius: 1.5}
      - {center: [23.976, 32.782], radius: 1.5}
      - {center: [22.619, 33.277], radius: 1.5}
      - {center: [21.263, 33.773], radius: 1.5}
      - {center: [19.906, 34.269], radius: 1.5}
      - {center: [18.549, 34.764], radius: 1.5}
      - {center: [25.956, 17.154], radius: 1.5}
      - {center: [26.437, 18.469], radius: 1.5}
      - {center: [26.917, 19.784], radius: 1.5}
      - {center: [27.397, 21.099], radius: 1.5}
      - {center: [27.878, 22.414], radius: 1.5}
      - {center: [28.358, 23.729], radius: 1.5}
      - {center: [28.839, 25.044], radius: 1.5}
      - {center: [29.319, 26.359], radius: 1.5}
      - {center: [29.799, 27.674], radius: 1.5}
      - {center: [30.28, 28.989], radius: 1.5}
      - {center: [30.76, 30.304], radius: 1.5}
    oracle: {waypoints: [[10.848, 29.864], [8.75, 21.125], [9.625, 18.75], [12.125, 16.875], [24.875, 12.25], [27.5, 12.375], [40.068, 19.191]], planned_length: 45.1316, driven_length: 44.6086, optimal_time: 14.8695, step_limit: 90, oracle_steps: 50, min_clearance: 3.257, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.2452, average_visibility: 6.5989, dispersion: 1.7033, characteristic_dimension: 10.2876, tortuosity: 1.4508, trap_depth: 13.5548, score: 0.4335}
  - name: cup-hard-023
    dim: 2
    family: cup
    tier: hard
    step_limit: 84
    start: {position: [8.509, 32.619], heading: 0.301}
    target: {center: [38.747, 26.857], radius: 2.0}
    obstacles:
      - {center: [25.939, 23.315], radius: 1.5}
      - {center: [24.52, 23.585], radius: 1.5}
      - {center: [23.101, 23.855], radius: 1.5}
      - {center: [21.683, 24.126], radius: 1.5}
      - {center: [20.264, 24.396], radius: 1.5}
      - {center: [18.845, 24.666], radius: 1.5}
      - {center: [17.426, 24.937], radius: 1.5}
      - {center: [16.007, 25.207], radius: 1.5}
      - {center: [14.588, 25.477], radius: 1.5}
      - {center: [28.56, 37.067], radius: 1.5}
      - {center: [27.141, 37.338], radius: 1.5}
      - {center: [25.722, 37.608], radius: 1.5}
      - {center: [24.303, 37.878], radius: 1.5}
      - {center: [22.884, 38.149], radius: 1.5}
      - {center: [21.465, 38.419], radius: 1.5}
      - {center: [20.046, 38.689], radius: 1.5}
      - {center: [18.627, 38.96], radius: 1.5}
      - {center: [17.208, 39.23], radius: 1.5}
      - {center: [27.358, 23.044], radius: 1.5}
      - {center: [27.62, 24.419], radius: 1.5}
      - {center: [27.882, 25.795], radius: 1.5}
      - {center: [28.144, 27.17], radius: 1.5}
      - {center: [28.406, 28.545], radius: 1.5}
      - {center: [28.668, 29.921], radius: 1.5}
      - {center: [28.93, 31.296], radius: 1.5}
      - {center: [29.193, 32.671], radius: 1.5}
      - {center: [29.455, 34.046], radius: 1.5}
      - {center: [29.717, 35.422], radius: 1.5}
      - {center: [29.979, 36.797], radius: 1.5}
    oracle: {waypoints: [[8.509, 32.619], [10.125, 23.125], [11.5, 21.5], [14.0, 20.5], [27.875, 18.0], [30.125, 18.875], [38.747, 26.857]], planned_length: 42.7139, driven_length: 41.6878, optimal_time: 13.8959, step_limit: 84, oracle_steps: 49, min_clearance: 3.1747, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.2949, average_visibility: 6.5728, dispersion: 1.7674, characteristic_dimension: 10.3418, tortuosity: 1.3876, trap_depth: 13.8021, score: 0.4279}
  - name: cup-hard-024
    dim: 2
    family: cup
    tier: hard
    step_limit: 91
    start: {position: [11.965, 26.219], heading: -0.86}
    target: {center: [40.035, 15.447], radius: 2.0}
    obstacles:
      - {center: [24.769, 13.917], radius: 1.5}
      - {center: [23.42, 14.434], radius: 1.5}
      - {center: [22.072, 14.952], radius: 1.5}
      - {center: [20.723, 15.469], radius: 1.5}
      - {center: [19.375, 15.987], radius: 1.5}
      - {center: [18.026, 16.504], radius: 1.5}
      - {center: [16.678, 17.022], radius: 1.5}
      - {center: [15.329, 17.539], radius: 1.5}
      - {center: [13.98, 18.057], radius: 1.5}
      - {center: [29.785, 26.987], radius: 1.5}
      - {center: [28.436, 27.505], radius: 1.5}
      - {center: [27.088, 28.022], radius: 1.5}
      - {center: [25.739, 28.54], radius: 1.5}
      - {center: [24.39, 29.057], radius: 1.5}
      - {center: [23.042, 29.575], radius: 1.5}
      - {center: [21.693, 30.092], radius: 1.5}
      - {center: [20.345, 30.61], radius: 1.5}
      - {center: [18.996, 31.127], radius: 1.5}
      - {center: [26.118, 13.399], radius: 1.5}
      - {center: [26.619, 14.706], radius: 1.5}
      - {center: [27.121, 16.013], radius: 1.5}
      - {center: [27.622, 17.32], radius: 1.5}
      - {center: [28.124, 18.628], radius: 1.5}
      - {center: [28.625, 19.935], radius: 1.5}
      - {center: [29.127, 21.242], radius: 1.5}
      - {center: [29.629, 22.549], radius: 1.5}
      - {center: [30.13, 23.856], radius: 1.5}
      - {center: [30.632, 25.163], radius: 1.5}
      - {center: [31.133, 26.47], radius: 1.5}
    oracle: {waypoints: [[11.965, 26.219], [9.0, 18.625], [9.375, 16.0], [11.0, 14.0], [25.0, 8.5], [27.625, 8.625], [40.035, 15.447]], planned_length: 45.212, driven_length: 45.0545, optimal_time: 15.0182, step_limit: 91, oracle_steps: 52, min_clearance: 3.1573, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.3405, average_visibility: 6.5871, dispersion: 1.7143, characteristic_dimension: 10.3473, tortuosity: 1.5038, trap_depth: 13.5826, score: 0.4343}
  - name: cup-hard-025
    dim: 2
    family: cup
    tier: hard
    step_limit: 92
    start: {position: [20.786, 7.144], heading: 1.395}
    target: {center: [26.78, 39.831], radius: 2.0}
    obstacles:
      - {center: [30.923, 22.853], radius: 1.5}
      - {center: [30.663, 21.432], radius: 1.5}
      - {center: [30.402, 20.012], radius: 1.5}
      - {center: [30.142, 18.591], radius: 1.5}
      - {center: [29.881, 17.17], radius: 1.5}
      - {center: [29.62, 15.749], radius: 1.5}
      - {center: [29.36, 14.329], radius: 1.5}
      - {center: [29.099, 12.908], radius: 1.5}
      - {center: [28.839, 11.487], radius: 1.5}
      - {center: [17.153, 25.378], radius: 1.5}
      - {center: [16.892, 23.957], radius: 1.5}
      - {center: [16.632, 22.537], radius: 1.5}
      - {center: [16.371, 21.116], radius: 1.5}
      - {center: [16.111, 19.695], radius: 1.5}
      - {center: [15.85, 18.274], radius: 1.5}
      - {center: [15.59, 16.854], radius: 1.5}
      - {center: [15.329, 15.433], radius: 1.5}
      - {center: [15.068, 14.012], radius: 1.5}
      - {center: [31.184, 24.274], radius: 1.5}
      - {center: [29.807, 24.526], radius: 1.5}
      - {center: [28.43, 24.779], radius: 1.5}
      - {center: [27.053, 25.031], radius: 1.5}
      - {center: [25.675, 25.284], radius: 1.5}
      - {center: [24.298, 25.536], radius: 1.5}
      - {center: [22.921, 25.789], radius: 1.5}
      - {center: [21.544, 26.041], radius: 1.5}
      - {center: [20.167, 26.294], radius: 1.5}
      - {center: [18.79, 26.546], radius: 1.5}
      - {center: [17.413, 26.799], radius: 1.5}
    oracle: {waypoints: [[20.786, 7.144], [12.25, 9.875], [10.625, 11.625], [10.0, 14.375], [12.875, 29.0], [18.875, 34.125], [26.78, 39.831]], planned_length: 46.7155, driven_length: 45.8367, optimal_time: 15.2789, step_limit: 92, oracle_steps: 53, min_clearance: 3.1955, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.1225, average_visibility: 6.6174, dispersion: 1.5532, characteristic_dimension: 10.1357, tortuosity: 1.4057, trap_depth: 13.5451, score: 0.4323}
  - name: cup-hard-026
    dim: 2
    family: cup
    tier: hard
    step_limit: 88
    start: {position: [23.38, 9.917], heading: 2.008}
    target: {center: [25.599, 42.488], radius: 2.0}
    obstacles:
      - {center: [32.912, 28.35], radius: 1.5}
      - {center: [32.814, 26.909], radius: 1.5}
      - {center: [32.716, 25.468], radius: 1.5}
      - {center: [32.618, 24.027], radius: 1.5}
      - {center: [32.52, 22.586], radius: 1.5}
      - {center: [32.421, 21.145], radius: 1.5}
      - {center: [32.323, 19.704], radius: 1.5}
      - {center: [32.225, 18.263], radius: 1.5}
      - {center: [32.127, 16.822], radius: 1.5}
      - {center: [18.945, 29.302], radius: 1.5}
      - {center: [18.846, 27.861], radius: 1.5}
      - {center: [18.748, 26.42], radius: 1.5}
      - {center: [18.65, 24.978], radius: 1.5}
      - {center: [18.552, 23.537], radius: 1.5}
      - {center: [18.454, 22.096], radius: 1.5}
      - {center: [18.356, 20.655], radius: 1.5}
      - {center: [18.257, 19.214], radius: 1.5}
      - {center: [18.159, 17.773], radius: 1.5}
      - {center: [33.01, 29.792], radius: 1.5}
      - {center: [31.614, 29.887], radius: 1.5}
      - {center: [30.217, 29.982], radius: 1.5}
      - {center: [28.82, 30.077], radius: 1.5}
      - {center: [27.423, 30.172], radius: 1.5}
      - {center: [26.027, 30.267], radius: 1.5}
      - {center: [24.63, 30.362], radius: 1.5}
      - {center: [23.233, 30.457], radius: 1.5}
      - {center: [21.836, 30.553], radius: 1.5}
      - {center: [20.439, 30.648], radius: 1.5}
      - {center: [19.043, 30.743], radius: 1.5}
    oracle: {waypoints: [[23.38, 9.917], [14.875, 14.0], [13.875, 15.125], [13.25, 16.75], [13.875, 28.5], [14.25, 32.25], [15.375, 34.25], [25.599, 42.488]], planned_length: 43.6405, driven_length: 43.5625, optimal_time: 14.5208, step_limit: 88, oracle_steps: 48, min_clearance: 3.1633, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.3242, average_visibility: 6.5957, dispersion: 1.6705, characteristic_dimension: 10.3287, tortuosity: 1.3368, trap_depth: 13.6185, score: 0.4201}
  - name: cup-hard-027
    dim: 2
    family: cup
    tier: hard
    step_limit: 88
    start: {position: [11.731, 15.193], heading: 0.116}
    target: {center: [37.931, 34.639], radius: 2.0}
    obstacles:
      - {center: [31.226, 19.703], radius: 1.5}
      - {center: [30.066, 18.843], radius: 1.5}
      - {center: [28.906, 17.982], radius: 1.5}
      - {center: [27.746, 17.121], radius: 1.5}
      - {center: [26.586, 16.26], radius: 1.5}
      - {center: [25.426, 15.399], radius: 1.5}
      - {center: [24.266, 14.538], radius: 1.5}
      - {center: [23.106, 13.677], radius: 1.5}
      - {center: [21.947, 12.816], radius: 1.5}
      - {center: [22.882, 30.945], radius: 1.5}
      - {center: [21.722, 30.084], radius: 1.5}
      - {center: [20.562, 29.224], radius: 1.5}
      - {center: [19.402, 28.363], radius: 1.5}
      - {center: [18.242, 27.502], radius: 1.5}
      - {center: [17.082, 26.641], radius: 1.5}
      - {center: [15.922, 25.78], radius: 1.5}
      - {center: [14.763, 24.919], radius: 1.5}
      - {center: [13.603, 24.058], radius: 1.5}
      - {center: [32.385, 20.564], radius: 1.5}
      - {center: [31.551, 21.689], radius: 1.5}
      - {center: [30.717, 22.813], radius: 1.5}
      - {center: [29.882, 23.937], radius: 1.5}
      - {center: [29.048, 25.061], radius: 1.5}
      - {center: [28.213, 26.185], radius: 1.5}
      - {center: [27.379, 27.309], radius: 1.5}
      - {center: [26.545, 28.434], radius: 1.5}
      - {center: [25.71, 29.558], radius: 1.5}
      - {center: [24.876, 30.682], radius: 1.5}
      - {center: [24.042, 31.806], radius: 1.5}
    oracle: {waypoints: [[11.731, 15.193], [8.625, 24.625], [9.375, 26.75], [19.75, 34.875], [23.25, 36.75], [25.5, 36.625], [37.931, 34.639]], planned_length: 44.1743, driven_length: 43.8761, optimal_time: 14.6254, step_limit: 88, oracle_steps: 52, min_clearance: 3.1753, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.0519, average_visibility: 6.5868, dispersion: 1.6517, characteristic_dimension: 10.0641, tortuosity: 1.3539, trap_depth: 13.6878, score: 0.4338}
  - name: cup-hard-028
    dim: 2
    family: cup
    tier: hard
    step_limit: 88
    start: {position: [38.966, 23.994], heading: -3.099}
    target: {center: [7.954, 19.935], radius: 2.0}
    obstacles:
      - {center: [20.679, 27.726], radius: 1.5}
      - {center: [22.112, 27.914], radius: 1.5}
      - {center: [23.544, 28.101], radius: 1.5}
      - {center: [24.976, 28.288], radius: 1.5}
      - {center: [26.408, 28.476], radius: 1.5}
      - {center: [27.841, 28.663], radius: 1.5}
      - {center: [29.273, 28.851], radius: 1.5}
      - {center: [30.705, 29.038], radius: 1.5}
      - {center: [32.137, 29.226], radius: 1.5}
      - {center: [22.497, 13.844], radius: 1.5}
      - {center: [23.929, 14.032], radius: 1.5}
      - {center: [25.361, 14.219], radius: 1.5}
      - {center: [26.793, 14.407], radius: 1.5}
      - {center: [28.225, 14.594], radius: 1.5}
      - {center: [29.658, 14.782], radius: 1.5}
      - {center: [31.09, 14.969], radius: 1.5}
      - {center: [32.522, 15.157], radius: 1.5}
      - {center: [33.954, 15.344], radius: 1.5}
      - {center: [19.247, 27.539], radius: 1.5}
      - {center: [19.429, 26.15], radius: 1.5}
      - {center: [19.611, 24.762], radius: 1.5}
      - {center: [19.792, 23.374], radius: 1.5}
      - {center: [19.974, 21.986], radius: 1.5}
      - {center: [20.156, 20.598], radius: 1.5}
      - {center: [20.337, 19.21], radius: 1.5}
      - {center: [20.519, 17.821], radius: 1.5}
      - {center: [20.701, 16.433], radius: 1.5}
      - {center: [20.883, 15.045], radius: 1.5}
      - {center: [21.064, 13.657], radius: 1.5}
    oracle: {waypoints: [[38.966, 23.994], [36.125, 32.25], [34.0, 33.875], [31.125, 34.125], [17.25, 32.125], [15.625, 31.0], [7.954, 19.935]], planned_length: 43.7509, driven_length: 43.5149, optimal_time: 14.505, step_limit: 88, oracle_steps: 50, min_clearance: 3.1762, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.2551, average_visibility: 6.5841, dispersion: 1.6836, characteristic_dimension: 10.2637, tortuosity: 1.3988, trap_depth: 13.6866, score: 0.4293}
  - name: cup-hard-029
    dim: 2
    family: cup
    tier: hard
    step_limit: 88
    start: {position: [33.518, 10.802], heading: 1.423}
    target: {center: [23.706, 40.86], radius: 2.0}
    obstacles:
      - {center: [33.476, 30.14], radius: 1.5}
      - {center: [33.924, 28.767], radius: 1.5}
      - {center: [34.372, 27.394], radius: 1.5}
      - {center: [34.82, 26.021], radius: 1.5}
      - {center: [35.269, 24.647], radius: 1.5}
      - {center: [35.717, 23.274], radius: 1.5}
      - {center: [36.165, 21.901], radius: 1.5}
      - {center: [36.613, 20.528], radius: 1.5}
      - {center: [37.061, 19.155], radius: 1.5}
      - {center: [20.167, 25.795], radius: 1.5}
      - {center: [20.615, 24.422], radius: 1.5}
      - {center: [21.063, 23.049], radius: 1.5}
      - {center: [21.511, 21.676], radius: 1.5}
      - {center: [21.96, 20.303], radius: 1.5}
      - {center: [22.408, 18.93], radius: 1.5}
      - {center: [22.856, 17.557], radius: 1.5}
      - {center: [23.304, 16.183], radius: 1.5}
      - {center: [23.753, 14.81], radius: 1.5}
      - {center: [33.027, 31.513], radius: 1.5}
      - {center: [31.696, 31.079], radius: 1.5}
      - {center: [30.366, 30.644], radius: 1.5}
      - {center: [29.035, 30.21], radius: 1.5}
      - {center: [27.704, 29.775], radius: 1.5}
      - {center: [26.373, 29.341], radius: 1.5}
      - {center: [25.042, 28.906], radius: 1.5}
      - {center: [23.711, 28.472], radius: 1.5}
      - {center: [22.38, 28.037], radius: 1.5}
      - {center: [21.049, 27.603], radius: 1.5}
      - {center: [19.718, 27.169], radius: 1.5}
    oracle: {waypoints: [[33.518, 10.802], [41.0, 16.0], [42.0, 18.375], [42.0, 20.125], [37.375, 34.0], [28.875, 40.875], [23.706, 40.86]], planned_length: 44.1642, driven_length: 43.7231, optimal_time: 14.5744, step_limit: 88, oracle_steps: 50, min_clearance: 3.2141, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.1684, average_visibility: 6.6078, dispersion: 1.6292, characteristic_dimension: 10.1891, tortuosity: 1.3968, trap_depth: 13.1862, score: 0.4311}
  - name: cup-hard-030
    dim: 2
    family: cup
    tier: hard
    step_limit: 87
    start: {position: [17.807, 39.415], heading: -1.026}
    target: {center: [31.457, 10.944], radius: 2.0}
    obstacles:
      - {center: [17.926, 20.696], radius: 1.5}
      - {center: [17.302, 21.998], radius: 1.5}
      - {center: [16.677, 23.301], radius: 1.5}
      - {center: [16.053, 24.603], radius: 1.5}
      - {center: [15.429, 25.906], radius: 1.5}
      - {center: [14.804, 27.208], radius: 1.5}
      - {center: [14.18, 28.511], radius: 1.5}
      - {center: [13.555, 29.813], radius: 1.5}
      - {center: [12.931, 31.116], radius: 1.5}
      - {center: [30.551, 26.748], radius: 1.5}
      - {center: [29.926, 28.05], radius: 1.5}
      - {center: [29.302, 29.353], radius: 1.5}
      - {center: [28.677, 30.655], radius: 1.5}
      - {center: [28.053, 31.958], radius: 1.5}
      - {center: [27.428, 33.26], radius: 1.5}
      - {center: [26.804, 34.563], radius: 1.5}
      - {center: [26.179, 35.865], radius: 1.5}
      - {center: [25.555, 37.168], radius: 1.5}
      - {center: [18.551, 19.393], radius: 1.5}
      - {center: [19.813, 19.998], radius: 1.5}
      - {center: [21.076, 20.604], radius: 1.5}
      - {center: [22.338, 21.209], radius: 1.5}
      - {center: [23.6, 21.814], radius: 1.5}
      - {center: [24.863, 22.419], radius: 1.5}
      - {center: [26.125, 23.025], radius: 1.5}
      - {center: [27.388, 23.63], radius: 1.5}
      - {center: [28.65, 24.235], radius: 1.5}
      - {center: [29.913, 24.84], radius: 1.5}
      - {center: [31.175, 25.445], radius: 1.5}
    oracle: {waypoints: [[17.807, 39.415], [26.25, 42.125], [28.5, 41.25], [31.375, 36.625], [36.25, 25.625], [31.457, 10.944]], planned_length: 44.2026, driven_length: 43.0439, optimal_time: 14.348, step_limit: 87, oracle_steps: 51, min_clearance: 3.1709, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.0077, average_visibility: 6.5715, dispersion: 1.6966, characteristic_dimension: 10.0184, tortuosity: 1.4, trap_depth: 13.595, score: 0.4411}
  - name: cup-hard-031
    dim: 2
    family: cup
    tier: hard
    step_limit: 87
    start: {position: [33.399, 9.552], heading: 1.551}
    target: {center: [31.711, 40.766], radius: 2.0}
    obstacles:
      - {center: [40.683, 27.414], radius: 1.5}
      - {center: [40.761, 25.972], radius: 1.5}
      - {center: [40.839, 24.53], radius: 1.5}
      - {center: [40.917, 23.087], radius: 1.5}
      - {center: [40.995, 21.645], radius: 1.5}
      - {center: [41.073, 20.203], radius: 1.5}
      - {center: [41.151, 18.76], radius: 1.5}
      - {center: [41.229, 17.318], radius: 1.5}
      - {center: [41.307, 15.876], radius: 1.5}
      - {center: [26.703, 26.658], radius: 1.5}
      - {center: [26.781, 25.216], radius: 1.5}
      - {center: [26.859, 23.773], radius: 1.5}
      - {center: [26.937, 22.331], radius: 1.5}
      - {center: [27.015, 20.889], radius: 1.5}
      - {center: [27.093, 19.446], radius: 1.5}
      - {center: [27.171, 18.004], radius: 1.5}
      - {center: [27.249, 16.562], radius: 1.5}
      - {center: [27.327, 15.119], radius: 1.5}
      - {center: [40.605, 28.857], radius: 1.5}
      - {center: [39.207, 28.781], radius: 1.5}
      - {center: [37.809, 28.705], radius: 1.5}
      - {center: [36.411, 28.63], radius: 1.5}
      - {center: [35.013, 28.554], radius: 1.5}
      - {center: [33.615, 28.479], radius: 1.5}
      - {center: [32.217, 28.403], radius: 1.5}
      - {center: [30.819, 28.327], radius: 1.5}
      - {center: [29.421, 28.252], radius: 1.5}
      - {center: [28.023, 28.176], radius: 1.5}
      - {center: [26.625, 28.1], radius: 1.5}
    oracle: {waypoints: [[33.399, 9.552], [25.125, 10.625], [23.875, 11.5], [22.875, 12.75], [22.25, 15.625], [21.625, 27.875], [21.875, 29.75], [22.875, 31.5], [31.711, 40.766]], planned_length: 43.3888, driven_length: 43.2245, optimal_time: 14.4082, step_limit: 87, oracle_steps: 50, min_clearance: 3.3328, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.2399, average_visibility: 6.5935, dispersion: 1.7371, characteristic_dimension: 10.2693, tortuosity: 1.388, trap_depth: 13.8233, score: 0.4296}
  - name: cup-hard-032
    dim: 2
    family: cup
    tier: hard
    step_limit: 85
    start: {position: [17.58, 38.902], heading: -1.169}
    target: {center: [28.528, 10.079], radius: 2.0}
    obstacles:
      - {center: [15.626, 20.173], radius: 1.5}
      - {center: [15.113, 21.523], radius: 1.5}
      - {center: [14.6, 22.873], radius: 1.5}
      - {center: [14.087, 24.224], radius: 1.5}
      - {center: [13.574, 25.574], radius: 1.5}
      - {center: [13.061, 26.924], radius: 1.5}
      - {center: [12.549, 28.274], radius: 1.5}
      - {center: [12.036, 29.625], radius: 1.5}
      - {center: [11.523, 30.975], radius: 1.5}
      - {center: [28.714, 25.144], radius: 1.5}
      - {center: [28.201, 26.494], radius: 1.5}
      - {center: [27.688, 27.844], radius: 1.5}
      - {center: [27.175, 29.195], radius: 1.5}
      - {center: [26.662, 30.545], radius: 1.5}
      - {center: [26.149, 31.895], radius: 1.5}
      - {center: [25.636, 33.245], radius: 1.5}
      - {center: [25.123, 34.596], radius: 1.5}
      - {center: [24.611, 35.946], radius: 1.5}
      - {center: [16.139, 18.822], radius: 1.5}
      - {center: [17.448, 19.319], radius: 1.5}
      - {center: [18.756, 19.816], radius: 1.5}
      - {center: [20.065, 20.314], radius: 1.5}
      - {center: [21.374, 20.811], radius: 1.5}
      - {center: [22.683, 21.308], radius: 1.5}
      - {center: [23.991, 21.805], radius: 1.5}
      - {center: [25.3, 22.302], radius: 1.5}
      - {center: [26.609, 22.799], radius: 1.5}
      - {center: [27.918, 23.296], radius: 1.5}
      - {center: [29.226, 23.793], radius: 1.5}
    oracle: {waypoints: [[17.58, 38.902], [25.5, 40.875], [27.375, 40.125], [29.25, 37.875], [34.25, 24.125], [34.0, 22.25], [28.528, 10.079]], planned_length: 42.9773, driven_length: 42.035, optimal_time: 14.0117, step_limit: 85, oracle_steps: 49, min_clearance: 3.1145, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.0693, average_visibility: 6.574, dispersion: 1.7225, characteristic_dimension: 10.1054, tortuosity: 1.3939, trap_depth: 13.6517, score: 0.4379}
  - name: cup-hard-033
    dim: 2
    family: cup
    tier: hard
    step_limit: 90
    start: {position: [15.192, 11.375], heading: 1.224}
    target: {center: [34.412, 38.451], radius: 2.0}
    obstacles:
      - {center: [31.908, 23.201], radius: 1.5}
      - {center: [31.072, 22.023], radius: 1.5}
      - {center: [30.236, 20.845], radius: 1.5}
      - {center: [29.4, 19.667], radius: 1.5}
      - {center: [28.564, 18.489], radius: 1.5}
      - {center: [27.728, 17.312], radius: 1.5}
      - {center: [26.892, 16.134], radius: 1.5}
      - {center: [26.056, 14.956], radius: 1.5}
      - {center: [25.219, 13.778], radius: 1.5}
      - {center: [20.492, 31.305], radius: 1.5}
      - {center: [19.656, 30.127], radius: 1.5}
      - {center: [18.82, 28.949], radius: 1.5}
      - {center: [17.984, 27.771], radius: 1.5}
      - {center: [17.148, 26.593], radius: 1.5}
      - {center: [16.312, 25.415], radius: 1.5}
      - {center: [15.475, 24.237], radius: 1.5}
      - {center: [14.639, 23.06], radius: 1.5}
      - {center: [13.803, 21.882], radius: 1.5}
      - {center: [32.744, 24.379], radius: 1.5}
      - {center: [31.603, 25.189], radius: 1.5}
      - {center: [30.461, 25.999], radius: 1.5}
      - {center: [29.32, 26.81], radius: 1.5}
      - {center: [28.178, 27.62], radius: 1.5}
      - {center: [27.036, 28.431], radius: 1.5}
      - {center: [25.895, 29.241], radius: 1.5}
      - {center: [24.753, 30.051], radius: 1.5}
      - {center: [23.611, 30.862], radius: 1.5}
      - {center: [22.47, 31.672], radius: 1.5}
      - {center: [21.328, 32.482], radius: 1.5}
    oracle: {waypoints: [[15.192, 11.375], [25.625, 8.75], [28.25, 9.75], [34.75, 18.625], [37.625, 23.25], [37.5, 26.0], [34.412, 38.451]], planned_length: 45.5947, driven_length: 44.5371, optimal_time: 14.8457, step_limit: 90, oracle_steps: 51, min_clearance: 3.1409, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.2414, average_visibility: 6.6014, dispersion: 1.6196, characteristic_dimension: 10.2855, tortuosity: 1.3732, trap_depth: 13.7736, score: 0.4254}
  - name: cup-hard-034
    dim: 2
    family: cup
    tier: hard
    step_limit: 91
    start: {position: [36.112, 35.116], heading: -2.643}
    target: {center: [12.191, 15.09], radius: 2.0}
    obstacles:
      - {center: [19.112, 29.463], radius: 1.5}
      - {center: [20.22, 30.39], radius: 1.5}
      - {center: [21.327, 31.318], radius: 1.5}
      - {center: [22.435, 32.245], radius: 1.5}
      - {center: [23.542, 33.172], radius: 1.5}
      - {center: [24.65, 34.099], radius: 1.5}
      - {center: [25.757, 35.026], radius: 1.5}
      - {center: [26.865, 35.954], radius: 1.5}
      - {center: [27.973, 36.881], radius: 1.5}
      - {center: [28.099, 18.728], radius: 1.5}
      - {center: [29.206, 19.656], radius: 1.5}
      - {center: [30.314, 20.583], radius: 1.5}
      - {center: [31.422, 21.51], radius: 1.5}
      - {center: [32.529, 22.437], radius: 1.5}
      - {center: [33.637, 23.364], radius: 1.5}
      - {center: [34.744, 24.292], radius: 1.5}
      - {center: [35.852, 25.219], radius: 1.5}
      - {center: [36.959, 26.146], radius: 1.5}
      - {center: [18.005, 28.536], radius: 1.5}
      - {center: [18.903, 27.463], radius: 1.5}
      - {center: [19.802, 26.389], radius: 1.5}
      - {center: [20.701, 25.316], radius: 1.5}
      - {center: [21.599, 24.242], radius: 1.5}
      - {center: [22.498, 23.169], radius: 1.5}
      - {center: [23.397, 22.095], radius: 1.5}
      - {center: [24.295, 21.022], radius: 1.5}
      - {center: [25.194, 19.948], radius: 1.5}
      - {center: [26.093, 18.875], radius: 1.5}
      - {center: [26.991, 17.801], radius: 1.5}
    oracle: {waypoints: [[36.112, 35.116], [30.25, 41.375], [27.625, 41.875], [25.5, 41.25], [14.375, 32.0], [12.125, 27.375], [12.191, 15.09]], planned_length: 45.3593, driven_length: 45.1784, optimal_time: 15.0595, step_limit: 91, oracle_steps: 52, min_clearance: 3.186, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.2355, average_visibility: 6.6152, dispersion: 1.6393, characteristic_dimension: 10.2358, tortuosity: 1.454, trap_depth: 14.0296, score: 0.4331}
  - name: cup-hard-035
    dim: 2
    family: cup
    tier: hard
    step_limit: 89
    start: {position: [6.826, 23.753], heading: -0.539}
    target: {center: [39.646, 19.209], radius: 2.0}
    obstacles:
      - {center: [24.597, 15.107], radius: 1.5}
      - {center: [23.166, 15.305], radius: 1.5}
      - {center: [21.735, 15.503], radius: 1.5}
      - {center: [20.305, 15.701], radius: 1.5}
      - {center: [18.874, 15.899], radius: 1.5}
      - {center: [17.443, 16.097], radius: 1.5}
      - {center: [16.012, 16.296], radius: 1.5}
      - {center: [14.581, 16.494], radius: 1.5}
      - {center: [13.151, 16.692], radius: 1.5}
      - {center: [26.517, 28.975], radius: 1.5}
      - {center: [25.086, 29.173], radius: 1.5}
      - {center: [23.655, 29.371], radius: 1.5}
      - {center: [22.225, 29.569], radius: 1.5}
      - {center: [20.794, 29.767], radius: 1.5}
      - {center: [19.363, 29.965], radius: 1.5}
      - {center: [17.932, 30.163], radius: 1.5}
      - {center: [16.501, 30.361], radius: 1.5}
      - {center: [15.071, 30.559], radius: 1.5}
      - {center: [26.028, 14.909], radius: 1.5}
      - {center: [26.22, 16.296], radius: 1.5}
      - {center: [26.412, 17.682], radius: 1.5}
      - {center: [26.604, 19.069], radius: 1.5}
      - {center: [26.796, 20.456], radius: 1.5}
      - {center: [26.988, 21.843], radius: 1.5}
      - {center: [27.18, 23.23], radius: 1.5}
      - {center: [27.372, 24.616], radius: 1.5}
      - {center: [27.564, 26.003], radius: 1.5}
      - {center: [27.756, 27.39], radius: 1.5}
      - {center: [27.948, 28.777], radius: 1.5}
    oracle: {waypoints: [[6.826, 23.753], [9.0, 13.875], [11.0, 12.125], [25.875, 9.875], [27.5, 10.125], [29.75, 11.5], [39.646, 19.209]], planned_length: 44.6414, driven_length: 44.2009, optimal_time: 14.7336, step_limit: 89, oracle_steps: 49, min_clearance: 3.1548, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.1595, average_visibility: 6.5997, dispersion: 1.6889, characteristic_dimension: 10.2118, tortuosity: 1.3473, trap_depth: 13.4665, score: 0.4281}
  - name: cup-hard-036
    dim: 2
    family: cup
    tier: hard
    step_limit: 89
    start: {position: [8.566, 32.774], heading: -0.156}
    target: {center: [42.246, 30.48], radius: 2.0}
    obstacles:
      - {center: [27.285, 23.268], radius: 1.5}
      - {center: [25.844, 23.367], radius: 1.5}
      - {center: [24.403, 23.465], radius: 1.5}
      - {center: [22.962, 23.563], radius: 1.5}
      - {center: [21.521, 23.661], radius: 1.5}
      - {center: [20.08, 23.759], radius: 1.5}
      - {center: [18.639, 23.857], radius: 1.5}
      - {center: [17.198, 23.956], radius: 1.5}
      - {center: [15.757, 24.054], radius: 1.5}
      - {center: [28.237, 37.236], radius: 1.5}
      - {center: [26.796, 37.334], radius: 1.5}
      - {center: [25.355, 37.432], radius: 1.5}
      - {center: [23.913, 37.531], radius: 1.5}
      - {center: [22.472, 37.629], radius: 1.5}
      - {center: [21.031, 37.727], radius: 1.5}
      - {center: [19.59, 37.825], radius: 1.5}
      - {center: [18.149, 37.923], radius: 1.5}
      - {center: [16.708, 38.021], radius: 1.5}
      - {center: [28.727, 23.17], radius: 1.5}
      - {center: [28.822, 24.567], radius: 1.5}
      - {center: [28.917, 25.964], radius: 1.5}
      - {center: [29.012, 27.361], radius: 1.5}
      - {center: [29.107, 28.757], radius: 1.5}
      - {center: [29.202, 30.154], radius: 1.5}
      - {center: [29.297, 31.551], radius: 1.5}
      - {center: [29.392, 32.948], radius: 1.5}
      - {center: [29.488, 34.344], radius: 1.5}
      - {center: [29.583, 35.741], radius: 1.5}
      - {center: [29.678, 37.138], radius: 1.5}
    oracle: {waypoints: [[8.566, 32.774], [12.875, 41.25], [14.0, 42.25], [16.25, 43.0], [30.875, 42.0], [32.75, 41.125], [42.246, 30.48]], planned_length: 44.3786, driven_length: 44.2013, optimal_time: 14.7338, step_limit: 89, oracle_steps: 50, min_clearance: 3.1784, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.3684, average_visibility: 6.6074, dispersion: 1.6313, characteristic_dimension: 10.3773, tortuosity: 1.3146, trap_depth: 13.7055, score: 0.4148}
  - name: cup-hard-037
    dim: 2
    family: cup
    tier: hard
    step_limit: 94
    start: {position: [39.407, 34.472], heading: -2.255}
    target: {center: [10.884, 17.99], radius: 2.0}
    obstacles:
      - {center: [20.349, 31.378], radius: 1.5}
      - {center: [21.6, 32.101], radius: 1.5}
      - {center: [22.85, 32.824], radius: 1.5}
      - {center: [24.101, 33.546], radius: 1.5}
      - {center: [25.352, 34.269], radius: 1.5}
      - {center: [26.602, 34.992], radius: 1.5}
      - {center: [27.853, 35.714], radius: 1.5}
      - {center: [29.104, 36.437], radius: 1.5}
      - {center: [30.354, 37.16], radius: 1.5}
      - {center: [27.354, 19.257], radius: 1.5}
      - {center: [28.604, 19.979], radius: 1.5}
      - {center: [29.855, 20.702], radius: 1.5}
      - {center: [31.106, 21.425], radius: 1.5}
      - {center: [32.356, 22.147], radius: 1.5}
      - {center: [33.607, 22.87], radius: 1.5}
      - {center: [34.858, 23.593], radius: 1.5}
      - {center: [36.108, 24.315], radius: 1.5}
      - {center: [37.359, 25.038], radius: 1.5}
      - {center: [19.098, 30.656], radius: 1.5}
      - {center: [19.799, 29.444], radius: 1.5}
      - {center: [20.499, 28.231], radius: 1.5}
      - {center: [21.2, 27.019], radius: 1.5}
      - {center: [21.9, 25.807], radius: 1.5}
      - {center: [22.601, 24.595], radius: 1.5}
      - {center: [23.301, 23.383], radius: 1.5}
      - {center: [24.002, 22.17], radius: 1.5}
      - {center: [24.702, 20.958], radius: 1.5}
      - {center: [25.402, 19.746], radius: 1.5}
      - {center: [26.103, 18.534], radius: 1.5}
    oracle: {waypoints: [[39.407, 34.472], [33.25, 41.25], [30.375, 42.25], [28.0, 41.625], [15.875, 34.5], [10.875, 27.875], [10.884, 17.99]], planned_length: 46.9053, driven_length: 46.5751, optimal_time: 15.525, step_limit: 94, oracle_steps: 54, min_clearance: 3.2549, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.3149, average_visibility: 6.6489, dispersion: 1.4709, characteristic_dimension: 10.325, tortuosity: 1.4238, trap_depth: 13.7005, score: 0.4226}
  - name: cup-hard-038
    dim: 2
    family: cup
    tier: hard
    step_limit: 90
    start: {position: [40.583, 31.591], heading: -2.873}
    target: {center: [12.397, 20.208], radius: 2.0}
    obstacles:
      - {center: [21.956, 31.514], radius: 1.5}
      - {center: [23.296, 32.055], radius: 1.5}
      - {center: [24.635, 32.596], radius: 1.5}
      - {center: [25.974, 33.137], radius: 1.5}
      - {center: [27.314, 33.678], radius: 1.5}
      - {center: [28.653, 34.219], radius: 1.5}
      - {center: [29.992, 34.76], radius: 1.5}
      - {center: [31.332, 35.301], radius: 1.5}
      - {center: [32.671, 35.841], radius: 1.5}
      - {center: [27.199, 18.533], radius: 1.5}
      - {center: [28.538, 19.074], radius: 1.5}
      - {center: [29.878, 19.615], radius: 1.5}
      - {center: [31.217, 20.156], radius: 1.5}
      - {center: [32.556, 20.697], radius: 1.5}
      - {center: [33.896, 21.237], radius: 1.5}
      - {center: [35.235, 21.778], radius: 1.5}
      - {center: [36.574, 22.319], radius: 1.5}
      - {center: [37.914, 22.86], radius: 1.5}
      - {center: [20.617, 30.973], radius: 1.5}
      - {center: [21.141, 29.675], radius: 1.5}
      - {center: [21.665, 28.377], radius: 1.5}
      - {center: [22.19, 27.079], radius: 1.5}
      - {center: [22.714, 25.781], radius: 1.5}
      - {center: [23.238, 24.483], radius: 1.5}
      - {center: [23.762, 23.185], radius: 1.5}
      - {center: [24.287, 21.886], radius: 1.5}
      - {center: [24.811, 20.588], radius: 1.5}
      - {center: [25.335, 19.29], radius: 1.5}
      - {center: [25.86, 17.992], radius: 1.5}
    oracle: {waypoints: [[40.583, 31.591], [36.25, 39.375], [34.5, 40.5], [32.875, 40.875], [31.125, 40.625], [18.0, 35.25], [12.375, 28.625], [12.397, 20.208]], planned_length: 45.7155, driven_length: 44.8938, optimal_time: 14.9646, step_limit: 90, oracle_steps: 52, min_clearance: 3.1961, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.2634, average_visibility: 6.6238, dispersion: 1.5652, characteristic_dimension: 10.2756, tortuosity: 1.5039, trap_depth: 13.6529, score: 0.4337}
  - name: cup-hard-039
    dim: 2
    family: cup
    tier: hard
    step_limit: 88
    start: {position: [40.927, 34.171], heading: -2.617}
    target: {center: [12.593, 23.423], radius: 2.0}
    obstacles:
      - {center: [23.401, 33.661], radius: 1.5}
      - {center: [24.752, 34.173], radius: 1.5}
      - {center: [26.102, 34.686], radius: 1.5}
      - {center: [27.453, 35.198], radius: 1.5}
      - {center: [28.804, 35.71], radius: 1.5}
      - {center: [30.154, 36.223], radius: 1.5}
      - {center: [31.505, 36.735], radius: 1.5}
      - {center: [32.855, 37.247], radius: 1.5}
      - {center: [34.206, 37.759], radius: 1.5}
      - {center: [28.367, 20.571], radius: 1.5}
      - {center: [29.717, 21.084], radius: 1.5}
      - {center: [31.068, 21.596], radius: 1.5}
      - {center: [32.418, 22.108], radius: 1.5}
      - {center: [33.769, 22.62], radius: 1.5}
      - {center: [35.119, 23.133], radius: 1.5}
      - {center: [36.47, 23.645], radius: 1.5}
      - {center: [37.821, 24.157], radius: 1.5}
      - {center: [39.171, 24.67], radius: 1.5}
      - {center: [22.051, 33.149], radius: 1.5}
      - {center: [22.547, 31.84], radius: 1.5}
      - {center: [23.044, 30.531], radius: 1.5}
      - {center: [23.54, 29.222], radius: 1.5}
      - {center: [24.037, 27.913], radius: 1.5}
      - {center: [24.533, 26.604], radius: 1.5}
      - {center: [25.03, 25.295], radius: 1.5}
      - {center: [25.527, 23.986], radius: 1.5}
      - {center: [26.023, 22.677], radius: 1.5}
      - {center: [26.52, 21.368], radius: 1.5}
      - {center: [27.016, 20.059], radius: 1.5}
    oracle: {waypoints: [[40.927, 34.171], [38.125, 40.875], [36.25, 42.375], [33.0, 42.625], [19.375, 37.375], [12.625, 29.625], [12.593, 23.423]], planned_length: 44.0077, driven_length: 43.8231, optimal_time: 14.6077, step_limit: 88, oracle_steps: 53, min_clearance: 3.1911, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.2599, average_visibility: 6.6002, dispersion: 1.6067, characteristic_dimension: 10.2711, tortuosity: 1.4522, trap_depth: 13.0666, score: 0.4314}
  - name: cup-hard-040
    dim: 2
    family: cup
    tier: hard
    step_limit: 88
    start: {position: [23.234, 9.068], heading: 1.559}
    target: {center: [19.441, 40.11], radius: 2.0}
    obstacles:
      - {center: [28.425, 28.538], radius: 1.5}
      - {center: [28.6, 27.104], radius: 1.5}
      - {center: [28.775, 25.671], radius: 1.5}
      - {center: [28.95, 24.237], radius: 1.5}
      - {center: [29.125, 22.803], radius: 1.5}
      - {center: [29.301, 21.369], radius: 1.5}
      - {center: [29.476, 19.935], radius: 1.5}
      - {center: [29.651, 18.502], radius: 1.5}
      - {center: [29.826, 17.068], radius: 1.5}
      - {center: [14.528, 26.84], radius: 1.5}
      - {center: [14.703, 25.406], radius: 1.5}
      - {center: [14.878, 23.972], radius: 1.5}
      - {center: [15.054, 22.539], radius: 1.5}
      - {center: [15.229, 21.105], radius: 1.5}
      - {center: [15.404, 19.671], radius: 1.5}
      - {center: [15.579, 18.237], radius: 1.5}
      - {center: [15.754, 16.804], radius: 1.5}
      - {center: [15.93, 15.37], radius: 1.5}
      - {center: [28.25, 29.972], radius: 1.5}
      - {center: [26.86, 29.802], radius: 1.5}
      - {center: [25.47, 29.632], radius: 1.5}
      - {center: [24.081, 29.462], radius: 1.5}
      - {center: [22.691, 29.293], radius: 1.5}
      - {center: [21.301, 29.123], radius: 1.5}
      - {center: [19.912, 28.953], radius: 1.5}
      - {center: [18.522, 28.783], radius: 1.5}
      - {center: [17.132, 28.613], radius: 1.5}
      - {center: [15.743, 28.444], radius: 1.5}
      - {center: [14.353, 28.274], radius: 1.5}
    oracle: {waypoints: [[23.234, 9.068], [13.25, 11.125], [11.375, 13.25], [9.375, 28.75], [10.5, 31.5], [19.441, 40.11]], planned_length: 44.04, driven_length: 43.8143, optimal_time: 14.6048, step_limit: 88, oracle_steps: 51, min_clearance: 3.1098, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.1986, average_visibility: 6.5729, dispersion: 1.7191, characteristic_dimension: 10.2591, tortuosity: 1.4082, trap_depth: 13.9761, score: 0.4328}
  - name: cup-hard-041
    dim: 2
    family: cup
    tier: hard
    step_limit: 88
    start: {position: [14.73, 12.619], heading: 1.454}
    target: {center: [31.047, 38.506], radius: 2.0}
    obstacles:
      - {center: [28.985, 23.303], radius: 1.5}
      - {center: [28.215, 22.081], radius: 1.5}
      - {center: [27.445, 20.859], radius: 1.5}
      - {center: [26.675, 19.637], radius: 1.5}
      - {center: [25.905, 18.415], radius: 1.5}
      - {center: [25.134, 17.193], radius: 1.5}
      - {center: [24.364, 15.971], radius: 1.5}
      - {center: [23.594, 14.749], radius: 1.5}
      - {center: [22.824, 13.527], radius: 1.5}
      - {center: [17.142, 30.768], radius: 1.5}
      - {center: [16.372, 29.546], radius: 1.5}
      - {center: [15.601, 28.324], radius: 1.5}
      - {center: [14.831, 27.102], radius: 1.5}
      - {center: [14.061, 25.88], radius: 1.5}
      - {center: [13.291, 24.658], radius: 1.5}
      - {center: [12.521, 23.436], radius: 1.5}
      - {center: [11.75, 22.214], radius: 1.5}
      - {center: [10.98, 20.992], radius: 1.5}
      - {center: [29.756, 24.525], radius: 1.5}
      - {center: [28.571, 25.272], radius: 1.5}
      - {center: [27.387, 26.018], radius: 1.5}
      - {center: [26.203, 26.765], radius: 1.5}
      - {center: [25.018, 27.511], radius: 1.5}
      - {center: [23.834, 28.258], radius: 1.5}
      - {center: [22.649, 29.004], radius: 1.5}
      - {center: [21.465, 29.751], radius: 1.5}
      - {center: [20.281, 30.497], radius: 1.5}
      - {center: [19.096, 31.244], radius: 1.5}
      - {center: [17.912, 31.99], radius: 1.5}
    oracle: {waypoints: [[14.73, 12.619], [21.75, 8.625], [24.75, 8.875], [26.25, 9.875], [31.125, 17.25], [34.75, 23.875], [34.375, 26.5], [31.047, 38.506]], planned_length: 44.3927, driven_length: 43.695, optimal_time: 14.565, step_limit: 88, oracle_steps: 52, min_clearance: 3.266, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.1931, average_visibility: 6.5861, dispersion: 1.7095, characteristic_dimension: 10.2165, tortuosity: 1.4507, trap_depth: 13.7279, score: 0.4366}
  - name: cup-hard-042
    dim: 2
    family: cup
    tier: hard
    step_limit: 89
    start: {position: [14.782, 13.603], heading: 0.73}
    target: {center: [34.633, 38.049], radius: 2.0}
    obstacles:
      - {center: [32.071, 24.281], radius: 1.5}
      - {center: [31.16, 23.159], radius: 1.5}
      - {center: [30.25, 22.038], radius: 1.5}
      - {center: [29.339, 20.917], radius: 1.5}
      - {center: [28.429, 19.795], radius: 1.5}
      - {center: [27.518, 18.674], radius: 1.5}
      - {center: [26.608, 17.553], radius: 1.5}
      - {center: [25.697, 16.431], radius: 1.5}
      - {center: [24.787, 15.31], radius: 1.5}
      - {center: [21.203, 33.106], radius: 1.5}
      - {center: [20.292, 31.984], radius: 1.5}
      - {center: [19.381, 30.863], radius: 1.5}
      - {center: [18.471, 29.742], radius: 1.5}
      - {center: [17.56, 28.62], radius: 1.5}
      - {center: [16.65, 27.499], radius: 1.5}
      - {center: [15.739, 26.378], radius: 1.5}
      - {center: [14.829, 25.256], radius: 1.5}
      - {center: [13.918, 24.135], radius: 1.5}
      - {center: [32.981, 25.402], radius: 1.5}
      - {center: [31.894, 26.284], radius: 1.5}
      - {center: [30.808, 27.167], radius: 1.5}
      - {center: [29.721, 28.049], radius: 1.5}
      - {center: [28.634, 28.932], radius: 1.5}
      - {center: [27.547, 29.814], radius: 1.5}
      - {center: [26.46, 30.697], radius: 1.5}
      - {center: [25.374, 31.579], radius: 1.5}
      - {center: [24.287, 32.462], radius: 1.5}
      - {center: [23.2, 33.344], radius: 1.5}
      - {center: [22.113, 34.227], radius: 1.5}
    oracle: {waypoints: [[14.782, 13.603], [24.875, 10.25], [27.125, 10.875], [28.75, 12.25], [37.375, 23.0], [38.0, 25.375], [34.633, 38.049]], planned_length: 44.4511, driven_length: 44.0751, optimal_time: 14.6917, step_limit: 89, oracle_steps: 50, min_clearance: 3.2206, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.2743, average_visibility: 6.59, dispersion: 1.7095, characteristic_dimension: 10.2828, tortuosity: 1.4116, trap_depth: 13.9752, score: 0.4299}
  - name: cup-hard-043
    dim: 2
    family: cup
    tier: hard
    step_limit: 86
    start: {position: [24.818, 40.359], heading: -1.82}
    target: {center: [16.377, 11.151], radius: 2.0}
    obstacles:
      - {center: [14.636, 26.112], radius: 1.5}
      - {center: [15.037, 27.5], radius: 1.5}
      - {center: [15.438, 28.887], radius: 1.5}
      - {center: [15.839, 30.275], radius: 1.5}
      - {center: [16.24, 31.663], radius: 1.5}
      - {center: [16.641, 33.05], radius: 1.5}
      - {center: [17.042, 34.438], radius: 1.5}
      - {center: [17.443, 35.826], radius: 1.5}
      - {center: [17.844, 37.213], radius: 1.5}
      - {center: [28.086, 22.225], radius: 1.5}
      - {center: [28.487, 23.613], radius: 1.5}
      - {center: [28.888, 25.001], radius: 1.5}
      - {center: [29.289, 26.388], radius: 1.5}
      - {center: [29.69, 27.776], radius: 1.5}
      - {center: [30.091, 29.164], radius: 1.5}
      - {center: [30.492, 30.551], radius: 1.5}
      - {center: [30.893, 31.939], radius: 1.5}
      - {center: [31.294, 33.327], radius: 1.5}
      - {center: [14.235, 24.724], radius: 1.5}
      - {center: [15.58, 24.336], radius: 1.5}
      - {center: [16.925, 23.947], radius: 1.5}
      - {center: [18.27, 23.558], radius: 1.5}
      - {center: [19.615, 23.17], radius: 1.5}
      - {center: [20.96, 22.781], radius: 1.5}
      - {center: [22.305, 22.392], radius: 1.5}
      - {center: [23.65, 22.004], radius: 1.5}
      - {center: [24.995, 21.615], radius: 1.5}
      - {center: [26.34, 21.226], radius: 1.5}
      - {center: [27.685, 20.838], radius: 1.5}
    oracle: {waypoints: [[24.818, 40.359], [16.875, 42.125], [14.5, 41.0], [13.125, 38.875], [9.25, 25.125], [9.625, 22.75], [16.377, 11.151]], planned_length: 43.4071, driven_length: 42.9008, optimal_time: 14.3003, step_limit: 86, oracle_steps: 50, min_clearance: 3.182, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.086, average_visibility: 6.5819, dispersion: 1.7257, characteristic_dimension: 10.1349, tortuosity: 1.4277, trap_depth: 13.6898, score: 0.4397}
  - name: cup-hard-044
    dim: 2
    family: cup
    tier: hard
    step_limit: 89
    start: {position: [35.171, 12.156], heading: 2.054}
    target: {center: [14.48, 37.244], radius: 2.0}
    obstacles:
      - {center: [28.843, 29.013], radius: 1.5}
      - {center: [29.762, 27.899], radius: 1.5}
      - {center: [30.681, 26.784], radius: 1.5}
      - {center: [31.6, 25.67], radius: 1.5}
      - {center: [32.519, 24.556], radius: 1.5}
      - {center: [33.438, 23.441], radius: 1.5}
      - {center: [34.357, 22.327], radius: 1.5}
      - {center: [35.276, 21.212], radius: 1.5}
      - {center: [36.195, 20.098], radius: 1.5}
      - {center: [18.042, 20.105], radius: 1.5}
      - {center: [18.961, 18.991], radius: 1.5}
      - {center: [19.88, 17.877], radius: 1.5}
      - {center: [20.799, 16.762], radius: 1.5}
      - {center: [21.718, 15.648], radius: 1.5}
      - {center: [22.637, 14.534], radius: 1.5}
      - {center: [23.556, 13.419], radius: 1.5}
      - {center: [24.475, 12.305], radius: 1.5}
      - {center: [25.394, 11.191], radius: 1.5}
      - {center: [27.924, 30.127], radius: 1.5}
      - {center: [26.843, 29.237], radius: 1.5}
      - {center: [25.763, 28.346], radius: 1.5}
      - {center: [24.683, 27.455], radius: 1.5}
      - {center: [23.603, 26.564], radius: 1.5}
      - {center: [22.523, 25.674], radius: 1.5}
      - {center: [21.443, 24.783], radius: 1.5}
      - {center: [20.363, 23.892], radius: 1.5}
      - {center: [19.283, 23.001], radius: 1.5}
      - {center: [18.203, 22.111], radius: 1.5}
      - {center: [17.123, 21.22], radius: 1.5}
    oracle: {waypoints: [[35.171, 12.156], [40.875, 18.25], [41.125, 21.0], [40.375, 22.875], [31.5, 33.625], [25.875, 37.125], [14.48, 37.244]], planned_length: 45.0886, driven_length: 44.2874, optimal_time: 14.7625, step_limit: 89, oracle_steps: 51, min_clearance: 3.2289, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.1797, average_visibility: 6.6256, dispersion: 1.5824, characteristic_dimension: 10.1837, tortuosity: 1.3865, trap_depth: 13.7419, score: 0.4286}
  - name: cup-hard-045
    dim: 2
    family: cup
    tier: hard
    step_limit: 88
    start: {position: [37.713, 15.629], heading: 2.173}
    target: {center: [12.603, 36.453], radius: 2.0}
    obstacles:
      - {center: [27.865, 31.174], radius: 1.5}
      - {center: [28.977, 30.252], radius: 1.5}
      - {center: [30.089, 29.33], radius: 1.5}
      - {center: [31.201, 28.408], radius: 1.5}
      - {center: [32.312, 27.486], radius: 1.5}
      - {center: [33.424, 26.564], radius: 1.5}
      - {center: [34.536, 25.642], radius: 1.5}
      - {center: [35.648, 24.72], radius: 1.5}
      - {center: [36.76, 23.798], radius: 1.5}
      - {center: [18.928, 20.398], radius: 1.5}
      - {center: [20.04, 19.476], radius: 1.5}
      - {center: [21.152, 18.554], radius: 1.5}
      - {center: [22.264, 17.632], radius: 1.5}
      - {center: [23.376, 16.71], radius: 1.5}
      - {center: [24.487, 15.787], radius: 1.5}
      - {center: [25.599, 14.865], radius: 1.5}
      - {center: [26.711, 13.943], radius: 1.5}
      - {center: [27.823, 13.021], radius: 1.5}
      - {center: [26.753, 32.096], radius: 1.5}
      - {center: [25.859, 31.019], radius: 1.5}
      - {center: [24.966, 29.941], radius: 1.5}
      - {center: [24.072, 28.863], radius: 1.5}
      - {center: [23.178, 27.786], radius: 1.5}
      - {center: [22.285, 26.708], radius: 1.5}
      - {center: [21.391, 25.63], radius: 1.5}
      - {center: [20.497, 24.553], radius: 1.5}
      - {center: [19.604, 23.475], radius: 1.5}
      - {center: [18.71, 22.397], radius: 1.5}
      - {center: [17.816, 21.32], radius: 1.5}
    oracle: {waypoints: [[37.713, 15.629], [41.75, 23.125], [41.375, 25.75], [40.375, 27.25], [27.875, 37.0], [12.603, 36.453]], planned_length: 44.103, driven_length: 43.6331, optimal_time: 14.5444, step_limit: 88, oracle_steps: 50, min_clearance: 2.9754, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.057, average_visibility: 6.5726, dispersion: 1.6629, characteristic_dimension: 10.0835, tortuosity: 1.352, trap_depth: 13.8046, score: 0.4337}
  - name: cup-hard-046
    dim: 2
    family: cup
    tier: hard
    step_limit: 84
    start: {position: [28.555, 38.054], heading: -1.892}
    target: {center: [25.255, 7.521], radius: 2.0}
    obstacles:
      - {center: [20.946, 20.469], radius: 1.5}
      - {center: [21.101, 21.905], radius: 1.5}
      - {center: [21.256, 23.341], radius: 1.5}
      - {center: [21.412, 24.777], radius: 1.5}
      - {center: [21.567, 26.214], radius: 1.5}
      - {center: [21.722, 27.65], radius: 1.5}
      - {center: [21.877, 29.086], radius: 1.5}
      - {center: [22.032, 30.522], radius: 1.5}
      - {center: [22.188, 31.958], radius: 1.5}
      - {center: [34.865, 18.965], radius: 1.5}
      - {center: [35.02, 20.401], radius: 1.5}
      - {center: [35.175, 21.837], radius: 1.5}
      - {center: [35.33, 23.273], radius: 1.5}
      - {center: [35.486, 24.709], radius: 1.5}
      - {center: [35.641, 26.145], radius: 1.5}
      - {center: [35.796, 27.581], radius: 1.5}
      - {center: [35.951, 29.017], radius: 1.5}
      - {center: [36.107, 30.453], radius: 1.5}
      - {center: [20.791, 19.033], radius: 1.5}
      - {center: [22.183, 18.883], radius: 1.5}
      - {center: [23.574, 18.732], radius: 1.5}
      - {center: [24.966, 18.582], radius: 1.5}
      - {center: [26.358, 18.431], radius: 1.5}
      - {center: [27.75, 18.281], radius: 1.5}
      - {center: [29.142, 18.13], radius: 1.5}
      - {center: [30.534, 17.98], radius: 1.5}
      - {center: [31.926, 17.83], radius: 1.5}
      - {center: [33.318, 17.679], radius: 1.5}
      - {center: [34.71, 17.529], radius: 1.5}
    oracle: {waypoints: [[28.555, 38.054], [19.75, 36.375], [17.875, 34.5], [17.125, 31.5], [15.875, 18.0], [17.0, 15.75], [25.255, 7.521]], planned_length: 42.4369, driven_length: 41.7652, optimal_time: 13.9217, step_limit: 84, oracle_steps: 48, min_clearance: 3.2004, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.2964, average_visibility: 6.5684, dispersion: 1.7778, characteristic_dimension: 10.3188, tortuosity: 1.3818, trap_depth: 13.7371, score: 0.428}
  - name: cup-hard-047
    dim: 2
    family: cup
    tier: hard
    step_limit: 91
    start: {position: [31.218, 38.942], heading: -1.815}
    target: {center: [15.405, 10.333], radius: 2.0}
    obstacles:
      - {center: [16.701, 26.218], radius: 1.5}
      - {center: [17.399, 27.482], radius: 1.5}
      - {center: [18.098, 28.747], radius: 1.5}
      - {center: [18.797, 30.011], radius: 1.5}
      - {center: [19.496, 31.275], radius: 1.5}
      - {center: [20.195, 32.539], radius: 1.5}
      - {center: [20.893, 33.803], radius: 1.5}
      - {center: [21.592, 35.068], radius: 1.5}
      - {center: [22.291, 36.332], radius: 1.5}
      - {center: [28.953, 19.446], radius: 1.5}
      - {center: [29.652, 20.71], radius: 1.5}
      - {center: [30.351, 21.974], radius: 1.5}
      - {center: [31.05, 23.238], radius: 1.5}
      - {center: [31.749, 24.502], radius: 1.5}
      - {center: [32.447, 25.766], radius: 1.5}
      - {center: [33.146, 27.031], radius: 1.5}
      - {center: [33.845, 28.295], radius: 1.5}
      - {center: [34.544, 29.559], radius: 1.5}
      - {center: [16.002, 24.954], radius: 1.5}
      - {center: [17.227, 24.277], radius: 1.5}
      - {center: [18.452, 23.6], radius: 1.5}
      - {center: [19.678, 22.922], radius: 1.5}
      - {center: [20.903, 22.245], radius: 1.5}
      - {center: [22.128, 21.568], radius: 1.5}
      - {center: [23.354, 20.89], radius: 1.5}
      - {center: [24.579, 20.213], radius: 1.5}
      - {center: [25.804, 19.536], radius: 1.5}
      - {center: [27.029, 18.859], radius: 1.5}
      - {center: [28.255, 18.181], radius: 1.5}
    oracle: {waypoints: [[31.218, 38.942], [22.375, 41.375], [20.75, 41.125], [18.875, 40.0], [15.375, 34.375], [11.0, 25.625], [11.375, 23.0], [15.405, 10.333]], planned_length: 45.3544, driven_length: 45.0572, optimal_time: 15.0191, step_limit: 91, oracle_steps: 52, min_clearance: 3.3577, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.2753, average_visibility: 6.6095, dispersion: 1.6284, characteristic_dimension: 10.2853, tortuosity: 1.3875, trap_depth: 13.6335, score: 0.4256}
  - name: cup-hard-048
    dim: 2
    family: cup
    tier: hard
    step_limit: 85
    start: {position: [21.921, 39.743], heading: -1.649}
    target: {center: [15.894, 7.813], radius: 2.0}
    obstacles:
      - {center: [12.675, 21.388], radius: 1.5}
      - {center: [12.943, 22.807], radius: 1.5}
      - {center: [13.211, 24.226], radius: 1.5}
      - {center: [13.479, 25.646], radius: 1.5}
      - {center: [13.747, 27.065], radius: 1.5}
      - {center: [14.014, 28.484], radius: 1.5}
      - {center: [14.282, 29.904], radius: 1.5}
      - {center: [14.55, 31.323], radius: 1.5}
      - {center: [14.818, 32.743], radius: 1.5}
      - {center: [26.432, 18.791], radius: 1.5}
      - {center: [26.7, 20.21], radius: 1.5}
      - {center: [26.968, 21.63], radius: 1.5}
      - {center: [27.236, 23.049], radius: 1.5}
      - {center: [27.504, 24.468], radius: 1.5}
      - {center: [27.771, 25.888], radius: 1.5}
      - {center: [28.039, 27.307], radius: 1.5}
      - {center: [28.307, 28.726], radius: 1.5}
      - {center: [28.575, 30.146], radius: 1.5}
      - {center: [12.407, 19.968], radius: 1.5}
      - {center: [13.783, 19.709], radius: 1.5}
      - {center: [15.158, 19.449], radius: 1.5}
      - {center: [16.534, 19.189], radius: 1.5}
      - {center: [17.91, 18.929], radius: 1.5}
      - {center: [19.285, 18.67], radius: 1.5}
      - {center: [20.661, 18.41], radius: 1.5}
      - {center: [22.037, 18.15], radius: 1.5}
      - {center: [23.413, 17.891], radius: 1.5}
      - {center: [24.788, 17.631], radius: 1.5}
      - {center: [26.164, 17.371], radius: 1.5}
    oracle: {waypoints: [[21.921, 39.743], [12.0, 36.875], [10.375, 35.125], [8.125, 24.25], [7.375, 20.125], [7.625, 18.5], [8.75, 16.5], [15.894, 7.813]], planned_length: 43.1994, driven_length: 42.3016, optimal_time: 14.1005, step_limit: 85, oracle_steps: 48, min_clearance: 3.1533, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.2521, average_visibility: 6.5918, dispersion: 1.6667, characteristic_dimension: 10.2762, tortuosity: 1.3295, trap_depth: 13.5539, score: 0.4224}
  - name: cup-hard-049
    dim: 2
    family: cup
    tier: hard
    step_limit: 87
    start: {position: [27.552, 40.457], heading: -1.562}
    target: {center: [29.599, 7.293], radius: 2.0}
    obstacles:
      - {center: [20.73, 20.491], radius: 1.5}
      - {center: [20.641, 21.933], radius: 1.5}
      - {center: [20.552, 23.375], radius: 1.5}
      - {center: [20.463, 24.816], radius: 1.5}
      - {center: [20.374, 26.258], radius: 1.5}
      - {center: [20.285, 27.7], radius: 1.5}
      - {center: [20.196, 29.141], radius: 1.5}
      - {center: [20.107, 30.583], radius: 1.5}
      - {center: [20.018, 32.025], radius: 1.5}
      - {center: [34.703, 21.353], radius: 1.5}
      - {center: [34.614, 22.795], radius: 1.5}
      - {center: [34.525, 24.237], radius: 1.5}
      - {center: [34.436, 25.679], radius: 1.5}
      - {center: [34.347, 27.12], radius: 1.5}
      - {center: [34.258, 28.562], radius: 1.5}
      - {center: [34.169, 30.004], radius: 1.5}
      - {center: [34.08, 31.445], radius: 1.5}
      - {center: [33.991, 32.887], radius: 1.5}
      - {center: [20.819, 19.049], radius: 1.5}
      - {center: [22.216, 19.136], radius: 1.5}
      - {center: [23.613, 19.222], radius: 1.5}
      - {center: [25.011, 19.308], radius: 1.5}
      - {center: [26.408, 19.394], radius: 1.5}
      - {center: [27.805, 19.481], radius: 1.5}
      - {center: [29.203, 19.567], radius: 1.5}
      - {center: [30.6, 19.653], radius: 1.5}
      - {center: [31.997, 19.739], radius: 1.5}
      - {center: [33.395, 19.826], radius: 1.5}
      - {center: [34.792, 19.912], radius: 1.5}
    oracle: {waypoints: [[27.552, 40.457], [37.25, 36.75], [38.75, 34.5], [39.375, 26.5], [39.625, 18.625], [38.25, 16.25], [29.599, 7.293]], planned_length: 44.1868, driven_length: 43.4713, optimal_time: 14.4904, step_limit: 87, oracle_steps: 49, min_clearance: 3.185, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.272, average_visibility: 6.5947, dispersion: 1.6292, characteristic_dimension: 10.2749, tortuosity: 1.3298, trap_depth: 13.8531, score: 0.421}
