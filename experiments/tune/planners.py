"""Tune the sonar-only planners' gains (policy=dwa, policy=bug) with Optuna on the training generator.

    python experiments/tune/planners.py --planner dwa --trials 30 --episodes 48
    python experiments/tune/planners.py --planner bug --trials 30 --episodes 48 --out experiments/tune/bug.json

Every trial runs the same episodes: ``--episodes`` random layouts of the benchmark's layout
families (``task=bench`` on static2d: every static family, tiers mixed) and half as many of the
paper's static2d task, each the first episode of a vehicle on training seed ``--seed`` (seeds
below 2**32, the training streams; never the evaluation streams nor the frozen test splits). The
objective is the success rate over both. Trial 0 is the shipped gains (conf/baseline/<name>.yaml),
so the search's best is never worse on these episodes. Optuna's TPE sampler (seeded) proposes the
rest. Prints each trial, and writes the best gains and the before / after rates to ``--out``
(JSON) for docs/evaluation.md; copy the best gains into conf/baseline/<name>.yaml by hand.
"""

from __future__ import annotations

import argparse
import json
import time
import warnings
from pathlib import Path

import optuna
import torch

from etsac.atomic import atomic_write_text
from etsac.baselines import BugGains, BugPolicy, DWAGains, DWAPolicy
from etsac.baselines.gains import load_gains
from etsac.evaluation.rollout import rollout
from etsac.sim import make_env, scenario_config
from etsac.sim.task.terminal import Outcome

# name -> (low, high, log scale?) of each tuned gain; the others keep their shipped values
SPACES = {
    "dwa": {
        "heading_weight": (0.0, 2.0, False),
        "clearance_weight": (0.1, 3.0, False),
        "speed_weight": (0.0, 1.5, False),
        "progress_weight": (0.0, 3.0, False),
        "safety_margin": (0.3, 2.0, False),
        "clearance_cap": (1.0, 6.0, False),
        "horizon": (1.5, 5.0, False),
        "max_speed": (1.0, 3.0, False),
    },
    "bug": {
        "block_distance": (2.0, 6.0, False),
        "ahead_angle": (0.2, 1.0, False),
        "follow_distance": (1.5, 4.0, False),
        "distance_gain": (0.1, 2.0, True),
        "max_correction": (0.3, 1.4, False),
        "mline_tolerance": (0.3, 2.5, False),
        "leave_margin": (0.0, 3.0, False),
        "cruise_speed": (1.0, 3.0, False),
        "slow_distance": (1.0, 5.0, False),
    },
}
POLICIES = {"dwa": (DWAGains, DWAPolicy), "bug": (BugGains, BugPolicy)}


def task_scenarios(max_steps: int):
    """The tuning's two tasks on static2d: the benchmark's families (tiers mixed) and the paper's."""
    bench = scenario_config("static2d", max_steps=max_steps, layout={"families": ["bench"], "tier": "mixed"})
    return {"bench": bench, "paper": scenario_config("static2d")}


def success_rates(planner: str, gains, scenarios: dict, counts: dict, seed: int) -> dict:
    """Success rate (float) per task of ``planner`` with ``gains`` on its first ``counts[task]`` episodes."""
    policy_class = POLICIES[planner][1]
    rates = {}
    for name, scenario in scenarios.items():
        env = make_env(scenario, num_envs=counts[name], seed=seed)
        episodes = rollout(env, policy_class(env.cfg, gains, env.dtype, env.device))
        rates[name] = float((episodes.outcome == int(Outcome.success)).float().mean())
    return rates


def overall(rates: dict, counts: dict) -> float:
    return sum(rates[k] * counts[k] for k in rates) / sum(counts.values())


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--planner", choices=sorted(POLICIES), required=True)
    parser.add_argument("--trials", type=int, default=30)
    parser.add_argument("--episodes", type=int, default=48, help="benchmark-family episodes per trial (paper: half)")
    parser.add_argument("--seed", type=int, default=20260)
    parser.add_argument("--max-steps", type=int, default=400, help="cap of the families' own step limits")
    parser.add_argument("--out", type=Path, default=None)
    args = parser.parse_args()
    torch.set_num_threads(1)
    schema = POLICIES[args.planner][0]
    shipped = load_gains(schema, args.planner)
    scenarios = task_scenarios(args.max_steps)
    counts = {"bench": args.episodes, "paper": max(1, args.episodes // 2)}
    space = SPACES[args.planner]
    history = []

    def objective(trial: optuna.Trial) -> float:
        values = {name: trial.suggest_float(name, low, high, log=log) for name, (low, high, log) in space.items()}
        try:
            gains = schema(**{**shipped.as_dict(), **values}).validate()
        except ValueError:
            return 0.0
        began = time.perf_counter()
        rates = success_rates(args.planner, gains, scenarios, counts, args.seed)
        score = overall(rates, counts)
        history.append({"trial": trial.number, "values": values, "rates": rates, "success": score})
        print(
            f"trial {trial.number:3d}  success {score:6.1%}  bench {rates['bench']:6.1%}  paper {rates['paper']:6.1%}"
            f"  ({time.perf_counter() - began:.1f} s)",
            flush=True,
        )
        return score

    optuna.logging.set_verbosity(optuna.logging.WARNING)
    warnings.filterwarnings("ignore", category=optuna.exceptions.ExperimentalWarning)  # enqueue_trial in 2.10
    study = optuna.create_study(direction="maximize", sampler=optuna.samplers.TPESampler(seed=args.seed))
    study.enqueue_trial({name: getattr(shipped, name) for name in space})  # trial 0: the shipped gains
    study.optimize(objective, n_trials=args.trials)
    best = history[study.best_trial.number]
    result = {
        "command": "python experiments/tune/planners.py "
        + f"--planner {args.planner} --trials {args.trials} --episodes {args.episodes} --seed {args.seed}",
        "counts": counts,
        "shipped": {"values": history[0]["values"], "rates": history[0]["rates"], "success": history[0]["success"]},
        "best": best,
        "trials": history,
    }
    print(f"shipped gains: {history[0]['success']:.1%}; best (trial {best['trial']}): {best['success']:.1%}")
    print(json.dumps({k: round(v, 3) for k, v in best["values"].items()}))
    if args.out is not None:
        atomic_write_text(args.out, json.dumps(result, indent=2) + "\n")
        print(f"wrote {args.out}")


if __name__ == "__main__":
    main()
