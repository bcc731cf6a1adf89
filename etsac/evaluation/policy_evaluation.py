"""One evaluation of one policy: random held-out episodes and/or a layout suite, summarised and written.

``evaluate_policy(source, out, ...)`` is what ``python -m etsac.evaluate run=... / checkpoint=... /
policy=...`` runs once its arguments are read (``etsac.evaluate``), callable from Python with a
``PolicySource`` (``etsac.evaluation.sources.policy_source``). Each random episode is the first
episode of one vehicle of a batch on the evaluation seed stream (``etsac.evaluation.rollout``);
each layout of a suite runs ``episodes_per_layout`` times. Results: summary.json, summary.csv and
episodes.csv in ``out`` (``etsac.evaluation.report.write_results``).
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass, field
from pathlib import Path

import torch

from etsac.evaluation.argument_rules import check_count, check_distance, check_seed
from etsac.evaluation.evaluation_size import check_size
from etsac.evaluation.families import family_cells, family_table, label_rows, random_family_cells
from etsac.evaluation.metadata import evaluation_metadata
from etsac.evaluation.metrics import benchmark_metrics, episode_metrics, summarize
from etsac.evaluation.oracle_reference import layout_difficulty, oracle_reference
from etsac.evaluation.report import episode_rows, format_table, write_results
from etsac.evaluation.rollout import EVAL_SEED_OFFSET, iter_episodes
from etsac.evaluation.sources import PolicySource
from etsac.sim import load_layouts, scenario_config
from etsac.sim.config.scenario import ScenarioConfig
from etsac.sim.layouts.layout import check_layout


@dataclass
class Evaluation:
    """What ``evaluate_policy`` measured: one ``{"set", "name", "metrics"}`` entry per evaluated set
    (``results``), one entry per episode (``episodes``), the provenance (``meta``) and the files written."""

    results: list[dict]
    episodes: list[dict]
    meta: dict
    paths: list[Path] = field(default_factory=list)


def summarize_batches(batches, scenario: ScenarioConfig, safe_distance: float | None = None) -> dict:
    """The per-episode metrics (name -> (E,) CPU tensor) of several rollout batches, concatenated
    (``safe_distance``: rho_s in m judging unsafe steps, ``episode_metrics``)."""
    parts = []
    for batch in batches:  # each batch's records are dropped once measured (a clone holds no view of them)
        metrics = episode_metrics(batch, scenario.sensing.rho_c, scenario.integration.control_period, safe_distance)
        parts.append({k: v.cpu().clone() for k, v in metrics.items()})
    return {k: torch.cat([p[k] for p in parts]) for k in parts[0]}


def evaluate_policy(
    source: PolicySource,
    out: Path | None,
    episodes: int = 1000,
    layouts_path: Path | None = None,
    episodes_per_layout: int = 1,
    seed: int = 0,
    batch: int = 1000,
    device: str = "cpu",
    safe_distance: float | None = None,
    command: str = "etsac.evaluation.evaluate_policy",
    log: Callable[[str], None] = print,
    layouts: list | None = None,
) -> Evaluation:
    """Evaluate ``source`` on ``episodes`` random episodes of ``seed`` and the suite at ``layouts_path``.

    Raises ``UsageError`` before any episode runs when the episodes' records would not fit in memory
    (``etsac.evaluation.evaluation_size``).

    Args:
        out: the folder of summary.json, summary.csv and episodes.csv; ``None`` writes nothing.
        episodes: random evaluation episodes (0 with a suite: the suite only).
        layouts_path: a layout-suite YAML file (``etsac.sim.layouts.layout``), or ``None``; with
            ``layouts`` given, the path that names them (``bench-static2d-cup-hard`` for a frozen split).
        batch: vehicles stepped together. device: where the environment runs.
        safe_distance: rho_s (m) of Eq. (26) on the recorded clearances; ``None``: the scenario's E_r.
        command: recorded in the metadata. log: where the printed lines go (``print``).
    """
    check_count(episodes, "episodes", 0), check_count(episodes_per_layout, "episodes_per_layout")
    check_seed(seed), check_count(batch, "batch"), check_distance(safe_distance, "safe_distance")
    if layouts is None and layouts_path:
        layouts = load_layouts(layouts_path)
    scenario = source.scenario
    if layouts is not None:  # room for the suite's largest layout (empty slots change nothing)
        most = max(len(lay.obstacles) for lay in layouts)
        if most > scenario.obstacle_slots:
            scenario = scenario_config(scenario, max_obstacles=most)
        longest = max(lay.step_limit or 0 for lay in layouts)  # a layout's own step limit (the benchmark's)
        if longest > scenario.max_steps:
            scenario = scenario_config(scenario, max_steps=longest)
        for lay in layouts:
            check_layout(lay, scenario.dim, scenario.area_max, scenario.sensing.rho_c, scenario.obstacle_slots)
    suite_episodes = len(layouts) * episodes_per_layout if layouts is not None else 0
    what = "episodes" if not suite_episodes else "episodes_per_layout x layouts" + (" + episodes" if episodes else "")
    check_size(episodes + suite_episodes, batch, scenario, what)

    results, rows = [], []
    if episodes:
        batches = iter_episodes(scenario, source.factory, episodes, seed, None, batch, device)
        per = summarize_batches(batches, scenario, safe_distance)
        per |= benchmark_metrics(per, *oracle_reference([None] * episodes))  # no oracle record: nan
        results.append({"set": "random_layouts", "name": scenario.name, "metrics": summarize(per)})
        rows += episode_rows("random_layouts", [f"seed-{seed + j}" for j in range(episodes)], per)
        if scenario.layout.families:  # the benchmark's families: per family and tier too
            cells = random_family_cells(scenario, EVAL_SEED_OFFSET + seed, episodes)
            label_rows(rows[-episodes:], cells)
            results += [
                {"set": "family", "name": cell, "metrics": summarize({k: v[mine] for k, v in per.items()})}
                for cell, mine in cells.items()
            ]
    if layouts is not None:
        count = suite_episodes
        batches = iter_episodes(scenario, source.factory, count, seed, layouts, batch, device)
        per = summarize_batches(batches, scenario, safe_distance)
        episode_layouts = [layouts[j % len(layouts)] for j in range(count)]
        per |= benchmark_metrics(per, *oracle_reference(episode_layouts)) | layout_difficulty(episode_layouts)
        names = [layouts[j % len(layouts)].name for j in range(count)]
        for lay in layouts:
            mine = torch.tensor([n == lay.name for n in names])
            results.append(
                {"set": "layout", "name": lay.name, "metrics": summarize({k: v[mine] for k, v in per.items()})}
            )
        results.append({"set": "suite", "name": layouts_path.stem, "metrics": summarize(per)})
        rows += episode_rows("layout", names, per)
        cells = family_cells([layouts[j % len(layouts)] for j in range(count)])
        label_rows(rows[-count:], cells)
        results += [
            {"set": "family", "name": cell, "metrics": summarize({k: v[mine] for k, v in per.items()})}
            for cell, mine in cells.items()
        ]

    counts = {
        "random_episodes": episodes,
        "layouts": str(layouts_path) if layouts_path else None,
        "episodes_per_layout": episodes_per_layout if layouts else None,
    }
    meta = evaluation_metadata(source, command, seed, counts, safe_distance)
    log(f"policy: {source.label}   scenario: {scenario.name}   seed: {seed}")
    log(f"disturbance: {scenario.disturbance.describe()}")
    if safe_distance is not None:
        log(
            f"unsafe steps: clearance - rho_c <= {safe_distance:g} m (safe_distance), not the scenario's E_r "
            f"(rho_s = {scenario.sensing.rho_s:g} m)"
        )
    bench = layouts_path is not None and layouts_path.name.startswith("bench-")  # thousands of layouts: cells only
    log(format_table([r for r in results if r["set"] != "family" and not (bench and r["set"] == "layout")]))
    if any(r["set"] == "family" for r in results):
        log(family_table([r for r in results if r["set"] == "family"]))
    evaluation = Evaluation(results, rows, meta)
    if out is not None:
        evaluation.paths = write_results(Path(out), meta, results, rows)
        log("wrote " + ", ".join(str(p) for p in evaluation.paths))
    return evaluation
