"""What the sonar's beam readings (``scenario.sensing.beams``) cost in a simulator step, side by side.

For each scenario and number of vehicles N, two environments of the same seed step the same random
actions (auto-resets included), one with the beams off (the paper's step) and one with them on; their
timed blocks alternate, so a load that comes and goes hits both alike. The medians over the blocks and
their ratio are printed. ``--compile`` times the compiled step (each environment compiles its own).
``--state beams`` (or ``both``) times the beams in the
state (``scenario.sensing.state``) against the paper's state instead of the beams beside it. ``--split``
also prints, for each, the milliseconds per step in the vehicles' advance (what ``--compile`` compiles:
with the beams on, their intersections) and in the auto-resets (eager: with the beams on, each reset
vehicle's first reading), as ``env_steps.py --split`` does.

    python experiments/bench/beam_cost.py --compile                          # static2d, static3d; N = 1, 1024
    python experiments/bench/beam_cost.py --scenarios dynamic2d --sizes 64 --disturbance sonar
    python experiments/bench/beam_cost.py --compile --state beams            # the beams in the state
"""

from __future__ import annotations

import argparse
import platform
import statistics
import time

import torch
from env_steps import PartTimer  # this folder's helper: seconds in the advance and in the auto-resets

from etsac.sim import SCENARIOS, make_env, scenario_config


def scenario_with(scenario: str, disturbance: str, beams: bool, state: str = "paper"):
    """The scenario's config with the named disturbance set of conf/disturbance/ and the beams on or off
    (on: beside the state, or in it as ``sensing.state=state`` when that is not ``paper``)."""
    if disturbance == "none":
        cfg = scenario_config(scenario)
    else:
        from etsac.configuration import compose
        from etsac.training.config import train_config

        cfg = train_config(compose("config", [f"scenario={scenario}", f"disturbance={disturbance}"])).scenario
    if beams and state != "paper":
        return scenario_config(cfg, sensing={"state": state})
    return scenario_config(cfg, sensing={"beams": {"enabled": beams}})


def time_pair(
    scenario: str, n: int, steps: int, repeats: int, compile: bool, disturbance: str, state: str = "paper"
) -> tuple[list[float], list[dict]]:
    """Median seconds per ``env.step`` with the beams off and on, over ``repeats`` alternating blocks,
    and for each the mean seconds per step in the advance and in the auto-resets."""
    if compile:
        torch._dynamo.reset()
        torch._dynamo.config.recompile_limit = max(torch._dynamo.config.recompile_limit, 8)
    envs = [
        make_env(scenario_with(scenario, disturbance, on, state), n, seed=0, compile=compile) for on in (False, True)
    ]
    generator = torch.Generator().manual_seed(0)
    actions = torch.rand(steps, n, envs[0].action_dim, generator=generator) * 2 - 1
    for env in envs:
        env.reset()
        for t in range(min(steps, 5)):  # warm-up (and the compilation)
            env.step(actions[t])
    timers = [PartTimer(env, "cpu") for env in envs]
    blocks = [[], []]
    for _ in range(repeats):
        for env, times, timer in zip(envs, blocks, timers):
            timer.on = True
            start = time.perf_counter()
            for t in range(steps):
                env.step(actions[t])
            times.append((time.perf_counter() - start) / steps)
            timer.on = False
    parts = [{part: seconds / (steps * repeats) for part, seconds in timer.seconds.items()} for timer in timers]
    return [statistics.median(times) for times in blocks], parts


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--scenarios", nargs="+", default=["static2d", "static3d"], choices=SCENARIOS)
    parser.add_argument("--sizes", nargs="+", type=int, default=[1, 1024])
    parser.add_argument("--steps", type=int, default=50, help="steps per timed block")
    parser.add_argument("--repeats", type=int, default=7, help="timed blocks per setting; the median is reported")
    parser.add_argument("--compile", action="store_true", help="time the torch.compile step (else eager)")
    parser.add_argument("--disturbance", default="none", help="a set of conf/disturbance/ (sonar: errors per beam)")
    parser.add_argument(
        "--state", default="paper", choices=["paper", "beams", "both"], help="beams, both: the beams in the state"
    )
    parser.add_argument("--threads", type=int, default=1)
    parser.add_argument("--split", action="store_true", help="also print the advance and the resets, ms per step")
    args = parser.parse_args()
    torch.set_num_threads(args.threads)
    path = "compiled" if args.compile else "eager"
    where = "beside the state" if args.state == "paper" else f"in the state (sensing.state={args.state})"
    print(
        f"# {platform.processor() or platform.machine()}, torch {torch.__version__}, {args.threads} thread(s), {path};"
        f" beams {where}"
    )
    split = f" {'off: advance':>12} {'resets':>7} {'on: advance':>11} {'resets':>7}" if args.split else ""
    print(f"{'scenario':<10} {'disturbance':<11} {'beams':>5} {'N':>6} {'off ms':>8} {'on ms':>8} {'ratio':>6}{split}")
    for scenario in args.scenarios:
        beams = scenario_config(scenario).sensing.beams.num_beams
        for n in args.sizes:
            (off, on), parts = time_pair(
                scenario, n, args.steps, args.repeats, args.compile, args.disturbance, args.state
            )
            line = f"{scenario:<10} {args.disturbance:<11} {beams:>5} {n:>6} {off * 1e3:>8.3f} {on * 1e3:>8.3f}"
            line += f" {on / off:>6.2f}"
            if args.split:
                line += f" {parts[0]['advance'] * 1e3:>12.3f} {parts[0]['resets'] * 1e3:>7.3f}"
                line += f" {parts[1]['advance'] * 1e3:>11.3f} {parts[1]['resets'] * 1e3:>7.3f}"
            print(line, flush=True)


if __name__ == "__main__":
    main()
