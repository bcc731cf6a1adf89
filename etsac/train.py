"""``python -m etsac.train [overrides]``: train ET-SAC on one scenario (Hydra application).

Examples::

    python -m etsac.train scenario=dynamic3d                 # the paper's setting (preset=paper)
    python -m etsac.train scenario=static2d preset=fast      # many vehicles per step, for wall clock
    python -m etsac.train -m scenario=static2d,dynamic2d seed=0,1   # a sweep (basic launcher)
    python -m etsac.train scenario=static2d "seeds=[0,1,2]"  # a study: three learners in one process
    python -m etsac.train resume=outputs/2025-01-01/12-00-00 total_steps=300000
    python -m etsac.train scenario=static2d init_from=runs/a scenario.reward.zeta_ou=0.1   # fine-tune runs/a's policy

From Python: ``run_training(["scenario=dynamic2d", "total_steps=20000"], run_dir="runs/a")``.

Configuration: conf/ (shipped as ``etsac.conf``), schema ``etsac.training.config.TrainConfig``; see
docs/configuration.md. Outputs: the Hydra run directory (``hydra.runtime.output_dir``), see
docs/logging.md. Exit codes: 0 done; 1 a configuration, resume or divergence error (one line on
stderr); 130 after Ctrl-C (SIGINT), 143 after SIGTERM and 140 after SIGUSR2 (submitit's signal before a
Slurm time limit), each once a checkpoint was written.
"""

from __future__ import annotations

import logging
import sys
from dataclasses import dataclass
from datetime import datetime
from pathlib import Path

import hydra
import torch
from hydra.core.hydra_config import HydraConfig
from hydra.errors import CompactHydraException
from hydra.experimental.callback import Callback
from hydra.types import RunMode
from omegaconf import DictConfig

from etsac import run_directory as files
from etsac.checkpoint import CheckpointError
from etsac.configuration import compose, one_sentence
from etsac.run_directory import holds_run
from etsac.training.config import ConfigError, train_config
from etsac.training.diverged import TrainingDiverged
from etsac.training.loop import Interrupted
from etsac.training.start import ResumeError, resume, resumed_config, start

__all__ = ["ResumeError", "resumed_config", "run_training", "main"]

log = logging.getLogger(__name__)


class RunError(CompactHydraException):
    """A user-facing error in a sweep job: Hydra reports the message without a traceback."""


def run(cfg: DictConfig) -> dict:
    """Validate, build the run (new or resumed: ``etsac.training.start``) and train; returns the final evaluation."""
    train_cfg = train_config(cfg)  # every range check, before anything is built
    if train_cfg.resume == AUTO:  # continue the run in this directory if there is one, else start it
        own = Path(HydraConfig.get().runtime.output_dir)
        train_cfg.resume = str(own) if holds_run(own) else None
        if train_cfg.resume:
            log.info("resume=auto: %s holds a run; continuing it", own)
    if train_cfg.device.startswith("cuda") and not torch.cuda.is_available():
        raise ConfigError(f"device={train_cfg.device} was asked for but torch sees no CUDA device; use device=cpu.")
    hydra_cfg = HydraConfig.get()
    overrides = list(hydra_cfg.overrides.task)
    check_seed_overrides(overrides)
    if train_cfg.resume:
        return resume(Path(train_cfg.resume), train_cfg, overrides).train()
    run_dir = Path(hydra_cfg.runtime.output_dir)
    if holds_run(run_dir):
        raise ConfigError(already_holds_run(run_dir))
    return start(train_cfg, run_dir, overrides).train()


AUTO = "auto"  # resume=auto: continue the run in the job's own directory if it holds one (a requeued job)


def already_holds_run(run_dir: Path) -> str:
    return (
        f"{run_dir} already holds a run; continue it with resume={run_dir}, or give the new run another "
        f"directory (hydra.run.dir=...)."
    )


def check_seed_overrides(overrides: list[str]) -> None:
    """``seed=`` and ``seeds=`` name the seeds two ways: refuse the pair with one sentence."""
    keys = {o.split("=", 1)[0].lstrip("+~") for o in overrides}
    if {"seed", "seeds"} <= keys:
        raise ConfigError(
            "seed and seeds cannot be combined: seed=<n> trains one learner, seeds=[...] one learner "
            "per seed in one process; drop one of them."
        )


@dataclass
class TrainingResult:
    """What ``run_training`` returns: the run directory and the last in-training evaluation."""

    run_dir: Path
    metrics: dict[str, float]


def run_training(overrides: list[str] | None = None, run_dir: str | Path | None = None) -> TrainingResult:
    """Train from Python (a notebook, a script): the same configuration as the command line.

    Args:
        overrides: command-line style overrides, composed with Hydra's compose API over conf/
            exactly as ``python -m etsac.train <overrides>`` would (``["scenario=dynamic2d",
            "total_steps=20000"]``); ``resume=`` and sweeps are for the command line.
        run_dir: where the run writes; default ``outputs/<date>/<time>`` under the current
            directory, as the command does. An existing directory that holds a run is refused.

    Returns ``TrainingResult(run_dir, metrics)``, ``metrics`` the last evaluation's summary
    (``return_mean``, ``success_rate``, ...). Raises ``ConfigError`` for a bad override.
    """
    overrides = list(overrides or [])
    if any(o.split("=", 1)[0].lstrip("+~") == "resume" for o in overrides):
        raise ConfigError("run_training starts new runs; resume one with python -m etsac.train resume=<run dir>.")
    try:
        composed = compose("config", overrides)
    except Exception as err:  # Hydra's composition errors: one sentence, as on the command line
        raise ConfigError(one_sentence(err)) from None
    check_seed_overrides(overrides)
    target = Path(run_dir) if run_dir is not None else Path("outputs") / datetime.now().strftime("%Y-%m-%d/%H-%M-%S-%f")
    if holds_run(target):
        raise ConfigError(f"{target} already holds a run; give another run_dir (or resume it from the command line).")
    return TrainingResult(target, start(train_config(composed), target, overrides).train())


def objective(metrics: dict[str, float]) -> float:
    """What a sweeper maximises: the final policy's success rate on the ``select_episodes`` (200)
    selection layouts, held out from training (not ``etsac.evaluate``'s test layouts, which stay
    unseen by any choice); with ``select_episodes=0``, on the last periodic evaluation's 10."""
    return float(metrics.get("selection_success_rate", metrics["success_rate"]))


class SweepSummary(Callback):
    """Hydra callback (conf/config.yaml, ``hydra.callbacks``): at the end of a multirun, say where its
    runs are and the command that evaluates and aggregates them across seeds."""

    def on_multirun_end(self, config: DictConfig, **kwargs) -> None:
        sweep_dir = config.hydra.sweep.dir
        print(
            f"etsac.train: the sweep's runs are in {sweep_dir}; evaluate and aggregate them across seeds with: "
            f"python -m etsac.evaluate sweep={sweep_dir}",
            file=sys.stderr,
        )


@hydra.main(config_path="pkg://etsac.conf", config_name="config", version_base="1.3")
def main(cfg: DictConfig) -> float:
    """Hydra entry point; returns ``objective`` of the finished run (for sweepers such as Optuna)."""
    try:
        return objective(run(cfg))
    except (ConfigError, CheckpointError, ResumeError, TrainingDiverged) as err:
        message = f"etsac.train: {err}"
        if HydraConfig.get().mode == RunMode.RUN:
            print(message, file=sys.stderr)  # one line, no traceback
            sys.exit(1)
        raise RunError(message) from None  # a sweep: mark this job failed, let the others run
    except Interrupted as stop:
        logging.shutdown()
        sys.exit(128 + stop.signum)


# Hydra's own command-line flags (``python -m etsac.train --hydra-help``); any other ``-x`` is a mistake.
HYDRA_FLAGS = frozenset(
    {
        "--help",
        "-h",
        "--hydra-help",
        "--version",
        "--cfg",
        "-c",
        "--resolve",
        "--package",
        "-p",
        "--run",
        "-r",
        "--multirun",
        "-m",
        "--shell-completion",
        "-sc",
        "--config-path",
        "-cp",
        "--config-name",
        "-cn",
        "--config-dir",
        "-cd",
        "--experimental-rerun",
        "--info",
        "-i",
    }
)


def check_overrides(argv: list[str]) -> str | None:
    """Compose the config of a single run once, before Hydra starts it; the error as one line.

    Hydra reports composition errors (an unknown config group option, a value of the wrong type,
    a misspelt key) over several lines; this gives one. A ``resume=`` without a checkpoint is
    refused here too, before Hydra creates the run directory, and so is an ``init_from=`` without one. Sweeps
    (``-m``) are left to Hydra, which
    composes each job on its own.
    """
    for index, arg in enumerate(argv):
        name = arg.split("=", 1)[0]
        if arg.startswith("-") and name not in HYDRA_FLAGS:
            value = arg.split("=", 1)[1] if "=" in arg else (argv[index + 1] if index + 1 < len(argv) else "<value>")
            return (
                f"etsac.train: {name} is not an option; settings are key=value overrides, e.g. "
                f"{name.lstrip('-').replace('-', '_')}={value} (python -m etsac.train --help lists them)."
            )
    if any(arg in ("-m", "--multirun") or arg.startswith("-") for arg in argv):
        return None
    overrides = [arg for arg in argv if not arg.startswith("hydra.") and not arg.startswith("hydra/")]
    try:
        cfg = compose("config", overrides)
    except Exception as err:  # Hydra's ConfigCompositionException, OmegaConf's errors, ...
        return f"etsac.train: {one_sentence(err)}"
    resume = cfg.get("resume")
    if resume == AUTO:
        return None  # the job's own directory decides, once Hydra has made it (run())
    if resume:  # checked before Hydra makes the run directory, so that a wrong path creates nothing
        latest = files.resume_checkpoint(resume)
        if not latest.is_file():
            return (
                f"etsac.train: resume={resume}: no checkpoint at {latest}; "
                "resume needs a run directory written by etsac.train."
            )
    run_dirs = [arg.split("=", 1)[1] for arg in argv if arg.startswith("hydra.run.dir=")]
    if run_dirs and not resume and holds_run(Path(run_dirs[-1])):  # before Hydra writes its files into it
        return f"etsac.train: {already_holds_run(Path(run_dirs[-1]))}"
    init_from = cfg.get("init_from")
    if init_from and not files.checkpoint_of(init_from).is_file():  # the same, for the networks a new run starts from
        return (
            f"etsac.train: init_from={init_from}: no checkpoint at {files.checkpoint_of(init_from)}; give a checkpoint "
            f"file or a run directory written by etsac.train."
        )
    return None


if __name__ == "__main__":
    problem = check_overrides(sys.argv[1:])
    if problem:
        print(problem, file=sys.stderr)
        sys.exit(1)
    main()
