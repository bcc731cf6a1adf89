"""experiments/reproduce/goal.py: the bar of each cell against hand-computed values, the best planner
(the oracle and random are not planners; a tie goes to the lower unsafe share), the unsafe-share
condition with and without successes, and the table the leaderboard writes."""

from __future__ import annotations

import math
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]
sys.path.insert(0, str(ROOT / "experiments" / "reproduce"))
from goal import CellGoal, best_planner, cell_goals, goal_table, success_bar  # noqa: E402
from leaderboard import Result, Row  # noqa: E402

NAN = math.nan


def row(label: str, cells: dict[str, tuple[float, float]], learned: bool = False, seeds: int = 1) -> Row:
    """A row whose every seed has ``cells``: ``cell -> (success, unsafe share of the successes)``."""
    metrics = {c: {"success_rate": s, "unsafe_step_fraction_success_mean": u} for c, (s, u) in cells.items()}
    results = [Result(f"seed{i}" if learned else label, metrics, {}) for i in range(seeds)]
    return Row(label, learned, "", results)


@pytest.mark.parametrize(
    "planner, tier, dim, bar",
    [
        (0.30, "easy", 2, 0.55),  # + 25 points
        (0.80, "medium", 2, 0.95),  # capped at 95%
        (0.50, "hard", 2, 0.80),  # a hard 2D cell: at least 80%
        (0.60, "hard", 2, 0.85),  # + 25 points is above the floor
        (0.10, "easy", 3, 0.85),  # every 3D cell: at least 85%
        (0.90, "hard", 3, 0.95),
        (1.00, "easy", 2, 0.95),  # the cap, even over a perfect planner
    ],
)
def test_the_bar_of_a_cell(planner, tier, dim, bar):
    assert success_bar(planner, tier, dim) == pytest.approx(bar)


def test_the_best_planner_is_a_sonar_only_planner_and_a_tie_goes_to_the_lower_unsafe_share():
    cell = "cup/easy"
    rows = [
        row("oracle", {cell: (1.0, 0.0)}),
        row("random", {cell: (0.9, 0.0)}),
        row("apf", {cell: (0.6, 0.30)}),
        row("dwa", {cell: (0.6, 0.10)}),
        row("bug", {cell: (0.4, 0.0)}),
        row("mine", {cell: (1.0, 0.0)}, learned=True),
    ]
    assert best_planner(rows, cell) == ("dwa", 0.6, 0.10)
    assert best_planner(rows[:2], cell) is None  # no planner row


def test_the_unsafe_condition():
    def goal(success, unsafe, planner_unsafe):
        return CellGoal("cup/easy", "apf", 0.5, planner_unsafe, 0.75, success, unsafe)

    assert goal(0.8, 0.10, 0.20).met
    assert not goal(0.8, 0.30, 0.20).met and goal(0.8, 0.30, 0.20).success_met
    assert goal(0.8, 0.30, NAN).unsafe_met  # a planner without a success sets no bound
    assert goal(0.0, NAN, 0.20).unsafe_met and not goal(0.0, NAN, 0.20).met  # no success: the bar fails
    assert goal(0.75, 0.0, 0.0).met  # at the bar exactly


def test_cell_goals_use_the_mean_over_seeds_and_skip_cells_no_planner_has():
    cells = ["cup/easy", "cup/hard", "bowl/easy"]
    apf = row("apf", {"cup/easy": (0.4, 0.2), "cup/hard": (0.1, 0.5)})
    mine = Row(
        "mine",
        True,
        "",
        [
            Result("seed0", {"cup/easy": {"success_rate": 0.5, "unsafe_step_fraction_success_mean": 0.1},
                             "cup/hard": {"success_rate": 0.9, "unsafe_step_fraction_success_mean": 0.6}}, {}),
            Result("seed1", {"cup/easy": {"success_rate": 0.9, "unsafe_step_fraction_success_mean": 0.1},
                             "cup/hard": {"success_rate": 0.7, "unsafe_step_fraction_success_mean": 0.4}}, {}),
        ],
    )  # fmt: skip
    easy, hard = cell_goals([apf, mine], mine, cells, dim=2)
    assert (easy.cell, easy.bar, easy.success) == ("cup/easy", pytest.approx(0.65), pytest.approx(0.7))
    assert easy.met
    assert (hard.bar, hard.success, hard.unsafe) == (pytest.approx(0.8), pytest.approx(0.8), pytest.approx(0.5))
    assert hard.met  # success at the floor, unsafe share equal to the planner's


def test_the_table_counts_the_cells_met_and_marks_what_each_misses():
    cells = ["cup/easy", "cup/hard"]
    rows = [
        row("apf", {"cup/easy": (0.4, 0.2), "cup/hard": (0.1, 0.5)}),
        row("mine", {"cup/easy": (0.7, 0.1), "cup/hard": (0.9, 0.6)}, learned=True, seeds=3),
        row("other", {"cup/easy": (0.2, 0.3), "cup/hard": (0.0, NAN)}, learned=True),
    ]
    counts, table = goal_table(rows, cells, dim=2)
    lines = counts + table
    assert "- `mine`: **1 of 2** cells meet the goal (2 by success, 1 by the unsafe share)." in lines
    assert "- `other`: **0 of 2** cells meet the goal (0 by success, 1 by the unsafe share)." in lines
    assert "| `cup/easy` | `apf`: 40 · 20% | 65 | 70 · 10% ✓ | 20 · 30% ✗ success+unsafe |" in lines
    assert "| `cup/hard` | `apf`: 10 · 50% | 80 | 90 · 60% ✗ unsafe | 0 · - ✗ success |" in lines
    assert goal_table(rows[:1], cells, dim=2) == ([], [])  # no learned row
    assert goal_table(rows[1:], cells, dim=2) == ([], [])  # no planner row
