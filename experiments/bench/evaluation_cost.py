"""Wall time of one in-training evaluation (``etsac.training.periodic_eval.periodic_evaluation``).

10 episodes of an untrained Table 2 actor (they run to the step limit, the most expensive case),
one torch thread; the median of ``--repeats`` timed calls after one warm-up, per scenario.

    python experiments/bench/evaluation_cost.py --scenarios dynamic2d dynamic3d --repeats 7
"""

from __future__ import annotations

import argparse
import statistics
import time

import torch

from etsac.agent import SAC, SACConfig
from etsac.sim import SCENARIOS, scenario_config
from etsac.training.periodic_eval import periodic_evaluation


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--scenarios", nargs="+", default=["dynamic2d", "dynamic3d"], choices=SCENARIOS)
    parser.add_argument("--episodes", type=int, default=10)
    parser.add_argument("--repeats", type=int, default=7)
    args = parser.parse_args()
    torch.set_num_threads(1)
    print("scenario    episodes   median ms   min ms")
    for name in args.scenarios:
        cfg = scenario_config(name)
        torch.manual_seed(0)
        agent = SAC(cfg.state_dim, cfg.action_dim, SACConfig())

        def run() -> None:
            periodic_evaluation(lambda s: agent.act(s, deterministic=True), cfg, args.episodes, seed=10_000_000)

        run()
        times = []
        for _ in range(args.repeats):
            start = time.perf_counter()
            run()
            times.append(time.perf_counter() - start)
        print(f"{name:<11} {args.episodes:>8} {1000 * statistics.median(times):>11.1f} {1000 * min(times):>8.1f}")


if __name__ == "__main__":
    main()
