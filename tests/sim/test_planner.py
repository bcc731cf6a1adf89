"""The oracle's planner (etsac.sim.planning): the inflated occupancy grid against hand-computed cells,
A* against an independent Dijkstra, the flood fill against A*, and plans on hand-built layouts (an
empty area, a wall with one gap, a closed ring round the target, a 3D wall with a hole)."""

from __future__ import annotations

import heapq
import itertools
import math

import numpy as np
import pytest

from etsac.sim import Layout, Obstacle, scenario_config
from etsac.sim.planning import OracleConfig, astar, difficulty_metrics, occupancy_grid, octile_distance, plan_path
from etsac.sim.planning.astar import connected
from etsac.sim.planning.planner import MAX_SLOPE
from etsac.sim.planning.shortening import segment_point_distance, segments_clear

REQUIRED = 1.5  # rho_c + margin = 1.0 + 0.5 m


def small_scenario(dim: int = 2, size: float = 20.0):
    """A scenario with a size x size (x size) m area (small grids keep the tests fast)."""
    area = {"x_max": size, "y_max": size, "z_max": size}
    return scenario_config(
        "static2d" if dim == 2 else "static3d",
        area=area,
        max_obstacles=60,
        layout={"min_start_target_distance": 5.0, "boundary_margin": 2.0},
    )


def wall_with_gap(gap: float, x: float = 10.0, gap_centre: float = 10.0, radius: float = 0.5, size: float = 20.0):
    """Circles of ``radius`` along x = ``x``, overlapping, but for a gap of ``gap`` m between surfaces."""
    obstacles, y = [], gap_centre + gap / 2 + radius
    while y <= size:
        obstacles.append(Obstacle([x, y], radius))
        y += 1.5 * radius
    y = gap_centre - gap / 2 - radius
    while y >= 0:
        obstacles.append(Obstacle([x, y], radius))
        y -= 1.5 * radius
    return obstacles


def test_occupancy_grid_cells_by_hand():
    lay = Layout("one", 2, [1.0, 1.0], 0.0, [9.0, 9.0], obstacles=[Obstacle([5.0, 5.0], 1.0)])
    grid = occupancy_grid(lay, (10.0, 10.0), inflation=1.5, resolution=0.5)
    assert grid.blocked.shape == (20, 20)
    # cell (i, j) has its centre at ((i + 0.5) h, (j + 0.5) h); blocked iff closer than 2.5 m to (5, 5)
    # or closer than 1.5 m to a wall
    for i, j in itertools.product(range(20), repeat=2):
        x, y = (i + 0.5) * 0.5, (j + 0.5) * 0.5
        near_obstacle = math.hypot(x - 5.0, y - 5.0) < 2.5
        near_wall = min(x, y, 10 - x, 10 - y) < 1.5
        assert grid.blocked[i, j] == (near_obstacle or near_wall), (i, j)
    assert grid.cell_of([5.0, 5.0]) == (10, 10) and grid.cell_of([10.0, 0.0]) == (19, 0)


def test_moving_obstacles_are_not_in_the_grid():
    lay = Layout("m", 2, [1.0, 1.0], 0.0, [9.0, 9.0], obstacles=[Obstacle([5.0, 5.0], 1.0, [0.5, 0.0])])
    grid = occupancy_grid(lay, (10.0, 10.0), inflation=1.0, resolution=0.5, wall_margin=0.0)
    assert not grid.blocked.any()


def dijkstra_cost(blocked: np.ndarray, start, goal) -> float:
    """The shortest path cost in cells with 8 / 26 neighbours (an independent implementation)."""
    best = {start: 0.0}
    heap = [(0.0, start)]
    while heap:
        cost, cell = heapq.heappop(heap)
        if cell == goal:
            return cost
        if cost > best[cell]:
            continue
        for offset in itertools.product((-1, 0, 1), repeat=blocked.ndim):
            nxt = tuple(c + o for c, o in zip(cell, offset))
            if not any(offset) or any(n < 0 or n >= s for n, s in zip(nxt, blocked.shape)) or blocked[nxt]:
                continue
            new = cost + math.sqrt(sum(o * o for o in offset))
            if new < best.get(nxt, math.inf):
                best[nxt] = new
                heapq.heappush(heap, (new, nxt))
    return math.inf


def path_cost(cells) -> float:
    return sum(math.dist(a, b) for a, b in zip(cells[:-1], cells[1:]))


@pytest.mark.parametrize("dim,size,seed", [(2, 24, 0), (2, 24, 1), (2, 24, 2), (3, 9, 3)])
def test_astar_finds_a_shortest_path_and_none_when_disconnected(dim, size, seed):
    rng = np.random.default_rng(seed)
    for _ in range(6):
        blocked = rng.random((size,) * dim) < 0.3
        start, goal = (0,) * dim, (size - 1,) * dim
        blocked[start] = blocked[goal] = False
        cells = astar(blocked, start, goal)
        expected = dijkstra_cost(blocked, start, goal)
        assert connected(blocked, start, goal) == math.isfinite(expected)
        if math.isinf(expected):
            assert cells is None
            continue
        assert cells[0] == start and cells[-1] == goal
        assert all(not blocked[c] for c in cells)
        assert all(max(abs(a - b) for a, b in zip(p, q)) == 1 for p, q in zip(cells[:-1], cells[1:]))
        assert path_cost(cells) == pytest.approx(expected, rel=1e-5)


def test_astar_on_an_empty_grid_costs_the_octile_distance():
    for dim, goal in ((2, (17, 5)), (3, (9, 4, 2))):
        blocked = np.zeros((20,) * dim, dtype=bool)
        cells = astar(blocked, (0,) * dim, goal)
        assert path_cost(cells) == pytest.approx(float(octile_distance(np.array(goal))), rel=1e-6)
    assert octile_distance(np.array([3, 4])) == pytest.approx(4 + 3 * (math.sqrt(2) - 1))
    assert octile_distance(np.array([1, 2, 3])) == pytest.approx(
        3 + (math.sqrt(2) - 1) * 2 + math.sqrt(3) - math.sqrt(2)
    )


def test_empty_area_gives_the_straight_line_and_tortuosity_one():
    cfg = small_scenario()
    lay = Layout("empty", 2, [3.0, 4.0], 1.0, [16.0, 13.0])
    plan = plan_path(lay, cfg)
    np.testing.assert_allclose(plan.waypoints, [[3.0, 4.0], [16.0, 13.0]])
    assert plan.length == pytest.approx(math.dist([3.0, 4.0], [16.0, 13.0]))
    metrics = difficulty_metrics(plan.waypoints, np.zeros((0, 2)), np.zeros(0), cfg.area_max, 7.0, REQUIRED)
    assert metrics.tortuosity == 1.0


def test_wall_with_one_gap_the_path_goes_through_the_gap():
    cfg = small_scenario()
    obstacles = wall_with_gap(gap=4.0, gap_centre=15.0)
    lay = Layout("gap", 2, [3.0, 5.0], 0.0, [17.0, 5.0], obstacles=obstacles)
    plan = plan_path(lay, cfg, buffer=0.0)
    assert plan is not None
    points = plan.waypoints
    # where the path crosses x = 10 it lies in the gap, whose surfaces are at y = 13 and 17
    for a, b in zip(points[:-1], points[1:]):
        if (a[0] - 10.0) * (b[0] - 10.0) <= 0 and a[0] != b[0]:
            y = a[1] + (10.0 - a[0]) / (b[0] - a[0]) * (b[1] - a[1])
            assert 13.0 + REQUIRED - 1e-6 <= y <= 17.0 - REQUIRED + 1e-6
    centres = np.array([o.center for o in obstacles])
    radii = np.array([o.radius for o in obstacles])
    assert segments_clear(points[:-1], points[1:], centres, radii, REQUIRED).all()
    assert plan.length > math.dist([3.0, 5.0], [17.0, 5.0]) + 10  # the detour up to the gap and back


def test_a_gap_narrower_than_twice_the_clearance_has_no_path():
    cfg = small_scenario()
    lay = Layout("narrow", 2, [3.0, 10.0], 0.0, [17.0, 10.0], obstacles=wall_with_gap(gap=2.9))
    assert plan_path(lay, cfg) is None


def test_closed_ring_round_the_target_has_no_path():
    cfg = small_scenario()
    ring = [Obstacle([14 + 4 * math.cos(a), 10 + 4 * math.sin(a)], 0.8) for a in np.linspace(0, 2 * math.pi, 24, False)]
    lay = Layout("cup", 2, [3.0, 10.0], 0.0, [14.0, 10.0], target_radius=1.0, obstacles=ring)
    assert plan_path(lay, cfg) is None
    mouth = ring[:10] + ring[15:]  # five circles facing the start left out: a 4 m mouth
    open_ring = Layout("open", 2, [3.0, 10.0], 0.0, [14.0, 10.0], target_radius=1.0, obstacles=mouth)
    assert plan_path(open_ring, cfg) is not None  # the same ring with a mouth facing the start


def test_3d_wall_with_a_hole_path_goes_through_it_no_steeper_than_max_slope():
    cfg = small_scenario(dim=3, size=16.0)
    spheres = [
        Obstacle([8.0, y, z], 1.0)
        for y in np.arange(0.5, 16.0, 1.5)
        for z in np.arange(0.5, 16.0, 1.5)
        if math.hypot(y - 11.0, z - 11.0) > 3.2
    ]
    lay = Layout("hole", 3, [3.0, 4.0, 4.0], 0.0, [13.0, 5.0, 5.0], obstacles=spheres)
    plan = plan_path(lay, cfg, OracleConfig(resolution_3d=0.5), buffer=0.0)
    assert plan is not None
    points = plan.waypoints
    centres, radii = np.array([o.center for o in spheres]), np.array([o.radius for o in spheres])
    assert segments_clear(points[:-1], points[1:], centres, radii, REQUIRED).all()
    delta = np.diff(points, axis=0)
    assert (np.abs(delta[:, 2]) <= MAX_SLOPE * np.linalg.norm(delta[:, :2], axis=1) + 1e-9).all()
    crossings = [
        a + (8.0 - a[0]) / (b[0] - a[0]) * (b - a) for a, b in zip(points[:-1], points[1:]) if a[0] < 8.0 <= b[0]
    ]
    assert len(crossings) == 1 and math.hypot(crossings[0][1] - 11.0, crossings[0][2] - 11.0) < 3.2 - 1.0


def test_the_torch_clearance_field_agrees_with_the_occupancy_grid():
    import torch

    from etsac.sim.layouts.scene import scene_from_layouts
    from etsac.sim.planning import clearance_field, wall_distance

    rng = np.random.default_rng(5)
    for dim, resolution in ((2, 0.25), (3, 0.5)):
        area = (20.0,) * dim
        layouts = []
        for n in (0, 3, 7):  # a layout without obstacles among them
            obstacles = [Obstacle(list(rng.uniform(0, 20, dim)), float(rng.uniform(0.5, 3))) for _ in range(n)]
            layouts.append(Layout(f"l{n}", dim, [1.0] * dim, 0.0, [19.0] * dim, obstacles=obstacles))
        scene = scene_from_layouts(layouts, 7, area, "cpu", torch.float64)
        field = clearance_field(scene.obstacle_center, scene.obstacle_radius, scene.obstacle_active, area, resolution)
        walls = wall_distance(area, resolution, dtype=torch.float64)
        assert field.shape == (3,) + (int(20 / resolution),) * dim and torch.isinf(field[0]).all()
        for lay, one in zip(layouts, field):
            grid = occupancy_grid(lay, area, inflation=1.5, resolution=resolution, wall_margin=0.75)
            np.testing.assert_array_equal(grid.blocked, ((one < 1.5) | (walls < 0.75)).numpy())
    # by hand: the cell centred at (0.125, 0.125) lies 0.125 m from two walls and sqrt(2) 4.875 - 1 from (5, 5)
    one = clearance_field(
        torch.tensor([[[5.0, 5.0]]]), torch.tensor([[1.0]]), torch.tensor([[True]]), (10.0, 10.0), 0.25
    )
    assert float(one[0, 0, 0]) == pytest.approx(math.sqrt(2) * 4.875 - 1.0)
    assert float(wall_distance((10.0, 10.0), 0.25)[0, 0]) == pytest.approx(0.125)


def test_centring_moves_a_corner_to_the_middle_of_a_gap():
    from etsac.sim.planning.shortening import centre_waypoints

    centres, radii = np.array([[10.0, -2.5], [10.0, 2.5]]), np.array([1.0, 1.0])  # surfaces at y = -1.5, 1.5
    waypoints = np.array([[0.0, 0.0], [10.0, 0.5], [20.0, 0.0]])  # the corner 1 m from the upper surface
    moved = centre_waypoints(waypoints, centres, radii, inflation=1.0, reach=1.0, step=0.05)
    np.testing.assert_allclose(moved[[0, 2]], waypoints[[0, 2]])  # the ends stay
    # the path now crosses the gap in its middle, 1.5 m from both surfaces (it grazed one at 1 m)
    a, b = moved[0], moved[1] if moved[1, 0] >= 10.0 else moved[2]
    assert abs(a[1] + (10.0 - a[0]) / (b[0] - a[0]) * (b[1] - a[1])) <= 0.05
    clearance = (segment_point_distance(moved[:-1], moved[1:], centres) - radii).min()
    assert (
        clearance == pytest.approx(1.5, abs=0.05)
        and clearance > (segment_point_distance(waypoints[:-1], waypoints[1:], centres) - radii).min() + 0.4
    )
