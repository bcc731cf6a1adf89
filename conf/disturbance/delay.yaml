# @package scenario.disturbance
# The action takes effect one control period late.
actuator:
  delay_steps: [1, 1]
