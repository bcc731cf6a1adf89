"""What the buffer sees before learning: the open points of the paper's task, measured without training.

For each row (a scenario and a set of scenario overrides, i.e. one choice of the paper's open
points) this script measures, on held-out evaluation layouts:

* the return of the *untrained* deterministic actor (what an evaluation at C = 0 shows, the
  paper's "random policy" left of the red line), averaged over ``--net-seeds`` initialisations
  of Table 2's actor;
* the outcome shares and mean return of the uniform random policy, which is how Algorithm 1
  fills the buffer before |D| == B (the actor at initialisation is close to it);
* the number of random-policy successes expected in a buffer of B transitions
  (B / mean episode length x success share);
* pure pursuit (APF with no repulsion) for the share of layouts whose straight line is free.

Usage::

    python experiments/diagnose/task.py --out docs/diagnosis-task.csv
    python experiments/diagnose/task.py --rows paper-default uniform --episodes 500

Rows are the ``ROWS`` table below; ``--rows`` picks some by name. Output: a Markdown table on
stdout and a CSV (``--out``). The trained columns of docs/results.md's diagnosis come from
training runs; the command of each is in that table.
"""

from __future__ import annotations

import argparse
import csv
import sys
from pathlib import Path

import torch

from etsac.agent.config import SACConfig
from etsac.agent.sac import SAC
from etsac.baselines import APFGains, APFPolicy, RandomPolicy
from etsac.evaluation.metrics import episode_metrics, summarize
from etsac.evaluation.rollout import run_episodes
from etsac.sim import scenario_config

# The paper's random-policy returns (Sec. 4).
PAPER_RANDOM = {"static2d": -2.3, "static3d": -7.5, "dynamic2d": -2.1, "dynamic3d": -3.1}
BUFFER = {2: 50_000, 3: 100_000}  # Table 2's B


def task(placement: str, control_period: float, max_steps: int, **extra) -> dict:
    """Scenario overrides of one choice of the task's open points (``extra``: more fields, nested)."""
    layout = {"placement": placement, **extra.pop("layout", {})}
    return {"layout": layout, "integration": {"control_period": control_period}, "max_steps": max_steps, **extra}


# name -> (scenario, scenario overrides). "corridor-0.2s" (200 / 250 steps) is task=corridor, etsac's
# default until 2026-12-16; "uniform-0.5s-100" / "-125" is the default since.
ROWS: dict[str, tuple[str, dict]] = {
    "corridor-0.2s": ("dynamic2d", task("corridor", 0.2, 200)),
    "uniform-0.2s": ("dynamic2d", task("uniform", 0.2, 200)),
    "uniform-0.2s-100": ("dynamic2d", task("uniform", 0.2, 100)),
    "corridor-0.5s-100": ("dynamic2d", task("corridor", 0.5, 100)),
    "uniform-0.5s-100": ("dynamic2d", task("uniform", 0.5, 100)),
    "uniform-0.5s-200": ("dynamic2d", task("uniform", 0.5, 200)),
    "uniform-1.0s-50": ("dynamic2d", task("uniform", 1.0, 50)),
    "uniform-0.5s-100-near": ("dynamic2d", task("uniform", 0.5, 100, layout={"min_start_target_distance": 15.0})),
    "uniform-0.5s-100-latched": ("dynamic2d", task("uniform", 0.5, 100, sensing={"event_flags": "latched"})),
    "s2-corridor-0.2s": ("static2d", task("corridor", 0.2, 200)),
    "s2-uniform-0.5s-100": ("static2d", task("uniform", 0.5, 100)),
    "s3-corridor-0.2s": ("static3d", task("corridor", 0.2, 250)),
    "s3-uniform-0.5s-125": ("static3d", task("uniform", 0.5, 125)),
    "d3-corridor-0.2s": ("dynamic3d", task("corridor", 0.2, 250)),
    "d3-uniform-0.5s-125": ("dynamic3d", task("uniform", 0.5, 125)),
}


def untrained_actor(state_dim: int, action_dim: int, seed: int):
    """Table 2's learner at initialisation (torch's default init, seeded): states -> tanh(mu)."""
    torch.manual_seed(seed)
    agent = SAC(state_dim, action_dim, SACConfig())

    @torch.no_grad()
    def policy(state: torch.Tensor) -> torch.Tensor:
        return agent.act(state, deterministic=True)

    return policy


def measure(scenario, factory, episodes: int, seed: int) -> dict:
    batches = run_episodes(scenario, factory, episodes, seed=seed, vehicles_per_batch=1000)
    parts = [episode_metrics(b, scenario.sensing.rho_c, scenario.integration.control_period) for b in batches]
    per = {k: torch.cat([p[k] for p in parts]) for k in parts[0]}
    return summarize(per)


def rate(summary: dict, name: str) -> float:
    """A number of ``summarize``'s flat mapping: outcome rates by name, else ``<name>_mean``."""
    return float(summary[f"{name}_rate"] if f"{name}_rate" in summary else summary[f"{name}_mean"])


def row(name: str, episodes: int, net_seeds: int) -> dict:
    base, overrides = ROWS[name]
    scenario = scenario_config(base, **overrides)
    random_summary = measure(scenario, lambda env: RandomPolicy(scenario.action_dim, seed=1), episodes, seed=0)
    pursuit = APFGains(repulsion=0.0, tangential=0.0)
    pursuit_summary = measure(scenario, lambda env: APFPolicy(env.cfg, pursuit), episodes, seed=0)
    per_net = episodes // max(1, net_seeds)
    untrained = [
        rate(
            measure(
                scenario, lambda env, s=s: untrained_actor(scenario.state_dim, scenario.action_dim, s), per_net, seed=0
            ),
            "return",
        )
        for s in range(net_seeds)
    ]
    length = rate(random_summary, "length")
    success = rate(random_summary, "success")
    return {
        "row": name,
        "scenario": base,
        "overrides": overrides,
        "paper_random_return": PAPER_RANDOM[base],
        "untrained_return": sum(untrained) / len(untrained),
        "random_return": rate(random_summary, "return"),
        "random_success": success,
        "random_collision": rate(random_summary, "collision"),
        "random_out_of_area": rate(random_summary, "out_of_area"),
        "random_timeout": rate(random_summary, "timeout"),
        "random_length": length,
        "successes_in_B": BUFFER[scenario.dim] / max(length, 1.0) * success,
        "pursuit_success": rate(pursuit_summary, "success"),
    }


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--rows", nargs="*", default=list(ROWS), choices=list(ROWS))
    parser.add_argument("--episodes", type=int, default=1000)
    parser.add_argument("--net-seeds", type=int, default=5)
    parser.add_argument("--out", type=Path, default=None)
    parser.add_argument("--threads", type=int, default=1)
    args = parser.parse_args(argv)
    torch.set_num_threads(args.threads)
    rows = [row(name, args.episodes, args.net_seeds) for name in args.rows]
    header = [
        "row",
        "scenario",
        "paper_random_return",
        "untrained_return",
        "random_return",
        "random_success",
        "random_collision",
        "random_out_of_area",
        "random_timeout",
        "random_length",
        "successes_in_B",
        "pursuit_success",
    ]
    print("| " + " | ".join(header) + " |")
    print("|" + "---|" * len(header))
    for r in rows:
        cells = [r[h] if isinstance(r[h], str) else f"{r[h]:.3g}" for h in header]
        print("| " + " | ".join(str(c) for c in cells) + " |")
    if args.out:
        args.out.parent.mkdir(parents=True, exist_ok=True)
        with args.out.open("w", newline="") as f:
            writer = csv.DictWriter(f, fieldnames=header + ["overrides"])
            writer.writeheader()
            for r in rows:
                writer.writerow({**{h: r[h] for h in header}, "overrides": r["overrides"]})
    return 0


if __name__ == "__main__":
    sys.exit(main())
