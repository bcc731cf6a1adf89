"""A dynamic-window approach (DWA) on the sonar's beams: ``policy=dwa``.

Each control period T, for N vehicles at once:

1. the window: the surge u and yaw rate r (and in 3D the pitch rate q) reachable within one
   period, Eq. (3) integrated one step with the largest force and torques, m u_dot = +-tau_max -
   f(u) + coupling, cut to [``min_speed``, ``max_speed``] and |r| <= r_max (|q| <= q_max);
   ``speeds`` x ``yaw_rates`` (x ``pitch_rates``) candidates spread evenly across it;
2. each candidate held over ``horizon`` s (``rollout_steps`` steps) by a kinematic model: heading
   psi + r t, pitch theta + q t (within +-``pitch_limit``), the position advancing at u along
   the body x axis (no sway, no heave);
3. the obstacles: the beams' hit points (a reading under rho_max, earth frame); each point's
   velocity is the displacement from the nearest hit point of the previous period's readings over
   T, kept when it is at least ``min_obstacle_speed`` and at most ``max_obstacle_speed`` (else
   0: a surface sampled at other points as the vehicle moves), and the points move on at
   ``motion_gain`` times it along the candidate's horizon. The previous readings are the
   planner's per-vehicle memory, cleared at each episode start (``reset``);
4. the score of a candidate, each term in [0, 1]:
   ``heading_weight`` (1 - |e| / pi), e the angle between the body x axis at the horizon's end
   and the direction from there to the target (1 when the path enters the target disc);
   ``clearance_weight`` min(c, ``clearance_cap``) / ``clearance_cap`` times u / max_speed, c the
   least distance of its points to a hit point less rho_c (the clearance kept while moving: a
   stop earns none, else stopping in front of an obstacle while facing the target would outscore
   every way round it); ``speed_weight`` u / max_speed; and ``progress_weight`` max(0, d_0 - d_M)
   / (max_speed horizon), d_0 and d_M the distances to the target now and at the horizon's end.
   Candidates with c below ``safety_margin`` are left out; if none is left, the one with the
   largest c is taken;
5. the chosen (u, r(, q)) turned into force and torques by Eq. (3) inverted over one period (the
   oracle follower's ``invert_dynamics``), divided by tau_max and clipped to [-1, 1].

It reads the state's target terms (Eq. (22)-(23)), the beams, the pose and the body velocities
(``needs``), never the map. Gains: ``DWAGains``, shipped in conf/baseline/dwa.yaml.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, fields

import torch

from etsac.baselines.sonar_view import SonarView
from etsac.sim.config.scenario import ScenarioConfig
from etsac.sim.planning.pursuit import invert_dynamics


@dataclass
class DWAGains:
    """Parameters of the DWA planner (units in brackets)."""

    speeds: int = 5  # candidate surge speeds across the window [-]
    yaw_rates: int = 11  # candidate yaw rates across the window [-]
    pitch_rates: int = 3  # candidate pitch rates across the window (3D) [-]
    min_speed: float = 0.0  # slowest surge candidate [m/s]
    max_speed: float = 2.0  # fastest surge candidate, at most v_max [m/s]
    horizon: float = 3.0  # how far ahead each candidate is rolled [s]
    rollout_steps: int = 6  # points of each candidate's rolled path [-]
    heading_weight: float = 0.3  # weight of the heading term [-]
    clearance_weight: float = 1.0  # weight of the clearance term [-]
    speed_weight: float = 0.3  # weight of the speed term [-]
    progress_weight: float = 1.0  # weight of the progress term [-]
    clearance_cap: float = 3.0  # clearance beyond this scores no higher [m]
    safety_margin: float = 1.0  # least clearance beyond rho_c of an admissible candidate [m]
    pitch_limit: float = 0.6  # largest |theta| of the rolled paths (3D) [rad]
    motion_gain: float = 1.0  # how much of a hit point's estimated velocity it moves on with [-]
    min_obstacle_speed: float = 0.2  # slower estimated point motion is taken as none [m/s]
    max_obstacle_speed: float = 2.0  # faster estimated point motion is a mismatch, taken as none [m/s]

    def validate(self) -> DWAGains:
        """Raise ``ValueError`` naming the field and the fix when a value is out of range; returns self."""
        for name in ("speeds", "yaw_rates", "pitch_rates", "rollout_steps"):
            value = getattr(self, name)
            if value < 1:
                raise ValueError(f"dwa.{name} must be an integer of at least 1, got {value}.")
        for name in ("max_speed", "horizon", "clearance_cap"):
            value = getattr(self, name)
            if not (math.isfinite(value) and value > 0):
                raise ValueError(f"dwa.{name} must be a positive finite number, got {value}.")
        for name in (
            "min_speed",
            "heading_weight",
            "clearance_weight",
            "speed_weight",
            "progress_weight",
            "safety_margin",
            "pitch_limit",
            "motion_gain",
            "min_obstacle_speed",
            "max_obstacle_speed",
        ):
            value = getattr(self, name)
            if not (math.isfinite(value) and value >= 0):
                raise ValueError(f"dwa.{name} must be a finite number >= 0, got {value}.")
        if self.min_speed > self.max_speed:
            raise ValueError(f"dwa.min_speed ({self.min_speed}) must not exceed dwa.max_speed ({self.max_speed}).")
        return self

    def as_dict(self) -> dict:
        return {f.name: getattr(self, f.name) for f in fields(self)}


def _damping(x: torch.Tensor, coeffs) -> torch.Tensor:
    a, b, c = coeffs
    return x * (a + x.abs() * b + x * x * c)


FAR = 1.0e4  # m: where the beams that met no surface put their point, out of every path's reach


def least_distance(paths: torch.Tensor, points: torch.Tensor) -> torch.Tensor:
    """The least distance (N, C) m from each candidate's path points ``paths`` (N, C, M, d) to the
    obstacle points ``points`` (N, M, K, d) of the same moments: min over m, k of |p_cm - o_mk|.

    |p - o|^2 = |p|^2 + (|o|^2 - 2 p . o): the bracket is one batched product over (N, M) of [p, 1]
    and [-2 o, |o|^2], its minimum over k taken before |p|^2 (constant in k) is added; no
    (N, C, M, K, d) tensor.
    """
    n, c, m, d = paths.shape
    along = paths.transpose(1, 2).reshape(n * m, c, d)  # (N M, C, d)
    obstacles = points.reshape(n * m, -1, d)  # (N M, K, d)
    square = (obstacles * obstacles).sum(-1, keepdim=True)  # (N M, K, 1)
    left = torch.cat((along, torch.ones_like(along[..., :1])), dim=-1)  # (N M, C, d + 1)
    right = torch.cat((-2.0 * obstacles, square), dim=-1)  # (N M, K, d + 1)
    bracket = torch.bmm(left, right.transpose(1, 2))  # (N M, C, K)
    nearest = bracket.amin(dim=-1) + (along * along).sum(-1)  # (N M, C)
    return nearest.reshape(n, m, c).amin(dim=1).clamp_min(0.0).sqrt()


def _spread(low: torch.Tensor, high: torch.Tensor, count: int) -> torch.Tensor:
    """``count`` values (N, count) evenly from ``low`` to ``high`` (N,) (one: their middle)."""
    if count == 1:
        return ((low + high) / 2)[:, None]
    steps = torch.linspace(0.0, 1.0, count, dtype=low.dtype, device=low.device)
    return low[:, None] + (high - low)[:, None] * steps


class DWAPolicy:
    """States (N, S) and readings -> actions (N, A) in [-1, 1] by the dynamic window of the module
    docstring, for the vehicles of ``scenario``.

    Memory: the previous period's hit points (N, K, d) and which are valid, cleared per vehicle by
    ``reset(episode_start)``.
    """

    needs = frozenset({"beams", "pose", "velocity"})

    def __init__(self, scenario: ScenarioConfig, gains: DWAGains | None = None, dtype=torch.float32, device=None):
        self.cfg, self.dim = scenario, scenario.dim
        self.gains = (gains or DWAGains()).validate()
        self.view = SonarView(scenario, dtype, device)
        self.period = scenario.integration.control_period
        vehicle = scenario.vehicle
        self.max_speed = min(self.gains.max_speed, vehicle.v_max)
        tau = vehicle.tau_max
        self.tau_max = torch.tensor(tau if self.dim == 3 else (tau[0], tau[2]), dtype=dtype, device=device)
        self.previous_points: torch.Tensor | None = None
        self.previous_valid: torch.Tensor | None = None

    def reset(self, episode_start: torch.Tensor) -> None:
        """Forget the previous readings of the vehicles whose episode starts now, (N,) bool."""
        if self.previous_valid is not None:
            self.previous_valid[episode_start.to(self.previous_valid.device)] = False

    def window(self, pose: torch.Tensor, velocity: torch.Tensor) -> dict[str, tuple[torch.Tensor, torch.Tensor]]:
        """The reachable window one period ahead: name -> (low, high), each (N,); names ``u`` (m/s),
        ``r`` (rad/s) and in 3D ``q`` (rad/s). Eq. (3) one explicit step with +-tau_max."""
        p, period = self.cfg.vehicle, self.period
        u, v, r = velocity[:, 0], velocity[:, 1], velocity[:, -1]
        tau_u, tau_q, tau_r = p.tau_max
        surge_coupling = p.m22 * v * r
        if self.dim == 3:
            w, q = velocity[:, 2], velocity[:, 3]
            surge_coupling = surge_coupling - p.m33 * w * q
        surge_free = -_damping(u, p.f_u) + surge_coupling  # m11 u_dot without thrust, Eq. (3)
        u_low = u + period * (-tau_u + surge_free) / p.m11
        u_high = u + period * (tau_u + surge_free) / p.m11
        yaw_free = -_damping(r, p.f_r) + (p.m11 - p.m22) * u * v
        r_low = r + period * (-tau_r + yaw_free) / p.m66
        r_high = r + period * (tau_r + yaw_free) / p.m66
        g = self.gains
        out = {
            "u": (u_low.clamp(g.min_speed, self.max_speed), u_high.clamp(g.min_speed, self.max_speed)),
            "r": (r_low.clamp(-p.r_max, p.r_max), r_high.clamp(-p.r_max, p.r_max)),
        }
        if self.dim == 3:
            theta = pose[:, 3]
            pitch_free = -_damping(q, p.f_q) - p.rho_g_nabla_gml * torch.sin(theta) + (p.m33 - p.m11) * u * w
            q_low = q + period * (-tau_q + pitch_free) / p.m55
            q_high = q + period * (tau_q + pitch_free) / p.m55
            out["q"] = (q_low.clamp(-p.q_max, p.q_max), q_high.clamp(-p.q_max, p.q_max))
        return out

    def candidates(self, window: dict) -> torch.Tensor:
        """The candidates (N, C, 2|3) [u, r(, q)] spread across ``window`` (C = speeds x yaw_rates (x pitch_rates))."""
        g = self.gains
        u = _spread(*window["u"], g.speeds)
        r = _spread(*window["r"], g.yaw_rates)
        n = u.shape[0]
        if self.dim == 2:
            grid = torch.stack(torch.broadcast_tensors(u[:, :, None], r[:, None, :]), dim=-1)
            return grid.reshape(n, -1, 2)
        q = _spread(*window["q"], g.pitch_rates)
        grid = torch.stack(torch.broadcast_tensors(u[:, :, None, None], r[:, None, :, None], q[:, None, None, :]), -1)
        return grid.reshape(n, -1, 3)

    def rolled_paths(self, pose: torch.Tensor, candidates: torch.Tensor) -> tuple[torch.Tensor, torch.Tensor]:
        """Positions (N, C, M, d) m of each candidate over the horizon (M = rollout_steps, at t =
        horizon m / M) and the body x axis (N, C, d) at its end."""
        g, dim = self.gains, self.dim
        step = g.horizon / g.rollout_steps
        u, r = candidates[..., 0], candidates[..., 1]
        position = pose[:, None, :dim].expand(-1, candidates.shape[1], -1)
        psi = pose[:, -1:].expand_as(u)
        theta = pose[:, 3:4].expand_as(u) if dim == 3 else None
        points = []
        for _ in range(g.rollout_steps):  # a few steps of the kinematic model, all candidates at once
            # the heading and pitch at the step's middle: exact for a constant turn in 2D
            psi_mid = psi + r * step / 2
            if dim == 2:
                move = torch.stack((torch.cos(psi_mid), torch.sin(psi_mid)), dim=-1)
            else:
                theta_mid = (theta + candidates[..., 2] * step / 2).clamp(-g.pitch_limit, g.pitch_limit)
                ct = torch.cos(theta_mid)
                move = torch.stack((ct * torch.cos(psi_mid), ct * torch.sin(psi_mid), -torch.sin(theta_mid)), dim=-1)
                theta = (theta + candidates[..., 2] * step).clamp(-g.pitch_limit, g.pitch_limit)
            position = position + (u * step)[..., None] * move
            psi = psi + r * step
            points.append(position)
        if dim == 2:
            axis = torch.stack((torch.cos(psi), torch.sin(psi)), dim=-1)
        else:
            ct = torch.cos(theta)
            axis = torch.stack((ct * torch.cos(psi), ct * torch.sin(psi), -torch.sin(theta)), dim=-1)
        return torch.stack(points, dim=2), axis

    def obstacle_motion(self, points: torch.Tensor, valid: torch.Tensor) -> torch.Tensor:
        """Velocities (N, K, d) m/s of the hit points, from the nearest previous hit point (0 where
        there is none, or where the speed lies outside [min_obstacle_speed, max_obstacle_speed])."""
        g = self.gains
        previous, before = self.previous_points, self.previous_valid
        if previous is None or previous.shape != points.shape or g.motion_gain == 0:
            return torch.zeros_like(points)
        gap = torch.cdist(points, previous)  # (N, K, K)
        gap = torch.where(before[:, None, :], gap, torch.full_like(gap, math.inf))
        nearest = gap.argmin(dim=-1)
        matched = previous.gather(1, nearest[..., None].expand_as(points))
        velocity = (points - matched) / self.period
        speed = torch.linalg.vector_norm(velocity, dim=-1)
        keep = (
            valid & before.any(dim=1, keepdim=True) & (speed >= g.min_obstacle_speed) & (speed <= g.max_obstacle_speed)
        )
        return torch.where(keep[..., None], velocity, torch.zeros_like(velocity))

    def scores(self, state, readings) -> tuple[torch.Tensor, torch.Tensor, torch.Tensor]:
        """Candidates (N, C, 2|3), their scores (N, C) (-inf: not admissible) and clearances (N, C) m."""
        g, rho_c = self.gains, self.cfg.sensing.rho_c
        pose = readings["pose"].to(self.tau_max.dtype)
        velocity = readings["velocity"].to(self.tau_max.dtype)
        beams = readings["beams"].to(self.tau_max.dtype)
        state = state.to(self.tau_max.dtype)
        candidates = self.candidates(self.window(pose, velocity))
        paths, axis = self.rolled_paths(pose, candidates)  # (N, C, M, d), (N, C, d)
        points, valid = self.view.hit_points(beams, pose)  # (N, K, d)
        motion = self.obstacle_motion(points, valid)
        self.previous_points, self.previous_valid = points, valid.clone()
        times = torch.arange(1, g.rollout_steps + 1, dtype=points.dtype, device=points.device) * (
            g.horizon / g.rollout_steps
        )
        moved = points[:, None] + g.motion_gain * times[None, :, None, None] * motion[:, None]  # (N, M, K, d)
        moved = torch.where(valid[:, None, :, None], moved, torch.full_like(moved, FAR))  # no surface there
        here = pose[:, None, None, : self.dim]  # distances from vehicle-centred coordinates: no cancellation
        clearance = least_distance(paths - here, moved - here) - rho_c  # (N, C)
        target = self.view.target_earth(state, pose)
        to_target = target[:, None] - paths[:, :, -1]
        cos_error = (to_target * axis).sum(-1) / torch.linalg.vector_norm(to_target, dim=-1).clamp_min(1e-9)
        heading = 1.0 - torch.arccos(cos_error.clamp(-1.0, 1.0)) / math.pi
        reaches = torch.linalg.vector_norm(target[:, None, None] - paths, dim=-1).amin(dim=2) < self.cfg.target_radius
        heading = torch.where(reaches, torch.ones_like(heading), heading)  # the path enters the target disc
        speed = candidates[..., 0] / self.max_speed
        free = clearance.clamp(max=g.clearance_cap) / g.clearance_cap * speed  # a stop earns none
        now = torch.linalg.vector_norm(target - pose[:, : self.dim], dim=-1)[:, None]
        closer = (now - torch.linalg.vector_norm(to_target, dim=-1)) / (self.max_speed * g.horizon)
        progress = closer.clamp(0.0, 1.0)
        score = g.heading_weight * heading + g.clearance_weight * free + g.speed_weight * speed
        score = score + g.progress_weight * progress
        score = torch.where(clearance >= g.safety_margin, score, torch.full_like(score, -math.inf))
        return candidates, score, clearance

    def choose(self, state, readings) -> torch.Tensor:
        """The chosen set points (N, 2|3) [u, r(, q)]: the best admissible candidate, else the clearest."""
        candidates, score, clearance = self.scores(state, readings)
        admissible = torch.isfinite(score).any(dim=1)
        best = torch.where(admissible, score.argmax(dim=1), clearance.argmax(dim=1))
        return candidates.gather(1, best[:, None, None].expand(-1, 1, candidates.shape[-1]))[:, 0]

    def __call__(self, state: torch.Tensor, readings: dict) -> torch.Tensor:
        chosen = self.choose(state, readings)
        pose = readings["pose"].to(self.tau_max.dtype)
        velocity = readings["velocity"].to(self.tau_max.dtype)
        q_d = chosen[:, 2] if self.dim == 3 else None
        tau = invert_dynamics(self.cfg.vehicle, self.dim, pose, velocity, chosen[:, 0], chosen[:, 1], q_d, self.period)
        return (tau / self.tau_max).clamp(-1.0, 1.0).to(state.dtype)
