"""Shared helpers of the training-app tests: tiny configs, Hydra composition, subprocess runs.

Tiny overrides keep every run to seconds on two cores: a 256-transition buffer, small networks,
50-step episodes (so evaluations are short), a log/eval/checkpoint schedule in hundreds, and the
eager simulator step (the default compiled one is tested equal to it in tests/sim/test_compile.py).
"""

from __future__ import annotations

import os
import subprocess
import sys
from pathlib import Path

import pytest
import torch

from etsac.configuration import compose
from etsac.training.config import TrainConfig, train_config

torch.set_num_threads(1)

# Small but real: learning starts when the 256-transition buffer is full (the paper's rule).
TINY = [
    "agent.buffer_capacity=256",
    "agent.batch_size=16",
    "agent.actor_hidden=[32,32]",
    "agent.critic_hidden=[32,32]",
    "scenario.max_steps=50",
    "eval_every=100",
    "log_every=100",
    "checkpoint_every=100",
    "total_steps=300",
    "progress=false",
    "figure_every=2",
    "compile_env=false",  # the eager step: no compile time per test (test_compiled_run_* compiles)
]


def compose_config(overrides: list[str]):
    """The composed (unresolved) DictConfig of ``conf/config.yaml`` with ``overrides``."""
    return compose("config", overrides)


def tiny_config(*overrides: str) -> TrainConfig:
    """A validated TrainConfig: ``TINY`` plus ``overrides`` (later ones win)."""
    return train_config(compose_config(TINY + list(overrides)))


def run_train(args: list[str], cwd: Path, timeout: float = 120.0, **popen) -> subprocess.CompletedProcess:
    """``python -m etsac.train <args>`` in ``cwd``; returns the finished process (text output)."""
    return subprocess.run(
        [sys.executable, "-m", "etsac.train", *args],
        cwd=cwd,
        capture_output=True,
        text=True,
        timeout=timeout,
        env=train_env(),
        **popen,
    )


def train_env() -> dict:
    env = dict(os.environ)
    env.pop("HYDRA_FULL_ERROR", None)
    env["OMP_NUM_THREADS"] = "1"
    return env


def only_run_dir(root: Path) -> Path:
    """The single Hydra run directory under ``root/outputs``."""
    dirs = [p.parent for p in root.glob("outputs/*/*/.hydra")]
    assert len(dirs) == 1, dirs
    return dirs[0]


@pytest.fixture
def tiny():
    return tiny_config
