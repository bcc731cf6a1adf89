"""Eq. (1)-(3) with Table 2: ``etsac.sim.derivatives`` against values worked out by hand.

Every expected number below is typed from the paper: T(theta, psi) of Eq. (2), the dynamics of
Eq. (3) with d = 0, and Table 2 (m11..m66 = 25, 17.5, 30, 22.5, 15; the damping polynomials;
rho g nabla GM_L = 9.7). Nothing here calls etsac to get an expected value.
"""

from __future__ import annotations

import dataclasses
import math

import pytest
import torch

from etsac.sim import TABLE2, VehicleParams, derivatives

M11, M22, M33, M55, M66 = 25.0, 17.5, 30.0, 22.5, 15.0
BUOYANCY = 9.7


def f_u(u):
    return 0.31 * u + 0.11 * u * abs(u) + 0.08 * u**3  # noqa: E704  Table 2


def f_v(v):
    return 20.23 * v + 15.56 * v * abs(v) + 12.17 * v**3  # noqa: E704


def f_w(w):
    return 10.51 * w + 9.29 * w * abs(w) + 7.16 * w**3  # noqa: E704


def f_q(q):
    return 11.13 * q + 10.69 * q * abs(q) + 9.48 * q**3  # noqa: E704


def f_r(r):
    return 3.11 * r + 2.31 * r * abs(r) + 0.91 * r**3  # noqa: E704


def _eval(eta, nu, tau, params=None):
    t = lambda v: torch.tensor([v], dtype=torch.float64)  # noqa: E731
    eta_dot, nu_dot = derivatives(t(eta), t(nu), t(tau), params)
    return eta_dot[0].tolist(), nu_dot[0].tolist()


def _close(actual, expected, tol=1e-12):
    assert len(actual) == len(expected)
    for j, (a, e) in enumerate(zip(actual, expected)):
        assert a == pytest.approx(e, abs=tol, rel=tol), f"component {j}: {a} != {e}"


def test_table2_values_are_the_papers():
    p = VehicleParams()
    assert (p.m11, p.m22, p.m33, p.m55, p.m66) == (25.0, 17.5, 30.0, 22.5, 15.0)
    assert p.f_u == (0.31, 0.11, 0.08) and p.f_v == (20.23, 15.56, 12.17)
    assert p.f_w == (10.51, 9.29, 7.16) and p.f_q == (11.13, 10.69, 9.48) and p.f_r == (3.11, 2.31, 0.91)
    assert p.rho_g_nabla_gml == 9.7 and p.tau_max == (100.0, 100.0, 100.0)
    assert (p.v_max, p.q_max, p.r_max) == (3.0, 0.3, 1.0)
    assert TABLE2 == p


def test_3d_surge_only_at_rest_heading():
    # theta = psi = 0, u = 1: x_dot = u; only surge damping f_u(1) = 0.31 + 0.11 + 0.08 = 0.5 acts.
    eta_dot, nu_dot = _eval([1.0, 2.0, 3.0, 0.0, 0.0], [1.0, 0.0, 0.0, 0.0, 0.0], [0.0, 0.0, 0.0])
    _close(eta_dot, [1.0, 0.0, 0.0, 0.0, 0.0])
    _close(nu_dot, [-0.5 / 25.0, 0.0, 0.0, 0.0, 0.0])


def test_3d_heading_north_with_sway_and_yaw_rate():
    # psi = pi/2, theta = 0, nu = [2, 1, 0, 0, 0.5], tau = 0.
    eta_dot, nu_dot = _eval([0.0, 0.0, 0.0, 0.0, math.pi / 2], [2.0, 1.0, 0.0, 0.0, 0.5], [0.0, 0.0, 0.0])
    # x_dot = cos0 cos90 * 2 - sin90 * 1 = -1; y_dot = cos0 sin90 * 2 + cos90 * 1 = 2; psi_dot = 0.5
    _close(eta_dot, [-1.0, 2.0, 0.0, 0.0, 0.5], tol=1e-12)
    # m11 u_dot = m22 v r - f_u(2) = 17.5 * 0.5 - (0.62 + 0.44 + 0.64) = 8.75 - 1.70
    # m22 v_dot = -m11 u r - f_v(1) = -25 - 47.96
    # m66 r_dot = (m11 - m22) u v - f_r(0.5) = 15 - (1.555 + 0.5775 + 0.11375)
    _close(nu_dot, [7.05 / 25.0, -72.96 / 17.5, 0.0, 0.0, (15.0 - 2.24625) / 15.0], tol=1e-12)


def test_3d_pitched_vehicle_buoyancy_and_yaw_coupling():
    # theta = pi/3: psi_dot = r / cos(theta) = 2 r; buoyancy torque -9.7 sin(theta); tau_u acts alone.
    eta_dot, nu_dot = _eval([0.0, 0.0, 0.0, math.pi / 3, 0.0], [0.0, 0.0, 0.0, 0.0, 0.4], [50.0, 0.0, 0.0])
    _close(eta_dot, [0.0, 0.0, 0.0, 0.0, 0.8], tol=1e-12)
    r_dot = -f_r(0.4) / M66
    _close(nu_dot, [50.0 / 25.0, 0.0, 0.0, -9.7 * math.sqrt(3) / 2 / 22.5, r_dot], tol=1e-12)


def test_3d_general_point_term_by_term():
    x, y, z, theta, psi = 10.0, 20.0, 5.0, 0.2, 1.0
    u, v, w, q, r = 1.5, -0.4, 0.3, 0.1, -0.5
    tau_u, tau_q, tau_r = 60.0, -20.0, 35.0
    ct, st, cp, sp = math.cos(theta), math.sin(theta), math.cos(psi), math.sin(psi)
    expected_eta_dot = [
        ct * cp * u - sp * v + st * cp * w,  # Eq. (1)-(2), row 1 of T
        ct * sp * u + cp * v + st * sp * w,  # row 2
        -st * u + ct * w,  # row 3
        q,  # row 4
        r / ct,  # row 5
    ]
    expected_nu_dot = [
        (M22 * v * r - M33 * w * q - f_u(u) + tau_u) / M11,  # Eq. (3), d = 0
        (-M11 * u * r - f_v(v)) / M22,
        (M11 * u * q - f_w(w)) / M33,
        ((M33 - M11) * u * w - f_q(q) - BUOYANCY * st + tau_q) / M55,
        ((M11 - M22) * u * v - f_r(r) + tau_r) / M66,
    ]
    eta_dot, nu_dot = _eval([x, y, z, theta, psi], [u, v, w, q, r], [tau_u, tau_q, tau_r])
    _close(eta_dot, expected_eta_dot)
    _close(nu_dot, expected_nu_dot)


def test_2d_heading_north_by_numbers():
    # eta = [5, 5, pi/2], nu = [2, 1, 0.5], tau = [10, -5]
    eta_dot, nu_dot = _eval([5.0, 5.0, math.pi / 2], [2.0, 1.0, 0.5], [10.0, -5.0])
    _close(eta_dot, [-1.0, 2.0, 0.5], tol=1e-12)
    # u_dot = (8.75 - 1.70 + 10) / 25; v_dot = (-25 - 47.96) / 17.5; r_dot = (15 - 2.24625 - 5) / 15
    _close(nu_dot, [17.05 / 25.0, -72.96 / 17.5, 7.75375 / 15.0], tol=1e-12)


def test_2d_general_point_term_by_term():
    psi, u, v, r, tau_u, tau_r = -2.3, 0.7, 0.25, -0.8, -40.0, 90.0
    cp, sp = math.cos(psi), math.sin(psi)
    eta_dot, nu_dot = _eval([30.0, 12.0, psi], [u, v, r], [tau_u, tau_r])
    _close(eta_dot, [cp * u - sp * v, sp * u + cp * v, r])
    _close(
        nu_dot,
        [
            (M22 * v * r - f_u(u) + tau_u) / M11,
            (-M11 * u * r - f_v(v)) / M22,
            ((M11 - M22) * u * v - f_r(r) + tau_r) / M66,
        ],
    )


@pytest.mark.parametrize("dim", [2, 3])
def test_params_none_is_table2_and_params_are_used(dim, rng):
    n, w = 6, (5 if dim == 3 else 3)
    eta = torch.randn(n, w, generator=rng, dtype=torch.float64)
    nu = torch.randn(n, w, generator=rng, dtype=torch.float64)
    tau = 100 * torch.randn(n, (w + 1) // 2, generator=rng, dtype=torch.float64)
    default = derivatives(eta, nu, tau)
    for p in (None, TABLE2, VehicleParams()):
        got = derivatives(eta, nu, tau, p)
        assert torch.equal(got[0], default[0]) and torch.equal(got[1], default[1])
    heavier = dataclasses.replace(TABLE2, m11=50.0)
    assert not torch.allclose(derivatives(eta, nu, tau, heavier)[1], default[1])


@pytest.mark.parametrize("widths", [(5, 5, 3), (3, 3, 2)])
@pytest.mark.parametrize("dtype", [torch.float32, torch.float64])
def test_shapes_and_dtypes(widths, dtype, rng):
    n = 7
    eta, nu, tau = (torch.randn(n, k, generator=rng).to(dtype) for k in widths)
    eta_dot, nu_dot = derivatives(eta, nu, tau)
    assert eta_dot.shape == (n, widths[0]) and nu_dot.shape == (n, widths[1])
    assert eta_dot.dtype == dtype and nu_dot.dtype == dtype
    assert torch.isfinite(eta_dot).all() and torch.isfinite(nu_dot).all()


@pytest.mark.parametrize("widths", [(4, 4, 2), (5, 3, 3), (5, 5, 2), (3, 3, 3), (3, 5, 2), (5, 5, 5)])
def test_wrong_widths_raise(widths):
    eta, nu, tau = (torch.zeros(2, k) for k in widths)
    with pytest.raises(ValueError, match=r"widths \(5, 5, 3\) in 3D or \(3, 3, 2\) in 2D"):
        derivatives(eta, nu, tau)


def test_2d_equals_3d_with_vertical_motion_held_at_zero(rng):
    n = 16
    x, y = (
        50 * torch.rand(n, generator=rng, dtype=torch.float64),
        50 * torch.rand(n, generator=rng, dtype=torch.float64),
    )
    psi = (2 * torch.rand(n, generator=rng, dtype=torch.float64) - 1) * math.pi
    u, v, r = (torch.randn(n, generator=rng, dtype=torch.float64) for _ in range(3))
    tau_u, tau_r = (100 * torch.randn(n, generator=rng, dtype=torch.float64) for _ in range(2))
    zero = torch.zeros(n, dtype=torch.float64)
    d2_eta, d2_nu = derivatives(torch.stack((x, y, psi), 1), torch.stack((u, v, r), 1), torch.stack((tau_u, tau_r), 1))
    d3_eta, d3_nu = derivatives(
        torch.stack((x, y, zero, zero, psi), 1),
        torch.stack((u, v, zero, zero, r), 1),
        torch.stack((tau_u, zero, tau_r), 1),
    )
    torch.testing.assert_close(d2_eta, d3_eta[:, [0, 1, 4]], rtol=0, atol=1e-12)
    torch.testing.assert_close(d2_nu, d3_nu[:, [0, 1, 4]], rtol=0, atol=1e-12)
    # the vertical components stay at rest: z_dot = theta_dot = w_dot = q_dot = 0
    assert torch.equal(d3_eta[:, 2:4], torch.zeros(n, 2, dtype=torch.float64))
    assert torch.equal(d3_nu[:, 2:4], torch.zeros(n, 2, dtype=torch.float64))
