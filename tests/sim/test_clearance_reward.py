"""``reward.obstacle_term=clearance`` (not in the paper): r_o from the clearance alone, against hand-computed
values; the paper's term unchanged by default; a negative weight refused."""

from __future__ import annotations

import math

import pytest
import torch

from etsac.sim import make_env, scenario_config
from etsac.sim.config.scenario import ObstacleTerm, RewardConfig
from etsac.sim.sensing.geometry import Bearing
from etsac.sim.task.reward import reward_components


def components(clearance: list[float], term: str, zeta: float = 0.1) -> dict:
    n = len(clearance)
    ones, zeros = torch.ones(n), torch.zeros(n)
    cfg = RewardConfig(obstacle_term=ObstacleTerm(term), zeta_clearance=zeta)
    obstacle = Bearing(zeros, torch.full((n,), math.pi / 2), ones, zeros)
    target = Bearing(zeros, zeros, zeros, ones)
    return reward_components(
        (torch.tensor(clearance) <= 4.0).float(),  # E_r: within rho_c + rho_s = 4 m
        torch.full((n,), 0.5),
        obstacle,
        torch.full((n,), 0.3),
        target,
        torch.zeros(n, 2),
        torch.zeros(n, 2),
        cfg,
        None,
        torch.tensor(clearance),
        (1.0, 3.0),
    )


def test_the_clearance_term_by_hand():
    # rho_c = 1, rho_s = 3: -0.1 * clip((4 - c) / 3, 0, 1)
    got = components([0.5, 1.0, 2.5, 4.0, 6.0, math.inf], "clearance")["r_o"]
    torch.testing.assert_close(got, torch.tensor([-0.1, -0.1, -0.05, 0.0, 0.0, 0.0]))


def test_the_paper_term_is_the_default_and_ignores_the_clearance():
    paper = components([0.5, 6.0], "paper")["r_o"]
    # Eq. (27)-(28): -(zeta_os + E_r zeta_ou) [(1 - 0.5) + (1 - (pi/2)/pi)] = -(0.02 + E_r 0.01) * 1.0
    torch.testing.assert_close(paper, torch.tensor([-0.03, -0.02]))
    assert scenario_config("static2d").reward.obstacle_term.value == "paper"


def test_the_environment_charges_the_clearance_term():
    env = make_env("static2d", 16, seed=0, reward={"obstacle_term": "clearance", "zeta_clearance": 0.2})
    env.reset()
    generator = torch.Generator().manual_seed(0)
    for _ in range(20):
        _, _, _, _, info = env.step(torch.rand(16, 2, generator=generator) * 2 - 1)
        depth = ((4.0 - info["clearance"]) / 3.0).clamp(0, 1)
        torch.testing.assert_close(info["reward_components"]["r_o"], -0.2 * depth)


def test_a_negative_weight_is_one_sentence():
    with pytest.raises(ValueError, match=r"reward\.zeta_clearance is a cost and must be non-negative, got -1\.0\.$"):
        scenario_config("static2d", reward={"obstacle_term": "clearance", "zeta_clearance": -1.0})
