"""Random layouts (etsac/sim/layouts/random_layouts.py) are feasible: clear of the start and the target, far
enough apart, inside the area, with moving obstacles exactly in the dynamic scenarios."""

from __future__ import annotations

import math

import pytest
import torch

from etsac.sim import SCENARIOS, make_env, rng, scenario_config
from etsac.sim.layouts.random_layouts import sample_scenes

TOL = 1e-4  # m; layouts are drawn in float32


def _check_feasible(env):
    cfg, sc, lay = env.cfg, env.scene, env.cfg.layout
    dim = cfg.dim
    area = torch.tensor(cfg.area_max, dtype=torch.float64)
    start = sc.start_eta[:, :dim].double()
    target = sc.target_center.double()
    m = lay.boundary_margin
    for point in (start, target):
        assert bool(((point >= m - TOL) & (point <= area - m + TOL)).all())
    assert bool(((target - start).norm(dim=-1) >= lay.min_start_target_distance - TOL).all())
    heading = sc.start_eta[:, -1]
    assert bool(((heading >= -math.pi) & (heading < math.pi)).all())
    if dim == 3:
        assert bool((sc.start_eta[:, 3] == 0).all())
    assert bool((sc.target_radius == cfg.target_radius).all())
    total = lay.num_static + lay.num_moving
    assert bool((sc.obstacle_active.sum(dim=1) == total).all())
    assert bool((sc.obstacle_moving.sum(dim=1) == lay.num_moving).all())
    assert not bool((sc.obstacle_moving & ~sc.obstacle_active).any())
    active = sc.obstacle_active
    center = sc.obstacle_center.double()
    radius = sc.obstacle_radius.double()
    surface_to_start = (center - start[:, None]).norm(dim=-1) - radius
    surface_to_target = (center - target[:, None]).norm(dim=-1) - radius - sc.target_radius.double()[:, None]
    assert bool((surface_to_start[active] >= lay.start_clearance - TOL).all()), "an obstacle crowds the start"
    assert bool((surface_to_target[active] >= lay.target_clearance - TOL).all()), "an obstacle crowds the target"
    assert bool(((center >= -TOL) & (center <= area + TOL)).all(dim=-1)[active].all()), "a centre outside the area"
    moving, static = sc.obstacle_moving, active & ~sc.obstacle_moving
    if lay.num_moving:
        low = radius[..., None]
        inside = ((center >= low - TOL) & (center <= area - low + TOL)).all(dim=-1)
        assert bool(inside[moving].all()), "a moving obstacle sticks out of the area"
        speed = sc.obstacle_velocity.double().norm(dim=-1)[moving]
        assert bool(((speed >= lay.moving_speed[0] - TOL) & (speed <= lay.moving_speed[1] + TOL)).all())
        assert bool(
            ((radius[moving] >= lay.moving_radius[0] - TOL) & (radius[moving] <= lay.moving_radius[1] + TOL)).all()
        )
    assert bool((sc.obstacle_velocity[static] == 0).all())
    assert bool(((radius[static] >= lay.static_radius[0] - TOL) & (radius[static] <= lay.static_radius[1] + TOL)).all())


@pytest.mark.parametrize("scenario", SCENARIOS)
def test_random_layouts_are_feasible(scenario):
    env = make_env(scenario, 64, seed=2024)
    for _ in range(2):  # two episodes each
        env.reset()
        _check_feasible(env)
    moving = env.cfg.layout.num_moving
    assert moving == (2 if scenario.startswith("dynamic") else 0)


def test_uniform_placement_is_feasible_too():
    env = make_env("dynamic3d", 32, seed=7, layout={"placement": "uniform"})
    env.reset()
    _check_feasible(env)


def test_corridor_places_obstacles_near_the_start_target_segment():
    env = make_env("static2d", 32, seed=1, layout={"placement": "corridor"})  # task=corridor's placement
    env.reset()
    sc, lay = env.scene, env.cfg.layout
    s, t = sc.start_eta[:, None, :2], sc.target_center[:, None]
    c = sc.obstacle_center
    frac = ((c - s) * (t - s)).sum(-1) / ((t - s) ** 2).sum(-1)
    # a point of the segment's corridor_span plus an offset of at most corridor_halfwidth per axis
    reach = lay.corridor_halfwidth * math.sqrt(2)
    dist_to_line = ((c - s) - frac[..., None] * (t - s)).norm(dim=-1)
    assert bool((dist_to_line <= reach + 1e-4).all())


def test_the_default_placement_is_uniform_over_the_area():
    cfg = scenario_config("static2d")
    assert cfg.layout.placement.value == "uniform" and cfg.integration.control_period == 0.5 and cfg.max_steps == 100
    assert scenario_config("dynamic3d").max_steps == 125


def test_layout_depends_only_on_key_and_episode():
    cfg = scenario_config("dynamic2d")
    keys = rng.stream_keys(torch.tensor([5, 6, 7]))
    episodes = torch.tensor([0, 3, 1])
    together = sample_scenes(cfg, keys, episodes)
    alone = sample_scenes(cfg, keys[1:2], episodes[1:2])
    for name, value in vars(alone).items():
        assert torch.equal(getattr(together, name)[1:2], value), name


def test_infeasible_constraints_raise_a_clear_error():
    env = make_env("static2d", 2, seed=0, layout={"start_clearance": 60.0})
    with pytest.raises(
        RuntimeError,
        match=r"could not draw a feasible obstacle.* for 2 vehicle\(s\).*relax the scenario.s layout constraints",
    ):
        env.reset()


@pytest.mark.parametrize("name", ["static2d", "dynamic3d"])
def test_chunked_candidates_give_the_layouts_of_all_sixteen_at_once(name, monkeypatch):
    """_draw looks at each round's candidates in chunks; the first feasible one must not change."""
    from etsac.sim import rng, scenario_config
    from etsac.sim.layouts import random_layouts as generator

    cfg = scenario_config(name, layout={"min_start_target_distance": 38.0})  # many rejections
    keys = rng.stream_keys(torch.arange(300, dtype=torch.int64))
    episode = torch.arange(300, dtype=torch.int64) % 7
    chunked = generator.sample_scenes(cfg, keys, episode)
    monkeypatch.setattr(generator, "_CHUNKS", (0, generator._CANDIDATES))
    whole = generator.sample_scenes(cfg, keys, episode)
    for field, value in vars(whole).items():
        assert torch.equal(getattr(chunked, field), value), field


def test_more_obstacle_than_area_is_refused_with_the_count_that_fits():
    with pytest.raises(ValueError) as refused:
        scenario_config("static2d", layout={"num_static": 100_000})
    # 100,000 discs of 2 m cover 100,000 * pi * 4 = 1,256,637 m^2; the 50 m x 50 m area holds 198 of them
    assert str(refused.value) == (
        "scenario 'static2d': layout.num_static=100000 and num_moving=0 obstacles of the smallest radii "
        "(static_radius 2.0 m, moving_radius 2.0 m) cover 1,256,637 m^2, more than the whole mission area "
        "(2,500 m^2); at most 198 static ones fit beside the moving ones: lower the counts or the radii."
    )
    scenario_config("static2d", layout={"num_static": 198})  # the bound itself is accepted
    with pytest.raises(ValueError, match=r"at most 196 static ones fit beside the moving ones"):
        # two moving balls of 2 m take 2 * pi * 4 m^2 of the 2,500: 196 static discs of 2 m are left
        scenario_config("dynamic2d", layout={"num_static": 197})
    with pytest.raises(ValueError, match=r"cover 2,094,395 m\^3, more than the whole mission area \(125,000 m\^3\)"):
        scenario_config("static3d", layout={"num_static": 62_500})  # 62,500 balls of 2 m: 2.09e6 m^3


def test_a_wall_of_many_small_obstacles_passes_and_is_drawn():
    # 1,500 obstacles of 0.5 m (1,178 m^2 of the 2,500) in a corridor across the area: a wall
    layout = {"num_static": 1500, "static_radius": [0.5, 0.5], "placement": "corridor", "corridor_halfwidth": 2.0}
    env = make_env("static2d", 2, seed=3, compile=False, layout=layout)
    env.reset()
    assert env.scene.obstacle_radius.shape == (2, 1500) and bool(env.scene.obstacle_active.all())
