"""Wall-clock learning speed: train a scenario with a preset and a seed list, and report the success
rate on held-out random layouts against wall-clock time.

Each seed runs ``python -m etsac.train`` in its own process (``--parallel`` at a time, one torch
thread each) with ``eval_episodes`` held-out layouts per evaluation: the evaluation environment
draws from the stream seed + eval_seed_offset, disjoint from the training vehicles' streams, and
every evaluation of a run faces the same layouts. A run stops when its time budget is spent (it
receives SIGINT, saves a checkpoint and exits) or when it reaches ``total_steps``. The script
then reads each run's ``eval.csv`` and prints, per seed, the first wall-clock time at which the
success rate reached each threshold and the best and last success rates.

    python experiments/bench/learning_speed.py --scenario static2d --preset fast --seeds 0 1 --minutes 20
    python experiments/bench/learning_speed.py --scenario dynamic3d --minutes 30 -- agent.init_alpha=0.05

Extra arguments after ``--`` are passed to ``etsac.train`` as overrides. ``--final-episodes N``
also evaluates each run's latest and best checkpoints on N fresh random layouts at the end
(``etsac.evaluate``): the first time a fixed set of 200 layouts crosses a threshold is a
best-of-many figure, the fresh-layout rate of the checkpoint is not.
"""

from __future__ import annotations

import argparse
import csv
import json
import os
import signal
import subprocess
import sys
import time
from pathlib import Path

from etsac import run_directory as files


def read_evaluations(run_dir: Path) -> list[dict[str, float]]:
    path = run_dir / files.EVAL_CSV
    if not path.is_file():
        return []
    with path.open() as f:
        return [{k: float(v) for k, v in row.items()} for row in csv.DictReader(f)]


def first_time_reaching(rows: list[dict[str, float]], threshold: float) -> dict | None:
    for row in rows:
        if row["success_rate"] >= threshold:
            return {"wall_time_s": row["wall_time"], "step": int(row["step"])}
    return None


def launch(args, seed: int, run_dir: Path) -> subprocess.Popen:
    command = [
        sys.executable,
        "-m",
        "etsac.train",
        f"scenario={args.scenario}",
        f"preset={args.preset}",
        f"seed={seed}",
        f"eval_episodes={args.episodes}",
        f"eval_every={args.eval_every}",
        f"total_steps={args.total_steps}",
        "max_minutes=0",
        "progress=false",
        f"hydra.run.dir={run_dir}",
        *args.overrides,  # max_minutes=0: this script's own budget (--minutes) stops the run
    ]
    env = dict(os.environ, OMP_NUM_THREADS="1", MKL_NUM_THREADS="1")
    log = (run_dir.parent / f"{run_dir.name}.log").open("w")
    return subprocess.Popen(command, stdout=log, stderr=subprocess.STDOUT, env=env)


def evaluate_checkpoint(run_dir: Path, which: str, episodes: int) -> dict | None:
    """Success rate of a run's ``which`` checkpoint on ``episodes`` fresh random layouts (the
    evaluation stream of ``etsac.evaluate``, disjoint from training and from the in-training
    layouts), with its 95% interval; None if the run left no such checkpoint."""
    if not files.checkpoint_of(run_dir, which).is_file():
        return None
    out = run_dir / f"final-{which}"
    command = [
        sys.executable,
        "-m",
        "etsac.evaluate",
        f"run={run_dir}",
        f"which={which}",
        f"episodes={episodes}",
        f"out={out}",
    ]
    env = dict(os.environ, OMP_NUM_THREADS="1", MKL_NUM_THREADS="1")
    subprocess.run(command, check=True, stdout=subprocess.DEVNULL, env=env)
    metrics = json.loads((out / "summary.json").read_text())["results"][0]["metrics"]
    return {key: metrics[key] for key in ("episodes", "success_rate", "success_rate_ci_low", "success_rate_ci_high")}


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--scenario", default="static2d")
    parser.add_argument("--preset", default="fast")
    parser.add_argument("--seeds", nargs="+", type=int, default=[0])
    parser.add_argument("--minutes", type=float, default=20.0, help="wall-clock budget per run")
    parser.add_argument("--episodes", type=int, default=200, help="held-out layouts per evaluation")
    parser.add_argument("--eval-every", type=int, default=10000, help="evaluation period in C")
    parser.add_argument("--total-steps", type=int, default=10_000_000)
    parser.add_argument("--parallel", type=int, default=1, help="runs at a time (one thread each)")
    parser.add_argument("--thresholds", nargs="+", type=float, default=[0.5, 0.9, 0.95])
    parser.add_argument("--out", default="runs/learning_speed")
    parser.add_argument(
        "--final-episodes",
        type=int,
        default=0,
        help="after training, also evaluate each run's "
        "latest and best checkpoints on this many fresh layouts (0: skip)",
    )
    parser.add_argument("overrides", nargs="*", help="etsac.train overrides (after --)")
    args = parser.parse_args()

    out = Path(args.out) / f"{args.scenario}-{args.preset}-{time.strftime('%Y%m%d-%H%M%S')}"
    out.mkdir(parents=True, exist_ok=True)
    pending = list(args.seeds)
    running: dict[int, tuple[subprocess.Popen, float]] = {}
    run_dirs = {seed: out / files.learner_folder(seed) for seed in args.seeds}
    failed: dict[int, int] = {}  # seed -> exit code of a run that stopped on its own with an error
    while pending or running:
        while pending and len(running) < args.parallel:
            seed = pending.pop(0)
            running[seed] = (launch(args, seed, run_dirs[seed]), time.monotonic())
        time.sleep(2.0)
        for seed, (process, started) in list(running.items()):
            if process.poll() is not None:
                del running[seed]
                if process.returncode != 0:
                    failed[seed] = process.returncode
                    print(
                        f"seed {seed}: training failed with exit code {process.returncode}; "
                        f"see {run_dirs[seed].parent / (run_dirs[seed].name + '.log')}"
                    )
            elif time.monotonic() - started > args.minutes * 60:
                process.send_signal(signal.SIGINT)  # the app saves a checkpoint and exits
                process.wait()
                del running[seed]

    report = {
        "scenario": args.scenario,
        "preset": args.preset,
        "minutes": args.minutes,
        "episodes": args.episodes,
        "overrides": args.overrides,
        "runs": {},
    }
    print(f"# {args.scenario}, preset {args.preset}, {args.minutes:g} min per run, {args.episodes} held-out layouts")
    header = "seed  " + "  ".join(f"t({t:.0%})" for t in args.thresholds) + "  best   last   steps"
    if args.final_episodes:
        header += f"  latest/best on {args.final_episodes} fresh layouts"
    print(header)
    for seed, run_dir in run_dirs.items():
        if seed in failed:
            print(f"{seed:>4}  training failed (exit code {failed[seed]})")
            continue
        rows = read_evaluations(run_dir)
        final = {
            which: evaluate_checkpoint(run_dir, which, args.final_episodes) if args.final_episodes else None
            for which in ("latest", "best")
        }
        reached = {t: first_time_reaching(rows, t) for t in args.thresholds}
        best = max((r["success_rate"] for r in rows), default=float("nan"))
        last = rows[-1] if rows else {}
        report["runs"][seed] = {
            "run_dir": str(run_dir),
            "reached": {str(t): v for t, v in reached.items()},
            "best_success": best,
            "last": last,
            "final": final,
        }
        times = "  ".join(f"{(v['wall_time_s'] / 60):6.1f}m" if v else "      -" for v in reached.values())
        fresh = (
            "  ".join(f"{v['success_rate']:.3f}" if v else "-" for v in final.values()) if args.final_episodes else ""
        )
        print(
            f"{seed:>4}  {times}  {best:.3f}  {last.get('success_rate', float('nan')):.3f}  "
            f"{int(last.get('step', 0)):>7}  {fresh}".rstrip()
        )
    report["failed"] = {str(seed): code for seed, code in failed.items()}
    (out / "report.json").write_text(json.dumps(report, indent=1))
    print(f"report: {out / 'report.json'}")
    if failed:
        raise SystemExit(
            f"{len(failed)} of {len(run_dirs)} training runs failed (seeds {sorted(failed)}); their logs say why."
        )


if __name__ == "__main__":
    main()
