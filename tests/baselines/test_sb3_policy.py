"""``policy=sb3``: Stable-Baselines3 SAC models evaluated with etsac's episodes and metrics.

The argument errors need no Stable-Baselines3; the round trip (train a few steps through the
adapter, save, evaluate through the CLI, compare with the live model) runs where it is installed
(``pip install -e ".[bench]"``).
"""

from __future__ import annotations

import json

import numpy as np
import pytest
import torch

from etsac.command_line import run_cli
from etsac.evaluate import main


def evaluate(argv, capsys):
    code = run_cli(main, argv)
    captured = capsys.readouterr()
    return code, captured.out, captured.err


@pytest.mark.parametrize(
    "argv, message",
    [
        (["policy=sb3", "scenario=static2d"], "policy=sb3 needs model=<file.zip>"),
        (["policy=sb3", "scenario=static2d", "model=/no/such.zip"], "model file '/no/such.zip' does not exist"),
        (["policy=apf", "scenario=static2d", "model=/no/such.zip"], "model=<file.zip> only applies to policy=sb3"),
        (["policy=sb3", "model=/no/such.zip"], "policy=sb3 needs scenario="),
    ],
)
def test_sb3_argument_errors_are_one_line(argv, message, capsys):
    code, _, err = evaluate(argv, capsys)
    assert code == 2
    assert err.startswith("error: ") and message in err and err.count("\n") == 1


@pytest.fixture(scope="module")
def sb3_model(tmp_path_factory):
    sb3 = pytest.importorskip("stable_baselines3")
    from etsac.integrations.gymnasium import make_sb3_vec_env

    env = make_sb3_vec_env("static2d", num_envs=2, seed=0, max_steps=20)
    model = sb3.SAC(
        "MlpPolicy",
        env,
        learning_starts=40,
        batch_size=16,
        buffer_size=200,
        seed=0,
        device="cpu",
        policy_kwargs=dict(net_arch=[16, 16]),
        verbose=0,
    )
    model.learn(total_timesteps=60)
    path = tmp_path_factory.mktemp("sb3") / "model.zip"
    model.save(str(path))
    return model, path


def test_sb3_policy_matches_the_live_model(sb3_model):
    from etsac.baselines.sb3 import SB3Policy

    model, path = sb3_model
    policy = SB3Policy(path, state_dim=model.observation_space.shape[0])
    state = torch.randn(7, model.observation_space.shape[0])
    expected, _ = model.predict(state.numpy(), deterministic=True)
    action = policy(state)
    assert action.shape == (7, 2) and action.dtype == state.dtype
    np.testing.assert_allclose(action.numpy(), expected, atol=1e-6)
    assert float(action.abs().max()) <= 1.0
    assert torch.equal(policy.act(state), action)
    with pytest.raises(ValueError, match="deterministic action only"):
        policy.act(state, deterministic=False)


def test_sb3_model_through_the_cli(sb3_model, tmp_path, capsys):
    _, path = sb3_model
    out = tmp_path / "eval"
    code, stdout, err = evaluate(
        ["policy=sb3", f"model={path}", "scenario=static2d", "episodes=4", "scenario.max_steps=20", f"out={out}"],
        capsys,
    )
    assert code == 0, err
    summary = json.loads((out / "summary.json").read_text())
    assert summary["policy"] == f"sb3:{path}" and summary["results"][0]["metrics"]["episodes"] == 4
    code, _, err = evaluate(["policy=sb3", f"model={path}", "scenario=static3d", "episodes=2"], capsys)
    assert code == 2 and "observes (17,)" in err and err.count("\n") == 1
