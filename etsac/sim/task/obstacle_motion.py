"""Obstacle motion: constant velocity, reflected at the walls of the mission area.

The paper's moving obstacles keep a constant velocity (Sec. 4.2, Figs. 11-12) but it does not say
what happens at the edge of the area. With ``disturbance.obstacles.turn_rate_std`` > 0 (not in the
paper) their heading also follows a random walk (``turn``), at constant speed. etsac reflects them specularly:
when a sphere (circle in
2D) would cross a wall, its centre is mirrored about the plane ``radius`` inside that wall and the
velocity component normal to it flips sign. Speed is conserved and every obstacle stays entirely
inside the area. Static obstacles have zero velocity and never move.
"""

from __future__ import annotations

import torch


def move_obstacles(
    center: torch.Tensor,
    velocity: torch.Tensor,
    radius: torch.Tensor,
    area_max: torch.Tensor,
    dt: float,
) -> tuple[torch.Tensor, torch.Tensor]:
    """Advance obstacles by ``dt`` seconds with reflection at the area's walls.

    Args:
        center: (..., d) obstacle centres, m, earth frame (d = 2 or 3), e.g. (N, K, d) or (N, d).
        velocity: (..., d) velocities, m/s.
        radius: (...) radii phi_o, m.
        area_max: (d,) upper corner of the area [x_max, y_max(, z_max)]; the lower corner is 0.
        dt: time step, s.

    Returns:
        ``(center, velocity)`` after the step, same shapes. Assumes |velocity| * dt is smaller
        than the free width of the area (one reflection per wall per step at most).
    """
    low = radius[..., None]  # (N, K, 1): lowest admissible centre coordinate
    high = area_max - low  # (N, K, d): highest admissible centre coordinate
    moved = center + velocity * dt
    below = (moved < low) & (velocity < 0)  # only a body moving towards a wall reflects,
    above = (moved > high) & (velocity > 0)  # so a static obstacle never moves
    moved = torch.where(below, 2.0 * low - moved, moved)
    moved = torch.where(above, 2.0 * high - moved, moved)
    velocity = torch.where(below | above, -velocity, velocity)
    return moved, velocity


def turn(velocity: torch.Tensor, angle: torch.Tensor) -> torch.Tensor:
    """Rotate obstacle velocities (M, d) about the vertical axis by ``angle`` (M,) rad; speed and the
    vertical component are kept. Used for the random walk of heading of turning obstacles."""
    c, s = torch.cos(angle), torch.sin(angle)
    vx, vy = velocity[:, 0], velocity[:, 1]
    turned = [c * vx - s * vy, s * vx + c * vy]
    if velocity.shape[-1] == 3:
        turned.append(velocity[:, 2])
    return torch.stack(turned, dim=-1)
