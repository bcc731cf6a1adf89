"""The SAC equations as pure functions, checked against hand-computed numbers (paper Sec. 3.3)."""

import math

import pytest
import torch
from torch.distributions import Normal, TransformedDistribution
from torch.distributions.transforms import TanhTransform

from etsac.agent import actor_loss, alpha_loss, critic_loss, done_mask, soft_q_target, soft_update_, squashed_log_prob

F64 = torch.float64


def t(*values, dtype=F64):
    return torch.tensor(values, dtype=dtype)


def test_soft_q_target_uses_the_smaller_target_value_and_the_entropy_term():
    # Eq. (35): y = r + gamma (1 - done) (min(Q1', Q2') - alpha log pi(a'|s')).
    reward, done = t(1.0, 0.5, -2.0), torch.tensor([False, True, False])
    next_q1, next_q2 = t(2.0, 3.0, -1.0), t(1.5, 4.0, 0.5)
    next_log_prob = t(-1.0, 2.0, 0.25)
    y = soft_q_target(reward, done, next_q1, next_q2, next_log_prob, alpha=0.2, gamma=0.9)
    expected = [
        1.0 + 0.9 * (1.5 - 0.2 * -1.0),  # min is Q2' = 1.5
        0.5,  # done: no bootstrap
        -2.0 + 0.9 * (-1.0 - 0.2 * 0.25),
    ]  # min is Q1' = -1.0
    torch.testing.assert_close(y, t(*expected), rtol=0, atol=1e-12)
    # the min does not care which critic holds the smaller value
    torch.testing.assert_close(soft_q_target(reward, done, next_q2, next_q1, next_log_prob, 0.2, 0.9), y)


def test_soft_q_target_accepts_alpha_as_a_tensor():
    y = soft_q_target(t(0.0), torch.tensor([False]), t(1.0), t(2.0), t(-0.5), torch.tensor(2.0, dtype=F64), 0.5)
    torch.testing.assert_close(y, t(0.5 * (1.0 + 1.0)))


@pytest.mark.parametrize(
    "bootstrap_on_truncation, expected",
    [
        (False, [False, True, True, True]),  # the paper: every terminal is done, the step limit included
        (True, [False, False, True, True]),  # bootstrap through the step limit only
    ],
)
def test_done_mask_for_terminated_and_truncated(bootstrap_on_truncation, expected):
    terminated = torch.tensor([False, False, True, True])
    truncated = torch.tensor([False, True, False, True])
    assert done_mask(terminated, truncated, bootstrap_on_truncation).tolist() == expected


def test_critic_loss_is_half_mse_per_critic_summed():
    q1, q2, y = t(1.0, 2.0), t(0.0, 4.0), t(1.0, 1.0)
    q1.requires_grad_(True)
    loss = critic_loss(q1, q2, y)  # Eq. (36)
    # 0.5 * mean(0, 1) + 0.5 * mean(1, 9)
    torch.testing.assert_close(loss, torch.tensor(0.25 + 2.5, dtype=F64))
    loss.backward()
    torch.testing.assert_close(q1.grad, (q1.detach() - y) / 2)  # Eq. (37): (Q - y) / N


def test_actor_loss_uses_the_smaller_online_value():
    log_prob, q1, q2 = t(-1.0, 0.5), t(1.0, 3.0), t(2.0, 2.0)
    loss = actor_loss(log_prob, q1, q2, alpha=0.5)  # Eq. (42)
    torch.testing.assert_close(loss, torch.tensor(((-0.5 - 1.0) + (0.25 - 2.0)) / 2, dtype=F64))


def test_alpha_loss_value_and_gradient_sign():
    log_alpha = torch.tensor(math.log(0.5), dtype=F64, requires_grad=True)
    log_prob = t(-1.0, 0.0).requires_grad_(True)
    loss = alpha_loss(log_alpha, log_prob, target_entropy=-0.5)  # Eq. (45)
    # -alpha (mean log pi + H0) = -0.5 (-0.5 - 0.5)
    torch.testing.assert_close(loss, torch.tensor(0.5, dtype=F64))
    loss.backward()
    # d/d log_alpha = alpha (-mean log pi - H0) = alpha x Eq. (46) = 0.5 * (0.5 + 0.5)
    torch.testing.assert_close(log_alpha.grad, torch.tensor(0.5, dtype=F64))
    assert log_prob.grad is None  # log-probs are constants in the temperature loss


@pytest.mark.parametrize("entropy, target_entropy, alpha_should", [(0.2, 1.0, "rise"), (1.0, -0.5, "fall")])
def test_a_descent_step_on_the_alpha_loss_moves_alpha_towards_the_entropy_target(entropy, target_entropy, alpha_should):
    log_alpha = torch.tensor(0.0, dtype=F64, requires_grad=True)
    log_prob = torch.full((8,), -entropy, dtype=F64)
    alpha_loss(log_alpha, log_prob, target_entropy).backward()
    step = -0.1 * log_alpha.grad
    assert (step > 0) if alpha_should == "rise" else (step < 0)


def test_soft_update_is_a_convex_blend_with_weight_tau():
    online = [torch.ones(3, 2, dtype=F64), torch.full((4,), 3.0, dtype=F64)]
    target = [torch.zeros(3, 2, dtype=F64), torch.full((4,), -1.0, dtype=F64)]
    soft_update_(target, online, tau=0.25)  # Eq. (39)
    torch.testing.assert_close(target[0], torch.full((3, 2), 0.25, dtype=F64))
    torch.testing.assert_close(target[1], torch.full((4,), 0.25 * 3.0 + 0.75 * -1.0, dtype=F64))
    for _ in range(9):
        soft_update_(target, online, tau=0.25)
    torch.testing.assert_close(target[0], torch.full((3, 2), 1.0 - 0.75**10, dtype=F64))
    torch.testing.assert_close(online[0], torch.ones(3, 2, dtype=F64))  # the online side is untouched


def _random_gaussian(n=50, a=3, seed=0):
    generator = torch.Generator().manual_seed(seed)
    mean = torch.randn(n, a, generator=generator, dtype=F64) * 2
    log_std = torch.rand(n, a, generator=generator, dtype=F64) * 3 - 2
    noise = torch.randn(n, a, generator=generator, dtype=F64)
    return mean, log_std, noise, mean + log_std.exp() * noise


def test_squashed_log_prob_matches_torch_tanh_transformed_normal():
    mean, log_std, noise, pre_tanh = _random_gaussian()
    reference = TransformedDistribution(Normal(mean, log_std.exp()), [TanhTransform()])
    # at u itself (TanhTransform's own Jacobian term): atanh(tanh(u)) loses precision for large |u|
    expected = (
        Normal(mean, log_std.exp()).log_prob(pre_tanh)
        - TanhTransform().log_abs_det_jacobian(pre_tanh, torch.tanh(pre_tanh))
    ).sum(-1)
    torch.testing.assert_close(squashed_log_prob(pre_tanh, noise, log_std), expected, rtol=1e-10, atol=1e-10)
    moderate = pre_tanh.abs().max(-1).values < 3  # where tanh(u) round-trips well, the distribution agrees
    assert moderate.sum() >= 10
    torch.testing.assert_close(
        squashed_log_prob(pre_tanh, noise, log_std)[moderate],
        reference.log_prob(torch.tanh(pre_tanh)).sum(-1)[moderate],
        rtol=1e-7,
        atol=1e-7,
    )


def test_squashed_log_prob_matches_a_finite_difference_change_of_variables():
    # log pi(a) = log N(atanh(a)) + sum log |d atanh(a) / da|, with the derivative by central differences.
    mean, log_std, noise, pre_tanh = _random_gaussian(n=20, a=2, seed=1)
    pre_tanh = pre_tanh.clamp(-2.5, 2.5)
    noise = (pre_tanh - mean) / log_std.exp()
    action = torch.tanh(pre_tanh)
    h = 1e-6
    datanh = (torch.atanh(action + h) - torch.atanh(action - h)) / (2 * h)
    expected = (Normal(mean, log_std.exp()).log_prob(pre_tanh) + datanh.log()).sum(-1)
    torch.testing.assert_close(squashed_log_prob(pre_tanh, noise, log_std), expected, rtol=1e-6, atol=1e-6)


def test_squashed_log_prob_is_finite_far_into_the_tanh_tails():
    pre_tanh = t(-40.0, 40.0).reshape(1, 2).to(torch.float32)
    log_prob = squashed_log_prob(pre_tanh, torch.zeros_like(pre_tanh), torch.zeros_like(pre_tanh))
    assert torch.isfinite(log_prob).all()
    # log(1 - tanh(u)^2) ~ 2 log 2 - 2 |u| for large |u|
    expected = 2 * (-0.5 * math.log(2 * math.pi)) - 2 * (2 * math.log(2) - 2 * 40.0)
    torch.testing.assert_close(log_prob, torch.tensor([expected], dtype=torch.float32))
