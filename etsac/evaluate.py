"""``python -m etsac.evaluate``: evaluate a trained policy or a baseline (docs/evaluation.md).

Examples::

    python -m etsac.evaluate run=outputs/2026-01-01/12-00-00            # 1,000 random episodes of latest.pt
    python -m etsac.evaluate run=outputs/2026-01-01/12-00-00 which=best # the checkpoint chosen during training
    python -m etsac.evaluate checkpoint=best.pt layouts=suite.yaml       # a layout suite only
    python -m etsac.evaluate policy=apf scenario=dynamic2d layouts=suite:dynamic2d   # the shipped suite
    python -m etsac.evaluate policy=apf scenario=static2d episodes=200 apf.repulsion=2
    python -m etsac.evaluate policy=random scenario=dynamic3d out=results/random3d
    python -m etsac.evaluate policy=sb3 model=runs/sb3/model.zip scenario=static2d   # pip install 'etsac[bench]'
    python -m etsac.evaluate sweep=multirun/2026-01-01/12-00-00   # every run of a sweep, across seeds
    python -m etsac.evaluate run=outputs/... grid.scenario.sensing.rho_max=3,5,7   # a robustness grid

Each random episode is the first episode of one vehicle of a batch on the evaluation seed stream
(``etsac.evaluation.rollout``); each layout of a suite runs ``episodes_per_layout`` times. The
deterministic policy a = tanh(mu) is used for checkpoints; of a run directory, ``run=`` and
``sweep=`` both take ``checkpoints/latest.pt`` (the final policy) unless ``which=best`` is given.
Results are printed and written to ``out`` as summary.json, summary.csv and episodes.csv; a grid
(one or two ``grid.scenario.<field>=`` keys, ``etsac.evaluation.robustness``) writes
robustness.csv and robustness.json instead. User errors exit with status 2.
"""

from __future__ import annotations

import hashlib
import json
import math
import sys
from pathlib import Path

import torch
import yaml

import etsac
from etsac.atomic import atomic_write_text
from etsac.command_line import Option, UsageError, parse, run_cli, usage
from etsac.evaluation import aggregate, robustness
from etsac.evaluation.families import family_cells, family_table, label_rows, random_family_cells
from etsac.evaluation.metrics import episode_metrics, summarize
from etsac.evaluation.report import episode_rows, format_table, plural, write_results
from etsac.evaluation.rollout import EVAL_SEED_OFFSET, run_episodes
from etsac.evaluation.sources import POLICY_OPTIONS, layout_source, policy_source
from etsac.policy import load_policy
from etsac.sim import scenario_config
from etsac.sim.layouts.layout import check_layout

CONFIG = "evaluate"  # the config Hydra composes: cli/evaluate, OPTIONS with their defaults
OPTIONS = POLICY_OPTIONS + [
    Option(
        "sweep",
        str,
        None,
        "a Hydra multirun (or any folder of runs): evaluate every run's <which>.pt, aggregate across seeds",
    ),
    Option("reevaluate", bool, False, "with sweep=: evaluate again even where an evaluation of the same size exists"),
    Option("unfinished", bool, False, "with sweep=: include runs still training or stopped early (default: skip them)"),
    Option("episodes", int, 1000, "random evaluation episodes; default 0 when layouts= is given"),
    Option(
        "layouts", str, None, "layout-suite YAML file (format: etsac.sim.layouts.layout), or suite:<scenario> (shipped)"
    ),
    Option("episodes_per_layout", int, 1, "episodes run on each layout of the suite"),
    Option("seed", int, 0, f"evaluation seed: episode j uses simulator seed {EVAL_SEED_OFFSET} + seed + j"),
    Option("batch", int, 1000, "vehicles stepped together (memory vs speed)"),
    Option("device", str, "cpu", "torch device for the environment and the policy"),
    Option("out", str, None, "output folder (default <run dir>/evaluation/, else evaluation/<policy>-<scenario>/)"),
    Option("threads", int, 1, "torch intra-op threads"),
    Option(
        "safe_distance",
        float,
        None,
        "count unsafe steps and safe successes by this rho_s (m) of Eq. (26) on the recorded "
        "clearances instead of the scenario's E_r, e.g. 3 (the paper's) for a policy trained with another "
        "scenario.sensing.rho_s",
    ),
]
PREFIXES = ("scenario", "apf")
GRID = "grid"  # grid.scenario.<field>=v1,v2,...: kept as text (etsac.evaluation.robustness reads it)
SUMMARY = "Evaluate a policy (run dir / checkpoint) or a baseline (policy=apf|random) on seeded episodes."


def _summarize(batches, scenario, safe_distance: float | None = None) -> dict:
    """Concatenate the per-episode metrics of several rollout batches (``safe_distance``: ``episode_metrics``)."""
    parts = [
        episode_metrics(b, scenario.sensing.rho_c, scenario.integration.control_period, safe_distance) for b in batches
    ]
    return {k: torch.cat([p[k].cpu() for p in parts]) for k in parts[0]}


def main(argv: list[str]) -> int:
    if any(a in ("-h", "--help", "help") for a in argv):
        print(
            usage("etsac.evaluate", SUMMARY, OPTIONS, PREFIXES)
            + f"\n  {GRID}.scenario.<field>=<v1,v2,...>  evaluate at every value (one or two keys: robustness.csv)"
        )
        return 0
    values, given, nested = parse(argv, CONFIG, OPTIONS, PREFIXES, verbatim=(GRID,))
    torch.set_num_threads(max(1, values["threads"]))
    if nested[GRID]:
        return grid_main(values, given, nested, argv)
    if values["sweep"]:
        return sweep_main(values, given, nested)
    device = values["device"]
    _check_counts(values)
    layouts_path, layouts = layout_source(values["layouts"]) if values["layouts"] else (None, None)
    episodes = values["episodes"] if (layouts is None or "episodes" in given) else 0
    if episodes < 0:
        raise UsageError(f"episodes must be non-negative, got {episodes}.")
    if episodes == 0 and layouts is None:
        raise UsageError("nothing to evaluate: episodes=0 and no layouts= file.")

    source = policy_source(values, given, nested["scenario"], nested["apf"], device=device, load=load_policy)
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

    results, rows = [], []
    seed, batch, safe = values["seed"], values["batch"], values["safe_distance"]
    if episodes:
        per = _summarize(run_episodes(scenario, source.factory, episodes, seed, None, batch, device), scenario, safe)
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
        count = len(layouts) * values["episodes_per_layout"]
        per = _summarize(run_episodes(scenario, source.factory, count, seed, layouts, batch, device), scenario, safe)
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

    out = Path(values["out"]) if values["out"] else default_out(source, values, _fixed(nested), episodes, layouts_path)
    meta = {
        "etsac_version": etsac.__version__,
        "command": "python -m etsac.evaluate " + " ".join(argv),
        "policy": source.label,
        "policy_kind": source.kind,
        "scenario": scenario.name,
        "dim": scenario.dim,
        "disturbance": scenario.disturbance.changed(),
        "checkpoint": str(source.checkpoint) if source.checkpoint else None,
        "seed": seed,
        "eval_seed_offset": EVAL_SEED_OFFSET,
        "random_episodes": episodes,
        "layouts": str(layouts_path) if layouts_path else None,
        "episodes_per_layout": values["episodes_per_layout"] if layouts else None,
        "confidence": 0.95,
        "safe_distance": safe,  # None: unsafe steps are the scenario's E_r
        "deterministic_policy": source.kind == "sac",
        **(source.details or {}),
    }
    print(f"policy: {source.label}   scenario: {scenario.name}   seed: {seed}")
    print(f"disturbance: {scenario.disturbance.describe()}")
    if safe is not None:
        print(
            f"unsafe steps: clearance - rho_c <= {safe:g} m (safe_distance), not the scenario's E_r "
            f"(rho_s = {scenario.sensing.rho_s:g} m)"
        )
    bench = bool(values["layouts"]) and values["layouts"].startswith("bench:")  # thousands of layouts: cells only
    print(format_table([r for r in results if r["set"] != "family" and not (bench and r["set"] == "layout")]))
    if any(r["set"] == "family" for r in results):
        print(family_table([r for r in results if r["set"] == "family"]))
    paths = write_results(out, meta, results, rows)
    print("wrote " + ", ".join(str(p) for p in paths))
    return 0


def _check_counts(values: dict) -> None:
    """``which``, ``batch`` and ``episodes_per_layout`` of a single evaluation or a grid."""
    if values["which"] not in ("best", "latest"):
        raise UsageError(f"which must be best or latest, got '{values['which']}'.")
    for name in ("batch", "episodes_per_layout"):
        if values[name] < 1:
            raise UsageError(f"{name} must be at least 1, got {values[name]}.")
    safe = values.get("safe_distance")
    if safe is not None and not (safe >= 0 and math.isfinite(safe)):
        raise UsageError(f"safe_distance must be a distance of at least 0 m, got {safe}.")


def _fixed(nested: dict) -> dict:
    """The ``scenario.*`` / ``apf.*`` overrides (what a folder name's digest covers), without the grid."""
    return {k: nested[k] for k in PREFIXES}


def grid_main(values: dict, given: set[str], nested: dict, argv: list[str]) -> int:
    """``grid.scenario.<field>=v1,v2,...``: evaluate one policy at every grid point; robustness.csv / .json.

    Every point is the policy source of a plain evaluation with ``scenario.<field>=<value>`` added
    to the command line's own overrides (``policy_source``), run by ``run_episodes`` on the same
    ``episodes`` evaluation episodes of ``seed``. All points are built (and so validated) before
    any of them runs.
    """
    first = next(iter(nested[GRID]))
    clash = sorted(given & {"sweep", "layouts"})
    if clash:
        raise UsageError(
            f"{GRID}.{first}= evaluates one policy on random episodes and cannot be combined with "
            f"{' or '.join(c + '=' for c in clash)}."
        )
    _check_counts(values)
    episodes, seed, batch, device = values["episodes"], values["seed"], values["batch"], values["device"]
    if episodes < 1:
        raise UsageError(f"a grid needs episodes of at least 1, got {episodes}.")
    base = policy_source(values, given, nested["scenario"], nested["apf"], device=device, load=load_policy)
    axes = robustness.parse_grid(nested[GRID], base.scenario, nested["scenario"])
    points = robustness.grid_points(axes)
    sources = []
    for point in points:
        overrides = robustness.merge_overrides(nested["scenario"], point.overrides)
        try:
            sources.append(policy_source(values, given, overrides, nested["apf"], device=device, load=load_policy))
        except ValueError as err:  # scenario_config's validation, or the policy's dimension check
            raise UsageError(f"grid point {point.describe(axes)}: {' '.join(str(err).split())}") from None

    out = Path(values["out"]) if values["out"] else default_out(base, values, _fixed(nested), episodes, None, axes)
    print(
        f"policy: {base.label}   scenario: {base.scenario.name}   seed: {seed}   "
        f"{plural(len(points), 'grid point')} x {plural(episodes, 'episode')}"
    )
    rows = []
    for i, (point, source) in enumerate(zip(points, sources)):
        per = _summarize(
            run_episodes(source.scenario, source.factory, episodes, seed, None, batch, device),
            source.scenario,
            values["safe_distance"],
        )
        rows.append(
            robustness.table_row(axes, point, source.label, source.scenario.name, robustness.point_metrics(per))
        )
        print(f"[{i + 1}/{len(points)}] {robustness.format_row(axes, rows[-1])}")
    meta = {
        "etsac_version": etsac.__version__,
        "command": "python -m etsac.evaluate " + " ".join(argv),
        "arguments": {
            "given": {k: values[k] for k in sorted(given)},
            "scenario": nested["scenario"],
            "apf": nested["apf"],
            GRID: nested[GRID],
        },
        "policy": base.label,
        "policy_kind": base.kind,
        "scenario": base.scenario.name,
        "dim": base.scenario.dim,
        "disturbance": base.scenario.disturbance.changed(),  # besides the grid's fields
        "checkpoint": str(base.checkpoint) if base.checkpoint else None,
        "seed": seed,
        "eval_seed_offset": EVAL_SEED_OFFSET,
        "episodes": episodes,
        "confidence": 0.95,
        "safe_distance": values["safe_distance"],
        "rate_interval": "wilson",
        "mean_interval": "normal approximation",
        "deterministic_policy": base.kind == "sac",
        **(base.details or {}),
    }
    paths = [
        atomic_write_text(out / "robustness.csv", robustness.csv_table(axes, rows)),
        atomic_write_text(out / "robustness.json", robustness.json_table(axes, points, rows, meta)),
    ]
    print("wrote " + ", ".join(str(p) for p in paths))
    return 0


def sweep_main(values: dict, given: set[str], nested: dict) -> int:
    """``sweep=<dir>``: evaluate every run below it (or reuse), then aggregate the groups across seeds."""
    clash = sorted(given & {"run", "checkpoint", "policy", "model", "layouts", "scenario"}) + sorted(
        k for k, v in nested.items() if v
    )
    if clash:
        raise UsageError(f"sweep= evaluates each run on its own scenario; drop {', '.join(clash)}.")
    sweep = Path(values["sweep"])
    if not sweep.is_dir():
        raise UsageError(f"sweep '{sweep}' is not a directory.")
    runs = aggregate.find_runs(sweep)
    if not runs:
        raise UsageError(f"no training run (a folder with config.yaml and checkpoints/) below '{sweep}'.")
    which = values["which"]  # latest unless given, as for run=
    episodes, seed, safe = values["episodes"], values["seed"], values["safe_distance"]
    _check_counts(values)
    found = []
    for run in runs:
        state = aggregate.run_state(run)
        if state != "finished" and not values["unfinished"]:
            print(f"skipping {run}: {state} (unfinished=true includes it)")
            continue
        name = f"{which}-{episodes}ep-seed{seed}" + ("" if safe is None else f"-safe{safe:g}")  # evaluation_name's
        out = run / "evaluation" / name
        summary_path = out / "summary.json"
        if values["reevaluate"] or not summary_path.is_file():
            print(f"evaluating {run} ({which}.pt, {plural(episodes, 'episode')})")
            main(
                [
                    f"run={run}",
                    f"which={which}",
                    f"episodes={episodes}",
                    f"seed={seed}",
                    f"out={out}",
                    f"batch={values['batch']}",
                    f"device={values['device']}",
                    f"threads={values['threads']}",
                ]
                + ([] if safe is None else [f"safe_distance={safe:g}"])
            )
        else:
            print(f"reusing {summary_path}")
        summary = json.loads(summary_path.read_text())
        config = yaml.safe_load((run / "config.yaml").read_text())
        overrides, run_seed = aggregate.run_overrides(run, config)
        metrics = {
            k: math.nan if v is None else v for k, v in summary["results"][0]["metrics"].items()
        }  # JSON null = nan
        metrics.update(aggregate.curve_metrics(run))
        found.append((run, overrides, config["scenario"]["name"], run_seed, metrics))
    if not found:
        raise UsageError(f"no finished run below '{sweep}' (unfinished=true includes runs still training).")
    labels = aggregate.group_labels([f[1] for f in found])
    records = [aggregate.RunRecord(run, label, name, s, m) for (run, _, name, s, m), label in zip(found, labels)]
    rows = aggregate.aggregate(records)
    target = Path(values["out"]) if values["out"] else sweep / "aggregate"
    meta = {
        "command": "python -m etsac.evaluate " + " ".join(f"{k}={values[k]}" for k in sorted(given)),
        "which": which,
        "episodes": episodes,
        "seed": seed,
        "eval_seed_offset": EVAL_SEED_OFFSET,
        "safe_distance": safe,
        "rliable": rows[0]["success_rate"].get("iqm") is not None,
    }
    table = aggregate.markdown_table(rows)
    atomic_write_text(target / "aggregate.md", table)
    atomic_write_text(target / "aggregate.csv", aggregate.csv_text(rows))
    atomic_write_text(target / "aggregate.json", aggregate.json_text(rows, meta))
    aggregate.figure(rows, records, target / "aggregate.png")
    print(table)
    if not meta["rliable"]:
        print("(pip install 'etsac[stats]' adds rliable's IQM with 95% intervals)")
    print(f"wrote {target}/aggregate.md, aggregate.csv, aggregate.json, aggregate.png")
    return 0


def evaluation_name(
    source,
    which: str,
    episodes: int,
    seed: int,
    layouts_path: Path | None = None,
    nested: dict | None = None,
    grid: list | None = None,
    disturbance: str | None = None,
    safe_distance: float | None = None,
) -> str:
    """The folder name of an evaluation: what was evaluated, on how many episodes, seed, suite, overrides.

    ``latest-1000ep-seed0`` for a run's latest.pt on 1,000 random episodes; a layout suite adds
    ``-<suite file stem>``, ``disturbance=<set>`` ``-dist-<set>``, ``safe_distance=3`` ``-safe3``, scenario or
    APF overrides a short digest of them (``-o1a2b3c4d``), a
    robustness grid (``robustness.GridAxis`` list) ``-grid-<last part of each field>-g<digest of
    its keys and values>`` (``-grid-rho_max-g1a2b3c4d``).
    """
    parts = []
    if source.kind == "sac":
        parts.append(which if source.run_dir is not None else Path(source.checkpoint).stem)
    parts += [f"{episodes}ep", f"seed{seed}"]
    if layouts_path is not None:
        parts.append(layouts_path.stem)
    if disturbance is not None:
        parts.append(f"dist-{disturbance}")
    if safe_distance is not None:
        parts.append(f"safe{safe_distance:g}")
    overrides = {k: v for k, v in (nested or {}).items() if v}
    if overrides:
        digest = hashlib.sha1(json.dumps(overrides, sort_keys=True, default=str).encode()).hexdigest()[:8]
        parts.append(f"o{digest}")
    if grid:
        digest = hashlib.sha1(json.dumps([[a.field, list(a.texts)] for a in grid]).encode()).hexdigest()[:8]
        parts += ["grid"] + [a.field.split(".")[-1] for a in grid] + [f"g{digest}"]
    return "-".join(parts)


def default_out(
    source, values: dict, nested: dict, episodes: int, layouts_path: Path | None, grid: list | None = None
) -> Path:
    """Where an evaluation goes without ``out=``: never over an earlier evaluation.

    Under ``<run dir>/evaluation/`` (``run=``), the checkpoint's folder + ``evaluation/``
    (``checkpoint=``) or ``evaluation/<policy>-<scenario>/`` (baselines), a folder named by
    ``evaluation_name``; if it already holds a summary.json or a robustness.csv, the first free
    ``-2``, ``-3``, ...
    """
    if source.run_dir is not None:
        base = source.run_dir / "evaluation"
    elif source.checkpoint is not None:
        base = source.checkpoint.resolve().parent / "evaluation"
    else:
        base = Path("evaluation") / f"{source.kind}-{source.scenario.name}"
    name = evaluation_name(
        source,
        values["which"],
        episodes,
        values["seed"],
        layouts_path,
        nested,
        grid,
        values.get("disturbance"),
        values.get("safe_distance"),
    )
    target, n = base / name, 1
    while (target / "summary.json").exists() or (target / "robustness.csv").exists():
        n += 1
        target = base / f"{name}-{n}"
    return target


if __name__ == "__main__":
    sys.exit(run_cli(main))
