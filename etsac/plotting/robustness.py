"""Robustness figures: a metric against a grid value, from ``etsac.evaluate``'s robustness.csv files.

One line per file (one policy each), x = the value of the first grid column, y = the metric
(``success_rate`` by default), shaded between its ``_ci_low`` and ``_ci_high`` columns (the 95%
interval). When every x value of every file is a number the x axis is numeric and each line is
sorted by x; otherwise (ranges such as ``[0.3, 1.0]``, words) the values are placed evenly in the
order they first appear, labelled as written. A file with a two-key grid draws one line per value
of its second key; only one such file can be drawn at a time. Files whose grid columns differ are
refused. Empty cells (a path ratio without a success) leave a gap.
"""

from __future__ import annotations

import csv
import math
from dataclasses import dataclass
from pathlib import Path

import numpy as np
from matplotlib.figure import Figure

from etsac.evaluation.robustness import FIELD_PREFIX, METRICS, RATE_METRICS

FILE = "robustness.csv"


class RobustnessError(ValueError):
    """A robustness.csv (or a set of them) that cannot be plotted; the message says why."""


@dataclass
class RobustnessTable:
    """The rows of one robustness.csv: ``grid`` its grid columns (``scenario.<field>``), in order."""

    path: Path
    grid: list[str]
    header: list[str]
    rows: list[dict[str, str]]

    @property
    def policy(self) -> str:
        """The ``policy`` column of the first row (``apf``, ``sac:<checkpoint>``), or the file name."""
        return self.rows[0].get("policy") or str(self.path)


def read_robustness_csv(path_or_folder: str | Path) -> RobustnessTable:
    """A robustness.csv, or the folder holding one, as a ``RobustnessTable``."""
    path = Path(path_or_folder)
    if path.is_dir():
        path = path / FILE
    if not path.is_file():
        raise RobustnessError(f"'{path}' does not exist; give robustness.csv files or the folders that hold them.")
    with open(path, newline="") as f:
        reader = csv.DictReader(f)
        header = list(reader.fieldnames or [])
        rows = list(reader)
    grid = [c for c in header if c.startswith(FIELD_PREFIX)]
    if not grid:
        raise RobustnessError(
            f"'{path}' has no grid column (scenario.<field>); is it a robustness.csv of etsac.evaluate?"
        )
    if not rows:
        raise RobustnessError(f"'{path}' has no rows.")
    return RobustnessTable(path, grid, header, rows)


def _number(text: str) -> float:
    try:
        return float(text) if text != "" else math.nan
    except ValueError:
        return math.nan


def _numeric(texts: list[str]) -> bool:
    return all(math.isfinite(_number(t)) for t in texts)


def _label(table: RobustnessTable, others: list[RobustnessTable]) -> str:
    policy = table.policy
    if policy.startswith("sac:"):  # sac:<checkpoint path>: its last three parts say which run and file
        policy = "sac:" + "/".join(Path(policy[4:]).parts[-3:])
    if sum(t.policy == table.policy for t in others) > 1:
        policy += f" ({table.path.parent.name})"
    return policy


def robustness_figure(
    tables: list[RobustnessTable],
    labels: list[str] | None = None,
    metric: str = "success_rate",
    title: str | None = None,
) -> Figure:
    """The figure of one or several robustness tables (module docstring); returns a matplotlib ``Figure``.

    Args:
        tables: from ``read_robustness_csv``; all with the same grid columns.
        labels: one legend label per table (default: its policy column).
        metric: a column with ``_ci_low`` / ``_ci_high`` columns, one of ``METRICS``.
        title: the figure title.
    """
    fig = Figure(figsize=(6.5, 4.2), layout="constrained")
    draw_robustness(fig.subplots(), tables, labels, metric, title)
    return fig


def draw_robustness(
    ax,
    tables: list[RobustnessTable],
    labels: list[str] | None = None,
    metric: str = "success_rate",
    title: str | None = None,
) -> None:
    """Draw ``robustness_figure``'s plot on the matplotlib axes ``ax`` (a panel of a larger figure)."""
    if not tables:
        raise RobustnessError("give at least one robustness.csv.")
    if metric not in METRICS:
        raise RobustnessError(f"metric must be one of {', '.join(METRICS)}, got '{metric}'.")
    first = tables[0]
    for table in tables[1:]:
        if table.grid != first.grid:
            raise RobustnessError(
                f"'{table.path}' has the grid column(s) {', '.join(table.grid)} but '{first.path}' has "
                f"{', '.join(first.grid)}; plot files of the same grid together."
            )
    for table in tables:
        missing = [c for c in (metric, f"{metric}_ci_low", f"{metric}_ci_high") if c not in table.header]
        if missing:
            raise RobustnessError(f"'{table.path}' lacks the column(s) {', '.join(missing)}.")
    if len(first.grid) > 1 and len(tables) > 1:
        raise RobustnessError(
            f"{len(tables)} files of a two-key grid would need a line per file and value of "
            f"{first.grid[1]}; plot one two-key file at a time."
        )
    if labels is not None and len(labels) != len(tables):
        raise RobustnessError(f"labels has {len(labels)} names for {len(tables)} file(s): give one per file.")
    names = labels or [_label(t, tables) for t in tables]
    x_column = first.grid[0]
    texts = [row[x_column] for t in tables for row in t.rows]
    numeric = _numeric(texts)
    order = list(dict.fromkeys(texts))  # categorical positions: first appearance

    lines = []  # (label, rows)
    for table, name in zip(tables, names):
        if len(table.grid) == 1:
            lines.append((name, table.rows))
            continue
        second = table.grid[1]
        for value in dict.fromkeys(row[second] for row in table.rows):
            lines.append(
                (f"{name}, {second.removeprefix(FIELD_PREFIX)}={value}", [r for r in table.rows if r[second] == value])
            )

    for i, (name, rows) in enumerate(lines):
        x = np.array([_number(r[x_column]) if numeric else order.index(r[x_column]) for r in rows], dtype=float)
        y, low, high = (
            np.array([_number(r[c]) for r in rows]) for c in (metric, f"{metric}_ci_low", f"{metric}_ci_high")
        )
        sort = np.argsort(x, kind="stable")
        color = f"C{i}"
        ax.plot(x[sort], y[sort], color=color, lw=1.6, marker="o", ms=4, label=name)
        ax.fill_between(x[sort], low[sort], high[sort], color=color, alpha=0.2, lw=0)
    if not numeric:
        ax.set_xticks(range(len(order)), order)
        ax.set_xlim(-0.4, len(order) - 0.6)
    if metric in RATE_METRICS:
        ax.set_ylim(-0.03, 1.03)
    ax.set_xlabel(x_column)
    ax.set_ylabel(metric.replace("_", " ") + " (95% interval shaded)")
    ax.grid(alpha=0.3)
    ax.legend(loc="best", fontsize=8)
    ax.set_title(title or f"{metric} against {x_column.removeprefix(FIELD_PREFIX)}")
