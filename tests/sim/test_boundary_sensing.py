"""``sensing.sense_boundary`` (etsac's extension, not the paper's): the nearest boundary point in the state.

Expected values are typed again by hand: the nearest face of the box [0, 50]^d, the point on it,
and its bearing through the hand formulas of Eq. (5)-(8) in ``conftest``.
"""

from __future__ import annotations

import math

import pytest
import torch

from etsac.sim import make_env, scenario_config, state_names
from etsac.sim.sensing.geometry import nearest_wall

from .conftest import RHO_MAX, env_with_layouts, hand_geometry, layout


def _boundary_scenario(name: str):
    cfg = scenario_config(name)
    cfg.sensing.sense_boundary = True
    return cfg


def _hand_boundary(position, theta, psi):
    """(rho_bar_w, [sin/cos beta_w,] sin/cos alpha_w) by hand, for a vehicle inside [0, 50]^d."""
    gaps = []
    for axis, coordinate in enumerate(position):
        gaps.append((coordinate, axis, 0.0))
        gaps.append((50.0 - coordinate, axis, 50.0))
    distance, axis, face = min(gaps)  # ties: the first, as the code (lower face, then upper, by axis)
    if distance > RHO_MAX:
        return [1.0, 1.0, 0.0, 0.0, -1.0] if len(position) == 3 else [1.0, 0.0, -1.0]
    point = list(position)
    point[axis] = face
    rho, beta, alpha = hand_geometry(position, theta, psi, point)
    values = [distance / RHO_MAX]
    if len(position) == 3:
        values += [math.sin(beta), math.cos(beta)]
    return values + [math.sin(alpha), math.cos(alpha)]


def test_state_size_and_names_grow_only_when_asked():
    for name, paper, extra in (("static2d", 17, 3), ("dynamic3d", 26, 5)):
        assert scenario_config(name).state_dim == paper
        cfg = _boundary_scenario(name)
        env = make_env(cfg, 3, seed=0)
        assert env.state_dim == cfg.state_dim == paper + extra == len(env.state_names)
        assert env.state_names[:paper] == state_names(cfg.dim)  # the paper's entries keep their places
        assert env.reset().shape == (3, paper + extra)
        state, *_ = env.step(torch.zeros(3, env.action_dim))
        assert state.shape == (3, paper + extra) and torch.isfinite(state).all()


def test_nearest_wall_by_hand():
    x = torch.tensor([3.0, 47.5, 25.0, 10.0])
    y = torch.tensor([25.0, 20.0, 1.0, 12.0])
    distance, (dx, dy) = nearest_wall((x, y), (50.0, 50.0))
    assert distance.tolist() == [3.0, 2.5, 1.0, 10.0]
    assert dx.tolist() == [-3.0, 2.5, 0.0, -10.0] and dy.tolist() == [0.0, 0.0, -1.0, 0.0]
    # outside the box the distance is 0 (the episode ends there: out of area)
    distance, _ = nearest_wall((torch.tensor([-1.0]), torch.tensor([25.0])), (50.0, 50.0))
    assert distance.tolist() == [0.0]


@pytest.mark.parametrize(
    "start, heading",
    [([3.0, 25.0], 0.0), ([3.0, 25.0], math.pi / 2), ([25.0, 46.0], -2.5), ([44.5, 6.0], 0.7), ([25.0, 25.0], 1.0)],
)
def test_2d_boundary_terms_by_hand(start, heading):
    env, state = env_with_layouts(
        2,
        [layout(2, start, heading, target=[25.0, 40.0] if start[1] < 30 else [25.0, 10.0])],
        scenario=_boundary_scenario("static2d"),
    )
    assert state[0, -3:].tolist() == pytest.approx(_hand_boundary(start, 0.0, heading), abs=1e-9)


@pytest.mark.parametrize(
    "start, pitch, heading",
    [
        ([25.0, 25.0, 2.0], 0.0, 0.0),
        ([25.0, 25.0, 2.0], 0.4, 1.0),
        ([48.0, 25.0, 25.0], -0.3, 2.5),
        ([25.0, 25.0, 25.0], 0.0, 0.0),
    ],
)
def test_3d_boundary_terms_by_hand(start, pitch, heading):
    env, state = env_with_layouts(
        3, [layout(3, start, heading, pitch=pitch, target=[10.0, 10.0, 25.0])], scenario=_boundary_scenario("static3d")
    )
    assert state[0, -5:].tolist() == pytest.approx(_hand_boundary(start, pitch, heading), abs=1e-9)


def test_boundary_terms_follow_the_vehicle_after_a_step():
    env, _ = env_with_layouts(2, [layout(2, [4.0, 25.0], math.pi)], scenario=_boundary_scenario("static2d"))
    state, *_ = env.step(torch.tensor([[1.0, 0.0]], dtype=torch.float64))  # full thrust towards the wall
    x, y, psi = env.eta[0].tolist()
    assert state[0, -3:].tolist() == pytest.approx(_hand_boundary([x, y], 0.0, psi), abs=1e-9)
    assert state[0, -3].item() < 4.0 / RHO_MAX  # closer than at the start
