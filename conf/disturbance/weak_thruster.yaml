# @package scenario.disturbance
# One input, drawn per episode, delivers half of what is commanded (50% effectiveness).
actuator:
  weak_input: [0.5, 0.5]
