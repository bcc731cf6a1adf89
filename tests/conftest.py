"""Fixtures shared by every test folder: run_dir, a run directory with checkpoints and an eval.csv;
compiled_env, the session's one compiled simulator per scenario (the default ``compile_env: true`` path).

The compiled step's cost is its first call (dynamo's trace, then inductor's code): torch's on-disk
caches (``/tmp/torchinductor_<user>``, stable across runs and checkouts unless
``TORCHINDUCTOR_CACHE_DIR`` says otherwise) keep a warm first call to seconds, and one environment
per scenario and session keeps it to one first call per scenario and test process.
"""

from __future__ import annotations

from pathlib import Path

import pytest
import torch

from etsac.sim import AUVEnv, make_env
from tests.run_files import write_checkpoint, write_eval_csv

# One test process compiles the step of every scenario and variant it meets, each a recompile of
# AUVEnv.advance_vehicles: room for all of them, and an error, not a silent eager fallback, past it.
torch._dynamo.config.recompile_limit = 32
torch._dynamo.config.fail_on_recompile_limit_hit = True

COMPILED_NUM_ENVS = 8  # vehicles of a shared compiled environment (the compiled step is specialised to N)
COMPILED_SEED = 3


@pytest.fixture(scope="session")
def run_dir(tmp_path_factory) -> Path:
    """A run directory: checkpoints/best.pt and latest.pt (static2d) and an eval.csv."""
    root = tmp_path_factory.mktemp("run_static2d")
    write_checkpoint(root / "checkpoints" / "best.pt", "static2d", seed=1)
    write_checkpoint(root / "checkpoints" / "latest.pt", "static2d", seed=2)
    write_eval_csv(
        root / "eval.csv",
        [0, 1000, 2000, 3000, 4000],
        [-2.3, -2.1, -1.0, -0.4, -0.05],
        learning_from=2000,
        success=[0.0, 0.0, 0.3, 0.7, 0.9],
    )
    return root


@pytest.fixture(scope="session")
def compiled_env():
    """``compiled_env(scenario) -> AUVEnv``: the session's compiled environment of that scenario
    (default config, ``COMPILED_NUM_ENVS`` vehicles, seed ``COMPILED_SEED``), reset and compiled
    on its first request. Shared: a test resets it (``env.reset()``) and copies its state into an
    eager twin (``load_state_dict(env.state_dict())``) rather than assume where it was left."""
    envs: dict[str, AUVEnv] = {}

    def get(scenario: str) -> AUVEnv:
        if scenario not in envs:
            env = make_env(scenario, COMPILED_NUM_ENVS, seed=COMPILED_SEED, compile=True)
            env.reset()
            env.step(torch.zeros(env.num_envs, env.action_dim))  # the compile
            envs[scenario] = env
        return envs[scenario]

    return get


@pytest.fixture(scope="session", autouse=True)
def sb3_log_folder(tmp_path_factory):
    """SB3's ``learn`` makes a log folder under the system's temporary folder unless ``SB3_LOGDIR``
    names one: the session's own here (inherited by the commands the tests start), so that a test
    run leaves nothing behind."""
    patch = pytest.MonkeyPatch()
    patch.setenv("SB3_LOGDIR", str(tmp_path_factory.mktemp("sb3-logs")))
    yield
    patch.undo()
