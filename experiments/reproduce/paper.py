"""Reproduce the paper's Sec. 4 for a seed list: train (paper preset), figures, table of returns.

For every scenario it trains one study of the seed list, ``python -m etsac.train scenario=<s>
"seeds=[k1,k2,...]"`` (the paper preset: Algorithm 1 and Table 2, evaluation every 1,000 / 3,000
steps; one independent learner per seed, in one process, each the single run of its seed, in
``<out>/<scenario>/seed<k>/``), ``--parallel`` studies at a time with one torch thread each
(``--one-run-per-seed`` trains each seed in a process of its own instead), then:

* learning curves like Figs. 6, 9, 10 and 13 (``etsac.plot curves`` over the seeds);
* trajectories like Figs. 7, 8, 11 and 12 (``etsac.plot trajectory`` on the shipped layout
  suite, with a GIF for the dynamic scenes);
* ``etsac.evaluate`` of every final policy, of APF and of the random policy on 1,000 held-out
  episodes;
* ``results.md``: the paper's average returns (random policy before learning, trained policy)
  beside ours, and success, collision, out-of-area and timeout rates for every policy.

    python experiments/reproduce/paper.py --scenarios static2d dynamic2d --seeds 0 1 2 --parallel 2 --out runs/paper
    python experiments/reproduce/paper.py --scenarios static2d --seeds 0 -- total_steps=60000

Arguments after ``--`` are passed to every ``etsac.train`` run (e.g. a shorter ``total_steps``).
The paper preset is slow by design (one vehicle, one update per step): expect hours per run on a
laptop-class CPU; ``--preset fast`` trades the schedule for wall clock.
"""

from __future__ import annotations

import argparse
import csv
import json
import os
import subprocess
import sys
from concurrent.futures import ThreadPoolExecutor
from pathlib import Path

from etsac import run_directory as files
from etsac.run_directory import finished, learner_folder

# Sec. 4: average return of 10 evaluation episodes.
PAPER_RETURNS = {
    "static2d": {"random": -2.3, "trained": -0.03},
    "static3d": {"random": -7.5, "trained": -0.45},
    "dynamic2d": {"random": -2.1, "trained": -0.12},
    "dynamic3d": {"random": -3.1, "trained": -0.65},
}
SCENARIOS = tuple(PAPER_RETURNS)


def run(command: list[str], log: Path, append: bool = False) -> int:
    """``command`` on one thread, its output into ``log`` (``append``: after what the log holds)."""
    env = dict(os.environ, OMP_NUM_THREADS="1", MKL_NUM_THREADS="1")
    with log.open("a" if append else "w") as f:
        return subprocess.run(command, stdout=f, stderr=subprocess.STDOUT, env=env).returncode


def etsac(module: str, *args: str) -> list[str]:
    return [sys.executable, "-m", f"etsac.{module}", *args]


def evaluations(run_dir: Path) -> list[dict[str, float]]:
    with (run_dir / files.EVAL_CSV).open() as f:
        return [{k: float(v) for k, v in row.items()} for row in csv.DictReader(f)]


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--scenarios", nargs="+", default=list(SCENARIOS), choices=SCENARIOS)
    parser.add_argument("--seeds", nargs="+", type=int, default=[0, 1, 2])
    parser.add_argument("--preset", default="paper")
    parser.add_argument("--parallel", type=int, default=1)
    parser.add_argument("--episodes", type=int, default=1000, help="held-out episodes per evaluation")
    parser.add_argument("--out", default="runs/paper")
    parser.add_argument(
        "--one-run-per-seed",
        action="store_true",
        help="train each seed in a process of its own (seed=<k>) instead of one study per scenario",
    )
    parser.add_argument(
        "--skip-trained",
        action="store_true",
        help="do not train runs whose eval.csv already reached total_steps (re-make figures and tables)",
    )
    parser.add_argument("overrides", nargs="*", help="etsac.train overrides (after --)")
    args = parser.parse_args()
    out = Path(args.out)
    (out / "figures").mkdir(parents=True, exist_ok=True)

    if args.one_run_per_seed:
        jobs = [(s, [k]) for s in args.scenarios for k in args.seeds]
    else:
        jobs = [(s, list(args.seeds)) for s in args.scenarios]

    def train(job):
        scenario, seeds = job
        if args.skip_trained and all(finished(out / scenario / learner_folder(k)) for k in seeds):
            return job, None
        common = [f"scenario={scenario}", f"preset={args.preset}", "progress=false", *args.overrides]
        if args.one_run_per_seed:
            run_dir = out / scenario / learner_folder(seeds[0])
            command = etsac("train", *common, f"seed={seeds[0]}", f"hydra.run.dir={run_dir}")
            return job, run(command, out / f"train-{scenario}-seed{seeds[0]}.log")
        command = etsac(
            "train", *common, "seeds=[" + ",".join(map(str, seeds)) + "]", f"hydra.run.dir={out / scenario}"
        )
        return job, run(command, out / f"train-{scenario}.log")

    with ThreadPoolExecutor(max_workers=args.parallel) as pool:
        for (scenario, seeds), code in pool.map(train, jobs):
            print(
                f"{scenario} seeds {seeds}: "
                + ("finished before, not trained again" if code is None else f"trained, exit {code}"),
                flush=True,
            )

    summary: dict[str, dict] = {}
    for scenario in args.scenarios:
        runs = [out / scenario / learner_folder(k) for k in args.seeds]
        runs = [run for run in runs if (run / files.EVAL_CSV).is_file()]
        if not runs:
            continue
        figures = out / "figures"
        run(
            etsac(
                "plot", "curves", *map(str, runs), "--out", str(figures / f"curves-{scenario}.png"), f"title={scenario}"
            ),
            out / f"plot-{scenario}.log",
        )
        trajectory = [
            "trajectory",
            f"run={runs[0]}",
            f"layouts=suite:{scenario}",
            "--out",
            str(figures / f"trajectory-{scenario}.png"),
        ]
        if scenario.startswith("dynamic"):
            trajectory += ["--gif", str(figures / f"trajectory-{scenario}.gif")]
        run(etsac("plot", *trajectory), out / f"trajectory-{scenario}.log")
        policies = {f"etsac seed {k}": ["which=latest", f"run={r}"] for k, r in zip(args.seeds, runs)}
        policies.update(
            {"APF": ["policy=apf", f"scenario={scenario}"], "random": ["policy=random", f"scenario={scenario}"]}
        )
        rows = {}
        for name, selection in policies.items():
            target = out / "evaluation" / scenario / name.replace(" ", "-")
            target.parent.mkdir(parents=True, exist_ok=True)
            run(etsac("evaluate", *selection, f"episodes={args.episodes}", f"out={target}"), target.with_suffix(".log"))
            result = target / "summary.json"
            rows[name] = json.loads(result.read_text()) if result.is_file() else None
        first = [evaluations(r)[0]["return_mean"] for r in runs]  # before learning: the random initial policy
        last = [evaluations(r)[-1]["return_mean"] for r in runs]
        summary[scenario] = {
            "paper": PAPER_RETURNS[scenario],
            "initial_return": first,
            "final_return": last,
            "evaluations": rows,
        }

    (out / "summary.json").write_text(json.dumps(summary, indent=1))
    lines = [
        "# Reproduction of the paper's Sec. 4",
        "",
        f"Preset `{args.preset}`, seeds {args.seeds}, overrides {args.overrides or 'none'}.",
        "",
        "| scenario | paper: random | ours: before learning | paper: trained | ours: final (mean over seeds) |",
        "|---|---|---|---|---|",
    ]
    for scenario, s in summary.items():
        mean = lambda v: sum(v) / len(v)  # noqa: E731
        lines.append(
            f"| {scenario} | {s['paper']['random']} | {mean(s['initial_return']):.3f} | "
            f"{s['paper']['trained']} | {mean(s['final_return']):.3f} |"
        )
    lines += [
        "",
        f"Held-out evaluation, {args.episodes} episodes each (95% Wilson intervals in brackets):",
        "",
        "| scenario | policy | success | collision | out of area | timeout |",
        "|---|---|---|---|---|---|",
    ]
    for scenario, s in summary.items():
        for name, row in s["evaluations"].items():
            if not row:
                lines.append(f"| {scenario} | {name} | (evaluation failed, see its log) | | | |")
                continue
            m = row["results"][0]["metrics"]

            def rate(key: str) -> str:
                return f"{m[key + '_rate']:.1%} [{m[key + '_rate_ci_low']:.1%}, {m[key + '_rate_ci_high']:.1%}]"

            lines.append(
                f"| {scenario} | {name} | {rate('success')} | {rate('collision')} | "
                f"{rate('out_of_area')} | {rate('timeout')} |"
            )
    (out / "results.md").write_text("\n".join(lines) + "\n")
    print(f"wrote {out / 'results.md'} and figures in {out / 'figures'}")


if __name__ == "__main__":
    main()
