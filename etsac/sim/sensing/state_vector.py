"""The state of Eq. (11)-(24): 26 values in 3D, 17 in 2D, in the order of Eq. (24) (docs/environment.md).

3D order: v_x, v_y, v_z, q, r, x, y, z (normalised), sin/cos theta, sin/cos psi, E_d, E_r, rho_o,
sin/cos beta_o, sin/cos alpha_o, rho_b, sin/cos beta_b, sin/cos alpha_b, A_0, A_1.
2D order: v_x, v_y, r, x, y, sin/cos psi, E_d, E_r, rho_o, sin/cos alpha_o, rho_b,
sin/cos alpha_b, A_0, A_1.

With ``sensing.sense_boundary`` (etsac's extension, not the paper's) the nearest boundary point's
terms follow: rho_w, sin/cos beta_w (3D only), sin/cos alpha_w (5 values in 3D, 3 in 2D); then,
with ``sensing.second_obstacle`` (also not the paper's), the second nearest obstacle's rho_o2,
sin/cos beta_o2 (3D only), sin/cos alpha_o2; then, with ``sensing.obstacle_velocity`` (not the
paper's either), the nearest obstacle's body-frame velocity u_o, v_o (, w_o) over v_max.

Pure functions of tensors of shape (N,) unless stated; distances in m, angles in rad.
"""

from __future__ import annotations

import math

import torch

from etsac.sim.config.memory_layout import stack_columns
from etsac.sim.config.scenario import SensingConfig
from etsac.sim.disturbances.current import drift_bound
from etsac.sim.sensing.geometry import Attitude, Bearing, NearestObstacle, bearing, to_body_frame
from etsac.sim.sensing.history import base_name
from etsac.sim.sensing.state_names import scenario_state_names


def obstacle_velocity_terms(
    e_d: torch.Tensor, velocity: torch.Tensor, attitude: Attitude, v_max: float
) -> tuple[torch.Tensor, ...]:
    """The nearest obstacle's velocity for ``sensing.obstacle_velocity`` (not in the paper).

    Args:
        e_d: (N,) its detection flag, Eq. (16). velocity: (N, d) its earth-frame velocity, m/s
            (0 for a static obstacle). attitude: the vehicle's pitch and yaw. v_max: m/s.

    Returns:
        The body-frame components (Eq. (5)'s rotation) over v_max, each (N,); 0 when not detected.
    """
    body = to_body_frame(tuple(velocity.unbind(-1)), attitude)
    return tuple(torch.where(e_d > 0, b / v_max, torch.zeros_like(b)) for b in body)


MEMORY_RHO_BAR_MAX = 3.0  # sensing.obstacle_memory: a known obstacle's rho_bar_o2 is clipped here (a surface 19 m away)


def second_obstacle_terms(
    second: NearestObstacle,
    sensing: SensingConfig,
    e_d2: torch.Tensor | None = None,
    rho_bar_max: float | None = None,
) -> tuple[torch.Tensor, ...]:
    """The second nearest obstacle's state entries of ``sensing.second_obstacle`` (not in the paper).

    Eq. (16)-(21) applied to the second nearest obstacle by surface distance, with its own
    detection test (or the sonar's, ``e_d2`` (N,) 0/1, with sensor errors on):
    ``(rho_bar_o2, sin_beta_o2, cos_beta_o2, sin_alpha_o2, cos_alpha_o2)`` in 3D, without the beta
    pair in 2D, each (N,); the undetected values beyond rho_max. With ``sensing.obstacle_memory``
    ``e_d2`` is 1 for a known obstacle beyond rho_max too, and ``rho_bar_max`` clips its rho_bar_o2.
    """
    if e_d2 is None:
        e_d2 = detection_flag(second.surface, sensing)  # Eq. (16) for this obstacle
    rho_bar, seen = obstacle_terms(e_d2, second, sensing)  # Eq. (17)-(21)
    if rho_bar_max is not None:
        rho_bar = rho_bar.clamp(max=rho_bar_max)
    return _distance_and_bearing_columns(rho_bar, seen)


def _distance_and_bearing_columns(rho_bar: torch.Tensor, seen: Bearing) -> tuple[torch.Tensor, ...]:
    """(rho_bar, sin/cos beta, sin/cos alpha) in the order of Eq. (24)'s obstacle terms; no beta in 2D."""
    beta = (seen.sin_beta, seen.cos_beta) if seen.beta is not None else ()
    return (rho_bar, *beta, seen.sin_alpha, seen.cos_alpha)


def boundary_terms(
    distance: torch.Tensor, delta: tuple[torch.Tensor, ...], attitude: Attitude, sensing: SensingConfig
) -> tuple[torch.Tensor, ...]:
    """The boundary's state entries of ``sensing.sense_boundary`` (not in the paper), as (N,) columns.

    The nearest boundary point (``geometry.nearest_wall``) is reported like an obstacle: within
    the detection range rho_max its normalised distance rho_bar_w = distance / rho_max and its
    bearing's sines and cosines (Eq. (5)-(8) applied to that point); beyond it the undetected
    values of Eq. (17)-(21): rho_bar_w = 1, alpha_w = pi, beta_w = pi/2.

    Args:
        distance: (N,) distance to the nearest face, m. delta: earth-frame offset columns to it.
        attitude: the vehicle's pitch and yaw.

    Returns:
        ``(rho_bar_w, sin_beta_w, cos_beta_w, sin_alpha_w, cos_alpha_w)`` in 3D, without the beta
        pair in 2D.
    """
    detected = distance <= sensing.rho_max
    seen = bearing(to_body_frame(delta, attitude), distance)  # Eq. (5)-(8) of the boundary point

    def pick(when_detected: torch.Tensor, otherwise: float) -> torch.Tensor:
        return torch.where(detected, when_detected, torch.full_like(distance, otherwise))

    rho_bar_w = torch.clamp(distance / sensing.rho_max, max=1.0)  # 1 beyond rho_max, as Eq. (20)
    beta = (
        {}
        if seen.beta is None
        else dict(beta=seen.beta, sin_beta=pick(seen.sin_beta, 1.0), cos_beta=pick(seen.cos_beta, 0.0))
    )
    shown = Bearing(distance, seen.alpha, pick(seen.sin_alpha, 0.0), pick(seen.cos_alpha, -1.0), **beta)  # Eq. (21)
    return _distance_and_bearing_columns(rho_bar_w, shown)


def detection_flag(surface: torch.Tensor, sensing: SensingConfig) -> torch.Tensor:
    """E_d of Eq. (16) for an obstacle at surface distance rho - phi_o (N,), m: float 0/1, (N,)."""
    return (surface <= sensing.rho_max).to(surface.dtype)  # Eq. (16)


def event_flags(surface_nearest: torch.Tensor, sensing: SensingConfig) -> tuple[torch.Tensor, torch.Tensor]:
    """E_d of Eq. (16) and E_r of Eq. (26) from the nearest obstacle's surface distance rho - phi_o.

    Returns two float tensors of 0/1 values, shape (N,).
    """
    e_d = detection_flag(surface_nearest, sensing)  # Eq. (16)
    e_r = (surface_nearest - sensing.rho_c <= sensing.rho_s).to(surface_nearest.dtype)  # Eq. (26)
    return e_d, e_r


def obstacle_terms(e_d: torch.Tensor, nearest: NearestObstacle, sensing: SensingConfig) -> tuple[torch.Tensor, Bearing]:
    """Event-triggered obstacle terms, Eq. (17)-(21).

    Args:
        e_d: (N,) detection flag (0/1), Eq. (16). nearest: the nearest obstacle (its surface
            distance rho - phi_o is +inf when a vehicle has none).

    Returns:
        ``(rho_bar_o, bearing_o)``: the normalised distance of Eq. (20), shape (N,), and a
        ``Bearing`` holding rho_o of Eq. (17) (m) and the angles beta_o, alpha_o of Eq. (18)-(19)
        with their sines and cosines (Eq. (21)).
    """
    undetected_distance = sensing.rho_max - sensing.rho_c
    detected = e_d > 0
    seen = nearest.bearing

    def pick(when_detected: torch.Tensor, otherwise: float) -> torch.Tensor:
        # E_d * x + (1 - E_d) * c, written as a selection so that an undetected +inf never
        # enters a product.
        return torch.where(detected, when_detected, torch.full_like(e_d, otherwise))

    rho_o = pick(nearest.surface - sensing.rho_c, undetected_distance)  # Eq. (17)
    rho_bar_o = rho_o / undetected_distance  # Eq. (20)
    alpha_o = pick(seen.alpha, math.pi)  # Eq. (19)
    bearing_o = Bearing(rho_o, alpha_o, pick(seen.sin_alpha, 0.0), pick(seen.cos_alpha, -1.0))  # Eq. (21)
    if seen.beta is not None:
        bearing_o.beta = pick(seen.beta, math.pi / 2)  # Eq. (18)
        bearing_o.sin_beta = pick(seen.sin_beta, 1.0)  # Eq. (21)
        bearing_o.cos_beta = pick(seen.cos_beta, 0.0)
    return rho_bar_o, bearing_o


def target_distance_scale(area_max: tuple[float, ...], target_radius: torch.Tensor) -> torch.Tensor:
    """Denominator of Eq. (22): sqrt(x_max^2 + y_max^2 (+ z_max^2)) - phi_b, shape (N,), m.

    The typesetting of Eq. (22) puts phi_b under the root; etsac reads it outside (docs/environment.md).
    """
    diagonal = math.sqrt(sum(m * m for m in area_max))
    return diagonal - target_radius


def assemble_state(
    dim: int,
    eta: torch.Tensor,
    nu: torch.Tensor,
    v_max: float,
    q_max: float,
    r_max: float,
    area_max: tuple[float, ...],
    e_d: torch.Tensor,
    e_r: torch.Tensor,
    rho_bar_o: torch.Tensor,
    obstacle: Bearing,
    rho_bar_b: torch.Tensor,
    target: Bearing,
    flags_a: torch.Tensor,
    attitude: Attitude,
    extra: tuple[torch.Tensor, ...] = (),
    obstacle_block: bool = True,
    beam_ranges: torch.Tensor | None = None,
) -> torch.Tensor:
    """Eq. (24): the state vector, shape (N, 26) in 3D or (N, 17) in 2D, then ``extra``'s columns.

    With ``sensing.state`` (not in the paper) ``obstacle_block=False`` leaves out E_d, E_r, rho_bar_o
    and the obstacle's bearing (``beams``), and ``beam_ranges`` (N, K), the beams' ranges over rho_max
    in [0, 1], follow Eq. (24)'s entries (``beams``, ``both``), before ``extra``.

    Args:
        eta: (N, 5) or (N, 3) pose; nu: (N, 5) or (N, 3) body velocity.
        e_d, e_r, rho_bar_o, rho_bar_b: (N,). obstacle: the event-triggered bearing of Eq. (18)-(21)
            (``obstacle_terms``); target: the target's bearing (Eq. (23)).
        flags_a: (N, 2) terminal flags A of Table 1 (float 0/1).
        attitude: cosines and sines of the vehicle's pitch and yaw.
        extra: (N,) columns to append -- those of ``boundary_terms`` (``sensing.sense_boundary``),
            ``second_obstacle_terms`` (``sensing.second_obstacle``) and ``obstacle_velocity_terms``
            (``sensing.obstacle_velocity``), in that order -- or nothing for the paper's state.
    """
    cp, sp = attitude.cos_psi, attitude.sin_psi
    if dim == 3:
        x, y, z = eta.unbind(-1)[:3]
        u, v, w, q, r = nu.unbind(-1)
        ct, st = attitude.cos_theta, attitude.sin_theta
        columns = (
            (ct * cp * u - sp * v + st * cp * w) / v_max,  # Eq. (11)-(12)
            (ct * sp * u + cp * v + st * sp * w) / v_max,
            (ct * w - st * u) / v_max,
            q / q_max,  # Eq. (13)
            r / r_max,
            x / area_max[0],  # Eq. (14)
            y / area_max[1],
            z / area_max[2],
            st,
            ct,
            sp,
            cp,  # Eq. (15)
        )
        block = (
            e_d,
            e_r,
            rho_bar_o,  # Eq. (16), (26), (20)
            obstacle.sin_beta,
            obstacle.cos_beta,
            obstacle.sin_alpha,
            obstacle.cos_alpha,  # Eq. (21)
        )
        rest = (
            rho_bar_b,  # Eq. (22)
            target.sin_beta,
            target.cos_beta,
            target.sin_alpha,
            target.cos_alpha,  # Eq. (23)
            flags_a[:, 0],
            flags_a[:, 1],  # Table 1
        )
    else:
        x, y = eta.unbind(-1)[:2]
        u, v, r = nu.unbind(-1)
        columns = (
            (cp * u - sp * v) / v_max,  # Eq. (11)-(12), theta = w = 0
            (sp * u + cp * v) / v_max,
            r / r_max,  # Eq. (13)
            x / area_max[0],  # Eq. (14)
            y / area_max[1],
            sp,
            cp,  # Eq. (15)
        )
        block = (
            e_d,
            e_r,
            rho_bar_o,  # Eq. (16), (26), (20)
            obstacle.sin_alpha,
            obstacle.cos_alpha,  # Eq. (21)
        )
        rest = (
            rho_bar_b,  # Eq. (22)
            target.sin_alpha,
            target.cos_alpha,  # Eq. (23)
            flags_a[:, 0],
            flags_a[:, 1],  # Table 1
        )
    if not obstacle_block:  # sensing.state=beams: the beams report the obstacles instead
        block = ()
    beams = () if beam_ranges is None else tuple(beam_ranges.unbind(-1))
    return stack_columns(columns + block + rest + beams + tuple(extra))  # Eq. (24), then etsac's blocks


def state_bounds(cfg) -> tuple[tuple[float, ...], tuple[float, ...]]:
    """Finite (low, high) of every state entry of a ``ScenarioConfig``, in the order of its names.

    What the state can hold, final states included (docs/environment.md, "State layout"): a
    velocity component of Eq. (12) is at most sqrt(dim) with the velocity saturated (|u|, |v|,
    |w| <= v_max), q_bar and r_bar at most 1; a final state may lie up to one control period's
    travel outside the area (x_bar, rho_bar_b, rho_bar_w): sqrt(3) v_max T through the water plus,
    with ``disturbance.current``, the most the current carries the vehicle in T
    (``etsac.sim.disturbances.current.drift_bound``: the uniform current's largest speed, its Gauss-Markov
    deviation clipped at 3 speed_std, and the shear's or the vortex's); rho_bar_o goes down to
    -(phi_o + rho_c) / (rho_max - rho_c) (inside an obstacle when it collides; with
    ``disturbance.sensors`` a range reading clamped at 0 or a phantom within rho_c gives
    -rho_c / (rho_max - rho_c) without a collision); the obstacle velocity block
    is at most the fastest obstacle's speed over v_max; the beams' ranges (``sensing.state``) lie in
    [0, 1]; with ``sensing.obstacle_memory`` rho_bar_o2
    reaches MEMORY_RHO_BAR_MAX (a known obstacle beyond rho_max); with ``disturbance.sensors`` the position
    and distance bounds widen by 3 sqrt(dim) standard deviations of the position noise (m). Without velocity
    saturation the velocity entries are unbounded (+-inf). Used for Gymnasium's observation space and checked by
    tests/sim/test_state_bounds.py on random and APF rollouts.
    """
    s, v = cfg.sensing, cfg.vehicle
    saturated = cfg.integration.saturate_velocity
    period = cfg.integration.control_period
    travel = math.sqrt(3.0) * v.v_max * period  # m in one control period through the water, at most
    # With disturbance.current the current carries the vehicle further: its largest drift in one period.
    travel += drift_bound(cfg.disturbance, cfg.dim, cfg.area_max, period, travel)
    # With disturbance.sensors the reported position may be off by up to CLIP (3) standard deviations per axis.
    travel += 3.0 * math.sqrt(cfg.dim) * cfg.disturbance.sensors.position_noise_std[1]
    margin = travel / min(cfg.area_max)
    largest = max(
        cfg.layout.static_radius[1] if cfg.layout.num_static else 0.0,
        cfg.layout.moving_radius[1] if cfg.layout.num_moving else 0.0,
        0.0,
    )
    inside = -(largest + s.rho_c) / (s.rho_max - s.rho_c)
    diagonal = math.sqrt(sum(m * m for m in cfg.area_max))
    velocity = math.sqrt(cfg.dim) if saturated else math.inf
    rate = 1.0 if saturated else math.inf
    obstacle_speed = cfg.layout.moving_speed[1] / v.v_max if cfg.layout.num_moving else 0.0
    rules = {
        "v_x": (-velocity, velocity),
        "v_y": (-velocity, velocity),
        "v_z": (-velocity, velocity),
        "q": (-rate, rate),
        "r": (-rate, rate),
        "x": (-margin, 1 + margin),
        "y": (-margin, 1 + margin),
        "z": (-margin, 1 + margin),
        "E_d": (0.0, 1.0),
        "E_r": (0.0, 1.0),
        "A_0": (0.0, 1.0),
        "A_1": (0.0, 1.0),
        "rho_o": (inside, 1.0),
        "rho_o2": (inside, MEMORY_RHO_BAR_MAX if s.obstacle_memory else 1.0),
        "rho_b": (0.0, (diagonal + travel) / (diagonal - cfg.target_radius)),
        "rho_w": (-travel / s.rho_max, 1.0),
        "u_o": (-obstacle_speed, obstacle_speed),
        "v_o": (-obstacle_speed, obstacle_speed),
        "w_o": (-obstacle_speed, obstacle_speed),
    }
    names = scenario_state_names(cfg)
    # Every sin and cos: [-1, 1]; a beam's range over rho_max (sensing.state) [0, 1], clamped there with
    # sensor errors too; a past observation's entry (sensing.history) those of its own, a past action [-1, 1].
    bounds = [
        (0.0, 1.0) if base_name(name).startswith("beam_") else rules.get(base_name(name), (-1.0, 1.0)) for name in names
    ]
    return tuple(b[0] for b in bounds), tuple(b[1] for b in bounds)
