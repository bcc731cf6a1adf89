"""Terminal states of Table 1 and each vehicle's outcome.

A = [0, 0] running; [0, 1] step limit reached; [1, 0] left the mission area or collided
(rho <= phi_o + rho_c for any obstacle); [1, 1] reached the target (rho_b <= phi_b) without
collision. When several happen in one step the order is: collision (a static obstacle before a
moving one), out of area, success, step limit -- failure before success is the safe reading
(an open point: docs/environment.md), and a terminal state always wins over the step limit.
"""

from __future__ import annotations

from enum import IntEnum

import torch


class Outcome(IntEnum):
    """How an episode ended (``running`` while it has not)."""

    running = 0
    success = 1
    collision_static = 2
    collision_moving = 3
    out_of_area = 4
    timeout = 5


def terminal_flags(
    hit_static: torch.Tensor,
    hit_moving: torch.Tensor,
    outside: torch.Tensor,
    reached: torch.Tensor,
    timed_out: torch.Tensor,
    dtype=torch.float32,
) -> tuple[torch.Tensor, torch.Tensor]:
    """Table 1's A and the outcome code of every vehicle, with the precedence of the module doc.

    Args:
        hit_static, hit_moving: (N,) bool, within rho_c of a static / moving obstacle's surface.
        outside: (N,) bool, left the mission area. reached: (N,) bool, rho_b <= phi_b.
        timed_out: (N,) bool, the step limit is reached. dtype: floating dtype of A.

    Returns:
        ``(flags_a, outcome)``: (N, 2) float 0/1 and (N,) int64 ``Outcome`` codes.
    """
    outcome = torch.zeros(hit_static.shape, dtype=torch.int64, device=hit_static.device)
    # Written lowest precedence first, so that each later line overrides the earlier ones.
    outcome = torch.where(timed_out, int(Outcome.timeout), outcome)
    outcome = torch.where(reached, int(Outcome.success), outcome)
    outcome = torch.where(outside, int(Outcome.out_of_area), outcome)
    outcome = torch.where(hit_moving, int(Outcome.collision_moving), outcome)
    outcome = torch.where(hit_static, int(Outcome.collision_static), outcome)
    success = outcome == int(Outcome.success)
    timeout = outcome == int(Outcome.timeout)
    failed = (outcome >= int(Outcome.collision_static)) & ~timeout
    a0 = (failed | success).to(dtype)
    a1 = (success | timeout).to(dtype)
    return torch.stack((a0, a1), dim=-1), outcome


def left_area(position: tuple[torch.Tensor, ...], area_max: tuple[float, ...]) -> torch.Tensor:
    """(N,) bool: the position (columns, m) lies outside the box [0, area_max]."""
    outside = torch.zeros(position[0].shape, dtype=torch.bool, device=position[0].device)
    for coordinate, upper in zip(position, area_max):
        outside = outside | (coordinate < 0) | (coordinate > upper)
    return outside
