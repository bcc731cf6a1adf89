"""Tiny training runs with memory in the state (``scenario.sensing.history=2``, and traces with
``scenario.sensing.trace``): each trains, resumes mid-episode from its checkpoint, and its policy takes
the stacked state in ``etsac.evaluate`` and in the exported TorchScript file."""

from __future__ import annotations

import json

import pytest
import torch

from etsac.command_line import run_cli
from etsac.evaluate import main as evaluate_main
from etsac.policy import export_torchscript, load_policy
from etsac.sim import make_env

from .conftest import TINY, train_here

HISTORY = ["scenario=static2d", "scenario.sensing.history=2"]
STACKED = 3 * 17 + 2 * 2  # o_t, o_{t-1}, o_{t-2}, a_{t-1}, a_{t-2}


def test_a_tiny_run_with_history_trains_resumes_evaluates_and_exports(tmp_path, capsys):
    run = tmp_path / "run"
    done = train_here(
        [*TINY, *HISTORY, "total_steps=130", "agent.learning_starts=100", f"hydra.run.dir={run}"], tmp_path
    )
    assert done.returncode == 0, done.stderr
    checkpoint = torch.load(run / "checkpoints" / "latest.pt", weights_only=False)
    assert checkpoint["config"]["scenario"]["sensing"]["history"] == 2
    assert checkpoint["counters"]["step"] == 130  # mid-episode (50-step episodes): the stacked state is saved
    assert checkpoint["env"]["tensors"]["state"].shape == (1, STACKED)
    resumed = train_here([f"resume={run}", "total_steps=160"], tmp_path)  # and loads back
    assert resumed.returncode == 0, resumed.stderr
    policy = load_policy(run)
    assert policy.state_dim == STACKED and policy.scenario.sensing.history == 2
    capsys.readouterr()
    assert run_cli(evaluate_main, [f"run={run}", "episodes=2", "scenario.max_steps=30"]) == 0
    capsys.readouterr()
    assert run_cli(evaluate_main, [f"run={run}", "episodes=2", "scenario.sensing.history=1"]) == 2
    assert capsys.readouterr().err.strip() == (
        f"error: scenario overrides change the state to 36 entries but the policy takes {STACKED}; keep the "
        "sensing options it was trained with (sensing.history and sensing.trace included)."
    )
    summary = json.loads(next((run / "evaluation").glob("latest-2ep-*/summary.json")).read_text())
    assert summary["random_episodes"] == 2 and summary["scenario"] == "static2d"
    metadata = assert_the_export_acts_as_the_policy(run, policy, tmp_path)
    assert metadata["state_dim"] == STACKED and metadata["state_names"][17:19] == ["v_x@-1", "v_y@-1"]


def assert_the_export_acts_as_the_policy(run, policy, tmp_path) -> dict:
    """The run's TorchScript file gives the policy's actions on the states of a few steps; its metadata."""
    exported = export_torchscript(run, tmp_path / "policy.ts")
    extra = {"metadata.json": ""}
    module = torch.jit.load(str(exported), _extra_files=extra)
    env = make_env(policy.scenario, 3, seed=9)
    states = env.reset()
    for _ in range(4):
        states, *_ = env.step(policy(states))
    assert torch.allclose(module(states), policy(states), atol=1e-6)
    return json.loads(extra["metadata.json"])


def test_a_history_too_long_for_memory_is_refused_naming_it(monkeypatch):
    from etsac.training import fits

    from .conftest import tiny_config

    cfg = tiny_config(*HISTORY, "agent.buffer_capacity=1000000", "agent.learning_starts=100")
    row = 4 * (2 * STACKED + 2 + 1) + 2  # s and s' are the stacked states
    assert fits.buffer_bytes(cfg) == 1_000_000 * row
    monkeypatch.setattr(fits, "free_memory", lambda device: 2**28)
    assert fits.memory_problem(cfg) == (
        "the run needs about 0.4 GiB on cpu (0.4 GiB for 1 replay buffer(s) of agent.buffer_capacity=1,000,000, "
        "0.0 GiB for num_envs=1 vehicle(s) x 6 obstacle slot(s)) but 0.2 GiB is free; lower "
        "agent.buffer_capacity, scenario.sensing.history (2: 55 state entries), num_envs or the number of obstacles."
    )


TRACE = ["scenario=static2d", "scenario.sensing.trace=[0.9,0.99]"]
TRACED = 3 * 17  # o_t, its traces with decays 0.9 and 0.99


@pytest.mark.slow  # beside the default tier: kept under its 5 minutes
def test_a_tiny_run_with_traces_trains_resumes_evaluates_and_exports(tmp_path, capsys):
    run = tmp_path / "run"
    done = train_here([*TINY, *TRACE, "total_steps=130", "agent.learning_starts=100", f"hydra.run.dir={run}"], tmp_path)
    assert done.returncode == 0, done.stderr
    checkpoint = torch.load(run / "checkpoints" / "latest.pt", weights_only=False)
    assert checkpoint["config"]["scenario"]["sensing"]["trace"] == [0.9, 0.99]
    assert checkpoint["env"]["tensors"]["state"].shape == (1, TRACED)  # mid-episode: the traces are saved
    resumed = train_here([f"resume={run}", "total_steps=160"], tmp_path)
    assert resumed.returncode == 0, resumed.stderr
    policy = load_policy(run)
    assert policy.state_dim == TRACED and policy.scenario.sensing.trace == [0.9, 0.99]
    capsys.readouterr()
    assert run_cli(evaluate_main, [f"run={run}", "episodes=2", "scenario.max_steps=30"]) == 0
    capsys.readouterr()
    assert run_cli(evaluate_main, [f"run={run}", "episodes=2", "scenario.sensing.trace=[0.5,0.99]"]) == 2
    assert capsys.readouterr().err.strip() == (
        "error: scenario overrides change the state's entries ('v_x~0.5' is not the policy's); keep the sensing "
        "options it was trained with (sensing.history and sensing.trace included)."
    )
    metadata = assert_the_export_acts_as_the_policy(run, policy, tmp_path)
    assert metadata["state_names"][17:19] == ["v_x~0.9", "v_y~0.9"]


def test_traces_too_long_for_memory_are_refused_naming_them(monkeypatch):
    from etsac.training import fits

    from .conftest import tiny_config

    memory = (*TRACE, "scenario.sensing.history=1")
    cfg = tiny_config(*memory, "agent.buffer_capacity=1000000", "agent.learning_starts=100")
    monkeypatch.setattr(fits, "free_memory", lambda device: 2**28)
    assert fits.memory_problem(cfg).endswith(
        "lower agent.buffer_capacity, scenario.sensing.history (1), scenario.sensing.trace (2 trace(s): 70 state "
        "entries), num_envs or the number of obstacles."
    )
