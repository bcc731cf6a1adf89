"""``init_from``: a new run that starts from another run's networks and temperature (fine-tuning)."""

from __future__ import annotations

import pytest
import torch

from etsac.agent import SAC
from etsac.agent.config import SACConfig
from etsac.checkpoint import CheckpointError, read_checkpoint
from etsac.training.config import ConfigError, config_yaml
from etsac.training.single_run import SingleRun

from .conftest import TINY, tiny_config, train_here

# The source run of every test here: the shared tiny static2d run (conftest.tiny_run), read only.


def test_a_run_started_from_a_checkpoint_has_its_networks_and_temperature_and_fresh_optimizers(tiny_run, tmp_path):
    import etsac

    saved = read_checkpoint(tiny_run / "checkpoints" / "latest.pt")
    cfg = tiny_config(
        "scenario=static2d", "scenario.reward.zeta_ou=0.1", "agent.init_alpha=0.5", f"init_from={tiny_run}"
    )
    tuned = SingleRun(cfg, tmp_path / "tuned", initial_agent=saved["agent"])
    for name in ("actor", "critic", "critic_target"):
        mine, theirs = getattr(tuned.agent, name).state_dict(), saved["agent"][name]
        assert all(torch.equal(mine[k], theirs[k]) for k in theirs), name
    assert torch.equal(tuned.agent.log_alpha, saved["agent"]["log_alpha"])  # the loaded temperature, not init_alpha
    assert float(tuned.agent.alpha) != pytest.approx(0.5)
    assert tuned.agent.actor_optimizer.state_dict()["state"] == {}  # the optimizers start afresh
    assert tuned.counters.step == 0 and len(tuned.buffer) == 0  # a new run: C = 0, an empty D
    state = tuned.env.reset()
    source_policy = etsac.load_policy(tiny_run)  # the source run's final actor, deterministic
    assert torch.equal(tuned.agent.act(state, deterministic=True), source_policy(state))
    assert "init_from: " in config_yaml(cfg)  # recorded with the run's config
    tuned.train()
    assert tuned.counters.step == cfg.total_steps


def test_networks_of_another_shape_are_refused_in_one_sentence(tiny_run, tmp_path):
    saved = read_checkpoint(tiny_run / "checkpoints" / "latest.pt")
    cfg = tiny_config("scenario=static3d", f"init_from={tiny_run}")
    with pytest.raises(CheckpointError) as info:
        SingleRun(cfg, tmp_path / "tuned", initial_agent=saved["agent"])
    assert str(info.value) == (
        f"init_from={tiny_run} cannot start this run: the saved networks have "
        "other shapes than this agent's (state_dim 26, action_dim 3, actor_hidden [32, 32], "
        "critic_hidden [32, 32])."
    )


def test_load_networks_refuses_another_critic_layout():
    small = dict(actor_hidden=[8], critic_hidden=[8])
    fused = SAC(5, 2, SACConfig(fused_critic=True, **small))
    reference = SAC(5, 2, SACConfig(fused_critic=False, **small))
    with pytest.raises(ValueError, match="set agent.fused_critic=True"):
        reference.load_networks(fused.state_dict())


def test_resume_and_init_from_together_are_refused():
    with pytest.raises(ConfigError, match="resume and init_from cannot be combined"):
        tiny_config("resume=runs/a", "init_from=runs/b")


def test_the_command_starts_from_a_run_directory_and_refuses_a_missing_one(tiny_run, tmp_path):
    source = tiny_run
    done = train_here(
        [*TINY, "scenario=static2d", f"init_from={source}", f"hydra.run.dir={tmp_path / 'tuned'}"], tmp_path
    )
    assert done.returncode == 0, done.stderr
    assert f"starting from the networks and temperature of {source}/checkpoints/latest.pt" in done.stderr + done.stdout
    missing = tmp_path / "no-such-run"
    refused = train_here([*TINY, f"init_from={missing}", f"hydra.run.dir={tmp_path / 'other'}"], tmp_path)
    assert refused.returncode == 1
    assert refused.stderr.strip().splitlines() == [
        f"etsac.train: init_from={missing}: no checkpoint at {missing}; give a checkpoint "
        "file, a run directory or a study written by etsac.train."
    ]
    assert not (tmp_path / "other").exists()


def test_load_networks_starts_an_averaged_actor_from_the_saved_actor():
    small = dict(actor_hidden=[8], critic_hidden=[8])
    source = SAC(5, 2, SACConfig(**small))  # the paper's agent: no averaged actor
    averaged = SAC(5, 2, SACConfig(actor_average=0.01, **small))
    averaged.load_networks(source.state_dict())
    for name, tensor in source.actor.state_dict().items():
        assert torch.equal(averaged.actor_average.state_dict()[name], tensor), name
