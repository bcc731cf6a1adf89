"""The benchmark's goal for a learned entry, cell by cell, against the sonar-only planners (benchmark.py).

On every ``<family>/<tier>`` cell of a split a learned entry (its success: the mean over its seeds)
meets the goal when

- its success is at least ``max(min(s_p + 0.25, 0.95), floor)``, ``s_p`` the success of the best
  sonar-only planner on the cell (``apf``, ``dwa``, ``bug``; the highest success, a tie going to the
  lower unsafe share) and ``floor`` 0.80 on a hard 2D cell, 0.85 on every 3D cell, 0 elsewhere; and
- over its successful episodes, its share of steps in an unsafe area (E_r = 1) is no larger than that
  planner's on the cell (a planner without a success on the cell sets no bound).

Neither the oracle (it reads the true map) nor ``random`` is a planner here. The goal's other
condition, on the paper's default task, is not a split's figure: docs/results.md measures it.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

from leaderboard import Row, mean, percent, values

PLANNERS = ("apf", "dwa", "bug")
MARGIN = 0.25  # points over the best planner
CAP = 0.95  # the margin's bar never asks more than this
HARD_2D_FLOOR = 0.80
FLOOR_3D = 0.85
SUCCESS, UNSAFE = "success_rate", "unsafe_step_fraction_success_mean"


@dataclass
class CellGoal:
    """One cell's bar and one learned entry's figures on it (shares in [0, 1]; nan: no such episode)."""

    cell: str
    planner: str
    planner_success: float
    planner_unsafe: float
    bar: float
    success: float
    unsafe: float

    @property
    def success_met(self) -> bool:
        return self.success >= self.bar - 1e-12

    @property
    def unsafe_met(self) -> bool:
        """No bound without a planner success; an entry without a success has no share to exceed it."""
        if not math.isfinite(self.planner_unsafe) or not math.isfinite(self.unsafe):
            return True
        return self.unsafe <= self.planner_unsafe + 1e-12

    @property
    def met(self) -> bool:
        return self.success_met and self.unsafe_met


def success_bar(planner_success: float, tier: str, dim: int) -> float:
    """The success a learned entry must reach on a cell whose best planner reaches ``planner_success``."""
    floor = FLOOR_3D if dim == 3 else HARD_2D_FLOOR if tier == "hard" else 0.0
    return max(min(planner_success + MARGIN, CAP), floor)


def best_planner(rows: list[Row], cell: str) -> tuple[str, float, float] | None:
    """The planner row with the highest success on ``cell`` (a tie: the lower unsafe share), as
    ``(label, success, unsafe share)``; ``None`` when no planner row has the cell."""
    found = []
    for row in rows:
        if row.learned or row.label not in PLANNERS:
            continue
        success, unsafe = mean(values(row, cell, SUCCESS)), mean(values(row, cell, UNSAFE))
        if math.isfinite(success):
            found.append((success, -unsafe if math.isfinite(unsafe) else -math.inf, row.label, unsafe))
    if not found:
        return None
    success, _, label, unsafe = max(found)
    return label, success, unsafe


def cell_goals(rows: list[Row], entry: Row, cells: list[str], dim: int) -> list[CellGoal]:
    """``entry``'s goal on each of ``cells`` that a planner row covers."""
    goals = []
    for cell in cells:
        planner = best_planner(rows, cell)
        if planner is None:
            continue
        label, planner_success, planner_unsafe = planner
        tier = cell.split("/")[1]
        goals.append(
            CellGoal(
                cell,
                label,
                planner_success,
                planner_unsafe,
                success_bar(planner_success, tier, dim),
                mean(values(entry, cell, SUCCESS)),
                mean(values(entry, cell, UNSAFE)),
            )  # fmt: skip
        )
    return goals


def entry_mark(goal: CellGoal) -> str:
    """``success% · unsafe% met`` for one entry on one cell, ``met`` a ✓ or what it misses."""
    unsafe = f"{percent(goal.unsafe)}%" if math.isfinite(goal.unsafe) else "-"
    verdict = (
        "✓"
        if goal.met
        else "✗ "
        + "+".join(name for name, ok in (("success", goal.success_met), ("unsafe", goal.unsafe_met)) if not ok)
    )
    return f"{percent(goal.success)} · {unsafe} {verdict}"


def goal_table(rows: list[Row], cells: list[str], dim: int) -> tuple[list[str], list[str]]:
    """The goal for a scenario's learned rows: a line per entry counting the cells it meets, and a
    table of every cell (its best planner, the bar, each entry's success · unsafe share and verdict).
    Both empty without a learned row or a planner row."""
    entries = [row for row in rows if row.learned]
    per_entry = {row.label: cell_goals(rows, row, cells, dim) for row in entries}
    if not entries or not any(per_entry.values()):
        return [], []
    counts = []
    for row in entries:
        goals = per_entry[row.label]
        met = sum(g.met for g in goals)
        by_success = sum(g.success_met for g in goals)
        by_unsafe = sum(g.unsafe_met for g in goals)
        counts.append(
            f"- `{row.label}`: **{met} of {len(goals)}** cells meet the goal ({by_success} by success, "
            f"{by_unsafe} by the unsafe share)."
        )
    header = ["cell", "best planner: success · unsafe", "bar"] + [f"`{row.label}`" for row in entries]
    table = ["| " + " | ".join(header) + " |", "|" + "---|" * len(header)]
    for index, first in enumerate(per_entry[entries[0].label]):  # the cells' bar is the same for every entry
        planner_unsafe = f"{percent(first.planner_unsafe)}%" if math.isfinite(first.planner_unsafe) else "-"
        marks = [entry_mark(per_entry[row.label][index]) for row in entries]
        table.append(
            f"| `{first.cell}` | `{first.planner}`: {percent(first.planner_success)} · {planner_unsafe} | "
            f"{percent(first.bar)} | " + " | ".join(marks) + " |"
        )
    return counts, table
