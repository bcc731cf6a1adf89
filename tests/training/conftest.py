"""Shared helpers of the training-app tests: tiny configs, Hydra composition, command runs.

Tiny overrides keep every run to seconds on two cores: a 256-transition buffer, small networks,
50-step episodes and two of them per evaluation (so evaluations are short), no selection
evaluation (``select_episodes=0``; the tests of best.pt set their own), a log/eval/checkpoint
schedule in hundreds, no trajectory figure (the command's smoke test draws them), and the eager
simulator step with one RK4 step per control period (the default compiled step of five is tested
equal to the eager one in tests/sim/test_compile.py, the integrators in tests/sim/).

``python -m etsac.train`` is run two ways: ``run_train`` in a subprocess (for what needs a
process of its own: signals, launchers, one smoke run per command) and ``train_here`` in this
process, through the same ``check_overrides`` and Hydra ``main`` as ``__main__`` (exit code,
stdout and stderr as a subprocess would give them, without the seconds of a fresh interpreter).
"""

from __future__ import annotations

import contextlib
import io
import logging
import os
import shutil
import subprocess
import sys
from dataclasses import dataclass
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
    "figure_every=0",  # no trajectory figure (tests/training/test_train_cli.py draws them)
    "eval_episodes=2",
    "select_episodes=0",
    "compile_env=false",  # the eager step: no compile time per test (tests/training/test_default_path.py compiles)
    "scenario.integration.physics_dt=0.5",  # one RK4 step per control period (default five): the app, not the physics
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


def train_here(args: list[str], cwd: Path) -> subprocess.CompletedProcess:
    """``python -m etsac.train <args>`` in ``cwd``, in this process: what ``__main__`` does
    (``check_overrides``, then Hydra's ``main``), its exit code and its stdout and stderr captured;
    the working directory, ``sys.argv``, Hydra's global state and the root logger's handlers are
    put back afterwards."""
    from hydra.core.global_hydra import GlobalHydra

    import etsac.train as command

    out, err, code = io.StringIO(), io.StringIO(), 0
    argv, here, root = sys.argv, Path.cwd(), logging.getLogger()
    handlers, level = list(root.handlers), root.level
    try:
        os.chdir(cwd)
        sys.argv = ["etsac.train", *args]
        with contextlib.redirect_stdout(out), contextlib.redirect_stderr(err):
            problem = command.check_overrides(args)
            if problem:
                print(problem, file=sys.stderr)
                code = 1
            else:
                try:
                    command.main()
                except SystemExit as stop:
                    code = stop.code if isinstance(stop.code, int) else int(stop.code is not None)
    finally:
        sys.argv = argv
        os.chdir(here)
        GlobalHydra.instance().clear()
        for handler in root.handlers:
            if handler not in handlers:
                handler.close()
        root.handlers[:] = handlers
        root.setLevel(level)
    return subprocess.CompletedProcess(["etsac.train", *args], code, out.getvalue(), err.getvalue())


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


def copy_of(run: Path, tmp_path: Path) -> Path:
    """A copy of the run (or study) directory ``run`` in ``tmp_path``, for a test that writes into it."""
    return Path(shutil.copytree(run, tmp_path / run.name))


# Shared runs: trained once per test session, by whichever pytest-xdist worker asks first (the others
# wait for it under a file lock and read the same directory), read by many tests. They are
# read-only: a test that resumes, evaluates into or otherwise writes to one works on ``copy_of`` it.


def shared_directory(tmp_path_factory, name: str, make) -> Path:
    """``<session tmp>/<name>``, made once per session by ``make(root)`` (which writes it inside the
    empty folder ``root`` and returns its path); every later call, in any worker, returns it."""
    from filelock import FileLock

    base = tmp_path_factory.getbasetemp()
    if os.environ.get("PYTEST_XDIST_WORKER"):
        base = base.parent  # the workers' common folder
    root, ready = base / f"shared-{name}", base / f"shared-{name}.ready"
    with FileLock(str(base / f"shared-{name}.lock")):
        if not ready.is_file():
            shutil.rmtree(root, ignore_errors=True)  # a try that failed
            root.mkdir()
            ready.write_text(str(make(root)))
    return Path(ready.read_text())


def _train_shared(args: list[str], name: str):
    def make(root: Path) -> Path:
        done = train_here([*args, f"hydra.run.dir={root / name}"], root)
        assert done.returncode == 0, done.stderr
        return root / name

    return make


@pytest.fixture(scope="session")
def tiny_run(tmp_path_factory) -> Path:
    """The run directory of ``python -m etsac.train`` (in this process) with ``TINY`` on static2d."""
    return shared_directory(tmp_path_factory, "tiny-run", _train_shared([*TINY, "scenario=static2d"], "run"))


@pytest.fixture(scope="session")
def tiny_study(tmp_path_factory) -> Path:
    """The study directory of ``python -m etsac.train seeds=[4,5]`` (in this process) with ``TINY`` on static2d."""
    args = [*TINY, "scenario=static2d", "seeds=[4,5]"]
    return shared_directory(tmp_path_factory, "tiny-study", _train_shared(args, "study"))


@dataclass
class Sweep:
    """A finished multirun: its sweep directory and what the command wrote to stderr."""

    dir: Path
    stderr: str


@pytest.fixture(scope="session")
def tiny_sweep(tmp_path_factory) -> Sweep:
    """``python -m etsac.train -m`` over two scenarios and two seeds (the basic launcher: four jobs
    one after another), in this process as ``__main__`` runs it: the multirun's smoke test, read by
    several tests (the other launchers run in processes of their own, tests/training/test_train_launchers.py)."""

    def make(root: Path) -> Path:
        args = ["-m", *TINY, "total_steps=100", "agent.learning_starts=50", "eval_every=50"]
        sweep = root / "sweep"
        done = train_here([*args, "scenario=static2d,dynamic2d", "seed=0,1", f"hydra.sweep.dir={sweep}"], root)
        assert done.returncode == 0, done.stderr
        (root / "stderr.txt").write_text(done.stderr)
        return sweep

    sweep = shared_directory(tmp_path_factory, "tiny-sweep", make)
    return Sweep(sweep, (sweep.parent / "stderr.txt").read_text())
