"""Environment steps per second against the number of vehicles N, full state and reward included.

Every configuration is timed in the same process, side by side, repeated; the median is printed.
Random actions in [-1, 1] are drawn before timing, so auto-resets (new random layouts) are part of
what is measured, as they are in training.

    python experiments/bench/env_steps.py                       # all scenarios, CPU, 1 thread
    python experiments/bench/env_steps.py --scenarios dynamic3d --sizes 16384 --threads 1 2
    python experiments/bench/env_steps.py --device cuda         # where a GPU is present
    python experiments/bench/env_steps.py --scenarios static2d dynamic3d --sizes 16384 --disturbances none harsh

With ``--disturbances`` the named sets of conf/disturbance/ are timed side by side: the timed blocks
of the sets alternate, so a load that comes and goes hits them alike; the ratio to the first set
is printed. ``--split`` also prints where a step's time goes: the vehicles' advance (obstacles,
actuators, integration, sensing, reward: the part ``--compile`` compiles) and the auto-resets
(taking the prefetched next episodes, and redrawing them in batches), with the number of
episodes that end per step. A disturbed set ends random-action episodes sooner, so part of its
extra cost is more resets, not more work per step.

    python experiments/bench/env_steps.py --scenarios static2d --sizes 16384 --disturbances none harsh --split

With ``--families`` every episode is a layout of those benchmark families (``scenario.layout.families``,
docs/benchmark.md) of ``--tier``, with K the largest family's obstacle slots: e.g. a 3D wall of 81
spheres with a hole,

    python experiments/bench/env_steps.py --scenarios static3d --sizes 1 1024 --families wall_hole --tier hard --compile
"""

from __future__ import annotations

import argparse
import json
import platform
import statistics
import time

import torch

from etsac.sim import SCENARIOS, make_env

FAMILIES: dict = {}  # --families / --tier: the scenario's layout.families and tier (empty: the paper's layouts)


def scenario_with(scenario: str, disturbance: str):
    """The scenario's config with a named disturbance set of conf/disturbance/ (composed by Hydra), and
    the layout families of ``--families`` where given."""
    if FAMILIES:
        from etsac.sim import scenario_config

        base = scenario if disturbance == "none" else scenario_with_disturbance(scenario, disturbance)
        return scenario_config(base, max_steps=500, layout=FAMILIES)
    return scenario_with_disturbance(scenario, disturbance)


def scenario_with_disturbance(scenario: str, disturbance: str):
    """The scenario's config with a named disturbance set of conf/disturbance/ (composed by Hydra)."""
    if disturbance == "none":
        return scenario
    from etsac.configuration import compose
    from etsac.training.config import train_config

    return train_config(compose("config", [f"scenario={scenario}", f"disturbance={disturbance}"])).scenario


class PartTimer:
    """Seconds spent in an environment's ``advance`` and ``start_random_episodes`` (the auto-resets),
    and the number of episodes that ended, accumulated while ``on``."""

    def __init__(self, env, device: str):
        self.on, self.device = False, device
        self.seconds = {"advance": 0.0, "resets": 0.0}
        self.ended = 0
        env.advance = self._timed(env.advance, "advance")
        reset = self._timed(env.start_random_episodes, "resets")

        def counted(ids):
            if self.on:
                self.ended += int(ids.numel())
            return reset(ids)

        env.start_random_episodes = counted

    def _timed(self, function, part: str):
        def timed(*args, **kwargs):
            if not self.on:
                return function(*args, **kwargs)
            start = time.perf_counter()
            result = function(*args, **kwargs)
            if self.device.startswith("cuda"):
                torch.cuda.synchronize()
            self.seconds[part] += time.perf_counter() - start
            return result

        return timed


def time_steps(
    scenario,
    num_envs: int,
    device: str,
    steps: int,
    repeats: int,
    compile: bool = False,
    disturbances=("none",),
    split: bool = False,
):
    """Median seconds per env.step over ``repeats`` blocks of ``steps`` steps, one per disturbance set
    (their blocks alternate). With ``split``, also one dict per set: seconds per step in the advance
    and in the resets, and episodes ended per step (means over the timed blocks)."""
    if compile:
        torch._dynamo.reset()  # a fresh compilation for this configuration (thread count, N)
        # Each set's environment compiles the same advance function for its own instance (and
        # once more when its velocities turn column-major): past dynamo's recompile limit it would
        # silently run the later sets eagerly.
        torch._dynamo.config.recompile_limit = max(torch._dynamo.config.recompile_limit, 4 * len(disturbances))
    envs = [
        make_env(scenario_with(scenario, d), num_envs, device=device, seed=0, compile=compile) for d in disturbances
    ]
    generator = torch.Generator(device=device).manual_seed(0)
    actions = torch.rand(steps, num_envs, envs[0].action_dim, generator=generator, device=device) * 2 - 1
    for env in envs:
        env.reset()
        for t in range(min(steps, 5)):  # warm-up
            env.step(actions[t])
    timers = [PartTimer(env, device) for env in envs] if split else [None] * len(envs)
    blocks = [[] for _ in envs]
    for _ in range(repeats):
        for env, times, timer in zip(envs, blocks, timers):
            if timer is not None:
                timer.on = True
            if device.startswith("cuda"):
                torch.cuda.synchronize()
            start = time.perf_counter()
            for t in range(steps):
                env.step(actions[t])
            if device.startswith("cuda"):
                torch.cuda.synchronize()
            times.append((time.perf_counter() - start) / steps)
            if timer is not None:
                timer.on = False
    medians = [statistics.median(times) for times in blocks]
    if not split:
        return medians
    timed = steps * repeats
    parts = [
        {
            "advance": t.seconds["advance"] / timed,
            "resets": t.seconds["resets"] / timed,
            "ended_per_step": t.ended / timed,
        }
        for t in timers
    ]
    return medians, parts


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--scenarios", nargs="+", default=list(SCENARIOS), choices=SCENARIOS)
    parser.add_argument("--sizes", nargs="+", type=int, default=[1, 64, 1024, 16384, 65536])
    parser.add_argument("--device", default="cpu")
    parser.add_argument("--threads", nargs="+", type=int, default=[1])
    parser.add_argument("--steps", type=int, default=20, help="steps per timed block")
    parser.add_argument("--repeats", type=int, default=5, help="timed blocks; the median is reported")
    parser.add_argument("--compile", action="store_true", help="also time the torch.compile fast path")
    parser.add_argument(
        "--disturbances",
        nargs="+",
        default=["none"],
        help="named sets of conf/disturbance/ timed side by side (the first is the reference)",
    )
    parser.add_argument(
        "--split",
        action="store_true",
        help="also print each set's time in the advance and in the auto-resets, and episodes ended per step",
    )
    parser.add_argument("--families", nargs="+", help="benchmark layout families of every episode (default: none)")
    parser.add_argument("--tier", default="mixed", help="their tier: easy, medium, hard or mixed")
    parser.add_argument("--json", help="also write the results to this JSON file")
    args = parser.parse_args()
    if args.families:
        FAMILIES.update(families=args.families, tier=args.tier)

    print(f"# {platform.processor() or platform.machine()}, torch {torch.__version__}, device {args.device}")
    if args.families:
        slots = {name: scenario_with(name, args.disturbances[0]).obstacle_slots for name in args.scenarios}
        print(f"# layout families {', '.join(args.families)} ({args.tier}); obstacle slots K: {slots}")
    split_header = f" {'advance':>8} {'resets':>7} {'ended/step':>10}" if args.split else ""
    print(
        f"{'scenario':<10} {'disturbance':<12} {'path':<8} {'threads':>7} {'N':>7} {'ms/step':>9} "
        f"{'env-steps/s':>13} {'ratio':>6}{split_header}"
    )
    rows = []
    for threads in args.threads:
        torch.set_num_threads(threads)
        for scenario in args.scenarios:
            for n in args.sizes:
                for compiled in [False, True] if args.compile else [False]:
                    result = time_steps(
                        scenario, n, args.device, args.steps, args.repeats, compiled, args.disturbances, args.split
                    )
                    medians, parts = result if args.split else (result, [None] * len(args.disturbances))
                    path = "compiled" if compiled else "eager"
                    for disturbance, seconds, part in zip(args.disturbances, medians, parts):
                        rate, ratio = n / seconds, seconds / medians[0]
                        row = {
                            "scenario": scenario,
                            "disturbance": disturbance,
                            "path": path,
                            "threads": threads,
                            "num_envs": n,
                            "ms_per_step": seconds * 1e3,
                            "env_steps_per_s": rate,
                            "ratio_to_first": ratio,
                            "device": args.device,
                        }
                        line = (
                            f"{scenario:<10} {disturbance:<12} {path:<8} {threads:>7} {n:>7} {seconds * 1e3:>9.3f} "
                            f"{rate:>13,.0f} {ratio:>6.2f}"
                        )
                        if part is not None:
                            row.update(
                                advance_ms=part["advance"] * 1e3,
                                resets_ms=part["resets"] * 1e3,
                                ended_per_step=part["ended_per_step"],
                            )
                            line += f" {part['advance'] * 1e3:>8.3f} {part['resets'] * 1e3:>7.3f}"
                            line += f" {part['ended_per_step']:>10.1f}"
                        rows.append(row)
                        print(line, flush=True)
    if args.json:
        with open(args.json, "w") as f:
            json.dump(rows, f, indent=1)


if __name__ == "__main__":
    main()
