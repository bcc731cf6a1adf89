"""What the oracle check costs: plan, drive and judge N random layouts, one thread.

Draws N layouts of a scenario's random generator (``layout.placement=corridor`` with
``--num-static`` obstacles near the start-target segment, so that they are in the way; moving ones
as the scenario has them), runs ``etsac.sim.planning.oracle_check`` on them once, and prints the
share that passed, the buffer that passed, the oracle's steps and the seconds per layout.

    python experiments/bench/oracle_cost.py --scenario static2d --layouts 200
    python experiments/bench/oracle_cost.py --scenario static3d --layouts 50
"""

from __future__ import annotations

import argparse
import collections
import dataclasses
import statistics
import time

import torch

from etsac.sim import Layout, make_env
from etsac.sim.layouts.scene import layouts_from_scene
from etsac.sim.planning import oracle_check


def random_layouts(scenario: str, count: int, seed: int, num_static: int) -> tuple[list[Layout], object]:
    """``count`` first-episode layouts of ``scenario``'s generator (corridor placement) and the scenario."""
    env = make_env(scenario, count, seed=seed, layout={"placement": "corridor", "num_static": num_static})
    env.reset()
    layouts = layouts_from_scene(env.scene, [f"{scenario}-{i}" for i in range(count)])
    return [dataclasses.replace(lay, step_limit=None) for lay in layouts], env.cfg  # the oracle derives its own


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--scenario", default="static2d")
    parser.add_argument("--layouts", type=int, default=200)
    parser.add_argument("--num-static", type=int, default=10)
    parser.add_argument("--seed", type=int, default=2026)
    args = parser.parse_args()
    torch.set_num_threads(1)
    layouts, cfg = random_layouts(args.scenario, args.layouts, args.seed, args.num_static)
    start = time.perf_counter()
    checks = oracle_check(layouts, cfg)
    seconds = time.perf_counter() - start
    passed = [c for c in checks if c.passed]
    print(f"{args.scenario}: {len(layouts)} layouts, {len(passed)} passed ({100 * len(passed) / len(layouts):.1f}%)")
    print(f"  buffers that passed: {dict(sorted(collections.Counter(c.record.buffer for c in passed).items()))}")
    print(f"  failures: {dict(collections.Counter(c.failure for c in checks if not c.passed))}")
    print(f"  planned round the movers' sweeps: {sum(c.record.swept for c in passed)}")
    if passed:
        steps = [c.record.oracle_steps for c in passed]
        limits = [c.record.step_limit for c in passed]
        print(f"  oracle steps: mean {statistics.mean(steps):.1f}, step limit: mean {statistics.mean(limits):.1f}")
        print(f"  score: mean {statistics.mean(c.record.score for c in passed):.3f}")
    print(f"  {seconds:.1f} s in all, {1000 * seconds / len(layouts):.0f} ms a layout (one thread)")


if __name__ == "__main__":
    main()
