"""Time integration of Eq. (1)-(3) over one control period, with the limits the paper implies.

The paper gives no integration scheme (an open point: docs/environment.md). etsac holds the action constant over
the control period and takes ``control_period / physics_dt`` steps of classical RK4 (default) or
explicit Euler. After every step it applies, outside the equations of motion:

* velocity saturation (optional, on by default): |u|, |v|, |w| <= v_max, |q| <= q_max,
  |r| <= r_max, the maxima that Eq. (12)-(13) normalise by;
* the pitch bound |theta| <= pitch_max < pi/2, which keeps psi_dot = r / cos(theta) finite; at
  the bound, a pitch rate q that would push further is set to 0;
* yaw wrapped to [-pi, pi).

With an ocean current (``disturbance.current``, not in the paper) the current's drift is added to
the still-water motion (``current_drift``): the velocity relative to the water and the attitude
do not depend on the position, so the current only displaces the vehicle.
"""

from __future__ import annotations

import math

import torch

from etsac.sim.config.memory_layout import stack_columns
from etsac.sim.config.scenario import IntegrationConfig, Integrator
from etsac.sim.physics.dynamics import derivatives_of, forcing
from etsac.sim.physics.params import VehicleParams


def rk4_step(eta, nu, generalised, params: VehicleParams, dt: float):
    """One classical Runge-Kutta step of Eq. (1)-(3); eta, nu as in ``derivatives``; dt in s.

    ``generalised``: the (N,) columns of tau + d (``etsac.sim.physics.dynamics.forcing``), held over the step.
    """
    add = torch.add  # add(x, k, alpha=h) is x + h * k in one pass
    f = generalised
    k1_eta, k1_nu = derivatives_of(eta, nu, f, params)
    k2_eta, k2_nu = derivatives_of(add(eta, k1_eta, alpha=0.5 * dt), add(nu, k1_nu, alpha=0.5 * dt), f, params)
    k3_eta, k3_nu = derivatives_of(add(eta, k2_eta, alpha=0.5 * dt), add(nu, k2_nu, alpha=0.5 * dt), f, params)
    k4_eta, k4_nu = derivatives_of(add(eta, k3_eta, alpha=dt), add(nu, k3_nu, alpha=dt), f, params)
    # x + dt/6 (k1 + 2 k2 + 2 k3 + k4)
    eta = add(add(eta, add(k1_eta, k4_eta), alpha=dt / 6.0), add(k2_eta, k3_eta), alpha=dt / 3.0)
    nu = add(add(nu, add(k1_nu, k4_nu), alpha=dt / 6.0), add(k2_nu, k3_nu), alpha=dt / 3.0)
    return eta, nu


def euler_step(eta, nu, generalised, params: VehicleParams, dt: float):
    """One explicit Euler step of Eq. (1)-(3); arguments as in ``rk4_step``."""
    eta_dot, nu_dot = derivatives_of(eta, nu, generalised, params)
    return torch.add(eta, eta_dot, alpha=dt), torch.add(nu, nu_dot, alpha=dt)


def current_drift(
    start: torch.Tensor, still_end: torch.Tensor, period: float, uniform: torch.Tensor, field=None
) -> torch.Tensor:
    """The displacement D (N, 3|2) m, earth frame, that an ocean current adds over one period.

    With a current, Eq. (1)-(2) read eta_dot = J(eta) nu_r + [V_c(p); 0], and Eq. (3) acts on
    nu_r, which (like the attitude) never depends on the position p. So nu_r and the attitude
    evolve exactly as in still water, and p(t) = p_still(t) + D(t) with D' = V_c(p_still + D),
    D(0) = 0. A current uniform over the period gives D = V_c T exactly. A spatial part is
    integrated with Heun's rule over the period (second order; a vehicle moves about 1 m in a
    period against field scales of 10 m: at most 1.0e-3 m a period at the strength of
    ``disturbance=harsh``, against RK4 with the current at every stage, in
    ``tests/sim/test_disturbance.py``):
    D = T/2 [V_c(p_0) + V_c(p_still(T) + T V_c(p_0))].

    Args:
        start, still_end: (N, 5|3) the pose at the period's start and the still-water pose at its end.
        uniform: (N, 3|2) the current's uniform part over the period, m/s (3D: with V_z).
        field: ``None``, or the spatial part: a function of (x, y), each (N,) m, to (V_x, V_y) m/s.
    """
    if field is None:
        return uniform * period
    dim = uniform.shape[-1]

    def current(position: torch.Tensor) -> torch.Tensor:
        vx, vy = field(position[:, 0], position[:, 1])
        return uniform + torch.stack((vx, vy) + ((torch.zeros_like(vx),) if dim == 3 else ()), dim=-1)

    first = current(start[:, :dim])
    second = current(torch.add(still_end[:, :dim], first, alpha=period))
    return (first + second) * (0.5 * period)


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
    current: torch.Tensor | None = None,
    current_field=None,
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
        current: ``None`` (still water), or the ocean current's uniform part over the period,
            (N, 3|2) m/s, earth frame; ``nu`` is then the velocity relative to the water, and
            saturation bounds it. current_field: ``None``, or its spatial part (see
            ``current_drift``). The current's displacement is added to the still-water motion.
        force: (N, 5|3) the d of Eq. (3), held over the control period; ``None``: d = 0.

    Returns:
        ``(eta, nu)`` after ``cfg.control_period`` seconds.
    """
    step = rk4_step if cfg.method == Integrator.rk4 else euler_step
    saturation = nu_max if (apply_bounds and cfg.saturate_velocity) else None
    if saturation is None and apply_bounds and cfg.saturate_velocity:
        raise ValueError("integrate needs nu_max when cfg.saturate_velocity is set.")
    start = eta
    generalised = forcing(tau, force)  # tau + d, held over the period: formed once, not at every stage
    for _ in range(cfg.substeps()):
        eta, nu = step(eta, nu, generalised, params, cfg.physics_dt)
        if apply_bounds:
            eta, nu = apply_limits(eta, nu, params, cfg, saturation)
    if current is not None:  # the limits act on nu_r and the attitude only: the drift is added after them
        drift = current_drift(start, eta, cfg.control_period, current, current_field).unbind(-1)
        pose = eta.unbind(-1)
        eta = stack_columns(tuple(p + d for p, d in zip(pose, drift)) + pose[len(drift) :])
    return eta, nu
