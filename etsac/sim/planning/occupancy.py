"""The occupancy grid of a layout's true map: static obstacles and the area's walls, inflated.

A grid of cells of side ``resolution`` covers the mission area [0, x_max] x [0, y_max] (x [0, z_max]);
cell (i, j(, k)) has its centre at ((i + 0.5) h, (j + 0.5) h(, (k + 0.5) h)). A cell is blocked
when its centre lies closer than ``inflation`` to a static obstacle's surface, or closer than
``wall_margin`` to a wall of the area. Moving obstacles are left out: the follower meets them in time
(``etsac.sim.planning.follower``). Numpy, one layout at a time (planning runs offline).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from etsac.sim.layouts.layout import Layout


@dataclass
class OccupancyGrid:
    """Blocked cells of one layout.

    Attributes:
        blocked: (n_x, n_y) or (n_x, n_y, n_z) bool, True where the cell centre is too close.
        resolution: cell side h, m.
        inflation: the obstacle inflation it was built with, m (surface to cell centre).
        wall_margin: the wall inflation, m.
    """

    blocked: np.ndarray
    resolution: float
    inflation: float
    wall_margin: float

    @property
    def dim(self) -> int:
        return self.blocked.ndim

    def cell_of(self, point) -> tuple[int, ...]:
        """The cell (indices) holding ``point`` (d,) m; points on the far wall go to the last cell."""
        shape = self.blocked.shape
        return tuple(min(max(int(math.floor(p / self.resolution)), 0), n - 1) for p, n in zip(point, shape))

    def centre_of(self, cells: np.ndarray) -> np.ndarray:
        """Cell centres (P, d) m of integer cell indices (P, d)."""
        return (np.asarray(cells, dtype=np.float64) + 0.5) * self.resolution


def cell_centres_axes(area_max: tuple[float, ...], resolution: float) -> list[np.ndarray]:
    """The centre coordinates of the grid's cells along each axis, m: ceil(max / h) cells each."""
    return [(np.arange(math.ceil(m / resolution - 1e-9)) + 0.5) * resolution for m in area_max]


def static_obstacles(layout: Layout) -> tuple[np.ndarray, np.ndarray]:
    """Centres (K, d) and radii (K,) of the layout's static obstacles, m."""
    static = [o for o in layout.obstacles if not o.moving]
    centres = np.array([o.center for o in static], dtype=np.float64).reshape(len(static), layout.dim)
    radii = np.array([o.radius for o in static], dtype=np.float64)
    return centres, radii


def occupancy_grid(
    layout: Layout, area_max: tuple[float, ...], inflation: float, resolution: float, wall_margin: float | None = None
) -> OccupancyGrid:
    """The inflated occupancy grid of ``layout``'s static obstacles and walls.

    Args:
        layout: the layout (2D or 3D). area_max: (d,) the area's upper corner, m.
        inflation: a cell is blocked when its centre is closer than this to an obstacle surface, m.
        resolution: cell side, m. wall_margin: the same for the walls (default: ``inflation``).

    Only the cells within ``radius + inflation`` of each obstacle's centre are visited (a box per
    obstacle), so a grid of 10^6 cells with 80 spheres builds in a few tens of milliseconds.
    """
    wall_margin = inflation if wall_margin is None else wall_margin
    axes = cell_centres_axes(area_max, resolution)
    shape = tuple(len(a) for a in axes)
    # Walls: a cell is blocked along an axis when its centre is within wall_margin of either end.
    blocked = np.zeros(shape, dtype=bool)
    for axis, (coords, upper) in enumerate(zip(axes, area_max)):
        near = (coords < wall_margin) | (coords > upper - wall_margin)
        view = [np.newaxis] * len(shape)
        view[axis] = slice(None)
        blocked |= near[tuple(view)]
    centres, radii = static_obstacles(layout)
    for centre, radius in zip(centres, radii):
        reach = radius + inflation
        box = []
        for coords, c in zip(axes, centre):
            lo = int(np.searchsorted(coords, c - reach, side="left"))
            hi = int(np.searchsorted(coords, c + reach, side="right"))
            box.append(slice(lo, hi))
        if any(s.stop <= s.start for s in box):
            continue
        squared = sum(
            ((axes[a][box[a]] - centre[a]) ** 2).reshape([-1 if b == a else 1 for b in range(len(shape))])
            for a in range(len(shape))
        )
        blocked[tuple(box)] |= squared < reach**2
    return OccupancyGrid(blocked, resolution, inflation, wall_margin)
