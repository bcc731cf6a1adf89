"""Terminal states of Table 1 and each vehicle's outcome.

A = [0, 0] running; [0, 1] step limit reached; [1, 0] left the mission area or collided
(rho <= phi_o + rho_c for any obstacle); [1, 1] reached the target (rho_b <= phi_b) without
collision. When several happen in one step the order is: collision (a static obstacle before a
moving one), out of area, success, step limit -- failure before success is the safe reading
(SPEC section 4, open point), and a terminal state always wins over the step limit.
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
    surface: torch.Tensor,
    moving: torch.Tensor,
    position: torch.Tensor,
    area_max: torch.Tensor,
    rho_target: torch.Tensor,
    target_radius: torch.Tensor,
    step_count: torch.Tensor,
    max_steps: int,
    rho_c: float,
) -> tuple[torch.Tensor, torch.Tensor]:
    """Table 1's A and the outcome code of every vehicle.

    Args:
        surface: (N, K) surface distances rho - phi_o to every obstacle (+inf for empty slots), m.
        moving: (N, K) bool, which obstacles move.
        position: (N, d) vehicle position, m; area_max: (d,) upper corner of the area, m.
        rho_target: (N,) distance to the target centre, m; target_radius: (N,) phi_b, m.
        step_count: (N,) steps taken in the current episode (after this step).
        max_steps: the step limit; rho_c: collision radius, m.

    Returns:
        ``(flags_a, outcome)``: (N, 2) float 0/1 and (N,) int64 ``Outcome`` codes.
    """
    colliding = surface <= rho_c  # rho <= phi_o + rho_c
    hit_static = (colliding & ~moving).any(dim=1)
    hit_moving = (colliding & moving).any(dim=1)
    outside = ((position < 0) | (position > area_max)).any(dim=1)
    reached = rho_target <= target_radius
    timed_out = step_count >= max_steps

    outcome = torch.zeros_like(step_count)
    # Written lowest precedence first, so that each later line overrides the earlier ones.
    outcome = torch.where(timed_out, int(Outcome.timeout), outcome)
    outcome = torch.where(reached, int(Outcome.success), outcome)
    outcome = torch.where(outside, int(Outcome.out_of_area), outcome)
    outcome = torch.where(hit_moving, int(Outcome.collision_moving), outcome)
    outcome = torch.where(hit_static, int(Outcome.collision_static), outcome)

    failed = outcome >= int(Outcome.collision_static)
    failed = failed & (outcome != int(Outcome.timeout))
    success = outcome == int(Outcome.success)
    timeout = outcome == int(Outcome.timeout)
    a0 = (failed | success).to(position.dtype)
    a1 = (success | timeout).to(position.dtype)
    return torch.stack((a0, a1), dim=-1), outcome
