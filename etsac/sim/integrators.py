"""Time integration of Eq. (1)-(3) over one control period, with the limits the paper implies.

The paper gives no integration scheme (an open point: docs/environment.md). etsac holds the action constant over
the control period and takes ``control_period / physics_dt`` steps of classical RK4 (default) or
explicit Euler. After every step it applies, outside the equations of motion:

* velocity saturation (optional, on by default): |u|, |v|, |w| <= v_max, |q| <= q_max,
  |r| <= r_max, the maxima that Eq. (12)-(13) normalise by;
* the pitch bound |theta| <= pitch_max < pi/2, which keeps psi_dot = r / cos(theta) finite; at
  the bound, a pitch rate q that would push further is set to 0;
* yaw wrapped to [-pi, pi).
"""

from __future__ import annotations

import math

import torch

from etsac.sim.config import IntegrationConfig, Integrator
from etsac.sim.dynamics import derivatives
from etsac.sim.tensors import stack_columns
from etsac.sim.params import VehicleParams


def rk4_step(eta, nu, tau, params: VehicleParams, dt: float, current_at=None, force=None):
    """One classical Runge-Kutta step of Eq. (1)-(3); shapes as in ``derivatives``; dt in s.

    ``current_at``: ``None`` (still water) or a function of the pose (N, 5|3) giving the current
    (N, 3|2) m/s there, evaluated at every stage; ``force``: the d of Eq. (3), held over the step.
    """
    add = torch.add  # add(x, k, alpha=h) is x + h * k in one pass
    if current_at is None and force is None:  # the paper's model
        k1_eta, k1_nu = derivatives(eta, nu, tau, params)
        k2_eta, k2_nu = derivatives(add(eta, k1_eta, alpha=0.5 * dt), add(nu, k1_nu, alpha=0.5 * dt), tau, params)
        k3_eta, k3_nu = derivatives(add(eta, k2_eta, alpha=0.5 * dt), add(nu, k2_nu, alpha=0.5 * dt), tau, params)
        k4_eta, k4_nu = derivatives(add(eta, k3_eta, alpha=dt), add(nu, k3_nu, alpha=dt), tau, params)
    else:
        def f(pose, velocity):
            return derivatives(pose, velocity, tau, params, None if current_at is None else current_at(pose), force)

        k1_eta, k1_nu = f(eta, nu)
        k2_eta, k2_nu = f(add(eta, k1_eta, alpha=0.5 * dt), add(nu, k1_nu, alpha=0.5 * dt))
        k3_eta, k3_nu = f(add(eta, k2_eta, alpha=0.5 * dt), add(nu, k2_nu, alpha=0.5 * dt))
        k4_eta, k4_nu = f(add(eta, k3_eta, alpha=dt), add(nu, k3_nu, alpha=dt))
    # x + dt/6 (k1 + 2 k2 + 2 k3 + k4)
    eta = add(add(eta, add(k1_eta, k4_eta), alpha=dt / 6.0), add(k2_eta, k3_eta), alpha=dt / 3.0)
    nu = add(add(nu, add(k1_nu, k4_nu), alpha=dt / 6.0), add(k2_nu, k3_nu), alpha=dt / 3.0)
    return eta, nu


def euler_step(eta, nu, tau, params: VehicleParams, dt: float, current_at=None, force=None):
    """One explicit Euler step of Eq. (1)-(3); shapes and the optional arguments as in ``rk4_step``."""
    current = None if current_at is None else current_at(eta)
    eta_dot, nu_dot = derivatives(eta, nu, tau, params, current, force)
    return torch.add(eta, eta_dot, alpha=dt), torch.add(nu, nu_dot, alpha=dt)


def velocity_limits(params: VehicleParams, dim: int) -> tuple[float, ...]:
    """Saturation bounds of nu: (v, v, v, q, r) maxima in 3D, (v, v, r) in 2D."""
    if dim == 3:
        return (params.v_max, params.v_max, params.v_max, params.q_max, params.r_max)
    return (params.v_max, params.v_max, params.r_max)


def apply_limits(eta, nu, params: VehicleParams, cfg: IntegrationConfig, nu_max: tuple[float, ...] | None):
    """Velocity saturation, pitch bound and yaw wrap (see module docstring).

    Args:
        eta: (N, 5) or (N, 3) pose; nu: (N, 5) or (N, 3) body velocity.
        nu_max: (5,) or (3,) saturation bounds of nu (``velocity_limits``), or ``None``: none.
    """
    pose = list(eta.unbind(-1))
    velocity = list(nu.unbind(-1))
    if nu_max is not None:
        velocity = [c.clamp(-bound, bound) for c, bound in zip(velocity, nu_max)]
    pose[-1] = torch.remainder(pose[-1] + math.pi, 2.0 * math.pi) - math.pi  # yaw wrap
    if len(pose) == 5:
        theta = pose[3].clamp(-cfg.pitch_max, cfg.pitch_max)
        q = velocity[3]
        pushing_out = ((theta >= cfg.pitch_max) & (q > 0)) | ((theta <= -cfg.pitch_max) & (q < 0))
        pose[3] = theta
        velocity[3] = q.masked_fill(pushing_out, 0.0)
    return stack_columns(tuple(pose)), stack_columns(tuple(velocity))


def integrate(
    eta: torch.Tensor,
    nu: torch.Tensor,
    tau: torch.Tensor,
    params: VehicleParams,
    cfg: IntegrationConfig,
    nu_max: tuple[float, ...] | None = None,
    apply_bounds: bool = True,
    current_at=None,
    force: torch.Tensor | None = None,
):
    """Advance the vehicles over one control period with the action held.

    Args:
        eta: (N, 5) or (N, 3) pose, m and rad, earth frame.
        nu: (N, 5) or (N, 3) body velocity, m/s and rad/s.
        tau: (N, 3) or (N, 2) control force/torques, N and N*m (already scaled by tau_max).
        params: vehicle constants; cfg: the scheme, steps and limits.
        nu_max: saturation bounds (see ``velocity_limits``); required when
            ``cfg.saturate_velocity`` and ``apply_bounds`` are set.
        apply_bounds: ``False`` integrates the bare equations (used by the accuracy test).
        current_at: ``None``, or the ocean current as a function of the pose (see ``rk4_step``);
            ``nu`` is then the velocity relative to the water, and saturation bounds it.
        force: (N, 5|3) the d of Eq. (3), held over the control period; ``None``: d = 0.

    Returns:
        ``(eta, nu)`` after ``cfg.control_period`` seconds.
    """
    step = rk4_step if cfg.method == Integrator.rk4 else euler_step
    saturation = nu_max if (apply_bounds and cfg.saturate_velocity) else None
    if saturation is None and apply_bounds and cfg.saturate_velocity:
        raise ValueError("integrate needs nu_max when cfg.saturate_velocity is set.")
    for _ in range(cfg.substeps()):
        if current_at is None and force is None:
            eta, nu = step(eta, nu, tau, params, cfg.physics_dt)
        else:
            eta, nu = step(eta, nu, tau, params, cfg.physics_dt, current_at, force)
        if apply_bounds:
            eta, nu = apply_limits(eta, nu, params, cfg, saturation)
    return eta, nu
