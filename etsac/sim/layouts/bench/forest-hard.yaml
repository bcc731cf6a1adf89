layouts:
  - name: forest-hard-000
    dim: 2
    family: forest
    tier: hard
    step_limit: 135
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
    oracle: {waypoints: [[41.824, 21.401], [31.75, 10.625], [29.375, 9.75], [26.875, 10.125], [18.25, 14.5], [16.625, 16.25], [10.875, 23.75], [7.5, 31.375], [7.625, 33.625], [8.625, 35.625], [18.99, 43.372]], planned_length: 67.0887, driven_length: 67.0824, optimal_time: 22.3608, step_limit: 135, oracle_steps: 76, min_clearance: 3.1361, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.303, average_visibility: 6.7644, dispersion: 2.1407, characteristic_dimension: 10.3375, tortuosity: 2.1172, trap_depth: 0.0069, score: 0.3058}
  - name: forest-hard-001
    dim: 2
    family: forest
    tier: hard
    step_limit: 104
    start: {position: [43.099, 16.285], heading: 2.818}
    target: {center: [16.976, 38.611], radius: 2.0}
    obstacles:
      - {center: [48.311, 31.382], radius: 1.569}
      - {center: [41.161, 23.786], radius: 1.292}
      - {center: [35.457, 46.494], radius: 1.339}
      - {center: [33.16, 39.6], radius: 2.308}
      - {center: [34.004, 12.62], radius: 2.317}
      - {center: [22.118, 9.991], radius: 2.096}
      - {center: [10.992, 19.648], radius: 2.243}
      - {center: [18.386, 29.627], radius: 1.716}
      - {center: [22.334, 18.941], radius: 1.045}
      - {center: [33.403, 31.279], radius: 1.234}
      - {center: [25.606, 41.998], radius: 2.211}
      - {center: [27.168, 33.415], radius: 1.375}
      - {center: [32.281, 21.513], radius: 2.441}
      - {center: [29.232, 48.59], radius: 1.945}
      - {center: [42.092, 41.241], radius: 2.305}
      - {center: [8.922, 25.951], radius: 1.379}
      - {center: [27.266, 4.512], radius: 2.326}
      - {center: [15.534, 13.771], radius: 1.196}
      - {center: [28.184, 27.918], radius: 1.065}
    oracle: {waypoints: [[43.099, 16.285], [38.25, 8.625], [37.0, 7.625], [34.125, 6.75], [32.25, 7.25], [29.75, 9.375], [26.125, 14.625], [26.375, 20.875], [22.5, 32.625], [16.976, 38.611]], planned_length: 52.0461, driven_length: 51.9231, optimal_time: 17.3077, step_limit: 104, oracle_steps: 60, min_clearance: 2.6181, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.8591, average_visibility: 6.4592, dispersion: 4.7238, characteristic_dimension: 5.957, tortuosity: 1.5146, trap_depth: 0.9383, score: 0.4376}
  - name: forest-hard-002
    dim: 2
    family: forest
    tier: hard
    step_limit: 91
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
    oracle: {waypoints: [[37.792, 7.174], [41.125, 16.625], [40.875, 18.875], [39.75, 20.5], [33.125, 23.75], [26.75, 31.5], [26.375, 34.25], [26.625, 36.25], [29.375, 38.5], [34.485, 37.875]], planned_length: 45.1684, driven_length: 45.0433, optimal_time: 15.0144, step_limit: 91, oracle_steps: 55, min_clearance: 2.4387, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5249, average_visibility: 6.3331, dispersion: 5.5275, characteristic_dimension: 5.5684, tortuosity: 1.4628, trap_depth: 0.0051, score: 0.4472}
  - name: forest-hard-003
    dim: 2
    family: forest
    tier: hard
    step_limit: 71
    start: {position: [6.996, 35.441], heading: -0.65}
    target: {center: [21.118, 5.277], radius: 2.0}
    obstacles:
      - {center: [27.078, 21.502], radius: 1.48}
      - {center: [5.166, 15.039], radius: 1.317}
      - {center: [29.941, 30.544], radius: 1.174}
      - {center: [14.296, 5.769], radius: 1.578}
      - {center: [13.803, 19.843], radius: 2.052}
      - {center: [26.185, 37.341], radius: 1.781}
      - {center: [22.444, 16.324], radius: 1.814}
      - {center: [3.342, 4.788], radius: 1.975}
      - {center: [37.681, 16.79], radius: 1.085}
      - {center: [14.567, 11.461], radius: 1.052}
      - {center: [19.743, 34.579], radius: 2.203}
      - {center: [31.291, 17.397], radius: 1.086}
      - {center: [4.198, 25.246], radius: 2.414}
      - {center: [11.554, 32.974], radius: 1.051}
      - {center: [20.795, 26.802], radius: 1.655}
      - {center: [27.386, 10.512], radius: 1.027}
    oracle: {waypoints: [[6.996, 35.441], [7.625, 30.625], [15.75, 25.0], [16.375, 24.5], [19.0, 21.875], [17.875, 17.125], [17.5, 16.125], [17.25, 15.25], [21.118, 5.277]], planned_length: 36.808, driven_length: 35.1623, optimal_time: 11.7208, step_limit: 71, oracle_steps: 45, min_clearance: 2.542, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.537, average_visibility: 6.38, dispersion: 5.1946, characteristic_dimension: 5.4643, tortuosity: 1.1051, trap_depth: 0.0021, score: 0.4035}
  - name: forest-hard-004
    dim: 2
    family: forest
    tier: hard
    step_limit: 93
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
    oracle: {waypoints: [[43.599, 18.227], [35.125, 12.875], [21.375, 10.125], [19.875, 7.625], [18.875, 4.375], [17.875, 3.375], [15.625, 2.75], [13.125, 3.375], [10.875, 6.0], [11.262, 12.991]], planned_length: 47.1461, driven_length: 46.3834, optimal_time: 15.4611, step_limit: 93, oracle_steps: 57, min_clearance: 2.3865, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5229, average_visibility: 6.2963, dispersion: 4.7684, characteristic_dimension: 5.7623, tortuosity: 1.4392, trap_depth: 0.006, score: 0.4276}
  - name: forest-hard-005
    dim: 2
    family: forest
    tier: hard
    step_limit: 61
    start: {position: [7.232, 20.694], heading: 0.412}
    target: {center: [37.52, 29.055], radius: 2.0}
    obstacles:
      - {center: [23.123, 19.87], radius: 2.489}
      - {center: [12.337, 28.767], radius: 2.147}
      - {center: [19.645, 42.993], radius: 1.19}
      - {center: [25.229, 30.463], radius: 2.183}
      - {center: [23.575, 5.811], radius: 1.39}
      - {center: [30.337, 10.771], radius: 1.626}
      - {center: [17.19, 11.144], radius: 1.291}
      - {center: [33.18, 34.171], radius: 2.397}
      - {center: [37.099, 17.402], radius: 2.497}
      - {center: [15.285, 35.908], radius: 1.063}
      - {center: [15.989, 18.274], radius: 1.503}
      - {center: [9.591, 40.55], radius: 1.615}
      - {center: [35.565, 25.182], radius: 1.004}
      - {center: [26.621, 42.033], radius: 1.8}
      - {center: [23.38, 12.07], radius: 1.619}
      - {center: [30.419, 21.86], radius: 1.68}
    oracle: {waypoints: [[7.232, 20.694], [24.25, 25.375], [28.25, 26.25], [36.875, 29.5], [37.52, 29.055]], planned_length: 31.7452, driven_length: 30.1355, optimal_time: 10.0452, step_limit: 61, oracle_steps: 31, min_clearance: 2.4597, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5211, average_visibility: 6.26, dispersion: 5.5625, characteristic_dimension: 6.0502, tortuosity: 1.0103, trap_depth: 0.0049, score: 0.3915}
  - name: forest-hard-006
    dim: 2
    family: forest
    tier: hard
    step_limit: 98
    start: {position: [8.244, 24.971], heading: -0.663}
    target: {center: [38.669, 8.367], radius: 2.0}
    obstacles:
      - {center: [25.541, 12.973], radius: 1.911}
      - {center: [27.908, 19.743], radius: 1.995}
      - {center: [28.557, 3.905], radius: 2.197}
      - {center: [8.904, 10.444], radius: 2.343}
      - {center: [43.262, 23.729], radius: 2.311}
      - {center: [34.085, 17.735], radius: 1.314}
      - {center: [35.632, 24.594], radius: 1.498}
      - {center: [13.661, 19.054], radius: 2.304}
      - {center: [22.38, 25.967], radius: 1.05}
      - {center: [20.746, 37.349], radius: 1.244}
      - {center: [14.33, 26.835], radius: 2.307}
      - {center: [3.756, 5.533], radius: 1.362}
      - {center: [33.211, 33.894], radius: 2.209}
      - {center: [20.686, 4.493], radius: 1.346}
      - {center: [17.355, 12.291], radius: 2.376}
      - {center: [20.678, 19.707], radius: 1.226}
      - {center: [12.922, 2.752], radius: 1.204}
    oracle: {waypoints: [[8.244, 24.971], [10.25, 30.25], [12.0, 31.625], [14.875, 32.125], [23.5, 29.75], [33.5, 21.375], [36.5, 20.625], [38.625, 18.125], [38.669, 8.367]], planned_length: 48.9124, driven_length: 48.7795, optimal_time: 16.2598, step_limit: 98, oracle_steps: 59, min_clearance: 1.7106, buffer: 0.5, swept: false}
    metrics: {closest_obstacle: 2.0757, average_visibility: 6.4431, dispersion: 3.9594, characteristic_dimension: 4.384, tortuosity: 1.4112, trap_depth: 0.0881, score: 0.4413}
  - name: forest-hard-007
    dim: 2
    family: forest
    tier: hard
    step_limit: 73
    start: {position: [37.662, 41.38], heading: -2.347}
    target: {center: [23.839, 11.488], radius: 2.0}
    obstacles:
      - {center: [35.658, 12.887], radius: 2.474}
      - {center: [24.742, 31.356], radius: 1.052}
      - {center: [42.877, 26.981], radius: 1.516}
      - {center: [27.463, 16.488], radius: 2.479}
      - {center: [12.224, 33.896], radius: 1.862}
      - {center: [12.82, 25.827], radius: 2.197}
      - {center: [19.887, 22.705], radius: 2.32}
      - {center: [47.951, 31.692], radius: 1.483}
      - {center: [31.643, 38.098], radius: 1.798}
      - {center: [36.812, 24.297], radius: 2.053}
      - {center: [41.684, 34.081], radius: 1.925}
      - {center: [21.22, 38.46], radius: 1.947}
      - {center: [45.39, 13.422], radius: 2.257}
      - {center: [49.868, 23.615], radius: 1.768}
      - {center: [18.253, 43.83], radius: 1.072}
      - {center: [31.147, 30.099], radius: 1.53}
      - {center: [13.903, 19.004], radius: 1.223}
      - {center: [44.14, 20.286], radius: 1.362}
    oracle: {waypoints: [[37.662, 41.38], [35.125, 28.75], [30.125, 23.875], [24.375, 20.5], [22.25, 18.0], [22.125, 15.25], [23.839, 11.488]], planned_length: 36.7008, driven_length: 36.2974, optimal_time: 12.0991, step_limit: 73, oracle_steps: 41, min_clearance: 2.0067, buffer: 0.5, swept: false}
    metrics: {closest_obstacle: 2.2134, average_visibility: 6.2105, dispersion: 4.8649, characteristic_dimension: 4.5283, tortuosity: 1.1144, trap_depth: 0.1561, score: 0.4295}
  - name: forest-hard-008
    dim: 2
    family: forest
    tier: hard
    step_limit: 159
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
    oracle: {waypoints: [[21.133, 43.213], [41.125, 38.625], [42.5, 37.625], [43.625, 36.125], [44.125, 33.25], [35.25, 9.0], [33.5, 6.625], [31.375, 5.75], [22.0, 6.625], [19.5, 7.75], [12.279, 12.465]], planned_length: 78.8575, driven_length: 79.2025, optimal_time: 26.4008, step_limit: 159, oracle_steps: 88, min_clearance: 3.2329, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.2834, average_visibility: 6.7138, dispersion: 2.9401, characteristic_dimension: 9.2046, tortuosity: 2.4645, trap_depth: 0.0003, score: 0.3524}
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
    oracle: {waypoints: [[39.947, 17.054], [37.0, 13.25], [30.125, 10.625], [27.625, 7.375], [25.625, 6.875], [23.625, 7.125], [21.625, 8.25], [20.0, 10.625], [20.25, 15.125], [12.625, 25.375], [6.859, 26.247]], planned_length: 48.6345, driven_length: 47.7149, optimal_time: 15.905, step_limit: 96, oracle_steps: 62, min_clearance: 2.4085, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5032, average_visibility: 6.3766, dispersion: 4.8265, characteristic_dimension: 5.2529, tortuosity: 1.4162, trap_depth: 0.0, score: 0.4332}
  - name: forest-hard-010
    dim: 2
    family: forest
    tier: hard
    step_limit: 64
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
    oracle: {waypoints: [[31.845, 16.994], [24.625, 30.625], [21.75, 33.25], [13.375, 43.875], [13.467, 44.614]], planned_length: 33.5918, driven_length: 31.8516, optimal_time: 10.6172, step_limit: 64, oracle_steps: 33, min_clearance: 1.6318, buffer: 0.5, swept: false}
    metrics: {closest_obstacle: 2.0032, average_visibility: 6.2663, dispersion: 5.3382, characteristic_dimension: 4.2827, tortuosity: 1.0125, trap_depth: 0.1122, score: 0.4321}
  - name: forest-hard-011
    dim: 2
    family: forest
    tier: hard
    step_limit: 78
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
    oracle: {waypoints: [[34.142, 44.958], [36.125, 38.25], [35.75, 34.5], [28.75, 27.125], [27.875, 24.5], [19.625, 17.375], [20.279, 12.43]], planned_length: 39.5877, driven_length: 38.7864, optimal_time: 12.9288, step_limit: 78, oracle_steps: 46, min_clearance: 2.2706, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.6246, average_visibility: 6.3086, dispersion: 5.075, characteristic_dimension: 5.2981, tortuosity: 1.1196, trap_depth: 0.0089, score: 0.4046}
  - name: forest-hard-012
    dim: 2
    family: forest
    tier: hard
    step_limit: 111
    start: {position: [10.649, 19.749], heading: -0.007}
    target: {center: [38.94, 30.002], radius: 2.0}
    obstacles:
      - {center: [25.26, 5.274], radius: 1.917}
      - {center: [15.749, 35.462], radius: 1.608}
      - {center: [33.874, 10.577], radius: 1.733}
      - {center: [37.63, 15.93], radius: 1.3}
      - {center: [18.682, 21.497], radius: 1.718}
      - {center: [27.099, 19.483], radius: 1.955}
      - {center: [30.616, 37.854], radius: 2.289}
      - {center: [16.147, 41.968], radius: 1.736}
      - {center: [32.491, 27.212], radius: 1.536}
      - {center: [23.158, 30.972], radius: 2.378}
      - {center: [18.694, 14.59], radius: 1.078}
      - {center: [23.308, 42.597], radius: 1.144}
      - {center: [38.333, 22.501], radius: 1.103}
      - {center: [40.738, 9.644], radius: 1.104}
      - {center: [8.343, 38.051], radius: 2.325}
      - {center: [29.675, 47.626], radius: 2.173}
      - {center: [14.038, 27.58], radius: 1.57}
    oracle: {waypoints: [[10.649, 19.749], [16.0, 10.875], [18.375, 10.0], [20.5, 10.375], [30.25, 15.0], [32.25, 17.625], [32.125, 21.75], [28.0, 24.875], [27.5, 26.5], [28.625, 29.875], [29.0, 30.875], [30.5, 31.875], [33.625, 32.125], [38.94, 30.002]], planned_length: 55.4316, driven_length: 55.038, optimal_time: 18.346, step_limit: 111, oracle_steps: 73, min_clearance: 2.8334, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.8872, average_visibility: 6.4876, dispersion: 4.583, characteristic_dimension: 6.1488, tortuosity: 1.8421, trap_depth: 0.0164, score: 0.4278}
  - name: forest-hard-013
    dim: 2
    family: forest
    tier: hard
    step_limit: 164
    start: {position: [31.223, 5.577], heading: 1.905}
    target: {center: [27.482, 41.168], radius: 2.0}
    obstacles:
      - {center: [48.38, 18.509], radius: 1.983}
      - {center: [37.917, 12.605], radius: 2.399}
      - {center: [47.404, 11.722], radius: 1.545}
      - {center: [25.783, 12.703], radius: 1.5}
      - {center: [10.801, 10.1], radius: 2.423}
      - {center: [48.68, 28.176], radius: 1.234}
      - {center: [18.246, 22.283], radius: 2.278}
      - {center: [14.961, 32.425], radius: 1.403}
      - {center: [32.255, 18.624], radius: 2.012}
      - {center: [21.964, 33.622], radius: 1.737}
      - {center: [38.864, 36.151], radius: 1.815}
      - {center: [34.038, 25.982], radius: 2.494}
      - {center: [24.446, 26.955], radius: 2.135}
      - {center: [10.036, 18.687], radius: 2.36}
      - {center: [45.711, 39.418], radius: 1.303}
      - {center: [41.216, 20.02], radius: 1.162}
      - {center: [28.54, 35.784], radius: 1.21}
      - {center: [9.84, 37.239], radius: 1.219}
      - {center: [10.191, 27.019], radius: 2.053}
    oracle: {waypoints: [[31.223, 5.577], [9.25, 4.375], [7.0, 5.5], [5.25, 8.0], [4.875, 9.625], [4.125, 19.125], [5.25, 38.375], [6.375, 40.5], [8.875, 41.875], [27.482, 41.168]], planned_length: 81.9312, driven_length: 81.5684, optimal_time: 27.1895, step_limit: 164, oracle_steps: 90, min_clearance: 3.3001, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.2094, average_visibility: 6.4813, dispersion: 3.7508, characteristic_dimension: 7.6772, tortuosity: 2.2894, trap_depth: 0.0001, score: 0.395}
  - name: forest-hard-014
    dim: 2
    family: forest
    tier: hard
    step_limit: 96
    start: {position: [21.376, 10.591], heading: 1.679}
    target: {center: [15.157, 44.498], radius: 2.0}
    obstacles:
      - {center: [18.932, 40.305], radius: 2.041}
      - {center: [22.434, 16.684], radius: 2.131}
      - {center: [17.089, 28.676], radius: 1.272}
      - {center: [5.999, 37.449], radius: 2.25}
      - {center: [27.828, 39.391], radius: 1.054}
      - {center: [33.576, 18.281], radius: 1.349}
      - {center: [1.747, 29.714], radius: 2.343}
      - {center: [10.926, 16.207], radius: 1.611}
      - {center: [2.498, 21.978], radius: 1.948}
      - {center: [27.056, 24.638], radius: 1.736}
      - {center: [10.689, 32.344], radius: 1.63}
      - {center: [31.181, 31.393], radius: 2.419}
      - {center: [4.119, 14.49], radius: 1.219}
      - {center: [38.886, 22.447], radius: 1.841}
      - {center: [35.832, 38.533], radius: 1.268}
      - {center: [22.585, 32.701], radius: 1.838}
      - {center: [17.3, 21.378], radius: 1.589}
      - {center: [32.105, 44.416], radius: 2.345}
      - {center: [10.958, 24.468], radius: 2.173}
    oracle: {waypoints: [[21.376, 10.591], [26.5, 13.5], [27.5, 15.75], [27.25, 17.25], [22.375, 23.875], [23.5, 27.875], [26.25, 30.0], [26.875, 34.0], [22.625, 43.5], [20.875, 45.0], [15.157, 44.498]], planned_length: 48.2317, driven_length: 47.9968, optimal_time: 15.9989, step_limit: 96, oracle_steps: 66, min_clearance: 1.9255, buffer: 0.5, swept: false}
    metrics: {closest_obstacle: 2.0183, average_visibility: 6.0813, dispersion: 5.5361, characteristic_dimension: 4.5499, tortuosity: 1.3991, trap_depth: 0.0, score: 0.4789}
  - name: forest-hard-015
    dim: 2
    family: forest
    tier: hard
    step_limit: 97
    start: {position: [38.539, 32.005], heading: -2.656}
    target: {center: [13.238, 13.704], radius: 2.0}
    obstacles:
      - {center: [25.318, 12.177], radius: 2.224}
      - {center: [27.053, 5.246], radius: 1.141}
      - {center: [39.903, 18.883], radius: 1.422}
      - {center: [29.545, 30.492], radius: 1.3}
      - {center: [15.271, 32.929], radius: 1.051}
      - {center: [34.213, 14.564], radius: 1.379}
      - {center: [22.355, 40.104], radius: 1.44}
      - {center: [9.12, 29.951], radius: 1.28}
      - {center: [32.512, 8.913], radius: 1.136}
      - {center: [40.546, 13.209], radius: 1.02}
      - {center: [24.533, 25.225], radius: 1.103}
      - {center: [18.481, 16.686], radius: 2.014}
      - {center: [29.637, 36.465], radius: 1.141}
      - {center: [12.862, 21.811], radius: 1.325}
      - {center: [38.198, 25.068], radius: 1.894}
      - {center: [18.449, 27.597], radius: 1.455}
      - {center: [31.182, 19.291], radius: 1.071}
      - {center: [22.826, 32.639], radius: 2.191}
    oracle: {waypoints: [[38.539, 32.005], [25.625, 20.75], [17.625, 22.625], [14.5, 25.75], [13.25, 26.625], [9.75, 25.375], [8.375, 23.625], [8.125, 20.875], [8.75, 19.25], [13.238, 13.704]], planned_length: 48.8712, driven_length: 48.0178, optimal_time: 16.0059, step_limit: 97, oracle_steps: 61, min_clearance: 2.2646, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.6187, average_visibility: 6.4461, dispersion: 5.2284, characteristic_dimension: 5.2662, tortuosity: 1.5651, trap_depth: 0.0, score: 0.4474}
  - name: forest-hard-016
    dim: 2
    family: forest
    tier: hard
    step_limit: 76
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
    oracle: {waypoints: [[11.202, 40.68], [16.125, 37.5], [17.0, 35.25], [16.75, 33.75], [12.125, 21.125], [14.25, 16.5], [15.5, 14.5], [15.625, 11.75], [12.88, 6.597]], planned_length: 39.2808, driven_length: 37.9686, optimal_time: 12.6562, step_limit: 76, oracle_steps: 46, min_clearance: 2.6592, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.9801, average_visibility: 6.4995, dispersion: 3.9748, characteristic_dimension: 6.7641, tortuosity: 1.1511, trap_depth: 0.003, score: 0.3481}
  - name: forest-hard-017
    dim: 2
    family: forest
    tier: hard
    step_limit: 107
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
    oracle: {waypoints: [[10.507, 41.485], [20.25, 45.0], [22.375, 44.875], [24.25, 43.875], [25.25, 42.625], [25.875, 39.5], [22.125, 28.875], [22.375, 25.875], [25.25, 23.0], [26.0, 20.875], [24.25, 11.0], [21.361, 9.141]], planned_length: 53.4604, driven_length: 53.149, optimal_time: 17.7163, step_limit: 107, oracle_steps: 67, min_clearance: 2.4453, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5164, average_visibility: 6.3416, dispersion: 5.107, characteristic_dimension: 5.5909, tortuosity: 1.567, trap_depth: 0.0022, score: 0.4457}
  - name: forest-hard-018
    dim: 2
    family: forest
    tier: hard
    step_limit: 103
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
    oracle: {waypoints: [[19.028, 16.536], [11.875, 22.75], [11.0, 25.375], [11.5, 27.5], [15.625, 30.625], [19.625, 33.375], [25.875, 32.625], [29.0, 35.375], [32.625, 40.875], [34.125, 42.0], [36.5, 41.875], [38.5, 40.875], [40.855, 37.648]], planned_length: 51.9834, driven_length: 51.3638, optimal_time: 17.1213, step_limit: 103, oracle_steps: 68, min_clearance: 2.2777, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5024, average_visibility: 6.4089, dispersion: 4.6507, characteristic_dimension: 5.3813, tortuosity: 1.7119, trap_depth: 0.0033, score: 0.4472}
  - name: forest-hard-019
    dim: 2
    family: forest
    tier: hard
    step_limit: 83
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
    oracle: {waypoints: [[7.444, 9.997], [18.125, 6.75], [20.375, 7.0], [22.25, 9.0], [24.625, 14.25], [30.75, 19.0], [31.5, 19.75], [34.25, 19.375], [41.338, 14.823]], planned_length: 41.9421, driven_length: 41.2994, optimal_time: 13.7665, step_limit: 83, oracle_steps: 49, min_clearance: 2.1819, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5345, average_visibility: 6.3532, dispersion: 5.3018, characteristic_dimension: 5.8811, tortuosity: 1.2251, trap_depth: 0.0359, score: 0.4157}
  - name: forest-hard-020
    dim: 2
    family: forest
    tier: hard
    step_limit: 142
    start: {position: [19.171, 14.957], heading: 1.275}
    target: {center: [25.71, 44.649], radius: 2.0}
    obstacles:
      - {center: [8.834, 30.868], radius: 1.187}
      - {center: [10.441, 43.553], radius: 1.973}
      - {center: [21.557, 36.582], radius: 1.017}
      - {center: [38.262, 39.768], radius: 1.597}
      - {center: [5.876, 23.392], radius: 1.388}
      - {center: [17.822, 30.25], radius: 2.142}
      - {center: [40.302, 23.532], radius: 1.385}
      - {center: [26.448, 28.495], radius: 1.701}
      - {center: [31.914, 41.049], radius: 1.152}
      - {center: [42.45, 33.255], radius: 1.354}
      - {center: [15.18, 22.953], radius: 2.458}
      - {center: [34.173, 15.949], radius: 1.978}
      - {center: [35.08, 28.252], radius: 1.573}
      - {center: [28.692, 36.223], radius: 1.498}
      - {center: [13.306, 37.221], radius: 1.85}
      - {center: [6.071, 36.315], radius: 1.846}
      - {center: [27.694, 19.752], radius: 1.069}
      - {center: [2.917, 30.224], radius: 1.326}
      - {center: [21.32, 43.143], radius: 1.333}
    oracle: {waypoints: [[19.171, 14.957], [24.875, 22.5], [30.0, 24.625], [30.375, 25.875], [31.0, 31.25], [33.25, 33.0], [36.375, 33.125], [40.875, 28.625], [44.0, 28.625], [45.75, 29.625], [46.875, 31.25], [47.375, 33.375], [47.0, 35.0], [42.0, 43.25], [38.375, 44.875], [31.0, 45.625], [25.71, 44.649]], planned_length: 71.4426, driven_length: 70.7912, optimal_time: 23.5971, step_limit: 142, oracle_steps: 91, min_clearance: 2.4649, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5024, average_visibility: 6.3115, dispersion: 5.122, characteristic_dimension: 5.3715, tortuosity: 2.3498, trap_depth: 0.0087, score: 0.4861}
  - name: forest-hard-021
    dim: 2
    family: forest
    tier: hard
    step_limit: 92
    start: {position: [12.706, 32.598], heading: -0.416}
    target: {center: [36.186, 9.758], radius: 2.0}
    obstacles:
      - {center: [39.961, 24.358], radius: 2.117}
      - {center: [25.107, 36.388], radius: 1.858}
      - {center: [25.55, 26.677], radius: 1.114}
      - {center: [8.483, 20.485], radius: 2.356}
      - {center: [33.213, 15.675], radius: 1.771}
      - {center: [18.826, 9.296], radius: 2.306}
      - {center: [16.544, 18.289], radius: 2.188}
      - {center: [30.026, 7.165], radius: 2.03}
      - {center: [14.303, 25.794], radius: 1.621}
      - {center: [31.719, 35.897], radius: 1.762}
      - {center: [18.349, 31.743], radius: 1.14}
      - {center: [8.973, 10.554], radius: 2.103}
      - {center: [42.445, 31.376], radius: 1.5}
      - {center: [25.362, 17.203], radius: 1.342}
      - {center: [32.243, 27.125], radius: 1.325}
      - {center: [29.69, 22.091], radius: 1.069}
      - {center: [15.811, 3.181], radius: 1.182}
    oracle: {waypoints: [[12.706, 32.598], [16.75, 36.125], [18.625, 36.375], [20.0, 35.75], [22.25, 32.625], [21.125, 15.5], [21.5, 14.375], [26.125, 11.875], [29.75, 12.25], [36.186, 9.758]], planned_length: 46.7698, driven_length: 45.8403, optimal_time: 15.2801, step_limit: 92, oracle_steps: 61, min_clearance: 2.2566, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5428, average_visibility: 6.2919, dispersion: 5.3651, characteristic_dimension: 5.3, tortuosity: 1.4278, trap_depth: 0.0, score: 0.4455}
  - name: forest-hard-022
    dim: 2
    family: forest
    tier: hard
    step_limit: 124
    start: {position: [23.594, 39.003], heading: -1.272}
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
      - {center: [37.084, 22.467], radius: 1.355}
      - {center: [31.421, 35.229], radius: 1.718}
      - {center: [16.739, 25.955], radius: 1.12}
      - {center: [12.688, 16.55], radius: 1.694}
      - {center: [21.263, 16.063], radius: 2.444}
      - {center: [44.627, 34.373], radius: 1.167}
      - {center: [16.928, 2.935], radius: 1.213}
      - {center: [28.191, 19.896], radius: 1.582}
    oracle: {waypoints: [[23.594, 39.003], [19.5, 37.125], [18.25, 35.75], [17.25, 32.875], [17.625, 30.5], [20.125, 28.125], [22.125, 26.625], [29.0, 28.75], [30.875, 29.75], [32.25, 29.875], [34.625, 29.125], [39.75, 26.25], [45.375, 17.5], [45.625, 14.125], [44.5, 11.75], [37.071, 6.373]], planned_length: 62.4126, driven_length: 61.7633, optimal_time: 20.5878, step_limit: 124, oracle_steps: 78, min_clearance: 2.5424, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.786, average_visibility: 6.4123, dispersion: 4.2869, characteristic_dimension: 5.6537, tortuosity: 1.7679, trap_depth: 0.0235, score: 0.4304}
  - name: forest-hard-023
    dim: 2
    family: forest
    tier: hard
    step_limit: 125
    start: {position: [7.527, 14.029], heading: 0.546}
    target: {center: [37.41, 31.811], radius: 2.0}
    obstacles:
      - {center: [9.36, 31.409], radius: 1.256}
      - {center: [22.195, 39.57], radius: 1.373}
      - {center: [14.641, 39.214], radius: 2.038}
      - {center: [15.525, 8.532], radius: 1.27}
      - {center: [24.321, 25.443], radius: 2.428}
      - {center: [33.765, 25.568], radius: 1.774}
      - {center: [36.859, 14.353], radius: 2.092}
      - {center: [30.078, 39.522], radius: 1.363}
      - {center: [26.598, 16.107], radius: 1.171}
      - {center: [14.17, 25.101], radius: 1.044}
      - {center: [43.328, 12.379], radius: 1.658}
      - {center: [21.757, 2.522], radius: 1.915}
      - {center: [28.975, 32.977], radius: 1.644}
      - {center: [27.939, 9.172], radius: 1.86}
      - {center: [19.712, 19.195], radius: 2.154}
      - {center: [6.599, 24.499], radius: 2.016}
      - {center: [40.701, 19.725], radius: 1.117}
      - {center: [14.216, 14.108], radius: 1.444}
    oracle: {waypoints: [[7.527, 14.029], [12.25, 5.0], [14.875, 3.75], [16.5, 4.25], [20.25, 7.75], [23.125, 7.5], [26.5, 4.375], [28.375, 3.75], [31.0, 4.75], [32.875, 7.0], [31.375, 15.5], [32.125, 16.5], [38.75, 23.875], [39.0, 26.25], [37.41, 31.811]], planned_length: 63.0936, driven_length: 62.3902, optimal_time: 20.7967, step_limit: 125, oracle_steps: 87, min_clearance: 2.4013, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5259, average_visibility: 6.2801, dispersion: 4.3937, characteristic_dimension: 5.3132, tortuosity: 1.8144, trap_depth: 0.0069, score: 0.4508}
  - name: forest-hard-024
    dim: 2
    family: forest
    tier: hard
    step_limit: 84
    start: {position: [33.201, 13.684], heading: 1.609}
    target: {center: [16.03, 43.705], radius: 2.0}
    obstacles:
      - {center: [32.995, 46.101], radius: 2.306}
      - {center: [12.522, 12.939], radius: 2.053}
      - {center: [44.316, 33.113], radius: 1.204}
      - {center: [41.968, 26.932], radius: 1.128}
      - {center: [29.42, 36.975], radius: 1.755}
      - {center: [21.456, 12.675], radius: 1.137}
      - {center: [10.425, 27.409], radius: 1.696}
      - {center: [18.938, 33.585], radius: 1.767}
      - {center: [24.71, 27.849], radius: 1.089}
      - {center: [4.952, 31.194], radius: 1.119}
      - {center: [41.083, 39.495], radius: 2.212}
      - {center: [34.101, 25.45], radius: 1.534}
      - {center: [28.316, 21.346], radius: 2.019}
      - {center: [10.177, 33.26], radius: 1.063}
      - {center: [15.465, 23.726], radius: 1.361}
      - {center: [10.586, 21.184], radius: 1.099}
      - {center: [22.347, 44.306], radius: 2.351}
      - {center: [16.986, 18.248], radius: 1.145}
      - {center: [15.387, 39.235], radius: 1.157}
    oracle: {waypoints: [[33.201, 13.684], [25.25, 16.75], [20.375, 23.875], [19.625, 24.75], [14.625, 32.375], [11.25, 39.125], [11.125, 41.125], [14.375, 43.875], [16.03, 43.705]], planned_length: 42.8971, driven_length: 41.8137, optimal_time: 13.9379, step_limit: 84, oracle_steps: 51, min_clearance: 2.493, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5048, average_visibility: 6.4406, dispersion: 5.4566, characteristic_dimension: 5.7559, tortuosity: 1.2403, trap_depth: 0.1119, score: 0.4231}
  - name: forest-hard-025
    dim: 2
    family: forest
    tier: hard
    step_limit: 67
    start: {position: [41.009, 15.75], heading: 2.333}
    target: {center: [14.523, 30.856], radius: 2.0}
    obstacles:
      - {center: [29.186, 11.298], radius: 1.789}
      - {center: [21.77, 15.442], radius: 1.109}
      - {center: [22.164, 26.228], radius: 2.489}
      - {center: [34.674, 19.753], radius: 2.237}
      - {center: [26.361, 33.756], radius: 1.745}
      - {center: [36.172, 37.663], radius: 1.311}
      - {center: [25.249, 42.779], radius: 2.211}
      - {center: [18.306, 8.346], radius: 1.221}
      - {center: [41.055, 26.792], radius: 1.997}
      - {center: [13.55, 24.286], radius: 1.649}
      - {center: [13.099, 12.081], radius: 1.134}
      - {center: [34.146, 31.329], radius: 1.362}
      - {center: [42.746, 37.352], radius: 1.345}
      - {center: [25.948, 4.027], radius: 1.394}
      - {center: [27.574, 17.848], radius: 1.728}
      - {center: [29.832, 25.349], radius: 1.131}
    oracle: {waypoints: [[41.009, 15.75], [39.375, 22.125], [29.875, 29.875], [26.5, 29.625], [21.75, 31.625], [14.523, 30.856]], planned_length: 34.6472, driven_length: 33.2362, optimal_time: 11.0787, step_limit: 67, oracle_steps: 39, min_clearance: 1.9305, buffer: 0.5, swept: false}
    metrics: {closest_obstacle: 2.0084, average_visibility: 6.1295, dispersion: 5.4429, characteristic_dimension: 4.4496, tortuosity: 1.1363, trap_depth: 0.1161, score: 0.4528}
  - name: forest-hard-026
    dim: 2
    family: forest
    tier: hard
    step_limit: 135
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
    oracle: {waypoints: [[9.95, 34.025], [3.625, 14.875], [3.875, 12.5], [5.25, 10.25], [7.625, 9.0], [18.875, 8.875], [33.25, 14.75], [39.875, 24.375], [39.898, 26.008]], planned_length: 67.9741, driven_length: 67.1949, optimal_time: 22.3983, step_limit: 135, oracle_steps: 76, min_clearance: 2.4671, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5038, average_visibility: 6.5507, dispersion: 3.6264, characteristic_dimension: 6.3173, tortuosity: 2.1925, trap_depth: 0.0166, score: 0.4299}
  - name: forest-hard-027
    dim: 2
    family: forest
    tier: hard
    step_limit: 109
    start: {position: [26.691, 7.674], heading: 1.082}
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
      - {center: [16.1, 33.43], radius: 2.158}
      - {center: [30.339, 27.937], radius: 1.381}
      - {center: [41.634, 14.605], radius: 1.164}
      - {center: [33.515, 12.568], radius: 2.486}
      - {center: [24.351, 32.038], radius: 2.431}
      - {center: [14.714, 40.079], radius: 1.403}
      - {center: [47.556, 9.001], radius: 2.326}
      - {center: [25.96, 15.751], radius: 1.75}
      - {center: [39.162, 34.097], radius: 1.44}
      - {center: [44.836, 23.032], radius: 1.252}
    oracle: {waypoints: [[26.691, 7.674], [21.375, 13.125], [20.75, 15.0], [21.0, 17.5], [22.5, 19.75], [28.375, 23.875], [32.875, 24.125], [33.375, 24.75], [35.125, 29.625], [36.375, 30.125], [41.25, 29.875], [41.875, 30.125], [43.375, 33.125], [43.875, 34.5], [43.875, 35.625], [42.5, 37.75], [40.5, 38.875], [34.554, 38.201]], planned_length: 56.1254, driven_length: 54.3988, optimal_time: 18.1329, step_limit: 109, oracle_steps: 80, min_clearance: 2.2154, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5541, average_visibility: 6.3271, dispersion: 5.1327, characteristic_dimension: 5.28, tortuosity: 1.7804, trap_depth: 0.0, score: 0.4629}
  - name: forest-hard-028
    dim: 2
    family: forest
    tier: hard
    step_limit: 79
    start: {position: [38.493, 31.181], heading: -2.021}
    target: {center: [15.045, 5.403], radius: 2.0}
    obstacles:
      - {center: [35.051, 25.247], radius: 1.63}
      - {center: [20.536, 29.928], radius: 2.431}
      - {center: [19.276, 21.119], radius: 2.149}
      - {center: [11.351, 13.228], radius: 1.915}
      - {center: [43.547, 18.639], radius: 1.862}
      - {center: [34.574, 16.833], radius: 1.435}
      - {center: [39.933, 5.775], radius: 1.64}
      - {center: [23.791, 13.939], radius: 1.727}
      - {center: [22.055, 40.52], radius: 2.402}
      - {center: [6.232, 23.24], radius: 1.528}
      - {center: [23.073, 5.672], radius: 1.199}
      - {center: [11.952, 30.552], radius: 1.633}
      - {center: [28.026, 26.8], radius: 1.983}
      - {center: [31.515, 6.329], radius: 2.431}
      - {center: [16.969, 10.294], radius: 1.339}
      - {center: [5.813, 16.609], radius: 1.382}
    oracle: {waypoints: [[38.493, 31.181], [39.625, 24.5], [38.875, 22.625], [35.875, 20.875], [33.0, 21.0], [30.5, 18.25], [27.5, 11.0], [22.5, 9.625], [22.5, 9.5], [15.045, 5.403]], planned_length: 40.5264, driven_length: 39.3386, optimal_time: 13.1129, step_limit: 79, oracle_steps: 51, min_clearance: 1.8107, buffer: 0.5, swept: false}
    metrics: {closest_obstacle: 2.0213, average_visibility: 6.275, dispersion: 5.2195, characteristic_dimension: 5.2878, tortuosity: 1.163, trap_depth: 0.0236, score: 0.4328}
  - name: forest-hard-029
    dim: 2
    family: forest
    tier: hard
    step_limit: 109
    start: {position: [43.154, 9.208], heading: -2.53}
    target: {center: [9.131, 5.452], radius: 2.0}
    obstacles:
      - {center: [29.652, 12.07], radius: 2.331}
      - {center: [23.732, 5.401], radius: 1.315}
      - {center: [35.667, 20.569], radius: 1.137}
      - {center: [20.595, 15.357], radius: 1.95}
      - {center: [10.422, 18.111], radius: 2.461}
      - {center: [39.105, 1.209], radius: 1.828}
      - {center: [27.683, 26.151], radius: 1.513}
      - {center: [30.673, 4.694], radius: 1.597}
      - {center: [16.876, 4.836], radius: 1.049}
      - {center: [17.024, 26.129], radius: 1.753}
      - {center: [36.545, 14.664], radius: 1.361}
    oracle: {waypoints: [[43.154, 9.208], [39.625, 23.0], [37.5, 24.875], [34.75, 25.125], [32.5, 24.0], [25.375, 14.875], [24.375, 12.25], [20.25, 8.75], [15.25, 9.125], [9.131, 5.452]], planned_length: 54.294, driven_length: 54.2784, optimal_time: 18.0928, step_limit: 109, oracle_steps: 67, min_clearance: 2.2434, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.6652, average_visibility: 6.5595, dispersion: 4.0, characteristic_dimension: 5.366, tortuosity: 1.5862, trap_depth: 0.0005, score: 0.4176}
  - name: forest-hard-030
    dim: 2
    family: forest
    tier: hard
    step_limit: 62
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
    oracle: {waypoints: [[31.452, 37.934], [22.75, 26.125], [14.5, 21.5], [8.887, 16.505]], planned_length: 31.6406, driven_length: 30.7963, optimal_time: 10.2654, step_limit: 62, oracle_steps: 32, min_clearance: 2.1564, buffer: 0.5, swept: false}
    metrics: {closest_obstacle: 2.0931, average_visibility: 6.4002, dispersion: 5.125, characteristic_dimension: 4.7256, tortuosity: 1.0168, trap_depth: 0.0, score: 0.413}
  - name: forest-hard-031
    dim: 2
    family: forest
    tier: hard
    step_limit: 146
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
    oracle: {waypoints: [[12.133, 10.585], [6.625, 30.625], [6.75, 32.125], [7.625, 34.0], [8.75, 35.0], [18.75, 41.125], [28.625, 43.875], [31.0, 43.375], [32.75, 42.125], [40.625, 29.125], [40.536, 23.289]], planned_length: 73.4537, driven_length: 72.8142, optimal_time: 24.2714, step_limit: 146, oracle_steps: 81, min_clearance: 2.7139, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.0057, average_visibility: 6.7748, dispersion: 2.6508, characteristic_dimension: 9.7153, tortuosity: 2.3607, trap_depth: 0.0, score: 0.3426}
  - name: forest-hard-032
    dim: 2
    family: forest
    tier: hard
    step_limit: 79
    start: {position: [36.21, 40.071], heading: -2.727}
    target: {center: [5.482, 21.484], radius: 2.0}
    obstacles:
      - {center: [17.674, 48.763], radius: 2.474}
      - {center: [18.869, 19.585], radius: 1.29}
      - {center: [12.169, 25.46], radius: 2.245}
      - {center: [2.804, 30.532], radius: 1.709}
      - {center: [26.032, 40.218], radius: 1.536}
      - {center: [3.878, 37.479], radius: 2.097}
      - {center: [25.537, 12.246], radius: 1.157}
      - {center: [23.387, 25.657], radius: 1.393}
      - {center: [37.552, 22.993], radius: 1.946}
      - {center: [30.209, 32.278], radius: 2.279}
      - {center: [15.854, 10.587], radius: 1.919}
      - {center: [12.41, 36.048], radius: 1.39}
      - {center: [15.312, 41.365], radius: 1.222}
      - {center: [24.766, 47.042], radius: 1.773}
      - {center: [21.402, 33.277], radius: 1.089}
      - {center: [27.033, 18.825], radius: 2.477}
      - {center: [9.407, 44.821], radius: 2.388}
    oracle: {waypoints: [[36.21, 40.071], [26.75, 36.0], [25.375, 34.5], [24.875, 30.875], [24.875, 30.25], [23.75, 30.0], [20.625, 29.125], [15.125, 21.375], [14.25, 20.25], [12.875, 19.75], [5.482, 21.484]], planned_length: 41.0008, driven_length: 39.2037, optimal_time: 13.0679, step_limit: 79, oracle_steps: 51, min_clearance: 2.34, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5083, average_visibility: 6.2844, dispersion: 4.7952, characteristic_dimension: 5.2114, tortuosity: 1.1417, trap_depth: 0.0, score: 0.4069}
  - name: forest-hard-033
    dim: 2
    family: forest
    tier: hard
    step_limit: 88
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
    oracle: {waypoints: [[9.837, 22.772], [17.75, 27.5], [26.25, 30.125], [27.125, 30.5], [30.5, 29.25], [33.5, 21.5], [33.5, 19.375], [34.75, 18.25], [41.625, 10.875], [41.636, 10.016]], planned_length: 45.7236, driven_length: 43.8208, optimal_time: 14.6069, step_limit: 88, oracle_steps: 53, min_clearance: 2.2029, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.503, average_visibility: 6.4148, dispersion: 4.9674, characteristic_dimension: 5.7602, tortuosity: 1.3345, trap_depth: 0.0002, score: 0.4203}
  - name: forest-hard-034
    dim: 2
    family: forest
    tier: hard
    step_limit: 114
    start: {position: [25.227, 43.517], heading: -1.601}
    target: {center: [30.623, 11.121], radius: 2.0}
    obstacles:
      - {center: [18.284, 26.43], radius: 1.995}
      - {center: [32.657, 38.112], radius: 2.17}
      - {center: [11.041, 33.431], radius: 2.041}
      - {center: [12.074, 16.431], radius: 2.481}
      - {center: [19.652, 34.776], radius: 1.034}
      - {center: [34.501, 26.949], radius: 1.024}
      - {center: [38.206, 18.806], radius: 1.058}
      - {center: [27.438, 29.791], radius: 2.317}
      - {center: [25.372, 20.721], radius: 2.236}
      - {center: [45.68, 38.067], radius: 2.495}
      - {center: [41.631, 26.957], radius: 1.528}
      - {center: [47.335, 22.336], radius: 1.387}
      - {center: [37.62, 32.766], radius: 1.739}
      - {center: [22.277, 12.547], radius: 2.482}
      - {center: [32.141, 21.735], radius: 1.045}
    oracle: {waypoints: [[25.227, 43.517], [16.0, 37.5], [16.25, 36.375], [15.125, 30.25], [13.0, 28.125], [13.0, 26.375], [18.0, 17.375], [16.375, 11.5], [17.125, 9.5], [19.25, 7.375], [22.125, 6.5], [24.875, 7.125], [30.623, 11.121]], planned_length: 57.5089, driven_length: 56.8978, optimal_time: 18.9659, step_limit: 114, oracle_steps: 75, min_clearance: 2.5751, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.551, average_visibility: 6.439, dispersion: 3.7414, characteristic_dimension: 5.8495, tortuosity: 1.7511, trap_depth: 0.0, score: 0.4211}
  - name: forest-hard-035
    dim: 2
    family: forest
    tier: hard
    step_limit: 99
    start: {position: [7.957, 12.14], heading: 1.699}
    target: {center: [18.686, 43.82], radius: 2.0}
    obstacles:
      - {center: [8.69, 41.903], radius: 1.464}
      - {center: [4.891, 19.784], radius: 2.272}
      - {center: [0.606, 35.548], radius: 2.475}
      - {center: [12.753, 25.508], radius: 1.196}
      - {center: [29.038, 25.616], radius: 1.68}
      - {center: [21.537, 24.7], radius: 2.149}
      - {center: [29.233, 17.25], radius: 1.814}
      - {center: [24.091, 34.613], radius: 2.441}
      - {center: [21.899, 14.004], radius: 2.256}
      - {center: [10.843, 31.907], radius: 2.157}
      - {center: [2.906, 27.991], radius: 1.379}
      - {center: [14.568, 17.643], radius: 2.05}
      - {center: [14.638, 39.272], radius: 2.02}
    oracle: {waypoints: [[7.957, 12.14], [10.25, 20.75], [7.125, 28.5], [6.125, 30.75], [5.25, 39.25], [3.75, 41.375], [4.125, 43.875], [5.5, 45.75], [7.5, 46.75], [10.25, 46.625], [18.686, 43.82]], planned_length: 49.6068, driven_length: 49.0463, optimal_time: 16.3488, step_limit: 99, oracle_steps: 57, min_clearance: 2.355, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5249, average_visibility: 6.0088, dispersion: 5.44, characteristic_dimension: 5.3455, tortuosity: 1.4831, trap_depth: 0.0, score: 0.458}
  - name: forest-hard-036
    dim: 2
    family: forest
    tier: hard
    step_limit: 132
    start: {position: [25.105, 6.846], heading: 1.097}
    target: {center: [25.562, 38.784], radius: 2.0}
    obstacles:
      - {center: [34.147, 25.698], radius: 1.985}
      - {center: [35.985, 12.494], radius: 1.653}
      - {center: [21.894, 29.649], radius: 1.211}
      - {center: [41.389, 33.889], radius: 1.448}
      - {center: [9.193, 36.848], radius: 1.467}
      - {center: [6.87, 17.936], radius: 1.633}
      - {center: [11.911, 11.053], radius: 1.386}
      - {center: [14.667, 19.699], radius: 1.96}
      - {center: [21.526, 15.912], radius: 2.009}
      - {center: [21.252, 22.828], radius: 1.514}
      - {center: [34.337, 34.926], radius: 2.425}
      - {center: [17.12, 35.674], radius: 1.943}
      - {center: [12.305, 28.192], radius: 1.795}
      - {center: [6.022, 27.449], radius: 1.338}
      - {center: [42.025, 20.48], radius: 1.04}
      - {center: [29.387, 15.504], radius: 1.195}
      - {center: [28.114, 30.664], radius: 1.65}
    oracle: {waypoints: [[25.105, 6.846], [37.75, 7.625], [40.0, 9.25], [46.375, 19.125], [46.125, 35.375], [44.5, 37.75], [40.625, 38.875], [34.625, 40.875], [32.625, 40.625], [25.562, 38.784]], planned_length: 66.0022, driven_length: 65.5077, optimal_time: 21.8359, step_limit: 132, oracle_steps: 74, min_clearance: 3.0977, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.128, average_visibility: 6.5071, dispersion: 3.0226, characteristic_dimension: 6.9388, tortuosity: 2.0664, trap_depth: 0.0, score: 0.385}
  - name: forest-hard-037
    dim: 2
    family: forest
    tier: hard
    step_limit: 108
    start: {position: [10.41, 44.517], heading: -0.485}
    target: {center: [41.98, 35.103], radius: 2.0}
    obstacles:
      - {center: [21.553, 43.077], radius: 2.107}
      - {center: [40.439, 47.115], radius: 1.378}
      - {center: [30.497, 45.373], radius: 1.176}
      - {center: [33.533, 37.424], radius: 1.695}
      - {center: [19.479, 29.135], radius: 1.273}
      - {center: [26.652, 34.607], radius: 2.167}
      - {center: [25.038, 25.51], radius: 1.209}
      - {center: [11.058, 27.035], radius: 2.139}
      - {center: [33.443, 18.214], radius: 1.424}
      - {center: [39.324, 39.84], radius: 1.149}
      - {center: [38.566, 30.867], radius: 1.966}
      - {center: [15.474, 38.316], radius: 1.464}
      - {center: [31.106, 25.535], radius: 1.379}
    oracle: {waypoints: [[10.41, 44.517], [10.75, 36.75], [12.25, 34.5], [16.0, 33.875], [21.375, 33.0], [24.0, 29.875], [26.25, 29.5], [33.125, 30.0], [35.875, 26.125], [37.5, 25.5], [40.125, 25.625], [42.5, 27.0], [43.875, 29.5], [43.875, 32.25], [41.98, 35.103]], planned_length: 53.8746, driven_length: 53.6965, optimal_time: 17.8988, step_limit: 108, oracle_steps: 73, min_clearance: 2.6737, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.6647, average_visibility: 6.3948, dispersion: 4.8018, characteristic_dimension: 5.7293, tortuosity: 1.6354, trap_depth: 0.0019, score: 0.4359}
  - name: forest-hard-038
    dim: 2
    family: forest
    tier: hard
    step_limit: 70
    start: {position: [31.077, 29.14], heading: -2.77}
    target: {center: [6.073, 10.846], radius: 2.0}
    obstacles:
      - {center: [10.452, 38.128], radius: 2.345}
      - {center: [34.123, 13.064], radius: 2.286}
      - {center: [19.182, 35.81], radius: 1.94}
      - {center: [22.465, 4.236], radius: 2.453}
      - {center: [32.259, 19.791], radius: 1.662}
      - {center: [21.267, 18.954], radius: 1.972}
      - {center: [5.726, 31.272], radius: 1.162}
      - {center: [11.329, 8.429], radius: 1.524}
      - {center: [4.056, 23.016], radius: 2.159}
      - {center: [13.497, 17.917], radius: 2.374}
      - {center: [12.723, 28.731], radius: 2.236}
      - {center: [26.153, 10.785], radius: 1.999}
      - {center: [29.561, 3.759], radius: 1.057}
      - {center: [23.034, 27.162], radius: 1.043}
      - {center: [15.074, 2.269], radius: 1.928}
      - {center: [5.411, 15.278], radius: 1.138}
    oracle: {waypoints: [[31.077, 29.14], [25.875, 16.125], [20.625, 12.625], [9.875, 13.125], [6.073, 10.846]], planned_length: 35.5202, driven_length: 34.7353, optimal_time: 11.5784, step_limit: 70, oracle_steps: 40, min_clearance: 2.2571, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5826, average_visibility: 6.3479, dispersion: 5.2917, characteristic_dimension: 5.7015, tortuosity: 1.1465, trap_depth: 0.0359, score: 0.4075}
  - name: forest-hard-039
    dim: 2
    family: forest
    tier: hard
    step_limit: 77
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
    oracle: {waypoints: [[17.087, 38.206], [20.125, 25.875], [23.625, 22.5], [25.875, 22.375], [32.75, 19.0], [35.875, 12.875], [35.965, 8.23]], planned_length: 38.9961, driven_length: 38.1442, optimal_time: 12.7147, step_limit: 77, oracle_steps: 43, min_clearance: 2.0684, buffer: 0.5, swept: false}
    metrics: {closest_obstacle: 2.0347, average_visibility: 6.4144, dispersion: 4.4076, characteristic_dimension: 4.4206, tortuosity: 1.1008, trap_depth: 0.0, score: 0.4166}
  - name: forest-hard-040
    dim: 2
    family: forest
    tier: hard
    step_limit: 142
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
    oracle: {waypoints: [[18.813, 44.521], [32.0, 44.875], [41.0, 42.125], [42.875, 40.0], [43.375, 38.125], [44.375, 21.0], [43.25, 18.75], [37.625, 12.0], [36.0, 10.75], [33.125, 10.125], [23.377, 11.31]], planned_length: 70.6453, driven_length: 70.6324, optimal_time: 23.5441, step_limit: 142, oracle_steps: 79, min_clearance: 3.1736, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.2668, average_visibility: 6.6215, dispersion: 3.5563, characteristic_dimension: 8.4332, tortuosity: 2.1074, trap_depth: 0.0231, score: 0.3687}
  - name: forest-hard-041
    dim: 2
    family: forest
    tier: hard
    step_limit: 107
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
    oracle: {waypoints: [[41.636, 40.085], [27.375, 43.125], [24.875, 42.25], [23.75, 40.5], [23.0, 37.0], [24.625, 21.0], [26.875, 18.75], [27.625, 16.375], [27.375, 15.5], [23.208, 9.194]], planned_length: 53.1133, driven_length: 53.025, optimal_time: 17.675, step_limit: 107, oracle_steps: 64, min_clearance: 2.1882, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5511, average_visibility: 6.5019, dispersion: 3.8692, characteristic_dimension: 5.3637, tortuosity: 1.4766, trap_depth: 0.0072, score: 0.4121}
  - name: forest-hard-042
    dim: 2
    family: forest
    tier: hard
    step_limit: 150
    start: {position: [41.676, 34.593], heading: -2.48}
    target: {center: [8.135, 23.489], radius: 2.0}
    obstacles:
      - {center: [23.016, 40.101], radius: 1.787}
      - {center: [39.097, 24.064], radius: 1.045}
      - {center: [12.414, 23.468], radius: 1.029}
      - {center: [20.825, 30.832], radius: 1.164}
      - {center: [10.864, 44.012], radius: 1.752}
      - {center: [33.54, 16.48], radius: 1.318}
      - {center: [23.711, 8.574], radius: 2.281}
      - {center: [35.598, 39.396], radius: 1.986}
      - {center: [29.276, 33.965], radius: 1.954}
      - {center: [8.513, 30.433], radius: 1.883}
      - {center: [28.545, 24.338], radius: 1.206}
      - {center: [26.798, 17.643], radius: 1.549}
      - {center: [17.065, 46.469], radius: 1.147}
      - {center: [11.766, 37.456], radius: 1.512}
      - {center: [40.535, 14.059], radius: 1.839}
      - {center: [19.677, 15.944], radius: 1.741}
      - {center: [19.7, 22.714], radius: 1.465}
      - {center: [32.57, 48.251], radius: 2.493}
      - {center: [24.483, 47.181], radius: 2.043}
      - {center: [34.571, 28.805], radius: 2.289}
    oracle: {waypoints: [[41.676, 34.593], [45.875, 14.625], [45.625, 12.375], [44.25, 10.125], [42.25, 9.0], [24.125, 2.75], [21.75, 3.125], [20.0, 4.125], [8.125, 18.125], [8.135, 23.489]], planned_length: 74.9144, driven_length: 74.8486, optimal_time: 24.9495, step_limit: 150, oracle_steps: 83, min_clearance: 3.3673, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.2501, average_visibility: 6.5712, dispersion: 3.2425, characteristic_dimension: 6.293, tortuosity: 2.1203, trap_depth: 0.0047, score: 0.3963}
  - name: forest-hard-043
    dim: 2
    family: forest
    tier: hard
    step_limit: 138
    start: {position: [39.065, 8.61], heading: 1.077}
    target: {center: [41.58, 40.54], radius: 2.0}
    obstacles:
      - {center: [38.365, 36.097], radius: 1.667}
      - {center: [45.678, 33.734], radius: 2.137}
      - {center: [32.613, 18.303], radius: 2.108}
      - {center: [39.854, 19.393], radius: 1.391}
      - {center: [31.893, 36.784], radius: 1.647}
      - {center: [29.23, 26.254], radius: 1.066}
      - {center: [49.44, 14.128], radius: 1.192}
      - {center: [24.038, 37.095], radius: 1.158}
      - {center: [39.953, 26.412], radius: 1.036}
      - {center: [42.96, 13.223], radius: 1.435}
      - {center: [25.315, 17.693], radius: 1.423}
      - {center: [45.384, 18.217], radius: 1.044}
      - {center: [20.566, 23.453], radius: 2.268}
    oracle: {waypoints: [[39.065, 8.61], [22.5, 13.625], [15.75, 20.25], [14.75, 23.125], [15.375, 26.0], [19.875, 39.25], [22.125, 41.375], [25.125, 41.625], [32.75, 41.875], [41.58, 40.54]], planned_length: 69.4096, driven_length: 68.6385, optimal_time: 22.8795, step_limit: 138, oracle_steps: 77, min_clearance: 3.1023, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.2067, average_visibility: 6.7252, dispersion: 2.6523, characteristic_dimension: 10.2431, tortuosity: 2.1671, trap_depth: 2.0998, score: 0.3734}
  - name: forest-hard-044
    dim: 2
    family: forest
    tier: hard
    step_limit: 130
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
    oracle: {waypoints: [[29.54, 35.758], [9.125, 37.875], [7.25, 37.0], [5.625, 34.875], [5.375, 32.125], [7.875, 21.625], [10.875, 19.375], [20.5, 16.0], [21.625, 14.375], [21.625, 9.625], [22.625, 8.0], [26.2, 5.609]], planned_length: 65.7085, driven_length: 64.9312, optimal_time: 21.6437, step_limit: 130, oracle_steps: 80, min_clearance: 2.2742, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5373, average_visibility: 6.6287, dispersion: 3.4697, characteristic_dimension: 5.1081, tortuosity: 2.1662, trap_depth: 0.0014, score: 0.4408}
  - name: forest-hard-045
    dim: 2
    family: forest
    tier: hard
    step_limit: 118
    start: {position: [26.899, 6.732], heading: 2.176}
    target: {center: [6.443, 30.857], radius: 2.0}
    obstacles:
      - {center: [16.082, 27.996], radius: 2.201}
      - {center: [28.767, 32.128], radius: 1.642}
      - {center: [21.701, 39.526], radius: 2.316}
      - {center: [8.06, 10.248], radius: 1.203}
      - {center: [21.491, 19.395], radius: 1.494}
      - {center: [10.822, 1.534], radius: 1.59}
      - {center: [32.023, 17.477], radius: 2.229}
      - {center: [17.549, 5.439], radius: 2.122}
      - {center: [34.388, 25.822], radius: 1.12}
      - {center: [14.277, 20.087], radius: 1.909}
      - {center: [3.077, 14.858], radius: 1.53}
      - {center: [20.1, 12.777], radius: 1.398}
      - {center: [1.984, 8.696], radius: 1.129}
      - {center: [25.434, 24.696], radius: 1.79}
      - {center: [7.311, 23.904], radius: 2.225}
      - {center: [0.693, 21.101], radius: 1.76}
      - {center: [22.791, 30.459], radius: 1.368}
      - {center: [12.961, 13.092], radius: 1.382}
    oracle: {waypoints: [[26.899, 6.732], [26.75, 19.625], [29.375, 22.0], [31.25, 28.375], [33.5, 30.375], [33.875, 32.75], [33.125, 34.875], [32.25, 36.0], [30.0, 37.125], [28.625, 36.625], [17.5, 33.125], [13.5, 33.125], [6.443, 30.857]], planned_length: 59.2261, driven_length: 58.7435, optimal_time: 19.5812, step_limit: 118, oracle_steps: 72, min_clearance: 2.4175, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5302, average_visibility: 6.375, dispersion: 4.7647, characteristic_dimension: 5.549, tortuosity: 1.8725, trap_depth: 0.0, score: 0.4553}
  - name: forest-hard-046
    dim: 2
    family: forest
    tier: hard
    step_limit: 87
    start: {position: [39.806, 8.84], heading: 2.985}
    target: {center: [14.731, 27.991], radius: 2.0}
    obstacles:
      - {center: [16.74, 6.314], radius: 1.638}
      - {center: [39.344, 18.779], radius: 1.581}
      - {center: [29.069, 41.951], radius: 1.943}
      - {center: [17.679, 12.956], radius: 1.027}
      - {center: [30.803, 21.526], radius: 1.458}
      - {center: [29.263, 10.34], radius: 2.317}
      - {center: [11.092, 16.583], radius: 1.106}
      - {center: [21.242, 25.538], radius: 1.879}
      - {center: [37.238, 28.213], radius: 2.007}
      - {center: [31.593, 35.333], radius: 1.721}
      - {center: [24.182, 16.808], radius: 1.777}
      - {center: [45.226, 24.851], radius: 2.258}
      - {center: [5.453, 10.642], radius: 1.605}
      - {center: [23.31, 6.899], radius: 1.149}
      - {center: [29.27, 3.457], radius: 1.087}
      - {center: [21.227, 32.898], radius: 1.91}
    oracle: {waypoints: [[39.806, 8.84], [34.375, 17.625], [35.625, 22.75], [35.0, 23.5], [32.0, 26.375], [27.375, 25.375], [24.5, 21.75], [21.125, 20.625], [20.125, 20.25], [17.625, 21.5], [14.625, 26.625], [14.731, 27.991]], planned_length: 44.8227, driven_length: 43.4826, optimal_time: 14.4942, step_limit: 87, oracle_steps: 61, min_clearance: 2.4432, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.7463, average_visibility: 6.4266, dispersion: 4.3094, characteristic_dimension: 5.5947, tortuosity: 1.4206, trap_depth: 0.0, score: 0.409}
  - name: forest-hard-047
    dim: 2
    family: forest
    tier: hard
    step_limit: 137
    start: {position: [7.968, 31.581], heading: 0.01}
    target: {center: [40.757, 35.583], radius: 2.0}
    obstacles:
      - {center: [28.46, 31.285], radius: 1.828}
      - {center: [21.617, 17.899], radius: 2.404}
      - {center: [14.683, 27.371], radius: 2.21}
      - {center: [22.294, 33.93], radius: 1.567}
      - {center: [30.455, 46.218], radius: 1.065}
      - {center: [33.624, 25.71], radius: 1.33}
      - {center: [16.919, 46.701], radius: 1.007}
      - {center: [33.207, 37.21], radius: 1.731}
      - {center: [16.979, 39.29], radius: 1.658}
      - {center: [25.002, 44.626], radius: 1.096}
      - {center: [28.076, 19.458], radius: 1.134}
      - {center: [37.383, 16.288], radius: 1.947}
      - {center: [38.279, 23.007], radius: 1.001}
      - {center: [24.116, 26.466], radius: 1.433}
    oracle: {waypoints: [[7.968, 31.581], [12.125, 20.625], [18.5, 12.875], [21.125, 12.0], [38.0, 10.875], [40.75, 12.0], [42.375, 14.0], [42.875, 16.125], [42.625, 24.25], [40.757, 35.583]], planned_length: 68.7786, driven_length: 68.2923, optimal_time: 22.7641, step_limit: 137, oracle_steps: 75, min_clearance: 2.8102, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5756, average_visibility: 6.7255, dispersion: 2.0722, characteristic_dimension: 9.5775, tortuosity: 2.0822, trap_depth: 0.002, score: 0.3375}
  - name: forest-hard-048
    dim: 2
    family: forest
    tier: hard
    step_limit: 68
    start: {position: [18.33, 27.347], heading: -0.863}
    target: {center: [41.726, 5.83], radius: 2.0}
    obstacles:
      - {center: [45.312, 25.723], radius: 1.034}
      - {center: [34.059, 2.694], radius: 1.487}
      - {center: [27.9, 17.851], radius: 1.917}
      - {center: [39.543, 21.935], radius: 1.536}
      - {center: [38.333, 9.23], radius: 1.247}
      - {center: [17.263, 15.519], radius: 2.484}
      - {center: [35.095, 32.444], radius: 2.413}
      - {center: [41.178, 15.529], radius: 1.798}
      - {center: [25.101, 6.383], radius: 2.459}
      - {center: [48.365, 18.929], radius: 2.407}
      - {center: [30.578, 26.052], radius: 1.289}
      - {center: [17.815, 8.022], radius: 1.29}
      - {center: [34.313, 18.634], radius: 1.169}
      - {center: [12.567, 5.744], radius: 1.068}
      - {center: [29.972, 11.791], radius: 1.041}
    oracle: {waypoints: [[18.33, 27.347], [26.875, 10.75], [31.875, 6.375], [41.726, 5.83]], planned_length: 35.1775, driven_length: 33.5492, optimal_time: 11.1831, step_limit: 68, oracle_steps: 36, min_clearance: 1.5919, buffer: 0.25, swept: false}
    metrics: {closest_obstacle: 1.7838, average_visibility: 6.2134, dispersion: 4.8592, characteristic_dimension: 3.7896, tortuosity: 1.1067, trap_depth: 0.0081, score: 0.449}
  - name: forest-hard-049
    dim: 2
    family: forest
    tier: hard
    step_limit: 134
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
    oracle: {waypoints: [[40.055, 35.691], [28.125, 38.625], [26.375, 38.375], [24.375, 37.25], [23.125, 35.375], [23.25, 33.75], [25.25, 29.25], [25.125, 27.875], [19.75, 23.875], [17.25, 23.375], [15.375, 21.5], [14.75, 18.875], [18.625, 9.625], [23.375, 6.125], [33.314, 6.222]], planned_length: 67.0045, driven_length: 66.7427, optimal_time: 22.2476, step_limit: 134, oracle_steps: 87, min_clearance: 2.7315, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5461, average_visibility: 6.5324, dispersion: 3.9185, characteristic_dimension: 5.7552, tortuosity: 2.2165, trap_depth: 0.0202, score: 0.4446}
