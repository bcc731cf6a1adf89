"""A sweep: evaluate every training run below a folder (or reuse its evaluation), aggregate across seeds.

``evaluate_sweep(sweep, load=...)`` is ``python -m etsac.evaluate sweep=<dir>``: each finished run's
``checkpoints/<which>.pt`` is evaluated by ``evaluate_policy`` into
``<run>/evaluation/<which>-<episodes>ep-seed<seed>[-safe<d>]/`` unless a summary.json is already
there, then the runs are grouped and aggregated (``etsac.evaluation.aggregate``) into
aggregate.md, aggregate.csv, aggregate.json and aggregate.png.
"""

from __future__ import annotations

import json
import math
from collections.abc import Callable
from pathlib import Path

import yaml

from etsac import run_directory as files
from etsac.atomic import atomic_write_text
from etsac.command_line import UsageError
from etsac.evaluation import aggregate
from etsac.evaluation.argument_rules import check_count, check_distance, check_seed, check_threads
from etsac.evaluation.evaluation_size import check_size
from etsac.evaluation.policy_evaluation import evaluate_policy
from etsac.evaluation.report import plural
from etsac.evaluation.rollout import EVAL_SEED_OFFSET
from etsac.evaluation.sources import BASELINES, baseline_source, policy_source


def run_evaluation_name(which: str, episodes: int, seed: int, safe_distance: float | None) -> str:
    """The folder of a sweep's evaluation of one run (``evaluation_name``'s spelling for a run)."""
    return f"{which}-{episodes}ep-seed{seed}" + ("" if safe_distance is None else f"-safe{safe_distance:g}")


def evaluate_sweep(
    sweep: Path,
    load: Callable,
    which: str = "latest",
    episodes: int = 1000,
    seed: int = 0,
    batch: int = 1000,
    device: str = "cpu",
    threads: int = 1,
    safe_distance: float | None = None,
    reevaluate: bool = False,
    unfinished: bool = False,
    out: Path | None = None,
    baselines: tuple[str, ...] = (),
    command: str = "etsac.evaluation.evaluate_sweep",
    log: Callable[[str], None] = print,
) -> list[dict]:
    """Evaluate and aggregate the runs below ``sweep``; returns the aggregate's rows (one per group).

    Args:
        load: the policy loader (``etsac.policy.load_policy``). which: ``latest`` or ``best``.
        threads: recorded in each run's evaluation command. reevaluate: evaluate even where an
            evaluation of the same size exists. unfinished: include runs still training or stopped.
        out: the aggregate's folder (default ``<sweep>/aggregate``).
        baselines: some of ``apf``, ``dwa``, ``bug``, ``oracle``, ``random``: each also evaluated on the
            same episodes of every scenario the runs were trained on, its row beside theirs (``with_baselines``).
        Other arguments as ``evaluate_policy``'s.

    Raises ``UsageError`` when ``sweep`` is no folder, or holds no (finished) run.
    """
    check_count(episodes, "episodes"), check_seed(seed), check_count(batch, "batch"), check_threads(threads)
    for kind in baselines:
        if kind not in BASELINES:
            raise UsageError(f"baselines must name some of {', '.join(BASELINES)} (comma-separated), got '{kind}'.")
    check_distance(safe_distance, "safe_distance")
    sweep = Path(sweep)
    if not sweep.is_dir():
        raise UsageError(f"sweep '{sweep}' is not a directory.")
    runs = aggregate.find_runs(sweep)
    if not runs:
        raise UsageError(f"no training run (a folder with config.yaml and checkpoints/) below '{sweep}'.")
    check_size(episodes)  # each run's batch is checked before its episodes run
    safe = safe_distance
    found = []
    for run in runs:
        state = files.run_state(run)
        if state != "finished" and not unfinished:
            log(f"skipping {run}: {state} (unfinished=true includes it)")
            continue
        target = run / files.EVALUATION / run_evaluation_name(which, episodes, seed, safe)
        summary_path = target / "summary.json"
        if reevaluate or not summary_path.is_file():
            log(f"evaluating {run} ({which}.pt, {plural(episodes, 'episode')})")
            arguments = [f"run={run}", f"which={which}", f"episodes={episodes}", f"seed={seed}", f"out={target}"]
            arguments += [f"batch={batch}", f"device={device}", f"threads={threads}"]
            arguments += [] if safe is None else [f"safe_distance={safe:g}"]
            source = policy_source({"run": str(run), "which": which}, {"run", "which"}, {}, {}, device, load=load)
            evaluate_policy(
                source,
                target,
                episodes,
                seed=seed,
                batch=batch,
                device=device,
                safe_distance=safe,
                command="python -m etsac.evaluate " + " ".join(arguments),
                log=log,
            )
        else:
            log(f"reusing {summary_path}")
        summary = json.loads(summary_path.read_text())
        config = yaml.safe_load((run / files.CONFIG).read_text())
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
    target = Path(out) if out is not None else sweep / "aggregate"
    if baselines:
        records = with_baselines(
            records, baselines, load, which, target, episodes, seed, batch, device, safe, reevaluate, log
        )
    rows = aggregate.aggregate(records)
    meta = {
        "command": command,
        "which": which,
        "episodes": episodes,
        "seed": seed,
        "eval_seed_offset": EVAL_SEED_OFFSET,
        "safe_distance": safe,
        "rliable": rows[0]["success_rate"].get("iqm") is not None,
        "baselines": list(baselines),
    }
    table = aggregate.markdown_table(rows)
    atomic_write_text(target / "aggregate.md", table)
    atomic_write_text(target / "aggregate.csv", aggregate.csv_text(rows))
    atomic_write_text(target / "aggregate.json", aggregate.json_text(rows, meta))
    aggregate.figure(rows, records, target / "aggregate.png", meta)
    log(table)
    if not meta["rliable"]:
        log("(pip install 'etsac[stats]' adds rliable's IQM with 95% intervals)")
    log(f"wrote {target}/aggregate.md, aggregate.csv, aggregate.json, aggregate.png")
    return rows


def with_baselines(
    records: list[aggregate.RunRecord],
    baselines: tuple[str, ...],
    load: Callable,
    which: str,
    target: Path,
    episodes: int,
    seed: int,
    batch: int,
    device: str,
    safe_distance: float | None,
    reevaluate: bool,
    log: Callable[[str], None],
) -> list[aggregate.RunRecord]:
    """``records`` with, after the last group of each scenario, one record per baseline evaluated on that
    scenario's episodes: the scenario the runs' checkpoints were trained on (conditions included),
    the same ``episodes`` evaluation episodes of ``seed`` (the same layouts, starts and targets as
    the runs met). Each evaluation is written under ``<target>/baselines/<kind>-<scenario>-<k>/`` and
    reused unless ``reevaluate``; its group is ``<kind> baseline: <the first group of the scenario>``.
    """
    scenarios: dict[str, tuple] = {}  # the scenario's text -> (ScenarioConfig, first group, its records)
    for record in records:
        scenario = load(record.path, device=device, which=which).scenario
        scenarios.setdefault(repr(scenario), (scenario, record.group, []))[2].append(record)
    ordered = []
    for k, (scenario, group, trained) in enumerate(scenarios.values()):
        ordered += trained
        for kind in baselines:
            name = f"{episodes}ep-seed{seed}" + ("" if safe_distance is None else f"-safe{safe_distance:g}")
            folder = target / "baselines" / f"{kind}-{scenario.name}-{k}" / name
            if reevaluate or not (folder / "summary.json").is_file():
                log(f"evaluating the {kind} baseline on {scenario.name} ({plural(episodes, 'episode')})")
                evaluate_policy(
                    baseline_source(kind, scenario),
                    folder,
                    episodes,
                    seed=seed,
                    batch=batch,
                    device=device,
                    safe_distance=safe_distance,
                    command=f"etsac.evaluation.sweep_evaluation.with_baselines ({kind} beside {group})",
                    log=log,
                )
            else:
                log(f"reusing {folder / 'summary.json'}")
            summary = json.loads((folder / "summary.json").read_text())
            metrics = {key: math.nan if v is None else v for key, v in summary["results"][0]["metrics"].items()}
            metrics.update(return_at_start=math.nan, return_last_eval=math.nan)  # a baseline does not train
            ordered.append(aggregate.RunRecord(folder, f"{kind} baseline: {group}", scenario.name, seed, metrics))
    return ordered
