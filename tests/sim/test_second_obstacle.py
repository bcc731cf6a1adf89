"""``sensing.second_obstacle`` (etsac's extension, not the paper's): the second nearest obstacle in the state.

The expected block is the paper's obstacle terms (Eq. (16)-(21), typed by hand in ``conftest``)
of the layout with its nearest obstacle removed.
"""

from __future__ import annotations

import math

import pytest
import torch

from etsac.sim import make_env, scenario_config, state_names

from .conftest import env_with_layouts, hand_terms, layout, split_pose


def _scenario(name: str, sense_boundary: bool = False):
    cfg = scenario_config(name)
    cfg.sensing.second_obstacle = True
    cfg.sensing.sense_boundary = sense_boundary
    return cfg


def _hand_second(dim, eta, obstacles, target):
    position, _, _ = split_pose(dim, eta)
    by_surface = sorted(obstacles, key=lambda o: math.dist(o[0], position) - o[1])
    terms = hand_terms(dim, eta, by_surface[1:], target)  # the nearest removed: the second is "nearest"
    values = [terms["rho_bar_o"]]
    if dim == 3:
        values += [math.sin(terms["beta_o"]), math.cos(terms["beta_o"])]
    return values + [math.sin(terms["alpha_o"]), math.cos(terms["alpha_o"])]


CASES_2D = [  # vehicle at (10, 25), target (40, 25)
    ("two ahead", 0.0, [([17.5, 25], 2.0), ([16, 31], 1.0)]),
    ("second out of range", 0.7, [([14, 26], 1.0), ([30, 40], 2.0)]),
    ("only one", 0.0, [([15, 22], 1.5)]),
    ("three, nearest by surface", -1.0, [([18, 25], 1.0), ([10, 34], 4.0), ([13, 20], 2.0)]),
    ("none", 0.3, []),
]
CASES_3D = [  # vehicle at (10, 25, 25), target (40, 25, 25)
    ("two, above and ahead", 0.2, 0.5, [([17, 25, 25], 2.0), ([12, 26, 30], 1.0)]),
    ("second out of range", 0.0, -1.0, [([14, 25, 24], 1.0), ([30, 40, 10], 2.0)]),
    ("only one", 0.0, 0.0, [([13, 25, 25], 1.0)]),
]


def test_names_and_size():
    for name, paper, extra in (("static2d", 17, 3), ("dynamic3d", 26, 5)):
        cfg = _scenario(name, sense_boundary=True)
        env = make_env(cfg, 2, seed=0)
        assert env.state_dim == cfg.state_dim == paper + 2 * extra == len(env.state_names)
        assert env.state_names == state_names(cfg.dim, True, True)
        assert env.state_names[:paper] == state_names(cfg.dim)
        assert env.state_names[-extra:][0] == "rho_o2" and env.state_names[paper] == "rho_w"


@pytest.mark.parametrize("dim, cases", [(2, CASES_2D), (3, CASES_3D)])
def test_second_obstacle_terms_by_hand(dim, cases):
    if dim == 2:
        lays = [layout(2, [10, 25], heading, obstacles=obs, name=n) for n, heading, obs in cases]
    else:
        lays = [
            layout(3, [10, 25, 25], heading, obstacles=obs, pitch=pitch, name=n) for n, pitch, heading, obs in cases
        ]
    cfg = _scenario("static2d" if dim == 2 else "static3d")
    if any(len(lay.obstacles) > cfg.obstacle_slots for lay in lays):
        cfg.max_obstacles = max(len(lay.obstacles) for lay in lays)
    env, state = env_with_layouts(dim, lays, scenario=cfg)
    target = [40.0, 25.0] if dim == 2 else [40.0, 25.0, 25.0]
    width = 3 if dim == 2 else 5
    generator = torch.Generator().manual_seed(0)
    for step in range(2):  # the first state, then one step with a random action
        for i, lay in enumerate(lays):
            obstacles = [(o.center, o.radius) for o in lay.obstacles]
            eta = env.eta[i].tolist()
            expected = _hand_second(dim, eta, obstacles, target)
            assert state[i, -width:].tolist() == pytest.approx(expected, abs=1e-9), (lay.name, step)
        action = (torch.rand(len(lays), env.action_dim, generator=generator, dtype=torch.float64) * 2 - 1) * 0.5
        state, *_ = env.step(action)


def test_the_paper_entries_and_the_reward_do_not_change():
    lays = [layout(2, [10, 25], 0.3, obstacles=[([17.5, 25], 2.0), ([16, 31], 1.0)])]
    plain, s_plain = env_with_layouts(2, lays)
    extended, s_ext = env_with_layouts(2, lays, scenario=_scenario("static2d"))
    assert torch.equal(s_plain, s_ext[:, :17])
    action = torch.tensor([[0.4, -0.2]], dtype=torch.float64)
    a, b = plain.step(action), extended.step(action)
    assert torch.equal(a[0], b[0][:, :17]) and torch.equal(a[1], b[1])
