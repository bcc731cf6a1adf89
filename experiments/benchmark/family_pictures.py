"""Pictures of the benchmark's layout families: an easy and a hard layout of each, side by side.

    python experiments/benchmark/family_pictures.py --out docs/figures/benchmark [--seed 0] [--family cup]

Each picture is the first layout of vehicle ``seed`` (episode 0) of that family and tier, drawn with
``etsac.plotting.trajectory`` (start, sonar range, unsafe area, target, obstacles, movers' arrows).
"""

from __future__ import annotations

import argparse
from pathlib import Path

import numpy as np
import torch
from matplotlib.figure import Figure

from etsac.plotting.trajectory import draw_3d_view, draw_top_view
from etsac.sim import scenario_config
from etsac.sim.layouts.families.registry import FAMILIES
from etsac.sim.layouts.random_layouts import sample_scenes
from etsac.sim.rng import stream_keys
from etsac.sim.task.terminal import Outcome


def scenario_of(name: str, tier: str):
    family = FAMILIES[name]
    base = ("dynamic" if family.moving else "static") + f"{family.dim}d"
    return scenario_config(base, max_steps=400, layout={"families": [name], "tier": tier})


def layout_view(cfg, seed: int) -> dict:
    """The ``draw_top_view`` / ``draw_3d_view`` episode dict of one drawn layout (no path yet)."""
    keys = stream_keys(torch.tensor([seed]))
    scene = sample_scenes(cfg, keys, torch.zeros(1, dtype=torch.int64))
    active = scene.obstacle_active[0].numpy()
    start = scene.start_eta[0, : cfg.dim].numpy()
    centre = scene.obstacle_center[0].numpy()[active]
    return {
        "length": 0,
        "position": start[None],
        "e_r": np.zeros(0, dtype=bool),
        "outcome": Outcome.success,
        "target_center": scene.target_center[0].numpy(),
        "target_radius": float(scene.target_radius[0]),
        "radius": scene.obstacle_radius[0].numpy()[active],
        "moving": scene.obstacle_moving[0].numpy()[active],
        "velocity": scene.obstacle_velocity[0].numpy()[active],
        "obstacle_track": centre[None],
        "step_limit": int(scene.step_limit[0]),
    }


def picture(name: str, seed: int) -> Figure:
    family = FAMILIES[name]
    fig = Figure(figsize=(10.0, 5.2), layout="constrained")
    for i, tier in enumerate(("easy", "hard")):
        cfg = scenario_of(name, tier)
        view = layout_view(cfg, seed)
        if family.dim == 2:
            ax = fig.add_subplot(1, 2, i + 1)
            draw_top_view(ax, view, cfg, markers=1)
        else:
            ax = fig.add_subplot(1, 2, i + 1, projection="3d")
            draw_3d_view(ax, view, cfg, markers=1)
            ax.view_init(elev=25.0, azim=-60.0)
        ax.set_title(f"{name} / {tier}: {len(view['radius'])} obstacles, step limit {view['step_limit']}", fontsize=9)
    return fig


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--out", type=Path, required=True)
    parser.add_argument("--seed", type=int, default=0)
    parser.add_argument("--family", action="append", help="one family (repeatable); default: all")
    args = parser.parse_args()
    args.out.mkdir(parents=True, exist_ok=True)
    for name in args.family or FAMILIES:
        path = args.out / f"{name}.png"
        picture(name, args.seed).savefig(path, dpi=60)
        print(path)


if __name__ == "__main__":
    main()
