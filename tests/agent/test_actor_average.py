"""agent.actor_average (not in the paper): the averaged actor behind the deterministic policy."""

import copy

import pytest
import torch

from etsac.agent import SAC, SACConfig

from .test_sac_update import SMALL, A, S, make_batch, run_updates


def make_agent(seed=0, **overrides):
    torch.manual_seed(seed)
    return SAC(S, A, SACConfig(**{**SMALL, **overrides}), dtype=torch.float64)


def parameters(module):
    return [p.detach().clone() for p in module.parameters()]


def test_off_by_default_and_the_policy_is_the_actor():
    agent = make_agent()
    assert agent.actor_average is None and agent.policy_actor is agent.actor
    assert "actor_average" not in agent.state_dict()


def test_the_average_follows_eq_39s_form_after_every_actor_step():
    weight = 0.25
    agent = make_agent(actor_average=weight)
    plain = make_agent()  # same seed: the same networks, and the average changes nothing else
    expected = parameters(agent.actor)  # the average starts as the initial actor
    batch = make_batch()
    for k in range(3):
        run_updates(agent, batch, 1, seed=20 + k)
        run_updates(plain, batch, 1, seed=20 + k)
        expected = [e + weight * (p - e) for e, p in zip(expected, parameters(agent.actor))]
        for got, want in zip(parameters(agent.actor_average), expected):
            torch.testing.assert_close(got, want, rtol=0, atol=1e-12)
        for a, b in zip(parameters(agent.actor), parameters(plain.actor)):  # training is unchanged
            torch.testing.assert_close(a, b, rtol=0, atol=0)
    state = torch.randn(5, S, dtype=torch.float64)
    torch.testing.assert_close(agent.act(state, deterministic=True), agent.actor_average.deterministic(state))
    assert not torch.allclose(agent.act(state, deterministic=True), agent.actor.deterministic(state))


def test_weight_one_is_the_current_actor():
    agent = make_agent(actor_average=1.0)
    run_updates(agent, make_batch(), 2)
    for a, b in zip(parameters(agent.actor_average), parameters(agent.actor)):
        torch.testing.assert_close(a, b, rtol=0, atol=0)


def test_state_dict_round_trip_and_a_state_without_an_average():
    agent = make_agent(actor_average=0.1)
    run_updates(agent, make_batch(), 2)
    clone = make_agent(seed=5, actor_average=0.1)
    clone.load_state_dict(copy.deepcopy(agent.state_dict()))
    for a, b in zip(parameters(clone.actor_average), parameters(agent.actor_average)):
        torch.testing.assert_close(a, b, rtol=0, atol=0)
    plain = make_agent()
    run_updates(plain, make_batch(), 2)
    started = make_agent(seed=5, actor_average=0.1)
    started.load_state_dict(plain.state_dict())  # saved without an average: it starts from the actor
    for a, b in zip(parameters(started.actor_average), parameters(plain.actor)):
        torch.testing.assert_close(a, b, rtol=0, atol=0)


@pytest.mark.parametrize("bad", [-0.1, 1.5])
def test_out_of_range_weight_is_refused(bad):
    with pytest.raises(ValueError, match="actor_average must be in"):
        SACConfig(actor_average=bad).validate()


def test_load_policy_gives_the_averaged_actor(tmp_path):
    from etsac.policy import load_policy
    from etsac.sim import scenario_config

    scenario = scenario_config("static2d")
    agent_cfg = SACConfig(actor_hidden=[16], critic_hidden=[16], actor_average=0.5)
    torch.manual_seed(3)
    agent = SAC(scenario.state_dim, scenario.action_dim, agent_cfg)
    g = torch.Generator().manual_seed(1)
    batch = dict(
        state=torch.randn(32, scenario.state_dim, generator=g),
        action=torch.rand(32, 2, generator=g) * 2 - 1,
        reward=torch.randn(32, generator=g),
        next_state=torch.randn(32, scenario.state_dim, generator=g),
        terminated=torch.zeros(32, dtype=torch.bool),
        truncated=torch.zeros(32, dtype=torch.bool),
    )
    for _ in range(3):
        agent.update(batch)

    from tests.run_files import plain as plain_config

    path = tmp_path / "averaged.pt"
    torch.save(
        {
            "format": "etsac-checkpoint-v1",
            "agent": agent.state_dict(),
            "counters": {"step": 96, "env_steps": 96, "updates": 3, "episodes": 0},
            "rng": {},
            "config": {
                "scenario": plain_config(scenario),
                "agent": plain_config(agent_cfg),
                "seed": 0,
                "device": "cpu",
            },
            "metrics": {},
        },
        path,
    )
    policy = load_policy(path)
    state = torch.randn(4, scenario.state_dim)
    torch.testing.assert_close(policy(state), agent.actor_average.deterministic(state))
    assert not torch.allclose(policy(state), agent.actor.deterministic(state))
