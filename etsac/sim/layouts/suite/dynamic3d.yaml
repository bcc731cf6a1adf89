# Dynamic 3D scenes in the spirit of the paper's Fig. 11 (two moving obstacles).
layouts:
  - name: crossing
    dim: 3
    start: {position: [5.0, 5.0, 10.0], heading: 0.785, pitch: 0.0}
    target: {center: [45.0, 45.0, 40.0], radius: 2.0}
    obstacles:
      - {center: [20.0, 22.0, 20.0], radius: 3.0, velocity: [0.0, -0.6, 0.3]}
      - {center: [32.0, 30.0, 31.0], radius: 3.0, velocity: [-0.5, 0.2, -0.4]}
      - {center: [15.0, 12.0, 18.0], radius: 3.0}
      - {center: [38.0, 36.0, 30.0], radius: 2.5}
  - name: head_on_moving
    dim: 3
    start: {position: [5.0, 25.0, 25.0], heading: 0.0, pitch: 0.0}
    target: {center: [45.0, 25.0, 25.0], radius: 2.0}
    obstacles:
      - {center: [36.0, 25.0, 25.0], radius: 3.0, velocity: [-0.9, 0.0, 0.0]}
      - {center: [22.0, 14.0, 25.0], radius: 2.5, velocity: [0.0, 0.5, 0.0]}
