"""Bug2 on the sonar's beams (2D): ``policy=bug``.

The m-line joins the vehicle's position at the episode's start to the target centre. Each control
period T, for N vehicles at once, in one of two modes (per-vehicle memory, cleared at each episode
start through ``reset``):

- **go to the goal**: steer at the target. When a beam within ``ahead_angle`` of the target's
  bearing reads under ``block_distance``, the vehicle switches to following, remembering its
  distance to the target there (the hit point's);
- **follow the boundary**, keeping the obstacle on ``side`` (left or right): with (alpha_w, d_w)
  the bearing and range of the shortest beam, the desired bearing is the boundary's tangent
  alpha_w -+ 90 deg, turned towards the boundary by ``distance_gain`` (d_w - ``follow_distance``)
  (at most ``max_correction``); with no beam on a surface, it turns towards ``side`` at
  ``lost_turn``. It leaves (back to the goal) after at least ``min_follow_steps`` steps when it is
  within ``mline_tolerance`` of the m-line, at least ``leave_margin`` closer to the target than at
  the hit point, and the way to the target is clear.

The desired bearing e (body frame) gives the set points r_d = ``yaw_gain`` e (within 0.9 r_max) and
u_d = ``cruise_speed`` max(cos e, 0)^2 min(1, (d - rho_c) / ``slow_distance``), d the shortest beam
(the speed at least ``min_speed_fraction`` of the cruise speed while cos e > 0), turned into force
and torque by Eq. (3) inverted over one period (the oracle follower's ``invert_dynamics``).

It reads the state's target terms (Eq. (22)-(23)), the beams, the pose and the body velocities
(``needs``), never the map. Planar only: a 3D scenario is refused. Gains: ``BugGains``, shipped in
conf/baseline/bug.yaml.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, fields

import torch

from etsac.baselines.sonar_view import SonarView, wrap
from etsac.sim.config.scenario import ScenarioConfig
from etsac.sim.planning.pursuit import invert_dynamics


@dataclass
class BugGains:
    """Parameters of the Bug2 planner (units in brackets)."""

    side: str = "right"  # the side the obstacle is kept on while following: left or right
    block_distance: float = 4.0  # a beam towards the target shorter than this blocks the way [m]
    ahead_angle: float = 0.5  # half-width of the cone of beams that can block the way [rad]
    follow_distance: float = 2.5  # distance kept from the boundary while following [m]
    distance_gain: float = 0.5  # turn towards the boundary per m of distance error [rad/m]
    max_correction: float = 0.8  # largest turn towards or away from the boundary [rad]
    lost_turn: float = 1.0  # bearing steered at while no beam meets a surface [rad]
    mline_tolerance: float = 1.0  # distance from the m-line at which the vehicle may leave [m]
    leave_margin: float = 1.0  # how much closer to the target than at the hit point to leave [m]
    min_follow_steps: int = 4  # steps of following before leaving is allowed [-]
    yaw_gain: float = 2.0  # desired yaw rate per rad of bearing error [1/s]
    cruise_speed: float = 2.0  # surge set point when aligned [m/s]
    slow_distance: float = 3.0  # the set point scales with min(1, (d - rho_c) / this) [m]
    min_speed_fraction: float = 0.2  # slowest set point while the bearing is ahead, of cruise_speed [-]

    def validate(self) -> BugGains:
        """Raise ``ValueError`` naming the field and the fix when a value is out of range; returns self."""
        if self.side not in ("left", "right"):
            raise ValueError(f"bug.side must be left or right, got {self.side!r}.")
        if self.min_follow_steps < 0:
            raise ValueError(f"bug.min_follow_steps must be an integer >= 0, got {self.min_follow_steps}.")
        for name in ("block_distance", "ahead_angle", "follow_distance", "yaw_gain", "cruise_speed", "slow_distance"):
            value = getattr(self, name)
            if not (math.isfinite(value) and value > 0):
                raise ValueError(f"bug.{name} must be a positive finite number, got {value}.")
        for name in ("distance_gain", "max_correction", "lost_turn", "mline_tolerance", "leave_margin"):
            value = getattr(self, name)
            if not (math.isfinite(value) and value >= 0):
                raise ValueError(f"bug.{name} must be a finite number >= 0, got {value}.")
        if not 0 <= self.min_speed_fraction <= 1:
            raise ValueError(f"bug.min_speed_fraction must be in [0, 1], got {self.min_speed_fraction}.")
        return self

    def as_dict(self) -> dict:
        return {f.name: getattr(self, f.name) for f in fields(self)}


class BugPolicy:
    """States (N, S) and readings -> actions (N, 2) in [-1, 1] by Bug2 (module docstring).

    Memory, per vehicle: ``following`` (N,) bool, the m-line's start ``line_start`` (N, 2) m, the
    distance to the target at the hit point ``hit_distance`` (N,) m, ``follow_steps`` (N,), and
    ``fresh`` (N,) bool, the vehicles whose next call starts an episode.
    """

    needs = frozenset({"beams", "pose", "velocity"})

    def __init__(self, scenario: ScenarioConfig, gains: BugGains | None = None, dtype=torch.float32, device=None):
        if scenario.dim != 2:
            raise ValueError("policy=bug follows boundaries in the plane; give a 2D scenario (static2d or dynamic2d).")
        self.cfg = scenario
        self.gains = (gains or BugGains()).validate()
        self.view = SonarView(scenario, dtype, device)
        self.period = scenario.integration.control_period
        self.sign = 1.0 if self.gains.side == "right" else -1.0
        tau = scenario.vehicle.tau_max
        self.tau_max = torch.tensor((tau[0], tau[2]), dtype=dtype, device=device)
        self.following = self.line_start = self.hit_distance = self.follow_steps = self.fresh = None

    def reset(self, episode_start: torch.Tensor) -> None:
        """The vehicles of ``episode_start`` (N,) bool start an episode: back to the goal mode, with
        the m-line taken from their next position."""
        if self.fresh is None:
            n, dtype, device = episode_start.shape[0], self.tau_max.dtype, self.tau_max.device
            self.following = torch.zeros(n, dtype=torch.bool, device=device)
            self.fresh = torch.ones(n, dtype=torch.bool, device=device)
            self.line_start = torch.zeros(n, 2, dtype=dtype, device=device)
            self.hit_distance = torch.full((n,), math.inf, dtype=dtype, device=device)
            self.follow_steps = torch.zeros(n, dtype=torch.int64, device=device)
        start = episode_start.to(self.fresh.device)
        self.fresh |= start
        self.following &= ~start
        self.follow_steps[start] = 0
        self.hit_distance[start] = math.inf

    def desired_bearing(self, state: torch.Tensor, readings: dict) -> torch.Tensor:
        """Update the modes and return the desired bearing (N,) rad in the body frame."""
        g, dtype = self.gains, self.tau_max.dtype
        pose, beams, state = readings["pose"].to(dtype), readings["beams"].to(dtype), state.to(dtype)
        if self.fresh is None:
            self.reset(torch.ones(state.shape[0], dtype=torch.bool, device=state.device))
        position = pose[:, :2]
        self.line_start = torch.where(self.fresh[:, None], position, self.line_start)
        self.fresh = torch.zeros_like(self.fresh)
        target = self.view.target_earth(state, pose)
        offset = target - position
        distance = torch.linalg.vector_norm(offset, dim=-1)
        goal = wrap(torch.atan2(offset[:, 1], offset[:, 0]) - pose[:, -1])  # the target's bearing, body frame
        hit = beams < self.view.rho_max - 1e-3
        towards = wrap(self.view.alpha[None] - goal[:, None]).abs() <= g.ahead_angle
        blocked = (hit & towards & (beams < g.block_distance)).any(dim=1)
        # the m-line and the leaving rule (Bug2)
        line = target - self.line_start
        across = line[:, 0] * (position[:, 1] - self.line_start[:, 1]) - line[:, 1] * (
            position[:, 0] - self.line_start[:, 0]
        )
        off_line = across.abs() / torch.linalg.vector_norm(line, dim=-1).clamp_min(1e-9)
        leave = (
            self.following
            & (self.follow_steps >= g.min_follow_steps)
            & (off_line <= g.mline_tolerance)
            & (distance <= self.hit_distance - g.leave_margin)
            & ~blocked
        )
        start = ~self.following & blocked
        self.hit_distance = torch.where(start, distance, self.hit_distance)
        self.following = (self.following & ~leave) | start
        self.follow_steps = torch.where(self.following, self.follow_steps + 1, torch.zeros_like(self.follow_steps))
        # boundary following on the shortest beam
        nearest = torch.where(hit, beams, torch.full_like(beams, math.inf)).argmin(dim=1)
        wall_bearing = self.view.alpha[nearest]
        wall_range = beams.gather(1, nearest[:, None])[:, 0]
        correction = (g.distance_gain * (wall_range - g.follow_distance)).clamp(-g.max_correction, g.max_correction)
        along = wall_bearing + self.sign * (math.pi / 2 - correction)
        along = torch.where(hit.any(dim=1), along, torch.full_like(along, -self.sign * g.lost_turn))
        return wrap(torch.where(self.following, along, goal))

    def __call__(self, state: torch.Tensor, readings: dict) -> torch.Tensor:
        g, p, dtype = self.gains, self.cfg.vehicle, self.tau_max.dtype
        bearing = self.desired_bearing(state, readings)
        pose, velocity, beams = readings["pose"].to(dtype), readings["velocity"].to(dtype), readings["beams"].to(dtype)
        r_d = (g.yaw_gain * bearing).clamp(-0.9 * p.r_max, 0.9 * p.r_max)
        ahead = torch.cos(bearing).clamp_min(0.0)
        near = ((beams.amin(dim=1) - self.cfg.sensing.rho_c) / g.slow_distance).clamp(0.0, 1.0)
        fraction = torch.where(ahead > 0, (ahead**2 * near).clamp_min(g.min_speed_fraction), torch.zeros_like(ahead))
        u_d = g.cruise_speed * fraction
        tau = invert_dynamics(p, 2, pose, velocity, u_d, r_d, None, self.period)
        return (tau / self.tau_max).clamp(-1.0, 1.0).to(state.dtype)
