"""The torch.compile fast path of the step gives the eager path's results (same maths)."""

from __future__ import annotations

import pytest
import torch

from etsac.sim import make_env, scenario_config


def _scenario(name: str, extended: bool):
    """The scenario, with etsac's optional sensing blocks (boundary, second obstacle with memory, velocity)
    when ``extended``."""
    cfg = scenario_config(name)
    cfg.sensing.sense_boundary = cfg.sensing.second_obstacle = cfg.sensing.obstacle_velocity = extended
    cfg.sensing.obstacle_memory = extended
    return cfg


@pytest.mark.slow
@pytest.mark.parametrize("scenario, extended", [("dynamic2d", False), ("dynamic3d", False), ("dynamic3d", True)])
def test_compiled_step_equals_eager(scenario, extended):
    eager = make_env(_scenario(scenario, extended), 16, seed=3)
    fast = make_env(_scenario(scenario, extended), 16, seed=3, compile=True)
    state_e, state_f = eager.reset(), fast.reset()
    generator = torch.Generator().manual_seed(0)
    for _ in range(60):
        action = torch.rand(16, eager.action_dim, generator=generator) * 2 - 1
        state_e, reward_e, term_e, trunc_e, info_e = eager.step(action)
        state_f, reward_f, term_f, trunc_f, info_f = fast.step(action)
        assert torch.equal(term_e, term_f) and torch.equal(trunc_e, trunc_f)
        assert torch.equal(info_e["outcome"], info_f["outcome"])
        # float32: the fused kernels round differently; over 60 steps of five RK4 substeps (30 s) the
        # largest drift seen was 2.1e-5 (sin alpha_b, dynamic3d)
        torch.testing.assert_close(state_f, state_e, rtol=1e-4, atol=5e-5)
        torch.testing.assert_close(reward_f, reward_e, rtol=1e-5, atol=1e-6)


@pytest.mark.slow
def test_compiled_step_equals_eager_with_every_disturbance_on():
    """The disturbed step (current, forces, actuators, sensor errors, turning obstacles) compiled."""
    disturbance = {
        "current": {"speed": [0.5, 0.5], "gauss_markov_time": 30.0, "speed_std": 0.1, "direction_std": 0.2},
        "force": {"amplitude": [5.0, 5.0, 2.0], "noise_std": [1.0, 1.0, 0.5]},
        "actuator": {"delay_steps": [1, 1], "weak_input": [0.5, 0.5], "lag_time": [0.3, 0.3]},
        "sensors": {
            "range_noise_std": [0.3, 0.3],
            "bearing_noise_std": [0.05, 0.05],
            "miss_probability": [0.05, 0.05],
            "false_probability": [0.02, 0.02],
            "position_noise_std": [0.3, 0.3],
            "heading_noise_std": [0.03, 0.03],
        },
        "obstacles": {"turn_rate_std": 0.1},
    }
    eager = make_env("dynamic2d", 16, seed=3, disturbance=disturbance)
    fast = make_env("dynamic2d", 16, seed=3, disturbance=disturbance, compile=True)
    eager.reset(), fast.reset()
    generator = torch.Generator().manual_seed(0)
    for _ in range(40):
        action = torch.rand(16, eager.action_dim, generator=generator) * 2 - 1
        state_e, reward_e, term_e, trunc_e, info_e = eager.step(action)
        state_f, reward_f, term_f, trunc_f, info_f = fast.step(action)
        assert torch.equal(info_e["outcome"], info_f["outcome"])
        torch.testing.assert_close(state_f, state_e, rtol=1e-4, atol=5e-5)
        torch.testing.assert_close(reward_f, reward_e, rtol=1e-5, atol=1e-6)
