"""Does the difficulty score order the benchmark's cells as a potential field finds them? Per family
and tier, the layouts' mean score against APF's success (docs/benchmark.md, "Difficulty").

    python experiments/benchmark/difficulty_check.py                    # APF on the splits of 3 scenarios
    python experiments/benchmark/difficulty_check.py --scenario static2d
    python experiments/benchmark/difficulty_check.py --evaluation <out> # an etsac.evaluate output, bench:
    python experiments/benchmark/difficulty_check.py --draws 10 --candidates  # the training generator

APF runs in-process through ``etsac.evaluation.evaluate_policy`` (as ``python -m etsac.evaluate
policy=apf scenario=<s> layouts=bench:<s>``), one episode per layout; ``--evaluation`` reads such a
run's episodes.csv instead (of any policy: the success is then that policy's). Printed: a table per
scenario (cell: mean score / APF's success), Spearman's rho over the cells of each scenario and of
the 2D scenarios' cells together (ranks with ties averaged, ``rank_correlation.py``), and whether
APF's success falls from easy to hard in every family. ``--candidates`` adds rho for the score with
each candidate sixth term in place of the trap depth. ``--draws N`` replaces the splits by N layouts
per cell from the training generator (stream seeds 0..N-1, each checked by the oracle, which gives
its step limit and metrics).
"""

from __future__ import annotations

import argparse
import csv
import json
import math
import sys
from pathlib import Path

import numpy as np
import torch

from etsac.evaluation.policy_evaluation import evaluate_policy
from etsac.evaluation.sources import baseline_source
from etsac.sim import scenario_config
from etsac.sim.layouts.families.family import TIERS
from etsac.sim.layouts.families.registry import bench_families
from etsac.sim.layouts.families.splits import SCENARIOS, parse_spec, split_layouts, split_scenario
from etsac.sim.layouts.random_layouts import sample_scenes
from etsac.sim.layouts.scene import layouts_from_scene
from etsac.sim.planning import OracleConfig, oracle_check
from etsac.sim.planning.metrics import score_terms
from etsac.sim.planning.occupancy import occupancy_grid
from etsac.sim.rng import stream_keys
from etsac.sim.task.terminal import Outcome

sys.path.insert(0, str(Path(__file__).resolve().parent))
from rank_correlation import spearman  # noqa: E402

BARN = ("closest_obstacle", "average_visibility", "dispersion", "characteristic_dimension", "tortuosity")
CANDIDATES = {  # the sixth term of the score (weight 1, as each of BARN's five)
    "BARN's five alone": None,
    "+ detour (1 - 1 / tortuosity once more)": "detour",
    "+ blocked share of the straight line": "blocked",
    "+ trap depth (the shipped score)": "trap_depth",
}
DEFAULT_SCENARIOS = ("static2d", "dynamic2d", "dynamic3d")


def blocked_share(layout, cfg, clearance: float) -> float:
    """The share of the straight start-target segment's points (one per grid cell) within ``clearance``
    of a static obstacle or a wall: occupancy-grid cells at the planner's resolution."""
    resolution = OracleConfig().resolution(layout.dim)
    grid = occupancy_grid(layout, cfg.area_max, clearance, resolution)
    start, target = np.asarray(layout.start_position), np.asarray(layout.target_center)
    count = max(2, math.ceil(np.linalg.norm(target - start) / resolution) + 1)
    points = start + np.linspace(0.0, 1.0, count)[:, None] * (target - start)
    return float(np.mean([grid.blocked[grid.cell_of(p)] for p in points]))


def candidate_scores(layout, cfg) -> dict[str, float]:
    """The score of ``layout`` with each candidate sixth term (``CANDIDATES``), from its stored metrics."""
    clearance = cfg.sensing.rho_c + OracleConfig().margin
    terms = score_terms(layout.metrics, clearance, cfg.sensing.rho_max)
    barn = sum(terms[k] for k in BARN)
    extra = {"detour": terms["tortuosity"], "trap_depth": terms["trap_depth"]}
    out = {}
    for label, term in CANDIDATES.items():
        if term is None:
            out[label] = barn / len(BARN)
        else:
            value = blocked_share(layout, cfg, clearance) if term == "blocked" else extra[term]
            out[label] = (barn + value) / (len(BARN) + 1)
    return out


_DRAWN: dict = {}  # (family, tier, count) -> layouts: a static family's draws serve static2d and dynamic2d


def drawn_layouts(family: str, tier: str, count: int) -> list:
    """``count`` training-generator layouts of a cell (stream seeds 0..count-1, first episode) that pass
    the oracle check, with its step limit and metrics."""
    if (family, tier, count) in _DRAWN:
        return _DRAWN[family, tier, count]
    cfg = split_scenario(family, tier)
    scene = sample_scenes(cfg, stream_keys(torch.arange(count)), torch.zeros(count, dtype=torch.int64))
    layouts = layouts_from_scene(scene, [f"{family}-{tier}-draw-{j:03d}" for j in range(count)])
    kept = []
    for lay, check in zip(layouts, oracle_check(layouts, cfg)):
        if check.passed:
            record = check.record.to_dict()
            lay.metrics, lay.step_limit, lay.family, lay.tier = record["metrics"], record["step_limit"], family, tier
            kept.append(lay)
    _DRAWN[family, tier, count] = kept
    return kept


def apf_successes(layouts: list, scenario: str) -> dict[str, list[bool]]:
    """APF's success per layout name, one episode each, in ``scenario`` (``etsac.evaluate``'s path)."""
    source = baseline_source("apf", scenario_config(scenario))
    run = evaluate_policy(
        source, None, episodes=0, layouts_path=Path(f"bench-{scenario}"), layouts=layouts, log=lambda line: None
    )
    return {e["name"]: [e["metrics"]["outcome"] == Outcome.success] for e in run.episodes}


def read_evaluation(folder: Path) -> tuple[str, str, list, dict[str, list[bool]]]:
    """(scenario, policy, layouts, successes per layout name: one per episode) of an ``etsac.evaluate``
    output on ``bench:`` splits."""
    summary = json.loads((folder / "summary.json").read_text())
    named = Path(str(summary.get("layouts") or "")).name
    if not named.startswith("bench-"):
        raise SystemExit(f"{folder} is not an evaluation on bench: splits (its layouts are {named or 'none'}).")
    spec = named[len("bench-") :].replace("-", "/")
    with open(folder / "episodes.csv", newline="") as handle:
        rows = [r for r in csv.DictReader(handle) if r["set"] == "layout"]
    success: dict[str, list[bool]] = {}
    for r in rows:
        success.setdefault(r["name"], []).append(r["outcome"] == Outcome.success.name)
    return summary["scenario"], summary.get("policy", "the policy"), split_layouts(spec), success


def cell_table(layouts, success: dict[str, list[bool]], with_candidates: bool) -> dict:
    """Per (family, tier): (mean score, success share over its episodes, {candidate: mean score}) of the
    layouts that ran (each layout's score counts once per episode)."""
    cells = {}
    for lay in layouts:
        if lay.name not in success:
            continue
        runs = success[lay.name]
        entry = cells.setdefault((lay.family, lay.tier), {"score": [], "success": [], "candidates": []})
        entry["score"] += [lay.metrics["score"]] * len(runs)
        entry["success"] += [float(r) for r in runs]
        if with_candidates:
            entry["candidates"] += [candidate_scores(lay, split_scenario(lay.family, lay.tier))] * len(runs)
    out = {}
    for cell, entry in cells.items():
        candidates = (
            {k: float(np.mean([c[k] for c in entry["candidates"]])) for k in CANDIDATES} if with_candidates else {}
        )
        out[cell] = (float(np.mean(entry["score"])), float(np.mean(entry["success"])), candidates)
    return out


def print_scenario(scenario: str, policy: str, cells: dict) -> None:
    families = [f for f in bench_families(*SCENARIOS[scenario]) if any((f, t) in cells for t in TIERS)]
    print(f"\n{scenario}: mean score / {policy}'s success per cell, {len(cells)} cells")
    print(f"\n| family | easy | medium | hard | {policy} falls from easy to hard |")
    print("|---|---|---|---|---|")
    falls_everywhere = True
    for family in families:
        row = [cells.get((family, t)) for t in TIERS]
        shown = [f"{c[0]:.3f} / {100 * c[1]:.0f}%" if c else "-" for c in row]
        falls = row[0] is not None and row[2] is not None and row[0][1] > row[2][1]
        falls_everywhere &= falls
        print(f"| `{family}` | " + " | ".join(shown) + f" | {'yes' if falls else 'no'} |")
    rho = spearman([c[0] for c in cells.values()], [c[1] for c in cells.values()])
    where = "every family" if falls_everywhere else "not every family"
    print(
        f"\n{scenario}: Spearman rho (mean score, {policy}'s success) = {rho:+.3f} over {len(cells)} cells; "
        f"{policy}'s success falls from easy to hard in {where}."
    )


def print_correlations(by_scenario: dict, policy: str, with_candidates: bool) -> None:
    groups = dict(by_scenario)
    two_d = [s for s in by_scenario if SCENARIOS[s][0] == 2]
    if len(two_d) > 1:
        groups["2D together"] = [c for s in two_d for c in by_scenario[s].values()]
    groups = {k: (list(v.values()) if isinstance(v, dict) else v) for k, v in groups.items()}
    labels = list(CANDIDATES) if with_candidates else ["the score"]
    print(f"\nSpearman rho over the cells (mean score against {policy}'s success; cells in brackets):\n")
    print("| score | " + " | ".join(f"{g} ({len(c)})" for g, c in groups.items()) + " |")
    print("|---|" + "---|" * len(groups))
    for label in labels:
        values = [
            spearman([c[0] if label == "the score" else c[2][label] for c in cells], [c[1] for c in cells])
            for cells in groups.values()
        ]
        print(f"| {label} | " + " | ".join(f"{v:+.3f}" for v in values) + " |")


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument(
        "--scenario", action="append", choices=list(SCENARIOS), help="default: " + ", ".join(DEFAULT_SCENARIOS)
    )
    parser.add_argument("--evaluation", action="append", type=Path, help="an etsac.evaluate output folder (repeatable)")
    parser.add_argument(
        "--draws", type=int, default=0, help="N training-generator layouts per cell instead of the splits"
    )
    parser.add_argument("--family", action="append", help="only these families (default: every one)")
    parser.add_argument("--candidates", action="store_true", help="also rho with each candidate sixth term")
    args = parser.parse_args()
    torch.set_num_threads(1)
    if args.evaluation and (args.scenario or args.draws):
        parser.error("--evaluation reads its scenario and layouts from the folder: leave out --scenario and --draws.")
    if args.draws < 0:
        parser.error(f"--draws must be positive, got {args.draws}.")
    by_scenario, policies = {}, set()
    if args.evaluation:
        for folder in args.evaluation:
            scenario, policy, layouts, success = read_evaluation(folder)
            by_scenario[scenario] = cell_table(layouts, success, args.candidates)
            policies.add(policy)
    for scenario in [] if args.evaluation else args.scenario or DEFAULT_SCENARIOS:
        chosen = [(f, t) for f, t in parse_spec(scenario) if not args.family or f in args.family]
        if args.draws:
            layouts = [lay for f, t in chosen for lay in drawn_layouts(f, t, args.draws)]
        else:
            layouts = [lay for lay in split_layouts(scenario) if (lay.family, lay.tier) in chosen]
        by_scenario[scenario] = cell_table(layouts, apf_successes(layouts, scenario), args.candidates)
        policies.add("APF")
    policy = " / ".join(sorted(policies))
    for scenario, cells in by_scenario.items():
        print_scenario(scenario, policy, cells)
    print_correlations(by_scenario, policy, args.candidates)


if __name__ == "__main__":
    main()
