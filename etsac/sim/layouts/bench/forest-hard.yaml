layouts:
  - name: forest-hard-000
    dim: 2
    family: forest
    tier: hard
    step_limit: 129
    start: {position: [41.824, 21.401], heading: 2.184}
    target: {center: [18.99, 43.372], radius: 2.0}
    obstacles:
      - {center: [32.036, 42.56], radius: 1.473}
      - {center: [20.667, 18.379], radius: 1.056}
      - {center: [26.238, 46.958], radius: 1.907}
      - {center: [44.859, 42.895], radius: 2.292}
      - {center: [28.996, 23.348], radius: 1.984}
      - {center: [15.375, 25.778], radius: 1.397}
      - {center: [29.602, 32.778], radius: 1.178}
      - {center: [41.575, 36.346], radius: 1.257}
      - {center: [23.49, 34.494], radius: 1.652}
      - {center: [28.861, 14.796], radius: 1.567}
      - {center: [41.641, 30.775], radius: 1.205}
      - {center: [35.891, 26.999], radius: 1.206}
      - {center: [12.998, 32.243], radius: 2.024}
      - {center: [25.117, 40.829], radius: 1.28}
      - {center: [47.921, 36.137], radius: 1.946}
      - {center: [22.227, 26.188], radius: 2.322}
    oracle: {waypoints: [[41.824, 21.401], [31.375, 11.375], [29.375, 10.625], [27.125, 10.875], [18.625, 15.375], [17.375, 16.625], [11.625, 24.125], [8.375, 31.375], [8.375, 33.375], [9.375, 35.125], [18.99, 43.372]], planned_length: 64.345, driven_length: 64.1985, optimal_time: 21.3995, step_limit: 129, oracle_steps: 69, min_clearance: 2.2537, buffer: 1.0}
    metrics: {closest_obstacle: 2.5121, average_visibility: 6.6595, dispersion: 2.2703, characteristic_dimension: 9.5121, tortuosity: 2.0306, score: 0.4128}
  - name: forest-hard-001
    dim: 2
    family: forest
    tier: hard
    step_limit: 76
    start: {position: [43.099, 16.285], heading: 2.452}
    target: {center: [16.976, 38.611], radius: 2.0}
    obstacles:
      - {center: [48.311, 31.382], radius: 1.569}
      - {center: [41.161, 23.786], radius: 1.292}
      - {center: [35.457, 46.494], radius: 1.339}
      - {center: [37.979, 37.636], radius: 1.934}
      - {center: [34.004, 12.62], radius: 2.317}
      - {center: [22.118, 9.991], radius: 2.096}
      - {center: [10.992, 19.648], radius: 2.243}
      - {center: [18.386, 29.627], radius: 1.716}
      - {center: [22.334, 18.941], radius: 1.045}
      - {center: [33.403, 31.279], radius: 1.234}
      - {center: [25.606, 41.998], radius: 2.211}
      - {center: [30.61, 23.278], radius: 2.143}
    oracle: {waypoints: [[43.099, 16.285], [28.625, 18.875], [27.125, 20.125], [22.625, 26.875], [22.625, 30.875], [21.625, 32.375], [16.976, 38.611]], planned_length: 38.35, driven_length: 37.9007, optimal_time: 12.6336, step_limit: 76, oracle_steps: 40, min_clearance: 1.9121, buffer: 1.0}
    metrics: {closest_obstacle: 2.5036, average_visibility: 6.4976, dispersion: 3.6774, characteristic_dimension: 6.2304, tortuosity: 1.116, score: 0.4318}
  - name: forest-hard-002
    dim: 2
    family: forest
    tier: hard
    step_limit: 86
    start: {position: [37.792, 7.174], heading: 1.643}
    target: {center: [34.485, 37.875], radius: 2.0}
    obstacles:
      - {center: [31.831, 11.807], radius: 1.061}
      - {center: [45.93, 18.335], radius: 1.201}
      - {center: [35.476, 17.277], radius: 2.127}
      - {center: [21.16, 32.928], radius: 2.289}
      - {center: [31.252, 33.375], radius: 1.921}
      - {center: [45.455, 12.798], radius: 1.299}
      - {center: [44.168, 32.019], radius: 1.425}
      - {center: [28.158, 19.85], radius: 1.089}
      - {center: [25.865, 26.577], radius: 1.286}
      - {center: [38.049, 33.616], radius: 1.722}
      - {center: [36.612, 27.409], radius: 1.533}
      - {center: [18.66, 10.496], radius: 1.576}
      - {center: [42.663, 25.665], radius: 1.282}
      - {center: [18.212, 24.39], radius: 2.349}
      - {center: [25.349, 14.224], radius: 2.108}
      - {center: [17.18, 16.54], radius: 1.133}
    oracle: {waypoints: [[37.792, 7.174], [40.125, 16.625], [40.125, 18.625], [38.875, 20.625], [33.875, 24.375], [27.375, 30.875], [26.625, 33.375], [27.375, 35.875], [29.625, 37.875], [34.485, 37.875]], planned_length: 42.6261, driven_length: 42.5753, optimal_time: 14.1918, step_limit: 86, oracle_steps: 44, min_clearance: 2.2915, buffer: 1.0}
    metrics: {closest_obstacle: 2.5115, average_visibility: 6.2916, dispersion: 5.4419, characteristic_dimension: 5.5698, tortuosity: 1.3804, score: 0.5279}
  - name: forest-hard-003
    dim: 2
    family: forest
    tier: hard
    step_limit: 65
    start: {position: [6.996, 35.441], heading: -0.884}
    target: {center: [21.118, 5.277], radius: 2.0}
    obstacles:
      - {center: [27.078, 21.502], radius: 1.48}
      - {center: [5.166, 15.039], radius: 1.317}
      - {center: [14.188, 26.302], radius: 1.82}
      - {center: [14.296, 5.769], radius: 1.578}
    oracle: {waypoints: [[6.996, 35.441], [10.375, 23.875], [21.118, 5.277]], planned_length: 33.5273, driven_length: 32.2596, optimal_time: 10.7532, step_limit: 65, oracle_steps: 33, min_clearance: 2.6261, buffer: 1.0}
    metrics: {closest_obstacle: 2.522, average_visibility: 6.8012, dispersion: 1.6912, characteristic_dimension: 9.539, tortuosity: 1.0066, score: 0.2932}
  - name: forest-hard-004
    dim: 2
    family: forest
    tier: hard
    step_limit: 90
    start: {position: [43.599, 18.227], heading: 2.983}
    target: {center: [11.262, 12.991], radius: 2.0}
    obstacles:
      - {center: [21.972, 33.241], radius: 2.304}
      - {center: [24.653, 5.254], radius: 2.423}
      - {center: [18.842, 14.063], radius: 1.207}
      - {center: [37.718, 19.075], radius: 1.301}
      - {center: [11.098, 33.14], radius: 1.524}
      - {center: [18.687, 24.134], radius: 1.036}
      - {center: [23.989, 18.724], radius: 1.429}
      - {center: [30.254, 16.358], radius: 1.849}
      - {center: [15.505, 7.687], radius: 1.411}
      - {center: [39.651, 9.396], radius: 1.053}
      - {center: [28.844, 25.369], radius: 2.027}
      - {center: [32.694, 32.507], radius: 2.313}
      - {center: [11.841, 22.713], radius: 1.455}
      - {center: [34.468, 3.943], radius: 1.965}
      - {center: [37.579, 26.169], radius: 1.942}
    oracle: {waypoints: [[43.599, 18.227], [35.125, 12.875], [22.125, 9.875], [19.375, 6.875], [18.875, 5.375], [17.375, 4.125], [15.625, 3.625], [13.625, 4.125], [11.375, 6.125], [11.262, 12.991]], planned_length: 44.7266, driven_length: 44.5714, optimal_time: 14.8571, step_limit: 90, oracle_steps: 47, min_clearance: 2.0521, buffer: 1.0}
    metrics: {closest_obstacle: 2.5011, average_visibility: 6.3269, dispersion: 4.7222, characteristic_dimension: 5.7599, tortuosity: 1.3654, score: 0.5042}
  - name: forest-hard-005
    dim: 2
    family: forest
    tier: hard
    step_limit: 59
    start: {position: [7.232, 20.694], heading: 0.39}
    target: {center: [37.52, 29.055], radius: 2.0}
    obstacles:
      - {center: [23.123, 19.87], radius: 2.489}
      - {center: [12.337, 28.767], radius: 2.147}
      - {center: [19.645, 42.993], radius: 1.19}
      - {center: [16.646, 3.21], radius: 2.23}
      - {center: [33.171, 33.463], radius: 2.342}
    oracle: {waypoints: [[7.232, 20.694], [37.52, 29.055]], planned_length: 31.4208, driven_length: 29.4915, optimal_time: 9.8305, step_limit: 59, oracle_steps: 30, min_clearance: 2.6037, buffer: 1.0}
    metrics: {closest_obstacle: 2.5351, average_visibility: 6.6575, dispersion: 2.4252, characteristic_dimension: 9.4794, tortuosity: 1.0, score: 0.315}
  - name: forest-hard-006
    dim: 2
    family: forest
    tier: hard
    step_limit: 73
    start: {position: [8.244, 24.971], heading: -0.37}
    target: {center: [38.669, 8.367], radius: 2.0}
    obstacles:
      - {center: [25.541, 12.973], radius: 1.911}
      - {center: [28.557, 3.905], radius: 2.197}
      - {center: [8.904, 10.444], radius: 2.343}
      - {center: [43.262, 23.729], radius: 2.311}
      - {center: [32.684, 23.813], radius: 2.111}
      - {center: [35.813, 13.281], radius: 1.413}
      - {center: [23.611, 26.832], radius: 2.071}
      - {center: [13.661, 19.054], radius: 2.304}
      - {center: [19.86, 36.797], radius: 1.71}
      - {center: [14.765, 28.355], radius: 1.864}
      - {center: [19.077, 2.979], radius: 2.234}
      - {center: [33.211, 33.894], radius: 2.209}
    oracle: {waypoints: [[8.244, 24.971], [15.625, 23.625], [28.625, 16.375], [32.875, 10.625], [35.625, 8.375], [38.669, 8.367]], planned_length: 36.1351, driven_length: 36.0437, optimal_time: 12.0146, step_limit: 73, oracle_steps: 37, min_clearance: 2.5235, buffer: 1.0}
    metrics: {closest_obstacle: 2.5032, average_visibility: 6.3999, dispersion: 4.4795, characteristic_dimension: 5.2875, tortuosity: 1.0425, score: 0.4592}
  - name: forest-hard-007
    dim: 2
    family: forest
    tier: hard
    step_limit: 63
    start: {position: [37.662, 41.38], heading: -1.729}
    target: {center: [23.839, 11.488], radius: 2.0}
    obstacles:
      - {center: [35.658, 12.887], radius: 2.474}
      - {center: [24.742, 31.356], radius: 1.052}
      - {center: [42.877, 26.981], radius: 1.516}
      - {center: [15.232, 19.172], radius: 1.465}
      - {center: [12.224, 33.896], radius: 1.862}
    oracle: {waypoints: [[37.662, 41.38], [23.839, 11.488]], planned_length: 32.9334, driven_length: 31.3939, optimal_time: 10.4646, step_limit: 63, oracle_steps: 32, min_clearance: 6.6032, buffer: 1.0}
    metrics: {closest_obstacle: 6.4677, average_visibility: 6.9986, dispersion: 0.1504, characteristic_dimension: 13.4735, tortuosity: 1.0, score: 0.0327}
  - name: forest-hard-008
    dim: 2
    family: forest
    tier: hard
    step_limit: 153
    start: {position: [21.133, 43.213], heading: -1.617}
    target: {center: [12.279, 12.465], radius: 2.0}
    obstacles:
      - {center: [20.123, 32.647], radius: 1.803}
      - {center: [14.012, 32.759], radius: 1.161}
      - {center: [32.17, 17.337], radius: 2.4}
      - {center: [5.779, 32.3], radius: 1.471}
      - {center: [34.177, 28.039], radius: 2.094}
      - {center: [9.615, 23.797], radius: 1.596}
      - {center: [1.356, 26.291], radius: 1.409}
      - {center: [18.269, 22.638], radius: 1.656}
      - {center: [38.761, 33.754], radius: 1.881}
      - {center: [24.46, 28.481], radius: 1.055}
      - {center: [0.916, 44.147], radius: 1.985}
      - {center: [27.718, 22.465], radius: 1.325}
      - {center: [12.498, 39.395], radius: 1.184}
      - {center: [28.454, 35.358], radius: 1.797}
      - {center: [8.654, 17.575], radius: 1.346}
      - {center: [23.224, 12.455], radius: 2.45}
      - {center: [0.11, 18.228], radius: 1.759}
      - {center: [30.67, 10.485], radius: 1.285}
      - {center: [4.973, 39.019], radius: 1.242}
    oracle: {waypoints: [[21.133, 43.213], [40.625, 37.875], [41.875, 36.875], [42.875, 35.625], [43.375, 33.375], [34.375, 9.125], [33.125, 7.375], [31.375, 6.625], [22.375, 7.375], [20.125, 8.375], [12.279, 12.465]], planned_length: 75.9784, driven_length: 76.2223, optimal_time: 25.4074, step_limit: 153, oracle_steps: 80, min_clearance: 2.3796, buffer: 1.0}
    metrics: {closest_obstacle: 2.5007, average_visibility: 6.6104, dispersion: 2.8984, characteristic_dimension: 9.2047, tortuosity: 2.3745, score: 0.4502}
  - name: forest-hard-009
    dim: 2
    family: forest
    tier: hard
    step_limit: 96
    start: {position: [39.947, 17.054], heading: 2.501}
    target: {center: [6.859, 26.247], radius: 2.0}
    obstacles:
      - {center: [14.426, 5.231], radius: 1.477}
      - {center: [20.657, 2.187], radius: 1.95}
      - {center: [25.318, 12.496], radius: 2.115}
      - {center: [13.228, 17.829], radius: 1.517}
      - {center: [26.856, 41.058], radius: 1.565}
      - {center: [14.348, 30.588], radius: 2.065}
      - {center: [19.474, 22.38], radius: 1.163}
      - {center: [28.859, 1.864], radius: 1.939}
      - {center: [25.0, 29.591], radius: 1.681}
      - {center: [16.686, 43.258], radius: 1.228}
      - {center: [4.355, 7.13], radius: 1.352}
      - {center: [18.607, 36.817], radius: 1.942}
      - {center: [32.887, 25.678], radius: 1.97}
      - {center: [37.458, 30.543], radius: 1.151}
      - {center: [27.761, 19.599], radius: 1.416}
      - {center: [7.228, 14.95], radius: 1.555}
      - {center: [30.509, 34.736], radius: 1.1}
      - {center: [32.529, 7.316], radius: 1.217}
      - {center: [37.14, 37.579], radius: 1.641}
      - {center: [33.776, 17.165], radius: 1.974}
    oracle: {waypoints: [[39.947, 17.054], [36.125, 13.125], [29.625, 10.125], [27.375, 8.125], [25.625, 7.875], [23.875, 7.875], [22.375, 8.875], [20.625, 10.625], [20.625, 14.625], [12.125, 26.125], [6.859, 26.247]], planned_length: 47.0138, driven_length: 47.8872, optimal_time: 15.9624, step_limit: 96, oracle_steps: 53, min_clearance: 1.9232, buffer: 1.0}
    metrics: {closest_obstacle: 2.5039, average_visibility: 6.3502, dispersion: 4.5263, characteristic_dimension: 5.2377, tortuosity: 1.369, score: 0.5084}
  - name: forest-hard-010
    dim: 2
    family: forest
    tier: hard
    step_limit: 65
    start: {position: [31.845, 16.994], heading: 2.101}
    target: {center: [13.467, 44.614], radius: 2.0}
    obstacles:
      - {center: [39.331, 35.14], radius: 2.429}
      - {center: [24.366, 35.002], radius: 1.056}
      - {center: [15.999, 14.069], radius: 2.361}
      - {center: [18.608, 22.012], radius: 1.146}
      - {center: [14.358, 35.112], radius: 1.672}
      - {center: [30.22, 39.856], radius: 2.152}
      - {center: [6.859, 35.154], radius: 1.861}
      - {center: [20.89, 28.558], radius: 2.039}
      - {center: [10.191, 20.403], radius: 2.499}
      - {center: [4.622, 28.023], radius: 1.923}
      - {center: [18.644, 42.532], radius: 1.25}
      - {center: [23.964, 19.602], radius: 1.676}
      - {center: [31.471, 32.145], radius: 1.498}
      - {center: [33.572, 24.089], radius: 2.255}
      - {center: [22.721, 47.782], radius: 1.035}
      - {center: [36.355, 44.867], radius: 1.784}
    oracle: {waypoints: [[31.845, 16.994], [24.125, 31.125], [21.875, 33.125], [13.375, 43.875], [13.467, 44.614]], planned_length: 33.5619, driven_length: 32.3277, optimal_time: 10.7759, step_limit: 65, oracle_steps: 33, min_clearance: 1.5216, buffer: 0.5}
    metrics: {closest_obstacle: 2.0035, average_visibility: 6.2634, dispersion: 5.3235, characteristic_dimension: 4.2819, tortuosity: 1.0116, score: 0.5148}
  - name: forest-hard-011
    dim: 2
    family: forest
    tier: hard
    step_limit: 76
    start: {position: [34.142, 44.958], heading: -1.468}
    target: {center: [20.279, 12.43], radius: 2.0}
    obstacles:
      - {center: [42.355, 15.185], radius: 1.357}
      - {center: [24.553, 27.437], radius: 1.456}
      - {center: [19.932, 46.651], radius: 1.083}
      - {center: [17.804, 30.707], radius: 1.537}
      - {center: [10.109, 21.441], radius: 1.713}
      - {center: [23.639, 34.218], radius: 1.419}
      - {center: [45.972, 24.18], radius: 1.684}
      - {center: [18.899, 22.755], radius: 1.842}
      - {center: [29.683, 11.856], radius: 2.102}
      - {center: [31.035, 37.524], radius: 2.096}
      - {center: [31.931, 24.944], radius: 1.072}
      - {center: [49.424, 33.805], radius: 1.214}
      - {center: [37.724, 28.701], radius: 2.244}
      - {center: [13.29, 36.33], radius: 1.838}
      - {center: [41.32, 36.651], radius: 2.348}
      - {center: [12.968, 44.384], radius: 1.432}
      - {center: [7.371, 28.7], radius: 1.15}
      - {center: [36.577, 18.679], radius: 2.236}
      - {center: [25.068, 41.954], radius: 1.737}
      - {center: [23.91, 15.893], radius: 1.007}
    oracle: {waypoints: [[34.142, 44.958], [35.875, 37.375], [35.125, 35.125], [28.375, 26.375], [28.125, 25.375], [20.375, 17.375], [20.279, 12.43]], planned_length: 38.3163, driven_length: 37.9061, optimal_time: 12.6354, step_limit: 76, oracle_steps: 39, min_clearance: 2.4789, buffer: 1.0}
    metrics: {closest_obstacle: 2.5208, average_visibility: 6.3038, dispersion: 5.0323, characteristic_dimension: 5.2966, tortuosity: 1.0836, score: 0.4823}
  - name: forest-hard-012
    dim: 2
    family: forest
    tier: hard
    step_limit: 62
    start: {position: [10.649, 19.749], heading: 0.524}
    target: {center: [38.94, 30.002], radius: 2.0}
    obstacles:
      - {center: [25.26, 5.274], radius: 1.917}
      - {center: [15.749, 35.462], radius: 1.608}
      - {center: [33.874, 10.577], radius: 1.733}
      - {center: [34.313, 33.837], radius: 1.676}
      - {center: [18.682, 21.497], radius: 1.718}
      - {center: [27.099, 19.483], radius: 1.955}
      - {center: [38.479, 18.289], radius: 1.171}
      - {center: [24.091, 39.159], radius: 1.811}
      - {center: [22.409, 30.664], radius: 1.372}
      - {center: [36.397, 25.201], radius: 1.005}
      - {center: [32.07, 41.459], radius: 1.634}
    oracle: {waypoints: [[10.649, 19.749], [17.875, 26.625], [23.125, 26.625], [38.94, 30.002]], planned_length: 31.3962, driven_length: 30.9778, optimal_time: 10.3259, step_limit: 62, oracle_steps: 32, min_clearance: 2.448, buffer: 1.0}
    metrics: {closest_obstacle: 2.5535, average_visibility: 6.5619, dispersion: 3.7323, characteristic_dimension: 6.4773, tortuosity: 1.0434, score: 0.4126}
  - name: forest-hard-013
    dim: 2
    family: forest
    tier: hard
    step_limit: 71
    start: {position: [31.223, 5.577], heading: 1.737}
    target: {center: [27.482, 41.168], radius: 2.0}
    obstacles:
      - {center: [48.38, 18.509], radius: 1.983}
      - {center: [26.552, 32.425], radius: 2.254}
      - {center: [40.472, 34.065], radius: 1.674}
      - {center: [25.783, 12.703], radius: 1.5}
      - {center: [10.801, 10.1], radius: 2.423}
    oracle: {waypoints: [[31.223, 5.577], [31.375, 33.625], [27.482, 41.168]], planned_length: 36.5368, driven_length: 35.3115, optimal_time: 11.7705, step_limit: 71, oracle_steps: 36, min_clearance: 2.5791, buffer: 1.0}
    metrics: {closest_obstacle: 2.5625, average_visibility: 6.774, dispersion: 1.7027, characteristic_dimension: 9.5625, tortuosity: 1.0209, score: 0.2952}
  - name: forest-hard-014
    dim: 2
    family: forest
    tier: hard
    step_limit: 72
    start: {position: [21.376, 10.591], heading: 1.279}
    target: {center: [15.157, 44.498], radius: 2.0}
    obstacles:
      - {center: [18.932, 40.305], radius: 2.041}
      - {center: [22.434, 16.684], radius: 2.131}
      - {center: [17.089, 28.676], radius: 1.272}
      - {center: [5.999, 37.449], radius: 2.25}
      - {center: [36.685, 34.287], radius: 1.501}
    oracle: {waypoints: [[21.376, 10.591], [15.125, 18.375], [13.125, 29.125], [14.375, 41.625], [15.157, 44.498]], planned_length: 36.4576, driven_length: 35.7071, optimal_time: 11.9024, step_limit: 72, oracle_steps: 38, min_clearance: 2.2549, buffer: 1.0}
    metrics: {closest_obstacle: 2.51, average_visibility: 6.6376, dispersion: 2.7347, characteristic_dimension: 9.4317, tortuosity: 1.0576, score: 0.3359}
  - name: forest-hard-015
    dim: 2
    family: forest
    tier: hard
    step_limit: 72
    start: {position: [38.539, 32.005], heading: -2.467}
    target: {center: [13.238, 13.704], radius: 2.0}
    obstacles:
      - {center: [25.318, 12.177], radius: 2.224}
      - {center: [16.952, 39.106], radius: 1.449}
      - {center: [39.903, 18.883], radius: 1.422}
      - {center: [29.545, 30.492], radius: 1.3}
      - {center: [36.204, 26.387], radius: 1.393}
      - {center: [37.865, 10.007], radius: 2.5}
      - {center: [18.033, 21.567], radius: 1.852}
      - {center: [9.12, 29.951], radius: 1.28}
      - {center: [31.022, 5.062], radius: 1.428}
      - {center: [24.533, 25.225], radius: 1.103}
      - {center: [24.806, 40.385], radius: 1.543}
    oracle: {waypoints: [[38.539, 32.005], [40.125, 27.125], [40.125, 25.125], [38.625, 23.125], [13.238, 13.704]], planned_length: 36.7099, driven_length: 35.965, optimal_time: 11.9883, step_limit: 72, oracle_steps: 39, min_clearance: 2.4481, buffer: 1.0}
    metrics: {closest_obstacle: 2.501, average_visibility: 6.6018, dispersion: 3.4054, characteristic_dimension: 5.5961, tortuosity: 1.1756, score: 0.4428}
  - name: forest-hard-016
    dim: 2
    family: forest
    tier: hard
    step_limit: 73
    start: {position: [11.202, 40.68], heading: -1.061}
    target: {center: [12.88, 6.597], radius: 2.0}
    obstacles:
      - {center: [23.751, 10.434], radius: 2.131}
      - {center: [16.973, 20.796], radius: 1.288}
      - {center: [4.007, 14.704], radius: 1.683}
      - {center: [27.712, 33.217], radius: 1.787}
      - {center: [7.605, 24.594], radius: 2.062}
      - {center: [10.753, 12.898], radius: 1.484}
      - {center: [24.046, 18.575], radius: 2.351}
      - {center: [26.791, 24.91], radius: 1.01}
      - {center: [11.372, 34.362], radius: 2.187}
      - {center: [2.131, 30.199], radius: 2.16}
      - {center: [30.611, 14.603], radius: 2.245}
      - {center: [20.773, 29.056], radius: 1.767}
      - {center: [2.781, 8.155], radius: 1.271}
    oracle: {waypoints: [[11.202, 40.68], [15.375, 37.125], [16.125, 35.125], [16.125, 33.125], [13.125, 21.125], [13.625, 15.875], [14.625, 14.375], [14.875, 12.125], [12.88, 6.597]], planned_length: 37.2046, driven_length: 36.4761, optimal_time: 12.1587, step_limit: 73, oracle_steps: 38, min_clearance: 2.0671, buffer: 1.0}
    metrics: {closest_obstacle: 2.5117, average_visibility: 6.44, dispersion: 3.8267, characteristic_dimension: 6.7668, tortuosity: 1.0903, score: 0.423}
  - name: forest-hard-017
    dim: 2
    family: forest
    tier: hard
    step_limit: 102
    start: {position: [10.507, 41.485], heading: -1.505}
    target: {center: [21.361, 9.141], radius: 2.0}
    obstacles:
      - {center: [19.684, 34.349], radius: 1.438}
      - {center: [19.932, 20.843], radius: 2.472}
      - {center: [0.896, 19.064], radius: 1.906}
      - {center: [9.394, 11.462], radius: 2.079}
      - {center: [29.238, 15.018], radius: 1.694}
      - {center: [28.811, 35.224], radius: 1.38}
      - {center: [8.643, 24.49], radius: 2.113}
      - {center: [21.015, 40.153], radius: 1.397}
      - {center: [34.973, 26.814], radius: 2.275}
      - {center: [9.497, 30.988], radius: 1.165}
      - {center: [34.116, 19.431], radius: 1.288}
      - {center: [27.116, 27.759], radius: 1.917}
      - {center: [1.637, 10.889], radius: 1.541}
      - {center: [20.093, 13.318], radius: 1.233}
      - {center: [14.728, 15.594], radius: 1.531}
      - {center: [4.163, 34.861], radius: 1.37}
      - {center: [17.837, 27.326], radius: 1.31}
    oracle: {waypoints: [[10.507, 41.485], [20.625, 44.125], [22.125, 44.125], [23.625, 43.125], [24.625, 42.125], [25.125, 39.625], [22.625, 28.125], [22.875, 25.125], [24.375, 23.375], [25.125, 20.875], [23.625, 11.625], [21.361, 9.141]], planned_length: 50.149, driven_length: 50.7478, optimal_time: 16.9159, step_limit: 102, oracle_steps: 56, min_clearance: 1.8613, buffer: 1.0}
    metrics: {closest_obstacle: 2.5113, average_visibility: 6.3025, dispersion: 4.9901, characteristic_dimension: 5.5923, tortuosity: 1.4699, score: 0.5247}
  - name: forest-hard-018
    dim: 2
    family: forest
    tier: hard
    step_limit: 101
    start: {position: [19.028, 16.536], heading: 1.002}
    target: {center: [40.855, 37.648], radius: 2.0}
    obstacles:
      - {center: [25.065, 37.287], radius: 1.398}
      - {center: [38.194, 30.798], radius: 1.119}
      - {center: [26.701, 25.112], radius: 1.707}
      - {center: [19.578, 41.397], radius: 1.438}
      - {center: [35.811, 5.485], radius: 2.461}
      - {center: [26.221, 17.398], radius: 1.212}
      - {center: [16.052, 25.501], radius: 1.469}
      - {center: [48.461, 26.823], radius: 1.898}
      - {center: [27.829, 48.182], radius: 1.002}
      - {center: [44.481, 19.55], radius: 1.497}
      - {center: [29.276, 42.697], radius: 1.036}
      - {center: [21.176, 28.928], radius: 1.662}
      - {center: [15.132, 35.229], radius: 1.073}
      - {center: [39.819, 13.04], radius: 2.17}
      - {center: [32.735, 13.539], radius: 1.403}
      - {center: [35.07, 36.75], radius: 1.81}
      - {center: [30.585, 31.052], radius: 1.576}
      - {center: [34.975, 22.921], radius: 1.921}
    oracle: {waypoints: [[19.028, 16.536], [12.625, 23.125], [11.875, 25.375], [12.375, 27.375], [15.625, 30.875], [20.625, 33.375], [26.375, 33.375], [28.375, 34.875], [32.125, 40.125], [34.125, 41.125], [36.125, 41.125], [37.875, 40.125], [40.855, 37.648]], planned_length: 48.8158, driven_length: 50.1156, optimal_time: 16.7052, step_limit: 101, oracle_steps: 54, min_clearance: 2.189, buffer: 1.0}
    metrics: {closest_obstacle: 2.501, average_visibility: 6.3468, dispersion: 4.5178, characteristic_dimension: 5.3818, tortuosity: 1.6075, score: 0.5275}
  - name: forest-hard-019
    dim: 2
    family: forest
    tier: hard
    step_limit: 80
    start: {position: [7.444, 9.997], heading: -0.008}
    target: {center: [41.338, 14.823], radius: 2.0}
    obstacles:
      - {center: [14.995, 2.035], radius: 1.567}
      - {center: [18.544, 12.539], radius: 2.302}
      - {center: [24.331, 20.378], radius: 2.488}
      - {center: [25.28, 31.086], radius: 2.376}
      - {center: [17.117, 22.273], radius: 1.734}
      - {center: [37.376, 25.169], radius: 1.571}
      - {center: [32.226, 14.937], radius: 1.361}
      - {center: [27.52, 10.607], radius: 1.188}
      - {center: [25.08, 5.67], radius: 1.307}
      - {center: [31.481, 27.422], radius: 1.394}
      - {center: [10.947, 24.691], radius: 1.631}
      - {center: [37.444, 10.767], radius: 1.826}
      - {center: [32.379, 32.931], radius: 1.158}
      - {center: [35.5, 3.358], radius: 1.193}
    oracle: {waypoints: [[7.444, 9.997], [18.375, 7.625], [20.375, 7.875], [22.625, 9.625], [24.875, 13.375], [30.125, 18.375], [31.875, 18.875], [33.875, 18.625], [41.338, 14.823]], planned_length: 39.8859, driven_length: 39.7612, optimal_time: 13.2537, step_limit: 80, oracle_steps: 41, min_clearance: 2.2679, buffer: 1.0}
    metrics: {closest_obstacle: 2.5039, average_visibility: 6.32, dispersion: 5.1677, characteristic_dimension: 5.8848, tortuosity: 1.165, score: 0.488}
  - name: forest-hard-020
    dim: 2
    family: forest
    tier: hard
    step_limit: 59
    start: {position: [19.171, 14.957], heading: 1.77}
    target: {center: [25.71, 44.649], radius: 2.0}
    obstacles:
      - {center: [8.834, 30.868], radius: 1.187}
      - {center: [10.441, 43.553], radius: 1.973}
      - {center: [21.557, 36.582], radius: 1.017}
      - {center: [38.262, 39.768], radius: 1.597}
      - {center: [24.597, 21.385], radius: 2.121}
    oracle: {waypoints: [[19.171, 14.957], [20.125, 23.125], [25.625, 37.125], [25.71, 44.649]], planned_length: 30.7896, driven_length: 29.2777, optimal_time: 9.7592, step_limit: 59, oracle_steps: 30, min_clearance: 2.3234, buffer: 1.0}
    metrics: {closest_obstacle: 2.5231, average_visibility: 6.7221, dispersion: 1.904, characteristic_dimension: 9.5399, tortuosity: 1.0127, score: 0.3019}
  - name: forest-hard-021
    dim: 2
    family: forest
    tier: hard
    step_limit: 74
    start: {position: [12.706, 32.598], heading: -0.643}
    target: {center: [36.186, 9.758], radius: 2.0}
    obstacles:
      - {center: [39.961, 24.358], radius: 2.117}
      - {center: [25.107, 36.388], radius: 1.858}
      - {center: [25.55, 26.677], radius: 1.114}
      - {center: [8.483, 20.485], radius: 2.356}
      - {center: [33.213, 15.675], radius: 1.771}
      - {center: [18.826, 9.296], radius: 2.306}
      - {center: [19.931, 21.686], radius: 1.318}
      - {center: [33.098, 30.438], radius: 1.925}
      - {center: [15.224, 26.932], radius: 1.228}
      - {center: [8.973, 10.554], radius: 2.103}
      - {center: [26.425, 4.576], radius: 1.55}
      - {center: [32.165, 39.64], radius: 1.413}
    oracle: {waypoints: [[12.706, 32.598], [11.375, 26.875], [11.875, 24.875], [19.125, 16.875], [36.186, 9.758]], planned_length: 37.2196, driven_length: 36.934, optimal_time: 12.3113, step_limit: 74, oracle_steps: 40, min_clearance: 2.1417, buffer: 1.0}
    metrics: {closest_obstacle: 2.5083, average_visibility: 6.5453, dispersion: 3.4933, characteristic_dimension: 5.7482, tortuosity: 1.1363, score: 0.4377}
  - name: forest-hard-022
    dim: 2
    family: forest
    tier: hard
    step_limit: 72
    start: {position: [23.594, 39.003], heading: -1.116}
    target: {center: [37.071, 6.373], radius: 2.0}
    obstacles:
      - {center: [49.85, 20.916], radius: 1.836}
      - {center: [43.958, 28.595], radius: 1.567}
      - {center: [32.05, 25.259], radius: 1.119}
      - {center: [38.817, 39.148], radius: 2.306}
      - {center: [29.582, 10.792], radius: 2.011}
      - {center: [22.982, 2.812], radius: 1.651}
      - {center: [40.006, 15.378], radius: 2.251}
      - {center: [23.231, 32.487], radius: 2.441}
      - {center: [13.544, 14.38], radius: 1.873}
      - {center: [16.935, 23.176], radius: 1.687}
      - {center: [32.894, 32.877], radius: 1.504}
      - {center: [24.732, 19.415], radius: 1.941}
    oracle: {waypoints: [[23.594, 39.003], [27.875, 34.875], [28.375, 31.625], [28.375, 24.125], [37.071, 6.373]], planned_length: 36.5028, driven_length: 35.8912, optimal_time: 11.9637, step_limit: 72, oracle_steps: 37, min_clearance: 2.2256, buffer: 1.0}
    metrics: {closest_obstacle: 2.5017, average_visibility: 6.392, dispersion: 4.5, characteristic_dimension: 5.7404, tortuosity: 1.034, score: 0.4502}
  - name: forest-hard-023
    dim: 2
    family: forest
    tier: hard
    step_limit: 72
    start: {position: [7.527, 14.029], heading: 0.309}
    target: {center: [37.41, 31.811], radius: 2.0}
    obstacles:
      - {center: [9.36, 31.409], radius: 1.256}
      - {center: [22.195, 39.57], radius: 1.373}
      - {center: [22.804, 21.594], radius: 2.387}
      - {center: [15.525, 8.532], radius: 1.27}
      - {center: [37.344, 16.988], radius: 1.26}
      - {center: [33.765, 25.568], radius: 1.774}
      - {center: [26.524, 7.58], radius: 2.201}
      - {center: [30.078, 39.522], radius: 1.363}
      - {center: [5.493, 25.774], radius: 1.068}
      - {center: [14.17, 25.101], radius: 1.044}
      - {center: [43.328, 12.379], radius: 1.658}
      - {center: [14.041, 40.834], radius: 1.167}
    oracle: {waypoints: [[7.527, 14.029], [26.625, 31.875], [37.41, 31.811]], planned_length: 36.9235, driven_length: 35.8847, optimal_time: 11.9616, step_limit: 72, oracle_steps: 37, min_clearance: 2.3427, buffer: 1.0}
    metrics: {closest_obstacle: 2.5108, average_visibility: 6.7443, dispersion: 2.2819, characteristic_dimension: 5.892, tortuosity: 1.0618, score: 0.3867}
  - name: forest-hard-024
    dim: 2
    family: forest
    tier: hard
    step_limit: 67
    start: {position: [33.201, 13.684], heading: 1.602}
    target: {center: [16.03, 43.705], radius: 2.0}
    obstacles:
      - {center: [32.995, 46.101], radius: 2.306}
      - {center: [12.522, 12.939], radius: 2.053}
      - {center: [44.316, 33.113], radius: 1.204}
      - {center: [3.837, 31.339], radius: 1.795}
      - {center: [20.252, 25.075], radius: 2.37}
    oracle: {waypoints: [[33.201, 13.684], [16.03, 43.705]], planned_length: 34.5847, driven_length: 33.1256, optimal_time: 11.0419, step_limit: 67, oracle_steps: 34, min_clearance: 3.365, buffer: 1.0}
    metrics: {closest_obstacle: 3.2157, average_visibility: 6.8895, dispersion: 0.9, characteristic_dimension: 10.2409, tortuosity: 1.0, score: 0.2316}
  - name: forest-hard-025
    dim: 2
    family: forest
    tier: hard
    step_limit: 86
    start: {position: [41.009, 15.75], heading: 3.097}
    target: {center: [14.523, 30.856], radius: 2.0}
    obstacles:
      - {center: [29.186, 11.298], radius: 1.789}
      - {center: [21.77, 15.442], radius: 1.109}
      - {center: [22.164, 26.228], radius: 2.489}
      - {center: [34.674, 19.753], radius: 2.237}
      - {center: [45.931, 33.244], radius: 1.115}
      - {center: [36.172, 37.663], radius: 1.311}
      - {center: [25.249, 42.779], radius: 2.211}
      - {center: [18.306, 8.346], radius: 1.221}
      - {center: [41.055, 26.792], radius: 1.997}
      - {center: [13.55, 24.286], radius: 1.649}
      - {center: [26.39, 2.232], radius: 1.625}
      - {center: [18.916, 34.17], radius: 1.534}
      - {center: [9.532, 10.804], radius: 1.063}
    oracle: {waypoints: [[41.009, 15.75], [39.125, 21.875], [37.375, 23.875], [20.375, 38.375], [17.375, 38.125], [16.125, 37.125], [14.625, 35.375], [14.523, 30.856]], planned_length: 42.8459, driven_length: 42.6403, optimal_time: 14.2134, step_limit: 86, oracle_steps: 46, min_clearance: 2.0959, buffer: 1.0}
    metrics: {closest_obstacle: 2.5089, average_visibility: 6.5254, dispersion: 3.2601, characteristic_dimension: 5.2845, tortuosity: 1.4052, score: 0.4745}
  - name: forest-hard-026
    dim: 2
    family: forest
    tier: hard
    step_limit: 131
    start: {position: [9.95, 34.025], heading: -0.089}
    target: {center: [39.898, 26.008], radius: 2.0}
    obstacles:
      - {center: [40.405, 36.098], radius: 2.249}
      - {center: [19.441, 22.479], radius: 1.188}
      - {center: [32.638, 25.534], radius: 2.194}
      - {center: [17.541, 13.578], radius: 1.386}
      - {center: [22.6, 29.933], radius: 2.354}
      - {center: [30.888, 44.942], radius: 1.845}
      - {center: [32.035, 9.167], radius: 2.205}
      - {center: [12.459, 21.855], radius: 2.492}
      - {center: [30.311, 18.252], radius: 1.065}
      - {center: [21.767, 42.631], radius: 1.159}
      - {center: [34.566, 32.482], radius: 1.191}
      - {center: [16.023, 39.834], radius: 1.039}
      - {center: [19.181, 49.976], radius: 1.725}
      - {center: [38.215, 46.58], radius: 1.1}
      - {center: [16.287, 27.788], radius: 1.151}
      - {center: [25.867, 38.002], radius: 1.499}
      - {center: [23.38, 16.185], radius: 1.5}
      - {center: [8.896, 14.137], radius: 1.767}
    oracle: {waypoints: [[9.95, 34.025], [4.625, 14.875], [4.625, 12.875], [5.875, 10.875], [7.875, 9.875], [18.625, 9.625], [32.375, 15.125], [39.875, 24.375], [39.898, 26.008]], planned_length: 65.5749, driven_length: 65.3382, optimal_time: 21.7794, step_limit: 131, oracle_steps: 70, min_clearance: 2.3268, buffer: 1.0}
    metrics: {closest_obstacle: 2.5019, average_visibility: 6.509, dispersion: 3.7197, characteristic_dimension: 6.3087, tortuosity: 2.1151, score: 0.5159}
  - name: forest-hard-027
    dim: 2
    family: forest
    tier: hard
    step_limit: 66
    start: {position: [26.691, 7.674], heading: 1.725}
    target: {center: [34.554, 38.201], radius: 2.0}
    obstacles:
      - {center: [20.515, 25.376], radius: 2.229}
      - {center: [30.717, 19.884], radius: 1.42}
      - {center: [38.401, 25.851], radius: 1.608}
      - {center: [48.851, 17.405], radius: 2.324}
      - {center: [31.487, 34.422], radius: 1.49}
      - {center: [47.749, 30.198], radius: 2.372}
      - {center: [13.097, 16.8], radius: 1.938}
      - {center: [12.273, 27.994], radius: 1.479}
      - {center: [16.755, 39.309], radius: 1.588}
      - {center: [33.407, 10.612], radius: 1.288}
      - {center: [43.998, 10.612], radius: 1.524}
      - {center: [38.91, 18.586], radius: 1.14}
    oracle: {waypoints: [[26.691, 7.674], [26.625, 20.625], [27.625, 22.375], [35.375, 32.875], [35.625, 35.125], [34.554, 38.201]], planned_length: 33.5381, driven_length: 32.8072, optimal_time: 10.9357, step_limit: 66, oracle_steps: 34, min_clearance: 2.3349, buffer: 1.0}
    metrics: {closest_obstacle: 2.5011, average_visibility: 6.6616, dispersion: 3.2647, characteristic_dimension: 8.079, tortuosity: 1.0639, score: 0.3746}
  - name: forest-hard-028
    dim: 2
    family: forest
    tier: hard
    step_limit: 70
    start: {position: [38.493, 31.181], heading: -2.261}
    target: {center: [15.045, 5.403], radius: 2.0}
    obstacles:
      - {center: [35.051, 25.247], radius: 1.63}
      - {center: [20.536, 29.928], radius: 2.431}
      - {center: [10.86, 22.913], radius: 1.486}
      - {center: [20.949, 18.069], radius: 1.04}
      - {center: [43.547, 18.639], radius: 1.862}
      - {center: [34.574, 16.833], radius: 1.435}
      - {center: [39.933, 5.775], radius: 1.64}
      - {center: [22.055, 40.52], radius: 2.402}
      - {center: [12.468, 15.033], radius: 1.327}
      - {center: [23.073, 5.672], radius: 1.199}
      - {center: [11.952, 30.552], radius: 1.633}
    oracle: {waypoints: [[38.493, 31.181], [32.375, 28.625], [24.625, 17.625], [23.875, 15.875], [15.045, 5.403]], planned_length: 35.6882, driven_length: 34.722, optimal_time: 11.574, step_limit: 70, oracle_steps: 36, min_clearance: 2.0738, buffer: 1.0}
    metrics: {closest_obstacle: 2.5047, average_visibility: 6.7349, dispersion: 2.3056, characteristic_dimension: 9.5189, tortuosity: 1.0241, score: 0.3149}
  - name: forest-hard-029
    dim: 2
    family: forest
    tier: hard
    step_limit: 70
    start: {position: [43.154, 9.208], heading: -2.821}
    target: {center: [9.131, 5.452], radius: 2.0}
    obstacles:
      - {center: [29.652, 12.07], radius: 2.331}
      - {center: [23.732, 5.401], radius: 1.315}
      - {center: [35.667, 20.569], radius: 1.137}
      - {center: [20.595, 15.357], radius: 1.95}
      - {center: [10.422, 18.111], radius: 2.461}
      - {center: [39.105, 1.209], radius: 1.828}
      - {center: [27.683, 26.151], radius: 1.513}
      - {center: [16.876, 4.836], radius: 1.049}
    oracle: {waypoints: [[43.154, 9.208], [29.375, 7.125], [27.125, 7.625], [25.125, 9.125], [23.125, 9.375], [15.625, 8.375], [9.131, 5.452]], planned_length: 35.4439, driven_length: 34.6186, optimal_time: 11.5395, step_limit: 70, oracle_steps: 36, min_clearance: 1.8689, buffer: 1.0}
    metrics: {closest_obstacle: 2.5014, average_visibility: 6.5248, dispersion: 4.042, characteristic_dimension: 5.2957, tortuosity: 1.0355, score: 0.4433}
  - name: forest-hard-030
    dim: 2
    family: forest
    tier: hard
    step_limit: 61
    start: {position: [31.452, 37.934], heading: -2.247}
    target: {center: [8.887, 16.505], radius: 2.0}
    obstacles:
      - {center: [23.873, 21.705], radius: 1.088}
      - {center: [19.177, 29.385], radius: 2.116}
      - {center: [30.651, 25.582], radius: 1.141}
      - {center: [10.621, 38.734], radius: 1.69}
      - {center: [17.111, 40.158], radius: 1.346}
      - {center: [34.084, 19.222], radius: 1.14}
      - {center: [28.262, 10.986], radius: 1.105}
      - {center: [5.964, 34.148], radius: 1.161}
      - {center: [25.416, 16.182], radius: 1.061}
      - {center: [5.24, 23.771], radius: 2.009}
      - {center: [16.718, 46.1], radius: 1.576}
      - {center: [17.715, 19.614], radius: 1.125}
      - {center: [24.769, 34.678], radius: 1.123}
      - {center: [4.892, 40.19], radius: 1.146}
      - {center: [12.691, 30.938], radius: 1.341}
      - {center: [20.029, 10.526], radius: 1.841}
      - {center: [13.546, 25.24], radius: 1.305}
      - {center: [24.693, 4.604], radius: 2.341}
    oracle: {waypoints: [[31.452, 37.934], [21.875, 26.125], [15.375, 21.875], [8.887, 16.505]], planned_length: 31.3925, driven_length: 30.3946, optimal_time: 10.1315, step_limit: 61, oracle_steps: 31, min_clearance: 2.0181, buffer: 0.5}
    metrics: {closest_obstacle: 2.0167, average_visibility: 6.3652, dispersion: 4.9764, characteristic_dimension: 4.7253, tortuosity: 1.0088, score: 0.4941}
  - name: forest-hard-031
    dim: 2
    family: forest
    tier: hard
    step_limit: 144
    start: {position: [12.133, 10.585], heading: 0.661}
    target: {center: [40.536, 23.289], radius: 2.0}
    obstacles:
      - {center: [19.558, 10.98], radius: 2.01}
      - {center: [42.345, 5.226], radius: 1.778}
      - {center: [34.538, 18.939], radius: 1.418}
      - {center: [23.654, 2.034], radius: 1.505}
      - {center: [28.86, 38.491], radius: 1.797}
      - {center: [28.352, 9.324], radius: 2.456}
      - {center: [22.547, 16.424], radius: 1.052}
      - {center: [31.64, 1.864], radius: 2.341}
      - {center: [28.214, 27.999], radius: 1.515}
      - {center: [17.751, 23.074], radius: 1.888}
      - {center: [34.753, 12.906], radius: 1.262}
      - {center: [20.796, 35.819], radius: 2.155}
      - {center: [16.748, 30.835], radius: 1.129}
      - {center: [11.299, 31.11], radius: 1.146}
      - {center: [34.216, 25.642], radius: 1.64}
      - {center: [28.406, 18.165], radius: 1.463}
      - {center: [42.866, 12.827], radius: 1.81}
      - {center: [32.971, 33.491], radius: 1.279}
    oracle: {waypoints: [[12.133, 10.585], [7.625, 30.625], [7.625, 32.125], [8.375, 33.375], [9.375, 34.375], [19.125, 40.375], [28.625, 42.875], [30.625, 42.625], [32.125, 41.375], [40.625, 29.125], [40.536, 23.289]], planned_length: 70.8994, driven_length: 71.5035, optimal_time: 23.8345, step_limit: 144, oracle_steps: 75, min_clearance: 2.1671, buffer: 1.0}
    metrics: {closest_obstacle: 2.5039, average_visibility: 6.6729, dispersion: 2.7579, characteristic_dimension: 9.5195, tortuosity: 2.2786, score: 0.4355}
  - name: forest-hard-032
    dim: 2
    family: forest
    tier: hard
    step_limit: 79
    start: {position: [36.21, 40.071], heading: -2.562}
    target: {center: [5.482, 21.484], radius: 2.0}
    obstacles:
      - {center: [17.674, 48.763], radius: 2.474}
      - {center: [18.869, 19.585], radius: 1.29}
      - {center: [12.169, 25.46], radius: 2.245}
      - {center: [2.804, 30.532], radius: 1.709}
      - {center: [26.032, 40.218], radius: 1.536}
      - {center: [37.61, 22.132], radius: 1.893}
      - {center: [25.537, 12.246], radius: 1.157}
      - {center: [23.387, 25.657], radius: 1.393}
      - {center: [3.383, 39.282], radius: 1.402}
      - {center: [30.209, 32.278], radius: 2.279}
      - {center: [15.854, 10.587], radius: 1.919}
      - {center: [9.547, 35.047], radius: 1.357}
      - {center: [21.402, 33.277], radius: 1.089}
    oracle: {waypoints: [[36.21, 40.071], [27.375, 36.375], [25.125, 33.625], [24.875, 31.875], [24.125, 30.875], [22.875, 29.625], [20.875, 28.875], [15.625, 22.125], [14.375, 21.125], [12.625, 20.625], [5.482, 21.484]], planned_length: 39.2182, driven_length: 39.2918, optimal_time: 13.0973, step_limit: 79, oracle_steps: 41, min_clearance: 1.9053, buffer: 1.0}
    metrics: {closest_obstacle: 2.5017, average_visibility: 6.2567, dispersion: 4.7342, characteristic_dimension: 5.2087, tortuosity: 1.0921, score: 0.4799}
  - name: forest-hard-033
    dim: 2
    family: forest
    tier: hard
    step_limit: 89
    start: {position: [9.837, 22.772], heading: -0.808}
    target: {center: [41.636, 10.016], radius: 2.0}
    obstacles:
      - {center: [29.564, 34.4], radius: 1.465}
      - {center: [38.736, 20.512], radius: 1.807}
      - {center: [22.873, 37.639], radius: 1.954}
      - {center: [16.82, 10.825], radius: 2.244}
      - {center: [34.805, 12.349], radius: 1.465}
      - {center: [19.609, 23.605], radius: 1.284}
      - {center: [29.757, 16.298], radius: 1.265}
      - {center: [10.034, 1.27], radius: 1.496}
      - {center: [26.543, 25.283], radius: 2.06}
      - {center: [41.33, 27.785], radius: 1.756}
      - {center: [25.299, 11.242], radius: 1.326}
      - {center: [34.626, 3.865], radius: 2.135}
      - {center: [35.987, 32.733], radius: 1.691}
      - {center: [19.051, 31.707], radius: 1.133}
      - {center: [21.056, 17.184], radius: 1.14}
      - {center: [13.092, 16.129], radius: 1.011}
    oracle: {waypoints: [[9.837, 22.772], [18.625, 27.375], [25.625, 29.875], [27.875, 29.875], [29.875, 28.625], [34.375, 21.125], [34.375, 19.375], [35.375, 17.625], [41.625, 10.875], [41.636, 10.016]], planned_length: 44.5323, driven_length: 44.3707, optimal_time: 14.7902, step_limit: 89, oracle_steps: 48, min_clearance: 2.0167, buffer: 1.0}
    metrics: {closest_obstacle: 2.5132, average_visibility: 6.4022, dispersion: 4.8333, characteristic_dimension: 5.7521, tortuosity: 1.2998, score: 0.4972}
  - name: forest-hard-034
    dim: 2
    family: forest
    tier: hard
    step_limit: 63
    start: {position: [25.227, 43.517], heading: -1.307}
    target: {center: [30.623, 11.121], radius: 2.0}
    obstacles:
      - {center: [18.284, 26.43], radius: 1.995}
      - {center: [32.657, 38.112], radius: 2.17}
      - {center: [46.679, 21.598], radius: 1.569}
      - {center: [31.438, 24.248], radius: 1.239}
      - {center: [12.426, 36.695], radius: 1.403}
    oracle: {waypoints: [[25.227, 43.517], [27.625, 23.125], [30.623, 11.121]], planned_length: 32.9052, driven_length: 31.467, optimal_time: 10.489, step_limit: 63, oracle_steps: 32, min_clearance: 2.6511, buffer: 1.0}
    metrics: {closest_obstacle: 2.6799, average_visibility: 6.8548, dispersion: 1.6541, characteristic_dimension: 9.7018, tortuosity: 1.0019, score: 0.2811}
  - name: forest-hard-035
    dim: 2
    family: forest
    tier: hard
    step_limit: 68
    start: {position: [7.957, 12.14], heading: 1.529}
    target: {center: [18.686, 43.82], radius: 2.0}
    obstacles:
      - {center: [8.69, 41.903], radius: 1.464}
      - {center: [4.891, 19.784], radius: 2.272}
      - {center: [0.606, 35.548], radius: 2.475}
      - {center: [12.753, 25.508], radius: 1.196}
      - {center: [29.038, 25.616], radius: 1.68}
      - {center: [20.776, 17.743], radius: 1.275}
      - {center: [29.233, 17.25], radius: 1.814}
      - {center: [24.091, 34.613], radius: 2.441}
      - {center: [12.174, 34.296], radius: 2.246}
      - {center: [34.012, 33.824], radius: 1.356}
    oracle: {waypoints: [[7.957, 12.14], [18.625, 27.375], [18.686, 43.82]], planned_length: 35.0438, driven_length: 33.6379, optimal_time: 11.2126, step_limit: 68, oracle_steps: 35, min_clearance: 2.3097, buffer: 1.0}
    metrics: {closest_obstacle: 2.5433, average_visibility: 6.6775, dispersion: 3.3521, characteristic_dimension: 7.243, tortuosity: 1.0477, score: 0.387}
  - name: forest-hard-036
    dim: 2
    family: forest
    tier: hard
    step_limit: 61
    start: {position: [25.105, 6.846], heading: 1.763}
    target: {center: [25.562, 38.784], radius: 2.0}
    obstacles:
      - {center: [34.147, 25.698], radius: 1.985}
      - {center: [35.985, 12.494], radius: 1.653}
      - {center: [21.894, 29.649], radius: 1.211}
      - {center: [11.116, 18.859], radius: 2.129}
      - {center: [9.193, 36.848], radius: 1.467}
    oracle: {waypoints: [[25.105, 6.846], [25.625, 30.375], [25.562, 38.784]], planned_length: 31.944, driven_length: 30.4417, optimal_time: 10.1472, step_limit: 61, oracle_steps: 31, min_clearance: 2.6136, buffer: 1.0}
    metrics: {closest_obstacle: 2.5031, average_visibility: 6.901, dispersion: 1.0233, characteristic_dimension: 9.5058, tortuosity: 1.0001, score: 0.2737}
  - name: forest-hard-037
    dim: 2
    family: forest
    tier: hard
    step_limit: 66
    start: {position: [10.41, 44.517], heading: -0.029}
    target: {center: [41.98, 35.103], radius: 2.0}
    obstacles:
      - {center: [21.553, 43.077], radius: 2.107}
      - {center: [40.439, 47.115], radius: 1.378}
      - {center: [11.801, 31.524], radius: 2.31}
      - {center: [25.119, 26.265], radius: 1.306}
    oracle: {waypoints: [[10.41, 44.517], [25.625, 35.125], [41.98, 35.103]], planned_length: 34.2353, driven_length: 32.7646, optimal_time: 10.9215, step_limit: 66, oracle_steps: 34, min_clearance: 2.643, buffer: 1.0}
    metrics: {closest_obstacle: 2.5207, average_visibility: 6.845, dispersion: 1.0725, characteristic_dimension: 9.5558, tortuosity: 1.0392, score: 0.2825}
  - name: forest-hard-038
    dim: 2
    family: forest
    tier: hard
    step_limit: 64
    start: {position: [31.077, 29.14], heading: -2.384}
    target: {center: [6.073, 10.846], radius: 2.0}
    obstacles:
      - {center: [10.452, 38.128], radius: 2.345}
      - {center: [34.123, 13.064], radius: 2.286}
      - {center: [19.182, 35.81], radius: 1.94}
      - {center: [22.465, 4.236], radius: 2.453}
      - {center: [6.148, 19.709], radius: 1.68}
      - {center: [21.267, 18.954], radius: 1.972}
      - {center: [11.889, 11.712], radius: 2.183}
      - {center: [12.771, 29.756], radius: 1.191}
      - {center: [23.034, 27.162], radius: 1.043}
    oracle: {waypoints: [[31.077, 29.14], [24.125, 23.375], [20.625, 23.625], [18.875, 22.875], [8.625, 15.125], [6.125, 12.125], [6.073, 10.846]], planned_length: 32.4795, driven_length: 31.5396, optimal_time: 10.5132, step_limit: 64, oracle_steps: 33, min_clearance: 2.0132, buffer: 1.0}
    metrics: {closest_obstacle: 2.508, average_visibility: 6.4455, dispersion: 3.7557, characteristic_dimension: 5.6553, tortuosity: 1.0483, score: 0.434}
  - name: forest-hard-039
    dim: 2
    family: forest
    tier: hard
    step_limit: 75
    start: {position: [17.087, 38.206], heading: -1.117}
    target: {center: [35.965, 8.23], radius: 2.0}
    obstacles:
      - {center: [16.431, 9.103], radius: 1.976}
      - {center: [29.682, 15.564], radius: 1.591}
      - {center: [28.528, 35.768], radius: 2.146}
      - {center: [23.896, 28.07], radius: 2.152}
      - {center: [47.145, 20.786], radius: 2.238}
      - {center: [16.729, 23.908], radius: 1.799}
      - {center: [27.794, 5.55], radius: 1.435}
      - {center: [38.225, 28.066], radius: 2.166}
      - {center: [6.003, 22.487], radius: 1.409}
      - {center: [41.555, 14.545], radius: 1.945}
      - {center: [32.461, 42.306], radius: 1.187}
      - {center: [31.091, 26.324], radius: 1.18}
      - {center: [41.067, 36.462], radius: 2.167}
      - {center: [21.777, 5.368], radius: 1.098}
      - {center: [39.537, 20.812], radius: 1.409}
      - {center: [8.749, 16.689], radius: 1.259}
      - {center: [9.805, 26.547], radius: 1.057}
      - {center: [24.228, 11.461], radius: 1.615}
      - {center: [23.898, 18.871], radius: 1.02}
    oracle: {waypoints: [[17.087, 38.206], [20.125, 25.875], [24.375, 21.875], [25.375, 21.625], [32.125, 18.375], [35.875, 12.875], [35.965, 8.23]], planned_length: 38.3611, driven_length: 37.0075, optimal_time: 12.3358, step_limit: 75, oracle_steps: 38, min_clearance: 1.9003, buffer: 0.5}
    metrics: {closest_obstacle: 2.0024, average_visibility: 6.3768, dispersion: 4.4645, characteristic_dimension: 4.4202, tortuosity: 1.0829, score: 0.5006}
  - name: forest-hard-040
    dim: 2
    family: forest
    tier: hard
    step_limit: 137
    start: {position: [18.813, 44.521], heading: -1.751}
    target: {center: [23.377, 11.31], radius: 2.0}
    obstacles:
      - {center: [38.305, 37.816], radius: 1.553}
      - {center: [5.985, 17.474], radius: 2.228}
      - {center: [30.513, 39.563], radius: 2.004}
      - {center: [9.203, 36.605], radius: 1.386}
      - {center: [25.576, 25.176], radius: 1.295}
      - {center: [22.402, 30.331], radius: 1.347}
      - {center: [15.183, 19.697], radius: 2.493}
      - {center: [35.758, 27.081], radius: 1.268}
      - {center: [39.28, 22.184], radius: 1.71}
      - {center: [9.688, 12.249], radius: 1.033}
      - {center: [33.489, 15.808], radius: 2.12}
      - {center: [11.411, 26.325], radius: 1.954}
      - {center: [15.85, 33.185], radius: 1.157}
      - {center: [4.449, 33.399], radius: 1.094}
      - {center: [2.662, 25.55], radius: 1.298}
      - {center: [21.848, 38.69], radius: 2.323}
      - {center: [30.04, 29.715], radius: 1.771}
      - {center: [25.942, 19.042], radius: 1.429}
      - {center: [17.237, 12.56], radius: 1.78}
    oracle: {waypoints: [[18.813, 44.521], [31.625, 44.125], [40.625, 41.375], [42.125, 39.625], [42.375, 38.125], [43.625, 21.375], [42.625, 19.375], [36.875, 12.625], [35.625, 11.375], [33.125, 11.125], [23.377, 11.31]], planned_length: 67.9842, driven_length: 68.1425, optimal_time: 22.7142, step_limit: 137, oracle_steps: 73, min_clearance: 2.2193, buffer: 1.0}
    metrics: {closest_obstacle: 2.5042, average_visibility: 6.5409, dispersion: 3.5311, characteristic_dimension: 8.4334, tortuosity: 2.028, score: 0.4675}
  - name: forest-hard-041
    dim: 2
    family: forest
    tier: hard
    step_limit: 104
    start: {position: [41.636, 40.085], heading: -1.919}
    target: {center: [23.208, 9.194], radius: 2.0}
    obstacles:
      - {center: [27.886, 37.66], radius: 1.988}
      - {center: [36.475, 29.985], radius: 2.191}
      - {center: [34.8, 6.07], radius: 1.365}
      - {center: [32.207, 22.981], radius: 2.105}
      - {center: [44.561, 23.917], radius: 2.304}
      - {center: [43.095, 15.074], radius: 1.17}
      - {center: [17.974, 29.707], radius: 1.876}
      - {center: [29.53, 30.409], radius: 1.29}
      - {center: [21.989, 16.062], radius: 2.067}
      - {center: [29.826, 11.042], radius: 1.81}
      - {center: [12.551, 25.263], radius: 1.297}
      - {center: [14.536, 16.871], radius: 1.005}
      - {center: [41.487, 4.259], radius: 2.039}
      - {center: [36.344, 17.008], radius: 1.853}
      - {center: [18.861, 39.834], radius: 2.09}
      - {center: [43.329, 31.81], radius: 1.688}
      - {center: [38.85, 10.15], radius: 1.279}
    oracle: {waypoints: [[41.636, 40.085], [27.625, 42.375], [25.375, 41.625], [23.625, 39.625], [23.375, 37.875], [24.375, 20.375], [26.125, 18.375], [26.625, 16.375], [26.625, 14.875], [23.208, 9.194]], planned_length: 51.371, driven_length: 51.7994, optimal_time: 17.2665, step_limit: 104, oracle_steps: 56, min_clearance: 1.9504, buffer: 1.0}
    metrics: {closest_obstacle: 2.5034, average_visibility: 6.4614, dispersion: 3.8454, characteristic_dimension: 5.3583, tortuosity: 1.4282, score: 0.4921}
  - name: forest-hard-042
    dim: 2
    family: forest
    tier: hard
    step_limit: 71
    start: {position: [41.676, 34.593], heading: -2.788}
    target: {center: [8.135, 23.489], radius: 2.0}
    obstacles:
      - {center: [23.016, 40.101], radius: 1.787}
      - {center: [39.097, 24.064], radius: 1.045}
      - {center: [12.414, 23.468], radius: 1.029}
      - {center: [24.408, 11.402], radius: 1.223}
      - {center: [10.864, 44.012], radius: 1.752}
    oracle: {waypoints: [[41.676, 34.593], [10.875, 26.875], [8.125, 24.375], [8.135, 23.489]], planned_length: 36.3558, driven_length: 35.2653, optimal_time: 11.7551, step_limit: 71, oracle_steps: 36, min_clearance: 2.6042, buffer: 1.0}
    metrics: {closest_obstacle: 2.5274, average_visibility: 6.911, dispersion: 0.6803, characteristic_dimension: 9.5342, tortuosity: 1.029, score: 0.269}
  - name: forest-hard-043
    dim: 2
    family: forest
    tier: hard
    step_limit: 63
    start: {position: [39.065, 8.61], heading: 1.389}
    target: {center: [41.58, 40.54], radius: 2.0}
    obstacles:
      - {center: [38.365, 36.097], radius: 1.667}
      - {center: [27.285, 30.754], radius: 1.856}
      - {center: [28.478, 17.088], radius: 1.412}
    oracle: {waypoints: [[39.065, 8.61], [42.625, 36.375], [41.58, 40.54]], planned_length: 32.2864, driven_length: 31.4009, optimal_time: 10.467, step_limit: 63, oracle_steps: 32, min_clearance: 2.5088, buffer: 1.0}
    metrics: {closest_obstacle: 2.5243, average_visibility: 6.8611, dispersion: 0.7939, characteristic_dimension: 9.5452, tortuosity: 1.008, score: 0.2692}
  - name: forest-hard-044
    dim: 2
    family: forest
    tier: hard
    step_limit: 127
    start: {position: [29.54, 35.758], heading: -1.393}
    target: {center: [26.2, 5.609], radius: 2.0}
    obstacles:
      - {center: [39.537, 7.02], radius: 1.452}
      - {center: [31.411, 18.754], radius: 1.066}
      - {center: [11.958, 23.748], radius: 1.077}
      - {center: [7.194, 10.839], radius: 1.166}
      - {center: [20.056, 25.338], radius: 2.268}
      - {center: [44.597, 14.675], radius: 1.809}
      - {center: [37.558, 25.265], radius: 1.019}
      - {center: [25.294, 11.812], radius: 1.133}
      - {center: [10.207, 33.067], radius: 1.41}
      - {center: [33.236, 7.341], radius: 1.214}
      - {center: [32.937, 29.115], radius: 1.099}
      - {center: [17.163, 32.638], radius: 1.211}
      - {center: [17.003, 11.659], radius: 2.06}
      - {center: [42.95, 29.512], radius: 2.035}
      - {center: [43.141, 22.311], radius: 1.065}
      - {center: [27.712, 24.848], radius: 1.314}
      - {center: [45.701, 7.992], radius: 1.519}
      - {center: [24.073, 19.597], radius: 1.315}
      - {center: [35.143, 14.746], radius: 1.251}
    oracle: {waypoints: [[29.54, 35.758], [9.375, 37.125], [7.625, 36.125], [6.375, 34.625], [6.125, 32.375], [8.625, 22.125], [10.375, 20.125], [19.875, 15.375], [21.625, 13.375], [21.625, 10.625], [23.125, 8.625], [26.2, 5.609]], planned_length: 62.4873, driven_length: 63.4216, optimal_time: 21.1405, step_limit: 127, oracle_steps: 69, min_clearance: 1.871, buffer: 1.0}
    metrics: {closest_obstacle: 2.5002, average_visibility: 6.5883, dispersion: 3.259, characteristic_dimension: 5.104, tortuosity: 2.06, score: 0.5215}
  - name: forest-hard-045
    dim: 2
    family: forest
    tier: hard
    step_limit: 61
    start: {position: [26.899, 6.732], heading: 2.125}
    target: {center: [6.443, 30.857], radius: 2.0}
    obstacles:
      - {center: [16.082, 27.996], radius: 2.201}
      - {center: [28.767, 32.128], radius: 1.642}
      - {center: [5.147, 21.438], radius: 2.387}
      - {center: [14.318, 8.385], radius: 2.246}
    oracle: {waypoints: [[26.899, 6.732], [6.443, 30.857]], planned_length: 31.6301, driven_length: 30.4797, optimal_time: 10.1599, step_limit: 61, oracle_steps: 31, min_clearance: 3.3889, buffer: 1.0}
    metrics: {closest_obstacle: 3.3008, average_visibility: 6.8417, dispersion: 2.0625, characteristic_dimension: 8.4323, tortuosity: 1.0, score: 0.2918}
  - name: forest-hard-046
    dim: 2
    family: forest
    tier: hard
    step_limit: 61
    start: {position: [39.806, 8.84], heading: 2.183}
    target: {center: [14.731, 27.991], radius: 2.0}
    obstacles:
      - {center: [16.74, 6.314], radius: 1.638}
      - {center: [39.344, 18.779], radius: 1.581}
      - {center: [29.069, 41.951], radius: 1.943}
      - {center: [25.969, 27.999], radius: 1.966}
    oracle: {waypoints: [[39.806, 8.84], [14.731, 27.991]], planned_length: 31.5518, driven_length: 30.3641, optimal_time: 10.1214, step_limit: 61, oracle_steps: 31, min_clearance: 4.9941, buffer: 1.0}
    metrics: {closest_obstacle: 4.8615, average_visibility: 6.9582, dispersion: 1.0781, characteristic_dimension: 11.9064, tortuosity: 1.0, score: 0.144}
  - name: forest-hard-047
    dim: 2
    family: forest
    tier: hard
    step_limit: 64
    start: {position: [7.968, 31.581], heading: -0.385}
    target: {center: [40.757, 35.583], radius: 2.0}
    obstacles:
      - {center: [28.46, 31.285], radius: 1.828}
      - {center: [21.617, 17.899], radius: 2.404}
      - {center: [39.855, 16.064], radius: 2.497}
      - {center: [15.042, 43.981], radius: 2.493}
    oracle: {waypoints: [[7.968, 31.581], [27.875, 35.625], [40.757, 35.583]], planned_length: 33.1957, driven_length: 31.8893, optimal_time: 10.6298, step_limit: 64, oracle_steps: 33, min_clearance: 2.6871, buffer: 1.0}
    metrics: {closest_obstacle: 2.5104, average_visibility: 6.853, dispersion: 0.9403, characteristic_dimension: 9.5111, tortuosity: 1.0049, score: 0.2736}
  - name: forest-hard-048
    dim: 2
    family: forest
    tier: hard
    step_limit: 67
    start: {position: [18.33, 27.347], heading: -0.334}
    target: {center: [41.726, 5.83], radius: 2.0}
    obstacles:
      - {center: [45.312, 25.723], radius: 1.034}
      - {center: [34.059, 2.694], radius: 1.487}
      - {center: [27.9, 17.851], radius: 1.917}
      - {center: [17.858, 0.745], radius: 2.383}
      - {center: [36.054, 37.473], radius: 1.2}
    oracle: {waypoints: [[18.33, 27.347], [30.375, 21.625], [41.625, 10.375], [41.726, 5.83]], planned_length: 33.7911, driven_length: 33.1158, optimal_time: 11.0386, step_limit: 67, oracle_steps: 34, min_clearance: 2.503, buffer: 1.0}
    metrics: {closest_obstacle: 2.5027, average_visibility: 6.838, dispersion: 1.0365, characteristic_dimension: 9.5039, tortuosity: 1.0631, score: 0.2877}
  - name: forest-hard-049
    dim: 2
    family: forest
    tier: hard
    step_limit: 129
    start: {position: [40.055, 35.691], heading: -1.549}
    target: {center: [33.314, 6.222], radius: 2.0}
    obstacles:
      - {center: [26.706, 22.611], radius: 1.942}
      - {center: [42.962, 12.028], radius: 1.036}
      - {center: [35.621, 30.56], radius: 2.293}
      - {center: [19.464, 19.229], radius: 1.154}
      - {center: [35.548, 11.164], radius: 1.151}
      - {center: [41.544, 18.606], radius: 1.987}
      - {center: [27.833, 33.545], radius: 1.541}
      - {center: [33.256, 19.081], radius: 1.72}
      - {center: [20.433, 29.289], radius: 1.39}
      - {center: [23.597, 12.976], radius: 2.486}
      - {center: [43.87, 28.131], radius: 2.176}
      - {center: [29.788, 10.224], radius: 1.067}
      - {center: [46.753, 21.847], radius: 1.052}
      - {center: [42.937, 6.235], radius: 1.381}
    oracle: {waypoints: [[40.055, 35.691], [28.125, 37.625], [26.625, 37.625], [25.125, 36.625], [23.875, 35.125], [23.625, 32.875], [24.375, 29.625], [24.375, 27.625], [19.625, 23.125], [17.625, 22.625], [16.125, 21.125], [15.625, 18.875], [19.375, 10.125], [23.375, 6.125], [33.314, 6.222]], planned_length: 63.0873, driven_length: 64.1597, optimal_time: 21.3866, step_limit: 129, oracle_steps: 70, min_clearance: 2.1513, buffer: 1.0}
    metrics: {closest_obstacle: 2.5116, average_visibility: 6.4435, dispersion: 4.063, characteristic_dimension: 5.7487, tortuosity: 2.0869, score: 0.5349}
