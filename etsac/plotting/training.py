"""What the learner did between evaluations: a run's ``train.csv`` (one row per log interval).

Four panels against the step counter C, one line per run, a red line where learning starts (the
step train.log names, as on the learning curves; ``etsac.plotting.run_log``), a dashed grey one at
each resume:
the outcomes of the training episodes that ended in each interval (success, timeout, and
collision or leaving the area, as shares), the temperature alpha (log scale), the policy's
entropy -log pi with the target H0 when the run's config.yaml gives it, and the critics' mean
Q(s, a). These are the signals that tell hovering (timeouts, Q falling with the -1 of the step
limit) from reaching the target (successes, Q rising) in docs/results.md.
"""

from __future__ import annotations

import csv
import math
from pathlib import Path

import numpy as np
import yaml
from matplotlib.figure import Figure

from etsac import run_directory as files
from etsac.plotting.curves import CurveError
from etsac.plotting.run_log import learning_start_step, resume_steps

COLUMNS = (
    "step",
    "train/learning_started",
    "env/success_rate",
    "env/timeout_rate",
    "env/collision_rate",
    "env/out_of_area_rate",
    "sac/alpha",
    "sac/entropy",
    "sac/q1",
)


def read_train_csv(run_dir: str | Path) -> dict[str, np.ndarray]:
    """The columns of ``COLUMNS`` of a run's train.csv as float arrays (empty cells are nan)."""
    path = Path(run_dir) / files.TRAIN_CSV
    if not path.is_file():
        raise CurveError(f"'{path}' does not exist; give run directories that hold a train.csv.")
    with open(path, newline="") as f:
        reader = csv.DictReader(f)
        missing = [c for c in COLUMNS if c not in (reader.fieldnames or [])]
        if missing:
            raise CurveError(f"'{path}' lacks the column(s) {missing}.")
        rows = list(reader)
    if not rows:
        raise CurveError(f"'{path}' has no rows yet.")
    return {c: np.array([float(r[c]) if r[c] != "" else math.nan for r in rows]) for c in COLUMNS}


def _target_entropy(run_dir: str | Path) -> float | None:
    path = Path(run_dir) / files.CONFIG
    if not path.is_file():
        return None
    value = (yaml.safe_load(path.read_text()) or {}).get("agent", {}).get("target_entropy")
    return float(value) if value is not None else None


def training_signals_figure(
    run_dirs: list[str | Path], labels: list[str] | None = None, title: str | None = None
) -> Figure:
    """The four panels (module docstring) for one or several runs."""
    if not run_dirs:
        raise CurveError("give at least one run directory.")
    if labels is not None and len(labels) != len(run_dirs):
        raise CurveError(f"labels has {len(labels)} names for {len(run_dirs)} runs.")
    runs = [read_train_csv(d) for d in run_dirs]
    names = labels or [Path(d).name or str(d) for d in run_dirs]
    fig = Figure(figsize=(8.0, 8.5), layout="constrained")
    ax_outcome, ax_alpha, ax_entropy, ax_q = fig.subplots(4, 1, sharex=True)
    for i, (r, name) in enumerate(zip(runs, names)):
        color = f"C{i}"
        failure = np.nan_to_num(r["env/collision_rate"]) + np.nan_to_num(r["env/out_of_area_rate"])
        ax_outcome.plot(r["step"], r["env/success_rate"], color=color, lw=1.6, label=f"{name}: success")
        ax_outcome.plot(r["step"], r["env/timeout_rate"], color=color, lw=1.0, ls="--", label=f"{name}: timeout")
        ax_outcome.plot(r["step"], failure, color=color, lw=0.8, ls=":", label=f"{name}: collision or out of area")
        ax_alpha.plot(r["step"], r["sac/alpha"], color=color, lw=1.2)
        ax_entropy.plot(r["step"], r["sac/entropy"], color=color, lw=1.2)
        ax_q.plot(r["step"], r["sac/q1"], color=color, lw=1.2, label=name)
        started = np.nonzero(r["train/learning_started"] > 0.5)[0]
        start = learning_start_step(run_dirs[i])  # the step train.log names, as the learning curves' line
        if start is None and started.size:
            start = r["step"][started[0]]
        for ax in (ax_outcome, ax_alpha, ax_entropy, ax_q):
            if start is not None:
                ax.axvline(start, color="red", lw=1.0)
            for step in resume_steps(run_dirs[i]):
                ax.axvline(step, color="0.35", lw=0.8, ls="--")
    targets = {t for t in (_target_entropy(d) for d in run_dirs) if t is not None}
    for t in targets:
        ax_entropy.axhline(t, color="0.3", lw=0.8, ls="--", label=f"target entropy H0 = {t:g}")
    ax_outcome.set_ylabel("training episodes")
    ax_outcome.set_ylim(-0.03, 1.03)
    ax_outcome.legend(fontsize=7, loc="best", ncol=1 if len(runs) == 1 else 2)
    ax_alpha.set_ylabel("temperature alpha")
    if np.isfinite(np.concatenate([r["sac/alpha"] for r in runs])).any():
        ax_alpha.set_yscale("log")
    ax_entropy.set_ylabel("entropy -log pi")
    if targets:
        ax_entropy.legend(fontsize=7, loc="best")
    ax_q.set_ylabel("mean Q(s, a)")
    ax_q.set_xlabel("step C (vehicle-steps); red: learning starts, dashed grey: resumed")
    if len(runs) > 1:
        ax_q.legend(fontsize=7, loc="best")
    for ax in (ax_outcome, ax_alpha, ax_entropy, ax_q):
        ax.grid(alpha=0.3)
    ax_outcome.set_title(title or "Training episodes and the learner's signals (train.csv)")
    return fig
