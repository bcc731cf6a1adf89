"""Writing evaluation results: summary.json, summary.csv, episodes.csv, and a printed table.

Also the columns of a run's eval.csv and selection.csv (``EVAL_COLUMNS``, ``SELECTION_COLUMNS``):
the training app writes them (``etsac.training.logger``), ``etsac.plot`` and ``etsac.evaluate sweep=`` read them.

Files are written atomically (``etsac.atomic.atomic_write_text``). Numbers that
are not finite (a success-only mean with no success, a rate of zero episodes) are ``null`` in
JSON and empty cells in CSV.
"""

from __future__ import annotations

import csv
import io
import json
import math
from pathlib import Path

import torch

from etsac.atomic import atomic_write_text
from etsac.sim.task.terminal import Outcome

# The columns of a run's eval.csv, one row per evaluation (docs/logging.md); read by etsac.plot and
# etsac.evaluate sweep=, written by the training app (etsac.training.logger) and by
# experiments/reproduce/sb3_control.py.
EVAL_COLUMNS = (
    "step",
    "env_steps",
    "wall_time",
    "return_mean",
    "return_min",
    "return_max",
    "success_rate",
    "collision_rate",
    "out_of_area_rate",
    "timeout_rate",
    "learning_started",
)

# The columns of a run's selection.csv: one row per selection evaluation of best.pt (docs/logging.md).
SELECTION_COLUMNS = (
    "step",
    "episodes",
    "success_rate",
    "return_mean",
    "collision_rate",
    "out_of_area_rate",
    "timeout_rate",
    "best",
    "safe_success_rate",
)

# The columns of episodes.csv (and of each episode's metrics), after set, name, episode and outcome.
EPISODE_COLUMNS = (
    "return",
    "length",
    "min_clearance",
    "unsafe_step_fraction",
    "detected_step_fraction",
    "path_length",
    "straight_distance",
    "path_ratio",
    "time",
    "energy",
    "barn_score",
    "oracle_path_ratio",
    "difficulty",
    "trap_depth",
)


def plain_json(value):
    """``value`` ready for ``json.dumps``: non-finite floats as ``None``, tuples as lists, paths as text."""
    if isinstance(value, float) and not math.isfinite(value):
        return None
    if isinstance(value, dict):
        return {k: plain_json(v) for k, v in value.items()}
    if isinstance(value, (list, tuple)):
        return [plain_json(v) for v in value]
    if isinstance(value, Path):
        return str(value)
    return value


def _cell(value) -> str:
    if value is None or (isinstance(value, float) and not math.isfinite(value)):
        return ""
    if isinstance(value, float):
        return f"{value:.6g}"
    return str(value)


def csv_text(header: list[str], rows: list[list]) -> str:
    """CSV text of a header and rows; floats to 6 significant digits, empty cells for non-finite numbers."""
    buffer = io.StringIO()
    writer = csv.writer(buffer, lineterminator="\n")
    writer.writerow(header)
    for row in rows:
        writer.writerow([_cell(v) for v in row])
    return buffer.getvalue()


def write_results(out_dir: Path, meta: dict, results: list[dict], episodes: list[dict]) -> list[Path]:
    """Write the three files into ``out_dir``; returns their paths.

    Args:
        meta: provenance (policy, scenario, seeds, ...), stored at the top of summary.json.
        results: one ``{"set", "name", "metrics"}`` entry per evaluated scenario (``metrics``
            from ``etsac.evaluation.metrics.summarize``).
        episodes: one ``{"set", "name", "episode", "metrics"}`` entry per evaluated episode
            (``metrics``: the per-episode values, including ``outcome``).
    """
    out_dir = Path(out_dir)
    summary = {"format": "etsac-evaluation-v1", **meta, "results": results}
    paths = [out_dir / "summary.json", out_dir / "summary.csv", out_dir / "episodes.csv"]
    atomic_write_text(paths[0], json.dumps(plain_json(summary), indent=2) + "\n")
    keys = list(results[0]["metrics"]) if results else []
    rows = [
        [r["set"], r["name"], meta.get("scenario"), meta.get("policy")] + [r["metrics"][k] for k in keys]
        for r in results
    ]
    atomic_write_text(paths[1], csv_text(["set", "name", "scenario", "policy"] + keys, rows))
    labelled = any("family" in e for e in episodes)  # the benchmark's layouts: family and tier columns
    extra = ["family", "tier"] if labelled else []
    rows = [
        [e["set"], e["name"], e["episode"], Outcome(e["metrics"]["outcome"]).name]
        + [e.get(k, "") for k in extra]
        + [e["metrics"][k] for k in EPISODE_COLUMNS]
        for e in episodes
    ]
    header = ["set", "name", "episode", "outcome"] + extra + list(EPISODE_COLUMNS)
    atomic_write_text(paths[2], csv_text(header, rows))
    return paths


def episode_rows(
    set_name: str, names: list[str], per_episode: dict[str, torch.Tensor], first_index: int = 0
) -> list[dict]:
    """Per-episode entries for ``write_results`` from ``episode_metrics`` output."""
    count = len(names)  # a column the metrics lack (no oracle record: the benchmark's) is empty
    columns = {
        k: per_episode[k].tolist() if k in per_episode else [math.nan] * count for k in EPISODE_COLUMNS + ("outcome",)
    }
    return [
        {"set": set_name, "name": names[i], "episode": first_index + i, "metrics": {k: columns[k][i] for k in columns}}
        for i in range(len(names))
    ]


def _rate(m: dict, name: str) -> str:
    rate, low, high = m[f"{name}_rate"], m[f"{name}_rate_ci_low"], m[f"{name}_rate_ci_high"]
    if not math.isfinite(rate):
        return "-"
    return f"{100 * rate:5.1f}% [{100 * low:4.1f}, {100 * high:5.1f}]"


def plural(count: int, noun: str) -> str:
    """``count`` and ``noun``, with an ``s`` unless the count is 1: ``1 episode``, ``1000 episodes``."""
    return f"{count} {noun}{'' if count == 1 else 's'}"


def _num(value: float, fmt: str = "{:.3f}") -> str:
    return fmt.format(value) if math.isfinite(value) else "-"


def format_table(results: list[dict]) -> str:
    """A human-readable block per evaluated scenario (rates with 95% Wilson intervals)."""
    lines = []
    for r in results:
        m = r["metrics"]
        lines.append(f"== {r['set']}: {r['name']} ({plural(m['episodes'], 'episode')})")
        lines.append(f"   success          {_rate(m, 'success')}")
        share = m["safe_share_of_successes"]
        lines.append(
            f"   safe success     {_rate(m, 'safe_success')}  ({m['safe_success_count']} of the "
            f"{m['success_count']} successes, {_num(100 * share, '{:.1f}%')}, never entered an unsafe area)"
        )
        lines.append(
            f"   collision        {_rate(m, 'collision')}  (static {100 * m['collision_static_rate']:.1f}%, "
            f"moving {100 * m['collision_moving_rate']:.1f}%)"
        )
        lines.append(f"   out of area      {_rate(m, 'out_of_area')}")
        lines.append(f"   timeout          {_rate(m, 'timeout')}")
        lines.append(
            f"   E_d / E_r        episodes {_rate(m, 'detected_episode')} / {_rate(m, 'unsafe_episode')};"
            f" steps {100 * m['detected_step_fraction_mean']:.1f}% / {100 * m['unsafe_step_fraction_mean']:.1f}%"
        )
        lines.append(
            f"   min clearance    mean {_num(m['min_clearance_mean'])} m, min {_num(m['min_clearance_min'])} m"
            " (to the collision boundary)"
        )
        lines.append(
            f"   on successes     path ratio {_num(m['path_ratio_mean'])}, time to goal "
            f"{_num(m['time_to_goal_mean'], '{:.1f}')} s"
        )
        lines.append(
            f"   energy           {_num(m['energy_mean'], '{:.2f}')};  return mean {_num(m['return_mean'])}"
            f" [min {_num(m['return_min'])}, max {_num(m['return_max'])}]"
        )
        if math.isfinite(m.get("barn_score_mean", math.nan)):  # layouts with the oracle's records
            lines.append(
                f"   against oracle   BARN score {m['barn_score_mean']:.3f}; on successes path / oracle's "
                f"{_num(m['oracle_path_ratio_mean'], '{:.2f}')}, unsafe steps "
                f"{_num(100 * m['unsafe_step_fraction_success_mean'], '{:.1f}%')}"
            )
    return "\n".join(lines)
