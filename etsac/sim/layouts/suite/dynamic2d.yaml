# Dynamic 2D scenes in the spirit of the paper's Fig. 12 (two moving obstacles). Velocities m/s.
layouts:
  - name: crossing                # two obstacles crossing the straight path, like Fig. 12
    dim: 2
    start: {position: [5.0, 5.0], heading: 0.785}
    target: {center: [45.0, 45.0], radius: 2.0}
    obstacles:
      - {center: [20.0, 26.0], radius: 2.5, velocity: [0.0, -0.8]}
      - {center: [34.0, 28.0], radius: 2.5, velocity: [-0.7, 0.3]}
      - {center: [15.0, 30.0], radius: 3.0}
      - {center: [32.0, 15.0], radius: 3.0}
      - {center: [38.0, 38.0], radius: 2.0}
  - name: head_on_moving          # an obstacle coming straight at the vehicle
    dim: 2
    start: {position: [5.0, 25.0], heading: 0.0}
    target: {center: [45.0, 25.0], radius: 2.0}
    obstacles:
      - {center: [35.0, 25.0], radius: 3.0, velocity: [-1.0, 0.0]}
      - {center: [22.0, 12.0], radius: 2.5, velocity: [0.0, 0.6]}
  - name: static_and_moving
    dim: 2
    start: {position: [25.0, 5.0], heading: 1.571}
    target: {center: [25.0, 45.0], radius: 2.0}
    obstacles:
      - {center: [25.0, 20.0], radius: 3.5}
      - {center: [12.0, 32.0], radius: 2.5, velocity: [0.9, 0.0]}
      - {center: [38.0, 30.0], radius: 2.5, velocity: [-0.6, 0.4]}
