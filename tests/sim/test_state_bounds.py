"""state_bounds holds every state the simulator emits, final states included (random and APF
rollouts, every scenario, with etsac's optional sensing blocks; random and full-surge rollouts in
strong currents), and is finite with saturation."""

from __future__ import annotations

import math

import pytest
import torch

from etsac.baselines import APFPolicy, RandomPolicy
from etsac.sim import make_env, scenario_config
from etsac.sim.sensing.state_vector import state_bounds


@pytest.mark.parametrize(
    "name, extended",
    [
        *((name, extended) for name in ("static2d", "dynamic2d") for extended in (False, True)),
        # in 3D the default tier keeps the extended state, which holds the paper's blocks as well
        pytest.param("static3d", False, marks=pytest.mark.slow),
        pytest.param("dynamic3d", False, marks=pytest.mark.slow),
        ("static3d", True),
        ("dynamic3d", True),
    ],
)
def test_every_emitted_state_lies_within_the_bounds(name, extended):
    sensing = {
        "sense_boundary": extended,
        "second_obstacle": extended,
        "obstacle_velocity": extended,
        "obstacle_memory": extended,
    }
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


# The strongest currents: validation accepts any finite speed, so these are strong examples of each part
# (a uniform current faster than the vehicle, with a Gauss-Markov speed; a vortex, a shear, a vertical one in 3D).
STRONG_CURRENTS = {
    "uniform": ("static2d", {"speed": [4.0, 4.0], "gauss_markov_time": 5.0, "speed_std": 0.5, "direction_std": 0.3}),
    "uniform3": ("dynamic2d", {"speed": [3.0, 3.0]}),
    "vortex": ("static2d", {"speed": [1.0, 1.0], "field": "vortex", "vortex_circulation": [300.0, 300.0]}),
    "shear": ("static2d", {"field": "shear", "shear_rate": [-0.2, 0.2]}),
    "vertical": ("static3d", {"velocity": [0.0, 0.0, 1.5], "speed": [3.0, 3.0]}),
}


@pytest.mark.parametrize("policy_kind", ["surge", "random"])
@pytest.mark.parametrize("case", sorted(STRONG_CURRENTS))
def test_the_bounds_hold_in_a_strong_current(case, policy_kind):
    name, current = STRONG_CURRENTS[case]
    cfg = scenario_config(name, disturbance={"current": current})
    low, high = (torch.tensor(b, dtype=torch.float64) for b in state_bounds(cfg))
    n = 256
    env = make_env(cfg, num_envs=n, seed=3)
    state = env.reset()
    policy = RandomPolicy(cfg.action_dim, seed=1)
    surge = torch.zeros(n, cfg.action_dim)
    surge[:, 0] = 1.0  # full surge, no turn
    x = env.state_names.index("x")
    farthest = -math.inf
    for _ in range(60):  # crosses auto-resets: the vehicles leave the area within about 20 steps
        state, _, _, _, info = env.step(surge if policy_kind == "surge" else policy(state))
        for emitted in (state, info["final_state"]):
            values = emitted.to(torch.float64)
            bad = ((values < low - 1e-5) | (values > high + 1e-5)).any(dim=0)
            assert not bool(bad.any()), [env.state_names[i] for i in torch.nonzero(bad).flatten()]
            farthest = max(farthest, float(values[:, x].max()))
    if case == "uniform3":  # the margin of the vehicle's own speed alone (sqrt(3) v_max T / x_max) is exceeded
        assert farthest > 1 + math.sqrt(3) * 3.0 * 0.5 / 50.0


def test_the_current_speed_never_exceeds_its_bound():
    from etsac.sim.disturbances.current import uniform_speed_bound

    cfg = scenario_config(
        "static2d",
        disturbance={
            "current": {"speed": [0.5, 0.5], "gauss_markov_time": 1.0, "speed_std": 0.4, "direction_std": 0.3}
        },
    )
    bound = uniform_speed_bound(cfg.disturbance, cfg.dim)
    assert bound == pytest.approx(0.5 + 3 * 0.4)
    env = make_env(cfg, num_envs=4000, seed=5)
    env.reset()
    fastest = 0.0
    for step in range(1, 11):
        env.step_count.fill_(step)
        current, _, _ = env.disturbances.water(
            env.step_count, env.disturbances.step_normals(env.episode, env.step_count, env.episode_state.moving_slots)
        )
        fastest = max(fastest, float(torch.linalg.vector_norm(current, dim=-1).max()))
    assert fastest <= bound + 1e-5
    assert fastest > bound - 1e-4  # some deviations pass 3 speed_std: the clip acts
