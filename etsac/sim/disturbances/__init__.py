"""Beyond the paper: ocean current, the d of Eq. (3), actuator faults, their per-episode draws and their per-step
process."""
