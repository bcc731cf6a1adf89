layouts:
  - name: crossing-easy-000
    dim: 2
    family: crossing
    tier: easy
    step_limit: 66
    start: {position: [34.911, 31.02], heading: -2.644}
    target: {center: [11.268, 6.02], radius: 2.0}
    obstacles:
      - {center: [26.327, 20.307], radius: 2.152, velocity: [-0.363, 0.344]}
      - {center: [13.819, 19.15], radius: 2.907, velocity: [0.363, -0.344]}
    oracle: {waypoints: [[34.911, 31.02], [11.268, 6.02]], planned_length: 34.4092, driven_length: 32.9819, optimal_time: 10.994, step_limit: 66, oracle_steps: 59, min_clearance: 2.0137, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 1.9694, average_visibility: 6.5982, dispersion: 1.8129, characteristic_dimension: 8.9849, tortuosity: 1.0, trap_depth: 0.0, score: 0.2758}
  - name: crossing-easy-001
    dim: 2
    family: crossing
    tier: easy
    step_limit: 60
    start: {position: [8.077, 34.728], heading: -0.841}
    target: {center: [23.823, 7.955], radius: 2.0}
    obstacles:
      - {center: [12.228, 24.329], radius: 2.735, velocity: [0.431, 0.253]}
      - {center: [12.869, 15.172], radius: 2.362, velocity: [0.431, 0.253]}
    oracle: {waypoints: [[8.077, 34.728], [23.823, 7.955]], planned_length: 31.0601, driven_length: 29.8847, optimal_time: 9.9616, step_limit: 60, oracle_steps: 52, min_clearance: 2.0711, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.0056, average_visibility: 6.5742, dispersion: 1.9683, characteristic_dimension: 9.037, tortuosity: 1.0, trap_depth: 0.0, score: 0.2777}
  - name: crossing-easy-002
    dim: 2
    family: crossing
    tier: easy
    step_limit: 62
    start: {position: [18.331, 7.946], heading: 1.647}
    target: {center: [12.515, 39.083], radius: 2.0}
    obstacles:
      - {center: [17.11, 19.994], radius: 2.869, velocity: [-0.492, -0.092]}
      - {center: [19.078, 27.087], radius: 2.12, velocity: [-0.492, -0.092]}
    oracle: {waypoints: [[18.331, 7.946], [12.515, 39.083]], planned_length: 31.6755, driven_length: 30.5038, optimal_time: 10.1679, step_limit: 62, oracle_steps: 46, min_clearance: 2.0565, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 1.9538, average_visibility: 6.5917, dispersion: 1.8281, characteristic_dimension: 8.9539, tortuosity: 1.0, trap_depth: 0.0, score: 0.2772}
  - name: crossing-easy-003
    dim: 2
    family: crossing
    tier: easy
    step_limit: 68
    start: {position: [12.83, 21.937], heading: 0.981}
    target: {center: [42.839, 41.123], radius: 2.0}
    obstacles:
      - {center: [26.32, 26.207], radius: 2.188, velocity: [-0.269, 0.421]}
      - {center: [33.791, 29.173], radius: 2.797, velocity: [-0.269, 0.421]}
    oracle: {waypoints: [[12.83, 21.937], [42.839, 41.123]], planned_length: 35.618, driven_length: 33.7782, optimal_time: 11.2594, step_limit: 68, oracle_steps: 53, min_clearance: 2.0722, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 1.9572, average_visibility: 6.6203, dispersion: 1.75, characteristic_dimension: 8.9813, tortuosity: 1.0, trap_depth: 0.0, score: 0.2744}
  - name: crossing-easy-004
    dim: 2
    family: crossing
    tier: easy
    step_limit: 61
    start: {position: [19.536, 35.305], heading: -0.685}
    target: {center: [33.46, 6.884], radius: 2.0}
    obstacles:
      - {center: [29.454, 23.847], radius: 2.171, velocity: [-0.449, -0.22]}
      - {center: [35.155, 17.445], radius: 2.326, velocity: [-0.449, -0.22]}
    oracle: {waypoints: [[19.536, 35.305], [33.46, 6.884]], planned_length: 31.6486, driven_length: 30.2487, optimal_time: 10.0829, step_limit: 61, oracle_steps: 50, min_clearance: 2.0626, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 1.9738, average_visibility: 6.6121, dispersion: 1.9375, characteristic_dimension: 8.9751, tortuosity: 1.0, trap_depth: 0.0, score: 0.278}
  - name: crossing-easy-005
    dim: 2
    family: crossing
    tier: easy
    step_limit: 64
    start: {position: [8.34, 44.402], heading: -0.726}
    target: {center: [33.716, 22.62], radius: 2.0}
    obstacles:
      - {center: [16.828, 36.646], radius: 2.379, velocity: [0.326, 0.379]}
      - {center: [20.409, 24.858], radius: 2.882, velocity: [0.326, 0.379]}
    oracle: {waypoints: [[8.34, 44.402], [33.716, 22.62]], planned_length: 33.4424, driven_length: 31.6114, optimal_time: 10.5371, step_limit: 64, oracle_steps: 58, min_clearance: 2.0355, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 1.9877, average_visibility: 6.5768, dispersion: 1.8963, characteristic_dimension: 9.0034, tortuosity: 1.0, trap_depth: 0.0, score: 0.2772}
  - name: crossing-easy-006
    dim: 2
    family: crossing
    tier: easy
    step_limit: 58
    start: {position: [13.23, 38.147], heading: -0.884}
    target: {center: [37.29, 20.036], radius: 2.0}
    obstacles:
      - {center: [23.567, 33.29], radius: 2.76, velocity: [-0.301, -0.399]}
      - {center: [34.544, 31.249], radius: 2.086, velocity: [-0.301, -0.399]}
    oracle: {waypoints: [[13.23, 38.147], [37.29, 20.036]], planned_length: 30.1146, driven_length: 28.6722, optimal_time: 9.5574, step_limit: 58, oracle_steps: 54, min_clearance: 2.0592, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 1.9789, average_visibility: 6.5585, dispersion: 2.0656, characteristic_dimension: 8.9789, tortuosity: 1.0, trap_depth: 0.0, score: 0.2818}
  - name: crossing-easy-007
    dim: 2
    family: crossing
    tier: easy
    step_limit: 65
    start: {position: [10.693, 29.982], heading: 0.253}
    target: {center: [44.434, 24.84], radius: 2.0}
    obstacles:
      - {center: [27.023, 31.514], radius: 2.571, velocity: [-0.075, -0.494]}
      - {center: [33.93, 19.453], radius: 2.248, velocity: [0.075, 0.494]}
    oracle: {waypoints: [[10.693, 29.982], [44.434, 24.84]], planned_length: 34.1306, driven_length: 32.281, optimal_time: 10.7603, step_limit: 65, oracle_steps: 53, min_clearance: 2.0537, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 1.991, average_visibility: 6.6172, dispersion: 1.913, characteristic_dimension: 8.4814, tortuosity: 1.0, trap_depth: 0.0, score: 0.2844}
  - name: crossing-easy-008
    dim: 2
    family: crossing
    tier: easy
    step_limit: 59
    start: {position: [43.453, 18.986], heading: 2.51}
    target: {center: [24.522, 43.574], radius: 2.0}
    obstacles:
      - {center: [37.667, 27.365], radius: 2.202, velocity: [-0.396, -0.305]}
      - {center: [24.059, 32.311], radius: 2.081, velocity: [0.396, 0.305]}
    oracle: {waypoints: [[43.453, 18.986], [24.522, 43.574]], planned_length: 31.0315, driven_length: 29.4535, optimal_time: 9.8178, step_limit: 59, oracle_steps: 53, min_clearance: 2.0359, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 1.9559, average_visibility: 6.6045, dispersion: 2.0, characteristic_dimension: 8.9585, tortuosity: 1.0, trap_depth: 0.0, score: 0.2803}
  - name: crossing-easy-009
    dim: 2
    family: crossing
    tier: easy
    step_limit: 68
    start: {position: [36.036, 12.774], heading: 1.933}
    target: {center: [14.165, 40.582], radius: 2.0}
    obstacles:
      - {center: [24.048, 22.507], radius: 2.947, velocity: [0.393, 0.309]}
      - {center: [16.953, 27.587], radius: 2.024, velocity: [0.393, 0.309]}
    oracle: {waypoints: [[36.036, 12.774], [14.165, 40.582]], planned_length: 35.3783, driven_length: 33.892, optimal_time: 11.2973, step_limit: 68, oracle_steps: 53, min_clearance: 2.0476, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 1.9716, average_visibility: 6.6392, dispersion: 1.7762, characteristic_dimension: 8.9769, tortuosity: 1.0, trap_depth: 0.0, score: 0.2741}
  - name: crossing-easy-010
    dim: 2
    family: crossing
    tier: easy
    step_limit: 86
    start: {position: [7.455, 44.054], heading: -0.264}
    target: {center: [39.617, 42.513], radius: 2.0}
    obstacles:
      - {center: [18.45, 38.233], radius: 2.738, velocity: [0.024, 0.499]}
      - {center: [29.055, 47.045], radius: 2.955, velocity: [-0.024, -0.499]}
    oracle: {waypoints: [[7.455, 44.054], [13.625, 34.25], [15.25, 32.875], [17.875, 32.0], [30.0, 31.875], [32.5, 33.0], [39.625, 42.375], [39.617, 42.513]], planned_length: 43.2602, driven_length: 42.6167, optimal_time: 14.2056, step_limit: 86, oracle_steps: 47, min_clearance: 3.2707, buffer: 1.0, swept: true}
    metrics: {closest_obstacle: 2.8415, average_visibility: 6.8487, dispersion: 1.3029, characteristic_dimension: 9.8704, tortuosity: 1.3435, trap_depth: 0.0, score: 0.2619}
  - name: crossing-easy-011
    dim: 2
    family: crossing
    tier: easy
    step_limit: 69
    start: {position: [38.278, 23.569], heading: 3.106}
    target: {center: [5.619, 37.756], radius: 2.0}
    obstacles:
      - {center: [24.049, 23.612], radius: 2.112, velocity: [0.199, 0.459]}
      - {center: [18.452, 38.963], radius: 2.821, velocity: [-0.199, -0.459]}
    oracle: {waypoints: [[38.278, 23.569], [5.619, 37.756]], planned_length: 35.6073, driven_length: 34.3311, optimal_time: 11.4437, step_limit: 69, oracle_steps: 61, min_clearance: 2.0788, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 1.9991, average_visibility: 6.719, dispersion: 1.7083, characteristic_dimension: 9.0086, tortuosity: 1.0, trap_depth: 0.0, score: 0.2694}
  - name: crossing-easy-012
    dim: 2
    family: crossing
    tier: easy
    step_limit: 67
    start: {position: [44.935, 24.675], heading: 2.943}
    target: {center: [11.823, 35.963], radius: 2.0}
    obstacles:
      - {center: [27.968, 25.249], radius: 2.116, velocity: [0.161, 0.473]}
      - {center: [26.427, 35.463], radius: 2.577, velocity: [-0.161, -0.473]}
    oracle: {waypoints: [[44.935, 24.675], [11.823, 35.963]], planned_length: 34.9832, driven_length: 33.0958, optimal_time: 11.0319, step_limit: 67, oracle_steps: 54, min_clearance: 2.1102, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.0161, average_visibility: 6.7103, dispersion: 1.8156, characteristic_dimension: 6.5455, tortuosity: 1.0, trap_depth: 0.0, score: 0.3087}
  - name: crossing-easy-013
    dim: 2
    family: crossing
    tier: easy
    step_limit: 61
    start: {position: [7.19, 25.051], heading: 0.577}
    target: {center: [38.289, 31.726], radius: 2.0}
    obstacles:
      - {center: [18.343, 25.342], radius: 2.693, velocity: [-0.105, 0.489]}
      - {center: [26.032, 32.124], radius: 2.12, velocity: [0.105, -0.489]}
    oracle: {waypoints: [[7.19, 25.051], [38.289, 31.726]], planned_length: 31.8073, driven_length: 30.008, optimal_time: 10.0027, step_limit: 61, oracle_steps: 47, min_clearance: 2.0913, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.0063, average_visibility: 6.6896, dispersion: 1.814, characteristic_dimension: 9.0313, tortuosity: 1.0, trap_depth: 0.0, score: 0.2718}
  - name: crossing-easy-014
    dim: 2
    family: crossing
    tier: easy
    step_limit: 66
    start: {position: [15.469, 8.714], heading: 1.404}
    target: {center: [20.404, 42.68], radius: 2.0}
    obstacles:
      - {center: [18.226, 18.497], radius: 2.049, velocity: [-0.495, 0.072]}
      - {center: [13.47, 31.928], radius: 2.001, velocity: [0.495, -0.072]}
    oracle: {waypoints: [[15.469, 8.714], [20.404, 42.68]], planned_length: 34.3226, driven_length: 32.7119, optimal_time: 10.904, step_limit: 66, oracle_steps: 48, min_clearance: 2.0559, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 1.9749, average_visibility: 6.6697, dispersion: 1.7122, characteristic_dimension: 8.9749, tortuosity: 1.0, trap_depth: 0.0, score: 0.2719}
  - name: crossing-easy-015
    dim: 2
    family: crossing
    tier: easy
    step_limit: 64
    start: {position: [36.177, 18.78], heading: 2.535}
    target: {center: [14.165, 44.198], radius: 2.0}
    obstacles:
      - {center: [29.566, 30.885], radius: 2.804, velocity: [-0.378, -0.327]}
      - {center: [25.953, 43.708], radius: 2.321, velocity: [-0.378, -0.327]}
    oracle: {waypoints: [[36.177, 18.78], [14.165, 44.198]], planned_length: 33.6244, driven_length: 31.8422, optimal_time: 10.6141, step_limit: 64, oracle_steps: 59, min_clearance: 2.0677, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 1.9674, average_visibility: 6.575, dispersion: 1.9412, characteristic_dimension: 8.9908, tortuosity: 1.0, trap_depth: 0.0, score: 0.279}
  - name: crossing-easy-016
    dim: 2
    family: crossing
    tier: easy
    step_limit: 62
    start: {position: [41.512, 37.225], heading: -1.64}
    target: {center: [26.706, 8.331], radius: 2.0}
    obstacles:
      - {center: [38.074, 26.396], radius: 2.757, velocity: [-0.445, 0.228]}
      - {center: [27.501, 20.177], radius: 2.551, velocity: [0.445, -0.228]}
    oracle: {waypoints: [[41.512, 37.225], [26.706, 8.331]], planned_length: 32.4666, driven_length: 30.5831, optimal_time: 10.1944, step_limit: 62, oracle_steps: 47, min_clearance: 2.078, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.0216, average_visibility: 6.5552, dispersion: 1.9542, characteristic_dimension: 9.0388, tortuosity: 1.0, trap_depth: 0.0, score: 0.2773}
  - name: crossing-easy-017
    dim: 2
    family: crossing
    tier: easy
    step_limit: 66
    start: {position: [41.632, 23.57], heading: -3.012}
    target: {center: [7.599, 18.48], radius: 2.0}
    obstacles:
      - {center: [30.64, 23.902], radius: 2.315, velocity: [0.074, -0.494]}
      - {center: [16.443, 15.066], radius: 2.165, velocity: [-0.074, 0.494]}
    oracle: {waypoints: [[41.632, 23.57], [7.599, 18.48]], planned_length: 34.4115, driven_length: 32.811, optimal_time: 10.937, step_limit: 66, oracle_steps: 48, min_clearance: 2.0817, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.016, average_visibility: 6.7113, dispersion: 1.6978, characteristic_dimension: 9.0162, tortuosity: 1.0, trap_depth: 0.0, score: 0.2688}
  - name: crossing-easy-018
    dim: 2
    family: crossing
    tier: easy
    step_limit: 67
    start: {position: [6.821, 11.724], heading: 0.957}
    target: {center: [28.598, 38.733], radius: 2.0}
    obstacles:
      - {center: [14.378, 19.34], radius: 2.725, velocity: [-0.389, 0.314]}
      - {center: [28.569, 27.099], radius: 2.517, velocity: [-0.389, 0.314]}
    oracle: {waypoints: [[6.821, 11.724], [28.598, 38.733]], planned_length: 34.6947, driven_length: 33.4104, optimal_time: 11.1368, step_limit: 67, oracle_steps: 56, min_clearance: 2.0631, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 1.9726, average_visibility: 6.5851, dispersion: 1.8571, characteristic_dimension: 8.9755, tortuosity: 1.0, trap_depth: 0.0, score: 0.277}
  - name: crossing-easy-019
    dim: 2
    family: crossing
    tier: easy
    step_limit: 63
    start: {position: [38.964, 40.099], heading: -2.343}
    target: {center: [30.674, 8.62], radius: 2.0}
    obstacles:
      - {center: [30.193, 29.103], radius: 2.576, velocity: [0.484, -0.127]}
      - {center: [38.564, 19.897], radius: 2.778, velocity: [-0.484, 0.127]}
    oracle: {waypoints: [[38.964, 40.099], [30.674, 8.62]], planned_length: 32.5523, driven_length: 31.1261, optimal_time: 10.3754, step_limit: 63, oracle_steps: 60, min_clearance: 2.0554, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 1.9797, average_visibility: 6.7141, dispersion: 1.7273, characteristic_dimension: 8.2961, tortuosity: 1.0, trap_depth: 0.0, score: 0.2813}
  - name: crossing-easy-020
    dim: 2
    family: crossing
    tier: easy
    step_limit: 63
    start: {position: [10.036, 29.679], heading: 0.226}
    target: {center: [41.635, 22.869], radius: 2.0}
    obstacles:
      - {center: [19.311, 26.774], radius: 2.635, velocity: [0.105, 0.489]}
      - {center: [35.551, 32.091], radius: 2.858, velocity: [-0.105, -0.489]}
    oracle: {waypoints: [[10.036, 29.679], [41.635, 22.869]], planned_length: 32.3245, driven_length: 31.3791, optimal_time: 10.4597, step_limit: 63, oracle_steps: 58, min_clearance: 2.0337, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 1.9264, average_visibility: 6.534, dispersion: 1.9389, characteristic_dimension: 8.9506, tortuosity: 1.0, trap_depth: 0.0, score: 0.2817}
  - name: crossing-easy-021
    dim: 2
    family: crossing
    tier: easy
    step_limit: 60
    start: {position: [13.796, 42.68], heading: -0.851}
    target: {center: [27.215, 14.894], radius: 2.0}
    obstacles:
      - {center: [25.018, 33.696], radius: 2.371, velocity: [-0.45, -0.217]}
      - {center: [17.729, 20.774], radius: 2.22, velocity: [0.45, 0.217]}
    oracle: {waypoints: [[13.796, 42.68], [27.215, 14.894]], planned_length: 30.8566, driven_length: 29.8316, optimal_time: 9.9439, step_limit: 60, oracle_steps: 60, min_clearance: 2.0867, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 1.9907, average_visibility: 6.7232, dispersion: 1.68, characteristic_dimension: 9.0378, tortuosity: 1.0, trap_depth: 0.0, score: 0.2686}
  - name: crossing-easy-022
    dim: 2
    family: crossing
    tier: easy
    step_limit: 64
    start: {position: [36.206, 7.582], heading: 1.48}
    target: {center: [26.651, 38.964], radius: 2.0}
    obstacles:
      - {center: [30.519, 20.078], radius: 2.744, velocity: [0.478, 0.146]}
      - {center: [25.573, 28.864], radius: 2.916, velocity: [0.478, 0.146]}
    oracle: {waypoints: [[36.206, 7.582], [26.651, 38.964]], planned_length: 32.8044, driven_length: 31.5204, optimal_time: 10.5068, step_limit: 64, oracle_steps: 45, min_clearance: 2.0928, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.0122, average_visibility: 6.5594, dispersion: 2.0, characteristic_dimension: 9.0409, tortuosity: 1.0, trap_depth: 0.0, score: 0.2784}
  - name: crossing-easy-023
    dim: 2
    family: crossing
    tier: easy
    step_limit: 59
    start: {position: [41.266, 14.126], heading: -2.897}
    target: {center: [11.32, 10.007], radius: 2.0}
    obstacles:
      - {center: [30.812, 14.662], radius: 2.386, velocity: [0.068, -0.495]}
      - {center: [23.008, 16.502], radius: 2.869, velocity: [0.068, -0.495]}
    oracle: {waypoints: [[41.266, 14.126], [11.32, 10.007]], planned_length: 30.228, driven_length: 29.1052, optimal_time: 9.7017, step_limit: 59, oracle_steps: 51, min_clearance: 2.0481, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 1.9548, average_visibility: 6.5429, dispersion: 2.0164, characteristic_dimension: 8.9837, tortuosity: 1.0, trap_depth: 0.0, score: 0.2818}
  - name: crossing-easy-024
    dim: 2
    family: crossing
    tier: easy
    step_limit: 63
    start: {position: [34.978, 41.448], heading: -2.115}
    target: {center: [30.858, 9.096], radius: 2.0}
    obstacles:
      - {center: [28.852, 31.901], radius: 2.568, velocity: [0.496, -0.063]}
      - {center: [36.534, 19.193], radius: 2.844, velocity: [-0.496, 0.063]}
    oracle: {waypoints: [[34.978, 41.448], [30.858, 9.096]], planned_length: 32.6133, driven_length: 31.3916, optimal_time: 10.4639, step_limit: 63, oracle_steps: 60, min_clearance: 2.0028, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 1.9585, average_visibility: 6.7467, dispersion: 1.5606, characteristic_dimension: 8.9739, tortuosity: 1.0, trap_depth: 0.0, score: 0.2675}
  - name: crossing-easy-025
    dim: 2
    family: crossing
    tier: easy
    step_limit: 61
    start: {position: [6.749, 14.016], heading: 1.065}
    target: {center: [21.255, 41.992], radius: 2.0}
    obstacles:
      - {center: [15.916, 25.256], radius: 2.73, velocity: [-0.444, 0.23]}
      - {center: [12.789, 35.556], radius: 2.857, velocity: [0.444, -0.23]}
    oracle: {waypoints: [[6.749, 14.016], [21.255, 41.992]], planned_length: 31.5132, driven_length: 30.2975, optimal_time: 10.0992, step_limit: 61, oracle_steps: 48, min_clearance: 2.1081, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.0156, average_visibility: 6.5467, dispersion: 2.0938, characteristic_dimension: 7.5531, tortuosity: 1.0, trap_depth: 0.0, score: 0.3031}
  - name: crossing-easy-026
    dim: 2
    family: crossing
    tier: easy
    step_limit: 69
    start: {position: [26.411, 40.991], heading: -1.629}
    target: {center: [12.265, 8.072], radius: 2.0}
    obstacles:
      - {center: [19.99, 29.66], radius: 2.066, velocity: [0.459, -0.197]}
      - {center: [8.536, 18.579], radius: 2.757, velocity: [0.459, -0.197]}
    oracle: {waypoints: [[26.411, 40.991], [12.265, 8.072]], planned_length: 35.8297, driven_length: 34.4627, optimal_time: 11.4876, step_limit: 69, oracle_steps: 57, min_clearance: 2.0378, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 1.9519, average_visibility: 6.6174, dispersion: 1.7793, characteristic_dimension: 8.9596, tortuosity: 1.0, trap_depth: 0.0, score: 0.2755}
  - name: crossing-easy-027
    dim: 2
    family: crossing
    tier: easy
    step_limit: 63
    start: {position: [37.031, 7.53], heading: 1.962}
    target: {center: [30.476, 40.182], radius: 2.0}
    obstacles:
      - {center: [36.353, 19.907], radius: 2.98, velocity: [-0.49, -0.098]}
      - {center: [38.329, 27.92], radius: 2.536, velocity: [-0.49, -0.098]}
    oracle: {waypoints: [[37.031, 7.53], [30.476, 40.182]], planned_length: 33.3035, driven_length: 31.4855, optimal_time: 10.4952, step_limit: 63, oracle_steps: 52, min_clearance: 2.079, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.0034, average_visibility: 6.568, dispersion: 1.837, characteristic_dimension: 9.0036, tortuosity: 1.0, trap_depth: 0.0, score: 0.2757}
  - name: crossing-easy-028
    dim: 2
    family: crossing
    tier: easy
    step_limit: 60
    start: {position: [10.847, 26.299], heading: 0.273}
    target: {center: [41.082, 35.143], radius: 2.0}
    obstacles:
      - {center: [23.147, 31.362], radius: 2.659, velocity: [0.14, -0.48]}
      - {center: [31.541, 25.169], radius: 2.374, velocity: [-0.14, 0.48]}
    oracle: {waypoints: [[10.847, 26.299], [41.082, 35.143]], planned_length: 31.5019, driven_length: 29.6972, optimal_time: 9.8991, step_limit: 60, oracle_steps: 56, min_clearance: 2.0402, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 1.9788, average_visibility: 6.6132, dispersion: 1.7656, characteristic_dimension: 8.9841, tortuosity: 1.0, trap_depth: 0.0, score: 0.2742}
  - name: crossing-easy-029
    dim: 2
    family: crossing
    tier: easy
    step_limit: 66
    start: {position: [13.075, 37.224], heading: -1.139}
    target: {center: [26.263, 5.955], radius: 2.0}
    obstacles:
      - {center: [14.583, 23.98], radius: 2.224, velocity: [0.461, 0.194]}
      - {center: [27.137, 17.719], radius: 2.505, velocity: [-0.461, -0.194]}
    oracle: {waypoints: [[13.075, 37.224], [26.263, 5.955]], planned_length: 33.9363, driven_length: 32.7997, optimal_time: 10.9332, step_limit: 66, oracle_steps: 53, min_clearance: 2.0973, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.0527, average_visibility: 6.6627, dispersion: 1.854, characteristic_dimension: 9.0596, tortuosity: 1.0, trap_depth: 0.0, score: 0.2714}
  - name: crossing-easy-030
    dim: 2
    family: crossing
    tier: easy
    step_limit: 61
    start: {position: [27.381, 13.816], heading: 1.608}
    target: {center: [18.656, 43.848], radius: 2.0}
    obstacles:
      - {center: [22.692, 26.63], radius: 2.518, velocity: [0.48, 0.139]}
      - {center: [18.044, 31.311], radius: 2.818, velocity: [0.48, 0.139]}
    oracle: {waypoints: [[27.381, 13.816], [18.656, 43.848]], planned_length: 31.2737, driven_length: 30.0464, optimal_time: 10.0155, step_limit: 61, oracle_steps: 47, min_clearance: 2.0499, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 1.9543, average_visibility: 6.5915, dispersion: 1.6063, characteristic_dimension: 8.9738, tortuosity: 1.0, trap_depth: 0.0, score: 0.2722}
  - name: crossing-easy-031
    dim: 2
    family: crossing
    tier: easy
    step_limit: 66
    start: {position: [31.9, 39.771], heading: -2.148}
    target: {center: [24.893, 7.023], radius: 2.0}
    obstacles:
      - {center: [30.788, 28.861], radius: 2.551, velocity: [-0.489, 0.105]}
      - {center: [18.33, 17.054], radius: 2.136, velocity: [0.489, -0.105]}
    oracle: {waypoints: [[31.9, 39.771], [24.893, 7.023]], planned_length: 33.4892, driven_length: 32.5088, optimal_time: 10.8363, step_limit: 66, oracle_steps: 59, min_clearance: 2.0859, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 1.9772, average_visibility: 6.6107, dispersion: 1.7778, characteristic_dimension: 8.9963, tortuosity: 1.0, trap_depth: 0.0, score: 0.2743}
  - name: crossing-easy-032
    dim: 2
    family: crossing
    tier: easy
    step_limit: 67
    start: {position: [42.598, 22.259], heading: 2.165}
    target: {center: [15.116, 43.471], radius: 2.0}
    obstacles:
      - {center: [29.534, 27.167], radius: 2.558, velocity: [0.306, 0.396]}
      - {center: [29.975, 40.162], radius: 2.826, velocity: [-0.306, -0.396]}
    oracle: {waypoints: [[42.598, 22.259], [15.116, 43.471]], planned_length: 34.7161, driven_length: 33.1938, optimal_time: 11.0646, step_limit: 67, oracle_steps: 58, min_clearance: 2.0334, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 1.9518, average_visibility: 6.5956, dispersion: 1.8714, characteristic_dimension: 7.6827, tortuosity: 1.0, trap_depth: 0.0, score: 0.2973}
  - name: crossing-easy-033
    dim: 2
    family: crossing
    tier: easy
    step_limit: 65
    start: {position: [16.75, 38.624], heading: -1.599}
    target: {center: [8.317, 5.805], radius: 2.0}
    obstacles:
      - {center: [15.024, 24.32], radius: 2.61, velocity: [-0.484, 0.124]}
      - {center: [5.062, 16.528], radius: 2.648, velocity: [0.484, -0.124]}
    oracle: {waypoints: [[16.75, 38.624], [8.317, 5.805]], planned_length: 33.8851, driven_length: 32.3535, optimal_time: 10.7845, step_limit: 65, oracle_steps: 51, min_clearance: 2.1063, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.0252, average_visibility: 6.6023, dispersion: 1.8978, characteristic_dimension: 9.0422, tortuosity: 1.0, trap_depth: 0.0, score: 0.2749}
  - name: crossing-easy-034
    dim: 2
    family: crossing
    tier: easy
    step_limit: 61
    start: {position: [41.601, 15.066], heading: 2.503}
    target: {center: [27.151, 42.971], radius: 2.0}
    obstacles:
      - {center: [35.917, 24.874], radius: 2.255, velocity: [0.444, 0.23]}
      - {center: [34.276, 37.35], radius: 2.746, velocity: [-0.444, -0.23]}
    oracle: {waypoints: [[41.601, 15.066], [27.151, 42.971]], planned_length: 31.4244, driven_length: 30.4491, optimal_time: 10.1497, step_limit: 61, oracle_steps: 42, min_clearance: 2.0581, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 1.9921, average_visibility: 6.5788, dispersion: 1.9685, characteristic_dimension: 9.0288, tortuosity: 1.0, trap_depth: 0.0, score: 0.2781}
  - name: crossing-easy-035
    dim: 2
    family: crossing
    tier: easy
    step_limit: 59
    start: {position: [34.807, 25.11], heading: 2.911}
    target: {center: [5.641, 33.97], radius: 2.0}
    obstacles:
      - {center: [23.437, 25.071], radius: 2.837, velocity: [0.145, 0.478]}
      - {center: [18.629, 35.241], radius: 2.616, velocity: [-0.145, -0.478]}
    oracle: {waypoints: [[34.807, 25.11], [5.641, 33.97]], planned_length: 30.482, driven_length: 29.1125, optimal_time: 9.7042, step_limit: 59, oracle_steps: 52, min_clearance: 2.0326, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 1.9465, average_visibility: 6.5445, dispersion: 2.1626, characteristic_dimension: 7.5336, tortuosity: 1.0, trap_depth: 0.0, score: 0.307}
  - name: crossing-easy-036
    dim: 2
    family: crossing
    tier: easy
    step_limit: 82
    start: {position: [17.481, 16.527], heading: 1.539}
    target: {center: [32.074, 43.749], radius: 2.0}
    obstacles:
      - {center: [27.149, 22.879], radius: 2.898, velocity: [-0.441, 0.236]}
      - {center: [22.338, 36.6], radius: 2.608, velocity: [0.441, -0.236]}
    oracle: {waypoints: [[17.481, 16.527], [29.375, 16.875], [31.5, 18.125], [32.875, 20.0], [33.625, 22.625], [35.375, 32.625], [35.125, 34.625], [32.074, 43.749]], planned_length: 41.2078, driven_length: 40.5684, optimal_time: 13.5228, step_limit: 82, oracle_steps: 46, min_clearance: 2.7186, buffer: 1.0, swept: true}
    metrics: {closest_obstacle: 2.3689, average_visibility: 6.8154, dispersion: 1.2892, characteristic_dimension: 9.3837, tortuosity: 1.3342, trap_depth: 0.0, score: 0.2833}
  - name: crossing-easy-037
    dim: 2
    family: crossing
    tier: easy
    step_limit: 67
    start: {position: [41.864, 17.907], heading: -2.926}
    target: {center: [7.174, 18.367], radius: 2.0}
    obstacles:
      - {center: [27.786, 20.567], radius: 2.055, velocity: [-0.007, -0.5]}
      - {center: [19.885, 14.893], radius: 2.705, velocity: [0.007, 0.5]}
    oracle: {waypoints: [[41.864, 17.907], [7.174, 18.367]], planned_length: 34.693, driven_length: 33.35, optimal_time: 11.1167, step_limit: 67, oracle_steps: 46, min_clearance: 2.0279, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 1.9693, average_visibility: 6.6478, dispersion: 1.8143, characteristic_dimension: 7.5853, tortuosity: 1.0, trap_depth: 0.0, score: 0.2958}
  - name: crossing-easy-038
    dim: 2
    family: crossing
    tier: easy
    step_limit: 61
    start: {position: [18.954, 42.32], heading: -1.169}
    target: {center: [22.889, 11.153], radius: 2.0}
    obstacles:
      - {center: [23.484, 28.355], radius: 2.812, velocity: [-0.496, -0.063]}
      - {center: [17.883, 23.77], radius: 2.426, velocity: [0.496, 0.063]}
    oracle: {waypoints: [[18.954, 42.32], [22.889, 11.153]], planned_length: 31.4144, driven_length: 30.3156, optimal_time: 10.1052, step_limit: 61, oracle_steps: 47, min_clearance: 2.079, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 1.9962, average_visibility: 6.5944, dispersion: 1.9055, characteristic_dimension: 5.6638, tortuosity: 1.0, trap_depth: 0.0, score: 0.3273}
  - name: crossing-easy-039
    dim: 2
    family: crossing
    tier: easy
    step_limit: 63
    start: {position: [5.285, 24.07], heading: -0.415}
    target: {center: [36.896, 14.823], radius: 2.0}
    obstacles:
      - {center: [17.775, 14.796], radius: 2.881, velocity: [0.14, 0.48]}
      - {center: [28.794, 23.475], radius: 2.956, velocity: [-0.14, -0.48]}
    oracle: {waypoints: [[5.285, 24.07], [36.896, 14.823]], planned_length: 32.9357, driven_length: 31.4059, optimal_time: 10.4686, step_limit: 63, oracle_steps: 59, min_clearance: 2.0432, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.0448, average_visibility: 6.6294, dispersion: 1.9549, characteristic_dimension: 8.2521, tortuosity: 1.0, trap_depth: 0.0, score: 0.2868}
  - name: crossing-easy-040
    dim: 2
    family: crossing
    tier: easy
    step_limit: 87
    start: {position: [11.99, 21.919], heading: 0.429}
    target: {center: [41.389, 41.798], radius: 2.0}
    obstacles:
      - {center: [18.843, 30.762], radius: 2.039, velocity: [0.28, -0.414]}
      - {center: [28.978, 46.101], radius: 2.989, velocity: [0.28, -0.414]}
    oracle: {waypoints: [[11.99, 21.919], [24.25, 17.625], [27.0, 18.5], [41.375, 34.125], [41.389, 41.798]], planned_length: 44.7807, driven_length: 43.4752, optimal_time: 14.4917, step_limit: 87, oracle_steps: 49, min_clearance: 3.1594, buffer: 1.0, swept: true}
    metrics: {closest_obstacle: 2.9779, average_visibility: 6.8978, dispersion: 0.7956, characteristic_dimension: 9.9828, tortuosity: 1.2618, trap_depth: 0.0, score: 0.2363}
  - name: crossing-easy-041
    dim: 2
    family: crossing
    tier: easy
    step_limit: 63
    start: {position: [44.764, 32.872], heading: -2.128}
    target: {center: [16.724, 15.318], radius: 2.0}
    obstacles:
      - {center: [37.498, 25.373], radius: 2.433, velocity: [-0.265, 0.424]}
      - {center: [25.01, 25.503], radius: 2.654, velocity: [0.265, -0.424]}
    oracle: {waypoints: [[44.764, 32.872], [16.724, 15.318]], planned_length: 33.0815, driven_length: 31.3566, optimal_time: 10.4522, step_limit: 63, oracle_steps: 50, min_clearance: 2.1143, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.0497, average_visibility: 6.6287, dispersion: 1.9851, characteristic_dimension: 9.068, tortuosity: 1.0, trap_depth: 0.0, score: 0.2749}
  - name: crossing-easy-042
    dim: 2
    family: crossing
    tier: easy
    step_limit: 65
    start: {position: [42.949, 23.137], heading: -2.658}
    target: {center: [9.369, 18.484], radius: 2.0}
    obstacles:
      - {center: [31.222, 26.648], radius: 2.942, velocity: [0.069, -0.495]}
      - {center: [20.894, 27.869], radius: 2.896, velocity: [0.069, -0.495]}
    oracle: {waypoints: [[42.949, 23.137], [9.369, 18.484]], planned_length: 33.9008, driven_length: 32.0332, optimal_time: 10.6777, step_limit: 65, oracle_steps: 62, min_clearance: 2.0339, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 1.9422, average_visibility: 6.5353, dispersion: 1.8978, characteristic_dimension: 8.9427, tortuosity: 1.0, trap_depth: 0.0, score: 0.2805}
  - name: crossing-easy-043
    dim: 2
    family: crossing
    tier: easy
    step_limit: 66
    start: {position: [27.082, 42.305], heading: -2.585}
    target: {center: [5.27, 16.331], radius: 2.0}
    obstacles:
      - {center: [19.041, 34.621], radius: 2.404, velocity: [0.383, -0.322]}
      - {center: [11.213, 29.034], radius: 2.026, velocity: [0.383, -0.322]}
    oracle: {waypoints: [[27.082, 42.305], [5.27, 16.331]], planned_length: 33.9177, driven_length: 32.736, optimal_time: 10.912, step_limit: 66, oracle_steps: 45, min_clearance: 2.0835, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.0184, average_visibility: 6.6432, dispersion: 2.0, characteristic_dimension: 9.0348, tortuosity: 1.0, trap_depth: 0.0, score: 0.2763}
  - name: crossing-easy-044
    dim: 2
    family: crossing
    tier: easy
    step_limit: 58
    start: {position: [13.184, 12.609], heading: 1.546}
    target: {center: [20.634, 42.086], radius: 2.0}
    obstacles:
      - {center: [14.945, 26.93], radius: 2.396, velocity: [0.485, -0.123]}
      - {center: [15.571, 33.611], radius: 2.674, velocity: [0.485, -0.123]}
    oracle: {waypoints: [[13.184, 12.609], [20.634, 42.086]], planned_length: 30.4039, driven_length: 28.7543, optimal_time: 9.5848, step_limit: 58, oracle_steps: 40, min_clearance: 2.0825, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.0185, average_visibility: 6.5855, dispersion: 1.6911, characteristic_dimension: 9.0261, tortuosity: 1.0, trap_depth: 0.0, score: 0.2714}
  - name: crossing-easy-045
    dim: 2
    family: crossing
    tier: easy
    step_limit: 63
    start: {position: [40.301, 21.649], heading: 2.938}
    target: {center: [14.326, 41.714], radius: 2.0}
    obstacles:
      - {center: [26.257, 27.507], radius: 2.451, velocity: [0.306, 0.396]}
      - {center: [25.146, 37.727], radius: 2.42, velocity: [-0.306, -0.396]}
    oracle: {waypoints: [[40.301, 21.649], [14.326, 41.714]], planned_length: 32.8223, driven_length: 31.1194, optimal_time: 10.3731, step_limit: 63, oracle_steps: 51, min_clearance: 2.1028, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.019, average_visibility: 6.7263, dispersion: 1.6692, characteristic_dimension: 8.5227, tortuosity: 1.0, trap_depth: 0.0, score: 0.2752}
  - name: crossing-easy-046
    dim: 2
    family: crossing
    tier: easy
    step_limit: 64
    start: {position: [34.278, 5.37], heading: 1.912}
    target: {center: [39.09, 38.282], radius: 2.0}
    obstacles:
      - {center: [33.632, 17.011], radius: 2.639, velocity: [0.495, -0.072]}
      - {center: [41.642, 28.572], radius: 2.784, velocity: [-0.495, 0.072]}
    oracle: {waypoints: [[34.278, 5.37], [39.09, 38.282]], planned_length: 33.2619, driven_length: 31.9168, optimal_time: 10.6389, step_limit: 64, oracle_steps: 49, min_clearance: 2.0431, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 1.9643, average_visibility: 6.6509, dispersion: 1.9407, characteristic_dimension: 8.994, tortuosity: 1.0, trap_depth: 0.0, score: 0.2772}
  - name: crossing-easy-047
    dim: 2
    family: crossing
    tier: easy
    step_limit: 66
    start: {position: [7.353, 19.376], heading: 0.611}
    target: {center: [39.457, 31.769], radius: 2.0}
    obstacles:
      - {center: [14.591, 28.039], radius: 2.751, velocity: [0.18, -0.466]}
      - {center: [25.327, 33.948], radius: 2.891, velocity: [0.18, -0.466]}
    oracle: {waypoints: [[7.353, 19.376], [39.457, 31.769]], planned_length: 34.413, driven_length: 32.8758, optimal_time: 10.9586, step_limit: 66, oracle_steps: 65, min_clearance: 1.9999, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 1.9573, average_visibility: 6.66, dispersion: 1.7266, characteristic_dimension: 8.9574, tortuosity: 1.0, trap_depth: 0.0, score: 0.2733}
  - name: crossing-easy-048
    dim: 2
    family: crossing
    tier: easy
    step_limit: 60
    start: {position: [39.844, 6.997], heading: 2.238}
    target: {center: [18.796, 30.089], radius: 2.0}
    obstacles:
      - {center: [34.097, 14.808], radius: 2.047, velocity: [-0.37, -0.337]}
      - {center: [18.542, 18.508], radius: 2.62, velocity: [0.37, 0.337]}
    oracle: {waypoints: [[39.844, 6.997], [18.796, 30.089]], planned_length: 31.2451, driven_length: 29.5099, optimal_time: 9.8366, step_limit: 60, oracle_steps: 58, min_clearance: 2.066, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 1.9829, average_visibility: 6.5655, dispersion: 1.9524, characteristic_dimension: 9.0182, tortuosity: 1.0, trap_depth: 0.0, score: 0.2785}
  - name: crossing-easy-049
    dim: 2
    family: crossing
    tier: easy
    step_limit: 76
    start: {position: [29.123, 11.188], heading: 0.842}
    target: {center: [38.215, 40.486], radius: 2.0}
    obstacles:
      - {center: [26.978, 23.73], radius: 2.684, velocity: [0.478, -0.148]}
      - {center: [31.565, 34.71], radius: 2.197, velocity: [0.478, -0.148]}
    oracle: {waypoints: [[29.123, 11.188], [38.75, 16.625], [40.125, 18.375], [44.5, 31.25], [44.375, 34.125], [43.375, 36.0], [38.215, 40.486]], planned_length: 38.7199, driven_length: 37.712, optimal_time: 12.5707, step_limit: 76, oracle_steps: 41, min_clearance: 3.2181, buffer: 1.0, swept: true}
    metrics: {closest_obstacle: 2.7504, average_visibility: 6.8336, dispersion: 1.3974, characteristic_dimension: 8.7235, tortuosity: 1.2622, trap_depth: 0.0, score: 0.2764}
