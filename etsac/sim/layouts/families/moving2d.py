"""The 2D families with moving obstacles: crossing traffic, head-on pairs, a convoy, a cup with a
mover. Speeds are fractions (``speed``) of the scenario's top mover speed ``layout.moving_speed[1]``;
movers keep a constant velocity and reflect at the area's walls (``etsac.sim.task.obstacle_motion``).
Movers are timed to meet the vehicle: one that crosses the line at x starts where it reaches the line
when a vehicle at ``MEET_SPEED`` of v_max would.
"""

from __future__ import annotations

import torch

from etsac.sim.layouts.families import shapes
from etsac.sim.layouts.families.family import Context, LocalLayout, Uniforms
from etsac.sim.layouts.families.static2d import ARM_RADIUS, cup_shape, ends, polyline, xy

MEET_SPEED = 0.6  # fraction of v_max at which the timing assumes the vehicle travels


def _stations(u: Uniforms, h: torch.Tensor, count: int, first: float, last: float) -> torch.Tensor:
    """(M, count) local x of ``count`` stations evenly from -h + first to h - last, each jittered by a
    third of their spacing."""
    k = torch.arange(count, dtype=h.dtype, device=h.device)
    span = (2 * h - first - last)[:, None]
    step = span / max(count, 1)
    return -h[:, None] + first + (k + 0.5) * step + (u.take(count) - 0.5) * step / 1.5


def crossing(u: Uniforms, p: dict, ctx: Context) -> LocalLayout:
    """``count`` movers crossing the line at right angles, at ``speed`` of the top mover speed, each
    timed to cross where the vehicle would be (+- 3 m); radii in the scenario's moving range."""
    h, count = ctx.half_length, int(p["count"])
    x = _stations(u, h, count, 8.0, 6.0)
    speed = p["speed"] * ctx.mover_speed_max
    direction = torch.where(u.take(count) < 0.5, -1.0, 1.0).to(h.dtype)
    meet = (x + h[:, None]) / (MEET_SPEED * ctx.v_max)
    y = -direction * speed * meet + u.between(-3.0, 3.0, count)
    center = torch.stack((x, y), -1)
    velocity = torch.stack((torch.zeros_like(x), direction * speed), -1)
    radius = u.between(*p["radius"], count)
    active = torch.ones(x.shape, dtype=torch.bool, device=h.device)
    return LocalLayout(center, radius, velocity, active, 2 * h * 1.2)


def head_on(u: Uniforms, p: dict, ctx: Context) -> LocalLayout:
    """``pairs`` pairs of movers side by side, ``gap`` m apart (surfaces), on the line and coming
    head-on towards the start at ``speed`` of the top mover speed."""
    h, pairs = ctx.half_length, int(p["pairs"])
    x = _stations(u, h, pairs, 12.0, 5.0)
    radius = p["radius"]
    y = u.between(-1.0, 1.0, pairs)
    offset = p["gap"] / 2 + radius
    center = torch.cat((torch.stack((x, y - offset), -1), torch.stack((x, y + offset), -1)), dim=1)
    speed = p["speed"] * ctx.mover_speed_max
    velocity = torch.zeros_like(center)
    velocity[..., 0] = -speed
    active = torch.ones(center.shape[:2], dtype=torch.bool, device=h.device)
    return LocalLayout(center, torch.full_like(active, radius, dtype=h.dtype), velocity, active, 2 * h * 1.2)


CONVOY_RADIUS = 2.0  # m
CONVOY_SPACING = 3.0  # m between members' centres (they overlap)
CONVOY_SIDE = 18  # members per side of the gap at most (54 m)


def convoy(u: Uniforms, p: dict, ctx: Context) -> LocalLayout:
    """A moving wall across the area: members of radius ``CONVOY_RADIUS`` from one side of the area
    to the other, one gap of ``gap_width`` m at ``gap_position`` (0: on the line, 1: at the end), all
    moving towards the start at ``speed`` of the top mover speed. The family is axis-aligned, so the
    members reach a wall of the area together and turn there together."""
    h = ctx.half_length
    x = u.between(-2.0, 4.0)
    low, high = ctx.lateral_range(x).unbind(-1)
    low, high = low + CONVOY_RADIUS, high - CONVOY_RADIUS  # members wholly inside
    width = p["gap_width"]
    side = u.sign()
    reach = torch.where(side > 0, high, -low) - width / 2 - CONVOY_RADIUS
    y_gap = side * u.between(*p["gap_position"]) * reach.clamp_min(0)
    upper = shapes.segment(xy(x, y_gap + width / 2 + CONVOY_RADIUS), xy(x, high), CONVOY_SPACING, CONVOY_SIDE)
    lower = shapes.segment(xy(x, y_gap - width / 2 - CONVOY_RADIUS), xy(x, low), CONVOY_SPACING, CONVOY_SIDE)
    center, active = shapes.stack(upper, lower)
    velocity = torch.zeros_like(center)
    velocity[..., 0] = -p["speed"] * ctx.mover_speed_max
    radius = torch.full(active.shape, CONVOY_RADIUS, dtype=h.dtype, device=h.device)
    start, target = ends(ctx)
    return LocalLayout(center, radius, velocity, active, polyline(start, xy(x, y_gap), target) * 1.3)


def cup_mover(u: Uniforms, p: dict, ctx: Context) -> LocalLayout:
    """A cup facing the start (``depth``, ``mouth``, as the cup family) and one mover of radius
    2.5 m patrolling across its mouth, 3 m in front of it, at ``speed`` of the top mover speed."""
    center, active, length, mouth_x = cup_shape(u, ctx, p["depth"], p["mouth"])
    h = ctx.half_length
    side = u.sign()
    mover = torch.stack((mouth_x - 3.0, side * u.between(6.0, 10.0)), -1)[:, None, :]
    speed = p["speed"] * ctx.mover_speed_max
    mover_velocity = torch.stack((torch.zeros_like(h), -side * speed), -1)[:, None, :]
    radius = torch.cat((torch.full(active.shape, ARM_RADIUS, dtype=h.dtype), torch.full_like(h, 2.5)[:, None]), 1)
    center = torch.cat((center, mover), 1)
    velocity = torch.cat((torch.zeros_like(center[:, :-1]), mover_velocity), 1)
    active = torch.cat((active, torch.ones_like(active[:, :1])), 1)
    return LocalLayout(center, radius, velocity, active, length * 1.2)
