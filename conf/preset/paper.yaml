# @package _global_
# The paper's procedure (Algorithm 1, Table 2): one vehicle, learning only once the buffer is
# full (|D| == B), then one update per environment step; every terminal state is "done". These are
# the defaults themselves (num_envs in config.yaml, the learner's values in agent/sac.yaml, each
# written there only), so this option changes nothing and records its name; the other presets
# (fast, safe) change them.
preset: paper
