"""The step limit of a random training draw (the generator's reference path, ``families.draw``)
against the oracle's (``etsac.sim.planning``) on the same layouts, and what each costs per layout.

    python experiments/benchmark/step_limits.py [--count 20] [--family cup ...]

Per family: the ratio generator limit / oracle limit over ``count`` layouts of each tier (median,
5th percentile), the share of layouts whose generator limit is below the oracle's, the draw's cost
and the oracle check's cost per layout (1 thread).
"""

from __future__ import annotations

import argparse
import statistics
import time

import torch

from etsac.sim.layouts.families.family import TIERS
from etsac.sim.layouts.families.registry import FAMILIES
from etsac.sim.layouts.families.splits import split_scenario
from etsac.sim.layouts.random_layouts import sample_scenes
from etsac.sim.layouts.scene import layouts_from_scene
from etsac.sim.planning import oracle_check
from etsac.sim.rng import stream_keys


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--count", type=int, default=20, help="layouts per family and tier")
    parser.add_argument("--family", action="append", choices=list(FAMILIES))
    args = parser.parse_args()
    torch.set_num_threads(1)
    print(
        "| family | generator / oracle limit: median | 5th percentile | below the oracle's "
        "| draw ms / layout | oracle s / layout |"
    )
    print("|---|---|---|---|---|---|")
    for name in args.family or FAMILIES:
        ratios, draw_s, oracle_s, count = [], 0.0, 0.0, 0
        for t, tier in enumerate(TIERS):
            cfg = split_scenario(name, tier)
            keys = stream_keys(torch.arange(args.count) + 123_456 + 1000 * t)
            began = time.perf_counter()
            scene = sample_scenes(cfg, keys, torch.zeros(args.count, dtype=torch.int64))
            draw_s += time.perf_counter() - began
            layouts = layouts_from_scene(scene, [f"{name}-{j}" for j in range(args.count)])
            began = time.perf_counter()
            checks = oracle_check(layouts, cfg)
            oracle_s += time.perf_counter() - began
            count += args.count
            ratios += [lay.step_limit / c.record.step_limit for lay, c in zip(layouts, checks) if c.passed]
        ratios.sort()
        low = ratios[max(0, round(0.05 * len(ratios)) - 1)]
        below = sum(r < 1 for r in ratios) / len(ratios)
        print(
            f"| `{name}` | {statistics.median(ratios):.2f} | {low:.2f} | {100 * below:.0f}% | "
            f"{1e3 * draw_s / count:.2f} | {oracle_s / count:.2f} |",
            flush=True,
        )


if __name__ == "__main__":
    main()
