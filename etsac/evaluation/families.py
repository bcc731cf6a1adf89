"""Results per layout family and tier (the benchmark's, docs/benchmark.md): which episodes belong to
which ``<family>/<tier>`` cell, and the table ``etsac.evaluate`` prints of them."""

from __future__ import annotations

import math

import torch

from etsac.sim.layouts.families.draw import family_of
from etsac.sim.layouts.families.family import TIERS
from etsac.sim.rng import stream_keys


def _cells(labels: list[tuple[str, str] | None]) -> dict[str, torch.Tensor]:
    """``{"<family>/<tier>": (E,) bool}`` in family order of first appearance, tiers easy to hard."""
    families = list(dict.fromkeys(f for f, _ in (x for x in labels if x is not None)))
    out = {}
    for family in families:
        for tier in TIERS:
            mine = torch.tensor([x == (family, tier) for x in labels])
            if bool(mine.any()):
                out[f"{family}/{tier}"] = mine
    return out


def family_cells(layouts) -> dict[str, torch.Tensor]:
    """The cells of E episodes run on ``layouts`` (E layouts, in episode order); layouts without a
    ``family`` and ``tier`` belong to none."""
    return _cells([(lay.family, lay.tier) if lay.family and lay.tier else None for lay in layouts])


def random_family_cells(scenario, first_seed: int, count: int) -> dict[str, torch.Tensor]:
    """The cells of ``count`` random episodes: episode j the first episode of stream seed
    ``first_seed + j`` (``etsac.evaluation.rollout``) in ``scenario`` (its ``layout.families``)."""
    keys = stream_keys(torch.arange(count, dtype=torch.int64) + first_seed)
    return _cells(family_of(scenario, keys, torch.zeros(count, dtype=torch.int64)))


def family_table(results: list[dict]) -> str:
    """One line per ``{"set": "family", "name", "metrics"}`` result: success / collision / timeout
    rates, the unsafe steps' share (all episodes), and against the oracle's records: the BARN score
    (all episodes), the path over the oracle's and the unsafe steps' share of the successes."""
    header = (
        f"{'family/tier':24s} {'episodes':>8s} {'success':>8s} {'collision':>9s} {'timeout':>8s} {'unsafe':>7s}"
        f" {'score':>6s} {'path/oracle':>11s} {'unsafe|success':>14s}"
    )
    lines = ["== per family and tier", header]
    for r in results:
        m = r["metrics"]
        lines.append(
            f"{r['name']:24s} {m['episodes']:8d} {100 * m['success_rate']:7.1f}% {100 * m['collision_rate']:8.1f}% "
            f"{100 * m['timeout_rate']:7.1f}% {100 * m['unsafe_step_fraction_mean']:6.1f}%"
            f" {_number(m.get('barn_score_mean'), '{:6.3f}', 6)}"
            f" {_number(m.get('oracle_path_ratio_mean'), '{:11.2f}', 11)}"
            f" {_number(m.get('unsafe_step_fraction_success_mean'), '{:13.1%}', 14)}"
        )
    return "\n".join(lines)


def _number(value, fmt: str, width: int) -> str:
    """``value`` in ``fmt``, or ``-`` right-aligned in ``width`` where it is missing or not finite."""
    return fmt.format(value) if isinstance(value, (int, float)) and math.isfinite(value) else "-".rjust(width)


def label_rows(rows: list[dict], cells: dict[str, torch.Tensor]) -> None:
    """Give each of the E episode rows (``report.episode_rows``) of ``cells`` its ``family`` and
    ``tier`` (the columns episodes.csv then gains), in place."""
    for name, mine in cells.items():
        family, tier = name.split("/")
        for i in mine.nonzero()[:, 0].tolist():
            rows[i]["family"], rows[i]["tier"] = family, tier
