layouts:
  - name: bay-medium-000
    dim: 2
    family: bay
    tier: medium
    step_limit: 107
    start: {position: [13.409, 13.763], heading: 0.474}
    target: {center: [30.075, 29.904], radius: 2.0}
    obstacles:
      - {center: [30.287, 21.061], radius: 1.5}
      - {center: [31.365, 22.104], radius: 1.5}
      - {center: [32.442, 23.148], radius: 1.5}
      - {center: [33.52, 24.191], radius: 1.5}
      - {center: [34.597, 25.235], radius: 1.5}
      - {center: [35.675, 26.278], radius: 1.5}
      - {center: [36.752, 27.322], radius: 1.5}
      - {center: [21.243, 30.399], radius: 1.5}
      - {center: [22.321, 31.443], radius: 1.5}
      - {center: [23.398, 32.486], radius: 1.5}
      - {center: [24.476, 33.53], radius: 1.5}
      - {center: [25.553, 34.573], radius: 1.5}
      - {center: [26.631, 35.617], radius: 1.5}
      - {center: [27.708, 36.66], radius: 1.5}
      - {center: [33.766, 17.469], radius: 1.5}
      - {center: [32.766, 18.501], radius: 1.5}
      - {center: [31.766, 19.534], radius: 1.5}
      - {center: [30.766, 20.567], radius: 1.5}
      - {center: [29.765, 21.599], radius: 1.5}
      - {center: [28.765, 22.632], radius: 1.5}
      - {center: [27.765, 23.665], radius: 1.5}
      - {center: [26.765, 24.697], radius: 1.5}
      - {center: [25.765, 25.73], radius: 1.5}
      - {center: [24.765, 26.762], radius: 1.5}
      - {center: [23.765, 27.795], radius: 1.5}
      - {center: [22.765, 28.828], radius: 1.5}
      - {center: [21.765, 29.86], radius: 1.5}
      - {center: [20.765, 30.893], radius: 1.5}
      - {center: [19.765, 31.925], radius: 1.5}
      - {center: [18.765, 32.958], radius: 1.5}
      - {center: [17.765, 33.991], radius: 1.5}
    oracle: {waypoints: [[13.409, 13.763], [34.625, 12.5], [36.5, 13.25], [38.125, 15.0], [41.75, 27.125], [41.375, 29.25], [40.625, 30.5], [39.5, 31.5], [37.625, 32.25], [35.25, 32.125], [30.075, 29.904]], planned_length: 53.4664, driven_length: 53.4539, optimal_time: 17.818, step_limit: 107, oracle_steps: 60, min_clearance: 3.3205, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.346, average_visibility: 6.7145, dispersion: 1.7581, characteristic_dimension: 10.0052, tortuosity: 2.3045, trap_depth: 7.1536, score: 0.4757}
  - name: bay-medium-001
    dim: 2
    family: bay
    tier: medium
    step_limit: 112
    start: {position: [15.193, 10.306], heading: 0.928}
    target: {center: [29.106, 32.107], radius: 2.0}
    obstacles:
      - {center: [31.358, 23.552], radius: 1.5}
      - {center: [32.165, 24.817], radius: 1.5}
      - {center: [32.972, 26.081], radius: 1.5}
      - {center: [33.779, 27.346], radius: 1.5}
      - {center: [34.585, 28.61], radius: 1.5}
      - {center: [35.392, 29.875], radius: 1.5}
      - {center: [36.199, 31.139], radius: 1.5}
      - {center: [20.399, 30.546], radius: 1.5}
      - {center: [21.206, 31.811], radius: 1.5}
      - {center: [22.013, 33.075], radius: 1.5}
      - {center: [22.82, 34.339], radius: 1.5}
      - {center: [23.627, 35.604], radius: 1.5}
      - {center: [24.434, 36.868], radius: 1.5}
      - {center: [25.241, 38.133], radius: 1.5}
      - {center: [35.572, 20.863], radius: 1.5}
      - {center: [34.361, 21.636], radius: 1.5}
      - {center: [33.149, 22.409], radius: 1.5}
      - {center: [31.937, 23.183], radius: 1.5}
      - {center: [30.725, 23.956], radius: 1.5}
      - {center: [29.514, 24.729], radius: 1.5}
      - {center: [28.302, 25.503], radius: 1.5}
      - {center: [27.09, 26.276], radius: 1.5}
      - {center: [25.878, 27.049], radius: 1.5}
      - {center: [24.667, 27.823], radius: 1.5}
      - {center: [23.455, 28.596], radius: 1.5}
      - {center: [22.243, 29.369], radius: 1.5}
      - {center: [21.031, 30.143], radius: 1.5}
      - {center: [19.82, 30.916], radius: 1.5}
      - {center: [18.608, 31.689], radius: 1.5}
      - {center: [17.396, 32.463], radius: 1.5}
      - {center: [16.184, 33.236], radius: 1.5}
    oracle: {waypoints: [[15.193, 10.306], [11.125, 33.375], [11.5, 35.0], [12.375, 36.5], [20.125, 42.125], [25.625, 43.125], [27.75, 42.5], [29.75, 40.375], [30.125, 37.0], [29.106, 32.107]], planned_length: 55.5224, driven_length: 55.7048, optimal_time: 18.5683, step_limit: 112, oracle_steps: 63, min_clearance: 3.5563, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.2294, average_visibility: 6.7547, dispersion: 1.7768, characteristic_dimension: 10.1679, tortuosity: 2.1469, trap_depth: 6.4692, score: 0.4582}
  - name: bay-medium-002
    dim: 2
    family: bay
    tier: medium
    step_limit: 110
    start: {position: [35.951, 11.509], heading: 2.455}
    target: {center: [19.721, 31.503], radius: 2.0}
    obstacles:
      - {center: [28.549, 30.941], radius: 1.5}
      - {center: [27.604, 32.106], radius: 1.5}
      - {center: [26.658, 33.271], radius: 1.5}
      - {center: [25.713, 34.435], radius: 1.5}
      - {center: [24.768, 35.6], radius: 1.5}
      - {center: [23.822, 36.765], radius: 1.5}
      - {center: [22.877, 37.929], radius: 1.5}
      - {center: [18.456, 22.748], radius: 1.5}
      - {center: [17.51, 23.913], radius: 1.5}
      - {center: [16.565, 25.078], radius: 1.5}
      - {center: [15.62, 26.242], radius: 1.5}
      - {center: [14.674, 27.407], radius: 1.5}
      - {center: [13.729, 28.571], radius: 1.5}
      - {center: [12.784, 29.736], radius: 1.5}
      - {center: [32.431, 34.093], radius: 1.5}
      - {center: [31.315, 33.187], radius: 1.5}
      - {center: [30.199, 32.281], radius: 1.5}
      - {center: [29.083, 31.375], radius: 1.5}
      - {center: [27.967, 30.469], radius: 1.5}
      - {center: [26.851, 29.563], radius: 1.5}
      - {center: [25.735, 28.657], radius: 1.5}
      - {center: [24.618, 27.751], radius: 1.5}
      - {center: [23.502, 26.845], radius: 1.5}
      - {center: [22.386, 25.939], radius: 1.5}
      - {center: [21.27, 25.033], radius: 1.5}
      - {center: [20.154, 24.127], radius: 1.5}
      - {center: [19.038, 23.221], radius: 1.5}
      - {center: [17.922, 22.315], radius: 1.5}
      - {center: [16.806, 21.409], radius: 1.5}
      - {center: [15.69, 20.503], radius: 1.5}
      - {center: [14.574, 19.597], radius: 1.5}
    oracle: {waypoints: [[35.951, 11.509], [37.375, 34.875], [36.5, 37.0], [29.875, 41.875], [22.125, 42.875], [20.125, 42.125], [18.625, 40.625], [17.875, 38.625], [18.125, 36.25], [19.721, 31.503]], planned_length: 55.5366, driven_length: 54.9431, optimal_time: 18.3144, step_limit: 110, oracle_steps: 63, min_clearance: 3.2772, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.2544, average_visibility: 6.7563, dispersion: 1.7054, characteristic_dimension: 10.0894, tortuosity: 2.1566, trap_depth: 7.175, score: 0.4701}
  - name: bay-medium-003
    dim: 2
    family: bay
    tier: medium
    step_limit: 105
    start: {position: [40.055, 19.357], heading: 2.506}
    target: {center: [18.816, 25.425], radius: 2.0}
    obstacles:
      - {center: [26.371, 30.027], radius: 1.5}
      - {center: [24.928, 30.439], radius: 1.5}
      - {center: [23.486, 30.851], radius: 1.5}
      - {center: [22.044, 31.263], radius: 1.5}
      - {center: [20.601, 31.675], radius: 1.5}
      - {center: [19.159, 32.087], radius: 1.5}
      - {center: [17.717, 32.499], radius: 1.5}
      - {center: [22.799, 17.527], radius: 1.5}
      - {center: [21.357, 17.939], radius: 1.5}
      - {center: [19.915, 18.351], radius: 1.5}
      - {center: [18.472, 18.763], radius: 1.5}
      - {center: [17.03, 19.175], radius: 1.5}
      - {center: [15.588, 19.587], radius: 1.5}
      - {center: [14.145, 20.0], radius: 1.5}
      - {center: [27.744, 34.834], radius: 1.5}
      - {center: [27.349, 33.452], radius: 1.5}
      - {center: [26.954, 32.07], radius: 1.5}
      - {center: [26.559, 30.688], radius: 1.5}
      - {center: [26.165, 29.306], radius: 1.5}
      - {center: [25.77, 27.924], radius: 1.5}
      - {center: [25.375, 26.541], radius: 1.5}
      - {center: [24.98, 25.159], radius: 1.5}
      - {center: [24.585, 23.777], radius: 1.5}
      - {center: [24.19, 22.395], radius: 1.5}
      - {center: [23.795, 21.013], radius: 1.5}
      - {center: [23.4, 19.63], radius: 1.5}
      - {center: [23.005, 18.248], radius: 1.5}
      - {center: [22.61, 16.866], radius: 1.5}
      - {center: [22.215, 15.484], radius: 1.5}
      - {center: [21.821, 14.102], radius: 1.5}
      - {center: [21.426, 12.719], radius: 1.5}
    oracle: {waypoints: [[40.055, 19.357], [23.125, 8.0], [20.75, 7.75], [18.875, 8.375], [10.5, 16.5], [9.375, 18.5], [9.375, 21.5], [10.75, 23.75], [16.125, 25.375], [18.816, 25.425]], planned_length: 52.6579, driven_length: 52.3914, optimal_time: 17.4638, step_limit: 105, oracle_steps: 62, min_clearance: 3.231, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.073, average_visibility: 6.7066, dispersion: 1.8019, characteristic_dimension: 10.0875, tortuosity: 2.3839, trap_depth: 6.7994, score: 0.4814}
  - name: bay-medium-004
    dim: 2
    family: bay
    tier: medium
    step_limit: 107
    start: {position: [11.186, 15.784], heading: 0.716}
    target: {center: [31.196, 28.37], radius: 2.0}
    obstacles:
      - {center: [29.578, 19.673], radius: 1.5}
      - {center: [30.847, 20.472], radius: 1.5}
      - {center: [32.117, 21.27], radius: 1.5}
      - {center: [33.387, 22.069], radius: 1.5}
      - {center: [34.657, 22.867], radius: 1.5}
      - {center: [35.926, 23.666], radius: 1.5}
      - {center: [37.196, 24.465], radius: 1.5}
      - {center: [22.656, 30.677], radius: 1.5}
      - {center: [23.926, 31.476], radius: 1.5}
      - {center: [25.196, 32.275], radius: 1.5}
      - {center: [26.466, 33.073], radius: 1.5}
      - {center: [27.735, 33.872], radius: 1.5}
      - {center: [29.005, 34.67], radius: 1.5}
      - {center: [30.275, 35.469], radius: 1.5}
      - {center: [32.24, 15.441], radius: 1.5}
      - {center: [31.474, 16.657], radius: 1.5}
      - {center: [30.709, 17.874], radius: 1.5}
      - {center: [29.944, 19.091], radius: 1.5}
      - {center: [29.178, 20.308], radius: 1.5}
      - {center: [28.413, 21.525], radius: 1.5}
      - {center: [27.648, 22.742], radius: 1.5}
      - {center: [26.882, 23.958], radius: 1.5}
      - {center: [26.117, 25.175], radius: 1.5}
      - {center: [25.352, 26.392], radius: 1.5}
      - {center: [24.586, 27.609], radius: 1.5}
      - {center: [23.821, 28.826], radius: 1.5}
      - {center: [23.056, 30.042], radius: 1.5}
      - {center: [22.29, 31.259], radius: 1.5}
      - {center: [21.525, 32.476], radius: 1.5}
      - {center: [20.76, 33.693], radius: 1.5}
      - {center: [19.994, 34.91], radius: 1.5}
    oracle: {waypoints: [[11.186, 15.784], [15.25, 36.5], [16.5, 38.5], [18.25, 39.625], [31.25, 40.375], [33.25, 39.5], [34.875, 37.5], [35.25, 34.875], [34.5, 32.75], [31.196, 28.37]], planned_length: 53.7229, driven_length: 53.1737, optimal_time: 17.7246, step_limit: 107, oracle_steps: 61, min_clearance: 3.3285, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.3077, average_visibility: 6.7161, dispersion: 1.7407, characteristic_dimension: 10.1539, tortuosity: 2.2726, trap_depth: 6.6907, score: 0.4658}
  - name: bay-medium-005
    dim: 2
    family: bay
    tier: medium
    step_limit: 106
    start: {position: [39.584, 17.498], heading: 2.751}
    target: {center: [16.339, 19.72], radius: 2.0}
    obstacles:
      - {center: [22.93, 25.62], radius: 1.5}
      - {center: [21.437, 25.763], radius: 1.5}
      - {center: [19.944, 25.905], radius: 1.5}
      - {center: [18.451, 26.048], radius: 1.5}
      - {center: [16.957, 26.191], radius: 1.5}
      - {center: [15.464, 26.334], radius: 1.5}
      - {center: [13.971, 26.477], radius: 1.5}
      - {center: [21.693, 12.679], radius: 1.5}
      - {center: [20.2, 12.822], radius: 1.5}
      - {center: [18.706, 12.964], radius: 1.5}
      - {center: [17.213, 13.107], radius: 1.5}
      - {center: [15.72, 13.25], radius: 1.5}
      - {center: [14.227, 13.393], radius: 1.5}
      - {center: [12.734, 13.536], radius: 1.5}
      - {center: [23.406, 30.597], radius: 1.5}
      - {center: [23.269, 29.166], radius: 1.5}
      - {center: [23.132, 27.735], radius: 1.5}
      - {center: [22.996, 26.304], radius: 1.5}
      - {center: [22.859, 24.873], radius: 1.5}
      - {center: [22.722, 23.442], radius: 1.5}
      - {center: [22.585, 22.011], radius: 1.5}
      - {center: [22.448, 20.58], radius: 1.5}
      - {center: [22.311, 19.149], radius: 1.5}
      - {center: [22.175, 17.718], radius: 1.5}
      - {center: [22.038, 16.287], radius: 1.5}
      - {center: [21.901, 14.856], radius: 1.5}
      - {center: [21.764, 13.425], radius: 1.5}
      - {center: [21.627, 11.995], radius: 1.5}
      - {center: [21.49, 10.564], radius: 1.5}
      - {center: [21.354, 9.133], radius: 1.5}
      - {center: [21.217, 7.702], radius: 1.5}
    oracle: {waypoints: [[39.584, 17.498], [23.25, 3.125], [20.5, 2.75], [18.5, 3.5], [9.125, 10.0], [8.125, 11.5], [7.875, 14.75], [8.5, 16.25], [13.375, 19.625], [16.339, 19.72]], planned_length: 53.6589, driven_length: 52.8147, optimal_time: 17.6049, step_limit: 106, oracle_steps: 63, min_clearance: 3.3534, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.1416, average_visibility: 6.5418, dispersion: 2.4074, characteristic_dimension: 6.2052, tortuosity: 2.2979, trap_depth: 7.067, score: 0.5569}
  - name: bay-medium-006
    dim: 2
    family: bay
    tier: medium
    step_limit: 111
    start: {position: [27.627, 40.894], heading: -1.46}
    target: {center: [31.451, 15.994], radius: 2.0}
    obstacles:
      - {center: [24.116, 20.938], radius: 1.5}
      - {center: [24.343, 19.455], radius: 1.5}
      - {center: [24.571, 17.973], radius: 1.5}
      - {center: [24.799, 16.49], radius: 1.5}
      - {center: [25.027, 15.008], radius: 1.5}
      - {center: [25.254, 13.525], radius: 1.5}
      - {center: [25.482, 12.042], radius: 1.5}
      - {center: [36.965, 22.912], radius: 1.5}
      - {center: [37.193, 21.429], radius: 1.5}
      - {center: [37.42, 19.946], radius: 1.5}
      - {center: [37.648, 18.464], radius: 1.5}
      - {center: [37.876, 16.981], radius: 1.5}
      - {center: [38.104, 15.499], radius: 1.5}
      - {center: [38.331, 14.016], radius: 1.5}
      - {center: [19.174, 20.179], radius: 1.5}
      - {center: [20.594, 20.397], radius: 1.5}
      - {center: [22.015, 20.615], radius: 1.5}
      - {center: [23.436, 20.834], radius: 1.5}
      - {center: [24.857, 21.052], radius: 1.5}
      - {center: [26.278, 21.27], radius: 1.5}
      - {center: [27.699, 21.488], radius: 1.5}
      - {center: [29.119, 21.707], radius: 1.5}
      - {center: [30.54, 21.925], radius: 1.5}
      - {center: [31.961, 22.143], radius: 1.5}
      - {center: [33.382, 22.361], radius: 1.5}
      - {center: [34.803, 22.58], radius: 1.5}
      - {center: [36.224, 22.798], radius: 1.5}
      - {center: [37.645, 23.016], radius: 1.5}
      - {center: [39.065, 23.234], radius: 1.5}
      - {center: [40.486, 23.452], radius: 1.5}
      - {center: [41.907, 23.671], radius: 1.5}
    oracle: {waypoints: [[27.627, 40.894], [45.25, 27.375], [46.375, 26.0], [46.875, 23.0], [42.5, 11.25], [40.75, 9.625], [38.375, 9.0], [35.875, 9.625], [33.125, 13.375], [31.451, 15.994]], planned_length: 54.7466, driven_length: 55.0976, optimal_time: 18.3659, step_limit: 111, oracle_steps: 63, min_clearance: 3.3073, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.0779, average_visibility: 6.5635, dispersion: 2.3636, characteristic_dimension: 6.5963, tortuosity: 2.1732, trap_depth: 7.0308, score: 0.5473}
  - name: bay-medium-007
    dim: 2
    family: bay
    tier: medium
    step_limit: 107
    start: {position: [16.241, 39.17], heading: -1.104}
    target: {center: [25.92, 19.339], radius: 2.0}
    obstacles:
      - {center: [17.447, 21.88], radius: 1.5}
      - {center: [18.105, 20.532], radius: 1.5}
      - {center: [18.763, 19.184], radius: 1.5}
      - {center: [19.421, 17.836], radius: 1.5}
      - {center: [20.079, 16.488], radius: 1.5}
      - {center: [20.736, 15.14], radius: 1.5}
      - {center: [21.394, 13.792], radius: 1.5}
      - {center: [29.13, 27.582], radius: 1.5}
      - {center: [29.788, 26.234], radius: 1.5}
      - {center: [30.445, 24.886], radius: 1.5}
      - {center: [31.103, 23.538], radius: 1.5}
      - {center: [31.761, 22.19], radius: 1.5}
      - {center: [32.419, 20.842], radius: 1.5}
      - {center: [33.077, 19.494], radius: 1.5}
      - {center: [12.953, 19.687], radius: 1.5}
      - {center: [14.245, 20.318], radius: 1.5}
      - {center: [15.537, 20.948], radius: 1.5}
      - {center: [16.829, 21.579], radius: 1.5}
      - {center: [18.121, 22.209], radius: 1.5}
      - {center: [19.413, 22.84], radius: 1.5}
      - {center: [20.705, 23.47], radius: 1.5}
      - {center: [21.996, 24.101], radius: 1.5}
      - {center: [23.288, 24.731], radius: 1.5}
      - {center: [24.58, 25.362], radius: 1.5}
      - {center: [25.872, 25.992], radius: 1.5}
      - {center: [27.164, 26.623], radius: 1.5}
      - {center: [28.456, 27.253], radius: 1.5}
      - {center: [29.747, 27.884], radius: 1.5}
      - {center: [31.039, 28.514], radius: 1.5}
      - {center: [32.331, 29.145], radius: 1.5}
      - {center: [33.623, 29.775], radius: 1.5}
    oracle: {waypoints: [[16.241, 39.17], [36.125, 34.125], [37.5, 33.0], [38.5, 31.0], [38.5, 28.625], [37.875, 18.0], [37.0, 16.375], [35.75, 15.25], [33.375, 14.5], [31.125, 14.875], [25.92, 19.339]], planned_length: 52.7011, driven_length: 53.0172, optimal_time: 17.6724, step_limit: 107, oracle_steps: 62, min_clearance: 3.3024, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.2777, average_visibility: 6.7052, dispersion: 1.8208, characteristic_dimension: 10.0828, tortuosity: 2.3882, trap_depth: 6.0604, score: 0.4583}
  - name: bay-medium-008
    dim: 2
    family: bay
    tier: medium
    step_limit: 110
    start: {position: [34.342, 39.133], heading: -1.937}
    target: {center: [20.335, 18.333], radius: 2.0}
    obstacles:
      - {center: [18.295, 26.94], radius: 1.5}
      - {center: [17.457, 25.696], radius: 1.5}
      - {center: [16.619, 24.452], radius: 1.5}
      - {center: [15.781, 23.207], radius: 1.5}
      - {center: [14.944, 21.963], radius: 1.5}
      - {center: [14.106, 20.719], radius: 1.5}
      - {center: [13.268, 19.475], radius: 1.5}
      - {center: [29.078, 19.678], radius: 1.5}
      - {center: [28.24, 18.434], radius: 1.5}
      - {center: [27.402, 17.19], radius: 1.5}
      - {center: [26.564, 15.946], radius: 1.5}
      - {center: [25.726, 14.702], radius: 1.5}
      - {center: [24.889, 13.458], radius: 1.5}
      - {center: [24.051, 12.213], radius: 1.5}
      - {center: [14.148, 29.733], radius: 1.5}
      - {center: [15.34, 28.93], radius: 1.5}
      - {center: [16.532, 28.127], radius: 1.5}
      - {center: [17.725, 27.324], radius: 1.5}
      - {center: [18.917, 26.521], radius: 1.5}
      - {center: [20.109, 25.718], radius: 1.5}
      - {center: [21.302, 24.915], radius: 1.5}
      - {center: [22.494, 24.112], radius: 1.5}
      - {center: [23.686, 23.309], radius: 1.5}
      - {center: [24.879, 22.506], radius: 1.5}
      - {center: [26.071, 21.703], radius: 1.5}
      - {center: [27.263, 20.9], radius: 1.5}
      - {center: [28.456, 20.097], radius: 1.5}
      - {center: [29.648, 19.294], radius: 1.5}
      - {center: [30.84, 18.492], radius: 1.5}
      - {center: [32.033, 17.689], radius: 1.5}
      - {center: [33.225, 16.886], radius: 1.5}
    oracle: {waypoints: [[34.342, 39.133], [38.125, 15.875], [37.5, 14.25], [35.5, 12.375], [24.875, 7.25], [22.75, 7.375], [21.0, 8.25], [19.625, 9.875], [19.0, 12.375], [20.335, 18.333]], planned_length: 54.7392, driven_length: 54.5778, optimal_time: 18.1926, step_limit: 110, oracle_steps: 62, min_clearance: 3.175, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.1743, average_visibility: 6.722, dispersion: 1.7273, characteristic_dimension: 10.2167, tortuosity: 2.1829, trap_depth: 6.8385, score: 0.469}
  - name: bay-medium-009
    dim: 2
    family: bay
    tier: medium
    step_limit: 105
    start: {position: [27.087, 7.444], heading: 2.202}
    target: {center: [23.674, 29.352], radius: 2.0}
    obstacles:
      - {center: [31.02, 24.424], radius: 1.5}
      - {center: [30.79, 25.906], radius: 1.5}
      - {center: [30.559, 27.388], radius: 1.5}
      - {center: [30.328, 28.87], radius: 1.5}
      - {center: [30.097, 30.352], radius: 1.5}
      - {center: [29.866, 31.834], radius: 1.5}
      - {center: [29.635, 33.316], radius: 1.5}
      - {center: [18.175, 22.423], radius: 1.5}
      - {center: [17.944, 23.905], radius: 1.5}
      - {center: [17.714, 25.387], radius: 1.5}
      - {center: [17.483, 26.869], radius: 1.5}
      - {center: [17.252, 28.351], radius: 1.5}
      - {center: [17.021, 29.833], radius: 1.5}
      - {center: [16.79, 31.316], radius: 1.5}
      - {center: [35.961, 25.193], radius: 1.5}
      - {center: [34.54, 24.972], radius: 1.5}
      - {center: [33.12, 24.751], radius: 1.5}
      - {center: [31.7, 24.529], radius: 1.5}
      - {center: [30.279, 24.308], radius: 1.5}
      - {center: [28.859, 24.087], radius: 1.5}
      - {center: [27.439, 23.866], radius: 1.5}
      - {center: [26.018, 23.644], radius: 1.5}
      - {center: [24.598, 23.423], radius: 1.5}
      - {center: [23.178, 23.202], radius: 1.5}
      - {center: [21.757, 22.981], radius: 1.5}
      - {center: [20.337, 22.759], radius: 1.5}
      - {center: [18.916, 22.538], radius: 1.5}
      - {center: [17.496, 22.317], radius: 1.5}
      - {center: [16.076, 22.096], radius: 1.5}
      - {center: [14.655, 21.874], radius: 1.5}
      - {center: [13.235, 21.653], radius: 1.5}
    oracle: {waypoints: [[27.087, 7.444], [40.625, 23.375], [40.875, 26.125], [39.75, 28.5], [32.75, 37.25], [30.5, 38.25], [28.25, 38.125], [26.25, 37.0], [23.625, 31.625], [23.674, 29.352]], planned_length: 52.7668, driven_length: 52.2351, optimal_time: 17.4117, step_limit: 105, oracle_steps: 62, min_clearance: 3.2633, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.1585, average_visibility: 6.7068, dispersion: 1.8122, characteristic_dimension: 10.1213, tortuosity: 2.3799, trap_depth: 6.9002, score: 0.4808}
  - name: bay-medium-010
    dim: 2
    family: bay
    tier: medium
    step_limit: 109
    start: {position: [8.214, 30.912], heading: -0.361}
    target: {center: [31.376, 24.756], radius: 2.0}
    obstacles:
      - {center: [23.908, 20.015], radius: 1.5}
      - {center: [25.358, 19.63], radius: 1.5}
      - {center: [26.807, 19.245], radius: 1.5}
      - {center: [28.257, 18.859], radius: 1.5}
      - {center: [29.707, 18.474], radius: 1.5}
      - {center: [31.156, 18.089], radius: 1.5}
      - {center: [32.606, 17.704], radius: 1.5}
      - {center: [27.247, 32.579], radius: 1.5}
      - {center: [28.697, 32.194], radius: 1.5}
      - {center: [30.146, 31.809], radius: 1.5}
      - {center: [31.596, 31.423], radius: 1.5}
      - {center: [33.046, 31.038], radius: 1.5}
      - {center: [34.495, 30.653], radius: 1.5}
      - {center: [35.945, 30.268], radius: 1.5}
      - {center: [22.624, 15.183], radius: 1.5}
      - {center: [22.993, 16.572], radius: 1.5}
      - {center: [23.362, 17.962], radius: 1.5}
      - {center: [23.731, 19.351], radius: 1.5}
      - {center: [24.101, 20.74], radius: 1.5}
      - {center: [24.47, 22.129], radius: 1.5}
      - {center: [24.839, 23.519], radius: 1.5}
      - {center: [25.208, 24.908], radius: 1.5}
      - {center: [25.578, 26.297], radius: 1.5}
      - {center: [25.947, 27.686], radius: 1.5}
      - {center: [26.316, 29.076], radius: 1.5}
      - {center: [26.685, 30.465], radius: 1.5}
      - {center: [27.054, 31.854], radius: 1.5}
      - {center: [27.424, 33.244], radius: 1.5}
      - {center: [27.793, 34.633], radius: 1.5}
      - {center: [28.162, 36.022], radius: 1.5}
      - {center: [28.531, 37.411], radius: 1.5}
    oracle: {waypoints: [[8.214, 30.912], [18.75, 12.0], [20.5, 10.625], [22.625, 10.125], [24.75, 10.625], [34.625, 13.125], [36.5, 14.5], [37.5, 16.625], [37.375, 19.25], [36.5, 20.875], [31.376, 24.756]], planned_length: 54.0021, driven_length: 54.4958, optimal_time: 18.1653, step_limit: 109, oracle_steps: 62, min_clearance: 3.4141, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.3385, average_visibility: 6.7219, dispersion: 1.7248, characteristic_dimension: 10.0939, tortuosity: 2.2533, trap_depth: 6.8222, score: 0.4678}
  - name: bay-medium-011
    dim: 2
    family: bay
    tier: medium
    step_limit: 108
    start: {position: [42.451, 21.32], heading: 3.023}
    target: {center: [18.791, 22.782], radius: 2.0}
    obstacles:
      - {center: [25.18, 28.899], radius: 1.5}
      - {center: [23.683, 28.992], radius: 1.5}
      - {center: [22.186, 29.084], radius: 1.5}
      - {center: [20.689, 29.177], radius: 1.5}
      - {center: [19.192, 29.269], radius: 1.5}
      - {center: [17.695, 29.362], radius: 1.5}
      - {center: [16.197, 29.454], radius: 1.5}
      - {center: [24.379, 15.924], radius: 1.5}
      - {center: [22.882, 16.016], radius: 1.5}
      - {center: [21.384, 16.109], radius: 1.5}
      - {center: [19.887, 16.201], radius: 1.5}
      - {center: [18.39, 16.294], radius: 1.5}
      - {center: [16.893, 16.386], radius: 1.5}
      - {center: [15.396, 16.479], radius: 1.5}
      - {center: [25.489, 33.89], radius: 1.5}
      - {center: [25.4, 32.455], radius: 1.5}
      - {center: [25.311, 31.02], radius: 1.5}
      - {center: [25.223, 29.585], radius: 1.5}
      - {center: [25.134, 28.151], radius: 1.5}
      - {center: [25.045, 26.716], radius: 1.5}
      - {center: [24.957, 25.281], radius: 1.5}
      - {center: [24.868, 23.846], radius: 1.5}
      - {center: [24.78, 22.412], radius: 1.5}
      - {center: [24.691, 20.977], radius: 1.5}
      - {center: [24.602, 19.542], radius: 1.5}
      - {center: [24.514, 18.107], radius: 1.5}
      - {center: [24.425, 16.672], radius: 1.5}
      - {center: [24.336, 15.238], radius: 1.5}
      - {center: [24.248, 13.803], radius: 1.5}
      - {center: [24.159, 12.368], radius: 1.5}
      - {center: [24.07, 10.933], radius: 1.5}
    oracle: {waypoints: [[42.451, 21.32], [28.75, 37.75], [26.75, 38.75], [25.0, 38.875], [23.0, 38.25], [13.25, 33.5], [11.875, 32.0], [11.25, 30.25], [11.375, 28.125], [12.75, 25.75], [18.791, 22.782]], planned_length: 53.8213, driven_length: 53.5619, optimal_time: 17.854, step_limit: 108, oracle_steps: 61, min_clearance: 3.3542, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.339, average_visibility: 6.7207, dispersion: 1.7512, characteristic_dimension: 10.0842, tortuosity: 2.2704, trap_depth: 7.0736, score: 0.4733}
  - name: bay-medium-012
    dim: 2
    family: bay
    tier: medium
    step_limit: 106
    start: {position: [10.079, 17.853], heading: 0.466}
    target: {center: [31.227, 25.264], radius: 2.0}
    obstacles:
      - {center: [27.715, 17.146], radius: 1.5}
      - {center: [29.13, 17.642], radius: 1.5}
      - {center: [30.546, 18.138], radius: 1.5}
      - {center: [31.962, 18.634], radius: 1.5}
      - {center: [33.377, 19.13], radius: 1.5}
      - {center: [34.793, 19.626], radius: 1.5}
      - {center: [36.208, 20.122], radius: 1.5}
      - {center: [23.415, 29.414], radius: 1.5}
      - {center: [24.831, 29.91], radius: 1.5}
      - {center: [26.246, 30.406], radius: 1.5}
      - {center: [27.662, 30.902], radius: 1.5}
      - {center: [29.078, 31.398], radius: 1.5}
      - {center: [30.493, 31.895], radius: 1.5}
      - {center: [31.909, 32.391], radius: 1.5}
      - {center: [29.369, 12.427], radius: 1.5}
      - {center: [28.893, 13.784], radius: 1.5}
      - {center: [28.418, 15.14], radius: 1.5}
      - {center: [27.942, 16.497], radius: 1.5}
      - {center: [27.467, 17.853], radius: 1.5}
      - {center: [26.991, 19.21], radius: 1.5}
      - {center: [26.516, 20.567], radius: 1.5}
      - {center: [26.04, 21.923], radius: 1.5}
      - {center: [25.565, 23.28], radius: 1.5}
      - {center: [25.09, 24.636], radius: 1.5}
      - {center: [24.614, 25.993], radius: 1.5}
      - {center: [24.139, 27.35], radius: 1.5}
      - {center: [23.663, 28.706], radius: 1.5}
      - {center: [23.188, 30.063], radius: 1.5}
      - {center: [22.712, 31.419], radius: 1.5}
      - {center: [22.237, 32.776], radius: 1.5}
      - {center: [21.761, 34.133], radius: 1.5}
    oracle: {waypoints: [[10.079, 17.853], [28.375, 7.5], [30.375, 7.5], [32.625, 8.625], [40.625, 17.75], [41.25, 20.375], [40.625, 22.5], [36.625, 25.375], [31.227, 25.264]], planned_length: 52.9115, driven_length: 52.5828, optimal_time: 17.5276, step_limit: 106, oracle_steps: 62, min_clearance: 3.2433, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.0102, average_visibility: 6.7072, dispersion: 1.8216, characteristic_dimension: 10.0535, tortuosity: 2.3612, trap_depth: 6.4924, score: 0.4763}
  - name: bay-medium-013
    dim: 2
    family: bay
    tier: medium
    step_limit: 108
    start: {position: [43.556, 21.315], heading: -2.751}
    target: {center: [19.869, 23.508], radius: 2.0}
    obstacles:
      - {center: [26.443, 29.427], radius: 1.5}
      - {center: [24.95, 29.566], radius: 1.5}
      - {center: [23.456, 29.704], radius: 1.5}
      - {center: [21.962, 29.842], radius: 1.5}
      - {center: [20.469, 29.981], radius: 1.5}
      - {center: [18.975, 30.119], radius: 1.5}
      - {center: [17.482, 30.257], radius: 1.5}
      - {center: [25.244, 16.483], radius: 1.5}
      - {center: [23.751, 16.621], radius: 1.5}
      - {center: [22.257, 16.759], radius: 1.5}
      - {center: [20.764, 16.898], radius: 1.5}
      - {center: [19.27, 17.036], radius: 1.5}
      - {center: [17.776, 17.174], radius: 1.5}
      - {center: [16.283, 17.313], radius: 1.5}
      - {center: [26.904, 34.406], radius: 1.5}
      - {center: [26.772, 32.975], radius: 1.5}
      - {center: [26.639, 31.543], radius: 1.5}
      - {center: [26.507, 30.112], radius: 1.5}
      - {center: [26.374, 28.681], radius: 1.5}
      - {center: [26.241, 27.249], radius: 1.5}
      - {center: [26.109, 25.818], radius: 1.5}
      - {center: [25.976, 24.387], radius: 1.5}
      - {center: [25.844, 22.955], radius: 1.5}
      - {center: [25.711, 21.524], radius: 1.5}
      - {center: [25.579, 20.092], radius: 1.5}
      - {center: [25.446, 18.661], radius: 1.5}
      - {center: [25.314, 17.23], radius: 1.5}
      - {center: [25.181, 15.798], radius: 1.5}
      - {center: [25.048, 14.367], radius: 1.5}
      - {center: [24.916, 12.936], radius: 1.5}
      - {center: [24.783, 11.504], radius: 1.5}
    oracle: {waypoints: [[43.556, 21.315], [30.25, 38.125], [28.625, 39.125], [26.25, 39.375], [24.0, 38.5], [14.625, 34.375], [13.125, 32.75], [12.5, 30.75], [12.875, 28.25], [14.125, 26.5], [19.869, 23.508]], planned_length: 53.8535, driven_length: 53.9132, optimal_time: 17.9711, step_limit: 108, oracle_steps: 63, min_clearance: 3.3747, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.354, average_visibility: 6.7184, dispersion: 1.7788, characteristic_dimension: 10.098, tortuosity: 2.2639, trap_depth: 7.1316, score: 0.4731}
  - name: bay-medium-014
    dim: 2
    family: bay
    tier: medium
    step_limit: 107
    start: {position: [19.656, 40.377], heading: -1.499}
    target: {center: [25.322, 16.768], radius: 2.0}
    obstacles:
      - {center: [17.601, 21.085], radius: 1.5}
      - {center: [17.951, 19.627], radius: 1.5}
      - {center: [18.301, 18.168], radius: 1.5}
      - {center: [18.652, 16.709], radius: 1.5}
      - {center: [19.002, 15.251], radius: 1.5}
      - {center: [19.352, 13.792], radius: 1.5}
      - {center: [19.702, 12.334], radius: 1.5}
      - {center: [30.242, 24.119], radius: 1.5}
      - {center: [30.592, 22.661], radius: 1.5}
      - {center: [30.942, 21.202], radius: 1.5}
      - {center: [31.293, 19.743], radius: 1.5}
      - {center: [31.643, 18.285], radius: 1.5}
      - {center: [31.993, 16.826], radius: 1.5}
      - {center: [32.343, 15.368], radius: 1.5}
      - {center: [12.739, 19.918], radius: 1.5}
      - {center: [14.137, 20.254], radius: 1.5}
      - {center: [15.535, 20.589], radius: 1.5}
      - {center: [16.933, 20.925], radius: 1.5}
      - {center: [18.331, 21.26], radius: 1.5}
      - {center: [19.728, 21.596], radius: 1.5}
      - {center: [21.126, 21.931], radius: 1.5}
      - {center: [22.524, 22.267], radius: 1.5}
      - {center: [23.922, 22.602], radius: 1.5}
      - {center: [25.32, 22.938], radius: 1.5}
      - {center: [26.717, 23.273], radius: 1.5}
      - {center: [28.115, 23.609], radius: 1.5}
      - {center: [29.513, 23.944], radius: 1.5}
      - {center: [30.911, 24.28], radius: 1.5}
      - {center: [32.309, 24.615], radius: 1.5}
      - {center: [33.706, 24.951], radius: 1.5}
      - {center: [35.104, 25.286], radius: 1.5}
    oracle: {waypoints: [[19.656, 40.377], [38.75, 28.75], [40.0, 26.375], [39.875, 23.75], [36.625, 12.75], [34.625, 10.875], [32.0, 10.375], [29.5, 11.25], [25.322, 16.768]], planned_length: 54.121, driven_length: 53.4808, optimal_time: 17.8269, step_limit: 107, oracle_steps: 62, min_clearance: 3.2281, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.2538, average_visibility: 6.718, dispersion: 1.6972, characteristic_dimension: 10.1263, tortuosity: 2.2291, trap_depth: 6.759, score: 0.4671}
  - name: bay-medium-015
    dim: 2
    family: bay
    tier: medium
    step_limit: 109
    start: {position: [41.627, 32.305], heading: -2.89}
    target: {center: [18.093, 25.522], radius: 2.0}
    obstacles:
      - {center: [22.059, 33.43], radius: 1.5}
      - {center: [20.617, 33.014], radius: 1.5}
      - {center: [19.176, 32.599], radius: 1.5}
      - {center: [17.735, 32.184], radius: 1.5}
      - {center: [16.293, 31.768], radius: 1.5}
      - {center: [14.852, 31.353], radius: 1.5}
      - {center: [13.411, 30.937], radius: 1.5}
      - {center: [25.659, 20.938], radius: 1.5}
      - {center: [24.217, 20.523], radius: 1.5}
      - {center: [22.776, 20.107], radius: 1.5}
      - {center: [21.335, 19.692], radius: 1.5}
      - {center: [19.893, 19.277], radius: 1.5}
      - {center: [18.452, 18.861], radius: 1.5}
      - {center: [17.011, 18.446], radius: 1.5}
      - {center: [20.674, 38.234], radius: 1.5}
      - {center: [21.072, 36.853], radius: 1.5}
      - {center: [21.47, 35.472], radius: 1.5}
      - {center: [21.868, 34.09], radius: 1.5}
      - {center: [22.266, 32.709], radius: 1.5}
      - {center: [22.664, 31.328], radius: 1.5}
      - {center: [23.062, 29.946], radius: 1.5}
      - {center: [23.46, 28.565], radius: 1.5}
      - {center: [23.859, 27.184], radius: 1.5}
      - {center: [24.257, 25.803], radius: 1.5}
      - {center: [24.655, 24.421], radius: 1.5}
      - {center: [25.053, 23.04], radius: 1.5}
      - {center: [25.451, 21.659], radius: 1.5}
      - {center: [25.849, 20.278], radius: 1.5}
      - {center: [26.247, 18.896], radius: 1.5}
      - {center: [26.645, 17.515], radius: 1.5}
      - {center: [27.043, 16.134], radius: 1.5}
    oracle: {waypoints: [[41.627, 32.305], [21.75, 43.125], [18.75, 42.875], [17.25, 41.875], [9.25, 33.75], [8.375, 31.375], [8.5, 29.875], [9.75, 27.5], [14.125, 25.625], [18.093, 25.522]], planned_length: 54.296, driven_length: 54.0292, optimal_time: 18.0097, step_limit: 109, oracle_steps: 62, min_clearance: 3.3394, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.1012, average_visibility: 6.7217, dispersion: 1.79, characteristic_dimension: 10.0872, tortuosity: 2.2169, trap_depth: 6.7884, score: 0.4745}
  - name: bay-medium-016
    dim: 2
    family: bay
    tier: medium
    step_limit: 107
    start: {position: [36.934, 35.83], heading: -2.795}
    target: {center: [19.871, 20.9], radius: 2.0}
    obstacles:
      - {center: [20.106, 29.742], radius: 1.5}
      - {center: [18.977, 28.755], radius: 1.5}
      - {center: [17.848, 27.767], radius: 1.5}
      - {center: [16.719, 26.779], radius: 1.5}
      - {center: [15.59, 25.791], radius: 1.5}
      - {center: [14.462, 24.804], radius: 1.5}
      - {center: [13.333, 23.816], radius: 1.5}
      - {center: [28.666, 19.959], radius: 1.5}
      - {center: [27.538, 18.971], radius: 1.5}
      - {center: [26.409, 17.983], radius: 1.5}
      - {center: [25.28, 16.996], radius: 1.5}
      - {center: [24.151, 16.008], radius: 1.5}
      - {center: [23.022, 15.02], radius: 1.5}
      - {center: [21.893, 14.032], radius: 1.5}
      - {center: [16.813, 33.505], radius: 1.5}
      - {center: [17.76, 32.423], radius: 1.5}
      - {center: [18.706, 31.342], radius: 1.5}
      - {center: [19.653, 30.26], radius: 1.5}
      - {center: [20.6, 29.178], radius: 1.5}
      - {center: [21.546, 28.096], radius: 1.5}
      - {center: [22.493, 27.014], radius: 1.5}
      - {center: [23.44, 25.932], radius: 1.5}
      - {center: [24.386, 24.851], radius: 1.5}
      - {center: [25.333, 23.769], radius: 1.5}
      - {center: [26.279, 22.687], radius: 1.5}
      - {center: [27.226, 21.605], radius: 1.5}
      - {center: [28.173, 20.523], radius: 1.5}
      - {center: [29.119, 19.442], radius: 1.5}
      - {center: [30.066, 18.36], radius: 1.5}
      - {center: [31.012, 17.278], radius: 1.5}
      - {center: [31.959, 16.196], radius: 1.5}
    oracle: {waypoints: [[36.934, 35.83], [36.875, 15.25], [36.0, 13.25], [34.5, 11.875], [23.75, 9.375], [20.0, 9.375], [18.75, 10.125], [17.625, 11.375], [17.0, 13.0], [17.0, 15.125], [19.871, 20.9]], planned_length: 53.0396, driven_length: 53.0455, optimal_time: 17.6818, step_limit: 107, oracle_steps: 62, min_clearance: 3.4845, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.1579, average_visibility: 6.7066, dispersion: 1.8037, characteristic_dimension: 10.0983, tortuosity: 2.3394, trap_depth: 7.1629, score: 0.4822}
  - name: bay-medium-017
    dim: 2
    family: bay
    tier: medium
    step_limit: 106
    start: {position: [9.278, 27.83], heading: -0.078}
    target: {center: [30.515, 19.938], radius: 2.0}
    obstacles:
      - {center: [22.627, 15.935], radius: 1.5}
      - {center: [24.033, 15.412], radius: 1.5}
      - {center: [25.439, 14.89], radius: 1.5}
      - {center: [26.845, 14.367], radius: 1.5}
      - {center: [28.251, 13.845], radius: 1.5}
      - {center: [29.657, 13.322], radius: 1.5}
      - {center: [31.063, 12.8], radius: 1.5}
      - {center: [27.155, 28.121], radius: 1.5}
      - {center: [28.561, 27.598], radius: 1.5}
      - {center: [29.967, 27.076], radius: 1.5}
      - {center: [31.373, 26.553], radius: 1.5}
      - {center: [32.779, 26.03], radius: 1.5}
      - {center: [34.185, 25.508], radius: 1.5}
      - {center: [35.592, 24.985], radius: 1.5}
      - {center: [20.885, 11.248], radius: 1.5}
      - {center: [21.385, 12.596], radius: 1.5}
      - {center: [21.886, 13.943], radius: 1.5}
      - {center: [22.387, 15.291], radius: 1.5}
      - {center: [22.888, 16.638], radius: 1.5}
      - {center: [23.389, 17.985], radius: 1.5}
      - {center: [23.889, 19.333], radius: 1.5}
      - {center: [24.39, 20.68], radius: 1.5}
      - {center: [24.891, 22.028], radius: 1.5}
      - {center: [25.392, 23.375], radius: 1.5}
      - {center: [25.892, 24.723], radius: 1.5}
      - {center: [26.393, 26.07], radius: 1.5}
      - {center: [26.894, 27.418], radius: 1.5}
      - {center: [27.395, 28.765], radius: 1.5}
      - {center: [27.896, 30.113], radius: 1.5}
      - {center: [28.396, 31.46], radius: 1.5}
      - {center: [28.897, 32.807], radius: 1.5}
    oracle: {waypoints: [[9.278, 27.83], [28.125, 37.75], [30.25, 37.625], [32.0, 36.75], [39.875, 27.625], [40.5, 26.0], [40.375, 23.5], [39.0, 21.25], [34.375, 19.875], [30.515, 19.938]], planned_length: 53.0034, driven_length: 52.8569, optimal_time: 17.619, step_limit: 106, oracle_steps: 61, min_clearance: 3.2543, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.0513, average_visibility: 6.7092, dispersion: 1.8037, characteristic_dimension: 10.0289, tortuosity: 2.3395, trap_depth: 6.4803, score: 0.474}
  - name: bay-medium-018
    dim: 2
    family: bay
    tier: medium
    step_limit: 105
    start: {position: [34.964, 11.8], heading: 2.162}
    target: {center: [22.538, 30.496], radius: 2.0}
    obstacles:
      - {center: [31.272, 29.097], radius: 1.5}
      - {center: [30.442, 30.347], radius: 1.5}
      - {center: [29.611, 31.596], radius: 1.5}
      - {center: [28.781, 32.845], radius: 1.5}
      - {center: [27.951, 34.094], radius: 1.5}
      - {center: [27.121, 35.343], radius: 1.5}
      - {center: [26.29, 36.593], radius: 1.5}
      - {center: [20.445, 21.901], radius: 1.5}
      - {center: [19.615, 23.151], radius: 1.5}
      - {center: [18.785, 24.4], radius: 1.5}
      - {center: [17.954, 25.649], radius: 1.5}
      - {center: [17.124, 26.898], radius: 1.5}
      - {center: [16.294, 28.147], radius: 1.5}
      - {center: [15.464, 29.397], radius: 1.5}
      - {center: [35.436, 31.865], radius: 1.5}
      - {center: [34.239, 31.069], radius: 1.5}
      - {center: [33.042, 30.274], radius: 1.5}
      - {center: [31.845, 29.478], radius: 1.5}
      - {center: [30.647, 28.682], radius: 1.5}
      - {center: [29.45, 27.886], radius: 1.5}
      - {center: [28.253, 27.091], radius: 1.5}
      - {center: [27.056, 26.295], radius: 1.5}
      - {center: [25.859, 25.499], radius: 1.5}
      - {center: [24.662, 24.704], radius: 1.5}
      - {center: [23.464, 23.908], radius: 1.5}
      - {center: [22.267, 23.112], radius: 1.5}
      - {center: [21.07, 22.316], radius: 1.5}
      - {center: [19.873, 21.521], radius: 1.5}
      - {center: [18.676, 20.725], radius: 1.5}
      - {center: [17.479, 19.929], radius: 1.5}
      - {center: [16.281, 19.134], radius: 1.5}
    oracle: {waypoints: [[34.964, 11.8], [13.875, 14.75], [11.875, 16.75], [11.25, 19.375], [10.625, 30.75], [11.75, 32.75], [13.75, 34.125], [16.0, 34.375], [22.538, 30.496]], planned_length: 52.801, driven_length: 52.4218, optimal_time: 17.4739, step_limit: 105, oracle_steps: 62, min_clearance: 3.1145, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.0549, average_visibility: 6.6966, dispersion: 1.7559, characteristic_dimension: 10.0862, tortuosity: 2.3521, trap_depth: 6.926, score: 0.4834}
  - name: bay-medium-019
    dim: 2
    family: bay
    tier: medium
    step_limit: 108
    start: {position: [9.814, 31.454], heading: -0.204}
    target: {center: [31.995, 21.354], radius: 2.0}
    obstacles:
      - {center: [23.841, 17.925], radius: 1.5}
      - {center: [25.206, 17.303], radius: 1.5}
      - {center: [26.571, 16.682], radius: 1.5}
      - {center: [27.936, 16.06], radius: 1.5}
      - {center: [29.301, 15.438], radius: 1.5}
      - {center: [30.666, 14.817], radius: 1.5}
      - {center: [32.032, 14.195], radius: 1.5}
      - {center: [29.228, 29.756], radius: 1.5}
      - {center: [30.593, 29.134], radius: 1.5}
      - {center: [31.959, 28.513], radius: 1.5}
      - {center: [33.324, 27.891], radius: 1.5}
      - {center: [34.689, 27.269], radius: 1.5}
      - {center: [36.054, 26.648], radius: 1.5}
      - {center: [37.419, 26.026], radius: 1.5}
      - {center: [21.769, 13.374], radius: 1.5}
      - {center: [22.364, 14.683], radius: 1.5}
      - {center: [22.96, 15.991], radius: 1.5}
      - {center: [23.556, 17.299], radius: 1.5}
      - {center: [24.152, 18.607], radius: 1.5}
      - {center: [24.747, 19.916], radius: 1.5}
      - {center: [25.343, 21.224], radius: 1.5}
      - {center: [25.939, 22.532], radius: 1.5}
      - {center: [26.535, 23.84], radius: 1.5}
      - {center: [27.13, 25.149], radius: 1.5}
      - {center: [27.726, 26.457], radius: 1.5}
      - {center: [28.322, 27.765], radius: 1.5}
      - {center: [28.917, 29.073], radius: 1.5}
      - {center: [29.513, 30.382], radius: 1.5}
      - {center: [30.109, 31.69], radius: 1.5}
      - {center: [30.705, 32.998], radius: 1.5}
      - {center: [31.3, 34.306], radius: 1.5}
    oracle: {waypoints: [[9.814, 31.454], [17.5, 10.75], [18.75, 9.375], [20.625, 8.5], [21.625, 8.375], [21.875, 8.375], [23.375, 8.625], [33.375, 9.375], [35.0, 10.125], [36.25, 11.5], [37.0, 13.625], [36.625, 16.25], [31.995, 21.354]], planned_length: 54.2628, driven_length: 53.9493, optimal_time: 17.9831, step_limit: 108, oracle_steps: 63, min_clearance: 3.4217, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.2836, average_visibility: 6.72, dispersion: 1.726, characteristic_dimension: 10.0263, tortuosity: 2.2264, trap_depth: 6.2327, score: 0.4557}
  - name: bay-medium-020
    dim: 2
    family: bay
    tier: medium
    step_limit: 106
    start: {position: [38.426, 15.225], heading: 2.598}
    target: {center: [19.181, 27.772], radius: 2.0}
    obstacles:
      - {center: [27.757, 29.94], radius: 1.5}
      - {center: [26.501, 30.759], radius: 1.5}
      - {center: [25.244, 31.578], radius: 1.5}
      - {center: [23.987, 32.398], radius: 1.5}
      - {center: [22.731, 33.217], radius: 1.5}
      - {center: [21.474, 34.036], radius: 1.5}
      - {center: [20.218, 34.855], radius: 1.5}
      - {center: [20.657, 19.05], radius: 1.5}
      - {center: [19.401, 19.869], radius: 1.5}
      - {center: [18.144, 20.688], radius: 1.5}
      - {center: [16.888, 21.507], radius: 1.5}
      - {center: [15.631, 22.327], radius: 1.5}
      - {center: [14.375, 23.146], radius: 1.5}
      - {center: [13.118, 23.965], radius: 1.5}
      - {center: [30.488, 34.129], radius: 1.5}
      - {center: [29.703, 32.924], radius: 1.5}
      - {center: [28.918, 31.72], radius: 1.5}
      - {center: [28.133, 30.516], radius: 1.5}
      - {center: [27.347, 29.312], radius: 1.5}
      - {center: [26.562, 28.108], radius: 1.5}
      - {center: [25.777, 26.903], radius: 1.5}
      - {center: [24.992, 25.699], radius: 1.5}
      - {center: [24.207, 24.495], radius: 1.5}
      - {center: [23.422, 23.291], radius: 1.5}
      - {center: [22.637, 22.087], radius: 1.5}
      - {center: [21.852, 20.882], radius: 1.5}
      - {center: [21.067, 19.678], radius: 1.5}
      - {center: [20.282, 18.474], radius: 1.5}
      - {center: [19.497, 17.27], radius: 1.5}
      - {center: [18.712, 16.066], radius: 1.5}
      - {center: [17.927, 14.861], radius: 1.5}
    oracle: {waypoints: [[38.426, 15.225], [35.125, 36.0], [33.5, 38.125], [31.625, 39.0], [20.125, 39.875], [19.125, 39.75], [16.75, 38.5], [15.375, 36.125], [15.375, 33.5], [19.181, 27.772]], planned_length: 53.2512, driven_length: 52.8108, optimal_time: 17.6036, step_limit: 106, oracle_steps: 61, min_clearance: 3.4359, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.2847, average_visibility: 6.7134, dispersion: 1.7674, characteristic_dimension: 10.2003, tortuosity: 2.3179, trap_depth: 6.8814, score: 0.4724}
  - name: bay-medium-021
    dim: 2
    family: bay
    tier: medium
    step_limit: 111
    start: {position: [6.804, 31.893], heading: 0.17}
    target: {center: [31.659, 29.856], radius: 2.0}
    obstacles:
      - {center: [25.148, 23.868], radius: 1.5}
      - {center: [26.643, 23.745], radius: 1.5}
      - {center: [28.138, 23.623], radius: 1.5}
      - {center: [29.633, 23.5], radius: 1.5}
      - {center: [31.128, 23.377], radius: 1.5}
      - {center: [32.623, 23.255], radius: 1.5}
      - {center: [34.118, 23.132], radius: 1.5}
      - {center: [26.211, 36.824], radius: 1.5}
      - {center: [27.706, 36.702], radius: 1.5}
      - {center: [29.201, 36.579], radius: 1.5}
      - {center: [30.696, 36.457], radius: 1.5}
      - {center: [32.191, 36.334], radius: 1.5}
      - {center: [33.686, 36.211], radius: 1.5}
      - {center: [35.181, 36.089], radius: 1.5}
      - {center: [24.74, 18.884], radius: 1.5}
      - {center: [24.857, 20.317], radius: 1.5}
      - {center: [24.975, 21.75], radius: 1.5}
      - {center: [25.092, 23.183], radius: 1.5}
      - {center: [25.21, 24.615], radius: 1.5}
      - {center: [25.327, 26.048], radius: 1.5}
      - {center: [25.445, 27.481], radius: 1.5}
      - {center: [25.562, 28.913], radius: 1.5}
      - {center: [25.68, 30.346], radius: 1.5}
      - {center: [25.797, 31.779], radius: 1.5}
      - {center: [25.914, 33.211], radius: 1.5}
      - {center: [26.032, 34.644], radius: 1.5}
      - {center: [26.149, 36.077], radius: 1.5}
      - {center: [26.267, 37.509], radius: 1.5}
      - {center: [26.384, 38.942], radius: 1.5}
      - {center: [26.502, 40.375], radius: 1.5}
      - {center: [26.619, 41.808], radius: 1.5}
    oracle: {waypoints: [[6.804, 31.893], [21.75, 14.875], [23.625, 14.0], [25.875, 14.0], [37.125, 19.125], [38.625, 20.875], [39.125, 22.625], [38.875, 24.75], [37.75, 26.625], [31.875, 29.875], [31.659, 29.856]], planned_length: 54.7129, driven_length: 55.0875, optimal_time: 18.3625, step_limit: 111, oracle_steps: 63, min_clearance: 3.3593, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.3149, average_visibility: 6.7244, dispersion: 1.7364, characteristic_dimension: 10.1109, tortuosity: 2.1939, trap_depth: 7.1329, score: 0.4707}
  - name: bay-medium-022
    dim: 2
    family: bay
    tier: medium
    step_limit: 105
    start: {position: [33.459, 11.627], heading: 2.435}
    target: {center: [21.825, 30.618], radius: 2.0}
    obstacles:
      - {center: [30.502, 28.897], radius: 1.5}
      - {center: [29.718, 30.176], radius: 1.5}
      - {center: [28.935, 31.455], radius: 1.5}
      - {center: [28.151, 32.734], radius: 1.5}
      - {center: [27.367, 34.013], radius: 1.5}
      - {center: [26.584, 35.292], radius: 1.5}
      - {center: [25.8, 36.571], radius: 1.5}
      - {center: [19.416, 22.106], radius: 1.5}
      - {center: [18.633, 23.385], radius: 1.5}
      - {center: [17.849, 24.664], radius: 1.5}
      - {center: [17.066, 25.943], radius: 1.5}
      - {center: [16.282, 27.222], radius: 1.5}
      - {center: [15.499, 28.501], radius: 1.5}
      - {center: [14.715, 29.78], radius: 1.5}
      - {center: [34.765, 31.509], radius: 1.5}
      - {center: [33.539, 30.758], radius: 1.5}
      - {center: [32.314, 30.007], radius: 1.5}
      - {center: [31.088, 29.256], radius: 1.5}
      - {center: [29.862, 28.505], radius: 1.5}
      - {center: [28.636, 27.754], radius: 1.5}
      - {center: [27.411, 27.003], radius: 1.5}
      - {center: [26.185, 26.252], radius: 1.5}
      - {center: [24.959, 25.501], radius: 1.5}
      - {center: [23.733, 24.751], radius: 1.5}
      - {center: [22.507, 24.0], radius: 1.5}
      - {center: [21.282, 23.249], radius: 1.5}
      - {center: [20.056, 22.498], radius: 1.5}
      - {center: [18.83, 21.747], radius: 1.5}
      - {center: [17.604, 20.996], radius: 1.5}
      - {center: [16.379, 20.245], radius: 1.5}
      - {center: [15.153, 19.494], radius: 1.5}
    oracle: {waypoints: [[33.459, 11.627], [13.5, 14.75], [11.5, 16.0], [10.375, 18.0], [9.875, 31.125], [10.875, 33.0], [12.0, 34.0], [14.125, 34.75], [16.75, 34.375], [21.825, 30.618]], planned_length: 52.8392, driven_length: 52.2869, optimal_time: 17.429, step_limit: 105, oracle_steps: 60, min_clearance: 3.2483, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.2858, average_visibility: 6.7045, dispersion: 1.7653, characteristic_dimension: 10.1309, tortuosity: 2.3725, trap_depth: 6.9525, score: 0.4769}
  - name: bay-medium-023
    dim: 2
    family: bay
    tier: medium
    step_limit: 106
    start: {position: [35.876, 12.971], heading: 2.074}
    target: {center: [20.583, 30.257], radius: 2.0}
    obstacles:
      - {center: [29.426, 30.07], radius: 1.5}
      - {center: [28.433, 31.193], radius: 1.5}
      - {center: [27.439, 32.317], radius: 1.5}
      - {center: [26.445, 33.44], radius: 1.5}
      - {center: [25.451, 34.564], radius: 1.5}
      - {center: [24.457, 35.687], radius: 1.5}
      - {center: [23.463, 36.81], radius: 1.5}
      - {center: [19.69, 21.456], radius: 1.5}
      - {center: [18.696, 22.579], radius: 1.5}
      - {center: [17.702, 23.703], radius: 1.5}
      - {center: [16.708, 24.826], radius: 1.5}
      - {center: [15.714, 25.949], radius: 1.5}
      - {center: [14.72, 27.073], radius: 1.5}
      - {center: [13.726, 28.196], radius: 1.5}
      - {center: [33.171, 33.383], radius: 1.5}
      - {center: [32.095, 32.431], radius: 1.5}
      - {center: [31.018, 31.478], radius: 1.5}
      - {center: [29.941, 30.526], radius: 1.5}
      - {center: [28.865, 29.573], radius: 1.5}
      - {center: [27.788, 28.62], radius: 1.5}
      - {center: [26.712, 27.668], radius: 1.5}
      - {center: [25.635, 26.715], radius: 1.5}
      - {center: [24.558, 25.763], radius: 1.5}
      - {center: [23.482, 24.81], radius: 1.5}
      - {center: [22.405, 23.858], radius: 1.5}
      - {center: [21.329, 22.905], radius: 1.5}
      - {center: [20.252, 21.953], radius: 1.5}
      - {center: [19.175, 21.0], radius: 1.5}
      - {center: [18.099, 20.048], radius: 1.5}
      - {center: [17.022, 19.095], radius: 1.5}
      - {center: [15.945, 18.143], radius: 1.5}
    oracle: {waypoints: [[35.876, 12.971], [14.375, 13.375], [12.0, 15.0], [9.625, 23.375], [8.875, 29.5], [9.75, 31.25], [11.375, 32.625], [13.875, 33.25], [20.583, 30.257]], planned_length: 53.2661, driven_length: 52.926, optimal_time: 17.642, step_limit: 106, oracle_steps: 62, min_clearance: 3.3622, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.1531, average_visibility: 6.7009, dispersion: 1.7581, characteristic_dimension: 10.0836, tortuosity: 2.3079, trap_depth: 7.1778, score: 0.4808}
  - name: bay-medium-024
    dim: 2
    family: bay
    tier: medium
    step_limit: 111
    start: {position: [12.152, 13.451], heading: 0.644}
    target: {center: [31.155, 30.532], radius: 2.0}
    obstacles:
      - {center: [31.038, 21.687], radius: 1.5}
      - {center: [32.153, 22.69], radius: 1.5}
      - {center: [33.269, 23.692], radius: 1.5}
      - {center: [34.384, 24.695], radius: 1.5}
      - {center: [35.5, 25.698], radius: 1.5}
      - {center: [36.615, 26.701], radius: 1.5}
      - {center: [37.731, 27.703], radius: 1.5}
      - {center: [22.347, 31.355], radius: 1.5}
      - {center: [23.463, 32.358], radius: 1.5}
      - {center: [24.578, 33.361], radius: 1.5}
      - {center: [25.694, 34.364], radius: 1.5}
      - {center: [26.81, 35.366], radius: 1.5}
      - {center: [27.925, 36.369], radius: 1.5}
      - {center: [29.041, 37.372], radius: 1.5}
      - {center: [34.38, 17.968], radius: 1.5}
      - {center: [33.419, 19.038], radius: 1.5}
      - {center: [32.458, 20.107], radius: 1.5}
      - {center: [31.497, 21.176], radius: 1.5}
      - {center: [30.536, 22.245], radius: 1.5}
      - {center: [29.575, 23.314], radius: 1.5}
      - {center: [28.614, 24.383], radius: 1.5}
      - {center: [27.653, 25.452], radius: 1.5}
      - {center: [26.692, 26.521], radius: 1.5}
      - {center: [25.731, 27.59], radius: 1.5}
      - {center: [24.77, 28.659], radius: 1.5}
      - {center: [23.81, 29.728], radius: 1.5}
      - {center: [22.849, 30.798], radius: 1.5}
      - {center: [21.888, 31.867], radius: 1.5}
      - {center: [20.927, 32.936], radius: 1.5}
      - {center: [19.966, 34.005], radius: 1.5}
      - {center: [19.005, 35.074], radius: 1.5}
    oracle: {waypoints: [[12.152, 13.451], [35.625, 13.125], [37.75, 14.25], [41.875, 21.875], [42.625, 28.75], [41.5, 31.0], [39.25, 32.5], [36.75, 32.625], [31.155, 30.532]], planned_length: 55.1613, driven_length: 55.215, optimal_time: 18.405, step_limit: 111, oracle_steps: 63, min_clearance: 3.395, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.234, average_visibility: 6.7421, dispersion: 1.7477, characteristic_dimension: 10.0619, tortuosity: 2.1588, trap_depth: 7.129, score: 0.4725}
  - name: bay-medium-025
    dim: 2
    family: bay
    tier: medium
    step_limit: 109
    start: {position: [9.653, 32.427], heading: -0.219}
    target: {center: [32.243, 24.297], radius: 2.0}
    obstacles:
      - {center: [24.397, 20.213], radius: 1.5}
      - {center: [25.808, 19.705], radius: 1.5}
      - {center: [27.219, 19.197], radius: 1.5}
      - {center: [28.631, 18.689], radius: 1.5}
      - {center: [30.042, 18.181], radius: 1.5}
      - {center: [31.453, 17.673], radius: 1.5}
      - {center: [32.865, 17.165], radius: 1.5}
      - {center: [28.799, 32.445], radius: 1.5}
      - {center: [30.21, 31.937], radius: 1.5}
      - {center: [31.622, 31.429], radius: 1.5}
      - {center: [33.033, 30.921], radius: 1.5}
      - {center: [34.445, 30.413], radius: 1.5}
      - {center: [35.856, 29.905], radius: 1.5}
      - {center: [37.267, 29.397], radius: 1.5}
      - {center: [22.703, 15.508], radius: 1.5}
      - {center: [23.19, 16.861], radius: 1.5}
      - {center: [23.677, 18.213], radius: 1.5}
      - {center: [24.164, 19.566], radius: 1.5}
      - {center: [24.651, 20.918], radius: 1.5}
      - {center: [25.137, 22.271], radius: 1.5}
      - {center: [25.624, 23.624], radius: 1.5}
      - {center: [26.111, 24.976], radius: 1.5}
      - {center: [26.598, 26.329], radius: 1.5}
      - {center: [27.085, 27.681], radius: 1.5}
      - {center: [27.571, 29.034], radius: 1.5}
      - {center: [28.058, 30.386], radius: 1.5}
      - {center: [28.545, 31.739], radius: 1.5}
      - {center: [29.032, 33.091], radius: 1.5}
      - {center: [29.519, 34.444], radius: 1.5}
      - {center: [30.006, 35.797], radius: 1.5}
      - {center: [30.492, 37.149], radius: 1.5}
    oracle: {waypoints: [[9.653, 32.427], [18.5, 12.75], [20.25, 11.125], [22.625, 10.5], [35.0, 12.625], [37.125, 14.5], [37.875, 16.625], [37.625, 18.75], [36.5, 20.625], [32.243, 24.297]], planned_length: 54.01, driven_length: 54.1308, optimal_time: 18.0436, step_limit: 109, oracle_steps: 62, min_clearance: 3.269, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.3172, average_visibility: 6.7195, dispersion: 1.7615, characteristic_dimension: 10.0492, tortuosity: 2.2496, trap_depth: 6.5291, score: 0.4629}
  - name: bay-medium-026
    dim: 2
    family: bay
    tier: medium
    step_limit: 108
    start: {position: [29.372, 9.463], heading: 2.137}
    target: {center: [21.72, 31.283], radius: 2.0}
    obstacles:
      - {center: [29.839, 27.772], radius: 1.5}
      - {center: [29.343, 29.187], radius: 1.5}
      - {center: [28.847, 30.603], radius: 1.5}
      - {center: [28.35, 32.018], radius: 1.5}
      - {center: [27.854, 33.434], radius: 1.5}
      - {center: [27.358, 34.849], radius: 1.5}
      - {center: [26.861, 36.265], radius: 1.5}
      - {center: [17.572, 23.47], radius: 1.5}
      - {center: [17.075, 24.885], radius: 1.5}
      - {center: [16.579, 26.301], radius: 1.5}
      - {center: [16.083, 27.716], radius: 1.5}
      - {center: [15.586, 29.132], radius: 1.5}
      - {center: [15.09, 30.547], radius: 1.5}
      - {center: [14.594, 31.963], radius: 1.5}
      - {center: [34.558, 29.426], radius: 1.5}
      - {center: [33.201, 28.95], radius: 1.5}
      - {center: [31.845, 28.475], radius: 1.5}
      - {center: [30.488, 27.999], radius: 1.5}
      - {center: [29.132, 27.523], radius: 1.5}
      - {center: [27.775, 27.048], radius: 1.5}
      - {center: [26.419, 26.572], radius: 1.5}
      - {center: [25.062, 26.096], radius: 1.5}
      - {center: [23.706, 25.621], radius: 1.5}
      - {center: [22.349, 25.145], radius: 1.5}
      - {center: [20.993, 24.669], radius: 1.5}
      - {center: [19.636, 24.194], radius: 1.5}
      - {center: [18.28, 23.718], radius: 1.5}
      - {center: [16.923, 23.242], radius: 1.5}
      - {center: [15.566, 22.767], radius: 1.5}
      - {center: [14.21, 22.291], radius: 1.5}
      - {center: [12.853, 21.815], radius: 1.5}
    oracle: {waypoints: [[29.372, 9.463], [39.5, 28.625], [39.5, 30.375], [38.25, 32.875], [29.375, 40.625], [27.25, 41.25], [25.25, 41.0], [23.0, 39.5], [21.625, 34.375], [21.72, 31.283]], planned_length: 53.336, driven_length: 53.6219, optimal_time: 17.874, step_limit: 108, oracle_steps: 62, min_clearance: 3.286, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.0676, average_visibility: 6.7112, dispersion: 1.8047, characteristic_dimension: 10.0673, tortuosity: 2.3066, trap_depth: 6.4671, score: 0.4716}
  - name: bay-medium-027
    dim: 2
    family: bay
    tier: medium
    step_limit: 106
    start: {position: [10.899, 30.014], heading: 0.074}
    target: {center: [33.938, 25.769], radius: 2.0}
    obstacles:
      - {center: [26.859, 20.464], radius: 1.5}
      - {center: [28.335, 20.192], radius: 1.5}
      - {center: [29.81, 19.92], radius: 1.5}
      - {center: [31.285, 19.649], radius: 1.5}
      - {center: [32.76, 19.377], radius: 1.5}
      - {center: [34.235, 19.105], radius: 1.5}
      - {center: [35.71, 18.833], radius: 1.5}
      - {center: [29.215, 33.249], radius: 1.5}
      - {center: [30.69, 32.977], radius: 1.5}
      - {center: [32.165, 32.705], radius: 1.5}
      - {center: [33.64, 32.434], radius: 1.5}
      - {center: [35.115, 32.162], radius: 1.5}
      - {center: [36.59, 31.89], radius: 1.5}
      - {center: [38.066, 31.618], radius: 1.5}
      - {center: [25.954, 15.547], radius: 1.5}
      - {center: [26.214, 16.96], radius: 1.5}
      - {center: [26.474, 18.374], radius: 1.5}
      - {center: [26.735, 19.788], radius: 1.5}
      - {center: [26.995, 21.202], radius: 1.5}
      - {center: [27.256, 22.615], radius: 1.5}
      - {center: [27.516, 24.029], radius: 1.5}
      - {center: [27.777, 25.443], radius: 1.5}
      - {center: [28.037, 26.856], radius: 1.5}
      - {center: [28.297, 28.27], radius: 1.5}
      - {center: [28.558, 29.684], radius: 1.5}
      - {center: [28.818, 31.098], radius: 1.5}
      - {center: [29.079, 32.511], radius: 1.5}
      - {center: [29.339, 33.925], radius: 1.5}
      - {center: [29.6, 35.339], radius: 1.5}
      - {center: [29.86, 36.752], radius: 1.5}
      - {center: [30.12, 38.166], radius: 1.5}
    oracle: {waypoints: [[10.899, 30.014], [28.375, 42.875], [30.875, 43.125], [32.875, 42.375], [42.0, 34.75], [43.0, 32.5], [43.0, 30.625], [41.875, 28.375], [36.875, 25.875], [33.938, 25.769]], planned_length: 53.6201, driven_length: 52.8582, optimal_time: 17.6194, step_limit: 106, oracle_steps: 61, min_clearance: 3.3502, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.1049, average_visibility: 6.7164, dispersion: 1.8241, characteristic_dimension: 10.1165, tortuosity: 2.2888, trap_depth: 6.7953, score: 0.4773}
  - name: bay-medium-028
    dim: 2
    family: bay
    tier: medium
    step_limit: 109
    start: {position: [7.368, 17.202], heading: 0.013}
    target: {center: [31.461, 18.784], radius: 2.0}
    obstacles:
      - {center: [25.9, 11.905], radius: 1.5}
      - {center: [27.397, 12.003], radius: 1.5}
      - {center: [28.894, 12.102], radius: 1.5}
      - {center: [30.39, 12.2], radius: 1.5}
      - {center: [31.887, 12.298], radius: 1.5}
      - {center: [33.384, 12.396], radius: 1.5}
      - {center: [34.881, 12.495], radius: 1.5}
      - {center: [25.048, 24.877], radius: 1.5}
      - {center: [26.545, 24.975], radius: 1.5}
      - {center: [28.042, 25.074], radius: 1.5}
      - {center: [29.539, 25.172], radius: 1.5}
      - {center: [31.035, 25.27], radius: 1.5}
      - {center: [32.532, 25.368], radius: 1.5}
      - {center: [34.029, 25.467], radius: 1.5}
      - {center: [26.228, 6.916], radius: 1.5}
      - {center: [26.134, 8.35], radius: 1.5}
      - {center: [26.039, 9.785], radius: 1.5}
      - {center: [25.945, 11.219], radius: 1.5}
      - {center: [25.851, 12.653], radius: 1.5}
      - {center: [25.757, 14.088], radius: 1.5}
      - {center: [25.663, 15.522], radius: 1.5}
      - {center: [25.568, 16.957], radius: 1.5}
      - {center: [25.474, 18.391], radius: 1.5}
      - {center: [25.38, 19.825], radius: 1.5}
      - {center: [25.286, 21.26], radius: 1.5}
      - {center: [25.192, 22.694], radius: 1.5}
      - {center: [25.097, 24.129], radius: 1.5}
      - {center: [25.003, 25.563], radius: 1.5}
      - {center: [24.909, 26.997], radius: 1.5}
      - {center: [24.815, 28.432], radius: 1.5}
      - {center: [24.721, 29.866], radius: 1.5}
    oracle: {waypoints: [[7.368, 17.202], [21.5, 33.75], [23.625, 34.75], [25.875, 34.75], [37.0, 29.5], [38.375, 28.0], [39.125, 25.625], [38.75, 23.75], [37.75, 22.125], [32.875, 18.875], [31.461, 18.784]], planned_length: 54.2829, driven_length: 54.0135, optimal_time: 18.0045, step_limit: 109, oracle_steps: 62, min_clearance: 3.3798, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.3451, average_visibility: 6.7246, dispersion: 1.7443, characteristic_dimension: 10.0955, tortuosity: 2.2482, trap_depth: 7.0169, score: 0.472}
  - name: bay-medium-029
    dim: 2
    family: bay
    tier: medium
    step_limit: 107
    start: {position: [34.548, 38.739], heading: -1.81}
    target: {center: [22.481, 18.939], radius: 2.0}
    obstacles:
      - {center: [20.053, 27.445], radius: 1.5}
      - {center: [19.272, 26.164], radius: 1.5}
      - {center: [18.491, 24.884], radius: 1.5}
      - {center: [17.711, 23.603], radius: 1.5}
      - {center: [16.93, 22.322], radius: 1.5}
      - {center: [16.15, 21.041], radius: 1.5}
      - {center: [15.369, 19.76], radius: 1.5}
      - {center: [31.154, 20.68], radius: 1.5}
      - {center: [30.373, 19.399], radius: 1.5}
      - {center: [29.592, 18.118], radius: 1.5}
      - {center: [28.812, 16.837], radius: 1.5}
      - {center: [28.031, 15.556], radius: 1.5}
      - {center: [27.25, 14.275], radius: 1.5}
      - {center: [26.47, 12.995], radius: 1.5}
      - {center: [15.783, 30.047], radius: 1.5}
      - {center: [17.011, 29.299], radius: 1.5}
      - {center: [18.238, 28.551], radius: 1.5}
      - {center: [19.466, 27.803], radius: 1.5}
      - {center: [20.693, 27.055], radius: 1.5}
      - {center: [21.921, 26.307], radius: 1.5}
      - {center: [23.148, 25.559], radius: 1.5}
      - {center: [24.376, 24.811], radius: 1.5}
      - {center: [25.603, 24.063], radius: 1.5}
      - {center: [26.831, 23.314], radius: 1.5}
      - {center: [28.058, 22.566], radius: 1.5}
      - {center: [29.286, 21.818], radius: 1.5}
      - {center: [30.513, 21.07], radius: 1.5}
      - {center: [31.741, 20.322], radius: 1.5}
      - {center: [32.968, 19.574], radius: 1.5}
      - {center: [34.196, 18.826], radius: 1.5}
      - {center: [35.423, 18.078], radius: 1.5}
    oracle: {waypoints: [[34.548, 38.739], [40.5, 17.875], [39.75, 15.5], [39.125, 14.75], [38.75, 14.375], [31.375, 9.375], [25.25, 8.125], [23.625, 8.875], [21.875, 11.0], [22.481, 18.939]], planned_length: 53.3596, driven_length: 53.1871, optimal_time: 17.729, step_limit: 107, oracle_steps: 62, min_clearance: 3.0532, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.9312, average_visibility: 6.7161, dispersion: 1.7581, characteristic_dimension: 9.9426, tortuosity: 2.3012, trap_depth: 6.4978, score: 0.4771}
  - name: bay-medium-030
    dim: 2
    family: bay
    tier: medium
    step_limit: 109
    start: {position: [33.273, 9.257], heading: 1.953}
    target: {center: [23.529, 32.446], radius: 2.0}
    obstacles:
      - {center: [31.846, 29.432], radius: 1.5}
      - {center: [31.265, 30.815], radius: 1.5}
      - {center: [30.684, 32.198], radius: 1.5}
      - {center: [30.103, 33.581], radius: 1.5}
      - {center: [29.522, 34.964], radius: 1.5}
      - {center: [28.94, 36.346], radius: 1.5}
      - {center: [28.359, 37.729], radius: 1.5}
      - {center: [19.861, 24.396], radius: 1.5}
      - {center: [19.28, 25.779], radius: 1.5}
      - {center: [18.699, 27.162], radius: 1.5}
      - {center: [18.118, 28.545], radius: 1.5}
      - {center: [17.537, 29.927], radius: 1.5}
      - {center: [16.956, 31.31], radius: 1.5}
      - {center: [16.374, 32.693], radius: 1.5}
      - {center: [36.455, 31.369], radius: 1.5}
      - {center: [35.13, 30.812], radius: 1.5}
      - {center: [33.805, 30.255], radius: 1.5}
      - {center: [32.48, 29.698], radius: 1.5}
      - {center: [31.154, 29.142], radius: 1.5}
      - {center: [29.829, 28.585], radius: 1.5}
      - {center: [28.504, 28.028], radius: 1.5}
      - {center: [27.179, 27.471], radius: 1.5}
      - {center: [25.854, 26.914], radius: 1.5}
      - {center: [24.528, 26.357], radius: 1.5}
      - {center: [23.203, 25.8], radius: 1.5}
      - {center: [21.878, 25.243], radius: 1.5}
      - {center: [20.553, 24.686], radius: 1.5}
      - {center: [19.227, 24.13], radius: 1.5}
      - {center: [17.902, 23.573], radius: 1.5}
      - {center: [16.577, 23.016], radius: 1.5}
      - {center: [15.252, 22.459], radius: 1.5}
    oracle: {waypoints: [[33.273, 9.257], [41.5, 31.125], [40.875, 33.75], [38.625, 35.875], [30.25, 42.375], [27.25, 42.625], [25.0, 41.5], [23.25, 37.875], [23.529, 32.446]], planned_length: 54.7465, driven_length: 54.4484, optimal_time: 18.1495, step_limit: 109, oracle_steps: 62, min_clearance: 3.3026, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.1645, average_visibility: 6.7213, dispersion: 1.7182, characteristic_dimension: 10.001, tortuosity: 2.1765, trap_depth: 6.5824, score: 0.4661}
  - name: bay-medium-031
    dim: 2
    family: bay
    tier: medium
    step_limit: 110
    start: {position: [39.108, 15.797], heading: 2.447}
    target: {center: [18.503, 28.802], radius: 2.0}
    obstacles:
      - {center: [27.046, 31.096], radius: 1.5}
      - {center: [25.778, 31.897], radius: 1.5}
      - {center: [24.509, 32.697], radius: 1.5}
      - {center: [23.241, 33.498], radius: 1.5}
      - {center: [21.972, 34.298], radius: 1.5}
      - {center: [20.704, 35.099], radius: 1.5}
      - {center: [19.435, 35.9], radius: 1.5}
      - {center: [20.108, 20.103], radius: 1.5}
      - {center: [18.839, 20.903], radius: 1.5}
      - {center: [17.571, 21.704], radius: 1.5}
      - {center: [16.302, 22.504], radius: 1.5}
      - {center: [15.034, 23.305], radius: 1.5}
      - {center: [13.765, 24.106], radius: 1.5}
      - {center: [12.497, 24.906], radius: 1.5}
      - {center: [29.715, 35.324], radius: 1.5}
      - {center: [28.947, 34.109], radius: 1.5}
      - {center: [28.18, 32.893], radius: 1.5}
      - {center: [27.413, 31.677], radius: 1.5}
      - {center: [26.646, 30.462], radius: 1.5}
      - {center: [25.878, 29.246], radius: 1.5}
      - {center: [25.111, 28.031], radius: 1.5}
      - {center: [24.344, 26.815], radius: 1.5}
      - {center: [23.577, 25.599], radius: 1.5}
      - {center: [22.81, 24.384], radius: 1.5}
      - {center: [22.042, 23.168], radius: 1.5}
      - {center: [21.275, 21.952], radius: 1.5}
      - {center: [20.508, 20.737], radius: 1.5}
      - {center: [19.741, 19.521], radius: 1.5}
      - {center: [18.973, 18.306], radius: 1.5}
      - {center: [18.206, 17.09], radius: 1.5}
      - {center: [17.439, 15.874], radius: 1.5}
    oracle: {waypoints: [[39.108, 15.797], [34.125, 37.75], [32.5, 39.5], [30.125, 40.375], [18.875, 40.875], [16.75, 40.125], [14.875, 38.0], [14.375, 35.875], [14.875, 33.75], [18.503, 28.802]], planned_length: 54.2808, driven_length: 54.5724, optimal_time: 18.1908, step_limit: 110, oracle_steps: 61, min_clearance: 3.3289, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.3087, average_visibility: 6.7265, dispersion: 1.7352, characteristic_dimension: 10.1608, tortuosity: 2.2277, trap_depth: 6.7047, score: 0.4642}
  - name: bay-medium-032
    dim: 2
    family: bay
    tier: medium
    step_limit: 107
    start: {position: [25.493, 41.162], heading: -1.59}
    target: {center: [29.111, 18.035], radius: 2.0}
    obstacles:
      - {center: [21.762, 22.958], radius: 1.5}
      - {center: [21.994, 21.476], radius: 1.5}
      - {center: [22.226, 19.994], radius: 1.5}
      - {center: [22.458, 18.512], radius: 1.5}
      - {center: [22.69, 17.03], radius: 1.5}
      - {center: [22.921, 15.548], radius: 1.5}
      - {center: [23.153, 14.066], radius: 1.5}
      - {center: [34.606, 24.967], radius: 1.5}
      - {center: [34.838, 23.485], radius: 1.5}
      - {center: [35.07, 22.003], radius: 1.5}
      - {center: [35.301, 20.521], radius: 1.5}
      - {center: [35.533, 19.039], radius: 1.5}
      - {center: [35.765, 17.558], radius: 1.5}
      - {center: [35.997, 16.076], radius: 1.5}
      - {center: [16.822, 22.185], radius: 1.5}
      - {center: [18.242, 22.407], radius: 1.5}
      - {center: [19.663, 22.63], radius: 1.5}
      - {center: [21.083, 22.852], radius: 1.5}
      - {center: [22.503, 23.074], radius: 1.5}
      - {center: [23.923, 23.296], radius: 1.5}
      - {center: [25.344, 23.518], radius: 1.5}
      - {center: [26.764, 23.74], radius: 1.5}
      - {center: [28.184, 23.963], radius: 1.5}
      - {center: [29.604, 24.185], radius: 1.5}
      - {center: [31.024, 24.407], radius: 1.5}
      - {center: [32.445, 24.629], radius: 1.5}
      - {center: [33.865, 24.851], radius: 1.5}
      - {center: [35.285, 25.074], radius: 1.5}
      - {center: [36.705, 25.296], radius: 1.5}
      - {center: [38.126, 25.518], radius: 1.5}
      - {center: [39.546, 25.74], radius: 1.5}
    oracle: {waypoints: [[25.493, 41.162], [12.125, 24.0], [11.875, 21.375], [12.75, 19.25], [19.625, 10.5], [21.375, 9.375], [24.0, 9.125], [25.75, 9.75], [29.125, 14.375], [29.111, 18.035]], planned_length: 53.7779, driven_length: 53.3079, optimal_time: 17.7693, step_limit: 107, oracle_steps: 62, min_clearance: 3.3855, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.1421, average_visibility: 6.7234, dispersion: 1.7972, characteristic_dimension: 10.1219, tortuosity: 2.2974, trap_depth: 7.0589, score: 0.4805}
  - name: bay-medium-033
    dim: 2
    family: bay
    tier: medium
    step_limit: 110
    start: {position: [10.583, 15.397], heading: 0.374}
    target: {center: [31.978, 29.97], radius: 2.0}
    obstacles:
      - {center: [30.678, 21.22], radius: 1.5}
      - {center: [31.918, 22.064], radius: 1.5}
      - {center: [33.158, 22.908], radius: 1.5}
      - {center: [34.398, 23.753], radius: 1.5}
      - {center: [35.637, 24.597], radius: 1.5}
      - {center: [36.877, 25.442], radius: 1.5}
      - {center: [38.117, 26.286], radius: 1.5}
      - {center: [23.36, 31.964], radius: 1.5}
      - {center: [24.6, 32.809], radius: 1.5}
      - {center: [25.84, 33.653], radius: 1.5}
      - {center: [27.079, 34.497], radius: 1.5}
      - {center: [28.319, 35.342], radius: 1.5}
      - {center: [29.559, 36.186], radius: 1.5}
      - {center: [30.799, 37.031], radius: 1.5}
      - {center: [33.493, 17.087], radius: 1.5}
      - {center: [32.684, 18.275], radius: 1.5}
      - {center: [31.875, 19.463], radius: 1.5}
      - {center: [31.065, 20.651], radius: 1.5}
      - {center: [30.256, 21.84], radius: 1.5}
      - {center: [29.447, 23.028], radius: 1.5}
      - {center: [28.638, 24.216], radius: 1.5}
      - {center: [27.828, 25.404], radius: 1.5}
      - {center: [27.019, 26.592], radius: 1.5}
      - {center: [26.21, 27.78], radius: 1.5}
      - {center: [25.401, 28.968], radius: 1.5}
      - {center: [24.592, 30.156], radius: 1.5}
      - {center: [23.782, 31.344], radius: 1.5}
      - {center: [22.973, 32.532], radius: 1.5}
      - {center: [22.164, 33.72], radius: 1.5}
      - {center: [21.355, 34.909], radius: 1.5}
      - {center: [20.545, 36.097], radius: 1.5}
    oracle: {waypoints: [[10.583, 15.397], [34.125, 12.125], [36.75, 13.25], [41.875, 21.875], [43.125, 26.125], [42.875, 27.875], [41.0, 30.375], [38.75, 31.25], [31.978, 29.97]], planned_length: 55.2858, driven_length: 54.6789, optimal_time: 18.2263, step_limit: 110, oracle_steps: 62, min_clearance: 3.4777, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.2611, average_visibility: 6.7332, dispersion: 1.722, characteristic_dimension: 10.208, tortuosity: 2.1357, trap_depth: 6.9202, score: 0.4664}
  - name: bay-medium-034
    dim: 2
    family: bay
    tier: medium
    step_limit: 108
    start: {position: [40.129, 17.827], heading: 3.085}
    target: {center: [18.339, 26.847], radius: 2.0}
    obstacles:
      - {center: [26.369, 30.558], radius: 1.5}
      - {center: [24.983, 31.132], radius: 1.5}
      - {center: [23.597, 31.705], radius: 1.5}
      - {center: [22.211, 32.279], radius: 1.5}
      - {center: [20.825, 32.853], radius: 1.5}
      - {center: [19.439, 33.427], radius: 1.5}
      - {center: [18.053, 34.0], radius: 1.5}
      - {center: [21.396, 18.546], radius: 1.5}
      - {center: [20.01, 19.12], radius: 1.5}
      - {center: [18.625, 19.694], radius: 1.5}
      - {center: [17.239, 20.268], radius: 1.5}
      - {center: [15.853, 20.841], radius: 1.5}
      - {center: [14.467, 21.415], radius: 1.5}
      - {center: [13.081, 21.989], radius: 1.5}
      - {center: [28.281, 35.178], radius: 1.5}
      - {center: [27.731, 33.849], radius: 1.5}
      - {center: [27.181, 32.521], radius: 1.5}
      - {center: [26.632, 31.193], radius: 1.5}
      - {center: [26.082, 29.865], radius: 1.5}
      - {center: [25.532, 28.537], radius: 1.5}
      - {center: [24.982, 27.209], radius: 1.5}
      - {center: [24.432, 25.88], radius: 1.5}
      - {center: [23.883, 24.552], radius: 1.5}
      - {center: [23.333, 23.224], radius: 1.5}
      - {center: [22.783, 21.896], radius: 1.5}
      - {center: [22.233, 20.568], radius: 1.5}
      - {center: [21.683, 19.239], radius: 1.5}
      - {center: [21.133, 17.911], radius: 1.5}
      - {center: [20.584, 16.583], radius: 1.5}
      - {center: [20.034, 15.255], radius: 1.5}
      - {center: [19.484, 13.927], radius: 1.5}
    oracle: {waypoints: [[40.129, 17.827], [20.375, 9.0], [18.0, 9.125], [16.375, 10.0], [15.25, 11.25], [8.625, 19.625], [8.125, 22.75], [9.25, 25.25], [12.875, 27.0], [18.339, 26.847]], planned_length: 53.6183, driven_length: 53.5392, optimal_time: 17.8464, step_limit: 108, oracle_steps: 61, min_clearance: 3.3031, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.1023, average_visibility: 6.7175, dispersion: 1.7593, characteristic_dimension: 10.0, tortuosity: 2.2736, trap_depth: 6.3103, score: 0.4657}
  - name: bay-medium-035
    dim: 2
    family: bay
    tier: medium
    step_limit: 110
    start: {position: [40.336, 17.565], heading: 2.908}
    target: {center: [17.561, 30.018], radius: 2.0}
    obstacles:
      - {center: [25.944, 32.842], radius: 1.5}
      - {center: [24.628, 33.562], radius: 1.5}
      - {center: [23.311, 34.282], radius: 1.5}
      - {center: [21.995, 35.001], radius: 1.5}
      - {center: [20.679, 35.721], radius: 1.5}
      - {center: [19.363, 36.441], radius: 1.5}
      - {center: [18.047, 37.16], radius: 1.5}
      - {center: [19.707, 21.436], radius: 1.5}
      - {center: [18.391, 22.156], radius: 1.5}
      - {center: [17.075, 22.876], radius: 1.5}
      - {center: [15.758, 23.595], radius: 1.5}
      - {center: [14.442, 24.315], radius: 1.5}
      - {center: [13.126, 25.034], radius: 1.5}
      - {center: [11.81, 25.754], radius: 1.5}
      - {center: [28.342, 37.229], radius: 1.5}
      - {center: [27.653, 35.968], radius: 1.5}
      - {center: [26.963, 34.707], radius: 1.5}
      - {center: [26.273, 33.446], radius: 1.5}
      - {center: [25.584, 32.184], radius: 1.5}
      - {center: [24.894, 30.923], radius: 1.5}
      - {center: [24.204, 29.662], radius: 1.5}
      - {center: [23.515, 28.401], radius: 1.5}
      - {center: [22.825, 27.139], radius: 1.5}
      - {center: [22.136, 25.878], radius: 1.5}
      - {center: [21.446, 24.617], radius: 1.5}
      - {center: [20.756, 23.356], radius: 1.5}
      - {center: [20.067, 22.094], radius: 1.5}
      - {center: [19.377, 20.833], radius: 1.5}
      - {center: [18.687, 19.572], radius: 1.5}
      - {center: [17.998, 18.311], radius: 1.5}
      - {center: [17.308, 17.049], radius: 1.5}
    oracle: {waypoints: [[40.336, 17.565], [32.625, 39.875], [30.75, 41.625], [28.125, 42.25], [17.375, 42.125], [15.0, 41.125], [13.375, 39.0], [13.125, 36.25], [17.561, 30.018]], planned_length: 55.2819, driven_length: 54.9267, optimal_time: 18.3089, step_limit: 110, oracle_steps: 64, min_clearance: 3.2159, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.038, average_visibility: 6.7259, dispersion: 1.6592, characteristic_dimension: 10.081, tortuosity: 2.1297, trap_depth: 5.8162, score: 0.4474}
  - name: bay-medium-036
    dim: 2
    family: bay
    tier: medium
    step_limit: 107
    start: {position: [12.654, 35.621], heading: -0.584}
    target: {center: [30.49, 20.455], radius: 2.0}
    obstacles:
      - {center: [21.708, 19.39], radius: 1.5}
      - {center: [22.851, 18.418], radius: 1.5}
      - {center: [23.994, 17.446], radius: 1.5}
      - {center: [25.136, 16.475], radius: 1.5}
      - {center: [26.279, 15.503], radius: 1.5}
      - {center: [27.422, 14.531], radius: 1.5}
      - {center: [28.565, 13.56], radius: 1.5}
      - {center: [30.129, 29.294], radius: 1.5}
      - {center: [31.272, 28.322], radius: 1.5}
      - {center: [32.415, 27.35], radius: 1.5}
      - {center: [33.558, 26.379], radius: 1.5}
      - {center: [34.7, 25.407], radius: 1.5}
      - {center: [35.843, 24.435], radius: 1.5}
      - {center: [36.986, 23.464], radius: 1.5}
      - {center: [18.469, 15.581], radius: 1.5}
      - {center: [19.4, 16.676], radius: 1.5}
      - {center: [20.332, 17.771], radius: 1.5}
      - {center: [21.263, 18.866], radius: 1.5}
      - {center: [22.194, 19.961], radius: 1.5}
      - {center: [23.125, 21.056], radius: 1.5}
      - {center: [24.056, 22.151], radius: 1.5}
      - {center: [24.988, 23.247], radius: 1.5}
      - {center: [25.919, 24.342], radius: 1.5}
      - {center: [26.85, 25.437], radius: 1.5}
      - {center: [27.781, 26.532], radius: 1.5}
      - {center: [28.712, 27.627], radius: 1.5}
      - {center: [29.643, 28.722], radius: 1.5}
      - {center: [30.575, 29.817], radius: 1.5}
      - {center: [31.506, 30.912], radius: 1.5}
      - {center: [32.437, 32.008], radius: 1.5}
      - {center: [33.368, 33.103], radius: 1.5}
    oracle: {waypoints: [[12.654, 35.621], [33.375, 38.125], [34.875, 37.875], [37.0, 36.625], [41.125, 27.875], [41.875, 22.375], [40.75, 20.125], [39.5, 19.125], [37.125, 18.375], [30.49, 20.455]], planned_length: 53.6427, driven_length: 53.0656, optimal_time: 17.6885, step_limit: 107, oracle_steps: 61, min_clearance: 3.5794, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.1977, average_visibility: 6.7257, dispersion: 1.75, characteristic_dimension: 10.1134, tortuosity: 2.2912, trap_depth: 7.146, score: 0.4777}
  - name: bay-medium-037
    dim: 2
    family: bay
    tier: medium
    step_limit: 106
    start: {position: [29.013, 40.363], heading: -2.117}
    target: {center: [21.317, 18.714], radius: 2.0}
    obstacles:
      - {center: [17.203, 26.545], radius: 1.5}
      - {center: [16.7, 25.131], radius: 1.5}
      - {center: [16.198, 23.718], radius: 1.5}
      - {center: [15.695, 22.305], radius: 1.5}
      - {center: [15.193, 20.891], radius: 1.5}
      - {center: [14.69, 19.478], radius: 1.5}
      - {center: [14.188, 18.065], radius: 1.5}
      - {center: [29.452, 22.19], radius: 1.5}
      - {center: [28.949, 20.777], radius: 1.5}
      - {center: [28.447, 19.364], radius: 1.5}
      - {center: [27.944, 17.95], radius: 1.5}
      - {center: [27.442, 16.537], radius: 1.5}
      - {center: [26.939, 15.123], radius: 1.5}
      - {center: [26.437, 13.71], radius: 1.5}
      - {center: [12.491, 28.219], radius: 1.5}
      - {center: [13.846, 27.738], radius: 1.5}
      - {center: [15.2, 27.256], radius: 1.5}
      - {center: [16.555, 26.775], radius: 1.5}
      - {center: [17.909, 26.293], radius: 1.5}
      - {center: [19.264, 25.812], radius: 1.5}
      - {center: [20.618, 25.33], radius: 1.5}
      - {center: [21.973, 24.849], radius: 1.5}
      - {center: [23.327, 24.367], radius: 1.5}
      - {center: [24.682, 23.886], radius: 1.5}
      - {center: [26.036, 23.404], radius: 1.5}
      - {center: [27.391, 22.923], radius: 1.5}
      - {center: [28.745, 22.441], radius: 1.5}
      - {center: [30.099, 21.96], radius: 1.5}
      - {center: [31.454, 21.478], radius: 1.5}
      - {center: [32.808, 20.997], radius: 1.5}
      - {center: [34.163, 20.515], radius: 1.5}
    oracle: {waypoints: [[29.013, 40.363], [39.0, 21.875], [39.125, 19.875], [38.0, 17.25], [28.5, 9.125], [25.75, 8.75], [23.875, 9.375], [21.375, 12.875], [21.317, 18.714]], planned_length: 53.2658, driven_length: 52.7511, optimal_time: 17.5837, step_limit: 106, oracle_steps: 62, min_clearance: 3.2383, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.1058, average_visibility: 6.7113, dispersion: 1.786, characteristic_dimension: 10.0574, tortuosity: 2.3183, trap_depth: 6.3984, score: 0.4689}
  - name: bay-medium-038
    dim: 2
    family: bay
    tier: medium
    step_limit: 110
    start: {position: [40.155, 31.75], heading: -2.801}
    target: {center: [17.964, 21.139], radius: 2.0}
    obstacles:
      - {center: [20.573, 29.591], radius: 1.5}
      - {center: [19.22, 28.944], radius: 1.5}
      - {center: [17.867, 28.297], radius: 1.5}
      - {center: [16.513, 27.65], radius: 1.5}
      - {center: [15.16, 27.003], radius: 1.5}
      - {center: [13.807, 26.356], radius: 1.5}
      - {center: [12.454, 25.709], radius: 1.5}
      - {center: [26.181, 17.863], radius: 1.5}
      - {center: [24.828, 17.216], radius: 1.5}
      - {center: [23.475, 16.569], radius: 1.5}
      - {center: [22.122, 15.922], radius: 1.5}
      - {center: [20.768, 15.275], radius: 1.5}
      - {center: [19.415, 14.628], radius: 1.5}
      - {center: [18.062, 13.981], radius: 1.5}
      - {center: [18.416, 34.102], radius: 1.5}
      - {center: [19.036, 32.805], radius: 1.5}
      - {center: [19.656, 31.508], radius: 1.5}
      - {center: [20.277, 30.211], radius: 1.5}
      - {center: [20.897, 28.915], radius: 1.5}
      - {center: [21.517, 27.618], radius: 1.5}
      - {center: [22.137, 26.321], radius: 1.5}
      - {center: [22.757, 25.024], radius: 1.5}
      - {center: [23.377, 23.727], radius: 1.5}
      - {center: [23.997, 22.43], radius: 1.5}
      - {center: [24.618, 21.133], radius: 1.5}
      - {center: [25.238, 19.837], radius: 1.5}
      - {center: [25.858, 18.54], radius: 1.5}
      - {center: [26.478, 17.243], radius: 1.5}
      - {center: [27.098, 15.946], radius: 1.5}
      - {center: [27.718, 14.649], radius: 1.5}
      - {center: [28.338, 13.352], radius: 1.5}
    oracle: {waypoints: [[40.155, 31.75], [19.5, 39.0], [16.875, 38.875], [14.625, 37.375], [7.875, 27.75], [7.5, 25.0], [8.25, 23.0], [11.125, 20.875], [17.964, 21.139]], planned_length: 54.3092, driven_length: 54.5156, optimal_time: 18.1719, step_limit: 110, oracle_steps: 62, min_clearance: 3.3057, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.1779, average_visibility: 6.7222, dispersion: 1.7352, characteristic_dimension: 10.0625, tortuosity: 2.2079, trap_depth: 6.1343, score: 0.4555}
  - name: bay-medium-039
    dim: 2
    family: bay
    tier: medium
    step_limit: 108
    start: {position: [19.43, 40.771], heading: -1.031}
    target: {center: [29.226, 17.523], radius: 2.0}
    obstacles:
      - {center: [20.906, 20.528], radius: 1.5}
      - {center: [21.488, 19.146], radius: 1.5}
      - {center: [22.071, 17.763], radius: 1.5}
      - {center: [22.653, 16.381], radius: 1.5}
      - {center: [23.236, 14.999], radius: 1.5}
      - {center: [23.818, 13.616], radius: 1.5}
      - {center: [24.401, 12.234], radius: 1.5}
      - {center: [32.886, 25.576], radius: 1.5}
      - {center: [33.468, 24.194], radius: 1.5}
      - {center: [34.051, 22.811], radius: 1.5}
      - {center: [34.633, 21.429], radius: 1.5}
      - {center: [35.216, 20.047], radius: 1.5}
      - {center: [35.798, 18.664], radius: 1.5}
      - {center: [36.381, 17.282], radius: 1.5}
      - {center: [16.298, 18.586], radius: 1.5}
      - {center: [17.623, 19.145], radius: 1.5}
      - {center: [18.948, 19.703], radius: 1.5}
      - {center: [20.272, 20.261], radius: 1.5}
      - {center: [21.597, 20.819], radius: 1.5}
      - {center: [22.922, 21.377], radius: 1.5}
      - {center: [24.247, 21.936], radius: 1.5}
      - {center: [25.571, 22.494], radius: 1.5}
      - {center: [26.896, 23.052], radius: 1.5}
      - {center: [28.221, 23.61], radius: 1.5}
      - {center: [29.545, 24.168], radius: 1.5}
      - {center: [30.87, 24.726], radius: 1.5}
      - {center: [32.195, 25.285], radius: 1.5}
      - {center: [33.519, 25.843], radius: 1.5}
      - {center: [34.844, 26.401], radius: 1.5}
      - {center: [36.169, 26.959], radius: 1.5}
      - {center: [37.494, 27.517], radius: 1.5}
    oracle: {waypoints: [[19.43, 40.771], [11.25, 18.875], [11.875, 16.25], [20.375, 8.625], [25.125, 7.25], [27.25, 8.125], [29.375, 11.625], [29.226, 17.523]], planned_length: 54.7289, driven_length: 53.7743, optimal_time: 17.9248, step_limit: 108, oracle_steps: 63, min_clearance: 3.3616, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.0679, average_visibility: 6.7248, dispersion: 1.7182, characteristic_dimension: 10.0009, tortuosity: 2.1694, trap_depth: 6.5381, score: 0.4676}
  - name: bay-medium-040
    dim: 2
    family: bay
    tier: medium
    step_limit: 108
    start: {position: [16.352, 38.723], heading: -0.571}
    target: {center: [28.248, 18.944], radius: 2.0}
    obstacles:
      - {center: [19.586, 20.735], radius: 1.5}
      - {center: [20.359, 19.45], radius: 1.5}
      - {center: [21.132, 18.164], radius: 1.5}
      - {center: [21.905, 16.879], radius: 1.5}
      - {center: [22.678, 15.594], radius: 1.5}
      - {center: [23.451, 14.308], radius: 1.5}
      - {center: [24.224, 13.023], radius: 1.5}
      - {center: [30.726, 27.435], radius: 1.5}
      - {center: [31.499, 26.15], radius: 1.5}
      - {center: [32.272, 24.865], radius: 1.5}
      - {center: [33.045, 23.579], radius: 1.5}
      - {center: [33.818, 22.294], radius: 1.5}
      - {center: [34.591, 21.008], radius: 1.5}
      - {center: [35.364, 19.723], radius: 1.5}
      - {center: [15.301, 18.158], radius: 1.5}
      - {center: [16.533, 18.899], radius: 1.5}
      - {center: [17.765, 19.64], radius: 1.5}
      - {center: [18.996, 20.381], radius: 1.5}
      - {center: [20.228, 21.122], radius: 1.5}
      - {center: [21.46, 21.863], radius: 1.5}
      - {center: [22.692, 22.604], radius: 1.5}
      - {center: [23.924, 23.344], radius: 1.5}
      - {center: [25.156, 24.085], radius: 1.5}
      - {center: [26.388, 24.826], radius: 1.5}
      - {center: [27.619, 25.567], radius: 1.5}
      - {center: [28.851, 26.308], radius: 1.5}
      - {center: [30.083, 27.049], radius: 1.5}
      - {center: [31.315, 27.79], radius: 1.5}
      - {center: [32.547, 28.531], radius: 1.5}
      - {center: [33.779, 29.272], radius: 1.5}
      - {center: [35.011, 30.012], radius: 1.5}
    oracle: {waypoints: [[16.352, 38.723], [37.5, 34.375], [39.375, 32.5], [40.0, 30.375], [40.375, 19.375], [39.875, 17.5], [38.25, 15.625], [36.0, 14.75], [33.375, 15.125], [28.248, 18.944]], planned_length: 53.3439, driven_length: 53.5058, optimal_time: 17.8353, step_limit: 108, oracle_steps: 61, min_clearance: 3.343, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.2757, average_visibility: 6.7134, dispersion: 1.7767, characteristic_dimension: 10.1164, tortuosity: 2.3112, trap_depth: 6.5131, score: 0.4652}
  - name: bay-medium-041
    dim: 2
    family: bay
    tier: medium
    step_limit: 107
    start: {position: [23.186, 41.305], heading: -1.035}
    target: {center: [29.327, 19.056], radius: 2.0}
    obstacles:
      - {center: [21.465, 23.111], radius: 1.5}
      - {center: [21.864, 21.665], radius: 1.5}
      - {center: [22.263, 20.219], radius: 1.5}
      - {center: [22.662, 18.773], radius: 1.5}
      - {center: [23.061, 17.327], radius: 1.5}
      - {center: [23.46, 15.881], radius: 1.5}
      - {center: [23.859, 14.435], radius: 1.5}
      - {center: [33.996, 26.57], radius: 1.5}
      - {center: [34.395, 25.124], radius: 1.5}
      - {center: [34.794, 23.678], radius: 1.5}
      - {center: [35.193, 22.232], radius: 1.5}
      - {center: [35.592, 20.786], radius: 1.5}
      - {center: [35.992, 19.34], radius: 1.5}
      - {center: [36.391, 17.894], radius: 1.5}
      - {center: [16.645, 21.78], radius: 1.5}
      - {center: [18.031, 22.163], radius: 1.5}
      - {center: [19.416, 22.545], radius: 1.5}
      - {center: [20.802, 22.928], radius: 1.5}
      - {center: [22.188, 23.31], radius: 1.5}
      - {center: [23.573, 23.693], radius: 1.5}
      - {center: [24.959, 24.075], radius: 1.5}
      - {center: [26.345, 24.458], radius: 1.5}
      - {center: [27.73, 24.84], radius: 1.5}
      - {center: [29.116, 25.223], radius: 1.5}
      - {center: [30.502, 25.605], radius: 1.5}
      - {center: [31.887, 25.988], radius: 1.5}
      - {center: [33.273, 26.37], radius: 1.5}
      - {center: [34.659, 26.753], radius: 1.5}
      - {center: [36.044, 27.135], radius: 1.5}
      - {center: [37.43, 27.517], radius: 1.5}
      - {center: [38.816, 27.9], radius: 1.5}
    oracle: {waypoints: [[23.186, 41.305], [11.75, 22.875], [11.875, 20.25], [12.625, 18.75], [21.25, 10.125], [23.0, 9.5], [25.25, 9.625], [27.25, 10.75], [29.375, 15.375], [29.327, 19.056]], planned_length: 53.37, driven_length: 53.2156, optimal_time: 17.7385, step_limit: 107, oracle_steps: 63, min_clearance: 3.3169, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.121, average_visibility: 6.7104, dispersion: 1.7767, characteristic_dimension: 10.0892, tortuosity: 2.3123, trap_depth: 6.7326, score: 0.4756}
  - name: bay-medium-042
    dim: 2
    family: bay
    tier: medium
    step_limit: 106
    start: {position: [22.48, 7.794], heading: 1.435}
    target: {center: [19.302, 30.901], radius: 2.0}
    obstacles:
      - {center: [26.559, 25.843], radius: 1.5}
      - {center: [26.354, 27.329], radius: 1.5}
      - {center: [26.15, 28.815], radius: 1.5}
      - {center: [25.946, 30.301], radius: 1.5}
      - {center: [25.741, 31.787], radius: 1.5}
      - {center: [25.537, 33.273], radius: 1.5}
      - {center: [25.332, 34.759], radius: 1.5}
      - {center: [13.68, 24.071], radius: 1.5}
      - {center: [13.476, 25.557], radius: 1.5}
      - {center: [13.271, 27.043], radius: 1.5}
      - {center: [13.067, 28.529], radius: 1.5}
      - {center: [12.863, 30.015], radius: 1.5}
      - {center: [12.658, 31.501], radius: 1.5}
      - {center: [12.454, 32.987], radius: 1.5}
      - {center: [31.512, 26.524], radius: 1.5}
      - {center: [30.088, 26.328], radius: 1.5}
      - {center: [28.664, 26.132], radius: 1.5}
      - {center: [27.24, 25.936], radius: 1.5}
      - {center: [25.816, 25.741], radius: 1.5}
      - {center: [24.392, 25.545], radius: 1.5}
      - {center: [22.968, 25.349], radius: 1.5}
      - {center: [21.544, 25.153], radius: 1.5}
      - {center: [20.12, 24.957], radius: 1.5}
      - {center: [18.695, 24.761], radius: 1.5}
      - {center: [17.271, 24.565], radius: 1.5}
      - {center: [15.847, 24.369], radius: 1.5}
      - {center: [14.423, 24.173], radius: 1.5}
      - {center: [12.999, 23.978], radius: 1.5}
      - {center: [11.575, 23.782], radius: 1.5}
      - {center: [10.151, 23.586], radius: 1.5}
      - {center: [8.727, 23.39], radius: 1.5}
    oracle: {waypoints: [[22.48, 7.794], [36.125, 24.5], [36.375, 27.75], [35.625, 29.375], [29.125, 38.0], [28.0, 39.0], [25.0, 39.75], [23.375, 39.375], [20.375, 35.875], [19.302, 30.901]], planned_length: 53.3831, driven_length: 52.7728, optimal_time: 17.5909, step_limit: 106, oracle_steps: 61, min_clearance: 3.1972, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.9899, average_visibility: 6.7151, dispersion: 1.786, characteristic_dimension: 9.9992, tortuosity: 2.2887, trap_depth: 7.0827, score: 0.4866}
  - name: bay-medium-043
    dim: 2
    family: bay
    tier: medium
    step_limit: 105
    start: {position: [11.508, 33.703], heading: -0.894}
    target: {center: [31.317, 23.744], radius: 2.0}
    obstacles:
      - {center: [23.037, 20.631], radius: 1.5}
      - {center: [24.377, 19.958], radius: 1.5}
      - {center: [25.717, 19.284], radius: 1.5}
      - {center: [27.058, 18.61], radius: 1.5}
      - {center: [28.398, 17.936], radius: 1.5}
      - {center: [29.738, 17.263], radius: 1.5}
      - {center: [31.078, 16.589], radius: 1.5}
      - {center: [28.876, 32.246], radius: 1.5}
      - {center: [30.217, 31.572], radius: 1.5}
      - {center: [31.557, 30.899], radius: 1.5}
      - {center: [32.897, 30.225], radius: 1.5}
      - {center: [34.237, 29.551], radius: 1.5}
      - {center: [35.577, 28.877], radius: 1.5}
      - {center: [36.917, 28.204], radius: 1.5}
      - {center: [20.791, 16.164], radius: 1.5}
      - {center: [21.437, 17.449], radius: 1.5}
      - {center: [22.083, 18.733], radius: 1.5}
      - {center: [22.728, 20.017], radius: 1.5}
      - {center: [23.374, 21.302], radius: 1.5}
      - {center: [24.02, 22.586], radius: 1.5}
      - {center: [24.665, 23.87], radius: 1.5}
      - {center: [25.311, 25.154], radius: 1.5}
      - {center: [25.957, 26.439], radius: 1.5}
      - {center: [26.602, 27.723], radius: 1.5}
      - {center: [27.248, 29.007], radius: 1.5}
      - {center: [27.894, 30.292], radius: 1.5}
      - {center: [28.54, 31.576], radius: 1.5}
      - {center: [29.185, 32.86], radius: 1.5}
      - {center: [29.831, 34.145], radius: 1.5}
      - {center: [30.477, 35.429], radius: 1.5}
      - {center: [31.122, 36.713], radius: 1.5}
    oracle: {waypoints: [[11.508, 33.703], [16.375, 13.75], [18.0, 12.0], [19.75, 11.25], [32.75, 11.875], [34.5, 12.875], [35.625, 14.5], [36.125, 16.625], [35.625, 18.75], [31.317, 23.744]], planned_length: 52.7985, driven_length: 52.4068, optimal_time: 17.4689, step_limit: 105, oracle_steps: 60, min_clearance: 3.2766, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.289, average_visibility: 6.7027, dispersion: 1.7934, characteristic_dimension: 10.1196, tortuosity: 2.3814, trap_depth: 6.1759, score: 0.4594}
  - name: bay-medium-044
    dim: 2
    family: bay
    tier: medium
    step_limit: 108
    start: {position: [16.262, 38.982], heading: -0.778}
    target: {center: [28.07, 18.787], radius: 2.0}
    obstacles:
      - {center: [19.43, 20.686], radius: 1.5}
      - {center: [20.187, 19.391], radius: 1.5}
      - {center: [20.944, 18.096], radius: 1.5}
      - {center: [21.701, 16.801], radius: 1.5}
      - {center: [22.458, 15.506], radius: 1.5}
      - {center: [23.215, 14.211], radius: 1.5}
      - {center: [23.972, 12.917], radius: 1.5}
      - {center: [30.653, 27.247], radius: 1.5}
      - {center: [31.41, 25.953], radius: 1.5}
      - {center: [32.167, 24.658], radius: 1.5}
      - {center: [32.924, 23.363], radius: 1.5}
      - {center: [33.681, 22.068], radius: 1.5}
      - {center: [34.438, 20.773], radius: 1.5}
      - {center: [35.195, 19.478], radius: 1.5}
      - {center: [15.114, 18.162], radius: 1.5}
      - {center: [16.354, 18.888], radius: 1.5}
      - {center: [17.595, 19.613], radius: 1.5}
      - {center: [18.836, 20.339], radius: 1.5}
      - {center: [20.077, 21.065], radius: 1.5}
      - {center: [21.318, 21.79], radius: 1.5}
      - {center: [22.559, 22.516], radius: 1.5}
      - {center: [23.8, 23.241], radius: 1.5}
      - {center: [25.041, 23.967], radius: 1.5}
      - {center: [26.282, 24.692], radius: 1.5}
      - {center: [27.523, 25.418], radius: 1.5}
      - {center: [28.764, 26.143], radius: 1.5}
      - {center: [30.005, 26.869], radius: 1.5}
      - {center: [31.246, 27.594], radius: 1.5}
      - {center: [32.487, 28.32], radius: 1.5}
      - {center: [33.728, 29.046], radius: 1.5}
      - {center: [34.969, 29.771], radius: 1.5}
    oracle: {waypoints: [[16.262, 38.982], [37.5, 34.125], [39.0, 32.75], [40.0, 30.125], [40.125, 18.625], [39.125, 16.375], [37.25, 14.875], [34.375, 14.5], [32.5, 15.25], [28.07, 18.787]], planned_length: 53.5818, driven_length: 53.8131, optimal_time: 17.9377, step_limit: 108, oracle_steps: 61, min_clearance: 3.3139, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.3098, average_visibility: 6.7174, dispersion: 1.7778, characteristic_dimension: 10.0984, tortuosity: 2.2904, trap_depth: 6.4426, score: 0.462}
  - name: bay-medium-045
    dim: 2
    family: bay
    tier: medium
    step_limit: 109
    start: {position: [6.687, 22.795], heading: -0.562}
    target: {center: [31.896, 19.305], radius: 2.0}
    obstacles:
      - {center: [25.061, 13.689], radius: 1.5}
      - {center: [26.547, 13.484], radius: 1.5}
      - {center: [28.033, 13.278], radius: 1.5}
      - {center: [29.519, 13.072], radius: 1.5}
      - {center: [31.004, 12.866], radius: 1.5}
      - {center: [32.49, 12.661], radius: 1.5}
      - {center: [33.976, 12.455], radius: 1.5}
      - {center: [26.844, 26.566], radius: 1.5}
      - {center: [28.33, 26.361], radius: 1.5}
      - {center: [29.816, 26.155], radius: 1.5}
      - {center: [31.301, 25.949], radius: 1.5}
      - {center: [32.787, 25.744], radius: 1.5}
      - {center: [34.273, 25.538], radius: 1.5}
      - {center: [35.759, 25.332], radius: 1.5}
      - {center: [24.375, 8.737], radius: 1.5}
      - {center: [24.573, 10.16], radius: 1.5}
      - {center: [24.77, 11.584], radius: 1.5}
      - {center: [24.967, 13.008], radius: 1.5}
      - {center: [25.164, 14.432], radius: 1.5}
      - {center: [25.361, 15.856], radius: 1.5}
      - {center: [25.558, 17.28], radius: 1.5}
      - {center: [25.755, 18.704], radius: 1.5}
      - {center: [25.952, 20.128], radius: 1.5}
      - {center: [26.15, 21.552], radius: 1.5}
      - {center: [26.347, 22.976], radius: 1.5}
      - {center: [26.544, 24.4], radius: 1.5}
      - {center: [26.741, 25.824], radius: 1.5}
      - {center: [26.938, 27.247], radius: 1.5}
      - {center: [27.135, 28.671], radius: 1.5}
      - {center: [27.332, 30.095], radius: 1.5}
      - {center: [27.53, 31.519], radius: 1.5}
    oracle: {waypoints: [[6.687, 22.795], [21.5, 4.625], [23.875, 3.75], [26.0, 4.0], [36.5, 8.125], [38.375, 10.0], [39.0, 12.625], [38.375, 14.875], [35.875, 17.125], [31.896, 19.305]], planned_length: 54.9806, driven_length: 54.2818, optimal_time: 18.0939, step_limit: 109, oracle_steps: 61, min_clearance: 3.3851, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.2415, average_visibility: 6.6235, dispersion: 2.2986, characteristic_dimension: 7.2371, tortuosity: 2.1604, trap_depth: 7.0874, score: 0.5294}
  - name: bay-medium-046
    dim: 2
    family: bay
    tier: medium
    step_limit: 110
    start: {position: [35.541, 11.638], heading: 2.419}
    target: {center: [20.206, 31.269], radius: 2.0}
    obstacles:
      - {center: [29.022, 30.542], radius: 1.5}
      - {center: [28.099, 31.724], radius: 1.5}
      - {center: [27.175, 32.906], radius: 1.5}
      - {center: [26.252, 34.089], radius: 1.5}
      - {center: [25.329, 35.271], radius: 1.5}
      - {center: [24.405, 36.453], radius: 1.5}
      - {center: [23.482, 37.635], radius: 1.5}
      - {center: [18.777, 22.54], radius: 1.5}
      - {center: [17.854, 23.722], radius: 1.5}
      - {center: [16.931, 24.904], radius: 1.5}
      - {center: [16.007, 26.086], radius: 1.5}
      - {center: [15.084, 27.268], radius: 1.5}
      - {center: [14.16, 28.45], radius: 1.5}
      - {center: [13.237, 29.632], radius: 1.5}
      - {center: [32.963, 33.62], radius: 1.5}
      - {center: [31.83, 32.735], radius: 1.5}
      - {center: [30.697, 31.85], radius: 1.5}
      - {center: [29.564, 30.966], radius: 1.5}
      - {center: [28.431, 30.081], radius: 1.5}
      - {center: [27.298, 29.196], radius: 1.5}
      - {center: [26.166, 28.311], radius: 1.5}
      - {center: [25.033, 27.426], radius: 1.5}
      - {center: [23.9, 26.541], radius: 1.5}
      - {center: [22.767, 25.656], radius: 1.5}
      - {center: [21.634, 24.771], radius: 1.5}
      - {center: [20.501, 23.886], radius: 1.5}
      - {center: [19.368, 23.001], radius: 1.5}
      - {center: [18.236, 22.116], radius: 1.5}
      - {center: [17.103, 21.231], radius: 1.5}
      - {center: [15.97, 20.346], radius: 1.5}
      - {center: [14.837, 19.462], radius: 1.5}
    oracle: {waypoints: [[35.541, 11.638], [37.875, 34.625], [37.25, 36.25], [35.375, 38.0], [24.75, 42.5], [23.125, 42.625], [21.0, 42.0], [19.375, 40.5], [18.5, 38.125], [20.206, 31.269]], planned_length: 54.6021, driven_length: 54.7619, optimal_time: 18.254, step_limit: 110, oracle_steps: 63, min_clearance: 3.3478, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.2173, average_visibility: 6.722, dispersion: 1.7091, characteristic_dimension: 10.0943, tortuosity: 2.1919, trap_depth: 6.9094, score: 0.4712}
  - name: bay-medium-047
    dim: 2
    family: bay
    tier: medium
    step_limit: 108
    start: {position: [40.203, 32.746], heading: -2.913}
    target: {center: [17.977, 22.547], radius: 2.0}
    obstacles:
      - {center: [20.719, 30.957], radius: 1.5}
      - {center: [19.356, 30.331], radius: 1.5}
      - {center: [17.993, 29.705], radius: 1.5}
      - {center: [16.629, 29.08], radius: 1.5}
      - {center: [15.266, 28.454], radius: 1.5}
      - {center: [13.903, 27.829], radius: 1.5}
      - {center: [12.539, 27.203], radius: 1.5}
      - {center: [26.141, 19.141], radius: 1.5}
      - {center: [24.778, 18.516], radius: 1.5}
      - {center: [23.415, 17.89], radius: 1.5}
      - {center: [22.051, 17.264], radius: 1.5}
      - {center: [20.688, 16.639], radius: 1.5}
      - {center: [19.325, 16.013], radius: 1.5}
      - {center: [17.961, 15.388], radius: 1.5}
      - {center: [18.634, 35.501], radius: 1.5}
      - {center: [19.233, 34.194], radius: 1.5}
      - {center: [19.833, 32.888], radius: 1.5}
      - {center: [20.432, 31.581], radius: 1.5}
      - {center: [21.032, 30.275], radius: 1.5}
      - {center: [21.632, 28.968], radius: 1.5}
      - {center: [22.231, 27.662], radius: 1.5}
      - {center: [22.831, 26.355], radius: 1.5}
      - {center: [23.43, 25.049], radius: 1.5}
      - {center: [24.03, 23.742], radius: 1.5}
      - {center: [24.629, 22.436], radius: 1.5}
      - {center: [25.229, 21.129], radius: 1.5}
      - {center: [25.828, 19.823], radius: 1.5}
      - {center: [26.428, 18.516], radius: 1.5}
      - {center: [27.027, 17.21], radius: 1.5}
      - {center: [27.627, 15.903], radius: 1.5}
      - {center: [28.227, 14.597], radius: 1.5}
    oracle: {waypoints: [[40.203, 32.746], [19.125, 40.5], [17.0, 40.25], [14.625, 38.5], [7.75, 28.75], [7.625, 26.25], [8.5, 24.25], [11.625, 22.25], [17.977, 22.547]], planned_length: 54.2342, driven_length: 53.8805, optimal_time: 17.9602, step_limit: 108, oracle_steps: 62, min_clearance: 3.1703, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.1645, average_visibility: 6.7188, dispersion: 1.7248, characteristic_dimension: 10.0305, tortuosity: 2.2178, trap_depth: 6.2233, score: 0.4587}
  - name: bay-medium-048
    dim: 2
    family: bay
    tier: medium
    step_limit: 110
    start: {position: [8.903, 16.471], heading: 0.771}
    target: {center: [32.434, 24.542], radius: 2.0}
    obstacles:
      - {center: [28.868, 16.447], radius: 1.5}
      - {center: [30.287, 16.934], radius: 1.5}
      - {center: [31.705, 17.42], radius: 1.5}
      - {center: [33.124, 17.907], radius: 1.5}
      - {center: [34.543, 18.394], radius: 1.5}
      - {center: [35.962, 18.88], radius: 1.5}
      - {center: [37.381, 19.367], radius: 1.5}
      - {center: [24.65, 28.744], radius: 1.5}
      - {center: [26.069, 29.231], radius: 1.5}
      - {center: [27.488, 29.717], radius: 1.5}
      - {center: [28.907, 30.204], radius: 1.5}
      - {center: [30.325, 30.691], radius: 1.5}
      - {center: [31.744, 31.177], radius: 1.5}
      - {center: [33.163, 31.664], radius: 1.5}
      - {center: [30.49, 11.718], radius: 1.5}
      - {center: [30.024, 13.077], radius: 1.5}
      - {center: [29.557, 14.437], radius: 1.5}
      - {center: [29.091, 15.797], radius: 1.5}
      - {center: [28.624, 17.157], radius: 1.5}
      - {center: [28.158, 18.516], radius: 1.5}
      - {center: [27.692, 19.876], radius: 1.5}
      - {center: [27.225, 21.236], radius: 1.5}
      - {center: [26.759, 22.595], radius: 1.5}
      - {center: [26.293, 23.955], radius: 1.5}
      - {center: [25.826, 25.315], radius: 1.5}
      - {center: [25.36, 26.675], radius: 1.5}
      - {center: [24.893, 28.034], radius: 1.5}
      - {center: [24.427, 29.394], radius: 1.5}
      - {center: [23.961, 30.754], radius: 1.5}
      - {center: [23.494, 32.114], radius: 1.5}
      - {center: [23.028, 33.473], radius: 1.5}
    oracle: {waypoints: [[8.903, 16.471], [19.25, 36.75], [20.625, 37.875], [23.125, 38.5], [35.5, 36.125], [37.625, 34.0], [38.125, 31.0], [37.25, 28.75], [32.434, 24.542]], planned_length: 54.5767, driven_length: 54.5935, optimal_time: 18.1978, step_limit: 110, oracle_steps: 62, min_clearance: 3.2755, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.2857, average_visibility: 6.7224, dispersion: 1.7273, characteristic_dimension: 10.0862, tortuosity: 2.1939, trap_depth: 6.4849, score: 0.4595}
  - name: bay-medium-049
    dim: 2
    family: bay
    tier: medium
    step_limit: 106
    start: {position: [28.713, 9.238], heading: 1.584}
    target: {center: [22.827, 31.262], radius: 2.0}
    obstacles:
      - {center: [30.656, 27.144], radius: 1.5}
      - {center: [30.269, 28.593], radius: 1.5}
      - {center: [29.881, 30.042], radius: 1.5}
      - {center: [29.494, 31.491], radius: 1.5}
      - {center: [29.107, 32.94], radius: 1.5}
      - {center: [28.72, 34.389], radius: 1.5}
      - {center: [28.333, 35.839], radius: 1.5}
      - {center: [18.097, 23.788], radius: 1.5}
      - {center: [17.709, 25.237], radius: 1.5}
      - {center: [17.322, 26.686], radius: 1.5}
      - {center: [16.935, 28.135], radius: 1.5}
      - {center: [16.548, 29.584], radius: 1.5}
      - {center: [16.16, 31.033], radius: 1.5}
      - {center: [15.773, 32.482], radius: 1.5}
      - {center: [35.486, 28.434], radius: 1.5}
      - {center: [34.098, 28.063], radius: 1.5}
      - {center: [32.709, 27.692], radius: 1.5}
      - {center: [31.32, 27.321], radius: 1.5}
      - {center: [29.931, 26.95], radius: 1.5}
      - {center: [28.543, 26.579], radius: 1.5}
      - {center: [27.154, 26.208], radius: 1.5}
      - {center: [25.765, 25.837], radius: 1.5}
      - {center: [24.376, 25.466], radius: 1.5}
      - {center: [22.988, 25.094], radius: 1.5}
      - {center: [21.599, 24.723], radius: 1.5}
      - {center: [20.21, 24.352], radius: 1.5}
      - {center: [18.821, 23.981], radius: 1.5}
      - {center: [17.432, 23.61], radius: 1.5}
      - {center: [16.044, 23.239], radius: 1.5}
      - {center: [14.655, 22.868], radius: 1.5}
      - {center: [13.266, 22.497], radius: 1.5}
    oracle: {waypoints: [[28.713, 9.238], [40.25, 26.875], [40.375, 29.5], [39.25, 31.75], [31.5, 39.75], [29.375, 40.75], [26.875, 40.625], [24.875, 39.5], [22.875, 35.375], [22.827, 31.262]], planned_length: 53.2011, driven_length: 52.7783, optimal_time: 17.5928, step_limit: 106, oracle_steps: 61, min_clearance: 3.3714, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.2095, average_visibility: 6.716, dispersion: 1.8037, characteristic_dimension: 10.0942, tortuosity: 2.3337, trap_depth: 6.6694, score: 0.4724}
