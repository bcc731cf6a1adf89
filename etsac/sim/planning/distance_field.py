"""The obstacle-clearance field of many layouts at once, in torch: distance from each grid cell
centre to the nearest obstacle surface, batched over layouts (e.g. a ``Scene``'s tensors).

The grid is the planner's (``etsac.sim.planning.occupancy``): cells of side h over the area, centres
at (i + 0.5) h. ``occupancy_grid``'s blocked cells are those with ``clearance_field < inflation`` or
``wall_distance < wall_margin``, for the static obstacles (tested equal).
"""

from __future__ import annotations

import math

import torch


def cell_centres(
    area_max: tuple[float, ...], resolution: float, device=None, dtype=torch.float32
) -> list[torch.Tensor]:
    """Per axis, the (n_a,) cell-centre coordinates, m: ceil(max / h) cells each."""
    return [
        (torch.arange(math.ceil(m / resolution - 1e-9), device=device, dtype=dtype) + 0.5) * resolution
        for m in area_max
    ]


def clearance_field(
    centre: torch.Tensor, radius: torch.Tensor, active: torch.Tensor, area_max: tuple[float, ...], resolution: float
) -> torch.Tensor:
    """Distance from every cell centre to the nearest active obstacle's surface, m.

    Args:
        centre: (M, K, d) obstacle centres, m. radius: (M, K) m. active: (M, K) bool (False: an empty
            slot, ignored). area_max: (d,) the area's upper corner. resolution: cell side h, m.

    Returns:
        (M, n_x, n_y) or (M, n_x, n_y, n_z), negative inside an obstacle, +inf for a layout
        without obstacles; the dtype and device of ``centre``.
    """
    m, k, dim = centre.shape
    axes = cell_centres(area_max, resolution, centre.device, centre.dtype)
    grid = torch.stack(torch.meshgrid(*axes, indexing="ij"), dim=-1).reshape(-1, dim)  # (C, d)
    field = torch.full((m, grid.shape[0]), math.inf, device=centre.device, dtype=centre.dtype)
    for slot in range(k):  # offline: one (M, C) pass per obstacle slot keeps memory at M * C
        gap = torch.cdist(centre[:, slot : slot + 1].contiguous(), grid[None].expand(m, -1, -1))[:, 0]
        gap = gap - radius[:, slot : slot + 1]
        field = torch.where(active[:, slot : slot + 1], torch.minimum(field, gap), field)
    return field.reshape(m, *(len(a) for a in axes))


def wall_distance(area_max: tuple[float, ...], resolution: float, device=None, dtype=torch.float32) -> torch.Tensor:
    """(n_x, n_y(, n_z)) distance from every cell centre to the nearest wall of the area, m."""
    axes = cell_centres(area_max, resolution, device, dtype)
    per_axis = [torch.minimum(a, upper - a) for a, upper in zip(axes, area_max)]
    mesh = torch.meshgrid(*per_axis, indexing="ij")
    return torch.stack(mesh, dim=0).amin(dim=0)
