"""The leaderboard's tables, figure and page section, from per-method evaluation results (benchmark.py).

A ``Row`` is one method: a baseline (one result) or a learned entry (one result per seed, a learner
of a study or a run). A ``Result`` holds what ``etsac.evaluate`` wrote for it on a scenario's split:
the metrics of each ``<family>/<tier>`` cell, those of the whole split, and each layout's outcome.
Shares across seeds are the mean over the seeds' own shares, with [min, max] from 2 seeds on and
rliable's IQM interval from 3 seeds on where ``rliable`` is importable
(``etsac.evaluation.aggregate``).
"""

from __future__ import annotations

import math
import os
from dataclasses import dataclass, field
from pathlib import Path

from etsac.evaluation.aggregate import across_seeds, iqm_intervals
from etsac.sim.layouts.families.family import TIERS

START = "<!-- leaderboard:start (written by experiments/reproduce/benchmark.py: edits between the markers are lost) -->"
END = "<!-- leaderboard:end -->"
START_PREFIX = "<!-- leaderboard:start"


class SectionError(ValueError):
    """The page's leaderboard markers cannot be used; the message says why, in one sentence."""


@dataclass
class Result:
    """One evaluation of one policy on a scenario's split (``etsac.evaluate``'s summary and episodes).

    ``cells``: ``"<family>/<tier>"`` -> summary metrics; ``whole``: the metrics over every episode;
    ``outcomes``: layout name -> outcome name (``success``, ``timeout``, ...)."""

    name: str
    cells: dict[str, dict]
    whole: dict
    outcomes: dict[str, str] = field(default_factory=dict)


@dataclass
class Row:
    """A method's row: ``label``, whether it is ``learned``, the ``command`` written next to it, and
    one ``Result`` per seed (a baseline: one)."""

    label: str
    learned: bool
    command: str
    results: list[Result]
    source: str = ""  # what to draw a GIF of: policy=<kind> or run=<learner> (per result for learned rows)
    note: str = ""  # a kept row's recorded note on its runs (row_records.py)
    kept: str = ""  # the day a kept row was evaluated ("": evaluated by this run)


def values(row: Row, cell: str | None, key: str) -> list[float]:
    """``key`` of every seed of ``row`` in ``cell`` (``None``: the whole split); nan where absent."""
    out = []
    for result in row.results:
        metrics = result.whole if cell is None else result.cells.get(cell, {})
        value = metrics.get(key)
        out.append(float(value) if isinstance(value, (int, float)) else math.nan)  # null in JSON: nan
    return out


def mean(numbers: list[float]) -> float:
    return across_seeds(numbers)["mean"]


def family_mean(row: Row, family: str, key: str) -> list[float]:
    """Per seed, the mean of ``key`` over the family's tiers (cells of equal size: the pooled value)."""
    per_tier = [values(row, f"{family}/{tier}", key) for tier in TIERS]
    return [mean([tier[i] for tier in per_tier]) for i in range(len(row.results))]


def percent(value: float, digits: int = 0) -> str:
    return f"{100 * value:.{digits}f}" if math.isfinite(value) else "-"


def number(value: float, fmt: str = "{:.2f}") -> str:
    return fmt.format(value) if math.isfinite(value) else "-"


def spread(numbers: list[float], scale: float, fmt: str, unit: str, iqm: dict | None) -> str:
    """``mean`` for one seed; ``mean [min, max]`` for more; ``; IQM x [low, high]`` where given."""
    stat = across_seeds(numbers)
    if not math.isfinite(stat["mean"]):
        return "-"
    text = fmt.format(scale * stat["mean"]) + unit

    def show(value: float) -> str:
        return fmt.format(scale * value)

    if stat["n"] > 1:
        text += f" [{show(stat['min'])}, {show(stat['max'])}]"
    if iqm and math.isfinite(iqm.get("iqm", math.nan)):
        text += f"; IQM {show(iqm['iqm'])}{unit} [{show(iqm['low'])}, {show(iqm['high'])}]"
    return text


def families_of(cells: list[str]) -> list[str]:
    return list(dict.fromkeys(cell.split("/")[0] for cell in cells))


def success_table(rows: list[Row], cells: list[str]) -> str:
    """Rows: methods; columns: families, each ``easy / medium / hard`` success in % (mean over seeds), and
    the whole split."""
    families = families_of(cells)
    header = ["method"] + [f"`{f}`" for f in families] + ["all"]
    lines = ["| " + " | ".join(header) + " |", "|" + "---|" * len(header)]
    for row in rows:
        entries = [f"`{row.label}`" + (f" ({len(row.results)} seeds)" if row.learned else "")]
        for family in families:
            tiers = [f"{family}/{t}" for t in TIERS if f"{family}/{t}" in cells]
            entries.append(" / ".join(percent(mean(values(row, c, "success_rate"))) for c in tiers))
        entries.append(percent(mean(values(row, None, "success_rate")), 1))
        lines.append("| " + " | ".join(entries) + " |")
    return "\n".join(lines)


WHOLE_METRICS = (
    ("success_rate", "success", 100.0, "{:.1f}", "%"),
    ("collision_rate", "collision", 100.0, "{:.1f}", "%"),
    ("timeout_rate", "timeout", 100.0, "{:.1f}", "%"),
    ("out_of_area_rate", "out of area", 100.0, "{:.1f}", "%"),
    ("barn_score_mean", "BARN score", 1.0, "{:.3f}", ""),
    ("oracle_path_ratio_mean", "path / oracle", 1.0, "{:.2f}", ""),
    ("unsafe_step_fraction_success_mean", "unsafe steps (successes)", 100.0, "{:.1f}", "%"),
)


def whole_table(rows: list[Row], reps: int = 2000) -> str:
    """Rows: methods; columns: the metrics over the whole split and the row's command."""
    header = ["method"] + [label for _, label, *_ in WHOLE_METRICS] + ["command"]
    lines = ["| " + " | ".join(header) + " |", "|" + "---|" * len(header)]
    for row in rows:
        entries = [f"`{row.label}`"]
        for key, _, scale, fmt, unit in WHOLE_METRICS:
            numbers = values(row, None, key)
            iqm = None
            if row.learned and key in ("success_rate", "barn_score_mean"):
                iqm = (iqm_intervals({row.label: numbers}, reps) or {}).get(row.label)
            entries.append(spread(numbers, scale, fmt, unit, iqm))
        entries.append("`" + row.command.replace("|", "\\|") + "`")  # a pipe would end the cell
        lines.append("| " + " | ".join(entries) + " |")
    return "\n".join(lines)


def cell_entry(row: Row, cell: str) -> str:
    """``success/collision/timeout · score · path · unsafe%`` of one method in one cell (means over seeds)."""
    rates = "/".join(percent(mean(values(row, cell, f"{r}_rate"))) for r in ("success", "collision", "timeout"))
    score = number(mean(values(row, cell, "barn_score_mean")))
    path = number(mean(values(row, cell, "oracle_path_ratio_mean")))
    unsafe = mean(values(row, cell, "unsafe_step_fraction_success_mean"))
    return f"{rates} · {score} · {path} · {percent(unsafe)}{'%' if math.isfinite(unsafe) else ''}"


def cell_table(rows: list[Row], cells: list[str]) -> str:
    """Rows: the ``<family>/<tier>`` cells; columns: methods (``cell_entry``)."""
    header = ["cell"] + [f"`{row.label}`" for row in rows]
    lines = ["| " + " | ".join(header) + " |", "|" + "---|" * len(header)]
    for cell in cells:
        lines.append("| " + " | ".join([f"`{cell}`"] + [cell_entry(row, cell) for row in rows]) + " |")
    return "\n".join(lines)


def method_colors(count: int) -> list[tuple]:
    """A colour per method, all distinct: matplotlib's ten-colour cycle (tab10) up to ten methods, tab20
    (its pairs, dark then light) up to twenty, then evenly spaced hues."""
    from matplotlib import colormaps

    if count <= 10:
        return [colormaps["tab10"](i) for i in range(count)]
    if count <= 20:
        return [colormaps["tab20"](i) for i in range(count)]
    return [colormaps["hsv"](i / count) for i in range(count)]


def success_figure(rows: list[Row], cells: list[str], title: str):
    """Success per family (tiers pooled): a bar group per family, a bar per method (learned: the mean
    over seeds with a [min, max] line)."""
    from matplotlib.figure import Figure

    families = families_of(cells)
    fig = Figure(figsize=(2.0 + 0.9 * len(families) * max(1.0, len(rows) / 5), 3.8), layout="constrained")
    ax = fig.subplots()
    width = 0.8 / max(1, len(rows))
    colors = method_colors(len(rows))
    for i, row in enumerate(rows):
        per_seed = [family_mean(row, f, "success_rate") for f in families]
        heights = [100 * mean(s) for s in per_seed]
        x = [j - 0.4 + width * (i + 0.5) for j in range(len(families))]
        ax.bar(x, [h if math.isfinite(h) else 0.0 for h in heights], width, label=row.label, color=colors[i])
        if row.learned and len(row.results) > 1:  # the seeds' range
            low = [100 * across_seeds(s)["min"] for s in per_seed]
            high = [100 * across_seeds(s)["max"] for s in per_seed]
            ax.vlines(x, low, high, color="black", lw=1)
    ax.set_xticks(range(len(families)))
    ax.set_xticklabels(families, fontsize=8, rotation=20)
    ax.set_ylabel("success (%), tiers pooled")
    ax.set_ylim(0, 105)
    ax.grid(axis="y", alpha=0.3)
    ax.legend(fontsize=7, ncols=min(len(rows), 7), loc="upper center", bbox_to_anchor=(0.5, -0.18))
    ax.set_title(title, fontsize=9)
    return fig


def relative(path: Path, page: Path) -> str:
    """``path`` as a link from ``page``'s folder (forward slashes)."""
    return Path(os.path.relpath(Path(path).resolve(), Path(page).resolve().parent)).as_posix()


def replace_section(text: str, body: str) -> str:
    """``text`` with what lies between its two leaderboard markers replaced by ``body``; a page without
    them gains a ``## Leaderboard`` section at its end. Raises ``SectionError`` for a lone or repeated marker."""
    starts = [i for i, line in enumerate(text.splitlines()) if line.startswith(START_PREFIX)]
    ends = [i for i, line in enumerate(text.splitlines()) if line.strip() == END]
    if not starts and not ends:
        return text.rstrip("\n") + "\n\n## Leaderboard\n\n" + START + "\n" + body.strip("\n") + "\n" + END + "\n"
    if len(starts) != 1 or len(ends) != 1 or ends[0] < starts[0]:
        raise SectionError(
            f"the page must hold the line '{START_PREFIX} ...' once and '{END}' once after it "
            f"(found {len(starts)} and {len(ends)}); mend the markers or remove both."
        )
    lines = text.splitlines(keepends=True)
    kept_end = "".join(lines[ends[0] :])
    return "".join(lines[: starts[0]]) + START + "\n" + body.strip("\n") + "\n" + kept_end
