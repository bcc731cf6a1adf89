# @package _global_
# Wall clock on a small CPU (see docs/configuration.md, "Presets"): 16 vehicles per vector step,
# 4 updates per vector step (1 update per 4 transitions), learning from 5,000 / 10,000
# transitions instead of a full buffer, and bootstrapping through the step limit.
preset: fast
num_envs: 16
agent:
  learning_starts: ${by_dim:${scenario.dim},5000,10000}
  updates_per_step: 4
  bootstrap_on_truncation: true
