"""The AUV model of the paper's Sec. 2.1: kinematics Eq. (1)-(2) and dynamics Eq. (3).

Pure, batched torch functions. Frames: ``eta`` is the pose in the earth-fixed frame O-XYZ
(metres, radians); ``nu`` is the velocity in the body frame O'-X'Y'Z' (m/s, rad/s); ``tau`` is the
control force and torques (N, N*m), *not* normalised. Disturbances d are zero (Sec. 2.1) unless
``force`` is given; with an ocean current ``nu`` is the velocity relative to the water, nu_r, on
which Eq. (3) acts, and Eq. (1)-(2) add the current V_c (earth frame) to the motion over ground
(``etsac.sim.disturbances.current`` says why). Without either, the functions compute exactly Eq. (1)-(3).

3D (5 DOF): eta = [x, y, z, theta, psi], nu = [u, v, w, q, r], tau = [tau_u, tau_q, tau_r].
2D (Sec. 4, "remove the items related to the z-axis"): eta = [x, y, psi], nu = [u, v, r],
tau = [tau_u, tau_r]; this is the 3D model with z, theta, w and q held at 0.

Nothing here saturates: velocity and pitch limits are applied by the integrator
(``etsac.sim.physics.integrators``), outside the equations.
"""

from __future__ import annotations

import torch

from etsac.sim.config.memory_layout import stack_columns
from etsac.sim.physics.params import TABLE2, VehicleParams


def _damping(x: torch.Tensor, coeffs: tuple[float, float, float]) -> torch.Tensor:
    """f(x) = a x + b x|x| + c x^3 (Table 2), elementwise."""
    a, b, c = coeffs
    return x * (a + x.abs() * b + x * x * c)


def derivatives(
    eta: torch.Tensor,
    nu: torch.Tensor,
    tau: torch.Tensor,
    params: VehicleParams | None = None,
    current: torch.Tensor | None = None,
    force: torch.Tensor | None = None,
) -> tuple[torch.Tensor, torch.Tensor]:
    """Time derivatives of pose and body velocity, exactly Eq. (1)-(3) with d = 0 by default.

    Args:
        eta: pose, (N, 5) = [x, y, z, theta, psi] in 3D or (N, 3) = [x, y, psi] in 2D; m, rad.
        nu: body velocity, (N, 5) = [u, v, w, q, r] or (N, 3) = [u, v, r]; m/s, rad/s.
        tau: control, (N, 3) = [tau_u, tau_q, tau_r] or (N, 2) = [tau_u, tau_r]; N, N*m.
        params: vehicle constants; ``None`` means the paper's Table 2.
        current: (N, 3) [V_x, V_y, V_z] or (N, 2) ocean current at the vehicle, m/s, earth frame;
            ``nu`` is then nu_r. ``None``: still water.
        force: (N, 5) [d_u, d_v, d_w, d_q, d_r] or (N, 3) [d_u, d_v, d_r], the d of Eq. (3), N and
            N*m. ``None``: d = 0.

    Returns:
        ``(eta_dot, nu_dot)`` with the shapes of ``eta`` and ``nu`` (stored column-major, see
        ``stack_columns``).
    """
    p = TABLE2 if params is None else params
    dim = eta.shape[-1]
    if dim not in (3, 5) or nu.shape[-1] != dim or tau.shape[-1] != (dim + 1) // 2:
        raise ValueError(
            "derivatives expects eta, nu, tau of widths (5, 5, 3) in 3D or (3, 3, 2) in 2D, "
            f"got ({eta.shape[-1]}, {nu.shape[-1]}, {tau.shape[-1]})."
        )
    return derivatives_of(eta, nu, forcing(tau, force), p, current)


def forcing(tau: torch.Tensor, force: torch.Tensor | None = None) -> tuple[torch.Tensor | None, ...]:
    """The generalised forces on the right-hand side of Eq. (3), one (N,) column per degree of
    freedom: tau + d, N and N*m, ``None`` where both are 0 (the paper's v, w). Order (u, v, w, q, r)
    in 3D, (u, v, r) in 2D; ``tau`` (N, 3|2), ``force`` the d of Eq. (3) (N, 5|3) or ``None``.

    It is constant over a control period (the action and d are held), so the integrator computes it
    once per period instead of at every stage.
    """
    inputs = tau.unbind(-1)
    columns = (inputs[0], None, None, inputs[1], inputs[2]) if len(inputs) == 3 else (inputs[0], None, inputs[1])
    if force is None:
        return columns
    return tuple(d if t is None else t + d for t, d in zip(columns, force.unbind(-1)))


def _plus(x: torch.Tensor, f: torch.Tensor | None) -> torch.Tensor:
    return x if f is None else x + f


def derivatives_of(
    eta: torch.Tensor,
    nu: torch.Tensor,
    generalised: tuple,
    params: VehicleParams | None = None,
    current: torch.Tensor | None = None,
) -> tuple[torch.Tensor, torch.Tensor]:
    """``derivatives`` with the generalised forces already formed: ``eta``, ``nu`` (N, 5|3) and
    ``current`` as there, ``generalised`` the 5|3 (N,) columns of ``forcing(tau, force)``, N and N*m."""
    p = TABLE2 if params is None else params
    if eta.shape[-1] == 5:
        return _derivatives_3d(eta, nu, generalised, p, current)
    return _derivatives_2d(eta, nu, generalised, p, current)


def _derivatives_3d(eta, nu, generalised, p: VehicleParams, current=None):
    theta, psi = eta[..., 3], eta[..., 4]
    u, v, w, q, r = nu.unbind(-1)
    f_u, f_v, f_w, f_q, f_r = generalised  # tau + d per degree of freedom (None: 0)
    ct, st = torch.cos(theta), torch.sin(theta)
    cp, sp = torch.cos(psi), torch.sin(psi)
    # Eq. (1)-(2): eta_dot = T(theta, psi) nu
    x_dot = ct * cp * u - sp * v + st * cp * w
    y_dot = ct * sp * u + cp * v + st * sp * w
    z_dot = -st * u + ct * w
    if current is not None:  # motion over ground: eta_dot = J(eta) nu_r + [V_c; 0]
        x_dot, y_dot, z_dot = x_dot + current[..., 0], y_dot + current[..., 1], z_dot + current[..., 2]
    theta_dot = q
    psi_dot = r / ct
    # Eq. (3): M nu_dot = -C(nu) nu - D(nu) nu - g(eta) + tau + d
    u_dot = (p.m22 * v * r - p.m33 * w * q - _damping(u, p.f_u) + f_u) / p.m11
    v_dot = _plus(-p.m11 * u * r - _damping(v, p.f_v), f_v) / p.m22
    w_dot = _plus(p.m11 * u * q - _damping(w, p.f_w), f_w) / p.m33
    q_dot = ((p.m33 - p.m11) * u * w - _damping(q, p.f_q) - p.rho_g_nabla_gml * st + f_q) / p.m55
    r_dot = ((p.m11 - p.m22) * u * v - _damping(r, p.f_r) + f_r) / p.m66
    eta_dot = stack_columns((x_dot, y_dot, z_dot, theta_dot, psi_dot))
    nu_dot = stack_columns((u_dot, v_dot, w_dot, q_dot, r_dot))
    return eta_dot, nu_dot


def _derivatives_2d(eta, nu, generalised, p: VehicleParams, current=None):
    psi = eta[..., 2]
    u, v, r = nu.unbind(-1)
    f_u, f_v, f_r = generalised  # tau + d per degree of freedom (None: 0)
    cp, sp = torch.cos(psi), torch.sin(psi)
    # Eq. (1)-(2) with theta = 0, w = 0
    x_dot = cp * u - sp * v
    y_dot = sp * u + cp * v
    if current is not None:  # motion over ground: eta_dot = J(psi) nu_r + [V_c; 0]
        x_dot, y_dot = x_dot + current[..., 0], y_dot + current[..., 1]
    psi_dot = r
    # Eq. (3) with w = q = 0: M nu_dot = -C(nu) nu - D(nu) nu + tau + d
    u_dot = (p.m22 * v * r - _damping(u, p.f_u) + f_u) / p.m11
    v_dot = _plus(-p.m11 * u * r - _damping(v, p.f_v), f_v) / p.m22
    r_dot = ((p.m11 - p.m22) * u * v - _damping(r, p.f_r) + f_r) / p.m66
    eta_dot = stack_columns((x_dot, y_dot, psi_dot))
    nu_dot = stack_columns((u_dot, v_dot, r_dot))
    return eta_dot, nu_dot
