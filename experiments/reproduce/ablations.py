"""The ablations of the paper's two ideas on the benchmark: the state × the obstacle reward, 3 seeds a cell.

For every scenario and every cell (``scenario.sensing.state`` among paper / beams / both,
``scenario.reward.obstacle_term`` among paper / clearance) it trains one study of the seed list on the
benchmark's families with the bench preset,

    python -m etsac.train scenario=<s> task=bench preset=bench scenario.sensing.state=<state>
        scenario.reward.obstacle_term=<reward> "seeds=[k1,k2,...]" [overrides] hydra.run.dir=<out>/<s>/<state>-<reward>

``--parallel`` studies at a time, one torch thread each, then evaluates every learner on the frozen
test split (``python -m etsac.evaluate run=<learner> layouts=bench:<s>``, the layouts' own step limits)
and writes ``<out>/ablations.md`` and ``<out>/ablations.json``: per scenario a row per cell with the
whole split's success, collision, timeout, out of area, BARN score and share of unsafe steps over the
successes, and the success per tier, each the mean over the seeds with [min, max], beside C (the
transitions each learner's checkpoint was trained on, the seeds' mean).

    python experiments/reproduce/ablations.py --scenarios static2d dynamic2d --parallel 2 --out runs/ablations
    python experiments/reproduce/ablations.py --scenarios dynamic2d --states beams --rewards paper -- total_steps=350000

Arguments after ``--`` go to every ``etsac.train`` run (e.g. ``total_steps`` or ``max_minutes``). A
rerun continues what is left: a study is started with ``resume=auto``, so one that finished trains
nothing and one stopped part-way continues from its checkpoint; a cell is evaluated once its
training exits 0 (its ``total_steps`` or ``max_minutes`` reached), and a learner whose evaluation is
newer than its checkpoint is not evaluated again (``--fresh`` evaluates every learner again).
"""

from __future__ import annotations

import argparse
import json
import math
import shlex
import sys
from concurrent.futures import ThreadPoolExecutor
from pathlib import Path

from leaderboard import spread
from paper import etsac, run

from etsac import run_directory as files
from etsac.atomic import atomic_write_text
from etsac.sim.layouts.families.family import TIERS

SCENARIOS = ("static2d", "dynamic2d", "static3d", "dynamic3d")
STATES = ("paper", "beams", "both")
REWARDS = ("paper", "clearance")
PERCENT = (100.0, "{:.1f}", "%")  # (scale, format, unit) of a rate in the table
METRICS = (  # (summary key, column, (scale, format, unit))
    ("success_rate", "success", PERCENT),
    ("collision_rate", "collision", PERCENT),
    ("timeout_rate", "timeout", PERCENT),
    ("out_of_area_rate", "out of area", PERCENT),
    ("barn_score_mean", "BARN score", (1.0, "{:.3f}", "")),
    ("unsafe_step_fraction_success_mean", "unsafe steps (successes)", PERCENT),
)


PLACEHOLDERS = ("<scenario>", "<state>", "<reward>")  # a cell, as the page's command names it


class Problem(Exception):
    """A mistake on the command line, said in one sentence before any work."""


def arguments(argv: list[str]) -> argparse.Namespace:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--scenarios", nargs="+", default=["static2d", "dynamic2d"], choices=SCENARIOS)
    parser.add_argument("--states", nargs="+", default=list(STATES), choices=STATES)
    parser.add_argument("--rewards", nargs="+", default=list(REWARDS), choices=REWARDS)
    parser.add_argument("--seeds", nargs="+", type=int, default=[0, 1, 2])
    parser.add_argument("--preset", default="bench", help="the preset every cell trains with")
    parser.add_argument("--parallel", type=int, default=1, help="studies trained at a time")
    parser.add_argument("--layouts", default="", help="evaluate on bench:<scenario><LAYOUTS>, e.g. /cup/easy")
    parser.add_argument("--out", default="runs/ablations")
    parser.add_argument("--fresh", action="store_true", help="evaluate every learner again")
    parser.add_argument("overrides", nargs="*", help="etsac.train overrides (after --)")
    args = parser.parse_args(argv)
    if len(set(args.seeds)) != len(args.seeds) or min(args.seeds) < 0:
        raise Problem(f"--seeds {' '.join(map(str, args.seeds))} must be distinct and non-negative.")
    if args.parallel < 1:
        raise Problem(f"--parallel {args.parallel} must be at least 1.")
    reserved = ("scenario=", "task=", "preset=", "seed=", "seeds=", "resume=", "hydra.run.dir=")
    reserved += ("scenario.sensing.state=", "scenario.reward.obstacle_term=")
    for override in args.overrides:
        if override.startswith(reserved):
            raise Problem(
                f"the override {override!r} is the script's own (a cell's scenario, state, reward, seeds or "
                "folder); choose them with --scenarios, --states, --rewards, --seeds and --out."
            )
    if args.layouts and not args.layouts.startswith("/"):
        raise Problem(f"--layouts {args.layouts!r} must start with '/', e.g. --layouts /cup/easy.")
    return args


def cells(args) -> list[tuple[str, str, str]]:
    return [(s, state, reward) for s in args.scenarios for state in args.states for reward in args.rewards]


def study_dir(out: Path, cell: tuple[str, str, str]) -> Path:
    scenario, state, reward = cell
    return out / scenario / f"{state}-{reward}"


def train_overrides(cell: tuple[str, str, str], args) -> list[str]:
    scenario, state, reward = cell
    return [
        f"scenario={scenario}",
        "task=bench",
        f"preset={args.preset}",
        f"scenario.sensing.state={state}",
        f"scenario.reward.obstacle_term={reward}",
        "seeds=[" + ",".join(map(str, args.seeds)) + "]",
        *args.overrides,
    ]


def train(cell: tuple[str, str, str], args) -> int:
    folder = study_dir(Path(args.out), cell)
    command = etsac("train", *train_overrides(cell, args), "progress=false", "resume=auto", f"hydra.run.dir={folder}")
    folder.parent.mkdir(parents=True, exist_ok=True)
    return run(command, folder.parent / f"train-{folder.name}.log", append=True)  # a rerun keeps the first log


def evaluate(learner: Path, scenario: str, args) -> dict | None:
    """The learner's split summary (``summary.json``), evaluated unless a newer one is there."""
    target = learner / files.EVALUATION / f"split-{scenario}{args.layouts.replace('/', '-')}"
    summary = target / "summary.json"
    checkpoint = files.checkpoint_of(learner, "latest")
    stale = not summary.is_file() or summary.stat().st_mtime < checkpoint.stat().st_mtime
    if args.fresh or stale:
        layouts = f"layouts=bench:{scenario}{args.layouts}"
        target.parent.mkdir(parents=True, exist_ok=True)
        run(etsac("evaluate", f"run={learner}", "which=latest", layouts, f"out={target}"), target.with_suffix(".log"))
    return json.loads(summary.read_text()) if summary.is_file() else None


def split_metrics(summary: dict) -> dict[str, float]:
    """The whole split's metrics and the success per tier (the families' cells of a tier pooled)."""
    results = summary["results"]
    whole = next(r["metrics"] for r in results if r["set"] == "suite")
    out = {key: math.nan if whole.get(key) is None else float(whole[key]) for key, *_ in METRICS}  # None: no success
    out["transitions"] = float(summary.get("counters", {}).get("step", math.nan))  # C of the checkpoint evaluated
    for tier in TIERS:
        cells = [r["metrics"] for r in results if r["set"] == "family" and r["name"].endswith(f"/{tier}")]
        episodes = sum(c["episodes"] for c in cells)
        successes = sum(c["success_count"] for c in cells)
        out[f"success_{tier}"] = successes / episodes if episodes else math.nan
    return out


def table(scenario: str, rows: dict, args) -> list[str]:
    columns = [name for _, name, *_ in METRICS] + [f"success {tier}" for tier in TIERS]
    lines = [
        f"### {scenario} (`layouts=bench:{scenario}{args.layouts}`)",
        "",
        "| state | obstacle reward | seeds | C | " + " | ".join(columns) + " |",
        "|---|---|---|---|" + "---|" * len(columns),
    ]
    for (state, reward), per_seed in rows.items():
        entries = [spread([m[key] for m in per_seed], *shown, None) for key, _, shown in METRICS]
        entries += [spread([m[f"success_{tier}"] for m in per_seed], *PERCENT, None) for tier in TIERS]
        steps = [m["transitions"] for m in per_seed if math.isfinite(m["transitions"])]
        transitions = f"{sum(steps) / len(steps):,.0f}" if steps else "-"
        lines.append(f"| `{state}` | `{reward}` | {len(per_seed)} | {transitions} | " + " | ".join(entries) + " |")
    lines.append("")
    return lines


def main(argv: list[str] | None = None) -> int:
    try:
        args = arguments(sys.argv[1:] if argv is None else argv)
    except Problem as err:
        print(f"ablations.py: {err}", file=sys.stderr)
        return 2
    out = Path(args.out)
    jobs = cells(args)
    with ThreadPoolExecutor(max_workers=args.parallel) as pool:
        codes = dict(zip(jobs, pool.map(lambda c: train(c, args), jobs)))
    for cell, code in codes.items():
        print(f"{'/'.join(cell)}: training exit {code}", flush=True)

    record, lines = {}, ["# Ablations: the state × the obstacle reward on the benchmark", ""]
    template = " ".join(o if "<" in o else shlex.quote(o) for o in train_overrides(PLACEHOLDERS, args))
    folder = f"hydra.run.dir={out}/<scenario>/<state>-<reward>"
    lines += [f"Each cell trained as `python -m etsac.train {template} {folder}`; each learner evaluated as "
              f"`python -m etsac.evaluate run=<learner> which=latest layouts=bench:<scenario>{args.layouts}`. "
              "Mean over the seeds [min, max].", ""]  # fmt: skip
    for scenario in args.scenarios:
        rows = {}
        for cell in (c for c in jobs if c[0] == scenario):
            learners = [study_dir(out, cell) / files.learner_folder(k) for k in args.seeds]
            trained = codes[cell] == 0  # the study trained all it will under these settings (C_max or budget)
            ready = [learner for learner in learners if trained and files.checkpoint_of(learner, "latest").is_file()]
            summaries = [evaluate(learner, scenario, args) for learner in ready]
            rows[cell[1:]] = [split_metrics(s) for s in summaries if s is not None]
            missing = len(learners) - len(rows[cell[1:]])
            if missing:
                print(f"{'/'.join(cell)}: {missing} learner(s) not trained to the end or not evaluated", flush=True)
        record[scenario] = {f"{state}-{reward}": per_seed for (state, reward), per_seed in rows.items()}
        lines += table(scenario, rows, args)
    atomic_write_text(out / "ablations.json", json.dumps(record, indent=1) + "\n")
    atomic_write_text(out / "ablations.md", "\n".join(lines))
    print("\n".join(lines))
    print(f"wrote {out / 'ablations.md'} and {out / 'ablations.json'}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
