"""state_bounds holds every state the simulator emits, final states included (random and APF
rollouts, every scenario, with etsac's optional sensing blocks), and is finite with saturation."""

from __future__ import annotations

import math

import pytest
import torch

from etsac.baselines import APFPolicy, RandomPolicy
from etsac.sim import make_env, scenario_config
from etsac.sim.state import state_bounds


@pytest.mark.parametrize("name", ["static2d", "dynamic2d", "static3d", "dynamic3d"])
@pytest.mark.parametrize("extended", [False, True])
def test_every_emitted_state_lies_within_the_bounds(name, extended):
    sensing = {"sense_boundary": extended, "second_obstacle": extended, "obstacle_velocity": extended,
               "obstacle_memory": extended}
    cfg = scenario_config(name, sensing=sensing)
    low, high = (torch.tensor(b, dtype=torch.float64) for b in state_bounds(cfg))
    assert len(low) == cfg.state_dim and bool(torch.isfinite(low).all() and torch.isfinite(high).all())
    for policy_kind in ("random", "apf"):
        env = make_env(cfg, num_envs=256, seed=7)
        state = env.reset()
        policy = RandomPolicy(cfg.action_dim, seed=1) if policy_kind == "random" else APFPolicy(cfg)
        for _ in range(cfg.max_steps + 10):  # crosses auto-resets
            state, _, _, _, info = env.step(policy(state))
            for emitted in (state, info["final_state"]):
                x = emitted.to(torch.float64)
                below, above = x < low - 1e-5, x > high + 1e-5
                bad = (below | above).any(dim=0)
                assert not bool(bad.any()), (policy_kind, [env.state_names[i] for i in torch.nonzero(bad).flatten()])


def test_without_saturation_the_velocities_are_unbounded():
    low, high = state_bounds(scenario_config("static2d", integration={"saturate_velocity": False}))
    assert math.isinf(high[0]) and high[3] > 1.0  # v_x unbounded; x still finite
