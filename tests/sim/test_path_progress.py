"""The progress reward along the free path (``reward.progress_distance=path``, not in the paper): the
distance field against hand-computed ways round, its interpolation, batched = one-by-one, and the
environment's r_p (telescoping, the cup, resume, compiled = eager)."""

from __future__ import annotations

import math

import pytest
import torch

from etsac.sim import make_env, scenario_config
from etsac.sim.task.path_distance import moves, path_distance_at, path_distance_field

from .conftest import env_with_layouts, layout

AREA_2D, AREA_3D = (50.0, 50.0), (50.0, 50.0, 50.0)
PATH = {"progress_weight": 0.1, "progress_distance": "path"}


def _field(target, obstacles, area=AREA_2D, resolution=0.5, inflation=1.0, dtype=torch.float64):
    """The field of one layout: ``obstacles`` a list of (centre, radius)."""
    dim = len(target)
    k = max(1, len(obstacles))
    centre = torch.zeros(1, k, dim, dtype=dtype)
    radius = torch.zeros(1, k, dtype=dtype)
    static = torch.zeros(1, k, dtype=torch.bool)
    for slot, (c, r) in enumerate(obstacles):
        centre[0, slot], radius[0, slot], static[0, slot] = torch.tensor(c, dtype=dtype), r, True
    tc = torch.tensor([target], dtype=dtype)
    return path_distance_field(
        tc, torch.tensor([2.0], dtype=dtype), centre, radius, static, area, resolution, inflation
    )


def _at(field, point, resolution=0.5):
    return path_distance_at(field, torch.tensor([point], dtype=field.dtype), resolution).item()


def test_the_moves_are_the_neighbours_of_a_cell():
    assert len(moves(2)) == 8 and (1, 1) in moves(2) and (0, 0) not in moves(2)
    assert len(moves(3)) == 26


@pytest.mark.parametrize("point", [[10.0, 25.0], [10.0, 5.0], [45.0, 45.0], [30.0, 12.5]])
def test_on_open_water_the_field_is_the_straight_distance_within_the_moves_bound_in_2d(point):
    field = _field([40.0, 25.0], [])
    straight = math.dist(point, [40.0, 25.0])
    assert straight * 0.999 <= _at(field, point) <= straight * 1.083 + 0.05


def test_on_open_water_the_field_is_the_straight_distance_within_the_moves_bound_in_3d():
    field = _field([40.0, 25.0, 25.0], [], area=AREA_3D, resolution=1.5)
    for point in ([10.0, 25.0, 25.0], [10.0, 10.0, 40.0]):
        straight = math.dist(point, [40.0, 25.0, 25.0])
        value = path_distance_at(field, torch.tensor([point], dtype=field.dtype), 1.5).item()
        assert straight * 0.999 <= value <= straight * 1.13 + 0.1


def test_at_the_target_centre_the_field_is_zero():
    assert _at(_field([40.25, 25.25], []), [40.25, 25.25]) == pytest.approx(0.0, abs=1e-9)


def test_behind_a_wall_the_field_is_the_way_round_its_end():
    """A wall of overlapping discs along x = 25 from y = 0 to about 40 m: from (10, 10) to the target
    at (40, 10) the way runs round the wall's end, its discs' surface plus rho_c = 1 m further."""
    wall = [([25.0, y], 2.0) for y in range(0, 41, 2)]  # discs of radius 2 every 2 m: a closed wall to y = 42
    field = _field([40.0, 10.0], wall)
    end = (25.0, 42.0 + 1.0)  # the wall's top surface, inflated by rho_c
    way_round = math.dist((10.0, 10.0), end) + math.dist(end, (40.0, 10.0))
    value = _at(field, [10.0, 10.0])
    assert way_round * 0.98 <= value <= way_round * 1.12  # the octile bound 1.08, and the arc round the end
    assert value > 1.8 * math.dist((10.0, 10.0), (40.0, 10.0))  # far more than the straight line


def test_a_region_cut_off_from_the_target_gets_no_progress():
    """A vehicle inside a closed ring: every cell there holds the same value, so moving pays nothing."""
    angles = [2 * math.pi * k / 24 for k in range(24)]
    ring = [([10.0 + 6 * math.cos(a), 25.0 + 6 * math.sin(a)], 1.5) for a in angles]
    field = _field([40.0, 25.0], ring)
    inside = [_at(field, p) for p in ([10.0, 25.0], [11.0, 26.0], [9.0, 23.5])]
    assert inside[0] == inside[1] == inside[2]
    assert math.isfinite(inside[0]) and inside[0] > 50.0


def test_interpolation_is_exact_at_cell_centres_and_for_a_linear_field():
    shape, h = (8, 6), 0.5
    xs = (torch.arange(shape[0], dtype=torch.float64) + 0.5) * h
    ys = (torch.arange(shape[1], dtype=torch.float64) + 0.5) * h
    linear = (2.0 * xs[:, None] - 3.0 * ys[None, :] + 1.0)[None]  # (1, 8, 6)
    for point in ([0.75, 1.25], [1.1, 2.3], [3.2, 0.4]):
        expected = 2.0 * point[0] - 3.0 * point[1] + 1.0
        assert path_distance_at(linear, torch.tensor([point], dtype=torch.float64), h).item() == pytest.approx(expected)


def test_batched_fields_equal_one_by_one():
    dtype = torch.float64
    targets = torch.tensor([[40.0, 25.0], [10.0, 40.0], [25.0, 25.0]], dtype=dtype)
    centre = torch.tensor([[[25.0, 25.0], [30.0, 10.0]], [[20.0, 30.0], [0.0, 0.0]], [[10.0, 10.0], [40.0, 40.0]]])
    centre = centre.to(dtype)
    radius = torch.tensor([[4.0, 3.0], [5.0, 0.0], [2.0, 3.5]], dtype=dtype)
    static = torch.tensor([[True, True], [True, False], [True, True]])
    radii = torch.full((3,), 2.0, dtype=dtype)
    batched = path_distance_field(targets, radii, centre, radius, static, AREA_2D, 0.5, 1.0)
    for i in range(3):
        alone = path_distance_field(
            targets[i : i + 1],
            radii[i : i + 1],
            centre[i : i + 1],
            radius[i : i + 1],
            static[i : i + 1],
            AREA_2D,
            0.5,
            1.0,
        )
        assert torch.equal(batched[i : i + 1], alone)


def _cup():
    """A cup of discs open towards the start (x = 10), its bottom between the vehicle and the target."""
    arc = [
        ([22.0 + 6 * math.cos(a), 25.0 + 6 * math.sin(a)], 1.5)
        for a in [i * math.pi / 8 - math.pi / 2 for i in range(9)]
    ]
    return layout(2, [10.0, 25.0], heading=0.0, target=[45.0, 25.0], obstacles=arc)


def test_in_a_cup_the_path_progress_costs_where_the_straight_one_pays():
    """Full surge from (10, 25) into the cup's mouth (x = 22) and on to its bottom (x = 28)."""
    action = torch.tensor([[1.0, 0.0]], dtype=torch.float64)
    total, inside = {}, {}
    for name, reward in (("straight", {"progress_weight": 0.1}), ("path", PATH)):
        env, _ = env_with_layouts(2, [_cup()], reward=reward, max_obstacles=9)
        total[name] = inside[name] = 0.0
        for _ in range(60):
            _, _, terminated, truncated, info = env.step(action)
            r_p = info["reward_components"]["r_p"].item()
            total[name] += r_p
            if env.eta[0, 0].item() > 22.0 and not bool(terminated | truncated):
                inside[name] += r_p
            if bool(terminated | truncated):
                break
    assert total["straight"] > 0.5 and inside["straight"] > 0.2  # metres gained on the line, into the cup
    assert inside["path"] < -0.1  # past the mouth the way round grows longer


def test_a_step_gains_at_most_the_metres_it_moved():
    """Where a colliding vehicle ends inside the cup's bottom the field may hold the far side's
    distance; every step's progress, the colliding one's included, is clipped to 1.15 x the metres moved."""
    env, _ = env_with_layouts(2, [_cup()], reward=PATH, max_obstacles=9)
    action = torch.tensor([[1.0, 0.0]], dtype=torch.float64)
    for _ in range(60):
        before = env.eta[0, :2].tolist()
        _, _, terminated, truncated, info = env.step(action)
        r_p = info["reward_components"]["r_p"].item()
        if bool(terminated | truncated):  # the auto-reset moved the vehicle: a step moves < 2 m
            assert abs(r_p) <= 0.1 * 1.15 * 2.0
            break
        assert abs(r_p) <= 0.1 * 1.15 * math.dist(before, env.eta[0, :2].tolist()) + 1e-12
    else:
        raise AssertionError("full surge at the cup's bottom should end in a collision")


def test_path_progress_telescopes_over_an_episode():
    """The r_p of an episode sums to w (distance at the start - distance at the end) along the field."""
    env, _ = env_with_layouts(2, [_cup()], reward=PATH, max_obstacles=9)
    field, h = env._path_field.clone(), env.cfg.reward.path_resolution
    start = path_distance_at(field, env.eta[:, :2], h).item()
    generator = torch.Generator().manual_seed(0)
    total = 0.0
    for _ in range(30):
        action = torch.rand(1, 2, generator=generator, dtype=torch.float64) * 2 - 1
        _, _, terminated, truncated, info = env.step(action)
        total += info["reward_components"]["r_p"].item()
        assert not bool(terminated | truncated)
    end = path_distance_at(field, env.eta[:, :2], h).item()
    assert total == pytest.approx(0.1 * (start - end), abs=1e-9)


def assert_random_episodes_resume_exactly(reward: dict, families: list[str]) -> None:
    """Six random steps of dynamic2d on ``families`` with ``reward``, saved and loaded: the loaded
    environment's next six rewards equal the first's, bit for bit."""
    cfg = scenario_config("dynamic2d", reward=reward)
    cfg.layout.families = families
    first = make_env(cfg, 4, seed=5, dtype=torch.float64)
    first.reset()
    generator = torch.Generator().manual_seed(1)
    actions = [torch.rand(4, 2, generator=generator, dtype=torch.float64) * 2 - 1 for _ in range(12)]
    for action in actions[:6]:
        first.step(action)
    second = make_env(cfg, 4, seed=5, dtype=torch.float64)
    second.load_state_dict(first.state_dict())
    for action in actions[6:]:
        _, reward_a, _, _, _ = first.step(action)
        _, reward_b, _, _, _ = second.step(action)
        assert torch.equal(reward_a, reward_b)


def test_random_episodes_with_path_progress_resume_exactly():
    """The field is not saved: a loaded environment computes it again and steps on identically."""
    assert_random_episodes_resume_exactly(PATH, ["cup", "forest"])


def test_path_progress_is_refused_without_a_progress_weight():
    with pytest.raises(ValueError, match="progress_distance=path.*progress_weight"):
        scenario_config("static2d", reward={"progress_distance": "path"}).validate()
    with pytest.raises(ValueError, match="reward.path_resolution"):
        scenario_config("static2d", reward={**PATH, "path_resolution": 0.0}).validate()
    with pytest.raises(ValueError, match="progress_distance.*straight, path"):
        scenario_config("static2d", reward={**PATH, "progress_distance": "geodesic"}).validate()


@pytest.mark.slow
def test_the_compiled_step_equals_eager_with_path_progress():
    from .test_compile import assert_steps_agree

    cfg = scenario_config("dynamic2d", reward=PATH)
    cfg.layout.families = ["bench"]
    eager = make_env(cfg, 8, seed=2)
    fast = make_env(cfg, 8, seed=2, compile=True)
    eager.reset(), fast.reset()
    assert_steps_agree(eager, fast, steps=30)


def test_the_field_has_no_cliffs_on_the_way_into_an_obstacle():
    """Along a line from open water into an obstacle's centre, sampled every 5 cm, the field changes by
    at most the distance moved (within the moves' bound): a vehicle that collides sees no jump."""
    field = _field([40.0, 25.0], [([25.0, 25.0], 6.0), ([12.0, 35.0], 3.0)], resolution=1.0)
    assert torch.isfinite(field).all()
    for start in ([10.0, 25.0], [25.0, 5.0], [12.0, 45.0]):
        centre = [25.0, 25.0] if start[1] != 45.0 else [12.0, 35.0]
        points = torch.stack(
            [torch.tensor(start) + t * (torch.tensor(centre) - torch.tensor(start)) for t in torch.linspace(0, 1, 400)]
        )
        values = path_distance_at(field.expand(400, -1, -1), points.to(field.dtype), 1.0)
        step = math.dist(start, centre) / 399
        assert (values[1:] - values[:-1]).abs().max().item() <= 1.5 * step + 1.0  # at most a cell's worth
