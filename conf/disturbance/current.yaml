# @package scenario.disturbance
# A uniform ocean current of 0.5 m/s, its direction drawn per episode (earth frame).
# A fixed direction instead: scenario.disturbance.current.direction=[0,0] (flowing along +x), or a
# fixed vector: scenario.disturbance.current.velocity=[0.5,0.0] (2D; three entries in 3D).
current:
  speed: [0.5, 0.5]
