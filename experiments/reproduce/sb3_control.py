"""etsac against Stable-Baselines3 SAC on the same task, at equal environment steps.

For every scenario and seed:

1. an etsac run: ``python -m etsac.train scenario=<s> seed=<k> preset=<p>`` (or an existing run
   directory given with ``--etsac-runs``, compared at the env steps of its last evaluation, so a
   run stopped by ``experiments/bench/learning_speed.py``'s time budget works too; a finished run is
   not trained again);
2. Stable-Baselines3 SAC with the hyperparameters read from that run's ``config.yaml`` (the same
   scenario with its overrides, Table 2 networks, batch, buffer capacity B, learning rates, gamma,
   tau, initial temperature and entropy target, learning start, updates per vector step, vehicles
   per step and the done flag at the step limit) on the same simulator through
   ``etsac.integrations.gymnasium.make_sb3_vec_env``, for the same number of environment steps C, one torch
   thread, with the same in-training evaluation (the deterministic policy on the run's 10
   evaluation layouts every ``eval_every`` steps) written to an ``eval.csv`` of the same columns;
3. ``python -m etsac.evaluate`` of both final policies on the same held-out episodes;
4. ``comparison.md`` / ``comparison.json`` (returns, success, wall-clock time, updates per second)
   and a figure of both learning curves.

    pip install -e ".[bench]"
    python experiments/reproduce/sb3_control.py --scenarios static2d dynamic2d --seeds 0 --parallel 2 --out runs/sb3
    python experiments/reproduce/sb3_control.py --scenarios static2d --etsac-runs runs/paper/static2d/seed0 \
        --out runs/sb3
    python experiments/reproduce/sb3_control.py --scenarios static2d --seeds 0 --preset fast -- total_steps=200000

Arguments after ``--`` are passed to the etsac runs trained here, with ``agent.actor_average=0``
added unless given (SB3 SAC has no averaged actor; a run that has one is refused); SB3 follows the
run's resolved config otherwise. Two differences stay, by construction of SB3 and written into the report:
SB3 updates the temperature first in each gradient step (Algorithm 1 updates Q, then pi, then
alpha), and its temperature loss is written in log alpha; before learning starts SB3 would act
uniformly at random, which ``--sb3-warmup policy`` (the default) replaces by its own policy's
samples as Algorithm 1, lines 12-13 do (``--sb3-warmup uniform`` keeps SB3's default).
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
from concurrent.futures import ThreadPoolExecutor
from pathlib import Path
from types import SimpleNamespace

import yaml

from etsac import run_directory as files

SCENARIOS = ("static2d", "static3d", "dynamic2d", "dynamic3d")


def _run(command: list[str], log: Path) -> int:
    env = dict(os.environ, OMP_NUM_THREADS="1", MKL_NUM_THREADS="1")
    with log.open("w") as f:
        return subprocess.run(command, stdout=f, stderr=subprocess.STDOUT, env=env).returncode


def _eval_rows(path: Path) -> list[dict[str, float]]:
    with path.open() as f:
        return [{k: float(v) for k, v in row.items()} for row in csv.DictReader(f)]


def _evaluated_steps(run_dir: Path) -> int:
    """The transitions C (``step``) of an etsac run's last evaluation (0 if none): SB3 runs as far.

    A run stopped early (Ctrl-C, or ``experiments/bench/learning_speed.py``'s time budget) is compared
    at the steps it reached; its last checkpoint is from then too.
    """
    config, evals = run_dir / files.CONFIG, run_dir / files.EVAL_CSV
    if not (config.is_file() and evals.is_file()):
        return 0
    rows = _eval_rows(evals)
    return int(rows[-1]["step"]) if rows else 0


# --------------------------------------------------------------------------------------------
# Stable-Baselines3 side (runs in its own process: `compare_sb3.py --train-sb3 RUN OUT`)
# --------------------------------------------------------------------------------------------


def sb3_kwargs(config: dict) -> dict:
    """SB3 ``SAC(...)`` arguments equal to an etsac run's resolved config (its config.yaml)."""
    import torch

    from etsac.training.config import learning_threshold

    agent = config["agent"]
    learning_starts = learning_threshold(SimpleNamespace(**agent))  # 0: when |D| == B (line 26)
    return dict(
        learning_rate=agent["critic_lr"],  # SB3 has one rate; etsac's three are equal in every preset (checked)
        buffer_size=agent["buffer_capacity"],
        learning_starts=learning_starts,
        batch_size=agent["batch_size"],
        tau=agent["tau"],
        gamma=agent["gamma"],
        train_freq=1,  # one vector step of num_envs transitions ...
        gradient_steps=agent["updates_per_step"],  # ... then this many updates, as etsac does
        ent_coef=f"auto_{agent['init_alpha']}",
        target_entropy=agent["target_entropy"],
        target_update_interval=1,
        # bootstrap_on_truncation=false: a step-limit end is "done" (the paper); true: SB3's timeout handling.
        replay_buffer_kwargs=dict(handle_timeout_termination=bool(agent["bootstrap_on_truncation"])),
        policy_kwargs=dict(
            net_arch=dict(pi=list(agent["actor_hidden"]), qf=list(agent["critic_hidden"])),
            activation_fn={"relu": torch.nn.ReLU, "tanh": torch.nn.Tanh, "elu": torch.nn.ELU}[agent["activation"]],
            n_critics=2,
        ),
    )


def comparable_overrides(overrides: list[str]) -> list[str]:
    """The etsac overrides for a run trained here: ``agent.actor_average=0`` is added (the `fast` preset
    averages the actor, which SB3 SAC cannot) unless the user set it; a non-zero value is refused later."""
    if any(o.split("=", 1)[0].lstrip("+") == "agent.actor_average" for o in overrides):
        return list(overrides)
    return [*overrides, "agent.actor_average=0"]


def refuse_incomparable(agent: dict) -> None:
    """Stop with one sentence when an etsac run's agent config has no Stable-Baselines3 equivalent."""
    rates = {agent["actor_lr"], agent["critic_lr"], agent["alpha_lr"]}
    if len(rates) != 1:
        raise SystemExit(f"SB3 SAC has one learning rate; the etsac run uses three different ones {sorted(rates)}.")
    if (agent["log_std_min"], agent["log_std_max"]) != (-20.0, 2.0):
        raise SystemExit("SB3 SAC clamps log sigma to [-20, 2]; the etsac run uses other bounds.")
    if agent.get("actor_average", 0.0):
        raise SystemExit(
            f"SB3 SAC has no averaged actor and the etsac run evaluates one (agent.actor_average="
            f"{agent['actor_average']}); compare a run trained with agent.actor_average=0."
        )


def train_sb3(run_dir: Path, out: Path, warmup: str) -> None:
    """Train SB3 SAC with the config of etsac run ``run_dir`` for as many env steps as that run's
    last evaluation; write eval.csv, model.zip, run.json and SB3's own progress.csv."""
    import torch
    from stable_baselines3 import SAC
    from stable_baselines3.common.callbacks import BaseCallback
    from stable_baselines3.common.logger import configure

    from etsac.baselines.sb3 import SB3Policy
    from etsac.evaluation.report import EVAL_COLUMNS
    from etsac.integrations.gymnasium import make_sb3_vec_env
    from etsac.sim import scenario_config
    from etsac.training.periodic_eval import periodic_evaluation

    config = yaml.safe_load((run_dir / files.CONFIG).read_text())
    refuse_incomparable(config["agent"])
    torch.set_num_threads(int(config.get("torch_threads") or 1))
    torch.manual_seed(config["seed"])
    scenario = scenario_config(config["scenario"])
    env = make_sb3_vec_env(scenario, num_envs=config["num_envs"], seed=config["seed"])
    out.mkdir(parents=True, exist_ok=True)

    class PolicyWarmupSAC(SAC):
        """SB3 SAC that acts with its own (stochastic) policy before learning starts."""

        def _sample_action(self, learning_starts, action_noise=None, n_envs=1):
            return super()._sample_action(0, action_noise, n_envs)

    cls = PolicyWarmupSAC if warmup == "policy" else SAC
    kwargs = sb3_kwargs(config)
    model = cls("MlpPolicy", env, device="cpu", seed=config["seed"], verbose=0, **kwargs)
    model.set_logger(configure(str(out / "sb3_log"), ["csv"]))
    eval_every, total = int(config["eval_every"]), _evaluated_steps(run_dir)
    eval_seed = config["seed"] + config["eval_seed_offset"]
    rows: list[dict] = []
    start = time.perf_counter()
    update_time = [0.0]

    def evaluation(steps: int) -> None:
        s, _ = periodic_evaluation(
            SB3Policy(model, scenario.state_dim), scenario, config["eval_episodes"], seed=eval_seed
        )
        rows.append(
            {
                "step": steps,
                "env_steps": steps // config["num_envs"],
                "wall_time": time.perf_counter() - start,
                **{k: s[k] for k in EVAL_COLUMNS[3:10]},
                "learning_started": int(steps > kwargs["learning_starts"]),
            }
        )
        with (out / files.EVAL_CSV).open("w", newline="") as f:
            writer = csv.DictWriter(f, fieldnames=EVAL_COLUMNS)
            writer.writeheader()
            writer.writerows(rows)
        print(
            f"C={steps} return {s['return_mean']:.3f} success {s['success_rate']:.0%} "
            f"({time.perf_counter() - start:.0f} s)",
            flush=True,
        )

    train = model.train

    def timed_train(*args, **kw):
        t = time.perf_counter()
        train(*args, **kw)
        update_time[0] += time.perf_counter() - t

    model.train = timed_train

    stop = {"signal": None}

    def request_stop(signum, frame):  # Ctrl-C / SIGTERM: stop after this step, keep what was learnt
        stop["signal"] = signal.Signals(signum).name

    signal.signal(signal.SIGINT, request_stop)
    signal.signal(signal.SIGTERM, request_stop)

    class Evaluations(BaseCallback):
        def __init__(self):
            super().__init__()
            self.next_eval = eval_every

        def _on_training_start(self) -> None:
            evaluation(0)

        def _on_step(self) -> bool:
            while self.num_timesteps >= self.next_eval:
                evaluation(self.next_eval)
                self.next_eval += eval_every
            if stop["signal"] is not None:
                evaluation(self.num_timesteps)
                return False
            return True

    model.learn(total_timesteps=total, callback=Evaluations())
    elapsed = time.perf_counter() - start
    model.save(str(out / "model.zip"))
    updates = model._n_updates
    (out / "run.json").write_text(
        json.dumps(
            {
                "scenario": scenario.name,
                "seed": config["seed"],
                "etsac_run": str(run_dir),
                "env_steps": model.num_timesteps,
                "updates": updates,
                "wall_time_s": elapsed,
                "update_time_s": update_time[0],
                "update_ms": 1e3 * update_time[0] / max(updates, 1),
                "warmup": warmup,
                "stopped_early_by": stop["signal"],
                "etsac_env_steps": total,
                "sb3_kwargs": {k: (str(v) if k == "policy_kwargs" else v) for k, v in kwargs.items()},
                "torch": torch.__version__,
                "stable_baselines3": __import__("stable_baselines3").__version__,
            },
            indent=1,
        )
    )
    print(f"SB3 done: {model.num_timesteps} steps, {updates} updates in {elapsed:.0f} s", flush=True)


# --------------------------------------------------------------------------------------------
# The comparison
# --------------------------------------------------------------------------------------------


def _progress_override(config: dict) -> list[str]:
    """The run's optional progress reward, so held-out returns are the run's own reward."""
    weight = config["scenario"]["reward"].get("progress_weight", 0.0)
    return [f"scenario.reward.progress_weight={weight}"] if weight else []


def _held_out(selection: list[str], out: Path, episodes: int) -> dict | None:
    """``etsac.evaluate`` of one policy into ``out`` (kept: an existing evaluation of as many
    episodes is read, not run again)."""
    summary = out / "summary.json"
    if summary.is_file():
        metrics = json.loads(summary.read_text())["results"][0]["metrics"]
        if metrics["episodes"] == episodes:
            return metrics
    out.parent.mkdir(parents=True, exist_ok=True)
    command = [sys.executable, "-m", "etsac.evaluate", *selection, f"episodes={episodes}", f"out={out}"]
    _run(command, out.with_suffix(".log"))
    summary = out / "summary.json"
    return json.loads(summary.read_text())["results"][0]["metrics"] if summary.is_file() else None


def _etsac_updates(run_dir: Path) -> int | None:
    """Gradient updates the etsac run made, from the last row of its train.csv."""
    path = run_dir / files.TRAIN_CSV
    if not path.is_file():
        return None
    with path.open() as f:
        rows = list(csv.DictReader(f))
    return int(float(rows[-1]["updates"])) if rows else None


def _sb3_done(sb3_dir: Path) -> bool:
    """An SB3 run of this script that finished (or was stopped and saved)."""
    return (sb3_dir / "run.json").is_file() and (sb3_dir / "model.zip").is_file()


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--scenarios", nargs="+", default=list(SCENARIOS), choices=SCENARIOS)
    parser.add_argument("--seeds", nargs="+", type=int, default=[0])
    parser.add_argument("--preset", default="paper")
    parser.add_argument(
        "--etsac-runs",
        nargs="*",
        default=None,
        help="existing etsac run directories, one per scenario x seed in order (not retrained)",
    )
    parser.add_argument("--parallel", type=int, default=1, help="jobs at a time (one torch thread each)")
    parser.add_argument("--episodes", type=int, default=1000, help="held-out episodes per final evaluation")
    parser.add_argument("--sb3-warmup", choices=("policy", "uniform"), default="policy")
    parser.add_argument("--retrain-sb3", action="store_true", help="train SB3 again even where a finished run exists")
    parser.add_argument("--out", default="runs/sb3")
    parser.add_argument("--train-sb3", nargs=2, metavar=("RUN_DIR", "OUT"), help=argparse.SUPPRESS)
    parser.add_argument("overrides", nargs="*", help="etsac.train overrides (after --)")
    args = parser.parse_args()
    if args.train_sb3:
        train_sb3(Path(args.train_sb3[0]), Path(args.train_sb3[1]), args.sb3_warmup)
        return
    try:
        import stable_baselines3  # noqa: F401
    except ImportError:
        raise SystemExit("compare_sb3.py needs Stable-Baselines3: pip install -e '.[bench]'.") from None

    out = Path(args.out)
    out.mkdir(parents=True, exist_ok=True)
    jobs = [(s, k) for s in args.scenarios for k in args.seeds]
    given = [Path(p) for p in args.etsac_runs] if args.etsac_runs else None
    if given is not None and len(given) != len(jobs):
        raise SystemExit(f"--etsac-runs needs one run directory per scenario x seed ({len(jobs)}), got {len(given)}.")
    etsac_dirs = {job: (given[i] if given else out / job[0] / f"seed{job[1]}" / "etsac") for i, job in enumerate(jobs)}

    def work(job):
        scenario, seed = job
        etsac_dir, sb3_dir = etsac_dirs[job], out / scenario / f"seed{seed}" / "sb3"
        if given and _evaluated_steps(etsac_dir) == 0:
            raise SystemExit(f"etsac run '{etsac_dir}' has no config.yaml and evaluations to compare against.")
        if not given and not files.finished(etsac_dir):
            command = [
                sys.executable,
                "-m",
                "etsac.train",
                f"scenario={scenario}",
                f"seed={seed}",
                f"preset={args.preset}",
                "progress=false",
                f"hydra.run.dir={etsac_dir}",
                *comparable_overrides(args.overrides),
            ]
            code = _run(command, out / f"etsac-{scenario}-seed{seed}.log")
            print(f"etsac {scenario} seed {seed}: exit {code}", flush=True)
        if _sb3_done(sb3_dir) and not args.retrain_sb3:
            print(f"sb3 {scenario} seed {seed}: already trained in {sb3_dir} (--retrain-sb3 to redo)", flush=True)
            return job
        command = [
            sys.executable,
            __file__,
            "--train-sb3",
            str(etsac_dir),
            str(sb3_dir),
            "--sb3-warmup",
            args.sb3_warmup,
        ]
        code = _run(command, out / f"sb3-{scenario}-seed{seed}.log")
        print(f"sb3 {scenario} seed {seed}: exit {code}", flush=True)
        return job

    with ThreadPoolExecutor(max_workers=max(1, args.parallel)) as pool:
        list(pool.map(work, jobs))

    report: dict[str, dict] = {}
    presets: set[str] = set()
    for scenario, seed in jobs:
        etsac_dir, sb3_dir = etsac_dirs[(scenario, seed)], out / scenario / f"seed{seed}" / "sb3"
        if not (sb3_dir / "run.json").is_file():
            print(f"{scenario} seed {seed}: SB3 did not finish; see its log in {out}", flush=True)
            continue
        config = yaml.safe_load((etsac_dir / files.CONFIG).read_text())
        presets.add(str(config.get("preset")))
        extra = _progress_override(config)
        ours, theirs = _eval_rows(etsac_dir / files.EVAL_CSV), _eval_rows(sb3_dir / files.EVAL_CSV)
        name = f"{scenario}/seed{seed}"
        held = out / "evaluation" / scenario / f"seed{seed}"
        report[name] = {
            "env_steps": int(ours[-1]["step"]),
            "etsac": {
                "run": str(etsac_dir),
                "wall_time_s": ours[-1]["wall_time"],
                "final_eval": ours[-1],
                "updates": _etsac_updates(etsac_dir),
                "best_success": max(r["success_rate"] for r in ours),
                "held_out": _held_out([f"run={etsac_dir}", "which=latest", *extra], held / "etsac", args.episodes),
            },
            "sb3": {
                **json.loads((sb3_dir / "run.json").read_text()),
                "final_eval": theirs[-1],
                "best_success": max(r["success_rate"] for r in theirs),
                "held_out": _held_out(
                    ["policy=sb3", f"model={sb3_dir / 'model.zip'}", f"scenario={scenario}", *extra],
                    held / "sb3",
                    args.episodes,
                ),
            },
        }
        figure = out / "figures" / f"curves-{scenario}-seed{seed}.png"
        figure.parent.mkdir(parents=True, exist_ok=True)
        _run(
            [
                sys.executable,
                "-m",
                "etsac.plot",
                "curves",
                str(etsac_dir),
                str(sb3_dir),
                "--separate",
                "labels=etsac,Stable-Baselines3",
                f"title={scenario} seed {seed}",
                "--out",
                str(figure),
            ],
            out / f"plot-{scenario}-seed{seed}.log",
        )
    (out / "comparison.json").write_text(json.dumps(report, indent=1))
    lines = [
        "# etsac against Stable-Baselines3 SAC at equal environment steps",
        "",
        f"Preset of the etsac runs: {', '.join(sorted(presets)) or '-'}; SB3 warm-up `{args.sb3_warmup}`; "
        f"{args.episodes} held-out episodes.",
        "",
        "| run | env steps | library | updates | wall clock | final in-training eval return "
        "| held-out success [95% CI] | collision | out of area | timeout |",
        "|---|---|---|---|---|---|---|---|---|---|",
    ]
    for name, r in report.items():
        for library in ("etsac", "sb3"):
            side, m = r[library], r[library]["held_out"]
            held = (
                (
                    f"{m['success_rate']:.1%} [{m['success_rate_ci_low']:.1%}, {m['success_rate_ci_high']:.1%}] | "
                    f"{m['collision_rate']:.1%} | {m['out_of_area_rate']:.1%} | {m['timeout_rate']:.1%}"
                )
                if m
                else "failed | | |"
            )
            steps = r["env_steps"] if library == "etsac" else side["env_steps"]  # SB3 may have been stopped early
            updates = f"{side['updates']:,}" if side.get("updates") is not None else "?"
            lines.append(
                f"| {name} | {steps:,} | {'etsac' if library == 'etsac' else 'Stable-Baselines3'} | {updates} | "
                f"{side['wall_time_s'] / 60:.1f} min | {side['final_eval']['return_mean']:.3f} | {held} |"
            )
    (out / "comparison.md").write_text("\n".join(lines) + "\n")
    print(f"wrote {out / 'comparison.md'}, {out / 'comparison.json'} and figures in {out / 'figures'}")


if __name__ == "__main__":
    main()
