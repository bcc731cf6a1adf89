"""The training loop of ET-SAC: Algorithm 1 of the paper, for N vehicles stepped together.

``Workspace`` owns the environment, the agent, the replay buffer, the logger and the counters;
``train`` is Algorithm 1. The step counter C counts vehicle-steps: with N vehicles one vector step
(one ``env.step``) adds N to C, so C is the number of transitions collected; with the paper's
N = 1 the two coincide. Evaluation, logging and checkpoints are scheduled in units of C.

Per vector step: act with the stochastic policy, step the environment, store the N transitions
(s, a, r, s', terminated, truncated), where s' is ``info["final_state"]`` (the true next state
before any auto-reset), then, once learning has started (|D| == B in the paper, line 27), make U
gradient updates (``agent.updates_per_step``). Finished vehicles are reset by the environment
itself (lines 8-10 run per vehicle, inside ``env.step``).

Host synchronisation happens only at log intervals (metric means, the NaN/inf check),
evaluations and checkpoints; between them everything stays on the device.
"""

from __future__ import annotations

import logging
import math
import random
import signal
import threading
import time
from pathlib import Path

import numpy as np
import torch

from etsac import checkpoint as ckpt
from etsac import run_directory as files
from etsac.agent import SAC, ReplayBuffer
from etsac.plotting.trajectory import figure_image, trajectory_figure
from etsac.sim import make_env
from etsac.training.config import TrainConfig, config_to_dict, config_yaml
from etsac.training.interval_stats import IntervalStats
from etsac.training.logger import Logger
from etsac.training.periodic_eval import periodic_evaluation
from etsac.training.progress import Progress

log = logging.getLogger(__name__)


class TrainingDiverged(RuntimeError):
    """A loss, a metric, a parameter or an action became NaN or infinite."""


class Interrupted(Exception):
    """SIGINT or SIGTERM arrived; a checkpoint was written. ``signum`` is the signal number."""

    def __init__(self, signum: int):
        super().__init__(f"stopped by {signal.Signals(signum).name}")
        self.signum = signum


def next_multiple(value: int, every: int) -> int:
    """The smallest multiple of ``every`` strictly above ``value``."""
    return (value // every + 1) * every


class Workspace:
    """One training run in ``run_dir``.

    Args:
        cfg: the validated ``TrainConfig``. run_dir: where everything is written.
        checkpoint: a loaded checkpoint to continue from (``resume``), or ``None`` for a new run.
        initial_agent: for a new run, an agent's ``state_dict`` whose networks and temperature
            replace the random ones of Algorithm 1, lines 2-3 (``init_from``: fine-tuning).
    """

    def __init__(
        self, cfg: TrainConfig, run_dir: Path, checkpoint: dict | None = None, initial_agent: dict | None = None
    ):
        self.cfg = cfg
        self.run_dir = Path(run_dir)
        self.checkpoint_dir = files.checkpoints_dir(self.run_dir)
        self.device = torch.device(cfg.device)
        self.name = ""  # what this run's log lines start with (a study names its learners)
        self._build(initial_agent if checkpoint is None else None)  # Algorithm 1, lines 1-4
        # Algorithm 1, line 5: C <- 0. Line 6: C_max = total_steps (plus the other settings of cfg).
        self.step = 0  # C, vehicle-steps
        self.env_steps = 0  # calls of env.step (vector steps)
        self.updates = 0
        self.episodes_logged = 0  # finished training episodes in closed log intervals
        self.next_eval = 0  # evaluate at C = 0, then every eval_every
        self.next_log = cfg.log_every
        self.next_checkpoint = cfg.checkpoint_every
        self.evaluations = 0
        self.best_return = -math.inf  # the rule of select_episodes = 0: best periodic-evaluation return
        self.best_selection = (-math.inf, -math.inf)  # (select_metric's rate, mean return) of best.pt's selection
        self.last_selection: dict[str, float] = {}
        self.last_eval: dict[str, float] = {}
        self.last_eval_step: int | None = None
        self.last_checkpoint_step: int | None = None
        self.elapsed_before = 0.0  # wall time of earlier processes of this run (resume)
        self.stats = IntervalStats(self.device)
        self.stop_signal: int | None = None
        self._signals: _StopOnSignal | None = None
        self.finished = False  # set when the loop ends (not by a stop); recorded in the checkpoints
        if checkpoint is None:
            # Algorithm 1, lines 8-10: t <- 0, A <- [0, 0], E_d, E_r <- 0, s <- s_0 (every vehicle).
            self.state = self._first_state()
        else:
            self.state = self._restore(checkpoint)
        self.start_step = self.step
        self.logger = Logger(
            self.run_dir, tensorboard=cfg.tensorboard, purge_step=self.step if checkpoint is not None else None
        )
        (self.run_dir / files.CONFIG).write_text(config_yaml(cfg))
        self.logger.log_text("config", config_yaml(cfg), self.step)
        # The conditions every evaluation of this run meets (the training scenario's disturbances).
        self.logger.log_text(
            "eval/conditions", f"{cfg.scenario.name}, disturbance: {cfg.scenario.disturbance.describe()}", self.step
        )
        self._clock_start = time.monotonic()
        self._last_log = (self._clock_start, self.step, self.updates, self.env_steps)

    def _build(self, initial_agent: dict | None) -> None:
        """Algorithm 1, lines 1-4: the environment, the agent (or ``initial_agent``'s networks), D."""
        cfg = self.cfg
        torch.manual_seed(cfg.seed)
        np.random.seed(cfg.seed % 2**32)
        random.seed(cfg.seed)
        # Algorithm 1, line 1: initialise the environment (N vehicles, vehicle i on stream seed + i).
        self.env = make_env(
            cfg.scenario, num_envs=cfg.num_envs, device=self.device, seed=cfg.seed, compile=cfg.compile_env
        )
        # Algorithm 1, lines 2-3: Q_theta1, Q_theta2, pi_omega at random; targets theta_bar_k <- theta_k.
        self.agent = SAC(self.env.state_dim, self.env.action_dim, cfg.agent, device=self.device)
        if initial_agent is not None:  # init_from: another run's networks instead
            try:
                self.agent.load_networks(initial_agent)
            except ValueError as err:
                raise ckpt.CheckpointError(f"init_from={cfg.init_from} cannot start this run: {err}.") from None
        # Algorithm 1, line 4: replay buffer D of capacity B, empty.
        self.buffer = ReplayBuffer(
            cfg.agent.buffer_capacity, self.env.state_dim, self.env.action_dim, device=self.device
        )

    def _first_state(self) -> torch.Tensor | None:
        return self.env.reset()

    # ---------------------------------------------------------------- the loop
    def learning_started(self) -> bool:
        """Algorithm 1, line 27: |D| == B (``learning_starts`` = 0), else |D| >= learning_starts."""
        starts = self.cfg.agent.learning_starts
        return self.buffer.full if starts == 0 else len(self.buffer) >= starts

    def train(self) -> dict[str, float]:
        """Run Algorithm 1 until C reaches ``total_steps``; returns the last evaluation's summary.

        With ``select_episodes`` > 0 the summary also holds ``selection_success_rate`` and
        ``selection_return_mean``: the final policy on the ``select_episodes`` selection episodes.

        Raises ``TrainingDiverged`` on NaN/inf (the last good checkpoint is kept) and
        ``Interrupted`` after SIGINT/SIGTERM (a checkpoint has been written).
        """
        cfg = self.cfg
        threshold = cfg.agent.learning_starts or cfg.agent.buffer_capacity  # |D| at which learning starts
        learning_from = self.step + max(0, threshold - len(self.buffer))  # one transition per vehicle-step
        progress = Progress(
            cfg.total_steps, start=self.step, interval_s=cfg.progress_interval_s, learning_from=learning_from
        )
        if self.last_eval:
            progress.last_eval = (self.last_eval_step or 0, self.last_eval["return_mean"])
        log.info(
            "training %s (%s preset) in %s: C = %d -> %d, %d vehicle(s), device %s",
            cfg.scenario.name,
            cfg.preset,
            self.run_dir,
            self.step,
            cfg.total_steps,
            cfg.num_envs,
            self.device,
        )
        if not cfg.save_buffer:
            log.info(
                "checkpoints keep the networks, not the replay buffer (save_buffer=false): a run resumed after "
                "a stop refills D before it learns again; save_buffer=true makes the resume exact"
            )
        if cfg.scenario.disturbance.active:
            log.info("disturbances on (training and every evaluation): %s", cfg.scenario.disturbance.describe())
        if not self.learning_started():
            log.info("learning starts once D holds %d transitions, at C = %d", threshold, learning_from)
        final = "stopped"
        try:
            with _StopOnSignal(self) as self._signals, progress.clear_before_logging():
                self._loop(progress)
            final = "done"
        finally:  # also after a divergence or a signal: end the progress line, flush the events
            if cfg.progress:
                if self.stop_signal is not None:
                    final = f"stopped by {signal.Signals(self.stop_signal).name}"
                progress.close(final)
            self.close_logs()
        log.info(
            "finished at C = %d: eval return %.4f, success rate %.2f; checkpoints in %s",
            self.step,
            self.last_eval["return_mean"],
            self.last_eval["success_rate"],
            self.checkpoint_dir,
        )
        final = dict(self.last_eval)
        if self.last_selection:
            final["selection_success_rate"] = self.last_selection["success_rate"]
            final["selection_return_mean"] = self.last_selection["return_mean"]
        return final

    def _loop(self, progress: Progress) -> None:
        cfg = self.cfg
        if self.step >= self.next_eval:
            self.evaluate_now(progress)  # the evaluation at C = 0 (Figs. 6, 9, 10, 13 start there)
        # Algorithm 1, line 7: for C in {0, ..., C_max} (C advances by N per vector step).
        while self.step < cfg.total_steps:
            if self.stop_signal is not None:
                self.save_checkpoint()
                self.log_hparams()
                buffer = (
                    "with the replay buffer"
                    if self.cfg.save_buffer
                    else "without the replay buffer (save_buffer=false)"
                )
                log.warning(
                    "stopped by %s at C = %d: checkpoint %s written %s; continue with: python -m etsac.train resume=%s",
                    signal.Signals(self.stop_signal).name,
                    self.step,
                    self.checkpoint_path(),
                    buffer,
                    self.run_dir,
                )
                if self._signals is not None:
                    self._signals.chain(self.stop_signal)  # e.g. submitit's requeue, now that the checkpoint is written
                raise Interrupted(self.stop_signal)
            learning = self.learning_started()
            self.collect_and_learn()  # Algorithm 1, lines 11-35, one vector step
            if not learning and self.learning_started():
                log.info(
                    "learning started at C = %d (|D| = %d): %d gradient update(s) per vector step from here",
                    self.step,
                    len(self.buffer),
                    self.cfg.agent.updates_per_step,
                )
            if self.step >= self.next_log:
                self.log_interval()  # interval means, then the NaN/inf check
            if self.step >= self.next_eval:
                self.evaluate_now(progress)  # Sec. 4: 10 deterministic episodes every eval_every steps
            if self.step >= self.next_checkpoint:
                self.select_best()  # best.pt: the selection evaluation at every checkpoint
                self.save_checkpoint()  # after the evaluation of the same step: a resume skips it
            if cfg.progress:
                progress.update(self.step, learning=self.learning_started())
            if cfg.max_minutes and self.wall_time() >= 60.0 * cfg.max_minutes:
                log.info(
                    "the wall-clock budget max_minutes=%g is spent at C = %d; stopping", cfg.max_minutes, self.step
                )
                break
        # Algorithm 1, line 37: end for. The final policy is always evaluated and saved.
        self.finished = True  # C_max reached or the budget spent: the final checkpoint says so
        if self.last_eval_step != self.step:
            self.evaluate_now(progress)
        if self.last_selection.get("step") != self.step:
            self.select_best()
        self.save_checkpoint()  # before the partial interval is logged: a resume continues it
        if self.stats.vehicle_steps:
            self.log_interval()
        self.log_hparams()

    def log_hparams(self) -> None:
        self.logger.log_hparams(self._hparams(), {f"hparams/{k}": v for k, v in self.last_eval.items()})

    def close_logs(self) -> None:
        self.logger.close()

    def collect_and_learn(self) -> None:
        """One vector step of Algorithm 1 for all N vehicles, then U updates once learning started."""
        state = self.state
        # Algorithm 1, lines 12-13: mu, ln sigma <- pi_omega(s); a = tanh(mu + sigma chi), chi ~ N(0, 1)
        # (the squashed Gaussian of Eq. (41); the environment scales a to +-tau_max).
        action = self.agent.act(state)
        # Algorithm 1, lines 14-25: partial states and rewards, A and done (lines 15-17), E_d
        # (lines 18-20), E_r (lines 21-23), s' (Eq. (24)) and r (Eq. (32)), all inside env.step.
        next_state, reward, terminated, truncated, info = self.step_env(action)
        # Algorithm 1, line 26: D <- D u {(s, a, s', r)} with s' the true next state (before any
        # auto-reset) and the done flags kept apart: terminated (A = [1, x]) and truncated (A = [0, 1]).
        self.buffer.add(state, action, reward, info["final_state"], terminated, truncated)
        self.stats.add_step(reward, terminated, truncated, info)
        self.step += self.env.num_envs  # C counts vehicle-steps
        self.env_steps += 1
        # Algorithm 1, line 27: if |D| == B then (or |D| >= learning_starts).
        if self.learning_started():
            for _ in range(self.cfg.agent.updates_per_step):
                batch = self.buffer.sample(self.cfg.agent.batch_size)  # Algorithm 1, line 28
                metrics = self.agent.update(batch)  # Algorithm 1, lines 29-32: Eq. (38), (44), (47), (39)
                self.stats.add_update(metrics)
                self.updates += 1
        # Algorithm 1, line 35: t <- t + 1, s <- s'. Line 36 (until done) and lines 8-10 (reset)
        # happen per vehicle inside env.step: a finished vehicle already starts its next episode.
        self.state = next_state

    def step_env(self, action: torch.Tensor):
        """``env.step(action)``; an action that is NaN or inf stops the run as diverged."""
        try:
            return self.env.step(action)
        except ValueError:
            if not bool(torch.isfinite(action).all()):
                raise TrainingDiverged(self._diverged_message("the policy produced NaN/inf actions")) from None
            raise

    # ------------------------------------------------------------ evaluation
    def evaluate_now(self, progress: Progress | None = None) -> dict[str, float]:
        """Sec. 4: E deterministic episodes (``etsac.training.periodic_eval``); logs and the figure (and
        best.pt under ``select_episodes=0``)."""
        cfg = self.cfg
        figure_due = self.figure_due()
        agent = self.agent
        summary, episodes = periodic_evaluation(
            lambda state: agent.act(state, deterministic=True),
            cfg.scenario,
            cfg.eval_episodes,
            seed=cfg.eval_seed_offset + cfg.seed,
            device=self.device,
            record_obstacles=figure_due,
        )
        self.record_evaluation(summary, episodes, figure_due)
        if progress is not None and cfg.progress:
            progress.update(self.step, eval_return=summary["return_mean"])
        return summary

    def figure_due(self) -> bool:
        """Whether this evaluation draws the trajectory figure (every ``figure_every``-th)."""
        return bool(self.cfg.figure_every) and self.evaluations % self.cfg.figure_every == 0

    def record_evaluation(self, summary: dict[str, float], episodes, figure_due: bool) -> None:
        """Log an evaluation's summary (eval.csv, TensorBoard, train.log), its figure, and keep
        best.pt under ``select_episodes=0``."""
        cfg = self.cfg
        learning = self.learning_started()
        row = {
            "step": self.step,
            "env_steps": self.env_steps,
            "wall_time": self.wall_time(),
            "learning_started": int(learning),
            **summary,
        }
        self.logger.log_eval(self.step, row, {**summary, "learning_started": float(learning)})
        if figure_due:
            figure = trajectory_figure(episodes, cfg.scenario, index=0, title_prefix=f"C = {self.step:,}, ")
            self.logger.log_image("eval/trajectory", figure_image(figure, dpi=60), self.step)
        self.evaluations += 1
        self.last_eval = summary
        self.last_eval_step = self.step
        self.next_eval = next_multiple(self.step, cfg.eval_every)
        log.info(
            "%seval @ C = %d: return %.4f [%.4f, %.4f], success %.2f, collision %.2f, out of area %.2f, timeout %.2f",
            self.name,
            self.step,
            summary["return_mean"],
            summary["return_min"],
            summary["return_max"],
            summary["success_rate"],
            summary["collision_rate"],
            summary["out_of_area_rate"],
            summary["timeout_rate"],
        )
        if cfg.select_episodes == 0 and summary["return_mean"] > self.best_return:
            self.best_return = summary["return_mean"]
            self._save_best()

    def select_best(self) -> None:
        """Choose best.pt on ``select_episodes`` deterministic episodes (not on the 10 of Sec. 4).

        The episodes are the first ``select_episodes`` of the in-training evaluation seed (the 10
        periodic layouts among them, none of ``etsac.evaluate``'s held-out ones). The policy with the
        highest rate of ``select_metric`` wins (reaching the target, or reaching it without a step in an
        unsafe area), ties broken by the mean return. Nothing here draws from the training
        generators, so training is the same with any ``select_episodes`` and ``select_metric``.
        """
        cfg = self.cfg
        if cfg.select_episodes == 0:
            return  # best.pt follows the periodic evaluation (evaluate_now)
        agent = self.agent
        summary, _ = periodic_evaluation(
            lambda state: agent.act(state, deterministic=True),
            cfg.scenario,
            cfg.select_episodes,
            seed=cfg.eval_seed_offset + cfg.seed,
            device=self.device,
        )
        self.record_selection(summary)

    def record_selection(self, summary: dict[str, float]) -> None:
        """Log a selection evaluation (selection.csv, train.log) and write best.pt if it ranks first."""
        cfg = self.cfg
        score = (summary[f"{cfg.select_metric}_rate"], summary["return_mean"])
        improved = score > self.best_selection
        row = {"step": self.step, "episodes": cfg.select_episodes, **summary, "best": int(improved)}
        self.logger.log_selection(self.step, row)
        self.last_selection = row
        episodes = f"{cfg.select_episodes} episode{'s' if cfg.select_episodes != 1 else ''}"
        log.info(
            "%sselection @ C = %d (%s): success %.3f, safe success %.3f, return %.4f%s",
            self.name,
            self.step,
            episodes,
            summary["success_rate"],
            summary["safe_success_rate"],
            summary["return_mean"],
            " -> best.pt" if improved else "",
        )
        if improved:
            self.best_selection = score
            self._save_best()

    def _save_best(self) -> None:
        self._check_parameters()
        ckpt.save_checkpoint(self._checkpoint(with_buffer=False), self.checkpoint_dir / files.BEST)

    # --------------------------------------------------------------- logging
    def log_interval(self) -> None:
        """Interval means to TensorBoard and train.csv, then the NaN/inf check (one host sync)."""
        row = self.stats.summary()
        self.episodes_logged += int(row["env/episodes"])
        now = time.monotonic()
        then, step, updates, env_steps = self._last_log
        seconds = max(now - then, 1e-9)
        row.update(
            {
                "env_steps": self.env_steps,
                "updates": self.updates,
                "wall_time": self.wall_time(),
                "train/episodes": self.episodes_logged,
                "train/buffer_size": len(self.buffer),
                "train/learning_started": int(self.learning_started()),
                "perf/steps_per_s": (self.step - step) / seconds,
                "perf/updates_per_s": (self.updates - updates) / seconds,
                "perf/env_steps_per_s": (self.env_steps - env_steps) / seconds,
            }
        )
        self._last_log = (now, self.step, self.updates, self.env_steps)
        self.next_log = next_multiple(self.step, self.cfg.log_every)
        bad = [
            key
            for key, value in row.items()
            if isinstance(value, float) and not math.isfinite(value) and key.split("/")[0] in ("loss", "sac", "env")
        ]
        self.logger.log_train(self.step, row)
        if bad:
            raise TrainingDiverged(self._diverged_message(f"{bad[0]} is {row[bad[0]]}"))
        self._check_parameters()

    def _parameter_tensors(self) -> list[torch.Tensor]:
        """Every tensor of the networks and the temperature (for the NaN/inf check)."""
        return [
            p for module in (self.agent.actor, self.agent.critic, self.agent.critic_target) for p in module.parameters()
        ] + [self.agent.log_alpha]

    def _check_parameters(self) -> None:
        tensors = self._parameter_tensors()
        if not bool(torch.stack([t.detach().isfinite().all() for t in tensors]).all()):
            raise TrainingDiverged(self._diverged_message("a network parameter or log_alpha is NaN/inf"))

    def checkpoint_path(self) -> Path:
        """The checkpoint a ``resume=`` of this run continues from."""
        return self.checkpoint_dir / files.LATEST

    def _diverged_message(self, what: str) -> str:
        if self.last_checkpoint_step is None:
            kept = "no checkpoint had been written yet"
        else:
            kept = f"the last good checkpoint is {self.checkpoint_path()} (C = {self.last_checkpoint_step})"
        return f"training diverged at C = {self.step}: {self.name}{what}; stopped without saving, {kept}."

    def wall_time(self) -> float:
        """Seconds of training wall time of this run, across resumes."""
        return self.elapsed_before + time.monotonic() - self._clock_start

    def _hparams(self) -> dict:
        cfg = self.cfg
        values: dict = {
            "scenario": cfg.scenario.name,
            "preset": cfg.preset,
            "seed": cfg.seed,
            "num_envs": cfg.num_envs,
            "total_steps": cfg.total_steps,
            "device": cfg.device,
        }
        for key, value in config_to_dict(cfg.agent).items():
            values[f"agent/{key}"] = str(value) if isinstance(value, list) else value
        values["disturbance"] = cfg.scenario.disturbance.describe()  # the conditions of the evaluations
        for key, value in cfg.scenario.disturbance.changed().items():
            values[f"disturbance/{key}"] = str(value) if isinstance(value, list) else value
        return values

    # ----------------------------------------------------------- checkpoints
    def save_checkpoint(self) -> dict:
        """Write checkpoints/latest.pt atomically (after checking that the parameters are finite);
        returns what was written."""
        self._check_parameters()
        checkpoint = self._checkpoint(with_buffer=self.cfg.save_buffer)
        ckpt.save_checkpoint(checkpoint, self.checkpoint_dir / files.LATEST)
        self.last_checkpoint_step = self.step
        self.next_checkpoint = next_multiple(self.step, self.cfg.checkpoint_every)
        return checkpoint

    def _checkpoint(self, with_buffer: bool) -> dict:
        cfg = self.cfg
        state = {
            "format": ckpt.FORMAT,
            "agent": self.agent.state_dict(),
            "counters": {
                "step": self.step,
                "env_steps": self.env_steps,
                "updates": self.updates,
                "episodes": self.episodes_logged + int(self.stats.outcome_counts.sum()),
            },
            "rng": self._rng_state(),
            "config": config_to_dict(cfg),
            "metrics": dict(self.last_eval),
            "selection": dict(self.last_selection),  # the last selection evaluation (best.pt: the one that chose it)
            "env": self.env.state_dict(),
            "workspace": {
                "next_eval": self.next_eval,
                "next_log": self.next_log,
                "next_checkpoint": next_multiple(self.step, cfg.checkpoint_every),
                "evaluations": self.evaluations,
                "best_return": self.best_return,
                "best_selection": list(self.best_selection),
                "best_selection_metric": cfg.select_metric,
                "last_eval_step": self.last_eval_step,
                "episodes_logged": self.episodes_logged,
                "elapsed": self.wall_time(),
                "stats": self.stats.state_dict(),
                "buffer_saved": with_buffer,
                "finished": self.finished,
            },
        }
        if with_buffer:
            state["buffer"] = self.buffer.state_dict()
        return state

    def _restore(self, saved: dict) -> torch.Tensor:
        """Continue from a checkpoint: agent, buffer (if saved), env, counters, RNG."""
        self.agent.load_state_dict(saved["agent"])
        if "buffer" in saved:
            self.buffer.load_state_dict(saved["buffer"])
        else:
            log.warning(
                "the checkpoint holds no replay buffer (save_buffer=false): D starts empty and learning "
                "waits until it refills"
            )
        state = self.env.load_state_dict(saved["env"])
        counters, work = saved["counters"], saved["workspace"]
        self.step, self.env_steps, self.updates = counters["step"], counters["env_steps"], counters["updates"]
        self.next_eval, self.next_log = work["next_eval"], work["next_log"]
        self.next_checkpoint = next_multiple(self.step, self.cfg.checkpoint_every)
        self.evaluations, self.best_return = work["evaluations"], work["best_return"]
        # Checkpoints written before best.pt had its own selection lack these: the next selection wins.
        self.best_selection = tuple(work.get("best_selection", (-math.inf, -math.inf)))
        if work.get("best_selection_metric", "success") != self.cfg.select_metric:  # ranked by another metric
            log.info(
                "select_metric is now %s: the next selection evaluation chooses best.pt afresh", self.cfg.select_metric
            )
            self.best_selection = (-math.inf, -math.inf)
        self.last_selection = dict(saved.get("selection", {}))
        self.last_eval, self.last_eval_step = dict(saved["metrics"]), work["last_eval_step"]
        self.episodes_logged, self.elapsed_before = work["episodes_logged"], work["elapsed"]
        self.stats.load_state_dict(work["stats"])
        self.last_checkpoint_step = self.step
        self._set_rng_state(saved["rng"])
        return state

    def _rng_state(self) -> dict:
        return ckpt.rng_state(self.device)

    def _set_rng_state(self, state: dict) -> None:
        ckpt.set_rng_state(state, self.device)


class _StopOnSignal:
    """While active, SIGINT, SIGTERM and SIGUSR2 set ``workspace.stop_signal`` (the loop then
    checkpoints and stops between two steps); a second SIGINT interrupts at once. Only in the main
    thread. SIGUSR2 is what submitit (Hydra's submitit launcher) has Slurm send a job before its time
    limit: once the checkpoint is written, ``chain`` hands the signal to the handler
    that was there before (submitit's, which requeues the job; the requeued job continues with
    ``resume=auto``)."""

    SIGNALS = (signal.SIGINT, signal.SIGTERM, signal.SIGUSR2)

    def __init__(self, workspace: Workspace):
        self.workspace = workspace
        self.previous: dict[int, object] = {}

    def chain(self, signum: int) -> None:
        """Call the handler that was installed for ``signum`` before this one, if it is a function."""
        previous = self.previous.get(signum)
        if signum != signal.SIGINT and callable(previous):
            previous(signum, None)

    def _handle(self, signum, frame) -> None:
        if self.workspace.stop_signal is not None and signum == signal.SIGINT:
            raise KeyboardInterrupt
        self.workspace.stop_signal = signum
        log.warning(
            "%s received: writing a checkpoint and stopping (press Ctrl-C again to abort at once)",
            signal.Signals(signum).name,
        )

    def __enter__(self):
        if threading.current_thread() is threading.main_thread():
            for signum in self.SIGNALS:
                self.previous[signum] = signal.signal(signum, self._handle)
        return self

    def __exit__(self, *exc) -> None:
        for signum, handler in self.previous.items():
            signal.signal(signum, handler)
        self.previous.clear()
