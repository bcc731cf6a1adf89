"""Wall time of one in-training evaluation (``etsac.training.periodic_eval.periodic_evaluation``).

10 episodes of an untrained Table 2 actor (they run to the step limit, the most expensive case),
one torch thread; the median of ``--repeats`` timed calls after one warm-up, per scenario.

With ``--compile`` the same episodes are also rolled out through the compiled simulator step
(``make_env(..., compile=True)``, what ``compile_env=true`` gives the training environment), timed
in the same rounds; the first compiled call, which compiles the step for this batch size, is
printed apart, and so is the largest difference in the vehicles' poses between the two.

    python experiments/bench/evaluation_cost.py --scenarios dynamic2d dynamic3d --repeats 7
    python experiments/bench/evaluation_cost.py --scenarios static2d static3d --compile
"""

from __future__ import annotations

import argparse
import statistics
import time

import torch

from etsac.agent import SAC, SACConfig
from etsac.evaluation.rollout import EVAL_SEED_OFFSET, rollout
from etsac.sim import SCENARIOS, make_env, scenario_config
from etsac.training.periodic_eval import evaluation_summary, periodic_evaluation

SEED = 10_000_000  # the training app's eval_seed_offset + seed 0


def seconds(call) -> float:
    start = time.perf_counter()
    call()
    return time.perf_counter() - start


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--scenarios", nargs="+", default=["dynamic2d", "dynamic3d"], choices=SCENARIOS)
    parser.add_argument("--episodes", type=int, default=10)
    parser.add_argument("--repeats", type=int, default=7)
    parser.add_argument("--compile", action="store_true", help="also the compiled simulator step")
    args = parser.parse_args()
    torch.set_num_threads(1)
    print(
        "scenario    episodes   median ms   min ms"
        + ("   compiled: median ms   first call s   max pose diff m" * args.compile)
    )
    for name in args.scenarios:
        cfg = scenario_config(name)
        torch.manual_seed(0)
        agent = SAC(cfg.state_dim, cfg.action_dim, SACConfig())
        policy = lambda s: agent.act(s, deterministic=True)  # noqa: E731

        def eager():
            return periodic_evaluation(policy, cfg, args.episodes, seed=SEED)[1]

        def compiled():  # what periodic_evaluation does, on a compiled environment
            env = make_env(cfg, args.episodes, seed=EVAL_SEED_OFFSET + SEED, compile=True)
            episodes = rollout(env, policy)
            evaluation_summary(episodes, cfg)
            return episodes

        eager()
        first = seconds(compiled) if args.compile else 0.0
        times, compiled_times = [], []
        for _ in range(args.repeats):
            times.append(seconds(eager))
            if args.compile:
                compiled_times.append(seconds(compiled))
        line = f"{name:<11} {args.episodes:>8} {1000 * statistics.median(times):>11.1f} {1000 * min(times):>8.1f}"
        if args.compile:
            difference = (compiled().pose - eager().pose).abs().max().item()
            line += f" {1000 * statistics.median(compiled_times):>22.1f} {first:>14.1f} {difference:>17.2e}"
        print(line, flush=True)


if __name__ == "__main__":
    main()
