"""The 2D static families: forest, wall with one gap, offset walls, cup facing the start, V pocket,
target in a bay, corridor. Local frame and conventions: ``etsac.sim.layouts.families.family``.

Walls are rows of overlapping circles of radius ``WALL_RADIUS`` at ``WALL_RADIUS`` apart: a row that
runs out of the area keeps its circles whose centre is inside, and the last of them then reaches past
the boundary, so a wall the area clips leaves no passage at its end. Cups, pockets and bays are rows
of ``ARM_RADIUS`` circles at ``ARM_RADIUS`` apart. Gaps and mouths are widths between surfaces.
"""

from __future__ import annotations

import math

import torch

from etsac.sim.layouts.families import shapes
from etsac.sim.layouts.families.family import Context, LocalLayout, Uniforms

WALL_RADIUS = 3.0  # m
WALL_RAY = 22  # circles per half-wall: 66 m, more than any wall inside a 50 m area needs
ARM_RADIUS = 1.5  # m
ROUND = 2.5  # m kept between a reference path and the surfaces it passes
# Forests and corridors have no path known from their construction: their reference length is the
# straight line times these (at or above the oracle's driven length in most layouts: docs/benchmark.md).
FOREST_DETOUR = 1.8
CORRIDOR_DETOUR = 1.4
# Through gaps the driven path is longer than the polyline through their centres (turns).
WALL_DETOUR = 1.1
OFFSET_WALLS_DETOUR = 1.15


def _local(center, active, radius, path_length, velocity=None) -> LocalLayout:
    if not torch.is_tensor(radius):
        radius = torch.full(active.shape, float(radius), dtype=center.dtype, device=center.device)
    velocity = torch.zeros_like(center) if velocity is None else velocity
    return LocalLayout(center, radius, velocity, active, path_length)


def _without_first(part):
    """A ``(center, active)`` row without its first circle (shared with the row it joins)."""
    center, active = part
    active = active.clone()
    active[:, 0] = False
    return center, active


def polyline(*points: torch.Tensor) -> torch.Tensor:
    """(M,) length of the polyline through ``points`` (each (M, d)), m."""
    return sum(torch.linalg.vector_norm(b - a, dim=-1) for a, b in zip(points[:-1], points[1:]))


def ends(ctx: Context) -> tuple[torch.Tensor, torch.Tensor]:
    """The start (M, 2) and target centre (M, 2) in the local frame."""
    h = ctx.half_length
    zero = torch.zeros_like(h)
    return torch.stack((-h, zero), -1), torch.stack((h, zero), -1)


def xy(x, y) -> torch.Tensor:
    x, y = torch.broadcast_tensors(torch.as_tensor(x), torch.as_tensor(y))
    return torch.stack((x, y), -1)


def wall_with_gap(x, y_gap, width, dtype):
    """A wall along local y at x (M,) with one gap of ``width`` (M,) m between surfaces centred at
    ``y_gap`` (M,): two rays of ``WALL_RAY`` circles running outward from the gap's edges."""
    edge = y_gap + width / 2 + WALL_RADIUS
    other = y_gap - width / 2 - WALL_RADIUS
    up = torch.tensor([0.0, 1.0], dtype=dtype, device=x.device)
    return shapes.stack(
        shapes.ray(xy(x, edge), up, WALL_RADIUS, WALL_RAY), shapes.ray(xy(x, other), -up, WALL_RADIUS, WALL_RAY)
    )


def gap_position(u: Uniforms, ctx: Context, x, width, fraction) -> torch.Tensor:
    """Local y of a gap in the wall at x (M,): ``fraction`` (M,) of the way from the start-target
    line (0) to the wall's end at the area boundary (1), on a random side; the gap's far edge stays a
    wall circle inside the area."""
    low, high = ctx.lateral_range(x).unbind(-1)
    side = u.sign()
    reach = torch.where(side > 0, high, -low) - width / 2 - WALL_RADIUS  # farthest admissible |y_gap|
    return side * fraction * reach.clamp_min(0)


def _clear_of_ends(ctx: Context, dim: int):
    """``keep`` for ``shapes.scatter``: candidates clear of the start (4 m) and the target (1 m)."""
    h = ctx.half_length
    zero = [torch.zeros_like(h)] * (dim - 1)
    start, target = torch.stack((-h, *zero), -1), torch.stack((h, *zero), -1)

    def keep(c, r):
        clear_start = torch.linalg.vector_norm(c - start[:, None], dim=-1) - r >= 4.0
        return clear_start & (torch.linalg.vector_norm(c - target[:, None], dim=-1) - r - 2.0 >= 1.0)

    return keep


def forest(u: Uniforms, p: dict, ctx: Context) -> LocalLayout:
    """``count`` trees of radii in ``radius`` scattered between start and target (x in [-h + 4, h - 2],
    |y| <= 20 m), no two closer than ``narrowest_gap`` m (``shapes.scatter``)."""
    h = ctx.half_length
    low, high = xy(-h + 4.0, torch.full_like(h, -20.0)), xy(h - 2.0, torch.full_like(h, 20.0))
    center, radius, active = shapes.scatter(
        u, low, high, int(p["count"]), p["radius"], p["narrowest_gap"], _clear_of_ends(ctx, 2)
    )
    return _local(center, active, radius, 2 * h * FOREST_DETOUR)


def wall_gap(u: Uniforms, p: dict, ctx: Context) -> LocalLayout:
    """One wall across the area, near the middle of the line, with one gap of ``gap_width`` m at
    ``gap_position`` (0: on the line, 1: at the wall's end) on a random side."""
    h = ctx.half_length
    x = u.between(-3.0, 3.0)
    width = torch.full_like(h, p["gap_width"])
    y_gap = gap_position(u, ctx, x, width, u.between(*p["gap_position"]))
    center, active = wall_with_gap(x, y_gap, width, h.dtype)
    start, target = ends(ctx)
    return _local(center, active, WALL_RADIUS, polyline(start, xy(x, y_gap), target) * WALL_DETOUR)


def offset_walls(u: Uniforms, p: dict, ctx: Context) -> LocalLayout:
    """Two parallel walls ``wall_distance`` m apart (centre lines), each with a gap of ``gap_width`` m,
    the gaps ``gap_offset`` m apart across the line (on opposite sides of it where they fit)."""
    h = ctx.half_length
    middle = u.between(-2.0, 2.0)
    x1, x2 = middle - p["wall_distance"] / 2, middle + p["wall_distance"] / 2
    width = torch.full_like(h, p["gap_width"])
    side = u.sign()
    shift = u.between(-1.0, 1.0)
    walls, gaps = [], []
    for x, sign in ((x1, side), (x2, -side)):
        low, high = ctx.lateral_range(x).unbind(-1)
        y = (sign * p["gap_offset"] / 2 + shift).clamp(low + width / 2 + WALL_RADIUS, high - width / 2 - WALL_RADIUS)
        walls.append(wall_with_gap(x, y, width, h.dtype))
        gaps.append(xy(x, y))
    center, active = shapes.stack(*walls)
    start, target = ends(ctx)
    return _local(center, active, WALL_RADIUS, polyline(start, gaps[0], gaps[1], target) * OFFSET_WALLS_DETOUR)


def cup_shape(u: Uniforms, ctx: Context, depth: float, mouth: float):
    """A cup of ``ARM_RADIUS`` circles, its mouth (``mouth`` m between the arms' surfaces) towards the
    start, its bottom at x in [2, 5] m; returns (center, active, reference path length, mouth x)."""
    bottom, y_c = u.between(2.0, 5.0), u.between(-1.5, 1.5)
    arm_y = mouth / 2 + ARM_RADIUS
    spacing = ARM_RADIUS
    arm_slots = math.ceil(depth / spacing) + 1
    base_slots = math.ceil(2 * arm_y / spacing) + 1
    left = shapes.segment(xy(bottom, y_c - arm_y), xy(bottom - depth, y_c - arm_y), spacing, arm_slots)
    right = shapes.segment(xy(bottom, y_c + arm_y), xy(bottom - depth, y_c + arm_y), spacing, arm_slots)
    base = shapes.segment(xy(bottom, y_c - arm_y), xy(bottom, y_c + arm_y), spacing, base_slots)
    center, active = shapes.stack(_without_first(left), _without_first(right), base)  # corners once
    start, target = ends(ctx)
    side = u.sign()
    out = y_c + side * (arm_y + ARM_RADIUS + ROUND)
    length = polyline(start, xy(bottom - depth - ROUND, out), xy(bottom + ARM_RADIUS + ROUND, out), target)
    return center, active, length, bottom - depth


def cup(u: Uniforms, p: dict, ctx: Context) -> LocalLayout:
    """A cup facing the start: ``depth`` m deep, ``mouth`` m wide; the target behind its bottom."""
    center, active, length, _ = cup_shape(u, ctx, p["depth"], p["mouth"])
    return _local(center, active, ARM_RADIUS, length)


def v_pocket(u: Uniforms, p: dict, ctx: Context) -> LocalLayout:
    """Two arms of ``arm_length`` m meeting at an apex between start and target, opening towards the
    start at ``opening`` degrees."""
    h = ctx.half_length
    apex = xy(u.between(3.0, 6.0), u.between(-1.5, 1.5))
    half = math.radians(p["opening"]) / 2
    length = p["arm_length"]
    slots = math.ceil(length / ARM_RADIUS) + 1
    tips = [apex + length * torch.tensor([-math.cos(half), s * math.sin(half)], dtype=h.dtype) for s in (-1, 1)]
    arms = [shapes.segment(apex, tip, ARM_RADIUS, slots) for tip in tips]
    center, active = shapes.stack(arms[0], _without_first(arms[1]))  # the apex once
    start, target = ends(ctx)
    side = u.sign()
    out = apex[:, 1] + side * (length * math.sin(half) + ARM_RADIUS + ROUND)
    tip_x = apex[:, 0] - length * math.cos(half)
    path = polyline(start, xy(tip_x - ROUND, out), xy(apex[:, 0] + ARM_RADIUS + ROUND, out), target)
    return _local(center, active, ARM_RADIUS, path)


def bay(u: Uniforms, p: dict, ctx: Context) -> LocalLayout:
    """The target inside a bay whose mouth faces away from the start: a wall in front of the target,
    reaching ``shield`` m beyond the arms on either side, and two arms ``depth`` m long past it,
    ``mouth`` m apart (surfaces)."""
    h = ctx.half_length
    front = h - (2.0 + 1.5 + ARM_RADIUS + 1.0)  # target radius 2 m, 1.5 m water, the arm, 1 m more
    arm_y = p["mouth"] / 2 + ARM_RADIUS
    depth = p["depth"]
    spacing = ARM_RADIUS
    arm_slots = math.ceil(depth / spacing) + 1
    shield = p["shield"]
    base_slots = math.ceil(2 * (arm_y + shield) / spacing) + 1
    zero = torch.zeros_like(h)
    left = shapes.segment(xy(front, zero - arm_y), xy(front + depth, zero - arm_y), spacing, arm_slots)
    right = shapes.segment(xy(front, zero + arm_y), xy(front + depth, zero + arm_y), spacing, arm_slots)
    base = shapes.segment(xy(front, zero - arm_y - shield), xy(front, zero + arm_y + shield), spacing, base_slots)
    center, active = shapes.stack(left, right, base)
    start, target = ends(ctx)
    out = u.sign() * (arm_y + shield + ARM_RADIUS + ROUND)
    back = front + depth + ARM_RADIUS + ROUND
    path = polyline(start, xy(front - ROUND, out), xy(back, out), xy(back, zero), target)
    path = path + 2 * shield  # round the shield and back
    return _local(center, active, ARM_RADIUS, path)


def corridor(u: Uniforms, p: dict, ctx: Context) -> LocalLayout:
    """``count`` circles of radii in ``radius`` near the line (the corridor task's placement: a point
    of the line's middle 70 % plus a lateral offset of at most ``halfwidth`` m), no two closer than
    ``narrowest_gap`` m (``shapes.scatter``)."""
    h = ctx.half_length
    width = torch.full_like(h, p["halfwidth"])
    low, high = xy(-0.7 * h, -width), xy(0.7 * h, width)
    center, radius, active = shapes.scatter(
        u, low, high, int(p["count"]), p["radius"], p["narrowest_gap"], _clear_of_ends(ctx, 2)
    )
    return _local(center, active, radius, 2 * h * CORRIDOR_DETOUR)
