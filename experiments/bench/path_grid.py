"""Does a coarser grid keep the free path? The free-path distance field (``progress_distance=path``)
on cells of several sides, over the same sampled layouts of the benchmark's family mix.

For each cell side h: the milliseconds one field takes (all M layouts at once, one thread), how many
layouts leave the start cut off from the target, and the path distance at the start against the
first (finest) grid's: the median, least and largest ratio and how many differ by more than 10%.
A cell is blocked within rho_c - h / 2 of a static obstacle, so a coarser grid blocks less round
each obstacle: a ratio below 1 is a gap or corner the coarser grid lets the way cut.

    python experiments/bench/path_grid.py                                   # static3d, dynamic3d; h = 2, 3
    python experiments/bench/path_grid.py --scenarios static2d --resolutions 1 2 --layouts 256
"""

from __future__ import annotations

import argparse
import math
import platform

import torch
from path_cost import timed_fields  # experiments/bench/, the script's own folder

from etsac.sim import scenario_config
from etsac.sim.task.path_distance import path_distance_at


def start_distances(scenario: str, resolution: float, layouts: int, repeats: int) -> tuple[torch.Tensor, float]:
    """The free-path distance (M,) m at each sampled layout's start on cells of side ``resolution``,
    and the median milliseconds per layout of one field call for the M layouts."""
    cfg = scenario_config(
        scenario, reward={"progress_weight": 0.1, "progress_distance": "path", "path_resolution": resolution}
    )
    cfg.layout.families = ["bench"]
    scene, field, ms = timed_fields(cfg, torch.arange(layouts, dtype=torch.int64), repeats)
    return path_distance_at(field, scene.start_eta[:, : cfg.dim], resolution), ms


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--scenarios", nargs="+", default=["static3d", "dynamic3d"])
    parser.add_argument("--resolutions", nargs="+", type=float, default=[2.0, 3.0])
    parser.add_argument("--layouts", type=int, default=96, help="M, the sampled layouts (episodes 0 .. M-1)")
    parser.add_argument("--repeats", type=int, default=3)
    args = parser.parse_args()
    if args.layouts < 1 or args.repeats < 1 or any(h <= 0 for h in args.resolutions):
        parser.error("--layouts and --repeats must be at least 1 and every resolution positive")
    torch.set_num_threads(1)
    print(f"# {platform.processor() or platform.machine()}, torch {torch.__version__}, one thread, M = {args.layouts}")
    print(
        "| scenario | h, m | field, ms per layout | cut off | ratio to the first h: median / least / largest"
        " | off by > 10% |"
    )
    print("|---|---|---|---|---|---|")
    for scenario in args.scenarios:
        area = scenario_config(scenario).area_max
        diagonal = math.sqrt(sum(a * a for a in area))  # a cut-off cell holds the largest value plus this
        reference = None
        for h in args.resolutions:
            distance, ms = start_distances(scenario, h, args.layouts, args.repeats)
            cut = distance > diagonal
            reference = distance if reference is None else reference
            ratio = (distance / reference)[~cut & (reference <= diagonal)]
            spread = f"{ratio.median():.3f} / {ratio.min():.3f} / {ratio.max():.3f}" if ratio.numel() else "-"
            off = int(((ratio - 1).abs() > 0.1).sum())
            print(f"| {scenario} | {h:g} | {ms:.1f} | {int(cut.sum())} | {spread} | {off} |")


if __name__ == "__main__":
    main()
