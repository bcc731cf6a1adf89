"""Beyond the paper: ocean current, the d of Eq. (3), actuator faults and delay, turning obstacles.

Off by default and off is the paper's simulator; the physics against hand-computed values; noise
statistics against their settings over many vehicles; the delay across an auto-reset; batched
equals one by one; resume mid-episode; bad values refused naming the field.
"""

from __future__ import annotations

import math

import pytest
import torch

from etsac.sim import SCENARIOS, TABLE2, derivatives, make_env, scenario_config
from etsac.sim.config.scenario import IntegrationConfig
from etsac.sim.disturbances.config import CurrentField
from etsac.sim.disturbances.current import field_current
from etsac.sim.physics.integrators import integrate, velocity_limits

from .test_batching import _rollout, _stack, assert_batch_equals_singles


def _f(x, coeffs):
    a, b, c = coeffs
    return a * x + b * x * abs(x) + c * x**3


@pytest.mark.parametrize("scenario", SCENARIOS)
def test_disturbance_is_off_by_default_and_the_env_has_no_conditions(scenario):
    cfg = scenario_config(scenario)
    assert not cfg.disturbance.active
    assert make_env(scenario, 2).conditions is None


def test_a_disturbance_that_changes_nothing_gives_exactly_the_paper_simulator():
    """Conditions drawn (the disturbed code path) but neutral: a lag with T <= 1e-9 s (decay
    e^{-0.5/1e-9} = 0) and turning at a rate for obstacles that do not move: bit for bit equal,
    layouts included (the disturbances draw from streams of their own)."""
    actions = 2 * torch.rand(40, 6, 2, generator=torch.Generator().manual_seed(3)) - 1
    plain = _stack(_rollout(make_env("static2d", 6, seed=11, max_steps=15), actions))
    env = make_env(
        "static2d",
        6,
        seed=11,
        max_steps=15,
        disturbance={"actuator": {"lag_time": [0.0, 1e-9]}, "obstacles": {"turn_rate_std": 0.3}},
    )
    assert env.conditions is not None
    neutral = _stack(_rollout(env, actions))
    for key, value in plain.items():
        assert torch.equal(neutral[key], value), key


@pytest.mark.parametrize("dim", [2, 3])
def test_a_passive_vehicle_at_rest_in_the_water_drifts_with_the_current(dim):
    current = torch.tensor([[0.4, -0.3, 0.1]] if dim == 3 else [[0.4, -0.3]], dtype=torch.float64)
    eta = torch.tensor([[10.0, 20.0, 15.0, 0.0, 0.7]] if dim == 3 else [[10.0, 20.0, 0.7]], dtype=torch.float64)
    nu = torch.zeros_like(eta)
    tau = torch.zeros(1, 3 if dim == 3 else 2, dtype=torch.float64)
    cfg = IntegrationConfig(control_period=2.0, physics_dt=0.1)
    eta_after, nu_after = integrate(
        eta, nu, tau, TABLE2, cfg, velocity_limits(TABLE2, 3 if dim == 3 else 2), current=current
    )
    torch.testing.assert_close(eta_after[:, :dim], eta[:, :dim] + 2.0 * current, rtol=0, atol=1e-12)
    torch.testing.assert_close(eta_after[:, dim:], eta[:, dim:])  # attitude unchanged
    assert torch.equal(nu_after, torch.zeros_like(nu))  # at rest relative to the water


def _stagewise_reference(eta, nu, tau, current_at, period, steps):
    """Eq. (1)-(3) with the current felt at every stage: classical RK4 of ``derivatives(current=...)``
    with ``steps`` steps over the period, float64, no limits (the reference for the drift)."""
    h = period / steps
    for _ in range(steps):

        def f(pose, velocity):
            return derivatives(pose, velocity, tau, TABLE2, current=current_at(pose))

        k1 = f(eta, nu)
        k2 = f(eta + 0.5 * h * k1[0], nu + 0.5 * h * k1[1])
        k3 = f(eta + 0.5 * h * k2[0], nu + 0.5 * h * k2[1])
        k4 = f(eta + h * k3[0], nu + h * k3[1])
        eta = eta + h / 6 * (k1[0] + 2 * k2[0] + 2 * k3[0] + k4[0])
        nu = nu + h / 6 * (k1[1] + 2 * k2[1] + 2 * k3[1] + k4[1])
    return eta, nu


@pytest.mark.parametrize("dim", [2, 3])
@pytest.mark.parametrize("field", [None, CurrentField.shear, CurrentField.vortex])
def test_the_current_drift_matches_eq1_3_with_the_current_at_every_stage(dim, field):
    """The integrator adds the current's displacement to the still-water motion (exact for a
    uniform current, Heun's rule for a spatial field). Against RK4 of the full equations with the
    current at every stage and 100 steps a period: float rounding for a uniform current, under
    2e-3 m a period (5e-4 to 1.0e-3 m measured) for the fields at harsh strength (1 m/s plus a 50 m^2/s vortex
    or a 0.04 1/s
    shear), for 500 vehicles at random poses, velocities and forces all over the area."""
    g = torch.Generator().manual_seed(4)
    n, period = 500, 0.5
    dofs = 5 if dim == 3 else 3
    area = (50.0, 50.0, 30.0) if dim == 3 else (50.0, 50.0)
    eta = torch.rand(n, dofs, generator=g, dtype=torch.float64)
    eta[:, :dim] *= torch.tensor(area, dtype=torch.float64)
    eta[:, dim:] = (eta[:, dim:] - 0.5) * (torch.tensor([1.0, 6.0] if dim == 3 else [6.0], dtype=torch.float64))
    nu = (torch.rand(n, dofs, generator=g, dtype=torch.float64) - 0.5) * 2.0
    tau = (torch.rand(n, (dofs + 1) // 2, generator=g, dtype=torch.float64) * 2 - 1) * 10.0
    uniform = torch.tensor([0.6, -0.8, 0.1][:dim], dtype=torch.float64).expand(n, dim)
    rate, gamma = torch.full((n,), 0.04, dtype=torch.float64), torch.full((n,), 50.0, dtype=torch.float64)

    def spatial(x, y):
        return field_current(x, y, field, rate, gamma, 10.0, area[:2])

    def current_at(pose):
        if field is None:
            return uniform
        vx, vy = spatial(pose[:, 0], pose[:, 1])
        return uniform + torch.stack((vx, vy) + ((torch.zeros_like(vx),) if dim == 3 else ()), dim=-1)

    cfg = IntegrationConfig(control_period=period, physics_dt=0.1)
    eta_after, nu_after = integrate(
        eta, nu, tau, TABLE2, cfg, apply_bounds=False, current=uniform, current_field=None if field is None else spatial
    )
    still, nu_still = integrate(eta, nu, tau, TABLE2, cfg, apply_bounds=False)
    assert torch.equal(eta_after[:, dim:], still[:, dim:]) and torch.equal(nu_after, nu_still)  # attitude, nu_r
    # the drift (what the current adds to the position), against the reference's
    eta_ref, nu_ref = _stagewise_reference(eta, nu, tau, current_at, period, 100)
    still_ref, nu_still_ref = _stagewise_reference(eta, nu, tau, lambda pose: torch.zeros_like(uniform), period, 100)
    assert torch.equal(nu_ref, nu_still_ref)  # in the full equations too, the current does not enter nu_r
    drift, drift_ref = eta_after[:, :dim] - still[:, :dim], eta_ref[:, :dim] - still_ref[:, :dim]
    error = float((drift - drift_ref).norm(dim=-1).max())
    if field is None:
        torch.testing.assert_close(drift, period * uniform, rtol=0, atol=1e-12)  # exact
        assert error < 1e-9
    else:
        assert 1e-9 < error < 2e-3, error  # Heun's rule: small (5e-4 to 1.0e-3 m measured), not exact


def test_holding_position_over_ground_the_drag_is_eq3_on_the_relative_velocity():
    """2D, a vehicle fixed over ground (nu = 0) in a current V_c: nu_r = -R(psi)^T V_c, and the
    accelerations are Eq. (3) evaluated on nu_r, computed here by hand; the pose does not move."""
    p, psi, vx, vy, tau_u, tau_r = TABLE2, 0.3, 0.4, 0.1, 7.0, -2.0
    u_r = -(math.cos(psi) * vx + math.sin(psi) * vy)
    v_r = -(-math.sin(psi) * vx + math.cos(psi) * vy)
    eta = torch.tensor([[5.0, 5.0, psi]], dtype=torch.float64)
    nu_r = torch.tensor([[u_r, v_r, 0.0]], dtype=torch.float64)
    eta_dot, nu_dot = derivatives(
        eta,
        nu_r,
        torch.tensor([[tau_u, tau_r]], dtype=torch.float64),
        p,
        current=torch.tensor([[vx, vy]], dtype=torch.float64),
    )
    torch.testing.assert_close(eta_dot, torch.zeros_like(eta_dot), rtol=0, atol=1e-12)  # fixed over ground
    expected = [
        (-_f(u_r, p.f_u) + tau_u) / p.m11,
        -_f(v_r, p.f_v) / p.m22,
        ((p.m11 - p.m22) * u_r * v_r + tau_r) / p.m66,
    ]
    torch.testing.assert_close(nu_dot[0], torch.tensor(expected, dtype=torch.float64), rtol=1e-12, atol=1e-12)


@pytest.mark.parametrize("dim", [2, 3])
def test_the_force_is_the_d_of_eq3(dim):
    n = 5 if dim == 3 else 3
    g = torch.Generator().manual_seed(0)
    eta = torch.rand(4, n, generator=g, dtype=torch.float64)
    nu = torch.rand(4, n, generator=g, dtype=torch.float64) - 0.5
    tau = torch.rand(4, (n + 1) // 2, generator=g, dtype=torch.float64)
    d = torch.rand(4, n, generator=g, dtype=torch.float64) * 10
    _, without = derivatives(eta, nu, tau)
    _, with_d = derivatives(eta, nu, tau, force=d)
    masses = torch.tensor([25.0, 17.5, 30.0, 22.5, 15.0] if dim == 3 else [25.0, 17.5, 15.0], dtype=torch.float64)
    torch.testing.assert_close(with_d - without, d / masses, rtol=1e-12, atol=1e-12)


def test_shear_and_vortex_fields():
    area = (50.0, 50.0)
    x = torch.tensor([25.0, 25.0, 35.0, 25.0])
    y = torch.tensor([25.0, 35.0, 25.0, 25.0 + 1e-9])
    rate = torch.full((4,), 0.02)
    vx, vy = field_current(x, y, CurrentField.shear, rate, rate, 10.0, area)
    torch.testing.assert_close(vx, torch.tensor([0.0, 0.2, 0.0, 2e-11]))
    assert torch.equal(vy, torch.zeros(4))
    gamma = torch.full((4,), 50.0)
    vx, vy = field_current(x, y, CurrentField.vortex, rate, gamma, 10.0, area)
    speed_at_10m = 50.0 / (2 * math.pi * 10.0) * (1 - math.exp(-1.0))
    torch.testing.assert_close(vx[1], torch.tensor(-speed_at_10m))  # north of the centre: flows west
    torch.testing.assert_close(vy[2], torch.tensor(speed_at_10m))  # east of the centre: flows north
    assert float(vx[0]) == 0.0 and float(vy[0]) == 0.0 and torch.isfinite(vx).all()


def test_current_moves_the_vehicle_inside_the_env():
    """The env: a vehicle given zero action drifts 4 x 0.5 s x 0.5 m/s = 1 m downstream of the current."""
    env = make_env("static2d", 64, seed=1, disturbance={"current": {"velocity": [0.5, 0.0]}})
    env.reset()
    start = env.eta[:, :2].clone()
    for _ in range(4):
        env.step(torch.zeros(64, 2))
    running = env.step_count == 4  # vehicles still in their first episode
    drift = env.eta[running, :2] - start[running]
    torch.testing.assert_close(drift, torch.tensor([1.0, 0.0]).expand_as(drift), rtol=0, atol=1e-4)


def test_a_shear_current_moves_each_vehicle_at_the_speed_of_its_own_depth_of_the_field():
    """static2d, zero action, V_x = rate (y - y_max / 2): one step of 0.5 s moves x by 0.5 V_x(y)
    (y does not change, so the field is the same at every RK4 stage)."""
    env = make_env("static2d", 64, seed=7, disturbance={"current": {"field": "shear", "shear_rate": [0.04, 0.04]}})
    env.reset()
    start = env.eta[:, :2].clone()
    env.step(torch.zeros(64, 2))
    running = env.step_count == 1
    expected_dx = 0.5 * 0.04 * (start[running, 1] - 25.0)
    torch.testing.assert_close(env.eta[running, 0] - start[running, 0], expected_dx, rtol=0, atol=1e-4)
    torch.testing.assert_close(env.eta[running, 1], start[running, 1], rtol=0, atol=1e-5)


def test_per_episode_current_draws_lie_in_their_ranges_and_spread_over_them():
    env = make_env("static2d", 4000, seed=2, disturbance={"current": {"speed": [0.2, 0.8], "direction": [0.0, 1.0]}})
    env.reset()
    speed, direction = env.conditions.current_speed, env.conditions.current_direction
    assert float(speed.min()) >= 0.2 - 1e-6 and float(speed.max()) <= 0.8 + 1e-6
    assert float(direction.min()) >= -1e-6 and float(direction.max()) <= 1.0 + 1e-6
    assert abs(float(speed.mean()) - 0.5) < 0.01 and abs(float(speed.std()) - 0.6 / math.sqrt(12)) < 0.01


def test_gauss_markov_current_and_force_noise_have_their_stationary_statistics():
    n = 8000
    env = make_env(
        "static2d",
        n,
        seed=3,
        max_steps=500,
        disturbance={
            "current": {"speed": [0.5, 0.5], "gauss_markov_time": 5.0, "speed_std": 0.1, "direction_std": 0.2},
            "force": {"noise_std": [2.0, 1.0, 0.5], "noise_time": 2.0},
        },
    )
    env.reset()
    for _ in range(10):
        env.step(torch.zeros(n, 2))
    c = env.conditions
    for value, std in ((c.current_speed_dev, 0.1), (c.current_direction_dev, 0.2)):
        assert abs(float(value.mean())) < 4 * std / math.sqrt(n)
        assert abs(float(value.std()) - std) < 0.05 * std
    for j, std in enumerate((2.0, 1.0, 0.5)):
        assert abs(float(c.force_noise[:, j].mean())) < 4 * std / math.sqrt(n)
        assert abs(float(c.force_noise[:, j].std()) - std) < 0.05 * std
    # the process is correlated in time: one step of 0.5 s at T = 5 s keeps most of the deviation
    before = c.current_speed_dev.clone()
    env.step(torch.zeros(n, 2))
    correlation = torch.corrcoef(torch.stack((before, env.conditions.current_speed_dev)))[0, 1]
    assert abs(float(correlation) - math.exp(-0.5 / 5.0)) < 0.03


def test_disturbance_force_is_bounded_by_amplitude_and_three_sigma():
    env = make_env(
        "dynamic3d",
        2000,
        seed=4,
        disturbance={
            "force": {"amplitude": [5.0, 4.0, 3.0, 2.0, 1.0], "amplitude_scale": [0.5, 1.0], "noise_std": [1.0] * 5},
        },
    )
    env.reset()
    for step in range(1, 6):
        env.step_count.fill_(step)
        _, _, force = env.disturbances.water(
            env.step_count, env.disturbances.step_normals(env.episode, env.step_count, env.episode_state.moving_slots)
        )
        bound = torch.tensor([5.0, 4.0, 3.0, 2.0, 1.0]) + 3.0
        assert bool((force.abs() <= bound + 1e-5).all())
    assert float(force.abs().max()) > 1.0  # not all zero


def _applied(env, actions):
    """Run ``actions`` (T, N, A); return the force the actuators delivered each step (T, N, A)."""
    env.reset()
    return torch.stack([env.step(a)[4]["tau"] for a in actions])


def test_delay_shifts_the_actions_by_exactly_k_steps_also_across_an_auto_reset():
    k, n, max_steps = 2, 3, 5
    env = make_env("static2d", n, seed=5, max_steps=max_steps, disturbance={"actuator": {"delay_steps": [k, k]}})
    actions = 2 * torch.rand(12, n, 2, generator=torch.Generator().manual_seed(1)) - 1
    env.reset()
    tau_max = torch.tensor([100.0, 100.0])
    for t, a in enumerate(actions):
        step_before = env.step_count.clone()
        episode_before = env.episode.clone()
        applied = env.step(a)[4]["tau"]  # what acted in this step (the conditions are redrawn at a reset)
        for i in range(n):
            t_in_episode = int(step_before[i])  # 0-based step index within the episode
            if t_in_episode < k:
                expected = torch.zeros(2)  # the delay line starts each episode at rest
            else:
                expected = actions[t - k, i] * tau_max
            torch.testing.assert_close(applied[i], expected, msg=f"step {t}, vehicle {i}")
        assert bool((env.episode >= episode_before).all())
    assert int(env.episode.min()) >= 1, "the rollout must cross an auto-reset"


def test_stuck_weakened_lower_tau_max_and_lag_do_what_they_say():
    actions = torch.full((6, 4, 2), 0.8)
    stuck = _applied(
        make_env("static2d", 4, disturbance={"actuator": {"stuck_input": 1, "stuck_value": -0.5}}), actions
    )
    assert torch.equal(stuck[..., 1], torch.full((6, 4), -50.0))
    torch.testing.assert_close(stuck[..., 0], torch.full((6, 4), 80.0))
    weak = _applied(
        make_env("static2d", 4, disturbance={"actuator": {"effectiveness": [0.5, 1.0], "tau_max_scale": [0.8, 0.8]}}),
        actions,
    )
    torch.testing.assert_close(weak[..., 0], torch.full((6, 4), 0.8 * 0.5 * 0.8 * 100.0))
    torch.testing.assert_close(weak[..., 1], torch.full((6, 4), 0.8 * 0.8 * 100.0))
    one_weak = make_env("static2d", 400, disturbance={"actuator": {"weak_input": [0.3, 0.3]}})
    one_weak.reset()
    factors = one_weak.conditions.effectiveness
    assert torch.equal((factors < 1).sum(dim=1), torch.ones(400, dtype=torch.int64))  # exactly one input per vehicle
    assert 0.35 < float((factors[:, 0] < 1).float().mean()) < 0.65  # either input, about equally often
    lag = _applied(make_env("static2d", 4, disturbance={"actuator": {"lag_time": [1.0, 1.0]}}), actions)
    steps = torch.arange(1, 7, dtype=torch.float32)
    torch.testing.assert_close(lag[:, 0, 0], 80.0 * (1 - torch.exp(-0.5 * steps / 1.0)))


def test_turning_obstacles_keep_their_speed_and_turn_with_the_set_spread():
    n, sigma = 3000, 0.4
    env = make_env(
        "dynamic2d",
        n,
        seed=6,
        disturbance={"obstacles": {"turn_rate_std": sigma}},
        layout={"num_static": 0, "num_moving": 1},
        max_obstacles=1,
    )
    env.reset()
    velocity = env.scene.obstacle_velocity[:, 0].clone()
    center, radius = env.scene.obstacle_center[:, 0].clone(), env.scene.obstacle_radius[:, 0]
    env.step(torch.zeros(n, 2))
    after = env.scene.obstacle_velocity[:, 0]
    kept = env.step_count == 1  # no reset in this step
    # No reflection: the obstacle is farther from every wall than it can move in a step (1 m/s * 0.5 s).
    # (Selecting by unchanged velocity signs instead would drop turns across an axis: a bias.)
    clear = ((center - radius[:, None] > 1.0) & (center + radius[:, None] < 49.0)).all(dim=1)
    keep = kept & clear
    torch.testing.assert_close(after[keep].norm(dim=1), velocity[keep].norm(dim=1))
    angle = torch.atan2(after[keep, 1], after[keep, 0]) - torch.atan2(velocity[keep, 1], velocity[keep, 0])
    angle = torch.remainder(angle + math.pi, 2 * math.pi) - math.pi
    assert abs(float(angle.std()) - sigma * math.sqrt(0.5)) < 0.03


def test_step_normals_of_some_pairs_are_those_columns_of_the_full_draw():
    """The step only draws the pairs of columns it needs (e.g. not the static slots' turning
    columns): each column's normal must be the one a draw of every pair gives, bit for bit."""
    from etsac.sim import rng
    from etsac.sim.disturbances.episode_draws import step_normals

    keys = rng.stream_keys(torch.arange(64))
    episode, step = torch.arange(64) % 5, torch.arange(64) % 7 + 1
    full = step_normals(keys, episode, step, tuple(range(8)))  # columns 0-15
    some = step_normals(keys, episode, step, (0, 3, 6))  # columns 0, 1, 6, 7, 12, 13
    assert full.shape == (64, 16) and some.shape == (64, 6)
    assert torch.equal(some, full[:, [0, 1, 6, 7, 12, 13]])
    assert some[:, 2].is_contiguous()  # column by column
    assert abs(float(full.mean())) < 0.2 and abs(float(full.std()) - 1.0) < 0.1


def test_compiled_advance_stores_long_chains_only_where_obstacles_turn():
    from etsac.sim.environment import TURNING_COMPILE_OPTIONS, compile_options

    turning = {"obstacles": {"turn_rate_std": 0.1}}
    assert compile_options(scenario_config("dynamic3d", disturbance=turning)) == TURNING_COMPILE_OPTIONS
    assert compile_options(scenario_config("dynamic3d")) == {}
    assert compile_options(scenario_config("static2d", disturbance=turning)) == {}  # nothing moves


def test_turning_normals_are_drawn_for_the_moving_slots_only():
    env = make_env("dynamic3d", 8, seed=2, disturbance={"obstacles": {"turn_rate_std": 0.2}})
    env.reset()
    slots = tuple(env.episode_state.moving_slots)
    assert slots and min(slots) > 0  # the moving obstacles follow the static ones
    normals = env.disturbances.step_normals(env.episode, env.step_count + 1, slots)
    assert normals["turn"].shape == (8, len(slots))
    from etsac.sim.disturbances.episode_draws import TURN_COLUMNS, step_normals

    every = step_normals(
        env.disturbances.disturbance_keys,
        env.episode,
        env.step_count + 1,
        tuple(range((TURN_COLUMNS + max(slots)) // 2 + 1)),
    )
    assert torch.equal(normals["turn"], every[:, [TURN_COLUMNS + k for k in slots]])


@pytest.mark.parametrize("scenario", ["dynamic2d", "static3d"])
def test_with_every_disturbance_on_a_batch_equals_single_vehicle_runs(scenario):
    dim = 3 if scenario.endswith("3d") else 2
    disturbance = {
        "current": {
            "speed": [0.1, 0.6],
            "gauss_markov_time": 10.0,
            "speed_std": 0.05,
            "direction_std": 0.1,
            "field": "vortex",
            "vortex_circulation": [10.0, 40.0],
        },
        "force": {"amplitude": [3.0] * (5 if dim == 3 else 3), "noise_std": [0.5] * (5 if dim == 3 else 3)},
        "actuator": {
            "delay_steps": [0, 2],
            "weak_input": [0.3, 1.0],
            "stuck_probability": 0.3,
            "lag_time": [0.0, 0.5],
            "tau_max_scale": [0.7, 1.0],
        },
        "obstacles": {"turn_rate_std": 0.2},
    }
    n, seed = 6, 21
    batch = make_env(scenario, n, seed=seed, max_steps=10, disturbance=disturbance)
    actions = 2 * torch.rand(25, n, batch.action_dim, generator=torch.Generator().manual_seed(8)) - 1
    assert_batch_equals_singles(_rollout(batch, actions), batch.cfg, seed, actions)


def test_a_disturbed_env_resumes_mid_episode_exactly():
    disturbance = {
        "current": {"speed": [0.3, 0.6], "gauss_markov_time": 10.0, "speed_std": 0.05},
        "force": {"noise_std": [0.5, 0.5, 0.2]},
        "actuator": {"delay_steps": [1, 2], "lag_time": [0.2, 0.4]},
        "obstacles": {"turn_rate_std": 0.2},
    }
    actions = 2 * torch.rand(16, 4, 2, generator=torch.Generator().manual_seed(2)) - 1
    first = make_env("dynamic2d", 4, seed=9, max_steps=12, disturbance=disturbance)
    first.reset()
    for a in actions[:7]:
        first.step(a)
    saved = first.state_dict()
    second = make_env("dynamic2d", 4, seed=9, max_steps=12, disturbance=disturbance)
    second.reset()
    second.load_state_dict(saved)
    for a in actions[7:]:
        s1, r1, *_ = first.step(a)
        s2, r2, *_ = second.step(a)
        assert torch.equal(s1, s2) and torch.equal(r1, r2)


@pytest.mark.parametrize(
    ("override", "message"),
    [
        ({"actuator": {"effectiveness": [1.2, 1.0]}}, "disturbance.actuator.effectiveness must lie in [0, 1]"),
        ({"actuator": {"delay_steps": [2, 1]}}, "disturbance.actuator.delay_steps must be [low, high]"),
        ({"actuator": {"delay_steps": [0, 1.5]}}, "delay_steps"),
        ({"actuator": {"stuck_input": 2}}, "disturbance.actuator.stuck_input must be -1 (none) or an input index 0..1"),
        ({"force": {"noise_std": [-1.0, 0.0, 0.0]}}, "disturbance.force.noise_std must be non-negative"),
        ({"force": {"amplitude": [1.0, 1.0]}}, "disturbance.force.amplitude must have 3 entries"),
        ({"current": {"velocity": [0.5, 0.0, 0.0]}}, "disturbance.current.velocity must have 2 entries"),
        ({"current": {"speed_std": -0.1}}, "disturbance.current.speed_std must be non-negative"),
        ({"current": {"field": "whirlpool"}}, "current.field"),
        (
            {"current": {"speed": [0.0, 0.0], "gauss_markov_time": 30.0, "speed_std": 0.1}},
            "disturbance.current.gauss_markov_time and current.speed_std act only on the horizontal uniform current",
        ),
        (
            {"current": {"direction_std": 0.2, "field": "vortex", "vortex_circulation": [10.0, 10.0]}},
            "disturbance.current.direction_std acts only on the horizontal uniform current",
        ),
        (
            {"actuator": {"tau_max_scale": [0.0, 1.0]}},
            "disturbance.actuator.tau_max_scale must be [low, high] with 0 < low",
        ),
    ],
)
def test_bad_disturbance_values_are_refused_naming_the_field(override, message):
    with pytest.raises(
        ValueError, match=message.replace("[", r"\[").replace("(", r"\(").replace(")", r"\)").replace(".", r"\.")
    ):
        scenario_config("static2d", disturbance=override)


def test_a_varying_current_needs_a_horizontal_uniform_current():
    # a vertical current alone (3D) has nothing for the Gauss-Markov speed and direction to vary
    with pytest.raises(ValueError, match=r"set current\.gauss_markov_time and current\.speed_std to 0\."):
        scenario_config(
            "static3d",
            disturbance={"current": {"velocity": [0.0, 0.0, 0.3], "gauss_markov_time": 5.0, "speed_std": 0.1}},
        )
    # a horizontal velocity or a speed that can be drawn above 0 is enough
    for current in (
        {"velocity": [0.0, 0.2], "gauss_markov_time": 5.0, "speed_std": 0.1},
        {"speed": [0.0, 0.5], "gauss_markov_time": 5.0, "direction_std": 0.1},
    ):
        assert scenario_config("static2d", disturbance={"current": current}).disturbance.current_varies
