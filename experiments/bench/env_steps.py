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
is printed.
"""

from __future__ import annotations

import argparse
import json
import platform
import statistics
import time

import torch

from etsac.sim import SCENARIOS, make_env


def scenario_with(scenario: str, disturbance: str):
    """The scenario's config with a named disturbance set of conf/disturbance/ (composed by Hydra)."""
    if disturbance == "none":
        return scenario
    from hydra import compose, initialize_config_module

    from etsac.training.config import train_config

    with initialize_config_module("etsac.conf", version_base="1.3"):
        return train_config(compose("config", overrides=[f"scenario={scenario}", f"disturbance={disturbance}"])).scenario


def time_steps(scenario, num_envs: int, device: str, steps: int, repeats: int, compile: bool = False,
               disturbances=("none",)) -> list[float]:  # fmt: skip
    """Median seconds per env.step over ``repeats`` blocks of ``steps`` steps, one per disturbance set
    (their blocks alternate)."""
    if compile:
        torch._dynamo.reset()  # a fresh compilation for this configuration (thread count, N)
    envs = [make_env(scenario_with(scenario, d), num_envs, device=device, seed=0, compile=compile) for d in disturbances]
    generator = torch.Generator(device=device).manual_seed(0)
    actions = torch.rand(steps, num_envs, envs[0].action_dim, generator=generator, device=device) * 2 - 1
    for env in envs:
        env.reset()
        for t in range(min(steps, 5)):  # warm-up
            env.step(actions[t])
    blocks = [[] for _ in envs]
    for _ in range(repeats):
        for env, times in zip(envs, blocks):
            if device.startswith("cuda"):
                torch.cuda.synchronize()
            start = time.perf_counter()
            for t in range(steps):
                env.step(actions[t])
            if device.startswith("cuda"):
                torch.cuda.synchronize()
            times.append((time.perf_counter() - start) / steps)
    return [statistics.median(times) for times in blocks]


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--scenarios", nargs="+", default=list(SCENARIOS), choices=SCENARIOS)
    parser.add_argument("--sizes", nargs="+", type=int, default=[1, 64, 1024, 16384, 65536])
    parser.add_argument("--device", default="cpu")
    parser.add_argument("--threads", nargs="+", type=int, default=[1])
    parser.add_argument("--steps", type=int, default=20, help="steps per timed block")
    parser.add_argument("--repeats", type=int, default=5, help="timed blocks; the median is reported")
    parser.add_argument("--compile", action="store_true", help="also time the torch.compile fast path")
    parser.add_argument("--disturbances", nargs="+", default=["none"],
                        help="named sets of conf/disturbance/ timed side by side (the first is the reference)")
    parser.add_argument("--json", help="also write the results to this JSON file")
    args = parser.parse_args()

    print(f"# {platform.processor() or platform.machine()}, torch {torch.__version__}, device {args.device}")
    print(f"{'scenario':<10} {'disturbance':<12} {'path':<8} {'threads':>7} {'N':>7} {'ms/step':>9} "
          f"{'env-steps/s':>13} {'ratio':>6}")
    rows = []
    for threads in args.threads:
        torch.set_num_threads(threads)
        for scenario in args.scenarios:
            for n in args.sizes:
                for compiled in ([False, True] if args.compile else [False]):
                    medians = time_steps(scenario, n, args.device, args.steps, args.repeats, compiled, args.disturbances)
                    path = "compiled" if compiled else "eager"
                    for disturbance, seconds in zip(args.disturbances, medians):
                        rate, ratio = n / seconds, seconds / medians[0]
                        rows.append({"scenario": scenario, "disturbance": disturbance, "path": path, "threads": threads,
                                     "num_envs": n, "ms_per_step": seconds * 1e3, "env_steps_per_s": rate,
                                     "ratio_to_first": ratio, "device": args.device})  # fmt: skip
                        print(f"{scenario:<10} {disturbance:<12} {path:<8} {threads:>7} {n:>7} {seconds * 1e3:>9.3f} "
                              f"{rate:>13,.0f} {ratio:>6.2f}", flush=True)
    if args.json:
        with open(args.json, "w") as f:
            json.dump(rows, f, indent=1)


if __name__ == "__main__":
    main()
