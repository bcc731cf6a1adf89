"""Settings of the oracle: planner, path follower, check and step limit (none are the paper's)."""

from __future__ import annotations

import math
from dataclasses import dataclass


@dataclass
class OracleConfig:
    """How the oracle plans, drives and checks a layout.

    The required clearance is ``rho_c + margin`` from every obstacle surface (rho_c: the scenario's
    collision radius). The planner inflates obstacles by that plus a buffer, trying ``buffers`` in
    order until the follower passes; the last buffer should be 0.
    """

    margin: float = 0.5  # m beyond rho_c that the oracle keeps from every surface
    resolution_2d: float = 0.25  # m, grid cell side in 2D
    resolution_3d: float = 0.5  # m, grid cell side in 3D (10^6 cells over 50^3 m)
    buffers: tuple[float, ...] = (1.0, 0.5, 0.25, 0.0)  # m, extra inflation of the planner, tried in order
    # m: corners move up to this far to where their clearance is largest (etsac.sim.planning.shortening).
    # Off in 3D: there it made the slowly pitching follower fail more often (1 of 20 random corridor
    # layouts against none) and passed no more layouts.
    centring_2d: float = 1.0
    centring_3d: float = 0.0
    cruise_speed: float = 2.0  # m/s, the follower's surge set point on straight segments
    lookahead: float = 2.5  # m, the least look-ahead distance of pure pursuit
    lookahead_time: float = 1.25  # s: the look-ahead grows to speed * lookahead_time
    heading_gain: float = 2.0  # 1/s: desired turn rate per rad of heading error
    speed_cosine_power: float = 3.0  # surge set point ~ cos(heading error or bend ahead) ** this (slow in turns)
    corner_preview: float = 4.0  # m: the bend ahead is the path's turn between 0.5 m and this far ahead
    pitch_gain: float = 1.0  # 1/s: desired pitch rate per rad of pitch error (3D)
    pitch_limit: float = 1.0  # rad, the largest pitch the follower asks for (3D; paths are at most 54.7 deg steep)
    speed_fractions: tuple[float, ...] = (1.0, 0.6, 0.3, 0.0)  # of cruise_speed, the speeds tried near movers
    horizon: float = 4.0  # s over which movers' known motion is predicted
    mover_buffer: float = 0.5  # m kept beyond the required clearance in the movers' prediction
    step_limit_factor: float = 3.0  # the benchmark's step limit is ceil(factor * OT / control period)

    def validate(self) -> OracleConfig:
        """Raise ``ValueError`` naming the field and the fix when a value is out of range; returns self."""

        def need(ok: bool, message: str) -> None:
            if not ok:
                raise ValueError(f"oracle: {message}")

        for name in ("margin", "mover_buffer", "centring_2d", "centring_3d"):
            value = getattr(self, name)
            need(math.isfinite(value) and value >= 0, f"{name} must be a finite number >= 0 m, got {value}.")
        for name in (
            "resolution_2d",
            "resolution_3d",
            "cruise_speed",
            "lookahead",
            "lookahead_time",
            "corner_preview",
            "heading_gain",
            "speed_cosine_power",
            "pitch_gain",
            "pitch_limit",
            "horizon",
        ):
            value = getattr(self, name)
            need(math.isfinite(value) and value > 0, f"{name} must be a positive finite number, got {value}.")
        need(
            len(self.buffers) >= 1 and all(math.isfinite(b) and b >= 0 for b in self.buffers),
            f"buffers must be a non-empty list of numbers >= 0 m, got {list(self.buffers)}.",
        )
        need(
            len(self.speed_fractions) >= 1 and all(0 <= f <= 1 for f in self.speed_fractions),
            f"speed_fractions must be a non-empty list of numbers in [0, 1], got {list(self.speed_fractions)}.",
        )
        need(
            math.isfinite(self.step_limit_factor) and self.step_limit_factor >= 1,
            f"step_limit_factor must be at least 1 (a step limit shorter than the oracle's own time), "
            f"got {self.step_limit_factor}.",
        )
        return self

    def resolution(self, dim: int) -> float:
        """The grid's cell side in ``dim`` dimensions, m."""
        return self.resolution_3d if dim == 3 else self.resolution_2d

    def centring(self, dim: int) -> float:
        """How far corners move towards more clearance in ``dim`` dimensions, m."""
        return self.centring_3d if dim == 3 else self.centring_2d


def step_limit(driven_length: float, v_max: float, control_period: float, factor: float = 3.0) -> int:
    """The benchmark's step limit ceil(factor * OT / control_period), OT = driven_length / v_max (s).

    driven_length: the oracle follower's driven path length, m; v_max: m/s; control_period: s.
    """
    optimal_time = driven_length / v_max
    return max(1, math.ceil(factor * optimal_time / control_period - 1e-9))
