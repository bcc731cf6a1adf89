"""ATen calls per env.step, by part of the step: where the eager CPU path spends its kernel launches.

On the eager CPU path at large N every ATen call costs about the same (a pass over N values plus
its dispatch), so the call count of a step is a good first measure of what a change saves, and it
does not depend on the machine's load. A ``TorchDispatchMode`` counts the calls that reach ATen;
each call is charged to the innermost part of the step it runs in.

    python experiments/bench/env_ops.py --scenarios static2d dynamic3d --disturbances none harsh
    python experiments/bench/env_ops.py --scenarios static2d --disturbances none --sensing second_obstacle=true
    obstacle_memory=true
    python experiments/bench/env_ops.py --scenarios static3d --disturbances none --families wall_hole --tier hard
"""

from __future__ import annotations

import argparse
import collections

import torch
from torch.utils._python_dispatch import TorchDispatchMode

import etsac.sim.environment as env_module
import etsac.sim.observation as observation_module
from etsac.sim import SCENARIOS, make_env
from etsac.sim.disturbances.process import DisturbanceProcess

# The parts of a step the calls are charged to: public functions, by the module that calls them,
# and public methods of the environment and of its disturbance process.
FUNCTIONS = {
    env_module: ("check_action", "integrate", "observe", "move_obstacles", "turn"),
    observation_module: ("sensed_view",),
}
METHODS = {
    DisturbanceProcess: ("step_normals", "actuate", "water", "sensor_error"),
    env_module.AUVEnv: ("start_random_episodes",),
}


class _Counter(TorchDispatchMode):
    def __init__(self):
        super().__init__()
        self.calls = collections.Counter()
        self.parts = ["other"]

    def __torch_dispatch__(self, func, types, args=(), kwargs=None):
        self.calls[self.parts[-1]] += 1
        return func(*args, **(kwargs or {}))

    def charged(self, function, part: str):
        def wrapper(*args, **kwargs):
            self.parts.append(part)
            try:
                return function(*args, **kwargs)
            finally:
                self.parts.pop()

        return wrapper


def sensing_overrides(items: list[str]) -> dict:
    """``["second_obstacle=true", "history=4", ...]`` -> ``{"second_obstacle": True, "history": 4, ...}``
    (booleans, integers, other numbers or words)."""
    out = {}
    for item in items:
        key, sep, value = item.partition("=")
        if not sep:
            raise SystemExit(f"--sensing takes FIELD=VALUE pairs of scenario.sensing, got {item!r}.")
        lowered = value.lower()
        number = int(value) if value.isdigit() else float(value) if value[:1].isdigit() else value
        out[key] = lowered == "true" if lowered in ("true", "false") else number
    return out


def count(
    scenario: str, disturbance: str, num_envs: int, steps: int, sensing: dict | None = None
) -> collections.Counter:
    """ATen calls per step (averaged over ``steps`` steps of random actions), by part; ``sensing``:
    fields of ``scenario.sensing`` to set."""
    from env_steps import scenario_with  # the same composition of conf/disturbance/ as the timing benchmark

    from etsac.sim import scenario_config

    counter = _Counter()
    saved = {}
    for owner, names in (*FUNCTIONS.items(), *METHODS.items()):
        for name in names:
            saved[(owner, name)] = getattr(owner, name)
            setattr(owner, name, counter.charged(getattr(owner, name), name))
    try:
        cfg = scenario_with(scenario, disturbance)
        cfg = scenario_config(cfg) if isinstance(cfg, str) else cfg
        for key, value in (sensing or {}).items():
            if not hasattr(cfg.sensing, key):
                raise SystemExit(f"--sensing: scenario.sensing has no field {key!r}.")
            setattr(cfg.sensing, key, value)
        env = make_env(cfg, num_envs, device="cpu", seed=0)
        generator = torch.Generator().manual_seed(0)
        actions = torch.rand(5 + steps, num_envs, env.action_dim, generator=generator) * 2 - 1
        env.reset()
        for t in range(5):  # warm-up: the prefetch queue and the caches filled
            env.step(actions[t])
        with counter:
            for t in range(5, 5 + steps):
                env.step(actions[t])
    finally:
        for (owner, name), value in saved.items():
            setattr(owner, name, value)
    return collections.Counter({part: calls / steps for part, calls in counter.calls.items()})


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--scenarios", nargs="+", default=["static2d", "dynamic3d"], choices=SCENARIOS)
    parser.add_argument(
        "--disturbances",
        nargs="+",
        default=["none", "harsh"],
        help="named sets of conf/disturbance/ (the first is the reference)",
    )
    parser.add_argument("--num-envs", type=int, default=1024)
    parser.add_argument("--steps", type=int, default=10)
    parser.add_argument(
        "--sensing",
        nargs="*",
        default=[],
        metavar="FIELD=VALUE",
        help="scenario.sensing fields for every count, e.g. second_obstacle=true obstacle_memory=true",
    )
    parser.add_argument("--families", nargs="+", help="benchmark layout families of every episode (default: none)")
    parser.add_argument("--tier", default="mixed", help="their tier: easy, medium, hard or mixed")
    args = parser.parse_args()
    sensing = sensing_overrides(args.sensing)
    if args.families:
        import env_steps

        env_steps.FAMILIES.update(families=args.families, tier=args.tier)
    for scenario in args.scenarios:
        reference = None
        for disturbance in args.disturbances:
            calls = count(scenario, disturbance, args.num_envs, args.steps, sensing)
            total = sum(calls.values())
            reference = reference or total
            parts = ", ".join(f"{part} {value:.0f}" for part, value in calls.most_common())
            print(f"{scenario:<10} {disturbance:<12} {total:7.0f} calls/step ({total / reference:.2f}x): {parts}")


if __name__ == "__main__":
    main()
