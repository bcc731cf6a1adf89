# @package _global_
# For the benchmark's layout families (docs/benchmark.md; train with task=bench): preset=fast's
# settings (16 vehicles, 4 updates per vector step, its additions to the paper: the progress reward,
# the nearest boundary point and the second obstacle in the state, an averaged actor, [256, 256]
# networks; conf/preset/fast.yaml) with the sonar's beam ranges in the state beside the paper's
# obstacle block (scenario.sensing.state=both: 32 beams all round in 2D, a 7 x 7 grid ahead in 3D),
# and a budget of 45 min (2D) / 120 min (3D) of wall clock. Its reward is fast's (the progress
# reward of 0.1 per metre included: with a fifth of it the policies did not learn to reach the
# target in 20 min, docs/results.md). What it reaches: docs/results.md,
# "The benchmark: state and reward"; the leaderboard: docs/benchmark.md. NOT THE PAPER'S.
#   python -m etsac.train scenario=dynamic2d task=bench preset=bench "seeds=[0,1,2]"
defaults:
  - fast
  - _self_

preset: bench
max_minutes: ${by_dim:${scenario.dim},45,120}
scenario:
  sensing:
    state: both
