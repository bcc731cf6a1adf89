"""The oracle's reference of each episode's layout: what a benchmark split stores (OT and the driven
path length, ``Layout.oracle``; the difficulty metrics, ``Layout.metrics``), as the tensors
``etsac.evaluation.metrics.benchmark_metrics`` takes and the per-episode difficulty columns."""

from __future__ import annotations

import math
from collections.abc import Sequence

import torch

from etsac.sim.layouts.layout import Layout


def oracle_reference(layouts: Sequence[Layout | None]) -> tuple[torch.Tensor, torch.Tensor]:
    """(optimal_time (E,) s, driven_length (E,) m) of E episodes, one layout each (``None``: a random
    episode): the oracle record's ``optimal_time`` (OT = driven length / v_max) and ``driven_length``,
    nan where a layout stores no record (a user's file, the paper's suite)."""

    def stored(layout: Layout | None, key: str) -> float:
        record = (layout.oracle if layout is not None else None) or {}
        value = record.get(key)
        return float(value) if isinstance(value, (int, float)) and not isinstance(value, bool) else math.nan

    time = torch.tensor([stored(lay, "optimal_time") for lay in layouts], dtype=torch.float64)
    length = torch.tensor([stored(lay, "driven_length") for lay in layouts], dtype=torch.float64)
    return time, length


DIFFICULTY_COLUMNS = {"difficulty": "score", "trap_depth": "trap_depth"}  # episodes.csv column: stored key


def layout_difficulty(layouts: Sequence[Layout | None]) -> dict[str, torch.Tensor]:
    """Per episode (E,), the difficulty its layout stores (``Layout.metrics``, docs/environment.md):
    ``difficulty``, the combined score, and ``trap_depth`` (m); nan where a layout stores none."""

    def stored(layout: Layout | None, key: str) -> float:
        metrics = (layout.metrics if layout is not None else None) or {}
        value = metrics.get(key)
        return float(value) if isinstance(value, (int, float)) and not isinstance(value, bool) else math.nan

    return {
        column: torch.tensor([stored(lay, key) for lay in layouts], dtype=torch.float64)
        for column, key in DIFFICULTY_COLUMNS.items()
    }
