"""An artificial potential field (APF) controller that sees only the state vector of Eq. (24).

Honest sensing: the controller reads the state (what the vehicle's sonar and navigation report:
its own velocity and attitude, the nearest obstacle's E_d, rho_bar_o, alpha_o (beta_o) within the
detection range, and the target's alpha_b (beta_b)); it never looks at the scene. Constants it
needs to decode the state (rho_max, rho_c, v_max, ...) come from the scenario configuration.

Force, in the body frame (unit vectors from the bearings, Eq. (7)-(8) inverted):

    F = k_att e_b  +  E_d [ -f(d) e_o  +  k_tan f(d) t ]      f(d) = k_rep (d0 / d - 1) for d < d0

e_b points at the target, e_o at the nearest obstacle, d = rho_bar_o (rho_max - rho_c) is the
distance to its collision boundary (Eq. (17), (20)), d0 the influence distance. t slides the
vehicle round the obstacle, where attraction and repulsion would otherwise cancel (an obstacle on
the line to the target):

    t = normalise( e_b - (e_b . e_o) e_o  +  b * left(e_o) )

the target's side of the obstacle plus a fixed preference b for the side to the left of it
(e_o turned +90 deg about the body z axis; straight up for a vertical e_o in 3D). The fixed part
keeps the choice from flipping back and forth when the target lies nearly behind the obstacle,
and makes the vehicle work its way round obstacle clusters on one side.

Proportional laws map F to the normalised action (then clipped to [-1, 1]):

    yaw:   a_r = k_psi * atan2(F_y, F_x) - k_r * r_bar
    pitch: a_q = -k_theta * atan2(F_z, sqrt(F_x^2 + F_y^2)) - k_q * q_bar     (3D; positive
           theta lowers the nose, Eq. (1))
    surge: a_u = k_u (u_d - u) / v_max,  u_d = v_cruise * max(F_x / |F|, c_min) * s(d)
           s(d) = min(1, d / d_slow) when an obstacle is detected, else 1 (slow down close to it)

Gains are ``APFGains`` (documented in docs/evaluation.md).
"""

from __future__ import annotations

from dataclasses import dataclass

import torch

from etsac.finite import non_finite
from etsac.sim.config.scenario import ScenarioConfig
from etsac.sim.sensing.state_names import state_names


@dataclass
class APFGains:
    """Gains of the APF controller (units in brackets; a_* are normalised actions)."""

    attraction: float = 1.0  # k_att, magnitude of the attractive unit vector [-]
    repulsion: float = 2.0  # k_rep: f(d) = k_rep (d0/d - 1) [-]
    influence: float = 0.0  # d0 [m]; 0 means the whole detection range, rho_max - rho_c
    tangential: float = 1.0  # k_tan: sideways force as a fraction of f(d) [-]
    side_bias: float = 0.6  # b: weight of the fixed side (e_o turned left) in t [-]
    min_distance: float = 0.05  # d is clamped to at least this [m], keeps f(d) finite
    yaw_gain: float = 2.0  # k_psi [1/rad]
    yaw_rate_damping: float = 0.5  # k_r, on r_bar = r / r_max [-]
    pitch_gain: float = 3.0  # k_theta [1/rad]
    pitch_rate_damping: float = 0.5  # k_q, on q_bar = q / q_max [-]
    cruise_speed: float = 2.0  # v_cruise [m/s]
    surge_gain: float = 2.0  # k_u [-]
    min_speed_fraction: float = 0.25  # c_min: slowest commanded speed when F points sideways [-]
    slow_distance: float = 2.0  # d_slow [m]: u_d scaled by min(1, d / d_slow) when detected; 0: off

    def validate(self) -> APFGains:
        if (bad := non_finite(self)) is not None:
            raise ValueError(f"APFGains.{bad[0]} must be a finite number, got {bad[1]}.")
        for name in ("attraction", "min_distance", "cruise_speed"):
            if not getattr(self, name) > 0:
                raise ValueError(f"APFGains.{name} must be positive, got {getattr(self, name)}.")
        for name in (
            "repulsion",
            "influence",
            "tangential",
            "side_bias",
            "yaw_gain",
            "yaw_rate_damping",
            "pitch_gain",
            "pitch_rate_damping",
            "surge_gain",
        ):
            if getattr(self, name) < 0:
                raise ValueError(f"APFGains.{name} must be non-negative, got {getattr(self, name)}.")
        if not -1 <= self.min_speed_fraction <= 1:
            raise ValueError(f"APFGains.min_speed_fraction must be in [-1, 1], got {self.min_speed_fraction}.")
        if self.slow_distance < 0:
            raise ValueError(f"APFGains.slow_distance must be non-negative, got {self.slow_distance}.")
        return self


def _unit(beta: torch.Tensor | None, alpha: torch.Tensor) -> torch.Tensor:
    """Body-frame unit vector of bearings (beta, alpha): Eq. (7)-(8) inverted; (N,) -> (N, 2|3)."""
    if beta is None:
        return torch.stack((torch.cos(alpha), torch.sin(alpha)), dim=-1)
    cb = torch.cos(beta)
    return torch.stack((cb * torch.cos(alpha), cb * torch.sin(alpha), torch.sin(beta)), dim=-1)


class APFPolicy:
    """States (N, S) -> actions (N, A) in [-1, 1] by the potential field of the module docstring.

    Args:
        scenario: the scenario whose states this controller reads (dim, sensing, vehicle limits).
        gains: ``APFGains``; defaults are the documented ones.
    """

    def __init__(self, scenario: ScenarioConfig, gains: APFGains | None = None):
        self.cfg = scenario
        self.dim = scenario.dim
        self.gains = (gains or APFGains()).validate()
        self.column = {name: i for i, name in enumerate(state_names(self.dim))}
        sensing = scenario.sensing
        self.range = sensing.rho_max - sensing.rho_c  # rho_o of an undetected obstacle, Eq. (17)
        self.influence = self.gains.influence if self.gains.influence > 0 else self.range
        self.v_max = scenario.vehicle.v_max

    def _get(self, state: torch.Tensor, name: str) -> torch.Tensor:
        return state[:, self.column[name]]

    def _angle(self, state: torch.Tensor, name: str) -> torch.Tensor:
        return torch.atan2(self._get(state, f"sin_{name}"), self._get(state, f"cos_{name}"))

    def __call__(self, state: torch.Tensor) -> torch.Tensor:
        g, three_d = self.gains, self.dim == 3
        # What the sensors report, Eq. (16)-(23).
        detected = self._get(state, "E_d") > 0.5
        d = (self._get(state, "rho_o") * self.range).clamp_min(g.min_distance)  # Eq. (20) inverted
        beta_o = self._angle(state, "beta_o") if three_d else None
        beta_b = self._angle(state, "beta_b") if three_d else None
        e_o = _unit(beta_o, self._angle(state, "alpha_o"))
        e_b = _unit(beta_b, self._angle(state, "alpha_b"))
        # Repulsion within the influence distance, and the sideways slide towards the target.
        push = torch.where(
            detected & (d < self.influence), g.repulsion * (self.influence / d - 1.0), torch.zeros_like(d)
        )
        # The target's side of the obstacle, nudged towards a fixed side (e_o turned left) so that
        # the choice does not flip back and forth when the target lies almost behind the obstacle.
        side = e_b - (e_b * e_o).sum(-1, keepdim=True) * e_o + g.side_bias * self._perpendicular(e_o)
        side = side / torch.linalg.vector_norm(side, dim=-1, keepdim=True).clamp_min(1e-12)
        force = g.attraction * e_b + push[:, None] * (g.tangential * side - e_o)
        # Proportional laws.
        heading_error = torch.atan2(force[:, 1], force[:, 0])
        a_r = g.yaw_gain * heading_error - g.yaw_rate_damping * self._get(state, "r")
        alignment = force[:, 0] / torch.linalg.vector_norm(force, dim=-1).clamp_min(1e-12)
        u_desired = g.cruise_speed * alignment.clamp_min(g.min_speed_fraction)
        if g.slow_distance > 0:
            near = torch.where(detected, (d / g.slow_distance).clamp(max=1.0), torch.ones_like(d))
            u_desired = u_desired * near
        a_u = g.surge_gain * (u_desired - self._surge_speed(state)) / self.v_max
        if three_d:
            pitch_error = torch.atan2(force[:, 2], torch.linalg.vector_norm(force[:, :2], dim=-1))
            a_q = -g.pitch_gain * pitch_error - g.pitch_rate_damping * self._get(state, "q")
            action = torch.stack((a_u, a_q, a_r), dim=-1)
        else:
            action = torch.stack((a_u, a_r), dim=-1)
        return action.clamp(-1.0, 1.0)

    def _surge_speed(self, state: torch.Tensor) -> torch.Tensor:
        """Body surge u from the earth-frame velocity terms of Eq. (11)-(12), m/s."""
        sp, cp = self._get(state, "sin_psi"), self._get(state, "cos_psi")
        vx, vy = self._get(state, "v_x"), self._get(state, "v_y")
        if self.dim == 2:
            return (cp * vx + sp * vy) * self.v_max
        st, ct = self._get(state, "sin_theta"), self._get(state, "cos_theta")
        vz = self._get(state, "v_z")
        return (ct * cp * vx + ct * sp * vy - st * vz) * self.v_max  # first column of T1

    def _perpendicular(self, e_o: torch.Tensor) -> torch.Tensor:
        """left(e_o): e_o turned +90 deg about the body z axis (unit; straight up if e_o is vertical)."""
        x, y = e_o[:, 0], e_o[:, 1]
        planar = torch.stack((-y, x), dim=-1)
        norm = torch.linalg.vector_norm(planar, dim=-1, keepdim=True)
        if self.dim == 2:
            return planar / norm.clamp_min(1e-12)
        up = torch.zeros_like(e_o)
        up[:, 2] = 1.0
        turned = torch.cat((planar, torch.zeros_like(x)[:, None]), dim=-1)
        return torch.where(norm > 1e-3, turned / norm.clamp_min(1e-12), up)  # e_o vertical: go over
