"""The 3D families: a wall of spheres with a hole, offset double walls, a bowl facing the start, a 3D
forest, crossing traffic. Local frame: x along the start-target line, (y, z) across it
(``etsac.sim.layouts.families.family``); the frame's roll turns the (y, z) plane at random.

Walls are square grids of spheres whose radius exceeds half the grid's diagonal (so no gap is left
between four neighbours); a hole removes every sphere whose surface comes within ``hole_width / 2``
of the hole's axis, so a disc of that diameter is clear.
"""

from __future__ import annotations

import math

import torch

from etsac.sim.layouts.families import shapes
from etsac.sim.layouts.families.family import Context, LocalLayout, Uniforms
from etsac.sim.layouts.families.moving2d import MEET_SPEED
from etsac.sim.layouts.families.static2d import FOREST_DETOUR, WALL_DETOUR, _clear_of_ends

ROUND = 3.0  # m kept between a reference path and the surfaces it passes


def ends3(ctx: Context) -> tuple[torch.Tensor, torch.Tensor]:
    h = ctx.half_length
    zero = torch.zeros_like(h)
    return torch.stack((-h, zero, zero), -1), torch.stack((h, zero, zero), -1)


def xyz(x, y, z) -> torch.Tensor:
    return torch.stack(torch.broadcast_tensors(torch.as_tensor(x), torch.as_tensor(y), torch.as_tensor(z)), -1)


def polyline(*points: torch.Tensor) -> torch.Tensor:
    return sum(torch.linalg.vector_norm(b - a, dim=-1) for a, b in zip(points[:-1], points[1:]))


def holed_wall(x, hole, p: dict, dtype):
    """A square wall of spheres at local x (M,), half-size ``half_size``, grid ``spacing``, sphere
    ``sphere_radius``; ``hole`` (M, 2) the (y, z) of the hole's axis, ``hole_width`` its clear diameter."""
    spacing, radius, half = p["spacing"], p["sphere_radius"], p["half_size"]
    n = math.floor(2 * half / spacing) + 1
    axis = torch.arange(n, dtype=dtype, device=x.device) * spacing - (n - 1) * spacing / 2
    yy, zz = torch.meshgrid(axis, axis, indexing="ij")
    plane = torch.stack((yy.reshape(-1), zz.reshape(-1)), -1)  # (K, 2)
    keep = torch.linalg.vector_norm(plane[None] - hole[:, None, :], dim=-1) >= p["hole_width"] / 2 + radius
    center = torch.cat((x[:, None, None].expand(-1, plane.shape[0], 1), plane[None].expand(x.shape[0], -1, -1)), -1)
    return center, keep


def _direction(u: Uniforms) -> torch.Tensor:
    angle = u.between(-math.pi, math.pi)
    return torch.stack((torch.cos(angle), torch.sin(angle)), -1)


def wall_hole(u: Uniforms, p: dict, ctx: Context) -> LocalLayout:
    """A square wall of spheres across the line with one hole ``hole_width`` m wide whose axis lies
    ``hole_offset`` m from the line, in a random direction."""
    h = ctx.half_length
    x = u.between(-2.0, 2.0)
    hole = _direction(u) * u.between(*p["hole_offset"])[:, None]
    center, active = holed_wall(x, hole, p, h.dtype)
    start, target = ends3(ctx)
    through = torch.cat((x[:, None], hole), -1)  # the driven path is longer than through the hole's centre
    radius = torch.full(active.shape, p["sphere_radius"], dtype=h.dtype, device=h.device)
    return LocalLayout(center, radius, torch.zeros_like(center), active, polyline(start, through, target) * WALL_DETOUR)


def offset_walls3d(u: Uniforms, p: dict, ctx: Context) -> LocalLayout:
    """Two such walls ``wall_distance`` m apart, holes of ``hole_width`` m ``hole_offset`` m apart
    across the line (on opposite sides of it)."""
    h = ctx.half_length
    middle = u.between(-2.0, 2.0)
    direction = _direction(u)
    parts, holes = [], []
    for x, sign in ((middle - p["wall_distance"] / 2, 1.0), (middle + p["wall_distance"] / 2, -1.0)):
        hole = sign * direction * p["hole_offset"] / 2
        parts.append(holed_wall(x, hole, p, h.dtype))
        holes.append(torch.cat((x[:, None], hole), -1))
    center, active = shapes.stack(*parts)
    start, target = ends3(ctx)
    radius = torch.full(active.shape, p["sphere_radius"], dtype=h.dtype, device=h.device)
    path = polyline(start, holes[0], holes[1], target) * 1.35  # climbs of at most 45 deg between the holes
    return LocalLayout(center, radius, torch.zeros_like(center), active, path)


BOWL_SPHERE = 3.0  # m
BOWL_SLOTS = 72


def bowl(u: Uniforms, p: dict, ctx: Context) -> LocalLayout:
    """A bowl of spheres facing the start: spheres on the cap of polar angle ``cap_angle`` degrees
    (90: a hemisphere; more: a deeper bowl with a narrower mouth) of a sphere of ``bowl_radius`` m,
    its bottom towards the target at x in [3, 6] m, as many spheres as keep them about 1.2 radii apart."""
    h, dtype = ctx.half_length, ctx.half_length.dtype
    radius, cap = p["bowl_radius"], math.radians(p["cap_angle"])
    count = min(BOWL_SLOTS, math.ceil(2 * math.pi * radius**2 * (1 - math.cos(cap)) / (1.2 * BOWL_SPHERE) ** 2))
    points = shapes.cap_points(count, cap, h.device, dtype) * radius  # (count, 3) about +x
    bottom = u.between(3.0, 6.0)
    offset = u.between(-1.5, 1.5, 2)
    origin = torch.cat(((bottom - radius)[:, None], offset), -1)  # the sphere's centre
    center = torch.zeros(h.shape[0], BOWL_SLOTS, 3, dtype=dtype, device=h.device)
    center[:, :count] = origin[:, None, :] + points[None]
    active = torch.zeros(h.shape[0], BOWL_SLOTS, dtype=torch.bool, device=h.device)
    active[:, :count] = True
    start, target = ends3(ctx)
    lateral = radius * (1.0 if cap >= math.pi / 2 else math.sin(cap)) + BOWL_SPHERE + ROUND
    rim_x = bottom - radius * (1 - math.cos(cap))
    side = _direction(u) * lateral
    path = polyline(
        start,
        xyz(rim_x - ROUND, side[:, 0], side[:, 1]),
        xyz(bottom + BOWL_SPHERE + ROUND, side[:, 0], side[:, 1]),
        target,
    )
    sizes = torch.full(active.shape, BOWL_SPHERE, dtype=dtype, device=h.device)
    return LocalLayout(center, sizes, torch.zeros_like(center), active, path)


def forest3d(u: Uniforms, p: dict, ctx: Context) -> LocalLayout:
    """``count`` spheres of radii in ``radius`` scattered between start and target (x in [-h + 4,
    h - 2], |y|, |z| <= 14 m), no two closer than ``narrowest_gap`` m (as the 2D forest)."""
    h = ctx.half_length
    side = torch.full_like(h, 14.0)
    low, high = xyz(-h + 4.0, -side, -side), xyz(h - 2.0, side, side)
    center, radius, active = shapes.scatter(
        u, low, high, int(p["count"]), p["radius"], p["narrowest_gap"], _clear_of_ends(ctx, 3)
    )
    return LocalLayout(center, radius, torch.zeros_like(center), active, 2 * h * FOREST_DETOUR)


def crossing3d(u: Uniforms, p: dict, ctx: Context) -> LocalLayout:
    """``count`` movers crossing the line at right angles in random directions across it, at
    ``speed`` of the top mover speed, each timed to cross where the vehicle would be (+- 3 m)."""
    h, count, dtype = ctx.half_length, int(p["count"]), ctx.half_length.dtype
    k = torch.arange(count, dtype=dtype, device=h.device)
    step = (2 * h - 14.0)[:, None] / count
    x = -h[:, None] + 8.0 + (k + 0.5) * step + (u.take(count) - 0.5) * step / 1.5
    angle = u.between(-math.pi, math.pi, count)
    across = torch.stack((torch.zeros_like(angle), torch.cos(angle), torch.sin(angle)), -1)  # (M, n, 3)
    speed = p["speed"] * ctx.mover_speed_max
    meet = (x + h[:, None]) / (MEET_SPEED * ctx.v_max)
    miss = u.between(-3.0, 3.0, count)
    center = torch.stack((x, torch.zeros_like(x), torch.zeros_like(x)), -1) - across * (speed * meet - miss)[..., None]
    velocity = across * speed
    radius = u.between(*p["radius"], count)
    active = torch.ones(x.shape, dtype=torch.bool, device=h.device)
    return LocalLayout(center, radius, velocity, active, 2 * h * 1.2)
