"""The networks of Table 2: sizes, activation, squashed-Gaussian sampling, twin critics."""

import pytest
import torch
from torch import nn

from etsac.agent import SAC, FusedTwinCritic, SACConfig, SquashedGaussianActor, TwinCritic, squashed_log_prob


def linear_sizes(module: nn.Module) -> list[tuple[int, int]]:
    return [(m.in_features, m.out_features) for m in module.modules() if isinstance(m, nn.Linear)]


def test_paper_sizes_of_table_2():
    agent = SAC(17, 2, SACConfig(fused_critic=False))
    assert linear_sizes(agent.actor) == [(17, 320), (320, 320), (320, 160), (160, 4)]  # mean and log std
    critic_sizes = [(19, 320), (320, 320), (320, 160), (160, 80), (80, 1)]
    assert linear_sizes(agent.critic.q1) == critic_sizes and linear_sizes(agent.critic.q2) == critic_sizes
    fused = SAC(26, 3, SACConfig(fused_critic=True)).critic
    assert [tuple(w.shape) for w in fused.weights] == [
        (2, 29, 320),
        (2, 320, 320),
        (2, 320, 160),
        (2, 160, 80),
        (2, 80, 1),
    ]
    assert [tuple(b.shape) for b in fused.biases] == [(2, 1, 320), (2, 1, 320), (2, 1, 160), (2, 1, 80), (2, 1, 1)]


@pytest.mark.parametrize("activation, module", [("relu", nn.ReLU), ("tanh", nn.Tanh), ("elu", nn.ELU)])
def test_activation_comes_from_the_config(activation, module):
    cfg = SACConfig(activation=activation, actor_hidden=[4, 4], critic_hidden=[4], fused_critic=False)
    agent = SAC(3, 1, cfg)
    kinds = {type(m) for m in agent.actor.modules()} | {type(m) for m in agent.critic.modules()}
    assert module in kinds and not ({nn.ReLU, nn.Tanh, nn.ELU} - {module}) & kinds


@pytest.mark.parametrize("activation", ["relu", "tanh", "elu"])
def test_fused_critic_computes_the_reference_critic(activation):
    torch.manual_seed(0)
    reference = TwinCritic(5, 2, [16, 8], activation).double()
    torch.manual_seed(0)
    fused = FusedTwinCritic(5, 2, [16, 8], activation).double()  # same draws -> same values
    state, action = torch.randn(7, 5, dtype=torch.float64), torch.rand(7, 2, dtype=torch.float64) * 2 - 1
    for got, want in zip(fused(state, action), reference(state, action)):
        assert got.shape == (7,)
        torch.testing.assert_close(got, want, rtol=1e-12, atol=1e-12)
    other = TwinCritic(5, 2, [16, 8], activation).double()
    fused.copy_from_(other)
    for got, want in zip(fused(state, action), other(state, action)):
        torch.testing.assert_close(got, want, rtol=1e-12, atol=1e-12)


def test_the_two_critics_are_initialised_independently():
    torch.manual_seed(0)
    critic = TwinCritic(4, 2, [8], "relu")
    assert not torch.equal(critic.q1[0].weight, critic.q2[0].weight)


@pytest.mark.parametrize("fused_critic", [False, True])
def test_targets_start_as_copies_and_take_no_gradients(fused_critic):
    agent = SAC(4, 2, SACConfig(actor_hidden=[8], critic_hidden=[8], fused_critic=fused_critic))
    online, target = list(agent.critic.parameters()), list(agent.critic_target.parameters())
    assert len(online) == len(target) > 0
    for p, p_bar in zip(online, target):
        assert torch.equal(p, p_bar) and p.data_ptr() != p_bar.data_ptr()  # Algorithm 1, line 3
        assert p.requires_grad and not p_bar.requires_grad


def test_actor_clamps_log_std_and_samples_squashed_actions():
    actor = SquashedGaussianActor(3, 2, [8], "relu", log_std_min=-5.0, log_std_max=1.0).double()
    state = torch.randn(6, 3, dtype=torch.float64)
    with torch.no_grad():
        actor.net[-1].bias[2:] = 100.0  # the log std half of the output
    mean, log_std = actor(state)
    assert mean.shape == (6, 2) and torch.equal(log_std, torch.full((6, 2), 1.0, dtype=torch.float64))
    with torch.no_grad():
        actor.net[-1].bias[2:] = -100.0
    assert torch.equal(actor(state)[1], torch.full((6, 2), -5.0, dtype=torch.float64))
    with torch.no_grad():
        actor.net[-1].bias[2:] = 0.0
    torch.manual_seed(4)
    action, log_prob = actor.sample(state)
    torch.manual_seed(4)
    noise = torch.randn(6, 2, dtype=torch.float64)
    mean, log_std = actor(state)
    pre_tanh = mean + log_std.exp() * noise  # Eq. (41)
    torch.testing.assert_close(action, torch.tanh(pre_tanh))
    torch.testing.assert_close(log_prob, squashed_log_prob(pre_tanh, noise, log_std))
    assert log_prob.shape == (6,) and action.abs().max() < 1
    torch.testing.assert_close(actor.deterministic(state), torch.tanh(mean))


def test_act_gives_actions_in_range_without_autograd():
    agent = SAC(5, 3, SACConfig(actor_hidden=[8], critic_hidden=[8]))
    state = torch.randn(10, 5) * 50
    for deterministic in (False, True):
        action = agent.act(state, deterministic=deterministic)
        assert action.shape == (10, 3) and action.abs().max() <= 1 and not action.requires_grad
    torch.testing.assert_close(agent.act(state, deterministic=True), torch.tanh(agent.actor(state)[0]))
    torch.manual_seed(0)
    first = agent.act(state)
    torch.manual_seed(0)
    assert torch.equal(first, agent.act(state))  # global torch RNG


def test_fused_critic_follows_replaced_parameters():
    """load_state_dict(assign=True) swaps the Parameter objects; forward must use the new ones."""
    torch.manual_seed(0)
    critic = FusedTwinCritic(4, 2, [8, 8], "relu")
    other = FusedTwinCritic(4, 2, [8, 8], "relu")
    state, action = torch.randn(3, 4), torch.rand(3, 2)
    critic.load_state_dict(other.state_dict(), assign=True)
    for mine, theirs in zip(critic(state, action), other(state, action)):
        assert torch.equal(mine, theirs)
