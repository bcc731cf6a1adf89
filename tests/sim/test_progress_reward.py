"""The optional progress term r_p (not in the paper): off by default, exact when on."""

from __future__ import annotations

import math

import pytest
import torch

from .conftest import env_with_layouts, layout


def _two_steps(weight: float):
    lay = layout(2, [10.0, 25.0], heading=0.0, target=[40.0, 25.0])
    env, _ = env_with_layouts(2, [lay], reward={"progress_weight": weight})
    action = torch.tensor([[1.0, 0.0]], dtype=torch.float64)
    distances, terms, rewards = [30.0], [], []
    for _ in range(2):
        _, reward, _, _, info = env.step(action)
        x, y = env.eta[0, 0].item(), env.eta[0, 1].item()
        distances.append(math.dist((x, y), (40.0, 25.0)))
        terms.append(info["reward_components"])
        rewards.append(reward.item())
    return distances, terms, rewards


def test_progress_term_is_zero_under_the_paper_reward():
    _, terms, rewards = _two_steps(0.0)
    for components, reward in zip(terms, rewards):
        assert components["r_p"].item() == 0.0
        paper = sum(components[k].item() for k in ("r_o", "r_b", "r_e", "r_f"))
        assert reward == pytest.approx(paper, abs=1e-12)  # Eq. (32) exactly


def test_progress_term_rewards_metres_towards_the_target():
    distances, terms, rewards = _two_steps(0.05)
    for k, (components, reward) in enumerate(zip(terms, rewards)):
        moved = distances[k] - distances[k + 1]
        assert moved > 0
        assert components["r_p"].item() == pytest.approx(0.05 * moved, rel=1e-9)
        paper = sum(components[key].item() for key in ("r_o", "r_b", "r_e", "r_f"))
        assert reward == pytest.approx(paper + 0.05 * moved, abs=1e-12)
