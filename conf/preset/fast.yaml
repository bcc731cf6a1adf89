# @package _global_
# Wall clock on a small CPU (see docs/configuration.md, "Presets"): 16 vehicles per vector step,
# 4 updates per vector step (1 update per 4 transitions), learning from 5,000 / 10,000
# transitions instead of a full buffer, bootstrapping through the step limit, a lower initial
# temperature, and the optional progress reward r_p (0.1 per metre towards the target; not in the
# paper, which the `paper` preset keeps exact). Success is measured the same way under both.
preset: fast
num_envs: 16
agent:
  learning_starts: ${by_dim:${scenario.dim},5000,10000}
  updates_per_step: 4
  bootstrap_on_truncation: true
  init_alpha: 0.1
scenario:
  reward:
    progress_weight: 0.1
