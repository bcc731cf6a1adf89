"""The benchmark's leaderboard: the baselines and learned runs on the frozen test splits, in docs/benchmark.md.

Written between the page's two leaderboard markers; the rest of the page is left as it is.

    python experiments/reproduce/benchmark.py                                # the baselines, all four scenarios
    python experiments/reproduce/benchmark.py --run bench-sac=outputs/<date>/<time>-<microseconds>
    python experiments/reproduce/benchmark.py --run paper=<study dir> --run safe=<study dir>   # seeds of a study
    python experiments/reproduce/benchmark.py --scenarios static2d --families cup --episodes-per-cell 2 --no-gifs
    python experiments/reproduce/benchmark.py --scenarios dynamic2d --run mine=<study dir> --keep   # one more row

For each scenario of ``--scenarios`` (its split set ``bench:<scenario>``), every method is evaluated on
the split's layouts in this process, as ``python -m etsac.evaluate <method> layouts=bench:<scenario>``
would (``etsac.evaluation.policy_evaluation.evaluate_policy``, its summary and episodes written into
``--out``): the baselines ``random``, ``apf``, ``dwa``, ``bug`` (2D only) and ``oracle``, and each
``--run LABEL=PATH``: a run directory (one seed), a study directory (every learner a seed) or a folder
of runs (each run a seed), on the scenario its runs were trained on (a label names one row per
scenario: ``--run bench=<2D study> --run bench=<3D study>`` is one row in each). A learned row's command is its
training command, read back from the run's recorded Hydra overrides (``.hydra/overrides.yaml``).

Results are cached per scenario, layout subset and method in ``--out`` (default ``outputs/benchmark``):
``<out>/<scenario>-<layouts digest>/<label>/[<learner>/]`` holds what ``etsac.evaluate`` writes and a
``benchmark.json`` naming the policy and the layouts; a rerun with one more ``--run`` evaluates only
that one. ``--fresh`` evaluates everything again (needed after a baseline's code or gains changed:
the cache knows the layouts and the policy's path, not the code).

Every run records the rows of each scenario's section beside its figure (``row_records.py``:
``<figures>/leaderboard-<scenario>.json``); with ``--keep`` the recorded rows this command does not
evaluate, and the sections of the scenarios it does not name, stay on the page as recorded.

Written: the section (tables per scenario, ``leaderboard.py``), a figure per scenario
(``<figures>/leaderboard-<scenario>.png``: success per family, a bar group per method) and, unless
``--no-gifs``, a GIF per family of its best entry on one of its hard layouts
(``<figures>/leaderboard-<family>.gif``, drawn by ``python -m etsac.plot trajectory``, the command
written next to it). The best entry is the non-oracle row (for a learned row: its seed) with the
highest BARN score over the family's cells; the layout is the first hard one it reached the target
on, else the first hard one.
"""

from __future__ import annotations

import argparse
import contextlib
import csv
import datetime
import hashlib
import io
import json
import os
import pickle
import re
import shlex
import sys
import textwrap
import time
from pathlib import Path

import torch
import yaml
from goal import goal_table
from leaderboard import (
    END,
    START,
    Result,
    Row,
    SectionError,
    cell_table,
    relative,
    replace_section,
    success_figure,
    success_table,
    values,
    whole_table,
)
from row_records import kept_gifs, merged_rows, read_records, records_path, write_records

from etsac import run_directory as files
from etsac.atomic import atomic_savefig, atomic_write_text
from etsac.command_line import UsageError
from etsac.evaluation.aggregate import find_runs
from etsac.evaluation.policy_evaluation import evaluate_policy
from etsac.evaluation.sources import policy_source
from etsac.plot import main as plot_main
from etsac.policy import load_policy
from etsac.sim.layouts.families.family import TIERS
from etsac.sim.layouts.families.splits import SCENARIOS, SPLIT_SIZE, parse_spec, split_layouts

ROOT = Path(__file__).resolve().parents[2]
BASELINES = ("random", "apf", "dwa", "bug", "oracle")
REFERENCE = "oracle"  # a reference for path length and time, not a competitor: never the "best entry"
LABEL = re.compile(r"^[A-Za-z0-9][A-Za-z0-9_.+-]*$")
RESUME_HYDRA = ".hydra_resume"  # where a resume= puts its Hydra files (conf/config.yaml, hydra.output_subdir)


class Problem(Exception):
    """A mistake on the command line, said in one sentence before any work."""


def arguments(argv: list[str]) -> argparse.Namespace:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--scenarios", nargs="+", default=list(SCENARIOS), choices=SCENARIOS)
    parser.add_argument(
        "--run",
        action="append",
        default=[],
        metavar="LABEL=PATH",
        help="a learned row: a run, a study or a folder of runs (repeatable; a label is one row per scenario)",
    )
    parser.add_argument("--families", nargs="+", help="only these families (default: every family of each split)")
    parser.add_argument(
        "--episodes-per-cell", type=int, default=SPLIT_SIZE, help=f"the first N layouts of each cell (<= {SPLIT_SIZE})"
    )
    parser.add_argument("--methods", nargs="+", default=list(BASELINES), choices=BASELINES, help="baseline rows")
    parser.add_argument("--which", default=files.DEFAULT_WHICH, choices=files.WHICH, help="learned runs' checkpoint")
    parser.add_argument("--out", default="outputs/benchmark", help="the folder of cached evaluations")
    parser.add_argument("--fresh", action="store_true", help="evaluate every method again, cached or not")
    parser.add_argument("--no-gifs", action="store_true", help="draw no GIF (the section then lists none)")
    parser.add_argument("--doc", default=str(ROOT / "docs" / "benchmark.md"), help="the page whose section is written")
    parser.add_argument("--figures", default=str(ROOT / "docs" / "figures" / "benchmark"), help="figures' folder")
    parser.add_argument("--batch", type=int, default=1000, help="vehicles stepped together")
    parser.add_argument(
        "--keep",
        action="store_true",
        help="keep the rows recorded beside the figures that this command does not evaluate, and the sections "
        "of the scenarios it does not name (row_records.py)",
    )
    return parser.parse_args(argv)


# ----------------------------------------------------------------------------- learned entries
def learners(path: Path) -> list[Path]:
    """The runs a ``--run`` path stands for: a run, a study's learners, or the runs below a folder."""
    if files.is_run(path):
        return [path]
    found = files.study_learners(path)
    return found if found is not None else find_runs(path)


def trained_scenario(run: Path) -> str:
    return str(yaml.safe_load((run / files.CONFIG).read_text())["scenario"]["name"])


def overrides_in(path: Path, dropped: tuple[str, ...] = ("hydra.",)) -> list[str]:
    """The overrides of a Hydra ``overrides.yaml`` at ``path``, those starting with ``dropped`` left out."""
    return [o for o in (yaml.safe_load(path.read_text()) or []) if not o.lstrip("+~").startswith(dropped)]


def recorded_overrides(folder: Path) -> list[str] | None:
    """The Hydra overrides a run (or study) was started with, ``hydra.*`` left out; ``None`` unrecorded."""
    path = folder / files.HYDRA / files.OVERRIDES
    return overrides_in(path) if path.is_file() else None


def resumed_overrides(folder: Path) -> list[list[str]]:
    """The overrides of each ``resume=`` that continued the run or study at ``folder`` (its Hydra files in
    ``.hydra_resume/<date_time>/``), oldest first, ``resume=`` and ``hydra.*`` left out."""
    found = sorted((folder / RESUME_HYDRA).glob(f"*/{files.OVERRIDES}"))
    return [overrides_in(path, ("hydra.", "resume=")) for path in found]


def training_command(path: Path, runs: list[Path]) -> str:
    """The command that trained ``runs``: the study's or run's own overrides, then each ``resume=`` of it;
    for a folder of runs, their shared overrides with ``-m ... seed=<s1>,<s2>``."""
    own = recorded_overrides(path)
    if own is not None and (files.is_run(path) or files.study_learners(path) is not None):
        resumes = [shlex.join([f"resume={path}", *more]) for more in resumed_overrides(path)]
        return "; ".join("python -m etsac.train " + command for command in [shlex.join(own), *resumes])
    per_run = [recorded_overrides(r) or [] for r in runs]
    seeds = [o.split("=", 1)[1] for overrides in per_run for o in overrides if o.startswith("seed=")]
    rest = [[o for o in overrides if not o.startswith("seed=")] for overrides in per_run]
    if all(r == rest[0] for r in rest) and len(seeds) == len(runs):
        return "python -m etsac.train -m " + shlex.join(rest[0] + [f"seed={','.join(seeds)}"])
    return "; ".join("python -m etsac.train " + shlex.join(o) for o in per_run)


def learned_entries(specs: list[str], scenarios: list[str], which: str = files.DEFAULT_WHICH) -> list[dict]:
    """Each ``--run LABEL=PATH`` checked (label, path, runs, their scenario), before any work."""
    entries, taken = [], set()  # (label, scenario): a label names one row per scenario
    for spec in specs:
        label, sep, where = spec.partition("=")
        if not sep or not label or not where:
            raise Problem(
                f"--run {spec!r} must be LABEL=PATH, e.g. --run bench-sac=outputs/2026-12-24/10-00-00-000000."
            )
        if not LABEL.match(label) or label in BASELINES:
            raise Problem(
                f"--run label {label!r} must be new (not {', '.join(sorted(BASELINES))}) and made of letters, "
                "digits, '_', '.', '+' or '-'."
            )
        path = Path(where)
        if not path.is_dir():
            raise Problem(f"--run {label}={where}: no such directory.")
        runs = learners(path)
        if not runs:
            raise Problem(f"--run {label}={where} holds no run (no config.yaml and checkpoints/ below it).")
        trained = sorted({trained_scenario(r) for r in runs})
        if len(trained) != 1:
            raise Problem(f"--run {label}={where}: its runs were trained on several scenarios ({', '.join(trained)}).")
        if trained[0] not in scenarios:
            raise Problem(
                f"--run {label}={where} was trained on {trained[0]}, which is not among --scenarios "
                f"({', '.join(scenarios)}); add it."
            )
        if (label, trained[0]) in taken:
            raise Problem(f"--run label {label!r} names two rows of {trained[0]}; give each its own label.")
        taken.add((label, trained[0]))
        for run in runs:
            if not files.checkpoint_of(run, which).is_file():
                raise Problem(f"--run {label}: run '{run}' has no checkpoints/{which}.pt (--which {which}).")
        entries.append(
            {
                "label": label,
                "path": path,
                "runs": runs,
                "scenario": trained[0],
                "command": training_command(path, runs),
            }
        )
    return entries


# ----------------------------------------------------------------------------- evaluations
def subset(scenario: str, families: list[str] | None, per_cell: int) -> list:
    """The layouts of ``bench:<scenario>`` kept: the named families only (only their files are read),
    the first ``per_cell`` of each cell."""
    held = list(dict.fromkeys(f for f, _ in parse_spec(scenario)))
    specs = [f"{scenario}/{f}" for f in held if not families or f in families]
    kept, counts = [], {}
    for layout in (lay for spec in specs for lay in split_layouts(spec)):
        cell = (layout.family, layout.tier)
        counts[cell] = counts.get(cell, 0) + 1
        if counts[cell] <= per_cell:
            kept.append(layout)
    return kept


def digest(layouts: list) -> str:
    text = json.dumps([lay.to_dict() for lay in layouts], sort_keys=True)
    return hashlib.sha256(text.encode()).hexdigest()[:10]


def read_result(folder: Path, name: str) -> Result:
    summary = json.loads((folder / "summary.json").read_text())
    cells = {r["name"]: r["metrics"] for r in summary["results"] if r["set"] == "family"}
    whole = next(r["metrics"] for r in summary["results"] if r["set"] == "suite")
    with open(folder / "episodes.csv", newline="") as f:
        outcomes = {row["name"]: row["outcome"] for row in csv.DictReader(f)}
    return Result(name, cells, whole, outcomes)


def evaluated(folder: Path, key: dict, make_source, layouts: list, scenario: str, args, what: str) -> Result:
    """The cached result in ``folder`` when its ``benchmark.json`` matches ``key``, else a new evaluation."""
    stamp = folder / "benchmark.json"
    if not args.fresh and stamp.is_file() and (folder / "summary.json").is_file():
        if json.loads(stamp.read_text()) == key:
            print(f"{scenario} {what}: cached ({folder})", flush=True)
            return read_result(folder, what)
    started = time.perf_counter()
    source = make_source()
    quiet = io.StringIO()
    with contextlib.redirect_stdout(quiet):
        evaluation = evaluate_policy(
            source, folder, 0, Path(f"bench-{scenario}"), batch=args.batch, layouts=layouts,
            command=key["command"], log=lambda line: None,
        )  # fmt: skip
    atomic_write_text(stamp, json.dumps(key, indent=2) + "\n")
    whole = next(r["metrics"] for r in evaluation.results if r["set"] == "suite")
    print(
        f"{scenario} {what}: {len(layouts)} episodes, {100 * whole['success_rate']:.1f}% success, "
        f"{time.perf_counter() - started:.0f} s",
        flush=True,
    )
    return read_result(folder, what)


def baseline_row(kind: str, scenario: str, layouts: list, folder: Path, args) -> Row:
    command = f"python -m etsac.evaluate policy={kind} scenario={scenario} layouts=bench:{scenario}"
    key = {"policy": f"policy={kind}", "layouts": folder.parent.name, "command": command}

    def source():
        return policy_source({"policy": kind, "scenario": scenario}, {"policy", "scenario"}, {}, {})

    result = evaluated(folder / kind, key, source, layouts, scenario, args, kind)
    return Row(kind, False, command, [result], source=f"policy={kind} scenario={scenario}")


def learned_row(entry: dict, scenario: str, layouts: list, folder: Path, args) -> Row:
    results, sources = [], []
    for run in entry["runs"]:
        name = run.name if run != entry["path"] else "run"
        evaluate_command = f"python -m etsac.evaluate run={run} which={args.which} layouts=bench:{scenario}"
        key = {
            "policy": f"run={run.resolve()} which={args.which}",
            "layouts": folder.parent.name,
            "command": evaluate_command,
        }

        def source(run=run):
            values = {"run": str(run), "which": args.which}
            return policy_source(values, {"run", "which"}, {}, {}, load=load_policy)

        what = entry["label"] + (f"/{name}" if name != "run" else "")
        result = evaluated(folder / entry["label"] / name, key, source, layouts, scenario, args, what)
        result.name = name
        results.append(result)
        sources.append(f"run={run} which={args.which}")
    return Row(entry["label"], True, entry["command"], results, source="\n".join(sources))


# ----------------------------------------------------------------------------- GIFs
def best_entry(rows: list[Row], family: str) -> tuple[Row, int] | None:
    """The non-reference row and seed with the highest BARN score (then success) over the family's cells."""
    candidates = []
    for row in rows:
        if row.label == REFERENCE:
            continue
        for i in range(len(row.results)):
            score = [values(Row(row.label, row.learned, "", [row.results[i]]), f"{family}/{t}", "barn_score_mean")[0]
                     for t in TIERS]  # fmt: skip
            success = [values(Row(row.label, row.learned, "", [row.results[i]]), f"{family}/{t}", "success_rate")[0]
                       for t in TIERS]  # fmt: skip
            candidates.append((sum(score) / len(score), sum(success) / len(success), row, i))
    candidates = [c for c in candidates if c[0] == c[0]]  # nan: no cell of the family
    if not candidates:
        return None
    best = max(candidates, key=lambda c: (c[0], c[1]))
    return best[2], best[3]


def draw_gif(row: Row, seed: int, scenario: str, family: str, layouts: list, figures: Path, cache: Path) -> dict:
    hard = [lay for lay in layouts if lay.family == family and lay.tier == "hard"]
    result = row.results[seed]
    reached = [lay for lay in hard if result.outcomes.get(lay.name) == "success"]
    layout = (reached or hard)[0]
    gif = figures / f"leaderboard-{family}.gif"
    source = row.source.splitlines()[seed] if row.learned else row.source
    argv = ["trajectory", *source.split(), f"layouts=bench:{scenario}/{family}/hard", f"layout={layout.name}"]
    where = Path(os.path.relpath(gif.resolve(), ROOT)).as_posix()  # as run from the repository's root
    shown = "python -m etsac.plot " + " ".join(argv + [f"out={family}.png", f"gif={where}"])
    printed = io.StringIO()
    with contextlib.redirect_stdout(printed):
        code = plot_main(argv + [f"out={cache / f'gif-{family}.png'}", f"gif={gif}"])
    if code != 0:
        raise RuntimeError(f"the GIF of {family} could not be drawn: {shown}")
    outcome = result.outcomes.get(layout.name, "?")
    return {"family": family, "row": row, "seed": result.name, "layout": layout.name, "outcome": outcome,
            "gif": gif, "command": shown}  # fmt: skip


# ----------------------------------------------------------------------------- the section
def plural(count: int, noun: str) -> str:
    return f"{count} {noun if count == 1 else (noun[:-1] + 'ies' if noun.endswith('y') else noun + 's')}"


def prose(text: str) -> str:
    """A paragraph wrapped at 110 characters, as the page's own prose."""
    return textwrap.fill(text, 110, break_long_words=False, break_on_hyphens=False)


def scenario_section(scenario: str, rows: list[Row], cells: list[str], figure: Path, doc: Path, per_cell: int) -> str:
    episodes = per_cell * len(cells)
    families = sorted({c.split("/")[0] for c in cells}, key=[c.split("/")[0] for c in cells].index)
    parts = [
        f"### {scenario} (`layouts=bench:{scenario}`: {plural(len(families), 'family')} x 3 tiers x "
        f"{plural(per_cell, 'layout')} = {episodes:,} episode{'s' if episodes != 1 else ''})",
        "",
        prose("Success per family and tier (easy / medium / hard, %; learned rows: the mean over seeds):"),
        "",
        success_table(rows, cells),
        "",
        prose(
            "Over the whole split (every cell weighs the same); learned rows: the mean [min, max] over seeds and, "
            "from 3 seeds on with rliable installed, the IQM [95% interval]:"
        ),
        "",
        whole_table(rows),
        "",
        *learned_notes(rows, scenario),
        *goal_section(rows, cells, SCENARIOS[scenario][0]),
        "<details><summary>Every cell: success/collision/timeout (%) · BARN score · path / oracle · unsafe steps "
        "of the successes</summary>",
        "",
        cell_table(rows, cells),
        "",
        "</details>",
        "",
        f"![success per family, {scenario}]({relative(figure, doc)})",
        "",
    ]
    return "\n".join(parts)


def goal_section(rows: list[Row], cells: list[str], dim: int) -> list[str]:
    """The learned rows against the goal, cell by cell (``goal.py``); nothing without a learned row."""
    counts, table = goal_table(rows, cells, dim)
    if not counts:
        return []
    floor = "85% on every 3D cell" if dim == 3 else "80% on every hard cell"
    return [
        prose(
            "The goal of a learned entry, cell by cell (`experiments/reproduce/goal.py`): success at least "
            f"min(the best sonar-only planner's + 25 points, 95%) and {floor}; over its successes, a share of "
            "steps in an unsafe area no larger than that planner's:"
        ),
        "",
        *counts,
        "",
        "<details><summary>The goal per cell: the best planner's success · unsafe share, the bar, and each "
        "learned row's success · unsafe share (✓ both met, ✗ what it misses)</summary>",
        "",
        *table,
        "",
        "</details>",
        "",
    ]


def training_extent(run: Path) -> str:
    """How far ``run`` trained, from its ``checkpoints/latest.pt``: "C = 350,000 of 1,000,000 steps in 34 min"
    (the wall time of all its processes), or "" where that checkpoint is unreadable."""
    try:
        checkpoint = torch.load(files.checkpoint_of(run, "latest"), map_location="cpu", weights_only=False)
        step, total = int(checkpoint["counters"]["step"]), int(checkpoint["config"]["total_steps"])
    except (OSError, KeyError, TypeError, ValueError, RuntimeError, pickle.UnpicklingError):
        return ""
    elapsed = checkpoint.get("workspace", {}).get("elapsed")
    minutes = f" in {elapsed / 60.0:.0f} min" if isinstance(elapsed, (int, float)) else ""
    return f"C = {step:,} of {total:,} steps{minutes}"


def learned_note(row: Row, scenario: str) -> str:
    """How each seed of a learned row was evaluated, which runs they are and how far each trained (a
    kept row: its recorded note and the day of its evaluation)."""
    if row.kept:
        return f"{row.note} Kept from the evaluation of {row.kept} (`--keep`)."
    paths = [line.split()[0][len("run=") :] for line in row.source.splitlines()]
    extents = [training_extent(Path(path)) for path in paths]
    runs = ", ".join(f"`{path}`" + (f" ({extent})" if extent else "") for path, extent in zip(paths, extents))
    which = row.source.splitlines()[0].split()[1]
    return (
        f"`{row.label}`: each seed evaluated as `python -m etsac.evaluate run=<its run> {which} "
        f"layouts=bench:{scenario}`; its runs {runs}."
    )


def learned_notes(rows: list[Row], scenario: str) -> list[str]:
    """A paragraph per learned row (``learned_note``)."""
    return [line for row in rows if row.learned for line in (prose(learned_note(row, scenario)), "")]


def section(argv: list[str], bodies: list[str], gifs: list[dict], doc: Path, kept: dict | None = None) -> str:
    today = datetime.datetime.now(datetime.timezone.utc).strftime("%Y-%m-%d")
    command = "python experiments/reproduce/benchmark.py" + (" " + shlex.join(argv) if argv else "")
    lines = [
        prose(
            f"Written by `{command}` ({today}). Each method runs every layout of the split once, at the "
            "layout's own step limit, as its command says. The BARN score is 1[success] · OT / clip(T, 2 OT, "
            "8 OT), OT the oracle's driven length / v_max (at most 0.5); path / oracle is the path length over "
            "the oracle's driven length, both from the split's stored oracle record. Path / oracle and the "
            "unsafe steps' share (E_r = 1) are over successful episodes, the rest over all. `oracle` drives the "
            "split's stored path on the true map: a reference, not a competitor."
            + (
                " Kept (`--keep`) from earlier runs of this script, as their records beside the figures hold them "
                "(`leaderboard-<scenario>.json`): "
                + ", ".join(f"`{label}` ({day})" for label, day in kept.items())
                + "; each kept row's command is in its table."
                if kept
                else ""
            )
        ),
        "",
        *bodies,
    ]
    if gifs:
        lines += [
            "### The best entry per family",
            "",
            prose(
                "The non-oracle entry (for a learned row: its seed) with the highest BARN score over the family's "
                "cells, on the first hard layout it reached the target on (else the first hard one):"
            ),
            "",
        ]
        for g in gifs:
            who = g["row"].label + (f" ({g['seed']})" if g["row"].learned else "")
            lines += [
                f"`{g['family']}`: `{who}` on `{g['layout']}` ({g['outcome']}), `{g['command']}`",
                "",
                f"![{g['family']}: {who} on {g['layout']}]({relative(g['gif'], doc)})",
                "",
            ]
    return "\n".join(lines)


def kept_records(args, figures: Path) -> dict[str, dict]:
    """With ``--keep``, the records of every scenario that has them (``row_records.py``); those of a
    scenario this command evaluates must be of its layout subset. Without ``--keep``, none."""
    if not args.keep:
        return {}
    records = {}
    for scenario in SCENARIOS:
        path = records_path(figures, scenario)
        try:
            recorded = read_records(path)
        except (ValueError, KeyError) as err:
            raise Problem(f"--keep: {err}") from None
        if recorded is None:
            continue
        if scenario in args.scenarios:
            here = f"{scenario}-{digest(subset(scenario, args.families, args.episodes_per_cell))}"
            if recorded["layouts"] != here:
                raise Problem(
                    f"--keep: the rows recorded in {path} were evaluated on other layouts ({recorded['layouts']}, "
                    f"this command's {here}); give the --families and --episodes-per-cell they were written with, "
                    "or drop --keep."
                )
        records[scenario] = recorded
    return records


def main(argv: list[str]) -> int:
    args = arguments(argv)
    torch.set_num_threads(1)
    doc, figures, out = Path(args.doc), Path(args.figures), Path(args.out)
    if not 1 <= args.episodes_per_cell <= SPLIT_SIZE:
        raise Problem(f"--episodes-per-cell must be between 1 and {SPLIT_SIZE}, got {args.episodes_per_cell}.")
    if not doc.is_file():
        raise Problem(f"--doc {doc} does not exist; give the page whose leaderboard section is written.")
    page = doc.read_text()
    replace_section(page, "")  # the markers are checked before any work
    known = {f for s in args.scenarios for f, _ in parse_spec(s)}
    unknown = sorted(set(args.families or []) - known)
    if unknown:
        raise Problem(
            f"--families {' '.join(unknown)}: not in the splits of {', '.join(args.scenarios)}; "
            f"choose among {', '.join(sorted(known))}."
        )
    entries = learned_entries(args.run, args.scenarios, args.which)
    records = kept_records(args, figures)  # with --keep: scenario -> its records (checked before any work)

    bodies, gifs, drawn, kept_labels = [], [], set(), {}
    for scenario in [s for s in SCENARIOS if s in args.scenarios or s in records]:
        recorded = records.get(scenario)
        if scenario in args.scenarios:
            layouts = subset(scenario, args.families, args.episodes_per_cell)
            if not layouts:
                continue
            folder = out / f"{scenario}-{digest(layouts)}"
            rows = [
                baseline_row(kind, scenario, layouts, folder, args)
                for kind in args.methods
                if not (kind == "bug" and SCENARIOS[scenario][0] == 3)
            ]
            rows += [learned_row(e, scenario, layouts, folder, args) for e in entries if e["scenario"] == scenario]
            rows = merged_rows(rows, recorded)
            cells = list(dict.fromkeys(f"{lay.family}/{lay.tier}" for lay in layouts))
            part = {"scenario": scenario, "layouts": folder.name, "cells": cells, "per_cell": args.episodes_per_cell}
        else:  # a scenario this command does not name: its recorded section, as it was
            part = {key: recorded[key] for key in ("scenario", "layouts", "cells", "per_cell")}
            rows = merged_rows([], recorded)
            layouts, folder, cells = [], out / recorded["layouts"], recorded["cells"]  # no GIF is drawn here
        figure = figures / f"leaderboard-{scenario}.png"
        title = f"bench:{scenario}, {part['per_cell']} layouts per family and tier"
        atomic_savefig(success_figure(rows, cells, title), figure, dpi=110)
        bodies.append(scenario_section(scenario, rows, cells, figure, doc, part["per_cell"]))
        own = []  # this scenario's GIF entries
        if not args.no_gifs:
            kept = kept_gifs(recorded, rows, figures)
            for family in dict.fromkeys(c.split("/")[0] for c in cells):
                best = best_entry(rows, family) if family not in drawn else None
                if best is None:
                    continue
                if not best[0].kept:  # evaluated now: drawn now
                    own.append(draw_gif(*best, scenario, family, layouts, figures, folder))
                    print(f"{scenario} {family}: GIF of {best[0].label} ({own[-1]['layout']}, {own[-1]['outcome']})")
                elif kept.get(family, {}).get("row") is best[0]:  # a kept row's recorded GIF, while it is the best
                    own.append(kept[family])
                else:
                    continue
                drawn.add(family)
        gifs += own
        kept_labels.update({row.label: row.kept for row in rows if row.kept})
        notes = {row.label: learned_note(row, scenario) for row in rows if row.learned and not row.kept}
        write_records(records_path(figures, scenario), part, rows, notes, own)
    body = section(argv, bodies, gifs, doc, kept_labels)
    atomic_write_text(doc, replace_section(doc.read_text(), body))
    print(f"wrote the leaderboard section of {doc} ({START.split()[1]} ... {END.split()[1]})")
    return 0


if __name__ == "__main__":
    try:
        sys.exit(main(sys.argv[1:]))
    except (Problem, SectionError, UsageError) as err:
        print(f"error: {err}", file=sys.stderr)
        sys.exit(2)
