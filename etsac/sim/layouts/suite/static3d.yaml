# Static 3D scenes in the spirit of the paper's Fig. 8. Area [0, 50]^3.
layouts:
  - name: diagonal_field
    dim: 3
    start: {position: [5.0, 5.0, 10.0], heading: 0.785, pitch: 0.0}
    target: {center: [45.0, 45.0, 40.0], radius: 2.0}
    obstacles:
      - {center: [14.0, 14.0, 17.0], radius: 3.5}
      - {center: [22.0, 24.0, 22.0], radius: 3.5}
      - {center: [30.0, 29.0, 30.0], radius: 3.0}
      - {center: [36.0, 38.0, 33.0], radius: 3.0}
      - {center: [18.0, 30.0, 25.0], radius: 2.5}
      - {center: [33.0, 20.0, 26.0], radius: 2.5}
  - name: head_on
    dim: 3
    start: {position: [5.0, 25.0, 25.0], heading: 0.0, pitch: 0.0}
    target: {center: [45.0, 25.0, 25.0], radius: 2.0}
    obstacles:
      - {center: [25.0, 25.0, 25.0], radius: 4.0}
  - name: climb_over
    dim: 3
    start: {position: [5.0, 25.0, 15.0], heading: 0.0, pitch: 0.0}
    target: {center: [45.0, 25.0, 35.0], radius: 2.0}
    obstacles:
      - {center: [20.0, 25.0, 21.0], radius: 4.0}
      - {center: [32.0, 25.0, 29.0], radius: 3.5}
