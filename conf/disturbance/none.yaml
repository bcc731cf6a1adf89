# @package scenario.disturbance
# The paper's simulator: no current, d = 0 in Eq. (3), ideal actuators, straight-moving obstacles.
{}
