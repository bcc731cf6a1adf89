"""What the free-path progress reward (``scenario.reward.progress_distance=path``) costs, side by side.

Two environments of the benchmark's family mix (``layout.families=[bench]``, the layouts' own step
limits), the same seed and the same random actions (auto-resets included, the fields of the
prefetched layouts computed in their batches), one with r_p along the straight line and one along
the free path; their timed blocks alternate, so a load that comes and goes hits both alike. Prints
the medians and their ratio, and the milliseconds one field takes to compute for M layouts at once.

    python experiments/bench/path_cost.py                                  # dynamic2d, static3d; N = 16
    python experiments/bench/path_cost.py --scenarios dynamic2d --sizes 16 64 --compile
"""

from __future__ import annotations

import argparse
import platform
import statistics
import time

import torch

from etsac.sim import make_env, scenario_config
from etsac.sim.layouts.random_layouts import sample_scenes
from etsac.sim.rng import stream_keys, vehicle_seeds


def bench_scenario(scenario: str, distance: str):
    """The scenario on the benchmark's families with preset=fast's progress weight, r_p along ``distance``."""
    cfg = scenario_config(scenario, reward={"progress_weight": 0.1, "progress_distance": distance})
    cfg.layout.families = ["bench"]
    cfg.max_steps = 400 if cfg.dim == 2 else 500
    return cfg


def time_pair(scenario: str, n: int, steps: int, repeats: int, compile: bool) -> list[float]:
    """Median seconds per ``env.step``, straight then path, over ``repeats`` alternating blocks."""
    envs = [make_env(bench_scenario(scenario, d), n, seed=0, compile=compile) for d in ("straight", "path")]
    generator = torch.Generator().manual_seed(0)
    actions = torch.rand(steps, n, envs[0].action_dim, generator=generator) * 2 - 1
    actions[..., 0] = actions[..., 0].abs()  # surge ahead: episodes end and auto-reset as in training
    for env in envs:
        env.reset()
        for k in range(min(steps, 20)):  # warm up (and compile)
            env.step(actions[k])
    blocks: list[list[float]] = [[], []]
    for _ in range(repeats):
        for i, env in enumerate(envs):
            start = time.perf_counter()
            for k in range(steps):
                env.step(actions[k])
            blocks[i].append((time.perf_counter() - start) / steps)
    return [statistics.median(b) for b in blocks]


def timed_fields(cfg, episodes: torch.Tensor, repeats: int):
    """The layouts of ``episodes`` (M,) int64 sampled for ``cfg`` (vehicles 0 .. M-1 of seed 0), their
    free-path fields computed at once, and the median milliseconds per layout of that call over
    ``repeats``: ``(scene, field, ms)``."""
    env = make_env(cfg, 1, seed=0)
    keys = stream_keys(vehicle_seeds(0, None, len(episodes), torch.device("cpu")))
    scene = sample_scenes(cfg, keys, episodes)
    times = []
    for _ in range(repeats):
        start = time.perf_counter()
        field = env._path_fields(scene)
        times.append((time.perf_counter() - start) / len(episodes) * 1000)
    return scene, field, statistics.median(times)


def field_ms(scenario: str, m: int, repeats: int) -> float:
    """Median milliseconds per layout of one ``path_distance_field`` call for M prefetched layouts."""
    return timed_fields(bench_scenario(scenario, "path"), torch.ones(m, dtype=torch.int64), repeats)[2]


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--scenarios", nargs="+", default=["dynamic2d", "static3d"])
    parser.add_argument("--sizes", nargs="+", type=int, default=[16])
    parser.add_argument("--steps", type=int, default=200)
    parser.add_argument("--repeats", type=int, default=7)
    parser.add_argument("--compile", action="store_true")
    args = parser.parse_args()
    torch.set_num_threads(1)
    print(f"# {platform.processor() or platform.machine()}, torch {torch.__version__}, one thread")
    print("| step | N | straight r_p, ms | free-path r_p, ms | ratio |")
    print("|---|---|---|---|---|")
    for scenario in args.scenarios:
        for n in args.sizes:
            straight, path = time_pair(scenario, n, args.steps, args.repeats, args.compile)
            kind = "compiled" if args.compile else "eager"
            print(f"| {scenario}, {kind} | {n} | {straight * 1e3:.2f} | {path * 1e3:.2f} | {path / straight:.2f} |")
    print()
    print("| field | M layouts at once | ms per layout |")
    print("|---|---|---|")
    for scenario in args.scenarios:
        for m in (1, 16, 128):
            print(f"| {scenario} | {m} | {field_ms(scenario, m, 5):.1f} |")


if __name__ == "__main__":
    main()
