"""The torch.compile fast path of the step (the default, ``compile_env: true``) gives the eager path's
results (same maths): a few steps of the default scenario (static2d) in the default tier and of the
others in the slow tier, through the session's shared compiled environments (tests/conftest.py:
compiled_env); longer runs and the optional blocks in the slow tier too. Each scenario is one more
compile, on a cold inductor cache (a fresh CI machine) 20 to 40 s of CPU."""

from __future__ import annotations

import pytest
import torch

from etsac.sim import SCENARIOS, make_env, scenario_config


def _scenario(name: str, extended: bool):
    """The scenario, with etsac's optional sensing blocks (boundary, second obstacle with memory, velocity)
    when ``extended``."""
    cfg = scenario_config(name)
    cfg.sensing.sense_boundary = cfg.sensing.second_obstacle = cfg.sensing.obstacle_velocity = extended
    cfg.sensing.obstacle_memory = extended
    return cfg


def eager_twin(fast):
    """A new episode for every vehicle of the compiled env ``fast`` and an eager env in the same state."""
    fast.reset()
    eager = make_env(fast.cfg, fast.num_envs, seed=fast.seed)
    eager.load_state_dict(fast.state_dict())
    assert torch.equal(eager.state, fast.state)
    return eager


def assert_steps_agree(eager, fast, steps: int, seed: int = 0):
    """Step both with the same random actions; compare everything a step returns."""
    generator = torch.Generator().manual_seed(seed)
    for _ in range(steps):
        action = torch.rand(eager.num_envs, eager.action_dim, generator=generator) * 2 - 1
        state_e, reward_e, term_e, trunc_e, info_e = eager.step(action)
        state_f, reward_f, term_f, trunc_f, info_f = fast.step(action)
        assert torch.equal(term_e, term_f) and torch.equal(trunc_e, trunc_f)
        assert torch.equal(info_e["outcome"], info_f["outcome"])
        assert torch.equal(info_e["E_d"], info_f["E_d"]) and torch.equal(info_e["E_r"], info_f["E_r"])
        # float32: the fused kernels round differently; over 60 steps of five RK4 substeps (30 s) the
        # largest drift seen was 2.1e-5 (sin alpha_b, dynamic3d)
        torch.testing.assert_close(state_f, state_e, rtol=1e-4, atol=5e-5)
        torch.testing.assert_close(reward_f, reward_e, rtol=1e-5, atol=1e-6)
        torch.testing.assert_close(info_f["clearance"], info_e["clearance"], rtol=1e-4, atol=5e-5)
        torch.testing.assert_close(fast.eta, eager.eta, rtol=1e-4, atol=5e-5)


@pytest.mark.parametrize(
    "scenario", [pytest.param(name, marks=[] if name == "static2d" else [pytest.mark.slow]) for name in SCENARIOS]
)
def test_the_default_compiled_step_equals_eager_in_every_scenario(compiled_env, scenario):
    """The scenario's default config as users run it; a partial reset between the steps (resets are
    eager, the compiled step must take the rows they rewrote)."""
    fast = compiled_env(scenario)
    assert fast.advance is not fast.advance_vehicles  # the torch.compile wrapper of it
    eager = eager_twin(fast)
    assert_steps_agree(eager, fast, steps=6)
    ids = [0, fast.num_envs - 1]
    torch.testing.assert_close(fast.reset(env_ids=ids), eager.reset(env_ids=ids), rtol=1e-4, atol=5e-5)
    assert torch.equal(fast.step_count, eager.step_count) and torch.equal(fast.episode, eager.episode)
    assert_steps_agree(eager, fast, steps=4, seed=1)


@pytest.mark.slow
@pytest.mark.parametrize("scenario", ["dynamic2d", "dynamic3d"])
def test_the_compiled_step_equals_eager_over_sixty_steps(compiled_env, scenario):
    fast = compiled_env(scenario)
    assert_steps_agree(eager_twin(fast), fast, steps=60)


@pytest.mark.slow
def test_compiled_step_equals_eager_with_every_optional_sensing_block():
    fast = make_env(_scenario("dynamic3d", True), 16, seed=3, compile=True)
    fast.reset()
    assert_steps_agree(eager_twin(fast), fast, steps=60)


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
    assert_steps_agree(eager, fast, steps=40)
