"""A robustness grid: one or two scenario fields, each over a list of values, and its table.

``python -m etsac.evaluate ... grid.scenario.<field>=v1,v2,...`` (docs/evaluation.md, "Robustness
sweeps") evaluates one policy at every point of the grid (the cartesian product of the axes) on
the same evaluation episodes. This module turns the ``grid.`` arguments into axes and points,
and a point's per-episode metrics into one table row; ``etsac.evaluate`` runs the points through
the same ``policy_source`` (the ``scenario.<field>=`` overrides) and ``run_episodes`` as a plain
evaluation.

Rules:

* a grid key is ``scenario.<field>``, a field (not a section) of the scenario, dotted like the
  ``scenario.<field>=`` overrides; at most ``MAX_AXES`` keys;
* its value is a comma-separated list; each item is read as YAML (``3``, ``0.5``, ``true``,
  ``[0.3, 1.0]``: commas inside brackets do not split);
* on a field declared as a two-element range ``[low, high]`` (``Tuple[float, float]`` or
  ``Tuple[int, int]`` in ``ScenarioConfig``, e.g. ``layout.moving_speed``) a number v means the
  fixed range ``[v, v]``; a list field (a vector such as per-input factors) has no such rule;
* a field that is also fixed by ``scenario.<field>=`` cannot be on the grid.
"""

from __future__ import annotations

import dataclasses
import itertools
import json
import math
import typing
from dataclasses import dataclass
from typing import Any

import torch

from etsac.command_line import UsageError, yaml_scalar
from etsac.evaluation.metrics import mean_interval, summarize
from etsac.evaluation.report import csv_text, plain_json
from etsac.sim.config.scenario import ScenarioConfig
from etsac.sim.task.terminal import Outcome

MAX_AXES = 2
"""A grid has one or two keys (two: the full cartesian grid)."""

FIELD_PREFIX = "scenario."
"""Every grid key names a scenario field: ``grid.scenario.<field>``; the CSV's grid columns are named
``scenario.<field>``."""

RATE_METRICS = (
    "success_rate",
    "collision_rate",
    "out_of_area_rate",
    "timeout_rate",
    "unsafe_episode_rate",
    "safe_success_rate",
)
"""Episode shares with a 95% Wilson interval (``etsac.evaluation.metrics.summarize``'s keys)."""

MEAN_METRICS = ("path_ratio_mean", "return_mean")
"""Means with a 95% normal-approximation interval (``mean_interval``): path ratio on successes, return on all
episodes."""

METRICS = RATE_METRICS + MEAN_METRICS
"""Every metric of a row; each has ``<metric>``, ``<metric>_ci_low`` and ``<metric>_ci_high`` columns."""

INFO_COLUMNS = ("policy", "scenario", "episodes")
"""The columns between the grid columns and the metrics."""


@dataclass(frozen=True)
class GridAxis:
    """One grid key: the scenario field, its values as given and as read, and whether it is a range.

    ``field`` is the dotted path inside ``ScenarioConfig`` (``sensing.rho_max``); ``texts`` the
    comma-separated items as typed; ``values`` each item read as YAML; ``is_range`` whether the
    field holds a two-element range [low, high] (a number v then means [v, v]).
    """

    field: str
    texts: tuple[str, ...]
    values: tuple[Any, ...]
    is_range: bool  # declared as a two-element tuple of numbers (``is_range_field``)

    @property
    def column(self) -> str:
        """The CSV column of this axis, ``scenario.<field>``."""
        return FIELD_PREFIX + self.field

    def override(self, value: Any) -> Any:
        """The value set on the field for a grid value: [v, v] for a number on a range field, else v."""
        if self.is_range and _is_number(value):
            return [value, value]
        return value


@dataclass(frozen=True)
class GridPoint:
    """One point of the grid: its value on each axis (as typed) and the scenario overrides it sets.

    ``overrides`` is a nested dict in the form of ``scenario.<field>=`` overrides
    (``{"sensing": {"rho_max": 3}}``), ranges already filled in.
    """

    texts: tuple[str, ...]
    overrides: dict

    def describe(self, axes: list[GridAxis]) -> str:
        """``scenario.sensing.rho_max=3, scenario.layout.num_static=2``."""
        return ", ".join(f"{axis.column}={text}" for axis, text in zip(axes, self.texts))


def _is_number(value: Any) -> bool:
    return isinstance(value, (int, float)) and not isinstance(value, bool)


def is_range_field(section: Any, name: str) -> bool:
    """Whether field ``name`` of the dataclass instance ``section`` is a range [low, high].

    A range is declared as a two-element tuple of numbers (``Tuple[float, float]``,
    ``Tuple[int, int]``); a list (``List[float]``, a vector) is not one, whatever it holds. When the
    annotations cannot be resolved, a value of two numbers counts as a range.
    """
    try:
        hint = typing.get_type_hints(type(section))[name]
    except Exception:  # unresolvable annotations: judge by the value
        value = getattr(section, name)
        return isinstance(value, (list, tuple)) and len(value) == 2 and all(_is_number(v) for v in value)
    args = typing.get_args(hint)
    return typing.get_origin(hint) is tuple and len(args) == 2 and all(a in (int, float) for a in args)


def split_values(key: str, text: str) -> list[str]:
    """The comma-separated items of a grid value, split at commas outside brackets, stripped.

    Raises ``UsageError`` for an empty item or unbalanced brackets.
    """
    items, depth, current = [], 0, []
    for char in text:
        if char in "[{":
            depth += 1
        elif char in "]}":
            depth -= 1
            if depth < 0:
                break
        if char == "," and depth == 0:
            items.append("".join(current).strip())
            current = []
        else:
            current.append(char)
    if depth != 0:
        raise UsageError(f"grid.{key}='{text}' has unbalanced brackets; write ranges as [low, high].")
    items.append("".join(current).strip())
    if any(not item for item in items):
        raise UsageError(f"grid.{key}='{text}' has an empty value; give comma-separated values, e.g. grid.{key}=1,2,3.")
    return items


def field_range(scenario: ScenarioConfig, field: str) -> bool:
    """Whether the dotted ``field`` of ``scenario`` is a range (``is_range_field``); ``UsageError``
    unless it names a field.

    Works on whatever fields ``ScenarioConfig`` has (nested dataclasses are its sections).
    """
    node, section, path = scenario, scenario, []
    for part in field.split("."):
        section = node
        names = [f.name for f in dataclasses.fields(node)] if dataclasses.is_dataclass(node) else []
        if part not in names:
            where = FIELD_PREFIX + ".".join(path) if path else "the scenario"
            known = f"; its fields: {', '.join(names)}" if names else f"; {where} is a value, not a section"
            raise UsageError(f"grid.{FIELD_PREFIX}{field} is not a scenario field ({where} has no '{part}'{known}).")
        node = getattr(node, part)
        path.append(part)
    if dataclasses.is_dataclass(node):
        names = ", ".join(f.name for f in dataclasses.fields(node))
        raise UsageError(
            f"grid.{FIELD_PREFIX}{field} is a section of the scenario, not a field; name one of its fields ({names})."
        )
    return is_range_field(section, path[-1])


def _fixed(overrides: dict, field: str) -> bool:
    """Whether the nested ``scenario.<...>=`` overrides already set ``field`` (or a section above it)."""
    node: Any = overrides
    for part in field.split("."):
        if not isinstance(node, dict) or part not in node:
            return False
        node = node[part]
    return True


def parse_grid(raw: dict[str, str], scenario: ScenarioConfig, fixed: dict | None = None) -> list[GridAxis]:
    """The axes of the ``grid.`` arguments.

    Args:
        raw: grid key (without ``grid.``) -> its text as given, in command-line order, e.g.
            ``{"scenario.sensing.rho_max": "3,5,7"}``.
        scenario: the scenario the grid is applied to (after the fixed overrides), for the field
            check and the range rule.
        fixed: the nested ``scenario.<field>=`` overrides of the same command line.

    Raises ``UsageError`` (one sentence) for more than ``MAX_AXES`` keys, a key that is not
    ``scenario.<field>``, a value list with an empty item or a repeated value, and a field that
    is also fixed by ``scenario.<field>=``.
    """
    if not raw:
        raise UsageError("a grid needs at least one key: grid.scenario.<field>=v1,v2,...")
    if len(raw) > MAX_AXES:
        keys = ", ".join(f"grid.{k}" for k in raw)
        raise UsageError(
            f"a grid has at most {MAX_AXES} keys (one line per value of the second), got {len(raw)}: {keys}."
        )
    axes = []
    for key, text in raw.items():
        if not key.startswith(FIELD_PREFIX) or key == FIELD_PREFIX:
            raise UsageError(f"grid.{key} is not a scenario field; grid keys are grid.scenario.<field>=v1,v2,...")
        field = key[len(FIELD_PREFIX) :]
        is_range = field_range(scenario, field)
        if fixed and _fixed(fixed, field):
            raise UsageError(
                f"{key} is both fixed (scenario.{field}=) and on the grid (grid.{key}=); drop one of them."
            )
        texts = split_values(key, text)
        repeated = sorted({t for t in texts if texts.count(t) > 1})
        if repeated:
            raise UsageError(f"grid.{key} lists {', '.join(repeated)} more than once.")
        axes.append(GridAxis(field, tuple(texts), tuple(yaml_scalar(t) for t in texts), is_range))
    return axes


def _nest(target: dict, field: str, value: Any) -> None:
    *parents, leaf = field.split(".")
    for part in parents:
        target = target.setdefault(part, {})
    target[leaf] = value


def grid_points(axes: list[GridAxis]) -> list[GridPoint]:
    """Every point of the grid, the first axis outermost (two axes: len(a) x len(b) points)."""
    points = []
    for combination in itertools.product(*(range(len(axis.values)) for axis in axes)):
        overrides: dict = {}
        for axis, i in zip(axes, combination):
            _nest(overrides, axis.field, axis.override(axis.values[i]))
        points.append(GridPoint(tuple(axis.texts[i] for axis, i in zip(axes, combination)), overrides))
    return points


def merge_overrides(base: dict, extra: dict) -> dict:
    """``base`` nested overrides with ``extra``'s on top (a new dict; neither input changes)."""
    merged = {k: (merge_overrides(v, {}) if isinstance(v, dict) else v) for k, v in base.items()}
    for key, value in extra.items():
        if isinstance(value, dict) and isinstance(merged.get(key), dict):
            merged[key] = merge_overrides(merged[key], value)
        else:
            merged[key] = merge_overrides(value, {}) if isinstance(value, dict) else value
    return merged


def point_metrics(per_episode: dict[str, torch.Tensor], confidence: float = 0.95) -> dict[str, float | int]:
    """One row's metrics from ``episode_metrics`` of the point's M episodes.

    Returns ``episodes`` (M) and, for every name in ``METRICS``, the value with ``_ci_low`` /
    ``_ci_high``: the rates and their Wilson intervals as ``summarize`` gives them, the mean
    path ratio over successful episodes (nan without one) and the mean return over all episodes
    with ``mean_interval`` (nan for fewer than two values).
    """
    summary = summarize(per_episode, confidence)
    row: dict[str, float | int] = {"episodes": summary["episodes"]}
    for name in RATE_METRICS:
        for suffix in ("", "_ci_low", "_ci_high"):
            row[name + suffix] = summary[name + suffix]
    success = per_episode["outcome"] == int(Outcome.success)
    for name, values in (
        ("path_ratio_mean", per_episode["path_ratio"][success]),
        ("return_mean", per_episode["return"]),
    ):
        row[name] = summary[name]
        row[f"{name}_ci_low"], row[f"{name}_ci_high"] = mean_interval(values, confidence)
    return row


def columns(axes: list[GridAxis]) -> list[str]:
    """The header of robustness.csv: the grid columns, ``INFO_COLUMNS``, each metric with its interval."""
    metric_columns = [name + suffix for name in METRICS for suffix in ("", "_ci_low", "_ci_high")]
    return [axis.column for axis in axes] + list(INFO_COLUMNS) + metric_columns


def table_row(axes: list[GridAxis], point: GridPoint, policy: str, scenario: str, metrics: dict) -> dict:
    """A row of robustness.csv / robustness.json as a mapping of ``columns(axes)``."""
    values = {axis.column: text for axis, text in zip(axes, point.texts)}
    values.update(policy=policy, scenario=scenario, **metrics)
    return {column: values[column] for column in columns(axes)}


def csv_table(axes: list[GridAxis], rows: list[dict]) -> str:
    """robustness.csv: one row per grid point (empty cells for non-finite numbers)."""
    header = columns(axes)
    return csv_text(header, [[row[c] for c in header] for row in rows])


def json_table(axes: list[GridAxis], points: list[GridPoint], rows: list[dict], meta: dict) -> str:
    """robustness.json (``etsac-robustness-v1``): ``meta``, the grid, and each row with the overrides it applied."""
    grid = [{"column": a.column, "values": list(a.texts), "is_range": a.is_range} for a in axes]
    entries = [{**row, "overrides": point.overrides} for row, point in zip(rows, points)]
    document = {"format": "etsac-robustness-v1", **meta, "grid": grid, "columns": columns(axes), "rows": entries}
    return json.dumps(plain_json(document), indent=2) + "\n"


def _rate(row: dict, name: str) -> str:
    value = row[name]
    return f"{100 * value:5.1f}% [{100 * row[name + '_ci_low']:4.1f}, {100 * row[name + '_ci_high']:5.1f}]"


def _mean(row: dict, name: str) -> str:
    value, low, high = row[name], row[name + "_ci_low"], row[name + "_ci_high"]
    if not math.isfinite(value):
        return "-"
    return f"{value:.3f}" + (f" [{low:.3f}, {high:.3f}]" if math.isfinite(low) else "")


def format_row(axes: list[GridAxis], row: dict) -> str:
    """A printed line per point: the grid values, success, collision, unsafe episodes, path ratio, return."""
    where = ", ".join(f"{axis.field}={row[axis.column]}" for axis in axes)
    return (
        f"{where}: success {_rate(row, 'success_rate')}  collision {_rate(row, 'collision_rate')}  "
        f"unsafe {_rate(row, 'unsafe_episode_rate')}  path ratio {_mean(row, 'path_ratio_mean')}  "
        f"return {_mean(row, 'return_mean')}"
    )
