"""A robustness grid: one policy at every point of one or two ``scenario.<field>`` axes, on the same episodes.

``grid_plan`` reads the grid (``etsac.evaluation.robustness``) and builds the policy source of
every point, so that every point is validated before any runs; ``evaluate_grid`` runs them
(``python -m etsac.evaluate ... grid.scenario.<field>=v1,v2,...``) and writes robustness.csv and
robustness.json.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path

from etsac.atomic import atomic_write_text
from etsac.command_line import UsageError
from etsac.evaluation import robustness
from etsac.evaluation.argument_rules import check_count, check_distance, check_seed
from etsac.evaluation.evaluation_size import check_size
from etsac.evaluation.metadata import evaluation_metadata
from etsac.evaluation.policy_evaluation import summarize_batches
from etsac.evaluation.report import plural
from etsac.evaluation.rollout import iter_episodes
from etsac.evaluation.sources import PolicySource


@dataclass
class GridPlan:
    """A grid ready to run: the source without the grid (``base``), the axes, the points and each point's source."""

    base: PolicySource
    axes: list[robustness.GridAxis]
    points: list[robustness.GridPoint]
    sources: list[PolicySource]


def grid_plan(make_source: Callable[[dict], PolicySource], grid: dict[str, str], scenario_overrides: dict) -> GridPlan:
    """Every point of ``grid`` (``"scenario.<field>"`` -> ``"v1,v2,..."``) as a policy source.

    ``make_source(overrides)`` is the source of a plain evaluation with these ``scenario.*``
    overrides; a point's are ``scenario_overrides`` with the point's values added. A point the
    scenario or the policy refuses raises ``UsageError`` naming the point.
    """
    base = make_source(scenario_overrides)
    axes = robustness.parse_grid(grid, base.scenario, scenario_overrides)
    points = robustness.grid_points(axes)
    sources = []
    for point in points:
        overrides = robustness.merge_overrides(scenario_overrides, point.overrides)
        try:
            sources.append(make_source(overrides))
        except ValueError as err:  # scenario_config's validation, or the policy's dimension check
            raise UsageError(f"grid point {point.describe(axes)}: {' '.join(str(err).split())}") from None
    return GridPlan(base, axes, points, sources)


def evaluate_grid(
    plan: GridPlan,
    out: Path | None,
    episodes: int,
    seed: int = 0,
    batch: int = 1000,
    device: str = "cpu",
    safe_distance: float | None = None,
    command: str = "etsac.evaluation.evaluate_grid",
    arguments: dict | None = None,
    log: Callable[[str], None] = print,
) -> list[dict]:
    """Run every point of ``plan`` on the same ``episodes`` evaluation episodes of ``seed``; one row per point.

    ``out``: the folder of robustness.csv and robustness.json (``None`` writes nothing);
    ``arguments``: the command's arguments, recorded in robustness.json. Other arguments as
    ``evaluate_policy``'s.
    """
    check_count(episodes, "episodes"), check_seed(seed), check_count(batch, "batch")
    check_distance(safe_distance, "safe_distance")
    base, axes, points = plan.base, plan.axes, plan.points
    for source in plan.sources:  # before any point runs
        check_size(episodes, batch, source.scenario)
    log(
        f"policy: {base.label}   scenario: {base.scenario.name}   seed: {seed}   "
        f"{plural(len(points), 'grid point')} x {plural(episodes, 'episode')}"
    )
    rows = []
    for i, (point, source) in enumerate(zip(points, plan.sources)):
        batches = iter_episodes(source.scenario, source.factory, episodes, seed, None, batch, device)
        per = summarize_batches(batches, source.scenario, safe_distance)
        rows.append(
            robustness.table_row(axes, point, source.label, source.scenario.name, robustness.point_metrics(per))
        )
        log(f"[{i + 1}/{len(points)}] {robustness.format_row(axes, rows[-1])}")
    intervals = {"rate_interval": "wilson", "mean_interval": "normal approximation"}
    meta = evaluation_metadata(  # the disturbance recorded is the base's, besides the grid's fields
        base, command, seed, {"episodes": episodes}, safe_distance, arguments=arguments or {}, intervals=intervals
    )
    if out is not None:
        paths = [
            atomic_write_text(Path(out) / "robustness.csv", robustness.csv_table(axes, rows)),
            atomic_write_text(Path(out) / "robustness.json", robustness.json_table(axes, points, rows, meta)),
        ]
        log("wrote " + ", ".join(str(p) for p in paths))
    return rows
