"""``sensing.obstacle_velocity`` (etsac's extension, not the paper's): the nearest obstacle's velocity in the state."""

from __future__ import annotations

import math

import pytest
import torch

from etsac.sim import scenario_config, state_names

from .conftest import V_MAX, env_with_layouts, layout, t1_matrix


def _scenario(name: str):
    cfg = scenario_config(name)
    cfg.sensing.obstacle_velocity = True
    return cfg


def _hand_body_velocity(theta, psi, velocity):
    """T1(theta, psi)^T velocity (Eq. (5)'s rotation) over v_max."""
    v3 = list(velocity) + [0.0] * (3 - len(velocity))
    t1 = t1_matrix(theta, psi)
    body = [sum(t1[row][col] * v3[row] for row in range(3)) / V_MAX for col in range(3)]
    return body[: len(velocity)]


def test_names_and_size():
    for name, dim, paper in (("dynamic2d", 2, 17), ("dynamic3d", 3, 26)):
        cfg = _scenario(name)
        assert cfg.state_dim == paper + dim
        assert state_names(dim, obstacle_velocity=True)[-dim:] == ("u_o", "v_o", "w_o")[:dim]


@pytest.mark.parametrize("heading", [0.0, 1.1, -2.4])
def test_2d_velocity_of_the_nearest_detected_obstacle_by_hand(heading):
    lays = [
        layout(2, [10, 25], heading, obstacles=[([15, 25], 1.0, [0.3, -0.6]), ([30, 40], 1.0, [0.5, 0.5])]),
        layout(2, [10, 25], heading, obstacles=[([30, 40], 2.0, [0.5, 0.2])]),  # out of range: 0
        layout(2, [10, 25], heading, obstacles=[([14, 26], 1.0)]),  # static: 0
    ]
    env, state = env_with_layouts(2, lays, scenario=_scenario("dynamic2d"))
    assert state[0, -2:].tolist() == pytest.approx(_hand_body_velocity(0.0, heading, [0.3, -0.6]), abs=1e-9)
    assert state[1, -2:].tolist() == [0.0, 0.0]
    assert state[2, -2:].tolist() == [0.0, 0.0]


def test_3d_velocity_by_hand_after_a_step():
    lays = [layout(3, [10, 25, 25], 0.8, pitch=0.3, obstacles=[([15, 26, 24], 1.0, [0.2, 0.4, -0.5])])]
    env, _ = env_with_layouts(3, lays, scenario=_scenario("dynamic3d"))
    state, *_ = env.step(torch.tensor([[0.2, -0.3, 0.1]], dtype=torch.float64))
    _, _, _, theta, psi = env.eta[0].tolist()
    velocity = env.scene.obstacle_velocity[0, 0].tolist()
    assert state[0, -3:].tolist() == pytest.approx(_hand_body_velocity(theta, psi, velocity), abs=1e-9)
    assert math.dist(velocity, [0.2, 0.4, -0.5]) < 1e-12  # no wall reached: constant velocity
