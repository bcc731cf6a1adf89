"""``python -m etsac.train [overrides]``: train ET-SAC on one scenario (Hydra application).

Examples::

    python -m etsac.train scenario=dynamic3d                 # the paper's setting (preset=paper)
    python -m etsac.train scenario=static2d preset=fast      # many vehicles per step, for wall clock
    python -m etsac.train -m scenario=static2d,dynamic2d seed=0,1   # a sweep (basic launcher)
    python -m etsac.train scenario=static2d "seeds=[0,1,2]"  # a study: three learners in one process
    python -m etsac.train resume=outputs/2025-01-01/12-00-00-000000 total_steps=300000
    python -m etsac.train scenario=static2d init_from=runs/a scenario.reward.zeta_ou=0.1   # fine-tune runs/a's policy

From Python: ``run_training(["scenario=dynamic2d", "total_steps=20000"], run_dir="runs/a")``.

Configuration: conf/ (shipped as ``etsac.conf``), schema ``etsac.training.config.TrainConfig``; see
docs/configuration.md. Outputs: the Hydra run directory (``hydra.runtime.output_dir``), see
docs/logging.md. Exit codes: 0 done (also a ``resume=`` with nothing left to train: one line, nothing
written); 1 a configuration, resume or divergence error (one line on stderr, and nothing the refused
run created is left: ``etsac.training.made_folders``); 130 after Ctrl-C (SIGINT), 143 after SIGTERM
and 140 after SIGUSR2 (submitit's signal before a Slurm time limit), each once a checkpoint was
written (130 also for a Ctrl-C while the run is built, before any training: then nothing is kept).
"""

from __future__ import annotations

import logging
import os
import signal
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
from etsac.atomic import output_problem
from etsac.checkpoint import CheckpointError
from etsac.configuration import compose, one_sentence
from etsac.run_directory import holds_run
from etsac.training.config import ConfigError, TrainConfig, train_config
from etsac.training.diverged import TrainingDiverged
from etsac.training.fits import memory_problem
from etsac.training.loop import Interrupted
from etsac.training.made_folders import (
    keep_made,
    outermost_new,
    remove_empty_sweep,
    remove_made,
    remove_refused_job,
    remove_refused_run,
)
from etsac.training.start import NothingLeft, ResumeError, resume, resumed_config, start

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
    hydra_cfg = HydraConfig.get()
    overrides = list(hydra_cfg.overrides.task)
    check_start(train_cfg, overrides)
    try:  # building: layouts are sampled, networks made; Ctrl-C here stops before anything is trained
        if train_cfg.resume:
            job = resume(Path(train_cfg.resume), train_cfg, overrides)
        else:
            run_dir = Path(hydra_cfg.runtime.output_dir)
            if holds_run(run_dir):
                raise ConfigError(already_holds_run(run_dir))
            job = start(train_cfg, run_dir, overrides)
    except KeyboardInterrupt:
        raise StoppedBeforeTraining() from None
    keep_made()  # what the run writes from here on is its output
    return job.train()


class StoppedBeforeTraining(Exception):
    """Ctrl-C (SIGINT) arrived while the run was being built (layouts, networks): nothing was trained."""


def check_start(train_cfg: TrainConfig, overrides: list[str]) -> None:
    """The refusals of a valid config that need no run directory, as ``ConfigError``: a CUDA device
    that is not there, ``seed`` beside ``seeds``, and a new run too large for its device's memory."""
    if train_cfg.device.startswith("cuda") and not torch.cuda.is_available():
        raise ConfigError(f"device={train_cfg.device} was asked for but torch sees no CUDA device; use device=cpu.")
    check_seed_overrides(overrides)
    problem = None if train_cfg.resume else memory_problem(train_cfg)  # a resumed run fitted when it started
    if problem:
        raise ConfigError(problem)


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
        run_dir: where the run writes; default ``outputs/<date>/<time>-<microseconds>`` under the current
            directory, as the command does. An existing directory that holds a run is refused.

    Returns ``TrainingResult(run_dir, metrics)``, ``metrics`` the last evaluation's summary
    (``return_mean``, ``success_rate``, ...). Raises ``ConfigError`` with one sentence, before any
    work, for a bad override, overrides that are not a list of strings, and a ``run_dir`` that is not
    a path or cannot be written; a run refused (or interrupted) while it is built leaves no ``run_dir``.
    """
    overrides = api_overrides(overrides)
    if any(o.split("=", 1)[0].lstrip("+~") == "resume" for o in overrides):
        raise ConfigError("run_training starts new runs; resume one with python -m etsac.train resume=<run dir>.")
    if run_dir is not None and not isinstance(run_dir, (str, Path)):
        raise ConfigError(
            f"run_dir must be a path (a str or a pathlib.Path), got {type(run_dir).__name__} {run_dir!r}."
        )
    try:
        composed = compose("config", overrides)
    except Exception as err:  # Hydra's composition errors: one sentence, as on the command line
        raise ConfigError(one_sentence(err)) from None
    target = Path(run_dir) if run_dir is not None else Path("outputs") / datetime.now().strftime("%Y-%m-%d/%H-%M-%S-%f")
    problem = output_problem(target, folder=True)
    if problem:
        raise ConfigError(f"run_dir={str(target)!r} cannot hold the run: {problem}; give a folder you can write to.")
    if holds_run(target):
        raise ConfigError(f"{target} already holds a run; give another run_dir (or resume it from the command line).")
    train_cfg = train_config(composed)
    check_start(train_cfg, overrides)
    outermost = outermost_new(target)
    try:
        job = start(train_cfg, target, overrides)
    except BaseException:  # a refusal or Ctrl-C while building: leave nothing this call created
        remove_made(target, outermost)
        raise
    return TrainingResult(target, job.train())


def api_overrides(overrides) -> list[str]:
    """``run_training``'s overrides as a list of strings; anything else is refused with one sentence."""
    if overrides is None:
        return []
    if isinstance(overrides, str):
        raise ConfigError(
            f"overrides must be a list of key=value strings, got the string {overrides!r}; "
            f"write [{', '.join(repr(o) for o in overrides.split())}]."
        )
    if not isinstance(overrides, (list, tuple)) or not all(isinstance(o, str) for o in overrides):
        raise ConfigError(
            f"overrides must be a list of key=value strings such as ['scenario=dynamic2d'], got {overrides!r}."
        )
    return list(overrides)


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
    except NothingLeft as finished:  # resume= of a finished run: say so, write nothing, succeed
        remove_refused()
        print(f"etsac.train: {finished}", file=sys.stderr)
        if HydraConfig.get().mode == RunMode.RUN:
            sys.exit(0)
        return float("nan")
    except (ConfigError, CheckpointError, ResumeError, TrainingDiverged) as err:
        message = f"etsac.train: {err}"
        if not isinstance(err, TrainingDiverged):  # refused before any training: leave nothing it created
            remove_refused()
        if HydraConfig.get().mode == RunMode.RUN:
            print(message, file=sys.stderr)  # one line, no traceback
            sys.exit(1)
        raise RunError(message) from None  # a sweep: mark this job failed, let the others run
    except StoppedBeforeTraining:
        remove_refused()
        print(
            "etsac.train: stopped by SIGINT while the run was being built; nothing was trained or kept.",
            file=sys.stderr,
        )
        logging.shutdown()
        if HydraConfig.get().mode == RunMode.RUN:  # nothing to finalise: leave at once, not after a
            sys.stdout.flush()  # teardown of torch's and Hydra's modules that takes seconds on a busy host
            sys.stderr.flush()
            os._exit(128 + signal.SIGINT)
        sys.exit(128 + signal.SIGINT)
    except Interrupted as stop:
        logging.shutdown()
        sys.exit(128 + stop.signum)


def remove_refused() -> None:
    """What a refused job created goes: a run's new directory (or, in a directory that existed, the
    Hydra files and log it added), a sweep job's folder of Hydra files (``etsac.training.made_folders``)."""
    hydra_cfg = HydraConfig.get()
    if hydra_cfg.mode == RunMode.RUN:
        remove_refused_run()
    else:
        remove_refused_job(hydra_cfg.runtime.output_dir, f"{hydra_cfg.job.name}.log")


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
    if any(arg in ("-m", "--multirun") for arg in argv):
        return folder_problem(argv, "hydra.sweep.dir", "multirun")
    if any(arg.startswith("-") for arg in argv):
        return None
    overrides = [arg for arg in argv if not arg.startswith("hydra.") and not arg.startswith("hydra/")]
    try:
        cfg = compose("config", overrides)
    except Exception as err:  # Hydra's ConfigCompositionException, OmegaConf's errors, ...
        return f"etsac.train: {one_sentence(err)}"
    try:  # every range check and the start-up refusals, before Hydra makes the run directory
        check_start(train_config(cfg), overrides)
    except ConfigError as err:
        return f"etsac.train: {err}"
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
    problem = None if resume else folder_problem(argv, "hydra.run.dir", "outputs")
    if problem:
        return problem
    run_dirs = [arg.split("=", 1)[1] for arg in argv if arg.startswith("hydra.run.dir=")]
    if run_dirs and not resume and holds_run(Path(run_dirs[-1])):  # before Hydra writes its files into it
        return f"etsac.train: {already_holds_run(Path(run_dirs[-1]))}"
    init_from = cfg.get("init_from")
    if init_from:  # the same, for the networks a new run (each learner of a study) starts from
        seeds = cfg.get("seeds")
        try:
            sources = files.init_checkpoints(init_from, list(seeds) if seeds is not None else None)
        except ValueError as err:
            return f"etsac.train: {err}"
        for source in sources:
            if not source.is_file():
                return (
                    f"etsac.train: init_from={init_from}: no checkpoint at {source}; give a checkpoint "
                    f"file, a run directory or a study written by etsac.train."
                )
    return None


def folder_problem(argv: list[str], key: str, default: str) -> str | None:
    """The one line refusing a run or sweep folder (``key=`` in ``argv``, else ``default`` under the
    current directory) that cannot be made or written, or ``None``."""
    given = [arg.split("=", 1)[1] for arg in argv if arg.startswith(f"{key}=")]
    problem = output_problem(given[-1] if given else default, folder=True)
    if problem is None:
        return None
    named = f"{key}={given[-1]}" if given else f"the default folder {default}/ (in the current directory)"
    return f"etsac.train: {named} cannot hold the run: {problem}; give a folder you can write to ({key}=<folder>)."


if __name__ == "__main__":
    problem = check_overrides(sys.argv[1:])
    if problem:
        print(problem, file=sys.stderr)
        sys.exit(1)
    try:
        main()
    finally:  # a multirun whose jobs were all refused leaves no sweep folder
        remove_empty_sweep()
