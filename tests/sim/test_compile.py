"""The torch.compile fast path of the step gives the eager path's results (same maths)."""

from __future__ import annotations

import pytest
import torch

from etsac.sim import make_env, scenario_config


def _scenario(name: str, extended: bool):
    """The scenario, with etsac's optional sensing blocks (boundary, second obstacle, velocity) when ``extended``."""
    cfg = scenario_config(name)
    cfg.sensing.sense_boundary = cfg.sensing.second_obstacle = cfg.sensing.obstacle_velocity = extended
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
