"""``python -m etsac.plot``: learning curves, trajectory and robustness figures (docs/evaluation.md).

Examples::

    python -m etsac.plot curves outputs/run_a outputs/run_b out=curves.png [separate=true]
    python -m etsac.plot trajectory run=outputs/run_a out=traj.png gif=traj.gif
    python -m etsac.plot trajectory policy=apf scenario=dynamic2d seed=3 out=apf.png
    python -m etsac.plot trajectory checkpoint=best.pt layouts=suite.yaml layout=crossing out=c.png
    python -m etsac.plot robustness eval_a/robustness.csv eval_b labels=sac,apf metric=success_rate out=r.png

``curves`` reads each run's eval.csv. ``trajectory`` runs one episode of the policy (the first
episode of evaluation seed ``seed``, the same episode as ``seed-<seed>`` in
``etsac.evaluate``'s episodes.csv, or a layout of a suite) and draws it; ``gif=`` also writes an
animation. ``robustness`` draws a metric of ``etsac.evaluate``'s robustness.csv files against the
grid value. Arguments are key=value pairs or ``--key value``; user errors exit with status 2.
"""

from __future__ import annotations

import sys
from pathlib import Path

import torch

from etsac import run_directory as files
from etsac.atomic import atomic_savefig, output_problem
from etsac.checkpoint import device_problem
from etsac.command_line import Option, UsageError, parse, run_cli, usage
from etsac.evaluation.argument_rules import check_count, check_seed
from etsac.evaluation.rollout import evaluation_env, rollout
from etsac.evaluation.sources import POLICY_OPTIONS, layout_source, policy_source
from etsac.plotting import CurveError, learning_curves_figure, save_episode_gif, trajectory_figure
from etsac.plotting.curves import run_config
from etsac.plotting.figure_limits import dpi_problem, format_problem
from etsac.plotting.robustness import RobustnessError, read_robustness_csv, robustness_figure
from etsac.plotting.training import training_signals_figure
from etsac.policy import load_policy
from etsac.sim import Outcome, scenario_config

CURVE_OPTIONS = [
    Option(
        "out", str, None, "PNG (or PDF/SVG) file (default: <run>/figures/learning_curves.png, else outputs/figures/)"
    ),
    Option("separate", bool, False, "one curve per run instead of one across runs"),
    Option("labels", str, None, "comma-separated legend labels, one per run"),
    Option("title", str, None, "figure title"),
    Option("dpi", int, 150, "resolution"),
]
TRAINING_OPTIONS = [
    Option(
        "out", str, None, "PNG (or PDF/SVG) file (default: <run>/figures/training_signals.png, else outputs/figures/)"
    ),
    Option("labels", str, None, "comma-separated legend labels, one per run"),
    Option("title", str, None, "figure title"),
    Option("dpi", int, 150, "resolution"),
]
ROBUSTNESS_OPTIONS = [
    Option("out", str, None, "PNG (or PDF/SVG) file to write (default: outputs/figures/robustness.png)"),
    Option("labels", str, None, "comma-separated legend labels, one per file"),
    Option("metric", str, "success_rate", "the column drawn (with its _ci_low/_ci_high band)"),
    Option("title", str, None, "figure title"),
    Option("dpi", int, 150, "resolution"),
]
TRAJECTORY_OPTIONS = POLICY_OPTIONS + [
    Option("seed", int, 0, "evaluation seed of the random episode"),
    Option("layouts", str, None, "layout-suite YAML file or suite:<scenario>; draws one of its layouts"),
    Option("layout", str, None, "name of the layout in the suite (default: the first)"),
    Option("out", str, None, "figure file (default: <run dir>/figures/trajectory.png, else outputs/figures/)"),
    Option("gif", str, None, "also write an animated GIF here"),
    Option("frames", int, 40, "frames of the GIF"),
    Option("markers", int, 6, "points along the path where the detection/unsafe circles are drawn"),
    Option("device", str, "cpu", "torch device"),
    Option("dpi", int, 130, "resolution"),
]
SUMMARY = (
    "Figures: 'curves <run dir>...' (learning curves), 'training <run dir>...' (train.csv), 'trajectory ...' "
    "(one episode) or 'robustness <robustness.csv>...' (a metric against a grid value)."
)


def save_figure(fig, path: str | Path, dpi: int) -> Path:
    """Save a figure atomically (``etsac.atomic.atomic_savefig``)."""
    return atomic_savefig(fig, path, dpi=dpi)


FIGURES = Path("outputs") / files.FIGURES  # figures of no single run: below the current directory, git-ignored


def default_figure(values: dict, name: str, run: str | None) -> None:
    """Fill in ``out=`` when it is not given: ``<run>/figures/<name>`` for a figure of one run, else
    ``outputs/figures/<name>`` (never the current directory itself)."""
    if values["out"] is None:
        values["out"] = str((Path(run) / files.FIGURES if run else FIGURES) / name)


def check_outputs(values: dict, keys: tuple[str, ...] = ("out",)) -> None:
    """Refuse, before any work, an ``out=`` (and ``gif=``) that cannot be written or drawn, and a ``dpi=`` that
    does not fit (``etsac.plotting.figure_limits``)."""
    for key in keys:
        if values.get(key) is None:
            continue
        problem = output_problem(values[key])
        if problem is not None:
            raise UsageError(f"{key}={values[key]} cannot be written: {problem}; give another {key}=<file>.")
    problem = format_problem(values["out"]) or dpi_problem(values["dpi"])
    if problem is not None:
        raise UsageError(problem)


def _runs_and_labels(values: dict, command: str) -> tuple[list[str], list[str] | None]:
    """The run directories of ``curves`` / ``training`` (each must exist; a study's are its learners) and
    the ``labels=`` list."""
    runs = []
    for run in values["runs"]:  # a study directory stands for its learners
        learners = files.study_learners(run)
        if learners == []:
            raise UsageError(f"study directory '{run}' has no learner folder yet (study.yaml lists them).")
        runs += [str(p) for p in learners] if learners else [run]
    if not runs:
        raise UsageError(
            f"{command} needs at least one run directory: python -m etsac.plot {command} <run dir> ... --out fig.png"
        )
    for run in runs:
        if not Path(run).is_dir():
            raise UsageError(f"run directory '{run}' does not exist.")
    return runs, values["labels"].split(",") if values["labels"] else None


def _draw(make_figure, values: dict) -> int:
    try:
        fig = make_figure()
    except (CurveError, RobustnessError) as err:
        raise UsageError(str(err)) from None
    print(f"wrote {save_figure(fig, values['out'], values['dpi'])}")
    return 0


def curves(argv: list[str]) -> int:
    values, _, _ = parse(argv, "plot_curves", CURVE_OPTIONS, positional="runs")
    default_figure(values, "learning_curves.png", values["runs"][0] if len(values["runs"]) == 1 else None)
    check_outputs(values)
    runs, labels = _runs_and_labels(values, "curves")
    return _draw(lambda: learning_curves_figure(runs, labels, values["separate"], values["title"]), values)


def training(argv: list[str]) -> int:
    values, _, _ = parse(argv, "plot_training", TRAINING_OPTIONS, positional="runs")
    default_figure(values, "training_signals.png", values["runs"][0] if len(values["runs"]) == 1 else None)
    check_outputs(values)
    runs, labels = _runs_and_labels(values, "training")
    return _draw(lambda: training_signals_figure(runs, labels, values["title"]), values)


def robustness(argv: list[str]) -> int:
    values, _, _ = parse(argv, "plot_robustness", ROBUSTNESS_OPTIONS, positional="files")
    default_figure(values, "robustness.png", None)
    check_outputs(values)
    if not values["files"]:
        raise UsageError(
            "robustness needs at least one robustness.csv (or its folder): "
            "python -m etsac.plot robustness <file> ... --out fig.png"
        )
    labels = values["labels"].split(",") if values["labels"] else None

    def figure():
        tables = [read_robustness_csv(f) for f in values["files"]]
        return robustness_figure(tables, labels, values["metric"], values["title"])

    return _draw(figure, values)


def policy_name(source, apf_overrides: dict | None = None) -> str:
    """The policy as a figure title names it: ``SAC 2026-01-01/12-00-00 latest.pt (seed 0, preset=paper)``
    (the run directory's last two path parts, the checkpoint file, the run's seed and preset), ``SAC
    <folder>/<file>.pt`` for a checkpoint outside a run, ``APF`` (with its changed gains), ``random
    policy``, ``SB3 SAC <model file>``, or the planner's name (DWA, Bug2, oracle)."""
    if source.kind == "sac":
        checkpoint = Path(source.checkpoint)
        if source.run_dir is None:
            return "SAC " + "/".join(checkpoint.resolve().parts[-2:])
        run = Path(source.run_dir)
        name = f"SAC {'/'.join((run if run.name else run.resolve()).parts[-2:])} {checkpoint.name}"
        config = run_config(run)
        extra = [f"seed {config['seed']}"] if "seed" in config else []
        extra += [f"preset={config['preset']}"] if "preset" in config else []
        return name + (f" ({', '.join(extra)})" if extra else "")
    if source.kind == "apf":
        gains = ", ".join(f"{k}={v}" for k, v in sorted((apf_overrides or {}).items()))
        return "APF" + (f" ({gains})" if gains else "")
    if source.kind == "sb3":
        return f"SB3 SAC {Path(source.details['model']).name}"
    if source.kind in PLANNER_NAMES:
        return PLANNER_NAMES[source.kind]
    return "random policy"


PLANNER_NAMES = {"dwa": "DWA", "bug": "Bug2", "oracle": "oracle (true map)"}


def trajectory(argv: list[str]) -> int:
    values, given, nested = parse(argv, "plot_trajectory", TRAJECTORY_OPTIONS, ("scenario", "apf"))
    default_figure(values, "trajectory.png", values["run"])
    check_outputs(values, ("out", "gif"))
    check_seed(values["seed"]), check_count(values["markers"], "markers"), check_count(values["frames"], "frames", 2)
    problem = device_problem(values["device"])
    if problem is not None:
        raise UsageError(f"device={values['device']} cannot be used: {problem}.")
    torch.set_num_threads(1)
    source = policy_source(
        values, given, nested["scenario"], nested["apf"], device=values["device"], sweep_key=False, load=load_policy
    )
    scenario = source.scenario
    poses = scenario.max_steps + 1  # an episode has at most this many poses to mark or to animate
    for name in ("markers", "frames"):
        if values[name] > poses:
            raise UsageError(
                f"{name}={values[name]} is more than the {poses} poses of a {scenario.name} episode "
                f"(max_steps {scenario.max_steps} + 1); give at most {name}={poses}."
            )
    layouts = None
    if values["layouts"]:
        suite = layout_source(values["layouts"])[1]
        named = [entry for entry in suite if entry.name == values["layout"]]
        chosen = suite[0] if values["layout"] is None else (named[0] if named else None)
        if chosen is None:
            raise UsageError(
                f"layout '{values['layout']}' is not in '{values['layouts']}' "
                f"({', '.join(entry.name for entry in suite)})."
            )
        if len(chosen.obstacles) > scenario.obstacle_slots:
            scenario = scenario_config(scenario, max_obstacles=len(chosen.obstacles))
        if (chosen.step_limit or 0) > scenario.max_steps:  # the benchmark's own step limit
            scenario = scenario_config(scenario, max_steps=chosen.step_limit)
        layouts = [chosen]
    elif values["layout"] is not None:
        raise UsageError("layout= names a layout of a layouts= file; give layouts=<file> too.")
    env = evaluation_env(scenario, 1, seed=values["seed"], device=values["device"])
    names = None if layouts else [f"seed-{values['seed']}"]
    episodes = rollout(env, source.factory(env), layouts, record_obstacles=True, names=names)
    name = policy_name(source, nested["apf"])
    fig = trajectory_figure(episodes, scenario, 0, markers=values["markers"], policy=name)
    written = [save_figure(fig, values["out"], values["dpi"])]
    if values["gif"]:
        written.append(save_episode_gif(episodes, scenario, values["gif"], 0, frames=values["frames"], policy=name))
    outcome = episodes.outcome[0]
    print(
        f"{source.label} on {scenario.name} / {episodes.names[0]}: {Outcome(int(outcome)).name} after "
        f"{int(episodes.length[0])} steps; wrote {', '.join(str(p) for p in written)}"
    )
    return 0


def main(argv: list[str]) -> int:
    if not argv or argv[0] in ("-h", "--help", "help"):
        print(
            SUMMARY
            + "\n\n"
            + usage("etsac.plot curves <run dir> ...", "Learning curves.", CURVE_OPTIONS)
            + "\n\n"
            + usage(
                "etsac.plot training <run dir> ...",
                "Training episodes, alpha, entropy, Q (train.csv).",
                TRAINING_OPTIONS,
            )
            + "\n\n"
            + usage("etsac.plot trajectory", "One episode.", TRAJECTORY_OPTIONS, ("scenario", "apf"))
            + "\n\n"
            + usage(
                "etsac.plot robustness <robustness.csv or folder> ...",
                "A metric against the grid value.",
                ROBUSTNESS_OPTIONS,
            )
        )
        return 0 if argv else 2
    command, rest = argv[0], argv[1:]
    if command == "curves":
        return curves(rest)
    if command == "trajectory":
        return trajectory(rest)
    if command == "training":
        return training(rest)
    if command == "robustness":
        return robustness(rest)
    raise UsageError(f"unknown figure '{command}'; use 'curves', 'training', 'trajectory' or 'robustness'.")


if __name__ == "__main__":
    sys.exit(run_cli(main))
