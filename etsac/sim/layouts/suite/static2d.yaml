# Static 2D scenes in the spirit of the paper's Fig. 7. Metres, radians; area [0, 50] x [0, 50].
layouts:
  - name: diagonal_field          # obstacles scattered along the diagonal, like Fig. 7
    dim: 2
    start: {position: [5.0, 5.0], heading: 0.785}
    target: {center: [45.0, 45.0], radius: 2.0}
    obstacles:
      - {center: [14.0, 13.0], radius: 3.0}
      - {center: [22.0, 26.0], radius: 3.5}
      - {center: [29.0, 20.0], radius: 2.5}
      - {center: [33.0, 35.0], radius: 3.0}
      - {center: [20.0, 38.0], radius: 2.5}
      - {center: [40.0, 28.0], radius: 3.0}
  - name: head_on                 # one large obstacle straight on the line to the target
    dim: 2
    start: {position: [5.0, 25.0], heading: 0.0}
    target: {center: [45.0, 25.0], radius: 2.0}
    obstacles:
      - {center: [25.0, 25.0], radius: 4.0}
  - name: gap                     # a wall of three obstacles with a gap off the straight line
    dim: 2
    start: {position: [25.0, 5.0], heading: 1.571}
    target: {center: [25.0, 45.0], radius: 2.0}
    obstacles:
      - {center: [17.0, 25.0], radius: 4.0}
      - {center: [26.0, 25.0], radius: 4.0}
      - {center: [39.0, 25.0], radius: 4.0}
  - name: slalom                  # alternating obstacles either side of the straight line
    dim: 2
    start: {position: [5.0, 25.0], heading: 0.0}
    target: {center: [45.0, 25.0], radius: 2.0}
    obstacles:
      - {center: [14.0, 27.5], radius: 3.0}
      - {center: [23.0, 22.5], radius: 3.0}
      - {center: [32.0, 27.5], radius: 3.0}
      - {center: [40.0, 22.0], radius: 2.0}
