"""The distance to the target along free water, around the static obstacles: the progress reward's
``reward.progress_distance=path`` (not in the paper).

A straight-line progress reward pays a vehicle for driving into a cup whose bottom faces the target;
measured along the shortest way round the static obstacles, the same move costs, and leaving the
cup's mouth pays. The shaping stays potential-based (the sum over an episode telescopes to the path
distance at the start minus that at the end), so it changes how fast a policy learns, not which
policy is optimal (Ng et al. 1999); the policy never sees it. Habitat's PointGoal reward measures
progress the same way (geodesic distance to the goal; Savva et al. 2019).

The field is computed once per episode on a grid of cells of side h over the mission area (cell
centres at (i + 0.5) h, as ``etsac.sim.planning.occupancy``): a cell is free when its centre lies at
least ``inflation`` from every static obstacle's surface; moving obstacles are left out (they move).
Distances run over the moves to the 8 (2D) or 26 (3D) neighbouring cells, of their Euclidean length,
from the cells inside the target sphere, seeded with their straight distance to its centre: on open
water the field is the octile distance, at most 8% (2D) or 13% (3D) above the straight line. A blocked
cell passes nothing on to a free one: one within reach of free cells takes the least of their
distances plus the move, from its own side of the obstacle (a live vehicle's interpolation corners
are such cells or free ones); one deeper in takes its neighbours' plus the move, which may come from
the far side (where a colliding vehicle ends: the environment clips a step's progress to the metres
it moved, ``etsac.sim.environment.PATH_STEP_BOUND``). Cells cut off from the target keep the layout's largest
finite value plus the area's diagonal: no progress is paid there.
"""

from __future__ import annotations

import itertools
import math

import torch
import torch.nn.functional as F

from etsac.sim.planning.distance_field import cell_centres, clearance_field

CHECK_EVERY = 8  # relaxation sweeps between two convergence checks


def moves(dim: int) -> list[tuple[int, ...]]:
    """The neighbour moves (cell offsets) of the relaxation: the 8 (2D) or 26 (3D) of a 3 x 3 (x 3)
    neighbourhood. Longer moves (a knight's) would be closer to the straight line on open water, but
    they reach across an obstacle two cells thick."""
    return [o for o in itertools.product((-1, 0, 1), repeat=dim) if any(o)]


def path_distance_field(
    target_center: torch.Tensor,
    target_radius: torch.Tensor,
    obstacle_center: torch.Tensor,
    obstacle_radius: torch.Tensor,
    static: torch.Tensor,
    area_max: tuple[float, ...],
    resolution: float,
    inflation: float,
) -> torch.Tensor:
    """The length of the shortest free path from every cell centre to the target, m.

    Args:
        target_center: (M, d) m. target_radius: (M,) m. obstacle_center: (M, K, d) m.
        obstacle_radius: (M, K) m. static: (M, K) bool, the active static obstacles (others ignored).
        area_max: (d,) the area's upper corner, m. resolution: cell side h, m. inflation: a cell is
            blocked when its centre is closer than this to a static obstacle's surface, m.

    Returns:
        (M, n_x, n_y) or (M, n_x, n_y, n_z), finite everywhere; the dtype and device of
        ``target_center``.
    """
    m, dim = target_center.shape
    dtype, device = target_center.dtype, target_center.device
    with torch.no_grad():
        clearance = clearance_field(obstacle_center.to(dtype), obstacle_radius.to(dtype), static, area_max, resolution)
        free = clearance >= inflation  # (M, *shape); +inf without obstacles
        axes = cell_centres(area_max, resolution, device, dtype)
        centres = torch.stack(torch.meshgrid(*axes, indexing="ij"), dim=-1)  # (*shape, d)
        straight = torch.linalg.vector_norm(centres[None] - target_center.view(m, *(1,) * dim, dim), dim=-1)
        inside = straight <= torch.maximum(target_radius, torch.full_like(target_radius, resolution)).view(
            m, *(1,) * dim
        )
        field = torch.where(inside, straight, torch.full_like(straight, math.inf))
        field = _relaxed(field, free, None, resolution)  # the free cells, and the blocked ones beside them
        field = _relaxed(field, None, ~free & ~torch.isfinite(field), resolution)  # then the blocked cells deeper in
        finite = torch.isfinite(field)
        largest = torch.where(finite, field, 0.0).flatten(1).amax(dim=1).view(m, *(1,) * dim)
        diagonal = math.sqrt(sum(a * a for a in area_max))
        return torch.where(finite, field, largest + diagonal)


def _relaxed(field: torch.Tensor, sources, updated, resolution: float) -> torch.Tensor:
    """``field`` (M, *shape) relaxed to convergence over ``moves``: a cell takes the least of its value
    and a neighbour's plus the move's length, where the neighbour is a source (``sources`` a mask,
    ``None``: every cell) and the cell may change (``updated`` a mask, ``None``: every cell)."""
    shape, dim = field.shape[1:], field.dim() - 1
    by_length: dict[float, list[tuple[int, ...]]] = {}  # the moves, grouped by their length
    for offset in moves(dim):
        by_length.setdefault(resolution * math.sqrt(sum(o * o for o in offset)), []).append(offset)
    pad = (1, 1) * dim  # the moves reach one cell
    for sweep in range(math.prod(shape) + 1):
        source = field if sources is None else torch.where(sources, field, math.inf)
        source = F.pad(source, pad, value=math.inf)
        best = field
        for length, offsets in by_length.items():
            nearest = None
            for offset in offsets:
                window = source[(slice(None), *(slice(1 + o, 1 + o + n) for o, n in zip(offset, shape)))]
                nearest = window if nearest is None else torch.minimum(nearest, window)
            best = torch.minimum(best, nearest + length)
        if updated is not None:
            best = torch.where(updated, best, field)
        if sweep % CHECK_EVERY == CHECK_EVERY - 1 and torch.equal(best, field):
            break
        field = best
    return field


def path_distance_at(field: torch.Tensor, position: torch.Tensor, resolution: float) -> torch.Tensor:
    """The field at ``position``, m: (bi/tri)linear between the cell centres around it.

    Args:
        field: (M, n_x, n_y(, n_z)) from ``path_distance_field``. position: (M, d) m, in the area
            (clamped to the outermost cell centres). resolution: the field's cell side h, m.

    Returns:
        (M,) in the dtype of ``field``.
    """
    m, shape = field.shape[0], field.shape[1:]
    dim = len(shape)
    flat = field.reshape(m, -1)
    cell = position.to(field.dtype) / resolution - 0.5  # in cell-centre coordinates
    low, weight_high = [], []
    for axis, n in enumerate(shape):
        below = cell[:, axis].floor().clamp(0, n - 2)
        low.append(below.long())
        weight_high.append((cell[:, axis] - below).clamp(0.0, 1.0))
    strides = [math.prod(shape[axis + 1 :]) for axis in range(dim)]
    value = torch.zeros(m, dtype=field.dtype, device=field.device)
    for corner in itertools.product((0, 1), repeat=dim):
        index = sum((low[axis] + corner[axis]) * strides[axis] for axis in range(dim))
        weight = math.prod(weight_high[axis] if corner[axis] else 1 - weight_high[axis] for axis in range(dim))
        value = value + weight * flat.gather(1, index[:, None])[:, 0]
    return value
