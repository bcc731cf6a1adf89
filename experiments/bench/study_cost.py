"""What a learner costs in a study of S (``seeds=[...]``) against a run of its own, side by side.

One single run (``seed=0``) and one study (``seeds=[0..S-1]``) of the same composed config are built
in this process and stepped in alternating blocks, so that whatever else the machine does falls on
both alike: filling steps, learning steps (one update per step), periodic evaluations and selection
evaluations, each timed per call. Learning starts after ``--fill`` transitions here (the buffer's
capacity stays B). The per-call medians are then multiplied by the counts of a whole run of the
composed config (B filling steps, total_steps - B learning steps, total_steps / eval_every + 1
evaluations, total_steps / checkpoint_every selections) plus the measured first (compiling) step:
the whole-run time of the single run, of the study, and the study's per learner.

    python experiments/bench/study_cost.py --scenario static2d --learners 4
    python experiments/bench/study_cost.py --scenario static3d --learners 2 -- compile_env=false
"""

from __future__ import annotations

import argparse
import platform
import statistics
import tempfile
import time
from pathlib import Path

import torch


def compose(overrides: list[str]):
    from etsac.configuration import compose as compose_config
    from etsac.training.config import train_config

    return train_config(compose_config("config", overrides))


def timed(call) -> float:
    start = time.perf_counter()
    call()
    return time.perf_counter() - start


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--scenario", default="static2d")
    parser.add_argument("--preset", default="paper")
    parser.add_argument("--learners", type=int, default=4)
    parser.add_argument("--fill", type=int, default=1000, help="filling steps before learning here")
    parser.add_argument("--block", type=int, default=100, help="steps per timed block")
    parser.add_argument("--rounds", type=int, default=6, help="alternating learning blocks (and evaluations)")
    parser.add_argument("overrides", nargs="*", help="extra overrides, after --")
    args = parser.parse_args()
    from etsac.training import loop
    from etsac.training.config import learning_threshold
    from etsac.training.single_run import SingleRun
    from etsac.training.study import Study

    base = [
        f"scenario={args.scenario}",
        f"preset={args.preset}",
        "progress=false",
        "tensorboard=false",
        *args.overrides,
    ]
    full = compose(base)
    short = base + [f"agent.learning_starts={args.fill}", "total_steps=100000000"]
    single_cfg = compose(short + ["seed=0"])
    study_cfg = compose(short + ["seeds=[" + ",".join(str(s) for s in range(args.learners)) + "]"])
    torch.set_num_threads(single_cfg.torch_threads)
    costs = {"single": {}, "study": {}}
    with tempfile.TemporaryDirectory() as tmp:
        runs = {
            "single": SingleRun(single_cfg, Path(tmp) / "single"),
            "study": Study(study_cfg, Path(tmp) / "study"),
        }
        for name, run in runs.items():
            costs[name]["first step"] = timed(run.collect_and_learn)  # the compile, where compile_env=true
        for phase, blocks in (("filling", max(1, (args.fill - 2) // args.block)), ("learning", args.rounds)):
            samples = {name: [] for name in runs}
            for _ in range(blocks):
                for name, run in runs.items():
                    seconds = timed(lambda run=run: [run.collect_and_learn() for _ in range(args.block)])
                    samples[name].append(seconds / args.block)
                if phase == "filling" and runs["single"].learning_started():
                    break
            while phase == "filling" and not runs["single"].learning_started():
                for run in runs.values():
                    run.collect_and_learn()
            for name in runs:
                costs[name][phase] = statistics.median(samples[name])
        for part, function in (("evaluations", loop.evaluate), ("selection", loop.select_best)):
            samples = {name: [] for name in runs}
            for _ in range(args.rounds if part == "evaluations" else 2):
                for name, run in runs.items():
                    samples[name].append(timed(lambda run=run, function=function: function(run)))
            for name in runs:
                costs[name][part] = statistics.median(samples[name])
    start = learning_threshold(full.agent)
    counts = {
        "first step": 1,
        "filling": min(start, full.total_steps) // full.num_envs,
        "learning": max(0, full.total_steps - start) // full.num_envs,
        "evaluations": full.total_steps // full.eval_every + 1,
        "selection": full.total_steps // full.checkpoint_every if full.select_episodes else 0,
    }
    print(
        f"# {args.scenario}, preset={args.preset}, {' '.join(args.overrides) or 'no overrides'}; one run against a "
        f"study of {args.learners}; {platform.processor() or platform.machine()}, torch {torch.__version__}, "
        f"{single_cfg.torch_threads} thread(s)"
    )
    print(
        "| part | count in a whole run | single run, s per call | study, s per call | single run, whole-run s | "
        "study, whole-run s | study per learner / single |"
    )
    print("|---|---|---|---|---|---|---|")
    totals = {"single": 0.0, "study": 0.0}
    for part, count in counts.items():
        whole = {name: costs[name][part] * count for name in costs}
        for name in totals:
            totals[name] += whole[name]
        ratio = whole["study"] / args.learners / whole["single"] if whole["single"] else float("nan")
        print(
            f"| {part} | {count:,} | {costs['single'][part]:.4f} | {costs['study'][part]:.4f} | {whole['single']:.0f} "
            f"| {whole['study']:.0f} | {ratio:.2f} |"
        )
    ratio = totals["study"] / args.learners / totals["single"]
    print(
        f"| **whole run** | | | | {totals['single']:.0f} ({totals['single'] / 60:.1f} min) | {totals['study']:.0f} "
        f"({totals['study'] / 60:.1f} min) | **{ratio:.2f}** |"
    )


if __name__ == "__main__":
    main()
