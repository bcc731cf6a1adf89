"""Exported policies of a state with memory (``sensing.history``, ``sensing.trace``): the ONNX and
TorchScript files take the stacked state the environment gives (N, S) and say its names; the ONNX part
is skipped without onnxruntime (``pip install 'etsac[onnx]'``)."""

from __future__ import annotations

import json

import numpy as np
import pytest
import torch

import etsac
from etsac.agent import SAC, SACConfig
from etsac.policy import DeterministicActor, Policy
from etsac.sim import make_env, scenario_config


def policy_of(scenario) -> Policy:
    torch.manual_seed(scenario.state_dim)
    agent = SAC(scenario.state_dim, scenario.action_dim, SACConfig(actor_hidden=[64, 64], critic_hidden=[32, 32]))
    return Policy(DeterministicActor(agent.policy_actor.requires_grad_(False)), scenario, "cpu")


def stacked_states(policy: Policy, steps: int = 6) -> torch.Tensor:
    """The states an environment of the policy's scenario gives it over a few steps, (5 * (steps + 1), S)."""
    env = make_env(policy.scenario, 5, seed=2, max_steps=4)  # across an auto-reset
    states = [env.reset().clone()]
    for _ in range(steps):
        state, *_ = env.step(policy(states[-1]))
        states.append(state.clone())
    return torch.cat(states)


@pytest.mark.parametrize("scenario, history", [("static2d", 1), ("dynamic3d", 3)])
def test_torchscript_of_a_history_state_equals_the_policy(scenario, history, tmp_path):
    cfg = scenario_config(scenario, sensing={"history": history})
    policy = policy_of(cfg)
    path = etsac.policy.export_torchscript(policy, tmp_path / "policy.ts")
    extra = {"metadata.json": ""}
    module = torch.jit.load(str(path), _extra_files=extra)
    metadata = json.loads(extra["metadata.json"])
    assert metadata["state_dim"] == cfg.state_dim == len(metadata["state_names"])
    assert metadata["state_names"][-1] == f"a_{cfg.action_dim - 1}@-{history}"
    states = stacked_states(policy)
    assert states.shape[-1] == cfg.state_dim
    assert torch.allclose(module(states), policy(states), atol=1e-6)


def test_an_observation_that_is_not_stacked_is_refused_in_one_sentence():
    policy = policy_of(scenario_config("static2d", sensing={"history": 2}))
    with pytest.raises(
        ValueError,
        match=r"^state must have shape \(N, 55\) or \(55,\) \(with sensing\.history=2: the observation, its 2 "
        r"previous ones and actions\), got \(4, 17\)\.$",
    ):
        policy(torch.zeros(4, 17))


def test_onnx_of_a_history_state_equals_the_policy(tmp_path):
    ort = pytest.importorskip("onnxruntime")
    onnx = pytest.importorskip("onnx")
    pytest.importorskip("onnxscript")
    cfg = scenario_config("static2d", sensing={"history": 2, "history_actions": False})
    policy = policy_of(cfg)
    path = etsac.export_onnx(policy, tmp_path / "policy.onnx")
    metadata = json.loads({p.key: p.value for p in onnx.load(str(path)).metadata_props}["etsac"])
    assert metadata["state_dim"] == 3 * 17 and metadata["state_names"][-1] == "A_1@-2"
    session = ort.InferenceSession(str(path), providers=["CPUExecutionProvider"])
    (state,) = session.get_inputs()
    assert state.name == "state" and state.shape[1] == 3 * 17
    states = stacked_states(policy)
    (actions,) = session.run(["action"], {"state": states.numpy()})
    assert np.abs(actions - policy(states).numpy()).max() <= 1e-5


def test_torchscript_of_a_traced_state_equals_the_policy_and_a_bare_observation_is_refused(tmp_path):
    cfg = scenario_config("dynamic3d", sensing={"history": 1, "trace": [0.95]})
    policy = policy_of(cfg)
    module = torch.jit.load(str(etsac.policy.export_torchscript(policy, tmp_path / "policy.ts")))
    states = stacked_states(policy)
    assert states.shape[-1] == cfg.state_dim == 3 * 26 + 3
    assert torch.allclose(module(states), policy(states), atol=1e-6)
    with pytest.raises(
        ValueError,
        match=r"^state must have shape \(N, 81\) or \(81,\) \(with sensing\.history=1: the observation, its 1 "
        r"previous ones and actions; with sensing\.trace: 1 trace\(s\) of the observation after them\), "
        r"got \(4, 26\)\.$",
    ):
        policy(torch.zeros(4, 26))


def test_torchscript_of_a_state_tracing_the_pose_alone_equals_the_policy_and_names_the_traced_entries(tmp_path):
    cfg = scenario_config("static2d", sensing={"trace": [0.9, 0.99], "trace_of": ["x", "y"]})
    policy = policy_of(cfg)
    module = torch.jit.load(str(etsac.policy.export_torchscript(policy, tmp_path / "policy.ts")))
    states = stacked_states(policy)
    assert states.shape[-1] == cfg.state_dim == 17 + 2 * 2
    assert torch.allclose(module(states), policy(states), atol=1e-6)
    with pytest.raises(
        ValueError,
        match=r"^state must have shape \(N, 21\) or \(21,\) \(with sensing\.trace: 2 trace\(s\) of its entries "
        r"x, y after them\), got \(17,\)\.$",
    ):
        policy(torch.zeros(17))
