# @package _global_
# The benchmark's best entry (docs/benchmark.md; train with task=bench): preset=bench (conf/preset/bench.yaml:
# preset=fast's settings, the sonar's beam ranges beside the paper's obstacle block, 45 min (2D) /
# 120 min (3D) of wall clock) with its progress reward r_p measured along the shortest free way to the
# target round the static obstacles (scenario.reward.progress_distance=path, docs/environment.md,
# "Reward") instead of the straight line. The policy still sees only its sonar. What it reaches:
# docs/results.md, "The benchmark: state and reward"; the leaderboard: docs/benchmark.md. NOT THE PAPER'S.
#   python -m etsac.train scenario=dynamic2d task=bench preset=bench_path "seeds=[0,1,2]"
defaults:
  - bench
  - _self_

preset: bench_path
scenario:
  reward:
    progress_distance: path
