"""The narrowest gap the oracle certifies, by the angle at which the path meets it.

A wall of overlapping circles (radius 1 m, 1.8 m apart) across a 50 m area at x = 25 m with one gap
(in 3D a wall of spheres in the y-z plane with one round hole); the start lies 20 m before the wall
and the target 20 m behind it (in 3D at the hole's height), offset sideways (in y) so that the
straight line through the gap's middle meets the wall at the given angle from its normal. Prints, for each gap
width (surface to surface; in 3D the hole's free diameter, m) and angle, whether ``oracle_check``
passes and at which planner buffer.

    python experiments/bench/oracle_gaps.py
    python experiments/bench/oracle_gaps.py --scenario static3d --widths 3.5 4 4.5 5 6
"""

from __future__ import annotations

import argparse
import math

import torch

from etsac.sim import Layout, Obstacle, scenario_config
from etsac.sim.planning import oracle_check


def wall_with_gap(width: float, x: float = 25.0, gap_centre: float = 25.0, radius: float = 1.0, size: float = 50.0):
    """Circles of ``radius`` along x = ``x``, 1.8 radii apart (overlapping), but for the gap."""
    obstacles = []
    for side in (1.0, -1.0):
        y = gap_centre + side * (width / 2 + radius)
        while 0.0 <= y <= size:
            obstacles.append(Obstacle([x, y], radius))
            y += side * 1.8 * radius
    return obstacles


def wall_with_hole(width: float, x: float = 25.0, radius: float = 1.0, size: float = 50.0):
    """Spheres of ``radius`` in the plane x = ``x`` round a hole of free diameter ``width`` centred at
    (y, z) = (25, 25): a ring of overlapping spheres at ``width / 2 + radius`` from the hole's axis,
    and beyond it spheres on a 1.8 radius grid."""
    rim = width / 2 + radius
    count = math.ceil(2 * math.pi * rim / (1.8 * radius))
    ring = [
        Obstacle(
            [x, 25.0 + rim * math.cos(2 * math.pi * k / count), 25.0 + rim * math.sin(2 * math.pi * k / count)], radius
        )
        for k in range(count)
    ]
    ticks = [25.0 + 1.8 * radius * k for k in range(-14, 15) if 0.0 <= 25.0 + 1.8 * radius * k <= size]
    grid = [
        Obstacle([x, y, z], radius)
        for y in ticks
        for z in ticks
        if math.hypot(y - 25.0, z - 25.0) >= rim + 1.8 * radius
    ]
    return ring + grid


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--scenario", default="static2d")
    parser.add_argument("--widths", type=float, nargs="+", default=[3.0, 3.25, 3.5, 3.75, 4.0, 4.5, 5.0])
    parser.add_argument("--angles", type=float, nargs="+", default=[0.0, 22.0, 37.0], help="degrees")
    args = parser.parse_args()
    torch.set_num_threads(1)
    three_d = args.scenario.endswith("3d")
    cfg = scenario_config(args.scenario, max_obstacles=900)
    cases = [(w, a) for w in args.widths for a in args.angles]
    layouts = []
    for width, angle in cases:
        offset = 20.0 * math.tan(math.radians(angle))
        start, target = [5.0, 25.0 - offset], [45.0, 25.0 + offset]
        if three_d:
            hole = wall_with_hole(width)
            layouts.append(Layout(f"{width}-{angle}", 3, start + [25.0], 0.0, target + [25.0], obstacles=hole))
        else:
            layouts.append(Layout(f"{width}-{angle}", 2, start, 0.0, target, obstacles=wall_with_gap(width)))
    checks = oracle_check(layouts, cfg)
    print(f"{args.scenario}: required clearance {cfg.sensing.rho_c + 0.5} m; gap width (m) x angle (deg)")
    print("width  " + "  ".join(f"{a:>12.0f}" for a in args.angles))
    for width in args.widths:
        row = []
        for angle in args.angles:
            check = checks[cases.index((width, angle))]
            row.append(f"pass (b={check.record.buffer:g})" if check.passed else check.failure)
        print(f"{width:5.2f}  " + "  ".join(f"{cell:>12}" for cell in row))


if __name__ == "__main__":
    main()
