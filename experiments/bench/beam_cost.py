"""What the sonar's beam readings (``scenario.sensing.beams``) cost in a simulator step, side by side.

For each scenario and number of vehicles N, two environments of the same seed step the same random
actions (auto-resets included), one with the beams off (the paper's step) and one with them on; their
timed blocks alternate, so a load that comes and goes hits both alike. The medians over the blocks and
their ratio are printed. ``--compile`` times the compiled step (each environment compiles its own).

    python experiments/bench/beam_cost.py --compile                          # static2d, static3d; N = 1, 1024
    python experiments/bench/beam_cost.py --scenarios dynamic2d --sizes 64 --disturbance sonar
"""

from __future__ import annotations

import argparse
import platform
import statistics
import time

import torch

from etsac.sim import SCENARIOS, make_env, scenario_config


def scenario_with(scenario: str, disturbance: str, beams: bool):
    """The scenario's config with the named disturbance set of conf/disturbance/ and the beams on or off."""
    if disturbance == "none":
        cfg = scenario_config(scenario)
    else:
        from etsac.configuration import compose
        from etsac.training.config import train_config

        cfg = train_config(compose("config", [f"scenario={scenario}", f"disturbance={disturbance}"])).scenario
    return scenario_config(cfg, sensing={"beams": {"enabled": beams}})


def time_pair(scenario: str, n: int, steps: int, repeats: int, compile: bool, disturbance: str) -> list[float]:
    """Median seconds per ``env.step`` with the beams off and on, over ``repeats`` alternating blocks."""
    if compile:
        torch._dynamo.reset()
        torch._dynamo.config.recompile_limit = max(torch._dynamo.config.recompile_limit, 8)
    envs = [make_env(scenario_with(scenario, disturbance, on), n, seed=0, compile=compile) for on in (False, True)]
    generator = torch.Generator().manual_seed(0)
    actions = torch.rand(steps, n, envs[0].action_dim, generator=generator) * 2 - 1
    for env in envs:
        env.reset()
        for t in range(min(steps, 5)):  # warm-up (and the compilation)
            env.step(actions[t])
    blocks = [[], []]
    for _ in range(repeats):
        for env, times in zip(envs, blocks):
            start = time.perf_counter()
            for t in range(steps):
                env.step(actions[t])
            times.append((time.perf_counter() - start) / steps)
    return [statistics.median(times) for times in blocks]


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--scenarios", nargs="+", default=["static2d", "static3d"], choices=SCENARIOS)
    parser.add_argument("--sizes", nargs="+", type=int, default=[1, 1024])
    parser.add_argument("--steps", type=int, default=50, help="steps per timed block")
    parser.add_argument("--repeats", type=int, default=7, help="timed blocks per setting; the median is reported")
    parser.add_argument("--compile", action="store_true", help="time the torch.compile step (else eager)")
    parser.add_argument("--disturbance", default="none", help="a set of conf/disturbance/ (sonar: errors per beam)")
    parser.add_argument("--threads", type=int, default=1)
    args = parser.parse_args()
    torch.set_num_threads(args.threads)
    path = "compiled" if args.compile else "eager"
    print(
        f"# {platform.processor() or platform.machine()}, torch {torch.__version__}, {args.threads} thread(s), {path}"
    )
    print(f"{'scenario':<10} {'disturbance':<11} {'beams':>5} {'N':>6} {'off ms':>8} {'on ms':>8} {'ratio':>6}")
    for scenario in args.scenarios:
        beams = scenario_config(scenario).sensing.beams.num_beams
        for n in args.sizes:
            off, on = time_pair(scenario, n, args.steps, args.repeats, args.compile, args.disturbance)
            print(
                f"{scenario:<10} {args.disturbance:<11} {beams:>5} {n:>6} {off * 1e3:>8.3f} {on * 1e3:>8.3f} "
                f"{on / off:>6.2f}",
                flush=True,
            )


if __name__ == "__main__":
    main()
