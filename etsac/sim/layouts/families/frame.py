"""Where a family's layouts go: each is turned and moved into the mission area.

The local frame of a layout has x along the start-target line, the start at (-h, 0(, 0)) and the
target centre at (h, 0(, 0)); its world pose is drawn per layout: in 2D a heading of the line uniform
in [-pi, pi) (a multiple of pi/2 for axis-aligned families), in 3D a yaw uniform in [-pi, pi), a
pitch uniform in [-20, 20] deg and a roll about the line uniform in [-pi, pi). The line's midpoint is
uniform where the family's local box (``Family.extent``) keeps ``MARGIN`` m inside the area (the
area's centre where it cannot). Obstacles are then kept or dropped as the area asks (``place``).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import torch

from etsac.sim.layouts.families.family import Uniforms

MARGIN = 5.0  # m: start, target and the family's box stay this far inside the area
PITCH_MAX = math.radians(20.0)  # 3D: the start-target line's pitch is uniform in [-PITCH_MAX, PITCH_MAX]
HEADING_SPREAD = math.radians(30.0)  # the start heading is the line's yaw +- this, uniform


@dataclass
class Frame:
    """World pose of M local frames: ``axes`` (M, d, d), column j the world direction of local axis j;
    ``midpoint`` (M, d) the world position of the local origin, m; ``half_length`` (M,) h, m."""

    axes: torch.Tensor
    midpoint: torch.Tensor
    half_length: torch.Tensor

    def to_world(self, local: torch.Tensor) -> torch.Tensor:
        """(M, K, d) local positions -> world positions, m."""
        return self.midpoint[:, None, :] + torch.einsum("mij,mkj->mki", self.axes, local)

    def rotate(self, local: torch.Tensor) -> torch.Tensor:
        """(M, K, d) local vectors (velocities) -> world vectors."""
        return torch.einsum("mij,mkj->mki", self.axes, local)

    def lateral_range(self, x_local: torch.Tensor, area: torch.Tensor) -> torch.Tensor:
        """2D: (M, 2) the local y of where the line x = ``x_local`` (M,) leaves the area [0, area] (d,)."""
        point = self.midpoint + x_local[:, None] * self.axes[:, :, 0]
        direction = self.axes[:, :, 1]
        safe = torch.where(direction.abs() > 1e-9, direction, torch.ones_like(direction))
        a, b = (0 - point) / safe, (area - point) / safe
        low = torch.where(direction.abs() > 1e-9, torch.minimum(a, b), torch.full_like(a, -math.inf))
        high = torch.where(direction.abs() > 1e-9, torch.maximum(a, b), torch.full_like(a, math.inf))
        return torch.stack((low.max(dim=1).values, high.min(dim=1).values), dim=1)


def draw_frame(
    u: Uniforms, half_length: torch.Tensor, extent: tuple[float, float], area: torch.Tensor, axis_aligned: bool
) -> Frame:
    """Draw the world pose of M local frames.

    half_length: (M,) h, m. extent: (behind, lateral), m: the family's local box is
    [-h, h + behind] x [-lateral, lateral] (x [-lateral, lateral]). area: (d,) the area's upper corner.
    """
    dim = area.shape[0]
    yaw = u.between(-math.pi, math.pi)
    if axis_aligned:
        yaw = torch.floor((yaw + math.pi) / (math.pi / 2)).clamp(max=3) * (math.pi / 2)
    cy, sy = torch.cos(yaw), torch.sin(yaw)
    zero = torch.zeros_like(yaw)
    if dim == 2:
        axes = torch.stack((torch.stack((cy, sy), -1), torch.stack((-sy, cy), -1)), dim=-1)  # columns e1, e2
    else:
        pitch, roll = u.between(-PITCH_MAX, PITCH_MAX), u.between(-math.pi, math.pi)
        cp, sp = torch.cos(pitch), torch.sin(pitch)
        e1 = torch.stack((cp * cy, cp * sy, sp), -1)
        side = torch.stack((-sy, cy, zero), -1)
        up = torch.linalg.cross(e1, side)
        cr, sr = torch.cos(roll)[:, None], torch.sin(roll)[:, None]
        axes = torch.stack((e1, cr * side + sr * up, -sr * side + cr * up), dim=-1)
    behind, lateral = extent
    half = torch.stack((half_length + behind / 2, *([torch.full_like(half_length, lateral)] * (dim - 1))), -1)
    centre_offset = (behind / 2) * axes[:, :, 0]  # the box's centre from the midpoint, (M, d)
    reach = (axes.abs() * half[:, None, :]).sum(dim=-1)  # (M, d) half-extent of the turned box per axis
    low = MARGIN + reach - centre_offset
    high = area - MARGIN - reach - centre_offset
    # Start and target alone must fit; where the whole box cannot, the box's centre is the area's.
    line_reach = half_length[:, None] * axes[:, :, 0].abs()
    fallback = (area / 2 - centre_offset).clamp(MARGIN + line_reach, area - MARGIN - line_reach)
    spread = u.take(dim)
    midpoint = torch.where(high >= low, low + spread * (high - low), fallback)
    return Frame(axes, midpoint, half_length)


def start_pose(u: Uniforms, frame: Frame) -> tuple[torch.Tensor, torch.Tensor]:
    """The start position (M, d) and start pose ``start_eta`` (M, 3|5): facing the target's line
    +- ``HEADING_SPREAD`` (pitch 0 in 3D)."""
    e1 = frame.axes[:, :, 0]
    start = frame.midpoint - frame.half_length[:, None] * e1
    heading = torch.atan2(e1[:, 1], e1[:, 0]) + u.between(-HEADING_SPREAD, HEADING_SPREAD)
    heading = torch.remainder(heading + math.pi, 2 * math.pi) - math.pi
    if start.shape[1] == 3:
        eta = torch.cat((start, torch.zeros_like(heading)[:, None], heading[:, None]), dim=1)
    else:
        eta = torch.cat((start, heading[:, None]), dim=1)
    return start, eta


def place(
    center: torch.Tensor,
    radius: torch.Tensor,
    velocity: torch.Tensor,
    active: torch.Tensor,
    start: torch.Tensor,
    target: torch.Tensor,
    target_radius: float,
    area: torch.Tensor,
    start_clearance: float,
    target_clearance: float,
) -> tuple[torch.Tensor, torch.Tensor]:
    """Fit world obstacles (M, K, ...) to the area: moving ones are moved wholly inside it (their walls
    reflect them), static ones whose centre lies outside are dropped, and so is any obstacle closer
    than ``start_clearance`` to the start or ``target_clearance`` to the target's surface (m).

    Returns the new ``(center, active)``.
    """
    moving = (velocity != 0).any(dim=-1)
    low = radius[..., None]
    clamped = torch.minimum(torch.maximum(center, low), area - low)
    center = torch.where(moving[..., None], clamped, center)
    inside = ((center >= 0) & (center <= area)).all(dim=-1)
    clear_start = torch.linalg.vector_norm(center - start[:, None, :], dim=-1) - radius >= start_clearance
    to_target = torch.linalg.vector_norm(center - target[:, None, :], dim=-1) - radius - target_radius
    return center, active & inside & clear_start & (to_target >= target_clearance)
