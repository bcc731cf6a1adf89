# @package _global_
# etsac's benchmark with headroom (docs/benchmark.md): every episode's layout is drawn from the layout
# families where a potential field fails (cups, pockets, walls with gaps, forests, convoys, ...): the
# static families of the scenario's dimension, the moving ones as well in the dynamic scenarios, all
# tiers mixed. Each layout carries its own step limit (3 x the time its reference path takes at v_max,
# docs/benchmark.md); max_steps is its cap. Choose families and a tier with
# scenario.layout.families=[cup,forest] scenario.layout.tier=hard.
task: bench
scenario:
  max_steps: ${by_dim:${scenario.dim},400,500}
  layout:
    families: [bench]
    tier: mixed
