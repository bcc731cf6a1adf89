"""experiments/reproduce/sb3_control.py: the etsac config -> Stable-Baselines3 SAC arguments, and the steps it
compares at (no Stable-Baselines3 needed)."""

from __future__ import annotations

import importlib.util
from pathlib import Path

import yaml

SCRIPT = Path(__file__).resolve().parents[2] / "experiments" / "reproduce" / "sb3_control.py"


def _module():
    spec = importlib.util.spec_from_file_location("compare_sb3", SCRIPT)
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


def _config(**agent):
    base = dict(
        actor_hidden=[320, 320, 160],
        critic_hidden=[320, 320, 160, 80],
        activation="relu",
        actor_lr=3e-4,
        critic_lr=3e-4,
        alpha_lr=3e-4,
        gamma=0.99,
        tau=0.005,
        init_alpha=1.0,
        target_entropy=-0.5,
        log_std_min=-20.0,
        log_std_max=2.0,
        batch_size=64,
        buffer_capacity=50_000,
        learning_starts=0,
        updates_per_step=1,
        bootstrap_on_truncation=False,
    )
    base.update(agent)
    return {"agent": base, "total_steps": 150_000, "num_envs": 1}


def test_paper_preset_maps_to_learning_at_a_full_buffer_and_done_at_the_step_limit():
    kwargs = _module().sb3_kwargs(_config())
    assert kwargs["learning_starts"] == 50_000  # learning_starts 0 means |D| == B (Algorithm 1, line 26)
    assert kwargs["buffer_size"] == 50_000 and kwargs["batch_size"] == 64
    assert kwargs["train_freq"] == 1 and kwargs["gradient_steps"] == 1
    assert kwargs["ent_coef"] == "auto_1.0" and kwargs["target_entropy"] == -0.5
    assert kwargs["replay_buffer_kwargs"] == {"handle_timeout_termination": False}
    net = kwargs["policy_kwargs"]["net_arch"]
    assert net == {"pi": [320, 320, 160], "qf": [320, 320, 160, 80]} and kwargs["policy_kwargs"]["n_critics"] == 2


def test_fast_preset_maps_replay_ratio_temperature_and_timeout_bootstrap():
    kwargs = _module().sb3_kwargs(
        _config(learning_starts=5000, updates_per_step=4, init_alpha=0.1, bootstrap_on_truncation=True)
    )
    assert kwargs["learning_starts"] == 5000 and kwargs["gradient_steps"] == 4
    assert kwargs["ent_coef"] == "auto_0.1"
    assert kwargs["replay_buffer_kwargs"] == {"handle_timeout_termination": True}


def test_compared_at_the_transitions_of_the_last_evaluation(tmp_path):
    module = _module()
    (tmp_path / "config.yaml").write_text(yaml.safe_dump(_config() | {"total_steps": 400_000}))
    assert module._evaluated_steps(tmp_path) == 0
    (tmp_path / "eval.csv").write_text("step,env_steps,wall_time\n0,0,1.0\n10000,625,9.0\n")
    assert module._evaluated_steps(tmp_path) == 10_000  # the step column is C, not the vector steps


def test_settings_sb3_lacks_are_refused_with_one_sentence():
    import pytest

    module = _module()
    module.refuse_incomparable(_config()["agent"])  # the paper's agent is comparable
    for agent, words in (
        (dict(actor_lr=1e-4), "one learning rate"),
        (dict(log_std_min=-5.0), "log sigma"),
        (dict(actor_average=0.001), "no averaged actor"),
    ):
        with pytest.raises(SystemExit, match=words):
            module.refuse_incomparable(_config(**agent)["agent"])


def test_runs_trained_for_a_comparison_do_not_average_the_actor():
    module = _module()
    assert module.comparable_overrides(["total_steps=1000"]) == ["total_steps=1000", "agent.actor_average=0"]
    assert module.comparable_overrides(["agent.actor_average=0.1"]) == ["agent.actor_average=0.1"]  # then refused
