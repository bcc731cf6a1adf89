"""Learning curves like the paper's Figs. 6, 9, 10 and 13, from runs' ``eval.csv`` files.

Top panel: the evaluation return (mean of the evaluation episodes) against the Algorithm-1 step
counter C, shaded between the minimum and the maximum episode return of each evaluation; a red
vertical line where learning starts, at the step train.log names (``etsac.plotting.run_log``; else
the first row with ``learning_started`` = 1), and a dashed grey one at each resume. Bottom panel:
the success rate of the evaluation episodes, with its n (config.yaml's ``eval_episodes``) and, for
one run's curve, each evaluation's 95% Wilson interval.

Several runs (e.g. seeds of one configuration) are drawn as one curve by default: at every step
that all runs evaluated, the line is the mean over runs of ``return_mean`` and the band spans the
minimum of ``return_min`` to the maximum of ``return_max`` over runs; the success band spans the
runs' minimum to maximum. ``separate=True`` draws one curve per run instead.

A curve is labelled by its runs' scenario, seed(s) and preset (their config.yaml, ``run_label``),
or by the directory name where a run has no config.yaml; the title names the scenario(s).
"""

from __future__ import annotations

import csv
from pathlib import Path

import numpy as np
import yaml
from matplotlib.figure import Figure

from etsac import run_directory as files
from etsac.evaluation.metrics import wilson_interval
from etsac.evaluation.report import EVAL_COLUMNS
from etsac.plotting.run_log import evaluation_episodes, learning_start_step, resume_steps


class CurveError(ValueError):
    """An eval.csv that cannot be plotted; the message names the file and the problem."""


def read_eval_csv(run_dir_or_file: str | Path) -> dict[str, np.ndarray]:
    """The columns of a run's eval.csv (a run directory or the file itself) as float arrays."""
    path = Path(run_dir_or_file)
    if path.is_dir():
        path = path / files.EVAL_CSV
    if not path.is_file():
        raise CurveError(f"'{path}' does not exist; give run directories that hold an eval.csv.")
    with open(path, newline="") as f:
        reader = csv.DictReader(f)
        missing = [
            c
            for c in ("step", "return_mean", "return_min", "return_max", "success_rate", "learning_started")
            if c not in (reader.fieldnames or [])
        ]
        if missing:
            raise CurveError(f"'{path}' lacks the column(s) {missing}.")
        rows = list(reader)
    if not rows:
        raise CurveError(f"'{path}' has no evaluation rows yet.")
    try:
        data = {c: np.array([float(r[c]) for r in rows]) for c in reader.fieldnames if c in EVAL_COLUMNS}
    except ValueError as err:
        raise CurveError(f"'{path}' holds a value that is not a number: {err}.") from None
    order = np.argsort(data["step"], kind="stable")
    return {k: v[order] for k, v in data.items()}


def run_config(run_dir_or_file: str | Path) -> dict:
    """A run's config.yaml (of the directory, or beside the file) as a dict; ``{}`` when there is none to read."""
    path = Path(run_dir_or_file)
    config = (path if path.is_dir() else path.parent) / files.CONFIG
    if not config.is_file():
        return {}
    try:
        loaded = yaml.safe_load(config.read_text())
    except yaml.YAMLError:
        return {}
    return loaded if isinstance(loaded, dict) else {}


def run_scenario(run_dir_or_file: str | Path) -> str | None:
    """The scenario name in a run's config.yaml (``None`` when there is none to read)."""
    scenario = run_config(run_dir_or_file).get("scenario") or {}
    return scenario.get("name") if isinstance(scenario, dict) else None


def _folder_name(run_dir_or_file: str | Path) -> str:
    path = Path(run_dir_or_file)
    path = path if path.is_dir() else path.parent
    return path.name or path.resolve().name or str(run_dir_or_file)


def run_label(run_dirs: list[str | Path]) -> str:
    """A legend label for the curve of ``run_dirs`` (one run, or the seeds of one configuration).

    From the runs' config.yaml: the scenario, the seed (``seeds 0, 1, 2`` for several) and the
    preset, each where every run states it and, but for the seed, all agree, e.g.
    ``static2d, seed 0, preset=safe``; the directory name (``<n> runs`` for several) where none is stated.
    """
    configs = [run_config(d) for d in run_dirs]
    scenarios = {run_scenario(d) for d in run_dirs}
    presets = {c.get("preset") for c in configs}
    seeds = [c.get("seed") for c in configs]
    parts = []
    if len(scenarios) == 1 and None not in scenarios:
        parts.append(str(next(iter(scenarios))))
    if None not in seeds:
        parts.append(f"seed {seeds[0]}" if len(seeds) == 1 else "seeds " + ", ".join(str(s) for s in sorted(seeds)))
    if len(presets) == 1 and None not in presets:
        parts.append(f"preset={next(iter(presets))}")
    if parts:
        return ", ".join(parts)
    return _folder_name(run_dirs[0]) if len(run_dirs) == 1 else f"{len(run_dirs)} runs"


def learning_start(data: dict[str, np.ndarray]) -> float | None:
    """The step of the first evaluation row with learning_started = 1 (``None`` if none)."""
    started = np.nonzero(data["learning_started"] > 0.5)[0]
    return float(data["step"][started[0]]) if started.size else None


def aggregate(runs: list[dict[str, np.ndarray]]) -> dict[str, np.ndarray]:
    """Across runs, at the steps every run evaluated (see module docstring)."""
    common = runs[0]["step"]
    for r in runs[1:]:
        common = np.intersect1d(common, r["step"])
    if common.size == 0:
        raise CurveError("the runs share no evaluation step; plot them with --separate.")

    def at(r, column):
        return r[column][np.searchsorted(r["step"], common)]

    stack = {c: np.stack([at(r, c) for r in runs]) for c in ("return_mean", "return_min", "return_max", "success_rate")}
    return {
        "step": common,
        "return_mean": stack["return_mean"].mean(0),
        "return_low": stack["return_min"].min(0),
        "return_high": stack["return_max"].max(0),
        "success_mean": stack["success_rate"].mean(0),
        "success_low": stack["success_rate"].min(0),
        "success_high": stack["success_rate"].max(0),
    }


def _single(r: dict[str, np.ndarray]) -> dict[str, np.ndarray]:
    return {
        "step": r["step"],
        "return_mean": r["return_mean"],
        "return_low": r["return_min"],
        "return_high": r["return_max"],
        "success_mean": r["success_rate"],
        "success_low": r["success_rate"],
        "success_high": r["success_rate"],
    }


def learning_curves_figure(
    run_dirs: list[str | Path], labels: list[str] | None = None, separate: bool = False, title: str | None = None
) -> Figure:
    """The figure for one or several runs (module docstring); returns a matplotlib ``Figure``."""
    if not run_dirs:
        raise CurveError("give at least one run directory.")
    expected = len(run_dirs) if separate else 1
    if labels is not None and len(labels) != expected:
        what = "one per run with --separate" if separate else "one for the curve across runs (or --separate)"
        raise CurveError(f"labels has {len(labels)} names for {expected} curve(s): give {what}.")
    scenarios = {str(d): run_scenario(d) for d in run_dirs}
    named = sorted({name for name in scenarios.values() if name is not None})
    if not separate and len(named) > 1:
        raise CurveError(
            f"the runs are of different scenarios ({', '.join(named)}); one curve averages one "
            "scenario's seeds: plot each scenario on its own or pass --separate."
        )
    runs = [read_eval_csv(d) for d in run_dirs]
    if labels is None:
        labels = [run_label([d]) for d in run_dirs] if separate else [run_label(run_dirs)]
        if len(set(labels)) < len(labels):  # runs the config does not tell apart: add their folder names
            labels = [f"{label} ({_folder_name(d)})" for label, d in zip(labels, run_dirs)]
    curves = (
        [(_single(r), name) for r, name in zip(runs, labels)]
        if separate
        else [(aggregate(runs) if len(runs) > 1 else _single(runs[0]), labels[0])]
    )
    fig = Figure(figsize=(7.0, 6.0), layout="constrained")
    ax_return, ax_success = fig.subplots(2, 1, sharex=True, height_ratios=(2, 1))
    for i, (c, name) in enumerate(curves):
        color = f"C{i}"
        ax_return.plot(c["step"], c["return_mean"], color=color, lw=1.5, label=f"{name}: mean return")
        ax_return.fill_between(
            c["step"],
            c["return_low"],
            c["return_high"],
            color=color,
            alpha=0.25,
            lw=0,
            label="min-max of the evaluation episodes" + ("" if separate or len(runs) == 1 else " and runs"),
        )
        ax_success.plot(c["step"], c["success_mean"], color=color, lw=1.5, label=name)
        if not np.array_equal(c["success_low"], c["success_high"]):
            ax_success.fill_between(c["step"], c["success_low"], c["success_high"], color=color, alpha=0.25, lw=0)
    counts = {evaluation_episodes(d) for d in run_dirs}
    n = next(iter(counts)) if len(counts) == 1 else None  # episodes of every evaluation, when the runs agree
    if n is not None and (separate or len(runs) == 1):  # each evaluation's 95% Wilson interval
        for i, (c, _) in enumerate(curves):
            band = np.array([wilson_interval(round(rate * n), n) for rate in c["success_mean"]]).reshape(-1, 2)
            label = "95% Wilson interval" if i == 0 else None
            ax_success.fill_between(c["step"], band[:, 0], band[:, 1], color=f"C{i}", alpha=0.2, lw=0, label=label)
    elif len(runs) > 1 and not separate:
        ax_success.fill_between([], [], [], color="C0", alpha=0.25, lw=0, label="min-max over runs")
    logged = [learning_start_step(d) for d in run_dirs]  # the step train.log names, else eval.csv's first row
    found = [step if step is not None else learning_start(r) for step, r in zip(logged, runs)]
    for start in sorted({step for step in found if step is not None}):
        for ax in (ax_return, ax_success):
            label = f"learning starts (C = {start:,})" if ax is ax_return else None
            ax.axvline(start, color="red", lw=1.2, label=label)
    resumes = sorted({step for d in run_dirs for step in resume_steps(d)})
    for j, step in enumerate(resumes):
        for ax in (ax_return, ax_success):
            label = "resumed" if (j == 0 and ax is ax_return) else None
            ax.axvline(step, color="0.35", lw=1.0, ls="--", label=label)
    ax_return.set_ylabel("evaluation return")
    ax_return.legend(loc="best", fontsize=8)
    ax_return.grid(alpha=0.3)
    ax_success.set_ylabel("success rate" + (f"\n(n = {n} episodes each)" if n else ""))
    ax_success.set_ylim(-0.03, 1.03)
    ax_success.set_xlabel("step C (vehicle-steps)")
    ax_success.grid(alpha=0.3)
    if (separate and len(curves) > 1) or ax_success.get_legend_handles_labels()[0]:
        ax_success.legend(loc="upper left", fontsize=8)
    ax_return.set_title(
        title or (f"{', '.join(named)}: evaluation" if named else "Evaluation") + " return during training"
    )
    return fig
