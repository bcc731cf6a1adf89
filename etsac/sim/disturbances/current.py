"""The ocean current V_c in the earth-fixed frame, m/s: a uniform part and a spatial part.

The vehicle model takes the standard form for marine craft in a current (Fossen, *Handbook of
Marine Craft Hydrodynamics and Motion Control*, 2011, Sec. 10.3): the hydrodynamic terms of
Eq. (3) act on the velocity relative to the water, nu_r = nu - nu_c, and Eq. (1)-(2) move the
vehicle with its velocity over ground, eta_dot = J(eta) nu_r + [V_c; 0]. For a current that is
constant and irrotational in the earth frame this is exact (the rigid-body inertia and Coriolis
terms in nu equal those in nu_r, Fossen's Property 10.1); for the slowly varying and the spatial
currents here it neglects the current's own acceleration. ``etsac.sim.physics.dynamics`` integrates nu_r.
"""

from __future__ import annotations

import math

import torch

from etsac.sim.disturbances.config import CurrentField, DisturbanceConfig

SPEED_DEVIATION_CLIP = 3.0  # the Gauss-Markov speed deviation acts clipped to this many speed_std
LAMB_OSEEN_PEAK = 0.6382  # max over r of (r_c / r) (1 - exp(-r^2 / r_c^2)): 0.63817 at r = 1.1209 r_c, rounded up


def uniform_current(speed: torch.Tensor, direction: torch.Tensor, vertical: torch.Tensor | None) -> torch.Tensor:
    """The uniform current, (M, 2) [V_x, V_y] or (M, 3) with ``vertical`` V_z; speed m/s, direction rad (M,)."""
    columns = [speed * torch.cos(direction), speed * torch.sin(direction)]
    if vertical is not None:
        columns.append(vertical)
    return torch.stack(columns, dim=-1)


def field_current(
    x: torch.Tensor,
    y: torch.Tensor,
    kind: CurrentField,
    shear_rate: torch.Tensor,
    circulation: torch.Tensor,
    core_radius: float,
    area_max: tuple[float, ...],
) -> tuple[torch.Tensor, torch.Tensor]:
    """The spatial part (horizontal) at positions x, y (M,) m: (V_x, V_y), each (M,) m/s.

    Shear: V_x = shear_rate * (y - y_max / 2). Vortex (Lamb-Oseen, centred in the area): the
    tangential speed Gamma / (2 pi r) (1 - exp(-r^2 / r_c^2)), counter-clockwise for Gamma > 0,
    finite (zero) at the centre.
    """
    if kind == CurrentField.shear:
        return shear_rate * (y - 0.5 * area_max[1]), torch.zeros_like(x)
    dx, dy = x - 0.5 * area_max[0], y - 0.5 * area_max[1]
    r2 = dx * dx + dy * dy
    # Gamma / (2 pi r^2) (1 - exp(-r^2 / r_c^2)) times (-dy, dx); its limit at r = 0 is Gamma / (2 pi r_c^2).
    small = r2 < 1e-12
    safe = torch.where(small, torch.ones_like(r2), r2)
    factor = torch.where(small, torch.full_like(r2, 1.0 / core_radius**2), -torch.expm1(-safe / core_radius**2) / safe)
    factor = factor * circulation / (2.0 * math.pi)
    return -dy * factor, dx * factor


def uniform_speed_bound(cfg: DisturbanceConfig, dim: int) -> float:
    """The largest speed of the uniform current any episode and step can have, m/s.

    The horizontal part is at most |velocity[:2]| + speed's high end + SPEED_DEVIATION_CLIP
    speed_std (the deviation acts clipped, ``etsac.sim.environment``); 3D adds |velocity[2]| at right angles.
    """
    c = cfg.current
    if not cfg.current_on:
        return 0.0
    velocity = [float(v) for v in c.velocity]
    horizontal = math.hypot(*velocity[:2]) if velocity else 0.0
    horizontal += float(c.speed[1]) + (SPEED_DEVIATION_CLIP * c.speed_std if cfg.current_varies else 0.0)
    vertical = abs(velocity[2]) if dim == 3 and velocity else 0.0
    return math.hypot(horizontal, vertical)


def drift_bound(
    cfg: DisturbanceConfig, dim: int, area_max: tuple[float, ...], period: float, still_travel: float
) -> float:
    """The largest displacement the current adds in one control period, m (``integrators.current_drift``).

    Args:
        cfg: the disturbance config (validated). area_max: the area's maxima, m. period: the control
            period T, s. still_travel: the most the vehicle moves in still water in one period, m.

    Uniform: |D| = |V_c| T. Vortex: the Lamb-Oseen speed peaks at LAMB_OSEEN_PEAK |Gamma| / (2 pi r_c),
    everywhere. Shear: Heun's rule evaluates |V_x| = |rate| |y - y_max / 2| at the period's start (in
    the area, |y - y_max / 2| <= y_max / 2) and at the predicted end, at most ``still_travel`` plus T
    times the first value further out; D is T/2 times their sum.
    """
    uniform = uniform_speed_bound(cfg, dim)
    c = cfg.current
    if not cfg.current_field_on:
        return uniform * period
    if c.field == CurrentField.vortex:
        peak = LAMB_OSEEN_PEAK * max(abs(g) for g in c.vortex_circulation) / (2.0 * math.pi * c.vortex_core_radius)
        return (uniform + peak) * period
    rate = max(abs(r) for r in c.shear_rate)
    first = uniform + rate * 0.5 * area_max[1]
    second = uniform + rate * (0.5 * area_max[1] + still_travel + first * period)
    return 0.5 * period * (first + second)
