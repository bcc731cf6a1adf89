"""The trap depth of a layout: how far a greedy goal seeker must back away from the target to get out
of the dead end that its descent from the start runs into.

The goal-seeking field is the straight-line distance to the target centre, f(x) = |x - target|, on
the free cells of the occupancy grid of the static obstacles and the walls inflated by the required
clearance c (``etsac.sim.planning.occupancy``; movers are left out). From the start's cell a greedy
descent moves to the neighbour (8 in 2D, 26 in 3D) of least f while that is less than its own; it
ends in the target disc or in a dead end m, a local minimum of f. The trap depth is

    depth = B(m) - f(m),  B(m) = min over free paths from m to the target of the largest f on the path,

the least climb out of m's basin (the persistence of the minimum), m; 0 when the descent reaches the
target disc. A wall across the line with its gap on it: 0; a cup of depth D facing the start: about
D plus the climb round its rim; a flat plate in front of the target: the small climb to its edge.
A round obstacle's front leaves a dead end of a fraction of a cell on the grid, a depth of
millimetres.

B is found by a minimax search from m (Dijkstra with the largest f instead of the sum, ties to the
lower f), which stops at the target's cell: it visits the basin of m and a path down to the target.
Pure Python over flat indices of a padded grid, as ``etsac.sim.planning.astar``; numpy for the field.
"""

from __future__ import annotations

import heapq
import itertools
import math

import numpy as np

from etsac.sim.layouts.layout import Layout
from etsac.sim.planning.occupancy import cell_centres_axes, occupancy_grid

TRAP_RESOLUTION = {2: 0.25, 3: 1.0}  # m, grid cell side (3D: 1.25 * 10^5 cells over 50^3 m keeps it ~1 s)


def goal_distance(axes: list[np.ndarray], target: np.ndarray) -> np.ndarray:
    """Distance from every cell centre to ``target`` (d,), m: (n_x, n_y(, n_z)) from per-axis centres."""
    mesh = np.meshgrid(*axes, indexing="ij")
    return np.sqrt(sum((m - t) ** 2 for m, t in zip(mesh, target)))


def trap_depth_on_grid(field: np.ndarray, start: tuple[int, ...], goal: tuple[int, ...], reach: float) -> float:
    """The trap depth (module docstring) on a grid.

    Args:
        field: (n_x, n_y(, n_z)) the goal distance f of every cell, m; ``inf`` on blocked cells.
        start, goal: cell indices of the start and the target centre.
        reach: the descent has arrived when f <= reach (the target disc's radius), m.

    Returns:
        The depth, m: 0 when the descent from ``start`` arrives or ``start`` is blocked; ``inf`` when
        no free path joins the dead end to the goal's cell.
    """
    dim = field.ndim
    padded = np.pad(field.astype(np.float64), 1, constant_values=np.inf)
    flat = padded.reshape(-1).tolist()
    strides = [int(np.prod(padded.shape[a + 1 :])) for a in range(dim)]
    moves = [sum(o * s for o, s in zip(offset, strides)) for offset in itertools.product((-1, 0, 1), repeat=dim)]
    moves = [m for m in moves if m != 0]
    current = sum((c + 1) * s for c, s in zip(start, strides))
    target = sum((c + 1) * s for c, s in zip(goal, strides))
    if not math.isfinite(flat[current]):
        return 0.0
    while True:  # the greedy descent: f falls strictly at every move, so it ends
        lowest = min(moves, key=lambda m: flat[current + m])
        if flat[current + lowest] >= flat[current]:
            break
        current += lowest
    if flat[current] <= reach or current == target:
        return 0.0
    bottom = flat[current]
    best = {current: bottom}
    heap = [(bottom, bottom, current)]
    done = set()
    while heap:
        level, _, cell = heapq.heappop(heap)
        if cell in done:
            continue
        if cell == target or flat[cell] <= reach:
            return level - bottom
        done.add(cell)
        for move in moves:
            neighbour = cell + move
            value = flat[neighbour]
            if neighbour in done or not math.isfinite(value):
                continue
            candidate = max(level, value)
            if candidate < best.get(neighbour, math.inf):
                best[neighbour] = candidate
                heapq.heappush(heap, (candidate, value, neighbour))
    return math.inf


def trap_depth(layout: Layout, area_max: tuple[float, ...], clearance: float, resolution: float | None = None) -> float:
    """The trap depth of ``layout`` (module docstring), m.

    Args:
        layout: a 2D or 3D layout; its static obstacles make the map.
        area_max: (d,) the area's upper corner, m. clearance: the inflation c = rho_c + margin, m.
        resolution: cell side, m (default ``TRAP_RESOLUTION``: 0.25 m in 2D, 1 m in 3D).
    """
    resolution = TRAP_RESOLUTION[layout.dim] if resolution is None else resolution
    grid = occupancy_grid(layout, area_max, clearance, resolution)
    axes = cell_centres_axes(area_max, resolution)
    field = np.where(grid.blocked, np.inf, goal_distance(axes, np.asarray(layout.target_center, dtype=np.float64)))
    return trap_depth_on_grid(
        field, grid.cell_of(layout.start_position), grid.cell_of(layout.target_center), layout.target_radius
    )
