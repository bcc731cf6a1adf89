"""The oracle's control law: pure pursuit on waypoints, a speed law, and Eq. (3) inverted.

``PursuitController`` holds N vehicles' paths and their progress along them; every control period
``act`` turns the vehicles' pose and velocity (m, rad; m/s, rad/s) and the obstacles into normalised
actions:

1. progress s along the path (m): the nearest point of the path within a window ahead of the last s;
   the look-ahead point lies ``max(lookahead, u * lookahead_time)`` further along;
2. guidance: the desired heading (and, in 3D, pitch) toward the look-ahead point, the desired turn
   rate ``heading_gain`` times the heading error (against the heading, not the course: steering on
   the course over ground, with the sideslip of a turn, made the vehicle weave);
3. speed: ``cruise_speed`` times the cosine, to the power ``speed_cosine_power``, of the angle between
   the body x-axis and the look-ahead direction (0 beyond 90 deg: the vehicle first turns on the
   spot) and of the path's bend ahead (at least ``BEND_SPEED_FLOOR``); in 3D at most
   0.9 q_max L / (2 |sin(theta_d - theta)|), the speed at which the pitch rate limit flies the arc
   to the look-ahead point at distance L (pure pursuit's curvature); times a factor for moving
   obstacles: of ``speed_fractions``, the largest whose predicted clearance (the movers' known
   motion, ``move_obstacles``, over ``horizon`` s, the vehicle advancing along the path at that
   speed) stays at least the required clearance plus ``mover_buffer``; if none does, the one with
   the largest predicted clearance;
4. control: a one-period model inversion of Eq. (3) for each actuated degree of freedom,
   tau = m (x_d - x) / T + f(x_d) - (coupling terms), clipped to +-tau_max and divided by it.

Batched in torch over vehicles; it needs the true map (a reference, not a competitor).
"""

from __future__ import annotations

import math

import numpy as np
import torch

from etsac.sim.config.scenario import ScenarioConfig
from etsac.sim.planning.config import OracleConfig
from etsac.sim.task.obstacle_motion import move_obstacles

BEND_SPEED_FLOOR = 0.25  # of cruise_speed: a bend ahead slows the follower to no less (it never stalls)


def _damping(x: torch.Tensor, coeffs) -> torch.Tensor:
    a, b, c = coeffs
    return x * (a + x.abs() * b + x * x * c)


def _wrap(angle: torch.Tensor) -> torch.Tensor:
    return torch.remainder(angle + math.pi, 2 * math.pi) - math.pi


class Polylines:
    """Padded polylines (N, W, d) with arc-length look-ups."""

    def __init__(self, waypoints: list[np.ndarray], dtype, device=None):
        width = max(2, max(len(w) for w in waypoints))
        padded = [np.concatenate((w, np.repeat(w[-1:], width - len(w), axis=0))) for w in waypoints]
        self.points = torch.tensor(np.stack(padded), dtype=dtype, device=device)  # (N, W, d)
        self.a, self.b = self.points[:, :-1], self.points[:, 1:]
        self.length = torch.linalg.vector_norm(self.b - self.a, dim=-1)  # (N, W-1)
        self.cumulative = torch.cat((torch.zeros_like(self.length[:, :1]), self.length.cumsum(dim=1)), dim=1)
        self.total = self.cumulative[:, -1]

    def point_at(self, s: torch.Tensor) -> torch.Tensor:
        """Points (N, M, d) at arc lengths s (N, M) m, clamped to the path."""
        s = torch.minimum(s.clamp_min(0.0), self.total[:, None])
        index = torch.searchsorted(self.cumulative[:, 1:].contiguous(), s.contiguous()).clamp(
            max=self.length.shape[1] - 1
        )
        start = self.cumulative.gather(1, index)
        length = self.length.gather(1, index)
        fraction = torch.where(length > 0, (s - start) / length.clamp_min(1e-12), torch.zeros_like(s))
        a = self.a.gather(1, index[..., None].expand(-1, -1, self.a.shape[-1]))
        b = self.b.gather(1, index[..., None].expand(-1, -1, self.b.shape[-1]))
        return a + fraction[..., None] * (b - a)

    def progress(self, position: torch.Tensor, previous: torch.Tensor, window: float) -> torch.Tensor:
        """Arc length (N,) of the nearest path point to ``position`` (N, d) within [previous - 0.5 m,
        previous + window], never behind ``previous``."""
        ab = self.b - self.a
        t = ((position[:, None] - self.a) * ab).sum(-1) / (self.length**2).clamp_min(1e-12)
        t = t.clamp(0.0, 1.0)
        distance = torch.linalg.vector_norm(self.a + t[..., None] * ab - position[:, None], dim=-1)
        arc = self.cumulative[:, :-1] + t * self.length
        valid = (arc >= previous[:, None] - 0.5) & (arc <= previous[:, None] + window) & (self.length > 0)
        best = torch.where(valid, distance, torch.full_like(distance, math.inf)).argmin(dim=1)
        found = valid.any(dim=1)
        chosen = arc.gather(1, best[:, None])[:, 0]
        return torch.where(found, torch.maximum(chosen, previous), previous)


class PursuitController:
    """The control law of the module docstring for N vehicles, vehicle i on ``waypoints[i]`` (W_i, d) m.

    cfg: the scenario (vehicle, control period, area, rho_c); oracle: the settings. ``progress`` (N,)
    m holds each vehicle's arc length along its path; a new episode needs a new controller.
    """

    def __init__(
        self,
        cfg: ScenarioConfig,
        waypoints: list[np.ndarray],
        oracle: OracleConfig | None = None,
        dtype=torch.float64,
        device=None,
    ):
        self.cfg, self.oracle = cfg, (oracle or OracleConfig()).validate()
        self.paths = Polylines(waypoints, dtype, device)
        self.progress = torch.zeros(len(waypoints), dtype=dtype, device=device)
        p = cfg.vehicle
        self.tau_max = torch.tensor(
            p.tau_max if cfg.dim == 3 else (p.tau_max[0], p.tau_max[2]), dtype=dtype, device=device
        )
        self.area = torch.tensor(cfg.area_max, dtype=dtype, device=device)
        self.fractions = torch.tensor(self.oracle.speed_fractions, dtype=dtype, device=device)
        self.horizon_steps = max(1, math.ceil(self.oracle.horizon / cfg.integration.control_period - 1e-9))
        self.required = cfg.sensing.rho_c + self.oracle.margin

    def act(self, eta, nu, centre, velocity, radius, moving_slots: list[int], running=None, moving=None):
        """Normalised actions for the next control period.

        Args:
            eta, nu: (N, 5|3) poses and body velocities. centre, velocity: (N, K, d) the obstacles
                now, m and m/s; radius: (N, K) m. moving_slots: the slots that hold a mover in some
                vehicle. running: (N,) bool, the vehicles whose progress advances (default all).
            moving: (N, K) bool, the slots that hold a mover in each vehicle (default: every one of
                ``moving_slots`` in every vehicle); a vehicle does not slow for a static obstacle (or an
                empty slot) that another vehicle's mover shares a slot with.

        Returns:
            ``(action, slowed)``: (N, action_dim) in [-1, 1], and (N,) bool where a mover made the
            vehicle slower than its free speed.
        """
        oracle, p, paths, dim = self.oracle, self.cfg.vehicle, self.paths, self.cfg.dim
        period = self.cfg.integration.control_period
        n, dtype = eta.shape[0], eta.dtype
        position = eta[:, :dim]
        if running is None:
            running = torch.ones(n, dtype=torch.bool, device=eta.device)
        progress = self.progress
        speed_now = nu[:, 0].abs()
        lookahead = torch.clamp(speed_now * oracle.lookahead_time, min=oracle.lookahead)
        progress = torch.where(running, paths.progress(position, progress, 2.0 * oracle.lookahead + 2.0), progress)
        self.progress = progress
        here = paths.point_at(progress[:, None])[:, 0]
        look = paths.point_at((progress + lookahead)[:, None])[:, 0]
        direction = look - position
        direction = direction / torch.linalg.vector_norm(direction, dim=-1, keepdim=True).clamp_min(1e-9)
        psi = eta[:, -1]
        q_d = None  # 2D: no pitch
        if dim == 2:
            heading_error = _wrap(torch.atan2(direction[:, 1], direction[:, 0]) - psi)
            cos_error = torch.cos(heading_error)
            r_d = (oracle.heading_gain * heading_error).clamp(-0.9 * p.r_max, 0.9 * p.r_max)
        else:
            theta = eta[:, 3]
            heading_error = _wrap(torch.atan2(direction[:, 1], direction[:, 0]) - psi)
            climb = torch.atan2(direction[:, 2], torch.linalg.vector_norm(direction[:, :2], dim=-1))
            theta_d = (-climb).clamp(-oracle.pitch_limit, oracle.pitch_limit)
            q_d = (oracle.pitch_gain * (theta_d - theta)).clamp(-0.9 * p.q_max, 0.9 * p.q_max)
            body_x = torch.stack(
                (torch.cos(theta) * torch.cos(psi), torch.cos(theta) * torch.sin(psi), -torch.sin(theta)), dim=-1
            )
            cos_error = (body_x * direction).sum(-1)
            turn_rate = (oracle.heading_gain * heading_error).clamp(-0.9 * p.r_max, 0.9 * p.r_max)
            r_d = turn_rate * torch.cos(theta)  # psi_dot = r / cos(theta), Eq. (2)
        factor = torch.ones(n, dtype=dtype, device=eta.device)
        if moving_slots:
            factor = _mover_factor(
                paths,
                progress,
                here,
                position,
                centre,
                velocity,
                radius,
                self.area,
                moving_slots,
                self.fractions,
                oracle.cruise_speed,
                period,
                self.horizon_steps,
                self.required + oracle.mover_buffer,
                moving,
            )
        # Slow before a bend: the angle between the path's direction here and corner_preview m ahead.
        ahead = paths.point_at(torch.stack((progress + 0.5, progress + oracle.corner_preview), dim=1))
        tangent_here = paths.point_at((progress + 0.01)[:, None])[:, 0] - here
        tangent_ahead = ahead[:, 1] - ahead[:, 0]
        cos_bend = (tangent_here * tangent_ahead).sum(-1) / (
            torch.linalg.vector_norm(tangent_here, dim=-1) * torch.linalg.vector_norm(tangent_ahead, dim=-1)
        ).clamp_min(1e-12)
        cos_bend = torch.where(
            torch.linalg.vector_norm(tangent_ahead, dim=-1) > 1e-6, cos_bend, torch.ones_like(cos_bend)
        )
        power = oracle.speed_cosine_power
        bend = cos_bend.clamp(0.0, 1.0) ** power
        u_d = oracle.cruise_speed * cos_error.clamp(0.0, 1.0) ** power * bend.clamp_min(BEND_SPEED_FLOOR)
        if dim == 3:  # the pitch rate flies the arc to the look-ahead point: u <= q_max L / (2 |sin e|)
            arc = 2.0 * torch.sin((theta_d - theta).abs().clamp(max=math.pi / 2)).clamp_min(1e-6)
            u_d = torch.minimum(u_d, 0.9 * p.q_max * lookahead / arc)
        u_d = u_d * factor
        tau = invert_dynamics(p, dim, eta, nu, u_d, r_d, q_d, period)
        action = (tau / self.tau_max).clamp(-1.0, 1.0)
        return action, factor < 1


def invert_dynamics(vehicle, dim: int, eta, nu, u_d, r_d, q_d, period: float) -> torch.Tensor:
    """Eq. (3) inverted over one control period: the force and torques (N, 2|3) [tau_u, (tau_q,)
    tau_r] (N, N m, unclipped) that take the surge u, yaw rate r (and pitch rate q) to the set points
    u_d (m/s), r_d (rad/s) and q_d (rad/s, 3D; ``None`` in 2D), each (N,), in one period (s):
    m x_dot = tau - f(x) + coupling, the coupling terms at the present velocities.

    vehicle: ``VehicleParams``; eta, nu: (N, 5|3) pose and body velocities [u, v, (w, q,) r].
    """
    p = vehicle
    u, v, r = nu[:, 0], nu[:, 1], nu[:, -1]
    tau_u = p.m11 * (u_d - u) / period + _damping(u_d, p.f_u) - p.m22 * v * r
    tau_r = p.m66 * (r_d - r) / period + _damping(r_d, p.f_r) - (p.m11 - p.m22) * u * v
    if dim == 2:
        return torch.stack((tau_u, tau_r), dim=-1)
    w, q, theta = nu[:, 2], nu[:, 3], eta[:, 3]
    tau_u = tau_u + p.m33 * w * q
    tau_q = (
        p.m55 * (q_d - q) / period
        + _damping(q_d, p.f_q)
        + p.rho_g_nabla_gml * torch.sin(theta)
        - (p.m33 - p.m11) * u * w
    )
    return torch.stack((tau_u, tau_q, tau_r), dim=-1)


def _mover_factor(
    paths,
    progress,
    here,
    position,
    centre,
    velocity,
    radius,
    area,
    moving_slots,
    fractions,
    cruise,
    period,
    horizon_steps,
    keep,
    moving=None,
):
    """(N,) speed factor: the largest of ``fractions`` (C,) whose predicted least clearance to the
    moving slots over ``horizon_steps`` periods is at least ``keep`` m, else the safest one; with
    ``moving`` (N, K) bool, only the slots that hold a mover in that vehicle count."""
    slots = torch.tensor(moving_slots, dtype=torch.int64, device=position.device)
    c, vel, rad = centre[:, slots].clone(), velocity[:, slots].clone(), radius[:, slots]
    future = []
    for _ in range(horizon_steps):
        c, vel = move_obstacles(c, vel, rad, area, period)
        future.append(c)
    future = torch.stack(future, dim=1)  # (N, H, Km, d)
    times = torch.arange(1, horizon_steps + 1, dtype=position.dtype, device=position.device) * period  # (H,)
    ahead = progress[:, None, None] + fractions[None, :, None] * cruise * times[None, None, :]  # (N, C, H)
    n, count = ahead.shape[0], fractions.shape[0]
    along = paths.point_at(ahead.reshape(n, -1)).reshape(n, count, horizon_steps, -1)
    predicted = position[:, None, None] + (along - here[:, None, None])  # (N, C, H, d)
    gap = torch.linalg.vector_norm(predicted[:, :, :, None] - future[:, None], dim=-1) - rad[:, None, None]
    if moving is not None:  # (N, C, H, Km): a slot without a mover in this vehicle is never close
        gap = torch.where(moving[:, None, None, slots], gap, torch.full_like(gap, math.inf))
    least = gap.amin(dim=(2, 3))  # (N, C)
    safe = least >= keep
    first_safe = torch.argmax(safe.to(torch.int8), dim=1)
    choice = torch.where(safe.any(dim=1), first_safe, least.argmax(dim=1))
    return fractions[choice]
