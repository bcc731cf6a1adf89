# @package _global_
# The paper's task as etsac settles its open points (docs/environment.md): obstacles placed
# uniformly over the mission area, a 0.5 s control period, 100 (2D) / 125 (3D) steps. These are
# the scenario files' own values, so this option only records its name.
task: paper
