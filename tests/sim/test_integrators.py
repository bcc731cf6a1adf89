"""Time integration of Eq. (1)-(3): accuracy of the default scheme, Euler, and the limits.

Accuracy measure (stated once, used below): the largest distance between the integrated position
and a fine-step float64 RK4 reference over the run, divided by the reference's path length
(distance travelled) over the run. Both integrate the bare equations
(``integrate(..., apply_bounds=False)``) under the same piecewise-constant actions, each held for
one control period.
"""

from __future__ import annotations

import dataclasses
import functools
import math

import pytest
import torch

from etsac.sim import TABLE2, make_env, scenario_config
from etsac.sim.config.scenario import IntegrationConfig, Integrator, ScenarioConfig
from etsac.sim.physics.integrators import integrate, velocity_limits

DURATION = 10.0  # s
REFERENCE_DT = 0.01  # s


def _actions(dim: int, periods: int, n: int, generator) -> torch.Tensor:
    """Random actions in [-1, 1], (periods, n, action_dim) float64; tau_q kept small (|a| <= 0.05)
    so that the pitch stays far from pi/2 without the pitch bound (the bare equations)."""
    a = 2 * torch.rand(periods, n, 3 if dim == 3 else 2, generator=generator, dtype=torch.float64) - 1
    if dim == 3:
        a[..., 1] *= 0.05
    return a


def _trajectory(dim, actions, cfg: IntegrationConfig, dtype):
    """Positions (periods + 1, n, dim) and the largest |theta| over the bare-equation run."""
    n = actions.shape[1]
    width = 5 if dim == 3 else 3
    eta = torch.zeros(n, width, dtype=dtype)
    eta[:, :dim] = 25.0
    eta[:, -1] = torch.linspace(-3.0, 3.0, n, dtype=dtype)  # various headings
    nu = torch.zeros(n, width, dtype=dtype)
    tau_max = torch.tensor((100.0, 100.0, 100.0) if dim == 3 else (100.0, 100.0), dtype=dtype)
    positions, pitch = [eta[:, :dim].clone()], 0.0
    for a in actions:
        eta, nu = integrate(eta, nu, a.to(dtype) * tau_max, TABLE2, cfg, apply_bounds=False)
        positions.append(eta[:, :dim].clone())
        if dim == 3:
            pitch = max(pitch, float(eta[:, 3].abs().max()))
    return torch.stack(positions).double(), pitch


@functools.cache
def _reference(dim: int, seed: int, n: int = 4):
    """Random actions and the fine-step float64 RK4 reference positions (computed once per dim)."""
    default = ScenarioConfig().integration
    periods = int(round(DURATION / default.control_period))
    actions = _actions(dim, periods, n, torch.Generator().manual_seed(seed))
    fine = IntegrationConfig(method=Integrator.rk4, physics_dt=REFERENCE_DT, control_period=default.control_period)
    reference, pitch = _trajectory(dim, actions, fine, torch.float64)
    return actions, reference, pitch


def _relative_error(dim, method, dtype, seed=11):
    actions, reference, pitch = _reference(dim, seed)
    assert pitch < 1.0, "test set-up: the pitch must stay well inside (-pi/2, pi/2)"
    path = (reference[1:] - reference[:-1]).norm(dim=-1).sum(dim=0)  # (n,) distance travelled
    assert bool((path > 3.0).all()), "test set-up: every vehicle must travel a few metres"
    cfg = dataclasses.replace(ScenarioConfig().integration, method=method)
    out, _ = _trajectory(dim, actions, cfg, dtype)
    return ((out - reference).norm(dim=-1).max(dim=0).values / path).max().item()


@pytest.mark.parametrize("dim", [2, 3])
@pytest.mark.parametrize("dtype", [torch.float32, torch.float64])
def test_default_scheme_matches_fine_rk4_reference(dim, dtype):
    default = ScenarioConfig().integration
    assert default.method == Integrator.rk4
    error = _relative_error(dim, default.method, dtype)
    assert error < 1e-3, f"relative position error {error:.2e} of the default integration"


@pytest.mark.parametrize("dim", [2, 3])
def test_euler_is_available_and_less_accurate(dim):
    rk4 = _relative_error(dim, Integrator.rk4, torch.float64)
    euler = _relative_error(dim, Integrator.euler, torch.float64)
    assert euler > 10 * rk4, (euler, rk4)


def test_euler_selectable_from_the_scenario():
    cfg = scenario_config("static2d", integration={"method": "euler"})
    assert cfg.integration.method == Integrator.euler
    envs = [
        make_env("static2d", 2, seed=3, dtype=torch.float64, integration={"method": m, "control_period": 0.2})
        for m in ("rk4", "euler")
    ]  # two steps of 0.2 s: Euler stays within 0.2 m of RK4
    for env in envs:
        env.reset()
        env.step(torch.full((2, 2), 0.8, dtype=torch.float64))
        env.step(torch.full((2, 2), 0.8, dtype=torch.float64))
    assert not torch.allclose(envs[0].eta, envs[1].eta, atol=1e-9, rtol=0)
    torch.testing.assert_close(envs[0].eta, envs[1].eta, atol=0.2, rtol=0)  # same maths, cruder scheme


def test_substeps_follow_control_period_and_physics_dt():
    assert IntegrationConfig(physics_dt=0.1, control_period=0.2).substeps() == 2
    assert IntegrationConfig(physics_dt=0.05, control_period=0.2).substeps() == 4
    # one control period of Euler with dt = control period equals one explicit Euler step by hand:
    cfg = IntegrationConfig(method=Integrator.euler, physics_dt=0.2, control_period=0.2)
    eta = torch.tensor([[10.0, 10.0, 0.0]], dtype=torch.float64)
    nu = torch.tensor([[1.0, 0.0, 0.0]], dtype=torch.float64)
    eta1, nu1 = integrate(eta, nu, torch.tensor([[50.0, 0.0]], dtype=torch.float64), TABLE2, cfg, apply_bounds=False)
    # x_dot = u = 1; u_dot = (50 - f_u(1)) / 25 = (50 - 0.5) / 25
    torch.testing.assert_close(eta1, torch.tensor([[10.2, 10.0, 0.0]], dtype=torch.float64))
    torch.testing.assert_close(nu1, torch.tensor([[1.0 + 0.2 * 49.5 / 25.0, 0.0, 0.0]], dtype=torch.float64))


@pytest.mark.parametrize("dim", [2, 3])
def test_saturation_clamps_initial_excess(dim):
    cfg = ScenarioConfig().integration
    nu_max = velocity_limits(TABLE2, dim)
    bounds = torch.tensor(nu_max, dtype=torch.float64)
    if dim == 3:
        assert list(nu_max) == [3.0, 3.0, 3.0, 0.3, 1.0]
        eta = torch.tensor([[25.0, 25.0, 25.0, 0.0, 0.0]] * 2, dtype=torch.float64)
        nu = torch.tensor([[9.0, -9.0, 9.0, 2.0, -5.0], [-9.0, 9.0, -9.0, -2.0, 5.0]], dtype=torch.float64)
        tau = torch.tensor([[100.0, 100.0, -100.0], [-100.0, -100.0, 100.0]], dtype=torch.float64)
    else:
        assert list(nu_max) == [3.0, 3.0, 1.0]
        eta = torch.tensor([[25.0, 25.0, 0.0]] * 2, dtype=torch.float64)
        nu = torch.tensor([[9.0, -9.0, -5.0], [-9.0, 9.0, 5.0]], dtype=torch.float64)
        tau = torch.tensor([[100.0, -100.0], [-100.0, 100.0]], dtype=torch.float64)
    _, nu1 = integrate(eta, nu, tau, TABLE2, cfg, nu_max)
    assert bool((nu1.abs() <= bounds + 1e-12).all()), nu1


@pytest.mark.parametrize("scenario", ["static2d", "static3d"])
def test_bounds_hold_along_full_thrust_rollout(scenario):
    """Saturated full-thrust bang-bang actions: |u|,|v|,|w| <= v_max, |q| <= q_max, |r| <= r_max,
    |theta| <= pitch_max and psi in [-pi, pi) after every step."""
    cfg = scenario_config(scenario)
    dim = cfg.dim
    limits = velocity_limits(cfg.vehicle, dim)
    bounds = torch.tensor(limits, dtype=torch.float64)
    g = torch.Generator().manual_seed(5)
    n = 8
    width = 5 if dim == 3 else 3
    eta = torch.full((n, width), 25.0, dtype=torch.float64)
    eta[:, dim:] = 0.0
    nu = torch.zeros(n, width, dtype=torch.float64)
    tau_max = torch.tensor(cfg.vehicle.tau_max if dim == 3 else (100.0, 100.0), dtype=torch.float64)
    seen_max = torch.zeros(width, dtype=torch.float64)
    for t in range(150):
        a = torch.sign(2 * torch.rand(n, cfg.action_dim, generator=g, dtype=torch.float64) - 1)
        if t % 30 < 15 and dim == 3:
            a[:, 1] = 1.0  # keep pitching up for a while: drives theta to the bound
        eta, nu = integrate(eta, nu, a * tau_max, cfg.vehicle, cfg.integration, limits)
        assert bool((nu.abs() <= bounds + 1e-12).all())
        assert bool((eta[:, -1] >= -math.pi).all() and (eta[:, -1] < math.pi).all())
        if dim == 3:
            assert bool((eta[:, 3].abs() <= cfg.integration.pitch_max + 1e-12).all())
        seen_max = torch.maximum(seen_max, nu.abs().max(dim=0).values)
    # the limits are reached (the clamp is active), not merely never approached
    assert bool(seen_max[0] >= 0.99 * limits[0]), seen_max
    if dim == 3:
        assert bool(seen_max[3] >= 0.99 * limits[3]), seen_max


def test_pitch_bound_stops_pitch_rate_that_pushes_out():
    cfg = ScenarioConfig().integration
    nu_max = velocity_limits(TABLE2, 3)
    pitch_max = cfg.pitch_max
    eta = torch.tensor(
        [[25.0, 25.0, 25.0, pitch_max - 1e-3, 0.3], [25.0, 25.0, 25.0, -pitch_max + 1e-3, 0.3]], dtype=torch.float64
    )
    nu = torch.tensor([[1.0, 0.0, 0.0, 0.3, 0.5], [1.0, 0.0, 0.0, -0.3, 0.5]], dtype=torch.float64)
    tau = torch.tensor([[0.0, 100.0, 0.0], [0.0, -100.0, 0.0]], dtype=torch.float64)
    eta1, nu1 = integrate(eta, nu, tau, TABLE2, cfg, nu_max)
    assert eta1[0, 3].item() == pytest.approx(pitch_max) and eta1[1, 3].item() == pytest.approx(-pitch_max)
    assert nu1[0, 3].item() == 0.0 and nu1[1, 3].item() == 0.0
    assert torch.isfinite(eta1).all() and torch.isfinite(nu1).all()


def test_yaw_is_wrapped_into_minus_pi_pi():
    cfg = ScenarioConfig().integration
    nu_max = velocity_limits(TABLE2, 2)
    eta = torch.tensor([[25.0, 25.0, math.pi - 0.01], [25.0, 25.0, -math.pi + 0.01]], dtype=torch.float64)
    nu = torch.tensor([[0.0, 0.0, 1.0], [0.0, 0.0, -1.0]], dtype=torch.float64)
    eta1, _ = integrate(eta, nu, torch.zeros(2, 2, dtype=torch.float64), TABLE2, cfg, nu_max)
    assert eta1[0, 2].item() < 0 and eta1[1, 2].item() > 0  # crossed +-pi and wrapped
    assert bool((eta1[:, 2] >= -math.pi).all() and (eta1[:, 2] < math.pi).all())


def test_2d_trajectory_equals_3d_with_vertical_motion_held_at_zero(rng):
    cfg = ScenarioConfig().integration
    n = 6
    a2 = 2 * torch.rand(25, n, 2, generator=rng, dtype=torch.float64) - 1
    eta2 = torch.cat(
        (
            20 + 10 * torch.rand(n, 2, generator=rng, dtype=torch.float64),
            torch.linspace(-3, 3, n, dtype=torch.float64)[:, None],
        ),
        dim=1,
    )
    eta3 = torch.cat(
        (
            eta2[:, :2],
            torch.full((n, 1), 25.0, dtype=torch.float64),
            torch.zeros(n, 1, dtype=torch.float64),
            eta2[:, 2:],
        ),
        dim=1,
    )
    nu2, nu3 = torch.zeros(n, 3, dtype=torch.float64), torch.zeros(n, 5, dtype=torch.float64)
    max2, max3 = velocity_limits(TABLE2, 2), velocity_limits(TABLE2, 3)
    for a in a2:
        tau2 = 100 * a
        tau3 = torch.stack((tau2[:, 0], torch.zeros(n, dtype=torch.float64), tau2[:, 1]), dim=1)
        eta2, nu2 = integrate(eta2, nu2, tau2, TABLE2, cfg, max2)
        eta3, nu3 = integrate(eta3, nu3, tau3, TABLE2, cfg, max3)
    torch.testing.assert_close(eta2, eta3[:, [0, 1, 4]], rtol=0, atol=1e-10)
    torch.testing.assert_close(nu2, nu3[:, [0, 1, 4]], rtol=0, atol=1e-10)
    assert bool((eta3[:, 2] == 25.0).all() and (eta3[:, 3] == 0).all() and (nu3[:, 2:4] == 0).all())
