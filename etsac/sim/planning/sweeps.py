"""Moving obstacles as the static regions they sweep: the planner's fallback for movers that waiting
cannot avoid (one coming head-on along the path, a convoy sliding along it).

Each mover is moved over ``duration`` seconds with its known motion (constant velocity reflected at
the walls, ``etsac.sim.task.obstacle_motion.move_obstacles``) and replaced by static circles
(spheres) of its radius at its positions every half radius of travel: their union covers the swept
capsule but for scallops of less than 4% of the radius. Circles whose inflated disc would hold the
start or the target centre are left out (the vehicle leaves the one early and needs the other).
"""

from __future__ import annotations

import math

import torch

from etsac.sim.layouts.layout import Layout, Obstacle
from etsac.sim.task.obstacle_motion import move_obstacles


def swept_layout(layout: Layout, area_max: tuple[float, ...], duration: float, keep_clear: float) -> Layout:
    """``layout`` with each moving obstacle replaced by the static obstacles of its sweep (module doc).

    duration: s of motion swept; keep_clear: m, the inflation the planner will use (circles within
    it of the start or the target centre are dropped).
    """
    static = [o for o in layout.obstacles if not o.moving]
    swept = []
    area = torch.tensor(area_max, dtype=torch.float64)
    for o in layout.obstacles:
        if not o.moving:
            continue
        speed = math.sqrt(sum(v * v for v in o.velocity))
        interval = 0.5 * o.radius / speed  # s between circles: half a radius of travel
        count = max(1, math.ceil(duration / interval))
        centre = torch.tensor([o.center], dtype=torch.float64)
        velocity = torch.tensor([o.velocity], dtype=torch.float64)
        radius = torch.tensor([o.radius], dtype=torch.float64)
        for _ in range(count + 1):
            point = centre[0].tolist()
            near = [math.dist(point, p) <= o.radius + keep_clear for p in (layout.start_position, layout.target_center)]
            if not any(near):
                swept.append(Obstacle(point, o.radius))
            centre, velocity = move_obstacles(centre, velocity, radius, area, interval)
    return Layout(
        name=layout.name,
        dim=layout.dim,
        start_position=list(layout.start_position),
        start_heading=layout.start_heading,
        target_center=list(layout.target_center),
        target_radius=layout.target_radius,
        start_pitch=layout.start_pitch,
        obstacles=static + swept,
    )
