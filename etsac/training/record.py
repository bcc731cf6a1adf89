"""One learner's record: everything a run directory holds about one learner of Algorithm 1.

``LearnerRecord`` writes ``config.yaml``, the logger's eval.csv / train.csv / selection.csv / tb/,
keeps the learner's interval sums, its best return and best selection, and writes its
``checkpoints/latest.pt`` and ``best.pt`` (format ``etsac-checkpoint-v1``, ``etsac.checkpoint``).
It holds no agent, environment or buffer: the collector that does (``SingleRun``, ``Study``) hands
their states over as ``LearnerParts`` when a checkpoint is written, and takes them back from
``learner_parts`` on a resume. A single run holds one record; a study one per learner, each
writing ``<study>/seed<s_k>/`` exactly as the single run of seed s_k writes its directory.
"""

from __future__ import annotations

import logging
import math
import time
from dataclasses import dataclass
from pathlib import Path

import torch

from etsac import checkpoint as ckpt
from etsac import run_directory as files
from etsac.training.config import TrainConfig, config_to_dict, config_yaml
from etsac.training.counters import Counters
from etsac.training.diverged import all_finite, diverged
from etsac.training.interval_stats import IntervalStats
from etsac.training.logger import Logger

log = logging.getLogger(__name__)

NO_SELECTION = (-math.inf, -math.inf)


@dataclass
class LearnerParts:
    """One learner's states in a checkpoint: ``agent`` (``SAC.state_dict()``), ``env`` (its
    vehicles' ``AUVEnv.state_dict()``), ``buffer`` (``ReplayBuffer.state_dict()``, or ``None`` when
    not saved) and ``rng`` (``etsac.checkpoint.rng_state``, its torch generator the learner's)."""

    agent: dict
    env: dict
    buffer: dict | None
    rng: dict


def learner_parts(saved: dict) -> LearnerParts:
    """The states a checkpoint holds for its collector to load."""
    return LearnerParts(saved["agent"], saved["env"], saved.get("buffer"), saved["rng"])


class LearnerRecord:
    """The bookkeeping of one learner, in ``run_dir``.

    Args:
        cfg: the learner's config (a study's learner: the single run of its seed). run_dir: its
            run directory. counters: the run's counters (shared, read here). saved: its checkpoint
            on a resume, else ``None``. name: what its log lines start with (``"seed 3: "`` in a study).
    """

    def __init__(self, cfg: TrainConfig, run_dir: Path, counters: Counters, saved: dict | None = None, name: str = ""):
        self.cfg, self.run_dir, self.counters, self.name = cfg, Path(run_dir), counters, name
        self.stats = IntervalStats(torch.device(cfg.device))
        self.episodes_logged = 0  # finished training episodes in closed log intervals
        self.best_return = -math.inf  # the rule of select_episodes = 0: best periodic-evaluation return
        self.best_selection = NO_SELECTION  # (select_metric's rate, mean return) of best.pt's selection
        self.last_eval: dict[str, float] = {}
        self.last_selection: dict[str, float] = {}
        if saved is not None:
            self._restore(saved)
        self.logger = Logger(self.run_dir, tensorboard=cfg.tensorboard, purge_step=counters.step if saved else None)
        (self.run_dir / files.CONFIG).write_text(config_yaml(cfg))
        self.logger.log_text("config", config_yaml(cfg), counters.step)
        # The conditions every evaluation of this run meets (the training scenario's disturbances).
        self.logger.log_text(
            "eval/conditions", f"{cfg.scenario.name}, disturbance: {cfg.scenario.disturbance.describe()}", counters.step
        )
        self._last_log = (counters.clock_start, counters.step, counters.updates, counters.env_steps)

    def _restore(self, saved: dict) -> None:
        work = saved["workspace"]
        self.best_return = work["best_return"]
        # Checkpoints written before best.pt had its own selection lack these: the next selection wins.
        self.best_selection = tuple(work.get("best_selection", NO_SELECTION))
        if work.get("best_selection_metric", "success") != self.cfg.select_metric:  # ranked by another metric
            log.info(
                "select_metric is now %s: the next selection evaluation chooses best.pt afresh", self.cfg.select_metric
            )
            self.best_selection = NO_SELECTION
        self.last_selection = dict(saved.get("selection", {}))
        self.last_eval = dict(saved["metrics"])
        self.episodes_logged = work["episodes_logged"]
        self.stats.load_state_dict(work["stats"])

    def checkpoint_path(self) -> Path:
        """The checkpoint a ``resume=`` of this learner's run directory continues from."""
        return files.checkpoints_dir(self.run_dir) / files.LATEST

    def check_parameters(self, parameters: list[torch.Tensor]) -> None:
        """Raise ``TrainingDiverged`` if a network parameter or log_alpha is NaN/inf."""
        if not all_finite(parameters):
            raise diverged(
                self.counters, "a network parameter or log_alpha is NaN/inf", self.checkpoint_path(), self.name
            )

    # ------------------------------------------------------------ evaluations
    def record_evaluation(self, summary: dict[str, float], episodes, figure_due: bool, learning: bool) -> bool:
        """Log a periodic evaluation (eval.csv, TensorBoard, train.log) and its figure; returns
        whether best.pt is to be written (``select_episodes=0``: the best mean return so far)."""
        cfg, counters = self.cfg, self.counters
        row = {
            "step": counters.step,
            "env_steps": counters.env_steps,
            "wall_time": counters.wall_time(),
            "learning_started": int(learning),
            **summary,
        }
        self.logger.log_eval(counters.step, row, {**summary, "learning_started": float(learning)})
        if figure_due:
            from etsac.plotting.trajectory import figure_image, trajectory_figure  # matplotlib: only when drawn

            figure = trajectory_figure(episodes, cfg.scenario, index=0, title_prefix=f"C = {counters.step:,}, ")
            self.logger.log_image("eval/trajectory", figure_image(figure, dpi=60), counters.step)
        self.last_eval = summary
        log.info(
            "%seval @ C = %d: return %.4f [%.4f, %.4f], success %.2f, collision %.2f, out of area %.2f, timeout %.2f",
            self.name,
            counters.step,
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
            return True
        return False

    def record_selection(self, summary: dict[str, float]) -> bool:
        """Log a selection evaluation (selection.csv, train.log); returns whether it ranks first
        (the highest ``select_metric`` rate, ties broken by the mean return): best.pt is to be written."""
        cfg = self.cfg
        score = (summary[f"{cfg.select_metric}_rate"], summary["return_mean"])
        improved = score > self.best_selection
        row = {"step": self.counters.step, "episodes": cfg.select_episodes, **summary, "best": int(improved)}
        self.logger.log_selection(self.counters.step, row)
        self.last_selection = row
        episodes = f"{cfg.select_episodes} episode{'s' if cfg.select_episodes != 1 else ''}"
        log.info(
            "%sselection @ C = %d (%s): success %.3f, safe success %.3f, return %.4f%s",
            self.name,
            self.counters.step,
            episodes,
            summary["success_rate"],
            summary["safe_success_rate"],
            summary["return_mean"],
            " -> best.pt" if improved else "",
        )
        if improved:
            self.best_selection = score
        return improved

    # ----------------------------------------------------------------- logging
    def log_interval(self, buffer_size: int, learning: bool, parameters: list[torch.Tensor]) -> None:
        """Interval means to TensorBoard and train.csv, then the NaN/inf check (one host sync)."""
        counters = self.counters
        row = self.stats.summary()
        self.episodes_logged += int(row["env/episodes"])
        now = time.monotonic()
        then, step, updates, env_steps = self._last_log
        seconds = max(now - then, 1e-9)
        row.update(
            {
                "env_steps": counters.env_steps,
                "updates": counters.updates,
                "wall_time": counters.wall_time(),
                "train/episodes": self.episodes_logged,
                "train/buffer_size": buffer_size,
                "train/learning_started": int(learning),
                "perf/steps_per_s": (counters.step - step) / seconds,
                "perf/updates_per_s": (counters.updates - updates) / seconds,
                "perf/env_steps_per_s": (counters.env_steps - env_steps) / seconds,
            }
        )
        self._last_log = (now, counters.step, counters.updates, counters.env_steps)
        bad = [
            key
            for key, value in row.items()
            if isinstance(value, float) and not math.isfinite(value) and key.split("/")[0] in ("loss", "sac", "env")
        ]
        self.logger.log_train(counters.step, row)
        if bad:
            raise diverged(counters, f"{bad[0]} is {row[bad[0]]}", self.checkpoint_path(), self.name)
        self.check_parameters(parameters)

    def log_hparams(self) -> None:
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
        self.logger.log_hparams(values, {f"hparams/{k}": v for k, v in self.last_eval.items()})

    def close(self) -> None:
        self.logger.close()

    # ------------------------------------------------------------- checkpoints
    def checkpoint(self, parts: LearnerParts) -> dict:
        """This learner's checkpoint (format ``etsac-checkpoint-v1``) with ``parts``' states."""
        counters = self.counters
        state = {
            "format": ckpt.FORMAT,
            "agent": parts.agent,
            "counters": {
                "step": counters.step,
                "env_steps": counters.env_steps,
                "updates": counters.updates,
                "episodes": self.episodes_logged + int(self.stats.outcome_counts.sum()),
            },
            "rng": parts.rng,
            "config": config_to_dict(self.cfg),
            "metrics": dict(self.last_eval),
            "selection": dict(self.last_selection),  # the last selection evaluation (best.pt: the one that chose it)
            "env": parts.env,
            "workspace": {
                **counters.state(),
                "best_return": self.best_return,
                "best_selection": list(self.best_selection),
                "best_selection_metric": self.cfg.select_metric,
                "episodes_logged": self.episodes_logged,
                "stats": self.stats.state_dict(),
                "buffer_saved": parts.buffer is not None,
            },
        }
        if parts.buffer is not None:
            state["buffer"] = parts.buffer
        return state

    def save_latest(self, parts: LearnerParts, parameters: list[torch.Tensor]) -> dict:
        """Write checkpoints/latest.pt atomically once the parameters are checked finite; returns it."""
        self.check_parameters(parameters)
        checkpoint = self.checkpoint(parts)
        ckpt.save_checkpoint(checkpoint, self.checkpoint_path())
        return checkpoint

    def save_best(self, parts: LearnerParts, parameters: list[torch.Tensor]) -> None:
        """Write checkpoints/best.pt (without the buffer) once the parameters are checked finite."""
        self.check_parameters(parameters)
        ckpt.save_checkpoint(self.checkpoint(parts), files.checkpoints_dir(self.run_dir) / files.BEST)
