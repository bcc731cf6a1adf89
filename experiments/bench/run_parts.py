"""Where a training run's wall time goes, by part, projected onto a whole run of the chosen preset.

A short run of ``etsac.train``'s loop (``etsac.training.loop.train`` on a ``SingleRun`` or a
``Study``: the real loop, the real config) is timed by part through the public functions it
calls: in the filling phase (|D| < B) and the learning phase, the simulator step (``env.step``),
the action (``agent.act``) and the buffer (``buffer.add``, the interval sums); in the learning
phase also the update (``buffer.sample`` + ``agent.update``); the periodic evaluations
(``evaluate``), the selection evaluations of best.pt (``select_best``), the checkpoints
(``save_checkpoint``) and the logging (``log_interval``). Whatever the loop spends between them is
"loop". Time spent inside an outer part (the actions of an evaluation) is charged to the outer
part only. The first simulator step is counted apart ("first step": the ``torch.compile`` time
with ``compile_env=true``).

The short run fills ``--fill`` transitions, then learns for ``--learn`` steps
(``agent.learning_starts=--fill``; the buffer's capacity stays B), evaluating every ``eval_every``
and selecting / checkpointing every ``--checkpoint-every``. Each part's mean cost per event is then
multiplied by the number of such events in a whole run of the composed config (B filling steps,
``total_steps`` - B learning steps, ``total_steps / eval_every + 1`` evaluations, and so on), which
gives the projected table. ``--whole`` instead runs the composed config to its end (no projection).

    python experiments/bench/run_parts.py --scenario static2d
    python experiments/bench/run_parts.py --scenario static3d --fill 2000 --learn 2000
    python experiments/bench/run_parts.py --scenario dynamic2d -- compile_env=false    # extra overrides
    python experiments/bench/run_parts.py --scenario static2d --seeds 0 1 2 3          # S learners, one process

With ``--seeds`` the run is a study of S learners in one process (``seeds=[...]``) and the table
is per process (divide by S for a learner's share).
"""

from __future__ import annotations

import argparse
import json
import platform
import tempfile
import time
from collections import defaultdict
from pathlib import Path

import torch

PARTS = (
    "first step",
    "simulator",
    "action",
    "buffer",
    "update",
    "evaluations",
    "selection",
    "checkpoints",
    "logging",
    "loop",
)


class PartClock:
    """Charges wall time to named parts; nested parts are charged to the outermost one only."""

    def __init__(self, phase_of):
        self.phase_of = phase_of  # () -> "filling" or "learning"
        self.seconds: dict[tuple[str, str], float] = defaultdict(float)
        self.calls: dict[tuple[str, str], int] = defaultdict(int)
        self.depth = 0
        self.first_step_done = False

    def wrap(self, owner, name: str, part: str) -> None:
        inner = getattr(owner, name)

        def timed(*args, **kwargs):
            if self.depth:
                return inner(*args, **kwargs)
            phase = self.phase_of()
            label = part
            if part == "simulator" and not self.first_step_done:
                label, self.first_step_done = "first step", True
            self.depth += 1
            start = time.perf_counter()
            try:
                return inner(*args, **kwargs)
            finally:
                self.depth -= 1
                self.seconds[phase, label] += time.perf_counter() - start
                self.calls[phase, label] += 1

        setattr(owner, name, timed)


def build_run(args, run_dir: Path):
    from etsac.configuration import compose
    from etsac.training.config import train_config

    overrides = [
        f"scenario={args.scenario}",
        f"preset={args.preset}",
        "progress=false",
        "tensorboard=false",
        *args.overrides,
    ]
    full = train_config(compose("config", overrides))
    if args.seeds:
        overrides.append("seeds=[" + ",".join(str(s) for s in args.seeds) + "]")
    if not args.whole:
        overrides += [
            f"total_steps={args.fill + args.learn}",
            f"agent.learning_starts={args.fill}",
            f"checkpoint_every={args.checkpoint_every}",
        ]
    cfg = train_config(compose("config", overrides))
    torch.set_num_threads(cfg.torch_threads)
    if args.seeds:
        from etsac.training.study import Study

        return full, Study(cfg, run_dir)
    from etsac.training.single_run import SingleRun

    return full, SingleRun(cfg, run_dir)


def instrument(run) -> PartClock:
    from etsac.training import loop

    learning = run.learning_started
    clock = PartClock(lambda: "learning" if learning() else "filling")
    clock.wrap(run.env, "step", "simulator")
    clock.wrap(run.agent, "act", "action")
    clock.wrap(run.buffer, "add", "buffer")
    for record in run.records:
        clock.wrap(record.stats, "add_step", "buffer")
    clock.wrap(run.buffer, "sample", "update")
    clock.wrap(run.agent, "update", "update")
    for name, part in (
        ("evaluate", "evaluations"),
        ("select_best", "selection"),
        ("save_checkpoint", "checkpoints"),
        ("log_interval", "logging"),
    ):
        clock.wrap(loop, name, part)  # the loop calls them by their module-level names
    return clock


def event_counts(cfg, fill: int, learn: int) -> dict:
    """How often each event happens in a whole run of ``cfg`` (C_max = total_steps, learning at |D| == B)."""
    from etsac.training.config import learning_threshold

    total, start = cfg.total_steps, learning_threshold(cfg.agent)
    per_step = cfg.num_envs
    return {
        ("filling", "steps"): min(start, total) // per_step,
        ("learning", "steps"): max(0, total - start) // per_step,
        "evaluations": total // cfg.eval_every + 1,
        "selection": total // cfg.checkpoint_every if cfg.select_episodes else 0,
        "checkpoints": total // cfg.checkpoint_every + 1,
        "logging": total // cfg.log_every,
    }


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--scenario", default="static2d")
    parser.add_argument("--preset", default="paper")
    parser.add_argument("--fill", type=int, default=3000, help="filling steps of the short run")
    parser.add_argument("--learn", type=int, default=3000, help="learning steps of the short run")
    parser.add_argument("--checkpoint-every", type=int, default=2000)
    parser.add_argument("--seeds", type=int, nargs="*", default=None, help="a study of these seeds in one process")
    parser.add_argument("--whole", action="store_true", help="run the composed config to its end; no projection")
    parser.add_argument("--json", type=Path, default=None, help="also write the table here")
    parser.add_argument("overrides", nargs="*", help="extra overrides, after --")
    args = parser.parse_args()
    with tempfile.TemporaryDirectory() as tmp:
        full, run = build_run(args, Path(tmp) / "run")
        clock = instrument(run)
        start = time.perf_counter()
        run.train()
        wall = time.perf_counter() - start
    measured = sum(clock.seconds.values())
    clock.seconds["learning" if run.learning_started() else "filling", "loop"] += wall - measured
    cfg = run.cfg
    steps = {
        phase: sum(clock.calls[phase, p] for p in ("simulator", "first step")) for phase in ("filling", "learning")
    }
    counts = event_counts(full, args.fill, args.learn)
    rows = []
    for phase in ("filling", "learning", "once"):
        for part in PARTS:
            keys = [(p, part) for p in ("filling", "learning")] if phase == "once" else [(phase, part)]
            if phase == "once" and part not in ("first step", "evaluations", "selection", "checkpoints", "logging"):
                continue
            if phase != "once" and part in ("first step", "evaluations", "selection", "checkpoints", "logging"):
                continue
            seconds = sum(clock.seconds.get(k, 0.0) for k in keys)
            calls = sum(clock.calls.get(k, 0) for k in keys)
            if not seconds and not calls:
                continue
            if args.whole:
                projected = seconds
            elif phase in ("filling", "learning"):  # per step of that phase
                projected = seconds / max(steps[phase], 1) * counts[phase, "steps"]
            elif part == "first step":
                projected = seconds
            else:
                projected = seconds / max(calls, 1) * counts[part]
            rows.append({"phase": phase, "part": part, "measured_s": seconds, "calls": calls, "whole_run_s": projected})
    total = sum(r["whole_run_s"] for r in rows)
    print(
        f"# {args.scenario}, preset={args.preset}, {' '.join(args.overrides) or 'no overrides'}"
        f"{', seeds ' + str(args.seeds) if args.seeds else ''}; short run {cfg.total_steps:,} steps in {wall:.1f} s; "
        f"{platform.processor() or platform.machine()}, torch {torch.__version__}, {cfg.torch_threads} thread(s)"
    )
    label = "s (this run)" if args.whole else "s (whole run)"
    print(f"| phase | part | calls | measured s | {label} | share |")
    print("|---|---|---|---|---|---|")
    for r in rows:
        print(
            f"| {r['phase']} | {r['part']} | {r['calls']:,} | {r['measured_s']:.2f} | {r['whole_run_s']:.0f} | "
            f"{100 * r['whole_run_s'] / total:.1f}% |"
        )
    print(f"| total | | | {wall:.1f} | {total:.0f} ({total / 60:.1f} min) | 100% |")
    if args.json:
        args.json.write_text(
            json.dumps(
                {"args": vars(args) | {"json": str(args.json)}, "rows": rows, "total_s": total}, indent=1, default=str
            )
        )


if __name__ == "__main__":
    main()
