"""Starting, resuming and ``init_from``: the one place where ``etsac.train`` and ``run_training``
build the run they train.

``start(cfg, run_dir)`` builds a new ``SingleRun`` or, with ``cfg.seeds``, a ``Study`` (from the
networks of ``init_from`` when it is set); ``resume(run_dir, composed, overrides)`` continues the run
or study of ``run_dir`` from its checkpoint, under the checkpoint's config with the overrides a
resume may change (``resumed_config``); a run whose budget is spent raises ``NothingLeft`` before
anything is built. Both set torch's thread count from the config.
"""

from __future__ import annotations

import logging
from collections.abc import Sequence
from pathlib import Path

import torch
from hydra.core.override_parser.overrides_parser import OverridesParser

from etsac import run_directory as files
from etsac.checkpoint import CheckpointError, read_checkpoint
from etsac.training.config import RESUMABLE_FIELDS, ConfigError, TrainConfig, config_from_dict
from etsac.training.single_run import SingleRun
from etsac.training.study import Study

log = logging.getLogger(__name__)


def start(cfg: TrainConfig, run_dir: Path, overrides: Sequence[str] = ()) -> SingleRun | Study:
    """A new run of ``cfg`` in ``run_dir`` (a study when ``cfg.seeds`` is set), from ``init_from``'s
    networks when it names a checkpoint. ``overrides``: the command line's (a study's learners record them)."""
    torch.set_num_threads(cfg.torch_threads)
    initial_agents = initial_agents_of(cfg)
    if cfg.seeds is not None:
        return Study(cfg, Path(run_dir), initial_agents=initial_agents, overrides=overrides)
    return SingleRun(cfg, Path(run_dir), initial_agent=initial_agents[0] if initial_agents else None)


def resume(run_dir: Path, composed: TrainConfig, overrides: Sequence[str]) -> SingleRun | Study:
    """Continue the run or study in ``run_dir`` from its latest checkpoint (``study.pt`` for a
    study). ``composed``: this invocation's validated config; ``overrides``: its command line.

    Raises ``CheckpointError`` (no or a bad checkpoint) or ``ResumeError`` with one sentence.
    """
    run_dir = Path(run_dir)
    if files.is_study(run_dir):
        study = files.read_study_checkpoint(run_dir)
        cfg = resumed_config(study["learners"][0]["config"], composed, list(overrides), run_dir, seeds=study["seeds"])
        refuse_if_spent(study["learners"][0], cfg, run_dir)
        torch.set_num_threads(cfg.torch_threads)
        log.info(
            "resuming the study %s (seeds %s) at C = %d",
            run_dir,
            study["seeds"],
            study["learners"][0]["counters"]["step"],
        )
        return Study(cfg, run_dir, study["learners"], overrides=overrides)
    latest = files.resume_checkpoint(run_dir)
    if not latest.is_file():
        raise CheckpointError(
            f"no checkpoint at {latest}; resume needs a run directory with {files.CHECKPOINTS}/{files.LATEST}."
        )
    checkpoint = read_checkpoint(latest)
    cfg = resumed_config(checkpoint["config"], composed, list(overrides), run_dir)
    refuse_if_spent(checkpoint, cfg, run_dir)
    torch.set_num_threads(cfg.torch_threads)
    log.info("resuming %s at C = %d", run_dir, checkpoint["counters"]["step"])
    return SingleRun(cfg, run_dir, checkpoint)


def initial_agents_of(cfg: TrainConfig) -> list[dict] | None:
    """The agent ``state_dict`` each learner starts from (one for a single run; ``files.init_checkpoints``:
    a study's own learner of each seed, else the one checkpoint or run directory ``init_from`` names),
    or ``None`` without ``init_from``; raises ``CheckpointError`` when one cannot be read."""
    if not cfg.init_from:
        return None
    try:
        sources = files.init_checkpoints(cfg.init_from, cfg.seeds)
    except ValueError as err:
        raise CheckpointError(str(err)) from None
    agents = {}
    for source in dict.fromkeys(sources):
        try:
            agents[source] = read_checkpoint(source, require=("agent",))["agent"]
        except CheckpointError as err:
            raise CheckpointError(f"init_from={cfg.init_from}: {err}") from None
        log.info("starting from the networks and temperature of %s", source)
    return [agents[source] for source in sources]


class ResumeError(ValueError):
    """``resume=`` cannot continue the named run as asked."""


class NothingLeft(ResumeError):
    """``resume=`` names a run whose budget (``total_steps``, ``max_minutes``) is spent: nothing to do.

    ``etsac.train`` says so and exits 0 without writing anything (a requeued job of a finished run
    ends as it should)."""


def refuse_if_spent(checkpoint: dict, cfg: TrainConfig, run_dir: Path) -> None:
    """Raise ``NothingLeft`` when the run of ``checkpoint`` (a learner's) has reached ``cfg.total_steps``
    or spent ``cfg.max_minutes`` of wall time: continuing it would train no step."""
    step, elapsed = checkpoint["counters"]["step"], checkpoint.get("workspace", {}).get("elapsed", 0.0)
    if step >= cfg.total_steps:
        spent = f"it reached total_steps={cfg.total_steps:,}"
    elif cfg.max_minutes and elapsed >= 60.0 * cfg.max_minutes:
        spent = f"its wall-clock budget max_minutes={cfg.max_minutes:g} is spent ({elapsed / 60.0:.1f} min)"
    else:
        return
    raise NothingLeft(
        f"{run_dir} has nothing left to train: {spent} at C = {step:,}; nothing was written (raise "
        f"total_steps or max_minutes to train further, e.g. resume={run_dir} total_steps={2 * max(step, 1)})."
    )


def resumed_config(
    saved: dict, composed: TrainConfig, overrides: list[str], run_dir: Path, seeds: list[int] | None = None
) -> TrainConfig:
    """The config of a resumed run: the checkpoint's, with the allowed command-line overrides.

    Args:
        saved: the checkpoint's ``"config"``. composed: this invocation's validated config.
        overrides: this invocation's command-line overrides (``hydra.overrides.task``).
        run_dir: the run being resumed (for messages). seeds: a study's seeds (its learners'
            checkpoints hold single-run configs).
    Raises ``ResumeError`` when an override would change what is learnt (scenario, agent, ...).
    """
    config = config_from_dict(saved)
    if seeds is not None:  # a study: the learners' config, for all of them
        config.seeds = list(seeds)
    if "select_episodes" not in saved:  # a run started before best.pt had its own selection keeps its rule
        config.select_episodes = 0
    for override in OverridesParser.create().parse_overrides(overrides):
        key = override.key_or_group
        if key == "resume" or key.startswith("hydra"):
            continue
        if key == "seeds" and seeds is not None and list(composed.seeds or []) == list(seeds):
            continue
        if key == "scenario":
            asked = override.value()
            if asked != config.scenario.name:
                raise ResumeError(
                    f"{run_dir} was trained on scenario '{config.scenario.name}' and cannot be resumed with "
                    f"scenario={asked}; drop the scenario override or start a new run."
                )
            continue
        if key not in RESUMABLE_FIELDS and _field(composed, key) == _field(config, key):
            continue  # the run's own value, given again (a requeued job's overrides, resume=auto)
        if key not in RESUMABLE_FIELDS:
            raise ResumeError(
                f"{key} cannot be changed when resuming {run_dir} (it would change what is learnt); only "
                f"{', '.join(RESUMABLE_FIELDS)} can. Start a new run to change it."
            )
        setattr(config, key, getattr(composed, key))
    try:
        return config.validate()
    except ConfigError as err:
        raise ResumeError(f"resuming {run_dir}: {err}") from None


def _field(config, key: str):
    """The value of a dotted config key (``agent.tau``), or a marker when there is none."""
    value = config
    for part in key.split("."):
        if not hasattr(value, part):
            return _MISSING
        value = getattr(value, part)
    return value


_MISSING = object()
