"""``python -m etsac.evaluate``: evaluate a trained policy or a baseline (docs/evaluation.md).

Examples::

    python -m etsac.evaluate run=outputs/2026-01-01/12-00-00-000000            # 1,000 random episodes of latest.pt
    python -m etsac.evaluate run=outputs/2026-01-01/12-00-00-000000 which=best # the checkpoint chosen during training
    python -m etsac.evaluate checkpoint=best.pt layouts=suite.yaml       # a layout suite only
    python -m etsac.evaluate policy=apf scenario=static2d episodes=200 apf.repulsion=2
    python -m etsac.evaluate policy=bug scenario=static2d layouts=bench:static2d/cup/hard   # a frozen test split
    python -m etsac.evaluate policy=oracle scenario=dynamic2d   # A* on the true map: a reference
    python -m etsac.evaluate policy=random scenario=dynamic3d out=results/random3d
    python -m etsac.evaluate policy=sb3 model=runs/sb3/model.zip scenario=static2d   # pip install 'etsac[bench]'
    python -m etsac.evaluate sweep=multirun/2026-01-01/12-00-00-000000   # every run of a sweep, across seeds
    python -m etsac.evaluate run=outputs/... grid.scenario.sensing.rho_max=3,5,7   # a robustness grid

It reads the command line and dispatches to ``etsac.evaluation``'s ``evaluate_policy`` (summary.json,
summary.csv, episodes.csv), ``evaluate_grid`` (robustness.csv / .json) and ``evaluate_sweep`` (aggregate.*);
``run=`` and ``sweep=`` take ``latest.pt`` unless ``which=best``. User errors exit with status 2.
"""

from __future__ import annotations

import sys
from pathlib import Path

import torch

from etsac.checkpoint import device_problem
from etsac.command_line import Option, UsageError, parse, run_cli, usage
from etsac.evaluation.argument_rules import check_evaluation_arguments
from etsac.evaluation.grid_evaluation import evaluate_grid, grid_plan
from etsac.evaluation.output_folder import default_out, writable_folder
from etsac.evaluation.policy_evaluation import evaluate_policy
from etsac.evaluation.rollout import EVAL_SEED_OFFSET
from etsac.evaluation.sources import POLICY_OPTIONS, layout_source, policy_source
from etsac.evaluation.sweep_evaluation import evaluate_sweep
from etsac.policy import load_policy

CONFIG = "evaluate"  # the config Hydra composes: cli/evaluate, OPTIONS with their defaults
OPTIONS = POLICY_OPTIONS + [
    Option("sweep", str, None, "a Hydra multirun (or any folder of runs): evaluate every run's <which>.pt, aggregate"),
    Option("reevaluate", bool, False, "with sweep=: evaluate again even where an evaluation of the same size exists"),
    Option("unfinished", bool, False, "with sweep=: include runs still training or stopped early (default: skip them)"),
    Option("baselines", str, None, "with sweep=: apf,dwa,bug,oracle,random (some) on each scenario's same episodes"),
    Option("episodes", int, 1000, "random evaluation episodes; default 0 when layouts= is given"),
    Option("layouts", str, None, "layout-suite YAML file, suite:<scenario>, or bench:<scenario>[/<family>[/<tier>]]"),
    Option("episodes_per_layout", int, 1, "episodes run on each layout of the suite"),
    Option("seed", int, 0, f"evaluation seed: episode j uses simulator seed {EVAL_SEED_OFFSET} + seed + j"),
    Option("batch", int, 1000, "vehicles stepped together (memory vs speed)"),
    Option("device", str, "cpu", "torch device for the environment and the policy"),
    Option(
        "out", str, None, "output folder (default <run dir>/evaluation/, else outputs/evaluation/<policy>-<scenario>/)"
    ),
    Option("threads", int, 1, "torch intra-op threads"),
    Option(
        "safe_distance",
        float,
        None,
        "count unsafe steps and safe successes by this rho_s (m) of Eq. (26) on the recorded clearances instead of "
        "the scenario's E_r, e.g. 3 (the paper's) for a policy trained with another scenario.sensing.rho_s",
    ),
]
PREFIXES = ("scenario", "apf", "dwa", "bug")
GRID = "grid"  # grid.scenario.<field>=v1,v2,...: kept as text (etsac.evaluation.robustness reads it)
SUMMARY = "Evaluate a trained policy (run dir / checkpoint) or a baseline (policy=apf|dwa|bug|oracle|random)."


def main(argv: list[str]) -> int:
    if any(a in ("-h", "--help", "help") for a in argv):
        print(
            usage("etsac.evaluate", SUMMARY, OPTIONS, PREFIXES)
            + f"\n  {GRID}.scenario.<field>=<v1,v2,...>  evaluate at every value (one or two keys: robustness.csv)"
        )
        return 0
    values, given, nested = parse(argv, CONFIG, OPTIONS, PREFIXES, verbatim=(GRID,))
    check_evaluation_arguments(values)
    if (problem := device_problem(values["device"])) is not None:
        raise UsageError(f"device={values['device']} cannot be used: {problem}.")
    torch.set_num_threads(values["threads"])
    fixed = {k: nested[k] for k in PREFIXES}  # the scenario.* / gain overrides a folder name's digest covers
    command = "python -m etsac.evaluate " + " ".join(argv)
    run = {k: values[k] for k in ("seed", "batch", "device", "safe_distance")}
    if nested[GRID]:
        clash = sorted(given & {"sweep", "layouts"})
        if clash:
            raise UsageError(
                f"{GRID}.{next(iter(nested[GRID]))}= evaluates one policy on random episodes and cannot be combined "
                f"with {' or '.join(c + '=' for c in clash)}."
            )
        if values["episodes"] < 1:
            raise UsageError(f"a grid needs episodes of at least 1, got {values['episodes']}.")
        plan = grid_plan(lambda o: _source(values, given, o, nested), nested[GRID], nested["scenario"])
        out = _out(values, plan.base, fixed, values["episodes"], None, plan.axes)
        arguments = {"given": {k: values[k] for k in sorted(given)}, **fixed, GRID: nested[GRID]}
        evaluate_grid(plan, out, values["episodes"], command=command, arguments=arguments, **run)
        return 0
    if values["baselines"] and not values["sweep"]:
        raise UsageError("baselines= puts baselines beside the runs of a sweep: give sweep=<dir> too.")
    if values["sweep"]:
        clash = sorted(given & {"run", "checkpoint", "policy", "model", "layouts", "scenario"})
        clash += sorted(k for k, v in nested.items() if v)
        if clash:
            raise UsageError(f"sweep= evaluates each run on its own scenario; drop {', '.join(clash)}.")
        keys = ("which", "episodes", "threads", "reevaluate", "unfinished")
        baselines = tuple(b.strip() for b in (values["baselines"] or "").split(",") if b.strip())
        command = "python -m etsac.evaluate " + " ".join(f"{k}={values[k]}" for k in sorted(given))
        out = writable_folder(Path(values["out"] or Path(values["sweep"]) / "aggregate"), bool(values["out"]))
        evaluate_sweep(
            Path(values["sweep"]),
            load_policy,
            out=out,
            baselines=baselines,
            command=command,
            **run,
            **{k: values[k] for k in keys},
        )
        return 0
    layouts_path, layouts = layout_source(values["layouts"]) if values["layouts"] else (None, None)
    episodes = values["episodes"] if (layouts_path is None or "episodes" in given) else 0
    if episodes < 0:
        raise UsageError(f"episodes must be non-negative, got {episodes}.")
    if episodes == 0 and layouts_path is None:
        raise UsageError("nothing to evaluate: episodes=0 and no layouts= file.")
    source = _source(values, given, nested["scenario"], nested)
    out = _out(values, source, fixed, episodes, layouts_path)
    per_layout = values["episodes_per_layout"]
    evaluate_policy(source, out, episodes, layouts_path, per_layout, command=command, layouts=layouts, **run)
    return 0


def _source(values: dict, given: set[str], scenario_overrides: dict, nested: dict):
    """The policy of the command line, with its ``apf.*`` / ``dwa.*`` / ``bug.*`` gain overrides."""
    planners = {k: nested[k] for k in ("dwa", "bug")}
    return policy_source(
        values, given, scenario_overrides, nested["apf"], values["device"], load=load_policy, planner_overrides=planners
    )


def _out(values: dict, source, fixed: dict, episodes: int, layouts_path: Path | None, grid: list | None = None) -> Path:
    """``out=`` as given, else the evaluation's own folder (``etsac.evaluation.output_folder.default_out``)."""
    if values["out"]:
        return writable_folder(Path(values["out"]))
    which, seed, disturbance, safe = (values.get(k) for k in ("which", "seed", "disturbance", "safe_distance"))
    return writable_folder(
        default_out(source, which, episodes, seed, layouts_path, fixed, grid, disturbance, safe), False
    )


if __name__ == "__main__":
    sys.exit(run_cli(main))
