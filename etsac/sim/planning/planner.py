"""The oracle's planner: A* on the inflated occupancy grid of the true map, then string pulling.

``plan_path`` plans from the start position to the target centre around the static obstacles at a
clearance of ``rho_c + margin + buffer`` (``OracleConfig``); moving obstacles are left to the
follower's time-aware speed choice. The path's first waypoint is the exact start, its last the
target centre. In 3D the vehicle changes depth only by pitching (Eq. (1), no heave thrust) and the
follower pitches to at most ``pitch_limit`` (1.0 rad, 57 deg): A* leaves out the straight up and
down moves, and string pulling takes no shortcut steeper than ``MAX_SLOPE`` (rise / run = sqrt 2,
54.7 deg: the slope of two alternating 45 deg moves, (1, 0, 1) then (0, 1, 1)). A 45 deg limit
left staircases of 0.5 m steps that no shortcut could straighten.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from etsac.sim.config.scenario import ScenarioConfig
from etsac.sim.layouts.layout import Layout
from etsac.sim.planning.astar import astar
from etsac.sim.planning.config import OracleConfig
from etsac.sim.planning.occupancy import occupancy_grid, static_obstacles
from etsac.sim.planning.shortening import centre_waypoints, path_length, shorten_path

MAX_SLOPE = math.sqrt(2.0)  # 3D: rise over horizontal run of a path segment at most (54.7 deg)


@dataclass
class PlannedPath:
    """A planned path: waypoints (W, d) m from the start to the target centre, its length (m) and
    the inflation it keeps from every static surface (m)."""

    waypoints: np.ndarray
    length: float
    inflation: float


def plan_path(
    layout: Layout, cfg: ScenarioConfig, oracle: OracleConfig | None = None, buffer: float = 0.0
) -> PlannedPath | None:
    """A* from ``layout``'s start to its target centre at clearance rho_c + margin + ``buffer``.

    Args:
        layout: a 2D or 3D layout; cfg: its scenario (area, rho_c); oracle: the settings (resolution,
            margin); buffer: extra inflation, m.

    Returns:
        The shortened path, or ``None`` when the start or the target centre lies in the inflated
        map or no grid path joins them.
    """
    oracle = (oracle or OracleConfig()).validate()
    inflation = cfg.sensing.rho_c + oracle.margin + buffer
    grid = occupancy_grid(layout, cfg.area_max, inflation, oracle.resolution(layout.dim))
    start = np.asarray(layout.start_position, dtype=np.float64)
    target = np.asarray(layout.target_center, dtype=np.float64)
    three_d = layout.dim == 3
    cells = astar(grid.blocked, grid.cell_of(start), grid.cell_of(target), vertical_moves=not three_d)
    if cells is None:
        return None
    points = grid.centre_of(np.array(cells))
    points = np.concatenate((start[None], points[1:-1], target[None])) if len(points) > 1 else np.stack((start, target))
    centres, radii = static_obstacles(layout)
    slope = MAX_SLOPE if three_d else None
    waypoints = shorten_path(points, centres, radii, inflation, max_slope=slope)
    resolution = oracle.resolution(layout.dim)
    reach = oracle.centring(layout.dim)
    if reach > 0:
        waypoints = centre_waypoints(waypoints, centres, radii, inflation, reach, resolution / 2, slope)
    return PlannedPath(waypoints, path_length(waypoints), inflation)
