"""The trap depth (etsac.sim.planning.trap) on hand-built layouts: an open field, a round obstacle, a
plate whose climb is known in closed form (2D and 3D), a cup facing the start, a wall with its gap on
the line and off it; the grid search's own cases; and the oracle's record holding and scoring it."""

from __future__ import annotations

import math

import numpy as np
import pytest

from etsac.sim import Layout, Obstacle
from etsac.sim.planning.trap import trap_depth, trap_depth_on_grid

AREA = (50.0, 50.0)
CLEARANCE = 1.5  # rho_c + margin
START, TARGET = [10.0, 25.0], [40.0, 25.0]


def row(x: float, y_low: float, y_high: float, radius: float = 1.5) -> list[Obstacle]:
    """Circles of ``radius`` on x = ``x`` from y_low to y_high, 1.5 m apart (overlapping)."""
    count = round((y_high - y_low) / 1.5) + 1
    return [Obstacle([x, y], radius) for y in np.linspace(y_low, y_high, count)]


def column(y: float, x_low: float, x_high: float) -> list[Obstacle]:
    count = round((x_high - x_low) / 1.5) + 1
    return [Obstacle([x, y], 1.5) for x in np.linspace(x_low, x_high, count)]


def layout(obstacles, start=START, target=TARGET) -> Layout:
    return Layout("hand", len(start), list(start), 0.0, list(target), obstacles=obstacles)


def test_an_open_field_has_no_trap():
    assert trap_depth(layout([]), AREA, CLEARANCE) == 0.0


def test_a_round_obstacle_on_the_line_is_no_trap():
    # the descent slides round it; on the grid its front leaves a dead end of a fraction of a cell
    depth = trap_depth(layout([Obstacle([25.0, 25.0], 2.5)]), AREA, CLEARANCE)
    assert depth < 0.05


def test_a_plate_across_the_line_by_hand():
    """A plate of half-width a = 6 m (end circle centres), its centre line D = 10 m before the target,
    circles of r = 1.5 m inflated by c = 1.5 m (R = 3 m): the descent stops at its middle, f = D + R;
    the least level that joins it to the target passes the far side of an end circle,
    sqrt(D^2 + a^2) + R; the climb is sqrt(D^2 + a^2) - D = 1.662 m."""
    depth = trap_depth(layout(row(30.0, 19.0, 31.0)), AREA, CLEARANCE, resolution=0.1)
    assert depth == pytest.approx(math.sqrt(10.0**2 + 6.0**2) - 10.0, abs=0.1)


def test_a_cup_facing_the_start_by_hand_and_a_wider_cup_deeper():
    """A cup (bottom row on x = 30, 10 m before the target; arms back to x = 22, ends at y = 25 +- w):
    the descent ends at its bottom, f = 10 + R; the level must round an arm's end circle, |T - P| + R
    with |T - P| = hypot(18, w): the climb is hypot(18, w) - 10, more than the arms' 8 m."""

    def cup(half_width: float) -> list[Obstacle]:
        low, high = 25.0 - half_width, 25.0 + half_width
        return row(30.0, low, high) + column(low, 22.0, 28.5) + column(high, 22.0, 28.5)

    narrow = trap_depth(layout(cup(6.0)), AREA, CLEARANCE)
    wide = trap_depth(layout(cup(9.0)), AREA, CLEARANCE)
    assert narrow == pytest.approx(math.hypot(18.0, 6.0) - 10.0, abs=0.15)
    assert wide == pytest.approx(math.hypot(18.0, 9.0) - 10.0, abs=0.15)
    assert 8.0 < narrow < wide


def test_a_wall_with_its_gap_on_the_line_is_no_trap_and_far_off_it_is():
    """A wall across the whole area (x = 25, 15 m before the target) with a 6 m gap between surfaces: on
    the line the descent goes straight through; with the gap centred 15 m off it, the level rounds the
    last circle before the gap (10.5 m off the line), as the plate's: the climb is hypot(15, 10.5) - 15."""

    def wall(gap_centre: float) -> list[Obstacle]:
        return row(25.0, 0.0, gap_centre - 4.5) + row(25.0, gap_centre + 4.5, 50.0)

    assert trap_depth(layout(wall(25.0)), AREA, CLEARANCE) < 0.05
    off = trap_depth(layout(wall(40.0)), AREA, CLEARANCE)
    assert off == pytest.approx(math.hypot(15.0, 10.5) - 15.0, abs=0.1)


def test_a_3d_plate_across_the_line_by_hand():
    """A square plate of spheres in the plane x = 20 (half-width a = 4.5 m), the target D = 8 m behind:
    the level rounds the middle of an edge, so the climb is sqrt(D^2 + a^2) - D = 1.179 m (grid of
    0.5 m: within a cell)."""
    ys = np.linspace(10.5, 19.5, 7)
    spheres = [Obstacle([20.0, y, z], 1.5) for y in ys for z in ys]
    lay = layout(spheres, start=[6.0, 15.0, 15.0], target=[28.0, 15.0, 15.0])
    depth = trap_depth(lay, (30.0, 30.0, 30.0), CLEARANCE, resolution=0.5)
    assert depth == pytest.approx(math.sqrt(8.0**2 + 4.5**2) - 8.0, abs=0.5)
    assert trap_depth(layout([], [6.0, 15.0, 15.0], [28.0, 15.0, 15.0]), (30.0, 30.0, 30.0), CLEARANCE) == 0.0


def test_the_grid_search_by_hand():
    """A 1 x 7 strip: f falls from the start (cell 0) to a dead end at cell 2 (f = 2), climbs to 5 at
    cell 4 and falls to the target (cell 6, f = 0): the depth is 5 - 2 = 3."""
    field = np.array([[4.0, 3.0, 2.0, 4.0, 5.0, 1.0, 0.0]])
    assert trap_depth_on_grid(field, (0, 0), (0, 6), reach=0.5) == 3.0
    assert trap_depth_on_grid(field, (0, 5), (0, 6), reach=0.5) == 0.0  # it descends into the target
    walled = field.copy()
    walled[0, 4] = math.inf  # blocked: the dead end cannot reach the target
    assert trap_depth_on_grid(walled, (0, 0), (0, 6), reach=0.5) == math.inf
    assert trap_depth_on_grid(walled, (0, 4), (0, 6), reach=0.5) == 0.0  # a blocked start: no descent


def test_the_oracle_record_holds_the_trap_depth_and_scores_it():
    from etsac.sim import scenario_config
    from etsac.sim.planning import difficulty_score, oracle_check

    cfg = scenario_config("static2d")
    low, high = 19.0, 31.0
    cup = layout(row(30.0, low, high) + column(low, 22.0, 28.5) + column(high, 22.0, 28.5))
    (check,) = oracle_check([cup], cfg)
    assert check.passed
    metrics = check.record.metrics
    assert metrics.trap_depth == pytest.approx(trap_depth(cup, cfg.area_max, CLEARANCE))
    assert metrics.trap_depth > cfg.sensing.rho_max  # deeper than the sonar range: the term is 1
    barn_only = {k: 1.0 for k in ("closest_obstacle", "average_visibility", "dispersion",
                                  "characteristic_dimension", "tortuosity")}  # fmt: skip
    barn = difficulty_score(metrics.to_dict(), CLEARANCE, cfg.sensing.rho_max, barn_only)
    assert metrics.score == pytest.approx((5 * barn + 1.0) / 6, abs=1e-4)  # to_dict rounds to 4 decimals
