"""``python -m etsac.sim.layouts.make_splits``: (re)make the benchmark's frozen test splits after a
generator changed (``etsac.sim.layouts.families.splits``; docs/benchmark.md).

    python -m etsac.sim.layouts.make_splits --scenario static2d            # its families, all tiers
    python -m etsac.sim.layouts.make_splits --family cup --tier hard       # one split
    python -m etsac.sim.layouts.make_splits --scenario static3d --out my/  # elsewhere
    python -m etsac.sim.layouts.make_splits --scenario dynamic3d --metrics-only  # new metrics, same layouts
"""

from __future__ import annotations

import argparse
import sys
import time
from pathlib import Path

from etsac.atomic import atomic_write_text
from etsac.sim.layouts.families.family import TIERS
from etsac.sim.layouts.families.registry import FAMILIES, bench_families
from etsac.sim.layouts.families.splits import (
    SCENARIOS,
    SPLIT_SIZE,
    make_split,
    remeasure_split,
    split_path,
    split_text,
)


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(
        prog="python -m etsac.sim.layouts.make_splits", description=__doc__.splitlines()[0]
    )
    parser.add_argument("--scenario", choices=list(SCENARIOS), help="every family of this scenario's benchmark")
    parser.add_argument("--family", action="append", choices=list(FAMILIES), help="one family (repeatable)")
    parser.add_argument("--tier", action="append", choices=list(TIERS), help="one tier (repeatable); default: all")
    parser.add_argument("--size", type=int, default=SPLIT_SIZE, help=f"layouts per family and tier ({SPLIT_SIZE})")
    parser.add_argument("--out", type=Path, help="write here instead of the package's etsac/sim/layouts/bench/")
    parser.add_argument(
        "--metrics-only",
        action="store_true",
        help="keep the shipped layouts and oracle records, measure their difficulty metrics again",
    )
    args = parser.parse_args(argv)
    if not args.scenario and not args.family:
        parser.error("name --scenario or --family.")
    if args.size < 1:
        parser.error(f"--size must be at least 1, got {args.size}.")
    if args.metrics_only and args.size != SPLIT_SIZE:
        parser.error("--metrics-only keeps the shipped splits' layouts: leave out --size.")
    families = args.family or []
    if args.scenario:
        families = [f for f in bench_families(*SCENARIOS[args.scenario]) if not families or f in families]
    for family in families:
        for tier in args.tier or TIERS:
            began = time.perf_counter()
            if args.metrics_only:
                layouts = remeasure_split(family, tier)
            else:
                layouts = make_split(family, tier, args.size, log=lambda line: print(line, file=sys.stderr))
            path = (args.out / f"{family}-{tier}.yaml") if args.out else split_path(family, tier)
            atomic_write_text(path, split_text(layouts))
            print(f"{path}: {len(layouts)} layouts in {time.perf_counter() - began:.1f} s", flush=True)
    return 0


if __name__ == "__main__":
    sys.exit(main())
