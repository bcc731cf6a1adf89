"""The oracle check and its record (etsac.sim.planning.oracle, record), the step limit, and BARN's
difficulty metrics on hand-built cases (a path beside one obstacle, a known gap, rays against a
circle and the walls, an L-shaped path's tortuosity) and the combined score."""

from __future__ import annotations

import math

import numpy as np
import pytest
import yaml

from etsac.sim import Layout, LayoutError, Obstacle, scenario_config
from etsac.sim.planning import (
    OracleConfig,
    OracleRecord,
    difficulty_metrics,
    difficulty_score,
    oracle_check,
    step_limit,
)
from etsac.sim.planning.metrics import free_ranges, ring_directions, sample_path, score_terms
from etsac.sim.planning.oracle import NO_PATH, OVER_LIMIT
from etsac.sim.planning.sweeps import swept_layout

from .test_planner import REQUIRED, small_scenario, wall_with_gap

RHO_MAX = 7.0


def test_step_limit_by_hand():
    # OT = 30 m / 3 m/s = 10 s; 3 * 10 s / 0.5 s = 60 steps
    assert step_limit(30.0, 3.0, 0.5) == 60
    assert step_limit(30.1, 3.0, 0.5) == 61  # ceil
    assert step_limit(30.0, 3.0, 0.5, factor=2.0) == 40


def test_oracle_check_passes_a_gap_layout_and_its_record_round_trips():
    cfg = small_scenario()
    layouts = [
        Layout("gap", 2, [3.0, 6.0], 0.0, [17.0, 14.0], obstacles=wall_with_gap(gap=4.5)),
        Layout("narrow", 2, [3.0, 10.0], 0.0, [17.0, 10.0], obstacles=wall_with_gap(gap=2.9)),
    ]
    passed, failed = oracle_check(layouts, cfg)
    assert passed.passed and passed.reason == "" and passed.follow.reached
    record = passed.record
    assert record.step_limit == math.ceil(3 * record.driven_length / 3.0 / 0.5 - 1e-9)
    assert record.optimal_time == pytest.approx(record.driven_length / 3.0)
    assert record.oracle_steps <= record.step_limit and record.min_clearance >= REQUIRED
    assert record.waypoints[0] == [3.0, 6.0] and record.waypoints[-1] == [17.0, 14.0]
    assert record.metrics.closest_obstacle >= REQUIRED - 0.01 and record.metrics.tortuosity > 1.0
    text = yaml.safe_dump(record.to_dict(), sort_keys=False)
    again = OracleRecord.from_dict(yaml.safe_load(text))
    assert again.to_dict() == record.to_dict() and again.score == pytest.approx(record.score, abs=1e-4)
    assert not failed.passed and failed.failure == NO_PATH and failed.record is None and failed.plan is None


def test_the_step_limit_factor_is_a_parameter():
    cfg = small_scenario()
    lay = Layout("empty", 2, [3.0, 4.0], 0.0, [16.0, 13.0])
    (three,) = oracle_check([lay], cfg)
    (tight,) = oracle_check([lay], cfg, OracleConfig(step_limit_factor=1.0))
    assert three.record.step_limit == step_limit(three.record.driven_length, 3.0, 0.5, 3.0)
    # at factor 1 the limit is the time at v_max; the follower cruises at 2 m/s, so it cannot make it
    assert not tight.passed and tight.failure == OVER_LIMIT and "over the step limit" in tight.reason


def test_record_from_dict_names_what_is_wrong():
    cfg = small_scenario()
    (check,) = oracle_check([Layout("empty", 2, [3.0, 4.0], 0.0, [16.0, 13.0])], cfg)
    values = check.record.to_dict()
    with pytest.raises(ValueError, match="missing \\['step_limit'\\]"):
        OracleRecord.from_dict({k: v for k, v in values.items() if k != "step_limit"})
    with pytest.raises(ValueError, match="waypoints"):
        OracleRecord.from_dict({**values, "waypoints": [[1.0, 2.0]]})
    with pytest.raises(ValueError, match="metrics"):
        OracleRecord.from_dict({**values, "metrics": {"score": 0.1}})


def test_oracle_check_refuses_a_bad_layout_before_any_work():
    cfg = small_scenario()
    outside = Layout("outside", 2, [3.0, 4.0], 0.0, [26.0, 13.0])
    with pytest.raises(LayoutError, match="outside the mission area"):
        oracle_check([outside], cfg)


def test_moving_layout_record_uses_the_obstacles_over_time():
    cfg = scenario_config("dynamic2d")
    crossing = Layout("m", 2, [5.0, 25.0], 0.0, [45.0, 25.0], obstacles=[Obstacle([25.0, 13.0], 2.0, [0.0, 1.0])])
    (check,) = oracle_check([crossing], cfg)
    assert check.passed and check.follow.waited_steps > 0
    # the mover crosses the path: seen where it was when the vehicle passed, it comes close
    closest = check.record.metrics.closest_obstacle
    assert REQUIRED <= closest < RHO_MAX and closest == pytest.approx(check.follow.min_clearance, abs=0.5)
    waypoints = np.array(check.record.waypoints)
    static = difficulty_metrics(waypoints, np.array([[25.0, 13.0]]), np.array([2.0]), cfg.area_max, RHO_MAX, REQUIRED)
    assert static.closest_obstacle == RHO_MAX  # at its initial position it is 10 m off the line: capped


def test_closest_obstacle_beside_a_straight_path():
    waypoints = np.array([[5.0, 25.0], [45.0, 25.0]])
    metrics = difficulty_metrics(waypoints, np.array([[25.0, 30.0]]), np.array([2.0]), (50.0, 50.0), RHO_MAX, REQUIRED)
    assert metrics.closest_obstacle == pytest.approx(3.0)  # 5 m to the centre, radius 2
    assert metrics.tortuosity == 1.0


def test_characteristic_dimension_of_a_known_gap():
    gap, radius = 4.0, 1.5
    centres = np.array([[25.0, 25.0 - gap / 2 - radius], [25.0, 25.0 + gap / 2 + radius]])
    waypoints = np.array([[15.0, 25.0], [35.0, 25.0]])  # sampled every 0.25 m: x = 25 is a sample
    metrics = difficulty_metrics(waypoints, centres, np.array([radius, radius]), (50.0, 50.0), RHO_MAX, REQUIRED)
    assert metrics.characteristic_dimension == pytest.approx(gap)
    assert metrics.closest_obstacle == pytest.approx(gap / 2)


def test_free_ranges_against_a_circle_and_the_walls():
    directions = ring_directions(2)[0]  # 16 rays, ray 0 along +x, ray 4 along +y
    point = np.array([[10.0, 10.0]])
    ranges = free_ranges(point, directions, np.array([[14.0, 10.0]]), np.array([1.0]), (50.0, 50.0), RHO_MAX)
    assert ranges[0, 0] == pytest.approx(3.0)  # the circle's surface 3 m ahead
    assert ranges[0, 4] == pytest.approx(RHO_MAX)  # nothing within rho_max: capped
    # ray 1 (22.5 deg) passes 4 sin(22.5 deg) = 1.53 m from the centre: a miss
    assert ranges[0, 1] == pytest.approx(RHO_MAX)
    near_wall = free_ranges(np.array([[2.0, 10.0]]), directions, np.zeros((0, 2)), np.zeros(0), (50.0, 50.0), RHO_MAX)
    assert near_wall[0, 8] == pytest.approx(2.0)  # ray 8 along -x meets the wall x = 0
    assert near_wall[0, 6] == pytest.approx(2.0 / math.cos(math.radians(45)))  # 135 deg
    inside = free_ranges(
        np.array([[14.0, 10.5]]), directions, np.array([[14.0, 10.0]]), np.array([1.0]), (50.0, 50.0), 7.0
    )
    assert (inside == 0).all()


def test_dispersion_counts_switches_round_the_fan():
    # one circle in range blocks ray 0 alone: free -> blocked -> free is 2 switches; far from the walls
    waypoints = np.array([[25.0, 25.0], [25.0, 25.0 + 1e-9]])
    metrics = difficulty_metrics(waypoints, np.array([[29.0, 25.0]]), np.array([1.0]), (50.0, 50.0), RHO_MAX, REQUIRED)
    assert metrics.dispersion == pytest.approx(2.0)
    assert metrics.average_visibility == pytest.approx((15 * RHO_MAX + 3.0) / 16)


def test_tortuosity_of_an_l_shaped_path_and_sampling():
    waypoints = np.array([[10.0, 10.0], [13.0, 10.0], [13.0, 14.0]])
    metrics = difficulty_metrics(waypoints, np.zeros((0, 2)), np.zeros(0), (50.0, 50.0), RHO_MAX, REQUIRED)
    assert metrics.tortuosity == pytest.approx(7.0 / 5.0)
    points = sample_path(waypoints, 0.25)
    assert len(points) == 29 and np.allclose(points[12], [13.0, 10.0]) and np.allclose(points[-1], [13.0, 14.0])
    assert np.allclose(np.linalg.norm(np.diff(points, axis=0), axis=1), 0.25)


def test_score_terms_at_their_ends_and_the_score_orders_layouts():
    easiest = {"closest_obstacle": RHO_MAX, "average_visibility": RHO_MAX, "dispersion": 0.0,
               "characteristic_dimension": 2 * RHO_MAX, "tortuosity": 1.0, "trap_depth": 0.0}  # fmt: skip
    hardest = {"closest_obstacle": REQUIRED, "average_visibility": 0.0, "dispersion": 8.0,
               "characteristic_dimension": 2 * REQUIRED, "tortuosity": 1e9, "trap_depth": 2 * RHO_MAX}  # fmt: skip
    assert set(score_terms(easiest, REQUIRED, RHO_MAX).values()) == {0.0}
    assert all(v == pytest.approx(1.0) for v in score_terms(hardest, REQUIRED, RHO_MAX).values())
    assert difficulty_score(easiest, REQUIRED, RHO_MAX) == 0.0
    assert difficulty_score({**easiest, "tortuosity": 2.0}, REQUIRED, RHO_MAX) == pytest.approx(0.5 / 6)
    # the trap depth counts in metres up to the sonar range: 3.5 m of 7 is half the term
    assert score_terms({**easiest, "trap_depth": 3.5}, REQUIRED, RHO_MAX)["trap_depth"] == pytest.approx(0.5)
    assert difficulty_score({**easiest, "trap_depth": 3.5}, REQUIRED, RHO_MAX) == pytest.approx(0.5 / 6)
    barn_only = {k: 1.0 for k in easiest if k != "trap_depth"}  # other weights: BARN's five alone
    assert difficulty_score({**easiest, "trap_depth": 7.0}, REQUIRED, RHO_MAX, barn_only) == 0.0
    cfg = small_scenario()
    empty, gap = oracle_check(
        [
            Layout("empty", 2, [3.0, 6.0], 0.0, [17.0, 14.0]),
            Layout("gap", 2, [3.0, 6.0], 0.0, [17.0, 14.0], obstacles=wall_with_gap(gap=4.5)),
        ],
        cfg,
    )
    assert empty.record.score < gap.record.score


def test_swept_layout_by_hand():
    mover = Obstacle([30.0, 25.0], 2.0, [-1.0, 0.0])
    lay = Layout("m", 2, [5.0, 25.0], 0.0, [45.0, 25.0], obstacles=[Obstacle([10.0, 10.0], 1.0), mover])
    swept = swept_layout(lay, (50.0, 50.0), duration=10.0, keep_clear=REQUIRED)
    assert swept.obstacles[0] == Obstacle([10.0, 10.0], 1.0)  # static obstacles kept as they are
    # a circle every half radius (1 m at 1 m/s: every second) over 10 s, all static
    centres = [o.center for o in swept.obstacles[1:]]
    np.testing.assert_allclose(centres, [[30.0 - k, 25.0] for k in range(11)], atol=1e-12)
    assert all(not o.moving and o.radius == 2.0 for o in swept.obstacles[1:])
    # at a wall the sweep reflects like the mover; circles holding the start are left out
    bouncing = Layout("b", 2, [5.0, 25.0], 0.0, [45.0, 25.0], obstacles=[Obstacle([4.0, 40.0], 2.0, [-1.0, 0.0])])
    xs = [o.center[0] for o in swept_layout(bouncing, (50.0, 50.0), 6.0, REQUIRED).obstacles]
    assert xs == pytest.approx([4.0, 3.0, 2.0, 3.0, 4.0, 5.0, 6.0])
    near_start = Layout("s", 2, [5.0, 25.0], 0.0, [45.0, 25.0], obstacles=[Obstacle([12.0, 25.0], 2.0, [-1.0, 0.0])])
    xs = [o.center[0] for o in swept_layout(near_start, (50.0, 50.0), 6.0, REQUIRED).obstacles]
    assert xs == pytest.approx([12.0, 11.0, 10.0, 9.0])  # 8.0 and 7.0 lie within 2 + 1.5 m of the start


def test_a_head_on_mover_is_passed_round_its_sweep():
    cfg = scenario_config("dynamic2d")
    head_on = Layout("h", 2, [5.0, 25.0], 0.0, [45.0, 25.0], obstacles=[Obstacle([30.0, 25.0], 2.0, [-1.0, 0.0])])
    (check,) = oracle_check([head_on], cfg, OracleConfig(buffers=(1.0,)))  # one static try, one round the sweep
    assert check.passed and check.record.swept and check.record.min_clearance >= REQUIRED
    assert check.record.planned_length > 40.0  # a detour to the side


def test_3d_metrics_use_three_rings():
    rings = ring_directions(3)
    assert rings.shape == (3, 16, 3)
    np.testing.assert_allclose(np.linalg.norm(rings, axis=-1), 1.0)
    assert np.allclose(rings[0, :, 2], 0) and np.allclose(rings[1, :, 1], 0) and np.allclose(rings[2, :, 0], 0)
    # a sphere 3 m above a straight path: closest 3 - 1 = 2 m; the x-z and y-z rings' +z rays hit it
    waypoints = np.array([[20.0, 25.0, 25.0], [30.0, 25.0, 25.0]])
    metrics = difficulty_metrics(
        waypoints, np.array([[25.0, 25.0, 28.0]]), np.array([1.0]), (50.0,) * 3, RHO_MAX, REQUIRED
    )
    assert metrics.closest_obstacle == pytest.approx(2.0) and metrics.tortuosity == 1.0
    assert metrics.characteristic_dimension == pytest.approx(2.0 + RHO_MAX)  # the vertical axis at x = 25
    assert 0 < metrics.dispersion < 2
