# @package _global_
# Wall clock on a small CPU (see docs/configuration.md, "Presets"): 16 vehicles per vector step,
# 4 updates per vector step (1 update per 4 transitions), learning from 5,000 / 10,000
# transitions instead of a full buffer, bootstrapping through the step limit, a lower initial
# temperature, and four things that are not in the paper, which the `paper` preset keeps exact:
# the progress reward r_p (0.1 per metre towards the target), the nearest boundary point and the
# second nearest obstacle in the state, an averaged actor as the deterministic policy, and two
# hidden layers of 256 in the actor and the critics (Table 2: 320-320-160 and 320-320-160-80).
# Success is measured the same way under both presets.
preset: fast
num_envs: 16
# Its own run length: a wall-clock budget (15 min in 2D, 30 in 3D; what it reaches in them:
# docs/results.md, "`preset=fast`"), C_max only as an upper bound, and an evaluation every
# 10,000 transitions (one every ~10 s, instead of the paper's every 1,000).
max_minutes: ${by_dim:${scenario.dim},15,30}
total_steps: ${by_dim:${scenario.dim},1000000,3000000}
eval_every: 10000
agent:
  learning_starts: ${by_dim:${scenario.dim},5000,10000}
  updates_per_step: 4
  bootstrap_on_truncation: true
  init_alpha: 0.1
  actor_average: 0.0005
  actor_hidden: [256, 256]
  critic_hidden: [256, 256]
scenario:
  reward:
    progress_weight: 0.1
  sensing:
    sense_boundary: true
    second_obstacle: true
