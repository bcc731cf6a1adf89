# @package _global_
# The benchmark's best entry (docs/benchmark.md; train with task=bench): preset=bench (conf/preset/bench.yaml:
# preset=fast's settings, the sonar's beam ranges beside the paper's obstacle block) with its progress
# reward r_p measured along the shortest free way to the target round the static obstacles
# (scenario.reward.progress_distance=path, docs/environment.md, "Reward") instead of the straight line,
# and twice bench's 2D budget: 90 min of wall clock in 2D (its policies still gain from 45 to 90 min),
# 120 min in 3D. The policy still sees only its sonar. What it reaches: docs/results.md, "The benchmark:
# state and reward"; the leaderboard: docs/benchmark.md. NOT THE PAPER'S.
#   python -m etsac.train scenario=dynamic2d task=bench preset=bench_path "seeds=[0,1,2]"
defaults:
  - bench
  - _self_

preset: bench_path
max_minutes: ${by_dim:${scenario.dim},90,120}
scenario:
  reward:
    progress_distance: path
