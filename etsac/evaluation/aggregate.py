"""Aggregate a sweep: every run of a Hydra multirun, evaluated on held-out episodes, across seeds.

``python -m etsac.evaluate sweep=<multirun dir>`` (docs/evaluation.md) finds every training run
below the directory, evaluates each run's checkpoint on the same held-out episodes (or reuses an
earlier evaluation of the same size), groups the runs that differ only in their seed, and writes
per group the mean, minimum and maximum across seeds of every headline metric and, with the
optional ``rliable`` package (``pip install 'etsac[stats]'``), the interquartile mean with a
stratified-bootstrap 95% interval; beside a share, the counts it rests on summed over the seeds
(``COUNTS``: successes of episodes, safe successes of successes, ...). Files: ``aggregate.csv``
(fractions), ``aggregate.md`` (percentages with their counts), ``aggregate.json`` (fractions and
counts) and ``aggregate.png`` in the output folder.

A *run* is a folder with ``config.yaml`` and ``checkpoints/`` (``etsac.run_directory.is_run``);
its group is its scenario and those of its Hydra overrides (``.hydra/overrides.yaml``) that not
every run shares, without ``seed=...``, so ``-m scenario=static2d,dynamic2d seed=0,1,2`` gives two
groups of three seeds.
"""

from __future__ import annotations

import contextlib
import csv
import io
import json
import math
import os
import sys
from dataclasses import dataclass, field
from pathlib import Path

import yaml

from etsac import run_directory as files
from etsac.atomic import atomic_savefig

# Headline metrics: (summary.json key, label, scale for display). Rates are shown in percent.
METRICS = (
    ("success_rate", "success", 100.0),
    ("collision_rate", "collision", 100.0),
    ("out_of_area_rate", "out of area", 100.0),
    ("timeout_rate", "timeout", 100.0),
    ("safe_share_of_successes", "safe successes (share of successes)", 100.0),
    ("unsafe_step_fraction_mean", "steps in unsafe area", 100.0),
    ("path_ratio_mean", "path ratio (successes)", 1.0),
    ("return_mean", "return", 1.0),
)
CURVE_METRICS = (("return_at_start", "return at C = 0"), ("return_last_eval", "last in-training evaluation"))
# The counts a share rests on: metric -> (summary.json key of the hits, of the trials); summed over a group's runs.
COUNTS = {
    "success_rate": ("success_count", "episodes"),
    "collision_rate": ("collision_count", "episodes"),
    "out_of_area_rate": ("out_of_area_count", "episodes"),
    "timeout_rate": ("timeout_count", "episodes"),
    "safe_share_of_successes": ("safe_success_count", "success_count"),
}


@dataclass
class RunRecord:
    """One training run of a sweep: where it is, its group, its seed and its metrics."""

    path: Path
    group: str
    scenario: str
    seed: int
    metrics: dict = field(default_factory=dict)


def find_runs(sweep_dir: Path) -> list[Path]:
    """Every run directory below ``sweep_dir`` (itself included; ``etsac.run_directory.is_run``), sorted.

    Symbolic links to folders are followed, so a folder of links gathers the runs of several sweeps
    (each run is listed under its path through the link); a run's own evaluations are not searched.
    A study directory is not a run (``etsac.run_directory.study_learners``): its learners, below it, are.
    """
    sweep_dir = Path(sweep_dir)
    found = []
    for folder, subfolders, _ in os.walk(sweep_dir, followlinks=True):
        if files.is_study(folder):  # a study: its learners are the runs, below it
            continue
        if files.is_run(folder):
            found.append(Path(folder))
            subfolders[:] = [d for d in subfolders if d not in (files.CHECKPOINTS, files.EVALUATION, files.TENSORBOARD)]
    return sorted(set(found), key=lambda p: [int(s) if s.isdigit() else s for s in p.relative_to(sweep_dir).parts])


def run_overrides(run_dir: Path, config: dict) -> tuple[list[str], int]:
    """(Hydra overrides without ``seed=`` and ``hydra.*``, seed) of a run; ``scenario=<name>`` comes first."""
    overrides_file = run_dir / files.HYDRA / files.OVERRIDES
    overrides = (yaml.safe_load(overrides_file.read_text()) if overrides_file.is_file() else None) or []
    kept = [o for o in overrides if not o.lstrip("+~").startswith(("seed=", "hydra."))]
    kept = [o for o in kept if not o.startswith("scenario=")]
    return [f"scenario={config['scenario']['name']}"] + kept, int(config.get("seed", 0))


def group_labels(overrides: list[list[str]]) -> list[str]:
    """A label per run: its scenario and the overrides that not every run of the sweep shares.

    Runs with the same label differ only in their seed and form one group.
    """
    common = set.intersection(*(set(o[1:]) for o in overrides)) if overrides else set()
    return [" ".join([o[0]] + [x for x in o[1:] if x not in common]) for o in overrides]


def curve_metrics(run_dir: Path) -> dict:
    """The first and the last in-training evaluation return of ``eval.csv`` (nan when absent)."""
    path = run_dir / files.EVAL_CSV
    if not path.is_file():
        return {"return_at_start": math.nan, "return_last_eval": math.nan}
    with path.open(newline="") as f:
        rows = list(csv.DictReader(f))
    if not rows:
        return {"return_at_start": math.nan, "return_last_eval": math.nan}
    return {"return_at_start": float(rows[0]["return_mean"]), "return_last_eval": float(rows[-1]["return_mean"])}


def across_seeds(values: list[float]) -> dict:
    """Mean, min, max and count of the finite values (nan when there is none)."""
    finite = [v for v in values if v is not None and math.isfinite(v)]
    if not finite:
        return {"mean": math.nan, "min": math.nan, "max": math.nan, "n": 0}
    return {"mean": sum(finite) / len(finite), "min": min(finite), "max": max(finite), "n": len(finite)}


def iqm_intervals(groups: dict[str, list[float]], reps: int = 2000, seed: int = 0) -> dict[str, dict] | None:
    """rliable's interquartile mean and stratified-bootstrap 95% interval per group, or None without rliable.

    Groups of fewer than three runs get nan (no interval is drawn or printed for them).

    Args:
        groups: group label -> one value per run (seed); each group is one "task" of rliable.
    """
    try:
        import numpy as np

        rly, rly_metrics = _import_rliable()
    except ImportError:
        return None
    out = {}
    for label, values in groups.items():
        finite = [v for v in values if v is not None and math.isfinite(v)]
        if len(finite) < 3:  # an interquartile mean of fewer than three runs says nothing the mean does not
            out[label] = {"iqm": math.nan, "low": math.nan, "high": math.nan}
            continue
        scores = {label: np.asarray(finite, dtype=float)[:, None]}  # (runs, 1 task)
        np.random.seed(seed)  # rliable draws with numpy's global generator
        point, interval = rly.get_interval_estimates(
            scores, lambda x: np.array([rly_metrics.aggregate_iqm(x)]), reps=reps
        )
        out[label] = {
            "iqm": float(point[label][0]),
            "low": float(interval[label][0, 0]),
            "high": float(interval[label][1, 0]),
        }
    return out


def _import_rliable():
    """rliable's ``library`` and ``metrics``, imported with ``sys.stderr`` the process's own.

    rliable imports ``absl.logging``, whose handler keeps the ``sys.stderr`` of that moment and closes
    it at the next ``logging.shutdown`` (as Hydra's ``dictConfig`` calls) unless it is the
    ``sys.stderr`` of then: imported under a redirection (a test's capture, ``redirect_stderr``), a
    later run in the same process would close the redirection's file."""
    with contextlib.redirect_stderr(sys.__stderr__ or sys.stderr):
        from rliable import library, metrics
    return library, metrics


def pooled_counts(runs: list[RunRecord], key: str) -> dict:
    """``{"count": k, "of": n}``: the hits and trials behind the share ``key`` (``COUNTS``), summed over
    the runs, e.g. 35 safe successes of 36 successes; ``{}`` when a run's summary lacks them."""
    if key not in COUNTS:
        return {}
    hits, trials = COUNTS[key]
    try:
        return {"count": sum(int(r.metrics[hits]) for r in runs), "of": sum(int(r.metrics[trials]) for r in runs)}
    except (KeyError, TypeError, ValueError):  # an older summary.json, or a count that is not a number
        return {}


def aggregate(records: list[RunRecord], reps: int = 2000) -> list[dict]:
    """One row per group: for each metric the across-seed mean/min/max (and rliable's IQM interval);
    for a share, also the counts it rests on summed over the group's runs (``pooled_counts``)."""
    by_group: dict[str, list[RunRecord]] = {}
    for r in records:
        by_group.setdefault(r.group, []).append(r)
    rows = []
    keys = [m[0] for m in METRICS] + [c[0] for c in CURVE_METRICS]
    intervals = {
        key: iqm_intervals({g: [r.metrics.get(key, math.nan) for r in rs] for g, rs in by_group.items()}, reps)
        for key in keys
    }
    for group, runs in by_group.items():
        row = {
            "group": group,
            "scenario": runs[0].scenario,
            "seeds": sorted(r.seed for r in runs),
            "runs": [str(r.path) for r in runs],
        }
        for key in keys:
            row[key] = across_seeds([r.metrics.get(key, math.nan) for r in runs]) | pooled_counts(runs, key)
            if intervals[key] is not None:
                row[key].update(intervals[key][group])
        rows.append(row)
    return rows


def _fmt(stat: dict, scale: float) -> str:
    """One cell: ``mean [min, max]`` across seeds, then ``(k/n)`` where ``stat`` holds counts and
    ``; IQM x [low, high]`` where rliable ran; a share (``scale`` 100) is in percent with its sign,
    e.g. ``97.2% [94.4%, 100.0%] (35/36)``."""
    if not stat or not math.isfinite(stat.get("mean", math.nan)):
        if "of" in stat:  # no value to average, e.g. a safe share of runs without a success
            return f"- ({stat['count']}/{stat['of']})"
        return "-"
    digits, unit = (1, "%") if scale == 100.0 else (2, "")

    def num(value: float) -> str:
        return f"{scale * value:.{digits}f}{unit}"

    text = f"{num(stat['mean'])} [{num(stat['min'])}, {num(stat['max'])}]"
    if "of" in stat:
        text += f" ({stat['count']}/{stat['of']})"
    if "iqm" in stat and math.isfinite(stat["iqm"]):
        text += f"; IQM {num(stat['iqm'])} [{num(stat['low'])}, {num(stat['high'])}]"
    return text


TABLE_NOTE = (
    "Mean [min, max] across seeds; a share in percent is followed by its counts summed over the seeds "
    "(k/n: successes of episodes, safe successes of successes, ...)."
)


def markdown_table(rows: list[dict]) -> str:
    """The per-group table: mean [min, max] across seeds, the counts (k/n) a share rests on summed
    over the seeds, then the IQM [95% interval] where rliable ran; ``TABLE_NOTE`` below it."""
    header = ["group", "seeds"] + [label for _, label, _ in METRICS] + [label for _, label in CURVE_METRICS]
    lines = ["| " + " | ".join(header) + " |", "|" + "---|" * len(header)]
    for row in rows:
        cells = [row["group"], ",".join(str(s) for s in row["seeds"])]
        cells += [_fmt(row[key], scale) for key, _, scale in METRICS]
        cells += [_fmt(row[key], 1.0) for key, _ in CURVE_METRICS]
        lines.append("| " + " | ".join(cells) + " |")
    return "\n".join(lines) + "\n\n" + TABLE_NOTE + "\n"


def csv_text(rows: list[dict]) -> str:
    keys = [m[0] for m in METRICS] + [c[0] for c in CURVE_METRICS]
    stats = ("mean", "min", "max", "iqm", "low", "high")
    buffer = io.StringIO()
    writer = csv.writer(buffer, lineterminator="\n")
    writer.writerow(["group", "scenario", "seeds"] + [f"{k}_{s}" for k in keys for s in stats])
    for row in rows:
        values = []
        for k in keys:
            values += [row[k].get(s, "") for s in stats]
        writer.writerow(
            [row["group"], row["scenario"], " ".join(str(s) for s in row["seeds"])]
            + [
                "" if isinstance(v, float) and not math.isfinite(v) else (f"{v:.6g}" if isinstance(v, float) else v)
                for v in values
            ]
        )
    return buffer.getvalue()


def json_text(rows: list[dict], meta: dict) -> str:
    def plain(v):
        if isinstance(v, float) and not math.isfinite(v):
            return None
        if isinstance(v, dict):
            return {k: plain(x) for k, x in v.items()}
        if isinstance(v, list):
            return [plain(x) for x in v]
        return v

    return json.dumps(plain({"format": "etsac-aggregate-v1", **meta, "groups": rows}), indent=2) + "\n"


def aggregate_figure(rows: list[dict], records: list[RunRecord], meta: dict | None = None):
    """Held-out success and safe share per group: each seed a dot, the mean over seeds a bar, rliable's
    IQM interval a line; the title says what was evaluated on how many episodes (``meta``: the
    aggregate's ``which``, ``episodes``, ``seed``), each group's label its seeds and pooled episodes."""
    from matplotlib.figure import Figure

    meta = meta or {}
    panels = (("success_rate", "held-out success (%)"), ("safe_share_of_successes", "safe successes (% of successes)"))
    fig = Figure(figsize=(5 + 1.2 * len(rows), 4.0), layout="constrained")
    axes = fig.subplots(1, len(panels), squeeze=False)
    for ax, (key, title) in zip(axes[0], panels):
        for i, row in enumerate(rows):
            stat = row[key]
            baseline = is_baseline(row)
            if math.isfinite(stat["mean"]):
                label = "a baseline, same episodes" if baseline else "mean over seeds"
                style = {"color": "white", "hatch": "//"} if baseline else {"color": "0.85"}
                ax.bar(i, 100 * stat["mean"], edgecolor="0.4", label=label, **style)
            seeds = [100 * r.metrics.get(key, math.nan) for r in records if r.group == row["group"]]
            if not baseline:
                ax.plot([i] * len(seeds), seeds, "o", color="tab:blue", ms=4, label="one seed")
            if "iqm" in stat and math.isfinite(stat["iqm"]):
                ax.errorbar(
                    i,
                    100 * stat["iqm"],
                    yerr=[[100 * (stat["iqm"] - stat["low"])], [100 * (stat["high"] - stat["iqm"])]],
                    fmt="D",
                    color="tab:red",
                    ms=5,
                    capsize=4,
                    label="IQM, 95% CI" if i == 0 else None,
                )
        ax.set_xticks(range(len(rows)))
        ax.set_xticklabels([_group_label(row) for row in rows], fontsize=7)
        ax.set_ylim(0, 105)
        ax.set_title(title, fontsize=9)
        ax.grid(axis="y", alpha=0.3)
    handles, labels = axes[0][0].get_legend_handles_labels()
    unique = dict(zip(labels, handles))  # each mark once
    axes[0][0].legend(unique.values(), unique.keys(), fontsize=7, loc="lower left")
    fig.suptitle(figure_title(rows, records, meta), fontsize=9)
    return fig


def figure_title(rows: list[dict], records: list[RunRecord], meta: dict) -> str:
    """``12 runs in 4 groups: latest.pt of each on 1000 held-out episodes (evaluation seed 0)``."""
    title = f"{len(records)} run{'s' if len(records) != 1 else ''} in {len(rows)} group{'s' if len(rows) != 1 else ''}"
    if "episodes" in meta:
        title += f": {meta.get('which', 'latest')}.pt of each on {meta['episodes']} held-out episodes"
        title += f" (evaluation seed {meta.get('seed', 0)})"
    return title


BASELINE = " baseline: "  # in a group's name: a baseline evaluated beside the runs (sweep_evaluation.with_baselines)


def is_baseline(row: dict) -> bool:
    return BASELINE in row["group"]


def _group_label(row: dict) -> str:
    """A group's tick label: its overrides, one a line, then its seeds and the episodes pooled over them."""
    seeds = row.get("seeds", [])
    episodes = row["success_rate"].get("of")
    counts = "baseline" if is_baseline(row) else f"{len(seeds)} seed{'s' if len(seeds) != 1 else ''}"
    counts += f", {episodes} ep" if episodes else ""
    return row["group"].replace(" ", "\n") + "\n" + counts


def figure(rows: list[dict], records: list[RunRecord], path: Path, meta: dict | None = None) -> Path:
    """``aggregate_figure`` written to ``path`` (atomically)."""
    return atomic_savefig(aggregate_figure(rows, records, meta), path, dpi=120)
