layouts:
  - name: wall_gap-hard-000
    dim: 2
    family: wall_gap
    tier: hard
    step_limit: 122
    start: {position: [33.434, 6.248], heading: 1.307}
    target: {center: [28.469, 39.599], radius: 2.0}
    obstacles:
      - {center: [2.129, 18.444], radius: 3.0}
      - {center: [12.514, 19.99], radius: 3.0}
      - {center: [15.482, 20.432], radius: 3.0}
      - {center: [18.449, 20.873], radius: 3.0}
      - {center: [21.416, 21.315], radius: 3.0}
      - {center: [24.384, 21.757], radius: 3.0}
      - {center: [27.351, 22.198], radius: 3.0}
      - {center: [30.318, 22.64], radius: 3.0}
      - {center: [33.286, 23.082], radius: 3.0}
      - {center: [36.253, 23.523], radius: 3.0}
      - {center: [39.22, 23.965], radius: 3.0}
      - {center: [42.187, 24.407], radius: 3.0}
      - {center: [45.155, 24.848], radius: 3.0}
      - {center: [48.122, 25.29], radius: 3.0}
    oracle: {waypoints: [[33.434, 6.248], [9.375, 14.875], [7.75, 16.25], [7.25, 19.75], [6.875, 22.125], [8.25, 24.25], [28.469, 39.599]], planned_length: 61.5437, driven_length: 60.515, optimal_time: 20.1717, step_limit: 122, oracle_steps: 69, min_clearance: 2.0847, buffer: 0.5, swept: false}
    metrics: {closest_obstacle: 2.2455, average_visibility: 6.6373, dispersion: 1.5565, characteristic_dimension: 4.5881, tortuosity: 1.8252, trap_depth: 8.2215, score: 0.5698}
  - name: wall_gap-hard-001
    dim: 2
    family: wall_gap
    tier: hard
    step_limit: 77
    start: {position: [10.175, 39.093], heading: -0.276}
    target: {center: [44.531, 31.675], radius: 2.0}
    obstacles:
      - {center: [28.99, 48.898], radius: 3.0}
      - {center: [26.774, 38.634], radius: 3.0}
      - {center: [26.141, 35.702], radius: 3.0}
      - {center: [25.508, 32.769], radius: 3.0}
      - {center: [24.874, 29.837], radius: 3.0}
      - {center: [24.241, 26.904], radius: 3.0}
      - {center: [23.608, 23.972], radius: 3.0}
      - {center: [22.975, 21.039], radius: 3.0}
      - {center: [22.342, 18.107], radius: 3.0}
      - {center: [21.709, 15.175], radius: 3.0}
      - {center: [21.076, 12.242], radius: 3.0}
      - {center: [20.442, 9.31], radius: 3.0}
      - {center: [19.809, 6.377], radius: 3.0}
      - {center: [19.176, 3.445], radius: 3.0}
      - {center: [18.543, 0.512], radius: 3.0}
    oracle: {waypoints: [[10.175, 39.093], [26.0, 44.125], [30.25, 43.25], [44.531, 31.675]], planned_length: 39.3277, driven_length: 38.4403, optimal_time: 12.8134, step_limit: 77, oracle_steps: 41, min_clearance: 1.8812, buffer: 0.5, swept: false}
    metrics: {closest_obstacle: 2.2224, average_visibility: 6.5782, dispersion: 1.9371, characteristic_dimension: 4.6366, tortuosity: 1.1189, trap_depth: 0.0008, score: 0.3548}
  - name: wall_gap-hard-002
    dim: 2
    family: wall_gap
    tier: hard
    step_limit: 152
    start: {position: [42.643, 15.401], heading: 2.535}
    target: {center: [26.933, 44.877], radius: 2.0}
    obstacles:
      - {center: [1.613, 13.458], radius: 3.0}
      - {center: [10.879, 18.396], radius: 3.0}
      - {center: [13.526, 19.807], radius: 3.0}
      - {center: [16.173, 21.218], radius: 3.0}
      - {center: [18.821, 22.63], radius: 3.0}
      - {center: [21.468, 24.041], radius: 3.0}
      - {center: [24.116, 25.452], radius: 3.0}
      - {center: [26.763, 26.863], radius: 3.0}
      - {center: [29.411, 28.274], radius: 3.0}
      - {center: [32.058, 29.685], radius: 3.0}
      - {center: [34.706, 31.096], radius: 3.0}
      - {center: [37.353, 32.507], radius: 3.0}
      - {center: [40.0, 33.918], radius: 3.0}
      - {center: [42.648, 35.329], radius: 3.0}
      - {center: [45.295, 36.74], radius: 3.0}
      - {center: [47.943, 38.151], radius: 3.0}
    oracle: {waypoints: [[42.643, 15.401], [10.875, 12.375], [9.625, 12.5], [7.625, 13.375], [5.625, 17.125], [5.0, 18.25], [5.125, 20.125], [6.5, 22.5], [26.933, 44.877]], planned_length: 75.8139, driven_length: 75.5561, optimal_time: 25.1854, step_limit: 152, oracle_steps: 82, min_clearance: 2.0729, buffer: 0.5, swept: false}
    metrics: {closest_obstacle: 2.2348, average_visibility: 6.6497, dispersion: 1.5016, characteristic_dimension: 4.5401, tortuosity: 2.2698, trap_depth: 15.0356, score: 0.5873}
  - name: wall_gap-hard-003
    dim: 2
    family: wall_gap
    tier: hard
    step_limit: 97
    start: {position: [9.867, 23.681], heading: 0.57}
    target: {center: [43.554, 34.482], radius: 2.0}
    obstacles:
      - {center: [20.507, 49.4], radius: 3.0}
      - {center: [23.713, 39.401], radius: 3.0}
      - {center: [24.629, 36.545], radius: 3.0}
      - {center: [25.545, 33.688], radius: 3.0}
      - {center: [26.46, 30.831], radius: 3.0}
      - {center: [27.376, 27.974], radius: 3.0}
      - {center: [28.292, 25.118], radius: 3.0}
      - {center: [29.208, 22.261], radius: 3.0}
      - {center: [30.124, 19.404], radius: 3.0}
      - {center: [31.04, 16.547], radius: 3.0}
      - {center: [31.956, 13.691], radius: 3.0}
      - {center: [32.872, 10.834], radius: 3.0}
      - {center: [33.788, 7.977], radius: 3.0}
      - {center: [34.704, 5.12], radius: 3.0}
      - {center: [35.62, 2.264], radius: 3.0}
    oracle: {waypoints: [[9.867, 23.681], [19.25, 43.5], [21.25, 44.125], [24.875, 45.25], [27.25, 44.25], [43.554, 34.482]], planned_length: 49.402, driven_length: 48.087, optimal_time: 16.029, step_limit: 97, oracle_steps: 53, min_clearance: 2.1732, buffer: 0.5, swept: false}
    metrics: {closest_obstacle: 2.2418, average_visibility: 6.5856, dispersion: 1.6683, characteristic_dimension: 4.5275, tortuosity: 1.3965, trap_depth: 2.2005, score: 0.432}
  - name: wall_gap-hard-004
    dim: 2
    family: wall_gap
    tier: hard
    step_limit: 134
    start: {position: [5.424, 10.443], heading: 0.334}
    target: {center: [40.213, 19.683], radius: 2.0}
    obstacles:
      - {center: [14.632, 46.168], radius: 3.0}
      - {center: [13.862, 49.067], radius: 3.0}
      - {center: [17.328, 36.02], radius: 3.0}
      - {center: [18.098, 33.12], radius: 3.0}
      - {center: [18.868, 30.221], radius: 3.0}
      - {center: [19.638, 27.321], radius: 3.0}
      - {center: [20.408, 24.422], radius: 3.0}
      - {center: [21.178, 21.522], radius: 3.0}
      - {center: [21.948, 18.623], radius: 3.0}
      - {center: [22.718, 15.723], radius: 3.0}
      - {center: [23.488, 12.824], radius: 3.0}
      - {center: [24.258, 9.924], radius: 3.0}
      - {center: [25.028, 7.025], radius: 3.0}
      - {center: [25.798, 4.126], radius: 3.0}
      - {center: [26.569, 1.226], radius: 3.0}
    oracle: {waypoints: [[5.424, 10.443], [11.75, 38.25], [13.0, 40.25], [15.125, 40.875], [18.75, 41.875], [20.5, 41.125], [40.213, 19.683]], planned_length: 67.882, driven_length: 66.5364, optimal_time: 22.1788, step_limit: 134, oracle_steps: 74, min_clearance: 2.0806, buffer: 0.5, swept: false}
    metrics: {closest_obstacle: 2.2342, average_visibility: 6.6532, dispersion: 1.5604, characteristic_dimension: 4.5714, tortuosity: 1.8859, trap_depth: 9.701, score: 0.573}
  - name: wall_gap-hard-005
    dim: 2
    family: wall_gap
    tier: hard
    step_limit: 125
    start: {position: [11.779, 14.423], heading: 0.2}
    target: {center: [43.017, 29.915], radius: 2.0}
    obstacles:
      - {center: [12.325, 48.409], radius: 3.0}
      - {center: [16.99, 39.003], radius: 3.0}
      - {center: [18.323, 36.315], radius: 3.0}
      - {center: [19.656, 33.627], radius: 3.0}
      - {center: [20.989, 30.94], radius: 3.0}
      - {center: [22.322, 28.252], radius: 3.0}
      - {center: [23.655, 25.564], radius: 3.0}
      - {center: [24.987, 22.877], radius: 3.0}
      - {center: [26.32, 20.189], radius: 3.0}
      - {center: [27.653, 17.501], radius: 3.0}
      - {center: [28.986, 14.814], radius: 3.0}
      - {center: [30.319, 12.126], radius: 3.0}
      - {center: [31.652, 9.438], radius: 3.0}
      - {center: [32.985, 6.751], radius: 3.0}
      - {center: [34.317, 4.063], radius: 3.0}
      - {center: [35.65, 1.375], radius: 3.0}
    oracle: {waypoints: [[11.779, 14.423], [11.125, 40.375], [12.125, 42.375], [15.75, 44.25], [18.25, 44.875], [20.5, 43.875], [43.017, 29.915]], planned_length: 63.81, driven_length: 62.4798, optimal_time: 20.8266, step_limit: 125, oracle_steps: 70, min_clearance: 2.0168, buffer: 0.5, swept: false}
    metrics: {closest_obstacle: 2.2305, average_visibility: 6.6291, dispersion: 1.4864, characteristic_dimension: 4.5209, tortuosity: 1.83, trap_depth: 8.3594, score: 0.5702}
  - name: wall_gap-hard-006
    dim: 2
    family: wall_gap
    tier: hard
    step_limit: 111
    start: {position: [44.067, 30.989], heading: -2.214}
    target: {center: [18.66, 11.616], radius: 2.0}
    obstacles:
      - {center: [48.837, 1.684], radius: 3.0}
      - {center: [42.47, 10.033], radius: 3.0}
      - {center: [40.651, 12.419], radius: 3.0}
      - {center: [38.832, 14.804], radius: 3.0}
      - {center: [37.013, 17.19], radius: 3.0}
      - {center: [35.194, 19.576], radius: 3.0}
      - {center: [33.375, 21.961], radius: 3.0}
      - {center: [31.556, 24.347], radius: 3.0}
      - {center: [29.737, 26.732], radius: 3.0}
      - {center: [27.917, 29.118], radius: 3.0}
      - {center: [26.098, 31.503], radius: 3.0}
      - {center: [24.279, 33.889], radius: 3.0}
      - {center: [22.46, 36.275], radius: 3.0}
      - {center: [20.641, 38.66], radius: 3.0}
      - {center: [18.822, 41.046], radius: 3.0}
      - {center: [17.003, 43.431], radius: 3.0}
      - {center: [15.184, 45.817], radius: 3.0}
      - {center: [13.365, 48.202], radius: 3.0}
    oracle: {waypoints: [[44.067, 30.989], [48.5, 9.625], [47.75, 7.5], [46.625, 6.5], [43.25, 4.0], [40.75, 4.25], [18.66, 11.616]], planned_length: 55.576, driven_length: 55.1833, optimal_time: 18.3944, step_limit: 111, oracle_steps: 61, min_clearance: 1.794, buffer: 0.5, swept: false}
    metrics: {closest_obstacle: 2.1866, average_visibility: 6.0697, dispersion: 2.5982, characteristic_dimension: 4.5301, tortuosity: 1.7394, trap_depth: 6.0632, score: 0.5808}
  - name: wall_gap-hard-007
    dim: 2
    family: wall_gap
    tier: hard
    step_limit: 147
    start: {position: [10.201, 30.053], heading: -0.499}
    target: {center: [32.043, 7.366], radius: 2.0}
    obstacles:
      - {center: [48.508, 42.943], radius: 3.0}
      - {center: [40.944, 35.661], radius: 3.0}
      - {center: [38.783, 33.58], radius: 3.0}
      - {center: [36.622, 31.499], radius: 3.0}
      - {center: [34.461, 29.419], radius: 3.0}
      - {center: [32.299, 27.338], radius: 3.0}
      - {center: [30.138, 25.257], radius: 3.0}
      - {center: [27.977, 23.177], radius: 3.0}
      - {center: [25.816, 21.096], radius: 3.0}
      - {center: [23.655, 19.015], radius: 3.0}
      - {center: [21.493, 16.934], radius: 3.0}
      - {center: [19.332, 14.854], radius: 3.0}
      - {center: [17.171, 12.773], radius: 3.0}
      - {center: [15.01, 10.692], radius: 3.0}
      - {center: [12.849, 8.612], radius: 3.0}
      - {center: [10.688, 6.531], radius: 3.0}
      - {center: [8.526, 4.45], radius: 3.0}
      - {center: [6.365, 2.37], radius: 3.0}
      - {center: [4.204, 0.289], radius: 3.0}
    oracle: {waypoints: [[10.201, 30.053], [40.25, 41.625], [42.875, 41.25], [45.375, 38.625], [46.75, 37.125], [46.875, 34.75], [45.75, 32.0], [32.043, 7.366]], planned_length: 74.0519, driven_length: 73.4289, optimal_time: 24.4763, step_limit: 147, oracle_steps: 80, min_clearance: 1.9861, buffer: 0.5, swept: false}
    metrics: {closest_obstacle: 2.2478, average_visibility: 6.5431, dispersion: 1.6443, characteristic_dimension: 4.5051, tortuosity: 2.3514, trap_depth: 15.6629, score: 0.5955}
  - name: wall_gap-hard-008
    dim: 2
    family: wall_gap
    tier: hard
    step_limit: 120
    start: {position: [16.717, 19.127], heading: 1.122}
    target: {center: [38.121, 44.902], radius: 2.0}
    obstacles:
      - {center: [3.695, 48.366], radius: 3.0}
      - {center: [11.773, 41.658], radius: 3.0}
      - {center: [14.081, 39.741], radius: 3.0}
      - {center: [16.389, 37.825], radius: 3.0}
      - {center: [18.697, 35.908], radius: 3.0}
      - {center: [21.005, 33.992], radius: 3.0}
      - {center: [23.313, 32.075], radius: 3.0}
      - {center: [25.621, 30.159], radius: 3.0}
      - {center: [27.929, 28.242], radius: 3.0}
      - {center: [30.237, 26.325], radius: 3.0}
      - {center: [32.545, 24.409], radius: 3.0}
      - {center: [34.853, 22.492], radius: 3.0}
      - {center: [37.161, 20.576], radius: 3.0}
      - {center: [39.469, 18.659], radius: 3.0}
      - {center: [41.777, 16.743], radius: 3.0}
      - {center: [44.085, 14.826], radius: 3.0}
      - {center: [46.393, 12.91], radius: 3.0}
      - {center: [48.701, 10.993], radius: 3.0}
    oracle: {waypoints: [[16.717, 19.127], [6.0, 40.0], [5.75, 42.625], [6.875, 44.0], [9.375, 47.0], [11.875, 47.75], [38.121, 44.902]], planned_length: 60.7922, driven_length: 59.6469, optimal_time: 19.8823, step_limit: 120, oracle_steps: 66, min_clearance: 2.1262, buffer: 0.5, swept: false}
    metrics: {closest_obstacle: 2.2382, average_visibility: 6.1861, dispersion: 2.5061, characteristic_dimension: 4.535, tortuosity: 1.8145, trap_depth: 7.535, score: 0.6008}
  - name: wall_gap-hard-009
    dim: 2
    family: wall_gap
    tier: hard
    step_limit: 126
    start: {position: [21.831, 6.043], heading: 1.625}
    target: {center: [16.78, 38.314], radius: 2.0}
    obstacles:
      - {center: [37.987, 27.98], radius: 3.0}
      - {center: [35.023, 27.516], radius: 3.0}
      - {center: [32.059, 27.052], radius: 3.0}
      - {center: [29.095, 26.588], radius: 3.0}
      - {center: [26.131, 26.125], radius: 3.0}
      - {center: [23.167, 25.661], radius: 3.0}
      - {center: [20.203, 25.197], radius: 3.0}
      - {center: [17.239, 24.733], radius: 3.0}
      - {center: [14.275, 24.269], radius: 3.0}
      - {center: [11.311, 23.805], radius: 3.0}
      - {center: [8.347, 23.342], radius: 3.0}
      - {center: [5.383, 22.878], radius: 3.0}
      - {center: [2.42, 22.414], radius: 3.0}
      - {center: [48.36, 29.603], radius: 3.0}
    oracle: {waypoints: [[21.831, 6.043], [42.875, 24.5], [43.5, 26.25], [42.875, 30.625], [42.25, 32.25], [30.625, 38.375], [16.78, 38.314]], planned_length: 62.995, driven_length: 62.6557, optimal_time: 20.8852, step_limit: 126, oracle_steps: 69, min_clearance: 1.8894, buffer: 0.5, swept: false}
    metrics: {closest_obstacle: 2.2138, average_visibility: 6.6669, dispersion: 1.3913, characteristic_dimension: 4.5991, tortuosity: 1.9286, trap_depth: 10.0533, score: 0.5713}
  - name: wall_gap-hard-010
    dim: 2
    family: wall_gap
    tier: hard
    step_limit: 70
    start: {position: [5.151, 36.671], heading: 0.133}
    target: {center: [36.927, 36.19], radius: 2.0}
    obstacles:
      - {center: [22.508, 49.43], radius: 3.0}
      - {center: [22.349, 38.932], radius: 3.0}
      - {center: [22.304, 35.932], radius: 3.0}
      - {center: [22.258, 32.932], radius: 3.0}
      - {center: [22.213, 29.933], radius: 3.0}
      - {center: [22.167, 26.933], radius: 3.0}
      - {center: [22.122, 23.933], radius: 3.0}
      - {center: [22.077, 20.934], radius: 3.0}
      - {center: [22.031, 17.934], radius: 3.0}
      - {center: [21.986, 14.934], radius: 3.0}
      - {center: [21.941, 11.935], radius: 3.0}
      - {center: [21.895, 8.935], radius: 3.0}
      - {center: [21.85, 5.935], radius: 3.0}
      - {center: [21.805, 2.936], radius: 3.0}
    oracle: {waypoints: [[5.151, 36.671], [20.875, 44.25], [25.375, 44.125], [36.927, 36.19]], planned_length: 35.9717, driven_length: 34.8425, optimal_time: 11.6142, step_limit: 70, oracle_steps: 37, min_clearance: 1.8362, buffer: 0.5, swept: false}
    metrics: {closest_obstacle: 2.2235, average_visibility: 6.5223, dispersion: 2.1103, characteristic_dimension: 4.5003, tortuosity: 1.1319, trap_depth: 0.2609, score: 0.3697}
  - name: wall_gap-hard-011
    dim: 2
    family: wall_gap
    tier: hard
    step_limit: 101
    start: {position: [38.279, 34.376], heading: -2.386}
    target: {center: [5.493, 22.315], radius: 2.0}
    obstacles:
      - {center: [16.63, 38.874], radius: 3.0}
      - {center: [17.666, 36.058], radius: 3.0}
      - {center: [18.702, 33.243], radius: 3.0}
      - {center: [19.738, 30.427], radius: 3.0}
      - {center: [20.774, 27.611], radius: 3.0}
      - {center: [21.809, 24.796], radius: 3.0}
      - {center: [22.845, 21.98], radius: 3.0}
      - {center: [23.881, 19.165], radius: 3.0}
      - {center: [24.917, 16.349], radius: 3.0}
      - {center: [25.952, 13.534], radius: 3.0}
      - {center: [26.988, 10.718], radius: 3.0}
      - {center: [28.024, 7.903], radius: 3.0}
      - {center: [29.06, 5.087], radius: 3.0}
      - {center: [30.095, 2.272], radius: 3.0}
      - {center: [13.005, 48.728], radius: 3.0}
    oracle: {waypoints: [[38.279, 34.376], [17.875, 44.75], [15.875, 44.25], [12.25, 42.875], [5.375, 31.125], [5.493, 22.315]], planned_length: 51.2527, driven_length: 50.04, optimal_time: 16.68, step_limit: 101, oracle_steps: 57, min_clearance: 2.0652, buffer: 0.5, swept: false}
    metrics: {closest_obstacle: 2.2054, average_visibility: 6.5723, dispersion: 2.0193, characteristic_dimension: 4.5062, tortuosity: 1.4671, trap_depth: 2.9491, score: 0.4647}
  - name: wall_gap-hard-012
    dim: 2
    family: wall_gap
    tier: hard
    step_limit: 129
    start: {position: [29.505, 8.637], heading: 1.331}
    target: {center: [32.469, 43.963], radius: 2.0}
    obstacles:
      - {center: [0.307, 30.116], radius: 3.0}
      - {center: [10.77, 29.238], radius: 3.0}
      - {center: [13.759, 28.987], radius: 3.0}
      - {center: [16.749, 28.737], radius: 3.0}
      - {center: [19.738, 28.486], radius: 3.0}
      - {center: [22.728, 28.235], radius: 3.0}
      - {center: [25.717, 27.984], radius: 3.0}
      - {center: [28.707, 27.733], radius: 3.0}
      - {center: [31.696, 27.482], radius: 3.0}
      - {center: [34.686, 27.231], radius: 3.0}
      - {center: [37.675, 26.981], radius: 3.0}
      - {center: [40.665, 26.73], radius: 3.0}
      - {center: [43.654, 26.479], radius: 3.0}
      - {center: [46.644, 26.228], radius: 3.0}
      - {center: [49.633, 25.977], radius: 3.0}
    oracle: {waypoints: [[29.505, 8.637], [6.25, 25.25], [5.25, 26.875], [5.625, 31.125], [5.75, 32.625], [11.375, 37.125], [32.469, 43.963]], planned_length: 65.6374, driven_length: 64.1928, optimal_time: 21.3976, step_limit: 129, oracle_steps: 72, min_clearance: 1.9605, buffer: 0.5, swept: false}
    metrics: {closest_obstacle: 2.2095, average_visibility: 6.6685, dispersion: 1.4394, characteristic_dimension: 4.5315, tortuosity: 1.8515, trap_depth: 9.8255, score: 0.5698}
  - name: wall_gap-hard-013
    dim: 2
    family: wall_gap
    tier: hard
    step_limit: 134
    start: {position: [14.674, 13.01], heading: 1.148}
    target: {center: [37.474, 38.639], radius: 2.0}
    obstacles:
      - {center: [1.822, 47.054], radius: 3.0}
      - {center: [9.667, 40.075], radius: 3.0}
      - {center: [11.909, 38.081], radius: 3.0}
      - {center: [14.15, 36.087], radius: 3.0}
      - {center: [16.391, 34.093], radius: 3.0}
      - {center: [18.633, 32.099], radius: 3.0}
      - {center: [20.874, 30.105], radius: 3.0}
      - {center: [23.116, 28.111], radius: 3.0}
      - {center: [25.357, 26.117], radius: 3.0}
      - {center: [27.598, 24.123], radius: 3.0}
      - {center: [29.84, 22.129], radius: 3.0}
      - {center: [32.081, 20.135], radius: 3.0}
      - {center: [34.323, 18.141], radius: 3.0}
      - {center: [36.564, 16.147], radius: 3.0}
      - {center: [38.805, 14.153], radius: 3.0}
      - {center: [41.047, 12.159], radius: 3.0}
      - {center: [43.288, 10.165], radius: 3.0}
      - {center: [45.53, 8.171], radius: 3.0}
      - {center: [47.771, 6.177], radius: 3.0}
    oracle: {waypoints: [[14.674, 13.01], [3.75, 39.0], [3.75, 41.25], [4.875, 42.625], [7.5, 45.5], [9.125, 46.125], [11.25, 45.875], [37.474, 38.639]], planned_length: 67.1968, driven_length: 66.6379, optimal_time: 22.2126, step_limit: 134, oracle_steps: 73, min_clearance: 2.0426, buffer: 0.5, swept: false}
    metrics: {closest_obstacle: 2.2411, average_visibility: 6.4897, dispersion: 1.9407, characteristic_dimension: 4.5137, tortuosity: 1.9589, trap_depth: 10.7199, score: 0.5888}
  - name: wall_gap-hard-014
    dim: 2
    family: wall_gap
    tier: hard
    step_limit: 117
    start: {position: [17.886, 35.789], heading: -1.677}
    target: {center: [19.721, 5.529], radius: 2.0}
    obstacles:
      - {center: [47.245, 21.556], radius: 3.0}
      - {center: [36.764, 20.921], radius: 3.0}
      - {center: [33.77, 20.739], radius: 3.0}
      - {center: [30.775, 20.557], radius: 3.0}
      - {center: [27.781, 20.376], radius: 3.0}
      - {center: [24.786, 20.194], radius: 3.0}
      - {center: [21.792, 20.013], radius: 3.0}
      - {center: [18.797, 19.831], radius: 3.0}
      - {center: [15.803, 19.649], radius: 3.0}
      - {center: [12.808, 19.468], radius: 3.0}
      - {center: [9.814, 19.286], radius: 3.0}
      - {center: [6.819, 19.105], radius: 3.0}
      - {center: [3.825, 18.923], radius: 3.0}
      - {center: [0.83, 18.741], radius: 3.0}
    oracle: {waypoints: [[17.886, 35.789], [40.0, 26.0], [41.25, 25.0], [41.875, 23.5], [42.125, 19.25], [41.875, 17.75], [27.375, 5.625], [19.721, 5.529]], planned_length: 59.7436, driven_length: 58.4271, optimal_time: 19.4757, step_limit: 117, oracle_steps: 67, min_clearance: 1.9597, buffer: 0.5, swept: false}
    metrics: {closest_obstacle: 2.2472, average_visibility: 6.6045, dispersion: 1.8167, characteristic_dimension: 4.5164, tortuosity: 1.9707, trap_depth: 8.7792, score: 0.5837}
  - name: wall_gap-hard-015
    dim: 2
    family: wall_gap
    tier: hard
    step_limit: 139
    start: {position: [36.917, 9.973], heading: 2.543}
    target: {center: [13.968, 29.363], radius: 2.0}
    obstacles:
      - {center: [39.789, 39.457], radius: 3.0}
      - {center: [37.852, 37.165], radius: 3.0}
      - {center: [35.916, 34.874], radius: 3.0}
      - {center: [33.98, 32.582], radius: 3.0}
      - {center: [32.044, 30.29], radius: 3.0}
      - {center: [30.108, 27.999], radius: 3.0}
      - {center: [28.172, 25.707], radius: 3.0}
      - {center: [26.236, 23.416], radius: 3.0}
      - {center: [24.299, 21.124], radius: 3.0}
      - {center: [22.363, 18.832], radius: 3.0}
      - {center: [20.427, 16.541], radius: 3.0}
      - {center: [18.491, 14.249], radius: 3.0}
      - {center: [16.555, 11.958], radius: 3.0}
      - {center: [14.619, 9.666], radius: 3.0}
      - {center: [12.683, 7.375], radius: 3.0}
      - {center: [10.747, 5.083], radius: 3.0}
      - {center: [8.81, 2.791], radius: 3.0}
      - {center: [6.874, 0.5], radius: 3.0}
      - {center: [46.565, 47.477], radius: 3.0}
      - {center: [48.501, 49.769], radius: 3.0}
    oracle: {waypoints: [[36.917, 9.973], [45.75, 38.75], [45.5, 41.375], [43.875, 42.875], [41.0, 45.25], [38.75, 45.375], [36.5, 44.5], [13.968, 29.363]], planned_length: 70.4916, driven_length: 69.3594, optimal_time: 23.1198, step_limit: 139, oracle_steps: 77, min_clearance: 2.0975, buffer: 0.5, swept: false}
    metrics: {closest_obstacle: 2.2379, average_visibility: 6.5345, dispersion: 1.894, characteristic_dimension: 4.5322, tortuosity: 2.3463, trap_depth: 14.7016, score: 0.6006}
  - name: wall_gap-hard-016
    dim: 2
    family: wall_gap
    tier: hard
    step_limit: 165
    start: {position: [31.776, 43.621], heading: -0.792}
    target: {center: [43.937, 11.111], radius: 2.0}
    obstacles:
      - {center: [10.116, 15.301], radius: 3.0}
      - {center: [12.926, 16.352], radius: 3.0}
      - {center: [15.736, 17.404], radius: 3.0}
      - {center: [18.545, 18.455], radius: 3.0}
      - {center: [21.355, 19.506], radius: 3.0}
      - {center: [24.165, 20.557], radius: 3.0}
      - {center: [26.975, 21.608], radius: 3.0}
      - {center: [29.785, 22.659], radius: 3.0}
      - {center: [32.595, 23.71], radius: 3.0}
      - {center: [35.404, 24.761], radius: 3.0}
      - {center: [38.214, 25.812], radius: 3.0}
      - {center: [41.024, 26.863], radius: 3.0}
      - {center: [43.834, 27.915], radius: 3.0}
      - {center: [46.644, 28.966], radius: 3.0}
      - {center: [49.454, 30.017], radius: 3.0}
      - {center: [0.281, 11.623], radius: 3.0}
    oracle: {waypoints: [[31.776, 43.621], [5.75, 19.5], [4.25, 16.625], [4.25, 15.875], [5.75, 12.0], [6.5, 10.5], [8.5, 9.5], [11.125, 9.375], [43.937, 11.111]], planned_length: 83.0318, driven_length: 82.2231, optimal_time: 27.4077, step_limit: 165, oracle_steps: 91, min_clearance: 2.1458, buffer: 0.5, swept: false}
    metrics: {closest_obstacle: 2.2377, average_visibility: 6.6658, dispersion: 1.3593, characteristic_dimension: 4.5066, tortuosity: 2.3922, trap_depth: 17.5175, score: 0.5881}
  - name: wall_gap-hard-017
    dim: 2
    family: wall_gap
    tier: hard
    step_limit: 77
    start: {position: [38.042, 43.086], heading: -1.354}
    target: {center: [34.673, 7.875], radius: 2.0}
    obstacles:
      - {center: [49.978, 24.36], radius: 3.0}
      - {center: [39.525, 25.36], radius: 3.0}
      - {center: [36.539, 25.646], radius: 3.0}
      - {center: [33.553, 25.931], radius: 3.0}
      - {center: [30.566, 26.217], radius: 3.0}
      - {center: [27.58, 26.503], radius: 3.0}
      - {center: [24.594, 26.788], radius: 3.0}
      - {center: [21.607, 27.074], radius: 3.0}
      - {center: [18.621, 27.36], radius: 3.0}
      - {center: [15.634, 27.645], radius: 3.0}
      - {center: [12.648, 27.931], radius: 3.0}
      - {center: [9.662, 28.217], radius: 3.0}
      - {center: [6.675, 28.503], radius: 3.0}
      - {center: [3.689, 28.788], radius: 3.0}
      - {center: [0.703, 29.074], radius: 3.0}
    oracle: {waypoints: [[38.042, 43.086], [45.0, 27.0], [44.625, 23.375], [44.25, 21.625], [34.673, 7.875]], planned_length: 39.717, driven_length: 38.1858, optimal_time: 12.7286, step_limit: 77, oracle_steps: 40, min_clearance: 1.8291, buffer: 0.5, swept: false}
    metrics: {closest_obstacle: 2.2241, average_visibility: 6.575, dispersion: 1.8625, characteristic_dimension: 4.538, tortuosity: 1.1228, trap_depth: 0.3574, score: 0.3638}
  - name: wall_gap-hard-018
    dim: 2
    family: wall_gap
    tier: hard
    step_limit: 80
    start: {position: [12.223, 7.952], heading: 1.065}
    target: {center: [23.069, 36.607], radius: 2.0}
    obstacles:
      - {center: [0.904, 27.446], radius: 3.0}
      - {center: [10.724, 23.729], radius: 3.0}
      - {center: [13.529, 22.667], radius: 3.0}
      - {center: [16.335, 21.605], radius: 3.0}
      - {center: [19.141, 20.543], radius: 3.0}
      - {center: [21.947, 19.481], radius: 3.0}
      - {center: [24.752, 18.419], radius: 3.0}
      - {center: [27.558, 17.357], radius: 3.0}
      - {center: [30.364, 16.295], radius: 3.0}
      - {center: [33.17, 15.233], radius: 3.0}
      - {center: [35.975, 14.171], radius: 3.0}
      - {center: [38.781, 13.109], radius: 3.0}
      - {center: [41.587, 12.047], radius: 3.0}
      - {center: [44.393, 10.985], radius: 3.0}
      - {center: [47.198, 9.923], radius: 3.0}
    oracle: {waypoints: [[12.223, 7.952], [4.75, 22.75], [6.125, 26.5], [6.875, 28.375], [23.069, 36.607]], planned_length: 40.7577, driven_length: 39.8413, optimal_time: 13.2804, step_limit: 80, oracle_steps: 46, min_clearance: 2.0962, buffer: 0.5, swept: false}
    metrics: {closest_obstacle: 2.2276, average_visibility: 6.5047, dispersion: 1.9758, characteristic_dimension: 4.5039, tortuosity: 1.3303, trap_depth: 1.1712, score: 0.4107}
  - name: wall_gap-hard-019
    dim: 2
    family: wall_gap
    tier: hard
    step_limit: 128
    start: {position: [14.425, 44.28], heading: -1.938}
    target: {center: [17.919, 14.076], radius: 2.0}
    obstacles:
      - {center: [47.13, 32.546], radius: 3.0}
      - {center: [36.699, 31.339], radius: 3.0}
      - {center: [33.719, 30.994], radius: 3.0}
      - {center: [30.739, 30.649], radius: 3.0}
      - {center: [27.759, 30.304], radius: 3.0}
      - {center: [24.779, 29.96], radius: 3.0}
      - {center: [21.799, 29.615], radius: 3.0}
      - {center: [18.819, 29.27], radius: 3.0}
      - {center: [15.839, 28.925], radius: 3.0}
      - {center: [12.858, 28.58], radius: 3.0}
      - {center: [9.878, 28.236], radius: 3.0}
      - {center: [6.898, 27.891], radius: 3.0}
      - {center: [3.918, 27.546], radius: 3.0}
      - {center: [0.938, 27.201], radius: 3.0}
    oracle: {waypoints: [[14.425, 44.28], [40.0, 36.375], [41.625, 34.375], [42.125, 29.75], [41.625, 27.875], [25.375, 14.125], [17.919, 14.076]], planned_length: 64.6811, driven_length: 63.7269, optimal_time: 21.2423, step_limit: 128, oracle_steps: 73, min_clearance: 1.9299, buffer: 0.5, swept: false}
    metrics: {closest_obstacle: 2.2251, average_visibility: 6.6417, dispersion: 1.5769, characteristic_dimension: 4.5557, tortuosity: 2.1273, trap_depth: 10.5746, score: 0.5842}
  - name: wall_gap-hard-020
    dim: 2
    family: wall_gap
    tier: hard
    step_limit: 129
    start: {position: [18.442, 5.391], heading: 1.835}
    target: {center: [17.997, 41.238], radius: 2.0}
    obstacles:
      - {center: [38.174, 23.088], radius: 3.0}
      - {center: [35.174, 23.051], radius: 3.0}
      - {center: [32.175, 23.014], radius: 3.0}
      - {center: [29.175, 22.976], radius: 3.0}
      - {center: [26.175, 22.939], radius: 3.0}
      - {center: [23.175, 22.902], radius: 3.0}
      - {center: [20.175, 22.864], radius: 3.0}
      - {center: [17.176, 22.827], radius: 3.0}
      - {center: [14.176, 22.79], radius: 3.0}
      - {center: [11.176, 22.752], radius: 3.0}
      - {center: [8.176, 22.715], radius: 3.0}
      - {center: [5.177, 22.678], radius: 3.0}
      - {center: [2.177, 22.641], radius: 3.0}
      - {center: [48.673, 23.219], radius: 3.0}
    oracle: {waypoints: [[18.442, 5.391], [41.75, 18.25], [43.375, 20.375], [43.375, 25.5], [42.5, 27.25], [20.375, 41.125], [17.997, 41.238]], planned_length: 64.8729, driven_length: 64.0878, optimal_time: 21.3626, step_limit: 129, oracle_steps: 72, min_clearance: 2.0664, buffer: 0.5, swept: false}
    metrics: {closest_obstacle: 2.2015, average_visibility: 6.6552, dispersion: 1.4483, characteristic_dimension: 4.5047, tortuosity: 1.8096, trap_depth: 8.8708, score: 0.5689}
  - name: wall_gap-hard-021
    dim: 2
    family: wall_gap
    tier: hard
    step_limit: 85
    start: {position: [25.376, 36.599], heading: -2.17}
    target: {center: [5.098, 8.382], radius: 2.0}
    obstacles:
      - {center: [8.606, 24.648], radius: 3.0}
      - {center: [11.042, 22.897], radius: 3.0}
      - {center: [13.478, 21.147], radius: 3.0}
      - {center: [15.914, 19.396], radius: 3.0}
      - {center: [18.351, 17.645], radius: 3.0}
      - {center: [20.787, 15.895], radius: 3.0}
      - {center: [23.223, 14.144], radius: 3.0}
      - {center: [25.659, 12.393], radius: 3.0}
      - {center: [28.095, 10.642], radius: 3.0}
      - {center: [30.531, 8.892], radius: 3.0}
      - {center: [32.968, 7.141], radius: 3.0}
      - {center: [35.404, 5.39], radius: 3.0}
      - {center: [37.84, 3.64], radius: 3.0}
      - {center: [40.276, 1.889], radius: 3.0}
      - {center: [42.712, 0.138], radius: 3.0}
      - {center: [0.079, 30.776], radius: 3.0}
    oracle: {waypoints: [[25.376, 36.599], [5.875, 29.75], [3.5, 26.5], [2.5, 24.625], [5.098, 8.382]], planned_length: 43.2685, driven_length: 42.2941, optimal_time: 14.098, step_limit: 85, oracle_steps: 46, min_clearance: 1.955, buffer: 0.5, swept: false}
    metrics: {closest_obstacle: 2.2155, average_visibility: 6.2432, dispersion: 2.3314, characteristic_dimension: 4.611, tortuosity: 1.2452, trap_depth: 1.6436, score: 0.4258}
  - name: wall_gap-hard-022
    dim: 2
    family: wall_gap
    tier: hard
    step_limit: 84
    start: {position: [43.192, 35.981], heading: -2.526}
    target: {center: [26.539, 5.692], radius: 2.0}
    obstacles:
      - {center: [48.692, 11.834], radius: 3.0}
      - {center: [39.491, 16.893], radius: 3.0}
      - {center: [36.862, 18.338], radius: 3.0}
      - {center: [34.233, 19.784], radius: 3.0}
      - {center: [31.604, 21.229], radius: 3.0}
      - {center: [28.975, 22.675], radius: 3.0}
      - {center: [26.346, 24.12], radius: 3.0}
      - {center: [23.718, 25.565], radius: 3.0}
      - {center: [21.089, 27.011], radius: 3.0}
      - {center: [18.46, 28.456], radius: 3.0}
      - {center: [15.831, 29.901], radius: 3.0}
      - {center: [13.202, 31.347], radius: 3.0}
      - {center: [10.573, 32.792], radius: 3.0}
      - {center: [7.944, 34.237], radius: 3.0}
      - {center: [5.315, 35.683], radius: 3.0}
      - {center: [2.687, 37.128], radius: 3.0}
      - {center: [0.058, 38.573], radius: 3.0}
    oracle: {waypoints: [[43.192, 35.981], [45.25, 16.5], [43.375, 13.0], [34.375, 5.625], [26.539, 5.692]], planned_length: 43.032, driven_length: 41.7211, optimal_time: 13.907, step_limit: 84, oracle_steps: 47, min_clearance: 1.8891, buffer: 0.5, swept: false}
    metrics: {closest_obstacle: 2.2378, average_visibility: 6.4887, dispersion: 2.8966, characteristic_dimension: 4.5534, tortuosity: 1.245, trap_depth: 0.8928, score: 0.414}
  - name: wall_gap-hard-023
    dim: 2
    family: wall_gap
    tier: hard
    step_limit: 93
    start: {position: [44.122, 21.23], heading: 2.89}
    target: {center: [14.365, 26.828], radius: 2.0}
    obstacles:
      - {center: [25.123, 2.65], radius: 3.0}
      - {center: [27.064, 12.969], radius: 3.0}
      - {center: [27.619, 15.918], radius: 3.0}
      - {center: [28.173, 18.866], radius: 3.0}
      - {center: [28.728, 21.814], radius: 3.0}
      - {center: [29.282, 24.763], radius: 3.0}
      - {center: [29.837, 27.711], radius: 3.0}
      - {center: [30.391, 30.659], radius: 3.0}
      - {center: [30.946, 33.608], radius: 3.0}
      - {center: [31.501, 36.556], radius: 3.0}
      - {center: [32.055, 39.504], radius: 3.0}
      - {center: [32.61, 42.452], radius: 3.0}
      - {center: [33.164, 45.401], radius: 3.0}
      - {center: [33.719, 48.349], radius: 3.0}
    oracle: {waypoints: [[44.122, 21.23], [30.25, 7.875], [28.375, 7.375], [24.125, 8.125], [22.25, 9.375], [14.365, 26.828]], planned_length: 46.917, driven_length: 46.3342, optimal_time: 15.4447, step_limit: 93, oracle_steps: 52, min_clearance: 1.8715, buffer: 0.5, swept: false}
    metrics: {closest_obstacle: 2.2196, average_visibility: 6.5639, dispersion: 1.873, characteristic_dimension: 4.6428, tortuosity: 1.5495, trap_depth: 3.391, score: 0.4759}
  - name: wall_gap-hard-024
    dim: 2
    family: wall_gap
    tier: hard
    step_limit: 132
    start: {position: [11.751, 9.202], heading: 0.949}
    target: {center: [26.441, 40.801], radius: 2.0}
    obstacles:
      - {center: [37.855, 14.383], radius: 3.0}
      - {center: [35.135, 15.648], radius: 3.0}
      - {center: [32.415, 16.913], radius: 3.0}
      - {center: [29.694, 18.177], radius: 3.0}
      - {center: [26.974, 19.442], radius: 3.0}
      - {center: [24.254, 20.707], radius: 3.0}
      - {center: [21.533, 21.972], radius: 3.0}
      - {center: [18.813, 23.236], radius: 3.0}
      - {center: [16.092, 24.501], radius: 3.0}
      - {center: [13.372, 25.766], radius: 3.0}
      - {center: [10.652, 27.031], radius: 3.0}
      - {center: [7.931, 28.295], radius: 3.0}
      - {center: [5.211, 29.56], radius: 3.0}
      - {center: [2.491, 30.825], radius: 3.0}
      - {center: [47.377, 9.956], radius: 3.0}
    oracle: {waypoints: [[11.751, 9.202], [39.625, 8.625], [41.625, 9.875], [43.125, 13.25], [43.625, 14.5], [43.625, 16.125], [26.441, 40.801]], planned_length: 66.9729, driven_length: 65.5402, optimal_time: 21.8467, step_limit: 132, oracle_steps: 73, min_clearance: 1.9077, buffer: 0.5, swept: false}
    metrics: {closest_obstacle: 2.2241, average_visibility: 6.638, dispersion: 1.4572, characteristic_dimension: 4.5079, tortuosity: 1.9219, trap_depth: 9.4674, score: 0.5741}
  - name: wall_gap-hard-025
    dim: 2
    family: wall_gap
    tier: hard
    step_limit: 127
    start: {position: [11.776, 24.948], heading: -0.472}
    target: {center: [42.842, 14.203], radius: 2.0}
    obstacles:
      - {center: [34.234, 48.685], radius: 3.0}
      - {center: [30.801, 38.762], radius: 3.0}
      - {center: [29.821, 35.927], radius: 3.0}
      - {center: [28.84, 33.091], radius: 3.0}
      - {center: [27.859, 30.256], radius: 3.0}
      - {center: [26.879, 27.421], radius: 3.0}
      - {center: [25.898, 24.586], radius: 3.0}
      - {center: [24.917, 21.751], radius: 3.0}
      - {center: [23.937, 18.915], radius: 3.0}
      - {center: [22.956, 16.08], radius: 3.0}
      - {center: [21.975, 13.245], radius: 3.0}
      - {center: [20.995, 10.41], radius: 3.0}
      - {center: [20.014, 7.575], radius: 3.0}
      - {center: [19.033, 4.739], radius: 3.0}
      - {center: [18.053, 1.904], radius: 3.0}
    oracle: {waypoints: [[11.776, 24.948], [26.75, 43.25], [29.0, 44.5], [31.0, 44.25], [34.875, 42.875], [42.875, 32.375], [42.842, 14.203]], planned_length: 63.7207, driven_length: 63.059, optimal_time: 21.0197, step_limit: 127, oracle_steps: 71, min_clearance: 2.0412, buffer: 0.5, swept: false}
    metrics: {closest_obstacle: 2.2396, average_visibility: 6.6585, dispersion: 1.4141, characteristic_dimension: 4.5179, tortuosity: 1.9385, trap_depth: 7.7242, score: 0.5729}
  - name: wall_gap-hard-026
    dim: 2
    family: wall_gap
    tier: hard
    step_limit: 95
    start: {position: [40.777, 21.627], heading: 1.876}
    target: {center: [20.266, 44.838], radius: 2.0}
    obstacles:
      - {center: [39.266, 41.379], radius: 3.0}
      - {center: [37.018, 39.393], radius: 3.0}
      - {center: [34.769, 37.406], radius: 3.0}
      - {center: [32.521, 35.419], radius: 3.0}
      - {center: [30.273, 33.433], radius: 3.0}
      - {center: [28.025, 31.446], radius: 3.0}
      - {center: [25.777, 29.46], radius: 3.0}
      - {center: [23.529, 27.473], radius: 3.0}
      - {center: [21.281, 25.487], radius: 3.0}
      - {center: [19.033, 23.5], radius: 3.0}
      - {center: [16.785, 21.513], radius: 3.0}
      - {center: [14.537, 19.527], radius: 3.0}
      - {center: [12.289, 17.54], radius: 3.0}
      - {center: [10.041, 15.554], radius: 3.0}
      - {center: [7.793, 13.567], radius: 3.0}
      - {center: [5.545, 11.581], radius: 3.0}
      - {center: [3.297, 9.594], radius: 3.0}
      - {center: [1.049, 7.608], radius: 3.0}
      - {center: [47.134, 48.332], radius: 3.0}
    oracle: {waypoints: [[40.777, 21.627], [45.375, 41.375], [45.0, 42.75], [43.875, 44.125], [41.5, 46.75], [39.0, 47.375], [20.266, 44.838]], planned_length: 48.4999, driven_length: 47.2204, optimal_time: 15.7401, step_limit: 95, oracle_steps: 52, min_clearance: 1.963, buffer: 0.5, swept: false}
    metrics: {closest_obstacle: 2.2399, average_visibility: 6.1477, dispersion: 2.8513, characteristic_dimension: 4.5153, tortuosity: 1.5658, trap_depth: 4.3539, score: 0.5315}
  - name: wall_gap-hard-027
    dim: 2
    family: wall_gap
    tier: hard
    step_limit: 73
    start: {position: [38.169, 35.795], heading: -2.999}
    target: {center: [6.275, 36.274], radius: 2.0}
    obstacles:
      - {center: [20.08, 39.284], radius: 3.0}
      - {center: [20.035, 36.284], radius: 3.0}
      - {center: [19.99, 33.284], radius: 3.0}
      - {center: [19.945, 30.285], radius: 3.0}
      - {center: [19.9, 27.285], radius: 3.0}
      - {center: [19.855, 24.285], radius: 3.0}
      - {center: [19.81, 21.286], radius: 3.0}
      - {center: [19.765, 18.286], radius: 3.0}
      - {center: [19.72, 15.286], radius: 3.0}
      - {center: [19.675, 12.287], radius: 3.0}
      - {center: [19.63, 9.287], radius: 3.0}
      - {center: [19.585, 6.287], radius: 3.0}
      - {center: [19.54, 3.288], radius: 3.0}
      - {center: [19.495, 0.288], radius: 3.0}
      - {center: [20.238, 49.782], radius: 3.0}
    oracle: {waypoints: [[38.169, 35.795], [22.0, 44.5], [18.0, 44.625], [16.0, 43.75], [6.275, 36.274]], planned_length: 36.8148, driven_length: 36.0821, optimal_time: 12.0274, step_limit: 73, oracle_steps: 39, min_clearance: 1.7911, buffer: 0.5, swept: false}
    metrics: {closest_obstacle: 2.2255, average_visibility: 6.5253, dispersion: 2.0268, characteristic_dimension: 4.5011, tortuosity: 1.1542, trap_depth: 0.5085, score: 0.3765}
  - name: wall_gap-hard-028
    dim: 2
    family: wall_gap
    tier: hard
    step_limit: 107
    start: {position: [12.408, 23.445], heading: 0.107}
    target: {center: [42.291, 30.899], radius: 2.0}
    obstacles:
      - {center: [31.876, 13.243], radius: 3.0}
      - {center: [31.15, 16.154], radius: 3.0}
      - {center: [30.424, 19.065], radius: 3.0}
      - {center: [29.698, 21.976], radius: 3.0}
      - {center: [28.972, 24.886], radius: 3.0}
      - {center: [28.246, 27.797], radius: 3.0}
      - {center: [27.52, 30.708], radius: 3.0}
      - {center: [26.794, 33.619], radius: 3.0}
      - {center: [26.068, 36.53], radius: 3.0}
      - {center: [25.342, 39.44], radius: 3.0}
      - {center: [24.616, 42.351], radius: 3.0}
      - {center: [23.89, 45.262], radius: 3.0}
      - {center: [23.164, 48.173], radius: 3.0}
      - {center: [34.417, 3.055], radius: 3.0}
      - {center: [35.143, 0.144], radius: 3.0}
    oracle: {waypoints: [[12.408, 23.445], [28.5, 8.25], [30.625, 7.5], [34.5, 8.5], [35.875, 8.875], [42.375, 17.375], [42.291, 30.899]], planned_length: 54.0377, driven_length: 53.2105, optimal_time: 17.7368, step_limit: 107, oracle_steps: 60, min_clearance: 1.9494, buffer: 0.5, swept: false}
    metrics: {closest_obstacle: 2.2494, average_visibility: 6.6449, dispersion: 1.4954, characteristic_dimension: 4.5921, tortuosity: 1.7545, trap_depth: 5.774, score: 0.5353}
  - name: wall_gap-hard-029
    dim: 2
    family: wall_gap
    tier: hard
    step_limit: 85
    start: {position: [34.271, 44.145], heading: -2.127}
    target: {center: [27.847, 10.422], radius: 2.0}
    obstacles:
      - {center: [48.173, 23.05], radius: 3.0}
      - {center: [37.858, 25.015], radius: 3.0}
      - {center: [34.911, 25.576], radius: 3.0}
      - {center: [31.964, 26.137], radius: 3.0}
      - {center: [29.017, 26.699], radius: 3.0}
      - {center: [26.07, 27.26], radius: 3.0}
      - {center: [23.123, 27.821], radius: 3.0}
      - {center: [20.176, 28.383], radius: 3.0}
      - {center: [17.229, 28.944], radius: 3.0}
      - {center: [14.282, 29.506], radius: 3.0}
      - {center: [11.335, 30.067], radius: 3.0}
      - {center: [8.388, 30.628], radius: 3.0}
      - {center: [5.441, 31.19], radius: 3.0}
      - {center: [2.494, 31.751], radius: 3.0}
    oracle: {waypoints: [[34.271, 44.145], [43.5, 26.875], [42.75, 22.75], [42.5, 21.125], [28.625, 10.375], [27.847, 10.422]], planned_length: 43.7496, driven_length: 42.4321, optimal_time: 14.144, step_limit: 85, oracle_steps: 48, min_clearance: 2.0995, buffer: 0.5, swept: false}
    metrics: {closest_obstacle: 2.2189, average_visibility: 6.592, dispersion: 1.7955, characteristic_dimension: 4.6462, tortuosity: 1.2744, trap_depth: 1.4182, score: 0.4034}
  - name: wall_gap-hard-030
    dim: 2
    family: wall_gap
    tier: hard
    step_limit: 84
    start: {position: [7.193, 34.788], heading: -0.312}
    target: {center: [41.46, 29.82], radius: 2.0}
    obstacles:
      - {center: [29.106, 48.428], radius: 3.0}
      - {center: [27.599, 38.036], radius: 3.0}
      - {center: [27.169, 35.067], radius: 3.0}
      - {center: [26.738, 32.098], radius: 3.0}
      - {center: [26.308, 29.129], radius: 3.0}
      - {center: [25.877, 26.16], radius: 3.0}
      - {center: [25.447, 23.191], radius: 3.0}
      - {center: [25.017, 20.222], radius: 3.0}
      - {center: [24.586, 17.254], radius: 3.0}
      - {center: [24.156, 14.285], radius: 3.0}
      - {center: [23.725, 11.316], radius: 3.0}
      - {center: [23.295, 8.347], radius: 3.0}
      - {center: [22.864, 5.378], radius: 3.0}
      - {center: [22.434, 2.409], radius: 3.0}
    oracle: {waypoints: [[7.193, 34.788], [25.875, 43.625], [29.625, 43.125], [31.375, 42.75], [41.375, 30.625], [41.46, 29.82]], planned_length: 42.7658, driven_length: 41.666, optimal_time: 13.8887, step_limit: 84, oracle_steps: 46, min_clearance: 1.8743, buffer: 0.5, swept: false}
    metrics: {closest_obstacle: 2.1891, average_visibility: 6.5963, dispersion: 1.7225, characteristic_dimension: 4.585, tortuosity: 1.2351, trap_depth: 1.2275, score: 0.3949}
  - name: wall_gap-hard-031
    dim: 2
    family: wall_gap
    tier: hard
    step_limit: 72
    start: {position: [42.27, 34.213], heading: 2.677}
    target: {center: [10.772, 34.499], radius: 2.0}
    obstacles:
      - {center: [29.256, 38.079], radius: 3.0}
      - {center: [29.229, 35.08], radius: 3.0}
      - {center: [29.201, 32.08], radius: 3.0}
      - {center: [29.174, 29.08], radius: 3.0}
      - {center: [29.147, 26.08], radius: 3.0}
      - {center: [29.119, 23.08], radius: 3.0}
      - {center: [29.092, 20.08], radius: 3.0}
      - {center: [29.065, 17.08], radius: 3.0}
      - {center: [29.038, 14.08], radius: 3.0}
      - {center: [29.01, 11.081], radius: 3.0}
      - {center: [28.983, 8.081], radius: 3.0}
      - {center: [28.956, 5.081], radius: 3.0}
      - {center: [28.928, 2.081], radius: 3.0}
      - {center: [29.352, 48.579], radius: 3.0}
    oracle: {waypoints: [[42.27, 34.213], [32.375, 43.25], [30.75, 43.375], [27.0, 43.375], [10.772, 34.499]], planned_length: 37.2773, driven_length: 35.9389, optimal_time: 11.9796, step_limit: 72, oracle_steps: 39, min_clearance: 2.0231, buffer: 0.5, swept: false}
    metrics: {closest_obstacle: 2.2041, average_visibility: 6.5358, dispersion: 1.9603, characteristic_dimension: 4.5026, tortuosity: 1.1834, trap_depth: 0.4583, score: 0.3779}
  - name: wall_gap-hard-032
    dim: 2
    family: wall_gap
    tier: hard
    step_limit: 159
    start: {position: [5.871, 11.104], heading: 1.142}
    target: {center: [11.188, 43.027], radius: 2.0}
    obstacles:
      - {center: [36.597, 23.193], radius: 3.0}
      - {center: [33.638, 23.686], radius: 3.0}
      - {center: [30.679, 24.179], radius: 3.0}
      - {center: [27.719, 24.672], radius: 3.0}
      - {center: [24.76, 25.164], radius: 3.0}
      - {center: [21.801, 25.657], radius: 3.0}
      - {center: [18.842, 26.15], radius: 3.0}
      - {center: [15.883, 26.643], radius: 3.0}
      - {center: [12.923, 27.136], radius: 3.0}
      - {center: [9.964, 27.629], radius: 3.0}
      - {center: [7.005, 28.122], radius: 3.0}
      - {center: [4.046, 28.615], radius: 3.0}
      - {center: [1.086, 29.108], radius: 3.0}
      - {center: [46.954, 21.468], radius: 3.0}
      - {center: [49.914, 20.975], radius: 3.0}
    oracle: {waypoints: [[5.871, 11.104], [38.875, 17.625], [40.5, 18.625], [41.375, 19.75], [42.0, 23.5], [42.25, 25.25], [41.25, 27.0], [17.875, 43.125], [11.188, 43.027]], planned_length: 79.6454, driven_length: 79.2557, optimal_time: 26.4186, step_limit: 159, oracle_steps: 88, min_clearance: 1.9622, buffer: 0.5, swept: false}
    metrics: {closest_obstacle: 2.2218, average_visibility: 6.6852, dispersion: 1.475, characteristic_dimension: 4.6145, tortuosity: 2.461, trap_depth: 16.9988, score: 0.5908}
  - name: wall_gap-hard-033
    dim: 2
    family: wall_gap
    tier: hard
    step_limit: 88
    start: {position: [19.66, 7.258], heading: 1.491}
    target: {center: [16.699, 42.188], radius: 2.0}
    obstacles:
      - {center: [0.445, 23.698], radius: 3.0}
      - {center: [10.908, 24.585], radius: 3.0}
      - {center: [13.897, 24.838], radius: 3.0}
      - {center: [16.886, 25.091], radius: 3.0}
      - {center: [19.876, 25.345], radius: 3.0}
      - {center: [22.865, 25.598], radius: 3.0}
      - {center: [25.854, 25.852], radius: 3.0}
      - {center: [28.843, 26.105], radius: 3.0}
      - {center: [31.833, 26.358], radius: 3.0}
      - {center: [34.822, 26.612], radius: 3.0}
      - {center: [37.811, 26.865], radius: 3.0}
      - {center: [40.801, 27.118], radius: 3.0}
      - {center: [43.79, 27.372], radius: 3.0}
      - {center: [46.779, 27.625], radius: 3.0}
      - {center: [49.768, 27.879], radius: 3.0}
    oracle: {waypoints: [[19.66, 7.258], [6.0, 21.25], [5.75, 23.0], [5.5, 26.75], [6.125, 28.25], [16.699, 42.188]], planned_length: 44.2005, driven_length: 43.6248, optimal_time: 14.5416, step_limit: 88, oracle_steps: 48, min_clearance: 2.0091, buffer: 0.5, swept: false}
    metrics: {closest_obstacle: 2.2478, average_visibility: 6.5919, dispersion: 1.6854, characteristic_dimension: 4.529, tortuosity: 1.2609, trap_depth: 1.4337, score: 0.401}
  - name: wall_gap-hard-034
    dim: 2
    family: wall_gap
    tier: hard
    step_limit: 136
    start: {position: [39.135, 21.456], heading: -2.812}
    target: {center: [10.818, 11.067], radius: 2.0}
    obstacles:
      - {center: [19.448, 38.697], radius: 3.0}
      - {center: [20.481, 35.88], radius: 3.0}
      - {center: [21.515, 33.064], radius: 3.0}
      - {center: [22.548, 30.247], radius: 3.0}
      - {center: [23.581, 27.431], radius: 3.0}
      - {center: [24.615, 24.614], radius: 3.0}
      - {center: [25.648, 21.798], radius: 3.0}
      - {center: [26.681, 18.982], radius: 3.0}
      - {center: [27.714, 16.165], radius: 3.0}
      - {center: [28.748, 13.349], radius: 3.0}
      - {center: [29.781, 10.532], radius: 3.0}
      - {center: [30.814, 7.716], radius: 3.0}
      - {center: [31.848, 4.899], radius: 3.0}
      - {center: [32.881, 2.083], radius: 3.0}
      - {center: [15.831, 48.554], radius: 3.0}
    oracle: {waypoints: [[39.135, 21.456], [23.875, 42.75], [22.5, 43.875], [20.25, 44.625], [16.625, 43.25], [14.875, 42.625], [10.875, 33.625], [10.818, 11.067]], planned_length: 68.4879, driven_length: 67.9214, optimal_time: 22.6405, step_limit: 136, oracle_steps: 76, min_clearance: 2.0291, buffer: 0.5, swept: false}
    metrics: {closest_obstacle: 2.2416, average_visibility: 6.6405, dispersion: 1.44, characteristic_dimension: 4.5099, tortuosity: 2.2706, trap_depth: 11.1481, score: 0.5865}
  - name: wall_gap-hard-035
    dim: 2
    family: wall_gap
    tier: hard
    step_limit: 151
    start: {position: [22.66, 10.316], heading: 1.94}
    target: {center: [8.141, 37.737], radius: 2.0}
    obstacles:
      - {center: [38.507, 38.181], radius: 3.0}
      - {center: [35.856, 36.777], radius: 3.0}
      - {center: [33.205, 35.373], radius: 3.0}
      - {center: [30.554, 33.969], radius: 3.0}
      - {center: [27.902, 32.566], radius: 3.0}
      - {center: [25.251, 31.162], radius: 3.0}
      - {center: [22.6, 29.758], radius: 3.0}
      - {center: [19.949, 28.354], radius: 3.0}
      - {center: [17.297, 26.95], radius: 3.0}
      - {center: [14.646, 25.546], radius: 3.0}
      - {center: [11.995, 24.143], radius: 3.0}
      - {center: [9.343, 22.739], radius: 3.0}
      - {center: [6.692, 21.335], radius: 3.0}
      - {center: [4.041, 19.931], radius: 3.0}
      - {center: [1.39, 18.527], radius: 3.0}
      - {center: [47.787, 43.094], radius: 3.0}
    oracle: {waypoints: [[22.66, 10.316], [43.875, 35.5], [44.5, 37.875], [44.0, 39.125], [42.0, 42.75], [40.5, 43.875], [37.625, 44.125], [8.141, 37.737]], planned_length: 75.8001, driven_length: 75.3375, optimal_time: 25.1125, step_limit: 151, oracle_steps: 82, min_clearance: 2.0216, buffer: 0.5, swept: false}
    metrics: {closest_obstacle: 2.2332, average_visibility: 6.6278, dispersion: 1.7246, characteristic_dimension: 4.5371, tortuosity: 2.443, trap_depth: 16.3266, score: 0.5977}
  - name: wall_gap-hard-036
    dim: 2
    family: wall_gap
    tier: hard
    step_limit: 109
    start: {position: [11.976, 32.446], heading: -0.447}
    target: {center: [39.861, 11.186], radius: 2.0}
    obstacles:
      - {center: [18.336, 9.105], radius: 3.0}
      - {center: [20.155, 11.491], radius: 3.0}
      - {center: [21.974, 13.877], radius: 3.0}
      - {center: [23.793, 16.262], radius: 3.0}
      - {center: [25.611, 18.648], radius: 3.0}
      - {center: [27.43, 21.034], radius: 3.0}
      - {center: [29.249, 23.42], radius: 3.0}
      - {center: [31.068, 25.805], radius: 3.0}
      - {center: [32.887, 28.191], radius: 3.0}
      - {center: [34.706, 30.577], radius: 3.0}
      - {center: [36.525, 32.962], radius: 3.0}
      - {center: [38.344, 35.348], radius: 3.0}
      - {center: [40.162, 37.734], radius: 3.0}
      - {center: [41.981, 40.12], radius: 3.0}
      - {center: [43.8, 42.505], radius: 3.0}
      - {center: [45.619, 44.891], radius: 3.0}
      - {center: [47.438, 47.277], radius: 3.0}
      - {center: [49.257, 49.663], radius: 3.0}
      - {center: [11.97, 0.755], radius: 3.0}
    oracle: {waypoints: [[11.976, 32.446], [12.625, 7.25], [13.5, 6.25], [16.75, 3.75], [18.875, 3.125], [39.861, 11.186]], planned_length: 55.3294, driven_length: 54.3647, optimal_time: 18.1216, step_limit: 109, oracle_steps: 61, min_clearance: 2.1261, buffer: 0.5, swept: false}
    metrics: {closest_obstacle: 2.2116, average_visibility: 6.4961, dispersion: 1.8296, characteristic_dimension: 4.5721, tortuosity: 1.5779, trap_depth: 6.0889, score: 0.5441}
  - name: wall_gap-hard-037
    dim: 2
    family: wall_gap
    tier: hard
    step_limit: 144
    start: {position: [41.771, 8.288], heading: 2.951}
    target: {center: [9.888, 15.683], radius: 2.0}
    obstacles:
      - {center: [29.226, 36.726], radius: 3.0}
      - {center: [28.548, 33.804], radius: 3.0}
      - {center: [27.87, 30.882], radius: 3.0}
      - {center: [27.192, 27.959], radius: 3.0}
      - {center: [26.514, 25.037], radius: 3.0}
      - {center: [25.837, 22.114], radius: 3.0}
      - {center: [25.159, 19.192], radius: 3.0}
      - {center: [24.481, 16.269], radius: 3.0}
      - {center: [23.803, 13.347], radius: 3.0}
      - {center: [23.125, 10.425], radius: 3.0}
      - {center: [22.447, 7.502], radius: 3.0}
      - {center: [21.769, 4.58], radius: 3.0}
      - {center: [21.092, 1.657], radius: 3.0}
      - {center: [31.598, 46.955], radius: 3.0}
      - {center: [32.276, 49.877], radius: 3.0}
    oracle: {waypoints: [[41.771, 8.288], [34.625, 39.375], [33.375, 41.125], [29.25, 42.125], [27.5, 42.5], [25.0, 41.0], [9.875, 15.875], [9.888, 15.683]], planned_length: 72.5168, driven_length: 71.5957, optimal_time: 23.8652, step_limit: 144, oracle_steps: 80, min_clearance: 2.083, buffer: 0.5, swept: false}
    metrics: {closest_obstacle: 2.2473, average_visibility: 6.6461, dispersion: 1.4452, characteristic_dimension: 4.6113, tortuosity: 2.2156, trap_depth: 13.9921, score: 0.5829}
  - name: wall_gap-hard-038
    dim: 2
    family: wall_gap
    tier: hard
    step_limit: 61
    start: {position: [7.171, 42.495], heading: -2.054}
    target: {center: [6.273, 11.086], radius: 2.0}
    obstacles:
      - {center: [10.515, 28.094], radius: 3.0}
      - {center: [13.514, 28.008], radius: 3.0}
      - {center: [16.513, 27.922], radius: 3.0}
      - {center: [19.512, 27.837], radius: 3.0}
      - {center: [22.511, 27.751], radius: 3.0}
      - {center: [25.509, 27.665], radius: 3.0}
      - {center: [28.508, 27.58], radius: 3.0}
      - {center: [31.507, 27.494], radius: 3.0}
      - {center: [34.506, 27.408], radius: 3.0}
      - {center: [37.504, 27.322], radius: 3.0}
      - {center: [40.503, 27.237], radius: 3.0}
      - {center: [43.502, 27.151], radius: 3.0}
      - {center: [46.501, 27.065], radius: 3.0}
      - {center: [49.5, 26.979], radius: 3.0}
      - {center: [0.02, 28.394], radius: 3.0}
    oracle: {waypoints: [[7.171, 42.495], [5.25, 26.5], [6.273, 11.086]], planned_length: 31.5579, driven_length: 30.2335, optimal_time: 10.0778, step_limit: 61, oracle_steps: 31, min_clearance: 2.1838, buffer: 0.5, swept: false}
    metrics: {closest_obstacle: 2.0374, average_visibility: 6.4491, dispersion: 3.0312, characteristic_dimension: 4.5036, tortuosity: 1.0043, trap_depth: 0.0, score: 0.3713}
  - name: wall_gap-hard-039
    dim: 2
    family: wall_gap
    tier: hard
    step_limit: 95
    start: {position: [33.587, 21.4], heading: 2.017}
    target: {center: [13.11, 43.752], radius: 2.0}
    obstacles:
      - {center: [30.26, 42.346], radius: 3.0}
      - {center: [28.048, 40.319], radius: 3.0}
      - {center: [25.836, 38.293], radius: 3.0}
      - {center: [23.624, 36.266], radius: 3.0}
      - {center: [21.412, 34.24], radius: 3.0}
      - {center: [19.2, 32.213], radius: 3.0}
      - {center: [16.988, 30.187], radius: 3.0}
      - {center: [14.776, 28.16], radius: 3.0}
      - {center: [12.564, 26.134], radius: 3.0}
      - {center: [10.352, 24.107], radius: 3.0}
      - {center: [8.14, 22.081], radius: 3.0}
      - {center: [5.928, 20.054], radius: 3.0}
      - {center: [3.716, 18.027], radius: 3.0}
      - {center: [1.504, 16.001], radius: 3.0}
      - {center: [38.003, 49.439], radius: 3.0}
    oracle: {waypoints: [[33.587, 21.4], [36.125, 43.625], [35.125, 44.75], [32.75, 47.375], [31.375, 48.25], [28.625, 48.125], [13.11, 43.752]], planned_length: 47.9167, driven_length: 47.3725, optimal_time: 15.7908, step_limit: 95, oracle_steps: 53, min_clearance: 2.2046, buffer: 0.5, swept: false}
    metrics: {closest_obstacle: 2.2214, average_visibility: 6.1283, dispersion: 2.4663, characteristic_dimension: 4.5099, tortuosity: 1.5807, trap_depth: 4.7582, score: 0.5353}
  - name: wall_gap-hard-040
    dim: 2
    family: wall_gap
    tier: hard
    step_limit: 75
    start: {position: [32.028, 13.162], heading: 1.684}
    target: {center: [41.961, 43.839], radius: 2.0}
    obstacles:
      - {center: [39.937, 24.635], radius: 3.0}
      - {center: [37.083, 25.559], radius: 3.0}
      - {center: [34.229, 26.483], radius: 3.0}
      - {center: [31.375, 27.408], radius: 3.0}
      - {center: [28.521, 28.332], radius: 3.0}
      - {center: [25.667, 29.256], radius: 3.0}
      - {center: [22.812, 30.18], radius: 3.0}
      - {center: [19.958, 31.104], radius: 3.0}
      - {center: [17.104, 32.028], radius: 3.0}
      - {center: [14.25, 32.953], radius: 3.0}
      - {center: [11.396, 33.877], radius: 3.0}
      - {center: [8.542, 34.801], radius: 3.0}
      - {center: [5.688, 35.725], radius: 3.0}
      - {center: [2.834, 36.649], radius: 3.0}
      - {center: [49.926, 21.4], radius: 3.0}
    oracle: {waypoints: [[32.028, 13.162], [43.75, 20.0], [44.5, 21.625], [45.875, 25.75], [41.961, 43.839]], planned_length: 38.2161, driven_length: 37.1208, optimal_time: 12.3736, step_limit: 75, oracle_steps: 42, min_clearance: 1.9485, buffer: 0.5, swept: false}
    metrics: {closest_obstacle: 2.2201, average_visibility: 6.454, dispersion: 2.4935, characteristic_dimension: 4.5271, tortuosity: 1.1852, trap_depth: 0.0031, score: 0.3794}
  - name: wall_gap-hard-041
    dim: 2
    family: wall_gap
    tier: hard
    step_limit: 79
    start: {position: [6.58, 38.432], heading: -0.001}
    target: {center: [36.806, 27.427], radius: 2.0}
    obstacles:
      - {center: [25.035, 49.28], radius: 3.0}
      - {center: [21.442, 39.414], radius: 3.0}
      - {center: [20.416, 36.595], radius: 3.0}
      - {center: [19.389, 33.776], radius: 3.0}
      - {center: [18.363, 30.957], radius: 3.0}
      - {center: [17.336, 28.138], radius: 3.0}
      - {center: [16.31, 25.319], radius: 3.0}
      - {center: [15.284, 22.5], radius: 3.0}
      - {center: [14.257, 19.681], radius: 3.0}
      - {center: [13.231, 16.862], radius: 3.0}
      - {center: [12.204, 14.043], radius: 3.0}
      - {center: [11.178, 11.224], radius: 3.0}
      - {center: [10.151, 8.405], radius: 3.0}
      - {center: [9.125, 5.586], radius: 3.0}
      - {center: [8.098, 2.767], radius: 3.0}
    oracle: {waypoints: [[6.58, 38.432], [20.375, 45.375], [24.5, 43.875], [26.0, 43.25], [36.806, 27.427]], planned_length: 40.6188, driven_length: 39.3255, optimal_time: 13.1085, step_limit: 79, oracle_steps: 43, min_clearance: 2.0809, buffer: 0.5, swept: false}
    metrics: {closest_obstacle: 2.2376, average_visibility: 6.5199, dispersion: 1.9878, characteristic_dimension: 4.508, tortuosity: 1.2627, trap_depth: 0.8965, score: 0.397}
  - name: wall_gap-hard-042
    dim: 2
    family: wall_gap
    tier: hard
    step_limit: 150
    start: {position: [14.178, 36.814], heading: -2.141}
    target: {center: [6.773, 6.089], radius: 2.0}
    obstacles:
      - {center: [46.289, 10.874], radius: 3.0}
      - {center: [49.205, 10.172], radius: 3.0}
      - {center: [36.081, 13.335], radius: 3.0}
      - {center: [33.164, 14.038], radius: 3.0}
      - {center: [30.248, 14.741], radius: 3.0}
      - {center: [27.331, 15.444], radius: 3.0}
      - {center: [24.415, 16.146], radius: 3.0}
      - {center: [21.498, 16.849], radius: 3.0}
      - {center: [18.582, 17.552], radius: 3.0}
      - {center: [15.666, 18.255], radius: 3.0}
      - {center: [12.749, 18.958], radius: 3.0}
      - {center: [9.833, 19.661], radius: 3.0}
      - {center: [6.916, 20.364], radius: 3.0}
      - {center: [4.0, 21.067], radius: 3.0}
      - {center: [1.083, 21.77], radius: 3.0}
    oracle: {waypoints: [[14.178, 36.814], [40.0, 17.875], [41.375, 16.25], [41.75, 14.625], [41.375, 12.875], [40.5, 9.25], [34.875, 6.125], [6.773, 6.089]], planned_length: 75.8748, driven_length: 74.7367, optimal_time: 24.9122, step_limit: 150, oracle_steps: 83, min_clearance: 1.9374, buffer: 0.5, swept: false}
    metrics: {closest_obstacle: 2.2464, average_visibility: 6.6532, dispersion: 2.177, characteristic_dimension: 4.5996, tortuosity: 2.4007, trap_depth: 16.1253, score: 0.604}
  - name: wall_gap-hard-043
    dim: 2
    family: wall_gap
    tier: hard
    step_limit: 119
    start: {position: [20.996, 8.487], heading: 1.144}
    target: {center: [23.985, 44.183], radius: 2.0}
    obstacles:
      - {center: [39.231, 27.639], radius: 3.0}
      - {center: [36.241, 27.89], radius: 3.0}
      - {center: [33.252, 28.14], radius: 3.0}
      - {center: [30.262, 28.39], radius: 3.0}
      - {center: [27.273, 28.641], radius: 3.0}
      - {center: [24.283, 28.891], radius: 3.0}
      - {center: [21.294, 29.141], radius: 3.0}
      - {center: [18.304, 29.392], radius: 3.0}
      - {center: [15.314, 29.642], radius: 3.0}
      - {center: [12.325, 29.892], radius: 3.0}
      - {center: [9.335, 30.142], radius: 3.0}
      - {center: [6.346, 30.393], radius: 3.0}
      - {center: [3.356, 30.643], radius: 3.0}
      - {center: [0.367, 30.893], radius: 3.0}
      - {center: [49.694, 26.763], radius: 3.0}
    oracle: {waypoints: [[20.996, 8.487], [43.25, 23.125], [44.25, 24.5], [44.625, 28.5], [44.625, 30.375], [43.5, 31.875], [26.875, 44.125], [23.985, 44.183]], planned_length: 59.6457, driven_length: 59.0847, optimal_time: 19.6949, step_limit: 119, oracle_steps: 65, min_clearance: 1.9053, buffer: 0.5, swept: false}
    metrics: {closest_obstacle: 2.2099, average_visibility: 6.6358, dispersion: 1.5833, characteristic_dimension: 4.531, tortuosity: 1.6651, trap_depth: 7.2805, score: 0.5635}
  - name: wall_gap-hard-044
    dim: 2
    family: wall_gap
    tier: hard
    step_limit: 121
    start: {position: [15.671, 39.608], heading: -0.944}
    target: {center: [25.24, 6.449], radius: 2.0}
    obstacles:
      - {center: [48.738, 28.322], radius: 3.0}
      - {center: [38.649, 25.41], radius: 3.0}
      - {center: [35.767, 24.579], radius: 3.0}
      - {center: [32.885, 23.747], radius: 3.0}
      - {center: [30.002, 22.915], radius: 3.0}
      - {center: [27.12, 22.083], radius: 3.0}
      - {center: [24.237, 21.251], radius: 3.0}
      - {center: [21.355, 20.42], radius: 3.0}
      - {center: [18.473, 19.588], radius: 3.0}
      - {center: [15.59, 18.756], radius: 3.0}
      - {center: [12.708, 17.924], radius: 3.0}
      - {center: [9.826, 17.092], radius: 3.0}
      - {center: [6.943, 16.261], radius: 3.0}
      - {center: [4.061, 15.429], radius: 3.0}
      - {center: [1.178, 14.597], radius: 3.0}
    oracle: {waypoints: [[15.671, 39.608], [42.25, 30.25], [43.25, 28.5], [44.375, 24.375], [43.75, 22.25], [39.625, 19.125], [25.24, 6.449]], planned_length: 61.0327, driven_length: 60.2622, optimal_time: 20.0874, step_limit: 121, oracle_steps: 67, min_clearance: 1.9714, buffer: 0.5, swept: false}
    metrics: {closest_obstacle: 2.2484, average_visibility: 6.605, dispersion: 1.5854, characteristic_dimension: 4.5507, tortuosity: 1.7684, trap_depth: 8.2151, score: 0.5687}
  - name: wall_gap-hard-045
    dim: 2
    family: wall_gap
    tier: hard
    step_limit: 82
    start: {position: [8.058, 44.88], heading: -1.112}
    target: {center: [23.475, 14.333], radius: 2.0}
    obstacles:
      - {center: [10.63, 27.618], radius: 3.0}
      - {center: [13.308, 28.969], radius: 3.0}
      - {center: [15.986, 30.321], radius: 3.0}
      - {center: [18.665, 31.673], radius: 3.0}
      - {center: [21.343, 33.024], radius: 3.0}
      - {center: [24.021, 34.376], radius: 3.0}
      - {center: [26.699, 35.728], radius: 3.0}
      - {center: [29.378, 37.079], radius: 3.0}
      - {center: [32.056, 38.431], radius: 3.0}
      - {center: [34.734, 39.783], radius: 3.0}
      - {center: [37.412, 41.134], radius: 3.0}
      - {center: [40.091, 42.486], radius: 3.0}
      - {center: [42.769, 43.838], radius: 3.0}
      - {center: [45.447, 45.189], radius: 3.0}
      - {center: [48.125, 46.541], radius: 3.0}
      - {center: [1.256, 22.887], radius: 3.0}
    oracle: {waypoints: [[8.058, 44.88], [4.625, 28.125], [5.125, 26.875], [7.0, 23.25], [21.125, 14.375], [23.475, 14.333]], planned_length: 41.5627, driven_length: 40.8515, optimal_time: 13.6172, step_limit: 82, oracle_steps: 45, min_clearance: 1.9903, buffer: 0.5, swept: false}
    metrics: {closest_obstacle: 2.2318, average_visibility: 6.5153, dispersion: 2.2976, characteristic_dimension: 4.5263, tortuosity: 1.2147, trap_depth: 0.5735, score: 0.3906}
  - name: wall_gap-hard-046
    dim: 2
    family: wall_gap
    tier: hard
    step_limit: 71
    start: {position: [35.0, 44.308], heading: -1.619}
    target: {center: [38.857, 12.889], radius: 2.0}
    obstacles:
      - {center: [49.493, 32.593], radius: 3.0}
      - {center: [39.071, 31.313], radius: 3.0}
      - {center: [36.093, 30.948], radius: 3.0}
      - {center: [33.115, 30.582], radius: 3.0}
      - {center: [30.138, 30.217], radius: 3.0}
      - {center: [27.16, 29.851], radius: 3.0}
      - {center: [24.183, 29.486], radius: 3.0}
      - {center: [21.205, 29.12], radius: 3.0}
      - {center: [18.227, 28.755], radius: 3.0}
      - {center: [15.25, 28.389], radius: 3.0}
      - {center: [12.272, 28.024], radius: 3.0}
      - {center: [9.294, 27.658], radius: 3.0}
      - {center: [6.317, 27.293], radius: 3.0}
      - {center: [3.339, 26.927], radius: 3.0}
      - {center: [0.361, 26.562], radius: 3.0}
    oracle: {waypoints: [[35.0, 44.308], [44.0, 34.25], [44.5, 30.25], [44.625, 29.0], [38.857, 12.889]], planned_length: 35.8966, driven_length: 35.0349, optimal_time: 11.6783, step_limit: 71, oracle_steps: 38, min_clearance: 1.8782, buffer: 0.5, swept: false}
    metrics: {closest_obstacle: 2.2464, average_visibility: 6.5182, dispersion: 2.1793, characteristic_dimension: 4.5641, tortuosity: 1.134, trap_depth: 0.0349, score: 0.3644}
  - name: wall_gap-hard-047
    dim: 2
    family: wall_gap
    tier: hard
    step_limit: 61
    start: {position: [8.642, 42.834], heading: 0.341}
    target: {center: [40.653, 44.454], radius: 2.0}
    obstacles:
      - {center: [27.105, 49.931], radius: 3.0}
      - {center: [27.636, 39.445], radius: 3.0}
      - {center: [27.787, 36.448], radius: 3.0}
      - {center: [27.939, 33.452], radius: 3.0}
      - {center: [28.09, 30.456], radius: 3.0}
      - {center: [28.242, 27.46], radius: 3.0}
      - {center: [28.394, 24.464], radius: 3.0}
      - {center: [28.545, 21.468], radius: 3.0}
      - {center: [28.697, 18.471], radius: 3.0}
      - {center: [28.848, 15.475], radius: 3.0}
      - {center: [29.0, 12.479], radius: 3.0}
      - {center: [29.151, 9.483], radius: 3.0}
      - {center: [29.303, 6.487], radius: 3.0}
      - {center: [29.455, 3.491], radius: 3.0}
      - {center: [29.606, 0.494], radius: 3.0}
    oracle: {waypoints: [[8.642, 42.834], [29.25, 44.75], [40.653, 44.454]], planned_length: 32.1037, driven_length: 30.3753, optimal_time: 10.1251, step_limit: 61, oracle_steps: 31, min_clearance: 2.191, buffer: 0.5, swept: false}
    metrics: {closest_obstacle: 2.1332, average_visibility: 6.4451, dispersion: 2.9385, characteristic_dimension: 4.5132, tortuosity: 1.0016, trap_depth: 0.0, score: 0.3659}
  - name: wall_gap-hard-048
    dim: 2
    family: wall_gap
    tier: hard
    step_limit: 129
    start: {position: [20.73, 41.183], heading: -1.912}
    target: {center: [18.482, 6.751], radius: 2.0}
    obstacles:
      - {center: [49.574, 19.996], radius: 3.0}
      - {center: [39.096, 20.68], radius: 3.0}
      - {center: [36.102, 20.876], radius: 3.0}
      - {center: [33.109, 21.071], radius: 3.0}
      - {center: [30.115, 21.267], radius: 3.0}
      - {center: [27.121, 21.462], radius: 3.0}
      - {center: [24.128, 21.658], radius: 3.0}
      - {center: [21.134, 21.853], radius: 3.0}
      - {center: [18.141, 22.049], radius: 3.0}
      - {center: [15.147, 22.244], radius: 3.0}
      - {center: [12.153, 22.44], radius: 3.0}
      - {center: [9.16, 22.635], radius: 3.0}
      - {center: [6.166, 22.831], radius: 3.0}
      - {center: [3.172, 23.026], radius: 3.0}
      - {center: [0.179, 23.222], radius: 3.0}
    oracle: {waypoints: [[20.73, 41.183], [43.625, 24.625], [44.5, 23.0], [44.125, 18.375], [43.75, 16.875], [32.125, 6.875], [18.482, 6.751]], planned_length: 65.2649, driven_length: 64.1786, optimal_time: 21.3929, step_limit: 129, oracle_steps: 72, min_clearance: 1.9455, buffer: 0.5, swept: false}
    metrics: {closest_obstacle: 2.1989, average_visibility: 6.6837, dispersion: 1.673, characteristic_dimension: 4.5212, tortuosity: 1.8914, trap_depth: 9.6494, score: 0.5767}
  - name: wall_gap-hard-049
    dim: 2
    family: wall_gap
    tier: hard
    step_limit: 147
    start: {position: [27.506, 13.568], heading: 2.148}
    target: {center: [6.883, 35.946], radius: 2.0}
    obstacles:
      - {center: [37.127, 41.547], radius: 3.0}
      - {center: [34.921, 39.514], radius: 3.0}
      - {center: [32.715, 37.481], radius: 3.0}
      - {center: [30.509, 35.448], radius: 3.0}
      - {center: [28.303, 33.415], radius: 3.0}
      - {center: [26.097, 31.382], radius: 3.0}
      - {center: [23.891, 29.348], radius: 3.0}
      - {center: [21.685, 27.315], radius: 3.0}
      - {center: [19.479, 25.282], radius: 3.0}
      - {center: [17.273, 23.249], radius: 3.0}
      - {center: [15.067, 21.216], radius: 3.0}
      - {center: [12.861, 19.183], radius: 3.0}
      - {center: [10.655, 17.15], radius: 3.0}
      - {center: [8.449, 15.117], radius: 3.0}
      - {center: [6.242, 13.084], radius: 3.0}
      - {center: [4.036, 11.051], radius: 3.0}
      - {center: [1.83, 9.018], radius: 3.0}
      - {center: [44.848, 48.663], radius: 3.0}
    oracle: {waypoints: [[27.506, 13.568], [43.0, 40.25], [42.75, 43.25], [41.625, 44.375], [39.25, 47.0], [37.375, 47.625], [34.875, 47.125], [6.883, 35.946]], planned_length: 73.6634, driven_length: 73.3629, optimal_time: 24.4543, step_limit: 147, oracle_steps: 81, min_clearance: 2.0487, buffer: 0.5, swept: false}
    metrics: {closest_obstacle: 2.2334, average_visibility: 6.4712, dispersion: 1.8176, characteristic_dimension: 4.507, tortuosity: 2.4206, trap_depth: 14.7211, score: 0.6032}
