"""``etsac.export_onnx``: the deterministic actor as ONNX, equal to torch's on random states of every
scenario and state layout through onnxruntime (largest absolute difference <= 1e-5); skipped
without onnxruntime (``pip install 'etsac[onnx]'``)."""

from __future__ import annotations

import json

import numpy as np
import pytest
import torch

import etsac
from etsac.agent import SAC, SACConfig
from etsac.policy import DeterministicActor, Policy, PolicyError
from etsac.sim import SCENARIOS, scenario_config

ort = pytest.importorskip("onnxruntime")
onnx = pytest.importorskip("onnx")
pytest.importorskip("onnxscript")

EVERY_BLOCK = {"sensing.sense_boundary": True, "sensing.second_obstacle": True, "sensing.obstacle_velocity": True}
CASES = {name: (name, {}) for name in SCENARIOS} | {
    "static2d-every-block": ("static2d", EVERY_BLOCK),
    "dynamic3d-every-block": ("dynamic3d", EVERY_BLOCK),
    "static2d-beams": ("static2d", {"sensing.state": "beams"}),  # the beams instead of the paper's block
    "dynamic3d-both": ("dynamic3d", {"sensing.state": "both"}),
}


def nested(flat: dict) -> dict:
    out: dict = {}
    for key, value in flat.items():
        section, field = key.split(".")
        out.setdefault(section, {})[field] = value
    return out


def policy_of(scenario) -> Policy:
    torch.manual_seed(scenario.state_dim)
    agent = SAC(scenario.state_dim, scenario.action_dim, SACConfig(actor_hidden=[64, 64], critic_hidden=[32, 32]))
    return Policy(DeterministicActor(agent.policy_actor.requires_grad_(False)), scenario, "cpu")


@pytest.mark.parametrize("name, layout", CASES.values(), ids=CASES.keys())
def test_onnx_equals_torch_on_random_states(name, layout, tmp_path):
    scenario = scenario_config(name, **nested(layout)) if layout else scenario_config(name)
    policy = policy_of(scenario)
    path = etsac.policy.export_onnx(policy, tmp_path / "policy.onnx")
    session = ort.InferenceSession(str(path), providers=["CPUExecutionProvider"])
    (state,) = session.get_inputs()
    assert state.name == "state" and state.shape[1] == scenario.state_dim and not isinstance(state.shape[0], int)
    generator = torch.Generator().manual_seed(7)
    for n in (1, 257):  # any batch size
        states = 3 * torch.randn(n, scenario.state_dim, generator=generator)
        (actions,) = session.run(["action"], {"state": states.numpy()})
        assert actions.shape == (n, scenario.action_dim)
        assert np.abs(actions - policy(states).numpy()).max() <= 1e-5


def test_export_from_a_run_directory_carries_the_metadata(run_dir, tmp_path):
    path = etsac.export_onnx(run_dir, tmp_path / "deploy" / "policy.onnx")
    model = onnx.load(str(path))
    onnx.checker.check_model(model)
    metadata = json.loads({p.key: p.value for p in model.metadata_props}["etsac"])
    assert metadata["format"] == "etsac-onnx-v1" and metadata["scenario"] == "static2d"
    assert metadata["checkpoint"].endswith("latest.pt")  # the final policy, as the commands take it
    assert len(metadata["state_names"]) == metadata["state_dim"] == 17
    latest = etsac.load_policy(run_dir, which="latest")
    states = torch.randn(5, 17)
    session = ort.InferenceSession(str(path), providers=["CPUExecutionProvider"])
    assert np.abs(session.run(None, {"state": states.numpy()})[0] - latest(states).numpy()).max() <= 1e-5


def test_a_missing_package_is_one_sentence(monkeypatch, run_dir, tmp_path):
    import importlib.util

    real = importlib.util.find_spec
    monkeypatch.setattr(importlib.util, "find_spec", lambda name, *a: None if name == "onnxscript" else real(name, *a))
    with pytest.raises(
        PolicyError, match=r"^ONNX export needs onnxscript \(not installed\): pip install 'etsac\[onnx\]'\.$"
    ):
        etsac.export_onnx(run_dir, tmp_path / "p.onnx")
    assert not (tmp_path / "p.onnx").exists()
