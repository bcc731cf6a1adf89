"""What a run's own records say about its course: where learning started, where it was resumed, and
how many episodes each in-training evaluation ran; read for the learning-curve figure.

- the learning start: the C that train.log names (``learning started at C = 5008``); without that
  line, the first C of the loop's steps of N = ``num_envs`` vehicle-steps at which the buffer holds
  ``agent.learning_starts`` (else ``agent.buffer_capacity``) transitions, from config.yaml; without
  either, ``None`` (the caller falls back on eval.csv's first row with ``learning_started`` = 1);
- the resumes: every ``resuming <dir> at C = <n>`` line of train.log;
- the episodes of an evaluation: config.yaml's ``eval_episodes``.
"""

from __future__ import annotations

import math
import re
from pathlib import Path

import yaml

from etsac import run_directory as files

LOG = files.TRAIN_LOG
CONFIG = files.CONFIG
STARTED = re.compile(r"learning started at C = (\d+)")
RESUMED = re.compile(r"resuming .* at C = (\d+)")


def _log_text(run_dir: str | Path) -> str:
    path = Path(run_dir) / LOG
    return path.read_text(errors="replace") if path.is_file() else ""


def _config(run_dir: str | Path) -> dict:
    path = Path(run_dir) / CONFIG
    try:
        config = yaml.safe_load(path.read_text()) if path.is_file() else {}
    except yaml.YAMLError:
        return {}
    return config if isinstance(config, dict) else {}


def learning_start_step(run_dir: str | Path) -> int | None:
    """The step C at which learning started (module docstring), or ``None`` when the run does not tell."""
    found = STARTED.search(_log_text(run_dir))
    if found:
        return int(found.group(1))
    config = _config(run_dir)
    agent = config.get("agent") or {}
    threshold = agent.get("learning_starts") or agent.get("buffer_capacity")
    vehicles = config.get("num_envs") or 1
    if not threshold:
        return None
    return int(math.ceil(threshold / vehicles) * vehicles)


def resume_steps(run_dir: str | Path) -> list[int]:
    """Every step C at which the run was resumed (train.log), in order."""
    return [int(m.group(1)) for m in RESUMED.finditer(_log_text(run_dir))]


def evaluation_episodes(run_dir: str | Path) -> int | None:
    """Episodes of each in-training evaluation (config.yaml's ``eval_episodes``), or ``None``."""
    value = _config(run_dir).get("eval_episodes")
    return int(value) if isinstance(value, int) and value > 0 else None
