"""Wall-clock time until a preset reaches a held-out success rate, for each scenario.

For every scenario, runs ``experiments/bench/learning_speed.py`` (training with periodic evaluations on
the same 200 held-out random layouts) for that scenario's time budget and reports the first
wall-clock time at which the success rate reached the threshold, with the best and last rates.
The default budgets are the targets set for ``preset=fast`` at 95%: 10 minutes for
static2d, 15 for dynamic2d, 30 for static3d and dynamic3d. Scenarios run one after another
(``--parallel`` runs the seeds of one scenario side by side; timings are then shared-machine
timings, say so when you quote them).

    python experiments/bench/time_to_success.py                      # all four, seed 0, fast preset
    python experiments/bench/time_to_success.py --scenarios static2d --seeds 0 1 --parallel 2
    python experiments/bench/time_to_success.py --scenarios static2d -- num_envs=32

Extra arguments after ``--`` are passed to ``etsac.train`` as overrides. Writes
``<out>/time_to_success.md`` (a markdown table) and each run's ``report.json``.
"""

from __future__ import annotations

import argparse
import json
import subprocess
import sys
from pathlib import Path

BUDGET_MINUTES = {"static2d": 10.0, "dynamic2d": 15.0, "static3d": 30.0, "dynamic3d": 30.0}
EVAL_EVERY = {"static2d": 10_000, "dynamic2d": 10_000, "static3d": 20_000, "dynamic3d": 20_000}
LEARNING_SPEED = Path(__file__).resolve().parent / "learning_speed.py"


def newest_report(directory: Path, scenario: str, preset: str) -> dict:
    reports = sorted(directory.glob(f"{scenario}-{preset}-*/report.json"))
    if not reports:
        raise RuntimeError(f"learning_speed.py wrote no report for {scenario} under {directory}.")
    return json.loads(reports[-1].read_text())


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--scenarios", nargs="+", default=list(BUDGET_MINUTES), choices=list(BUDGET_MINUTES))
    parser.add_argument("--preset", default="fast")
    parser.add_argument("--seeds", nargs="+", type=int, default=[0])
    parser.add_argument("--threshold", type=float, default=0.95)
    parser.add_argument(
        "--minutes",
        type=float,
        default=None,
        help="one budget for every scenario (default: 10 / 15 / 30 / 30 min, the fast preset's targets)",
    )
    parser.add_argument("--episodes", type=int, default=200, help="held-out layouts per evaluation")
    parser.add_argument(
        "--eval-every", type=int, default=None, help="evaluation period in C (default: 10,000 in 2D, 20,000 in 3D)"
    )
    parser.add_argument("--total-steps", type=int, default=10_000_000, help="stop a run at this C if its budget lasts")
    parser.add_argument(
        "--final-episodes",
        type=int,
        default=1000,
        help="fresh layouts on which each run's latest and best checkpoints are evaluated at the end (0: skip)",
    )
    parser.add_argument("--parallel", type=int, default=1)
    parser.add_argument("--out", default="runs/time_to_success")
    parser.add_argument("overrides", nargs="*", help="etsac.train overrides (after --)")
    args = parser.parse_args()
    out = Path(args.out)
    rows = []
    for scenario in args.scenarios:
        minutes = args.minutes or BUDGET_MINUTES[scenario]
        command = [
            sys.executable,
            str(LEARNING_SPEED),
            "--scenario",
            scenario,
            "--preset",
            args.preset,
            "--seeds",
            *map(str, args.seeds),
            "--minutes",
            str(minutes),
            "--episodes",
            str(args.episodes),
            "--eval-every",
            str(args.eval_every or EVAL_EVERY[scenario]),
            "--total-steps",
            str(args.total_steps),
            "--parallel",
            str(args.parallel),
            "--final-episodes",
            str(args.final_episodes),
            "--thresholds",
            str(args.threshold),
            "--out",
            str(out),
            "--",
            *args.overrides,
        ]
        print("$", " ".join(command[1:]), flush=True)
        subprocess.run(command, check=True)
        report = newest_report(out, scenario, args.preset)
        for seed, run in report["runs"].items():
            reached = run["reached"][str(args.threshold)]
            rows.append((scenario, minutes, seed, reached, run["best_success"], run["last"], run.get("final") or {}))
    lines = [
        f"| scenario | budget | seed | first ≥ {args.threshold:.0%} | best | last | transitions | "
        f"latest.pt / best.pt on {args.final_episodes} fresh layouts |",
        "|---|---|---|---|---|---|---|---|",
    ]
    for scenario, minutes, seed, reached, best, last, final in rows:
        when = f"{reached['wall_time_s'] / 60:.1f} min (C = {reached['step']:,})" if reached else "not reached"
        fresh = " / ".join(f"{final[w]['success_rate']:.1%}" if final.get(w) else "-" for w in ("latest", "best"))
        lines.append(
            f"| {scenario} | {minutes:g} min | {seed} | {when} | {best:.1%} | "
            f"{last.get('success_rate', float('nan')):.1%} | {int(last.get('step', 0)):,} | {fresh} |"
        )
    table = "\n".join(lines)
    out.mkdir(parents=True, exist_ok=True)
    (out / "time_to_success.md").write_text(table + "\n")
    print(table)


if __name__ == "__main__":
    main()
