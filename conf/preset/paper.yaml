# @package _global_
# The paper's procedure (Algorithm 1, Table 2): one vehicle, learning only once the buffer is
# full (|D| == B), then one update per environment step; every terminal state is "done".
preset: paper
num_envs: 1
agent:
  learning_starts: 0
  updates_per_step: 1
  bootstrap_on_truncation: false
