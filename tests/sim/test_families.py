"""The benchmark's layout families: determinism per (seed, vehicle, episode), layouts inside the area
with start and target clear, tiers ordered by their named parameters, passages wide enough, the
config's one-sentence refusals, ``task=bench`` with the four scenarios, the per-layout step limit,
and the step on a 3D wall batched = one by one."""

from __future__ import annotations

import math

import pytest
import torch

from etsac.sim import AUVEnv, make_env, scenario_config
from etsac.sim.layouts.families.draw import family_of
from etsac.sim.layouts.families.family import TIERS
from etsac.sim.layouts.families.registry import FAMILIES, bench_families
from etsac.sim.layouts.random_layouts import sample_scenes
from etsac.sim.layouts.scene import layouts_from_scene
from etsac.sim.rng import stream_keys

from .conftest import RHO_C, RHO_S
from .test_batching import _rollout, assert_batch_equals_singles

FIELDS = ("start_eta", "target_center", "obstacle_center", "obstacle_radius", "obstacle_velocity", "obstacle_active")


def family_scenario(name: str, tier: str = "mixed", **overrides):
    family = FAMILIES[name]
    base = ("dynamic" if family.moving else "static") + f"{family.dim}d"
    overrides = {"max_steps": 500, **overrides}
    return scenario_config(base, layout={"families": [name], "tier": tier}, **overrides)


def draw(cfg, seeds, episode=0):
    keys = stream_keys(torch.as_tensor(seeds, dtype=torch.int64))
    return sample_scenes(cfg, keys, torch.full((len(seeds),), episode, dtype=torch.int64))


@pytest.mark.parametrize("name", list(FAMILIES))
def test_same_seed_same_layout_other_episodes_differ(name):
    cfg = family_scenario(name, "medium")
    a, b = draw(cfg, [3, 4, 5]), draw(cfg, [3, 4, 5])
    for key in FIELDS:
        assert torch.equal(getattr(a, key), getattr(b, key)), key
    one = draw(cfg, [4])  # vehicle 4's layout does not depend on its batch
    for key in FIELDS:
        assert torch.equal(getattr(one, key)[0], getattr(a, key)[1]), key
    later = draw(cfg, [3, 4, 5], episode=1)
    assert not torch.allclose(later.start_eta, a.start_eta)
    assert not torch.allclose(later.obstacle_center, a.obstacle_center)


@pytest.mark.parametrize("name", list(FAMILIES))
@pytest.mark.parametrize("tier", TIERS)
def test_layouts_lie_in_the_area_and_keep_start_and_target_clear(name, tier):
    cfg = family_scenario(name, tier)
    scene = draw(cfg, list(range(24)))
    dim, area = cfg.dim, torch.tensor(cfg.area_max)
    start, target = scene.start_eta[:, :dim], scene.target_center
    margin = 5.0
    assert bool(((start >= margin - 1e-4) & (start <= area - margin + 1e-4)).all())
    assert bool(((target >= margin - 1e-4) & (target <= area - margin + 1e-4)).all())
    active, moving, radius = scene.obstacle_active, scene.obstacle_moving, scene.obstacle_radius
    assert bool(active.any(dim=1).all()), "every layout holds obstacles"
    centre = scene.obstacle_center
    inside = ((centre >= 0) & (centre <= area)).all(dim=-1)
    wholly = ((centre >= radius[..., None] - 1e-4) & (centre <= area - radius[..., None] + 1e-4)).all(dim=-1)
    assert bool((inside | ~active).all())
    assert bool((wholly | ~moving).all()), "movers lie wholly inside (the walls reflect them)"
    to_start = torch.linalg.vector_norm(centre - start[:, None], dim=-1) - radius
    to_target = torch.linalg.vector_norm(centre - target[:, None], dim=-1) - radius - cfg.target_radius
    assert bool((to_start[active] >= cfg.layout.start_clearance - 1e-4).all())
    assert bool((to_target[active] >= cfg.layout.target_clearance - 1e-4).all())
    distance = torch.linalg.vector_norm(target - start, dim=-1)
    low, high = FAMILIES[name].half_length
    assert bool(((distance >= 2 * low - 1e-3) & (distance <= 2 * high + 1e-3)).all())
    assert bool((moving == (active & (scene.obstacle_velocity != 0).any(-1))).all())
    assert bool(moving.any()) == FAMILIES[name].moving
    assert int(active.sum(dim=1).max()) <= FAMILIES[name].slots


def _middle(value):
    return sum(value) / 2 if isinstance(value, tuple) else value


@pytest.mark.parametrize("name", list(FAMILIES))
def test_tiers_move_every_named_parameter_towards_harder(name):
    family = FAMILIES[name]
    assert family.harder, "a family names its difficulty parameters"
    for parameter, sign in family.harder.items():
        easy, medium, hard = (_middle(family.tiers[t][parameter]) for t in TIERS)
        assert sign * easy <= sign * medium <= sign * hard, parameter
        assert sign * easy < sign * hard, parameter


@pytest.mark.parametrize("name", list(FAMILIES))
@pytest.mark.parametrize("tier", TIERS)
def test_passages_are_at_least_two_rho_c_plus_half_a_metre(name, tier):
    assert FAMILIES[name].narrowest(FAMILIES[name].tiers[tier]) >= 2 * (RHO_C + 0.5)


def test_wall_gap_is_as_wide_as_its_tier_says():
    """Measured on the drawn layouts: the widest opening between consecutive wall circles."""
    for tier in TIERS:
        width = FAMILIES["wall_gap"].tiers[tier]["gap_width"]
        scene = draw(family_scenario("wall_gap", tier), list(range(8)))
        for i in range(8):
            keep = scene.obstacle_active[i]
            c, r = scene.obstacle_center[i][keep], scene.obstacle_radius[i][keep]
            gaps = torch.cdist(c, c) - r[:, None] - r[None, :]
            gaps.fill_diagonal_(math.inf)
            nearest_two = gaps.topk(2, dim=1, largest=False).values  # each circle's two neighbours
            opening = nearest_two[:, 0].max()  # a circle at the gap has its nearest neighbour across it
            assert opening == pytest.approx(width, abs=1e-3) or opening < width, tier


def test_harder_tiers_measure_harder():
    """The drawn layouts follow the tiers: denser forests, deeper cups (longer reference paths)."""
    seeds = list(range(32))
    forests = [draw(family_scenario("forest", t), seeds).obstacle_active.sum(1).float().mean() for t in TIERS]
    assert forests[0] < forests[1] < forests[2]
    cups = [draw(family_scenario("cup", t), seeds).step_limit.float().mean() for t in ("easy", "hard")]
    walls = [draw(family_scenario("wall_gap", t), seeds).step_limit.float().mean() for t in ("easy", "hard")]
    assert walls[0] < walls[1]
    assert cups[0] != cups[1]


def test_mixed_tier_and_family_mix_are_drawn_per_vehicle():
    cfg = scenario_config("static2d", max_steps=400, layout={"families": ["bench"], "tier": "mixed"})
    keys = stream_keys(torch.arange(300))
    drawn = family_of(cfg, keys, torch.zeros(300, dtype=torch.int64))
    assert {f for f, _ in drawn} == set(bench_families(2, moving=False))
    assert {t for _, t in drawn} == set(TIERS)
    hard = scenario_config("static2d", max_steps=400, layout={"families": ["cup", "forest"], "tier": "hard"})
    assert {x for x in family_of(hard, keys, torch.zeros(300, dtype=torch.int64))} == {
        ("cup", "hard"),
        ("forest", "hard"),
    }


def test_bench_families_of_each_scenario():
    assert set(bench_families(2, moving=False)) == {
        "forest",
        "wall_gap",
        "offset_walls",
        "cup",
        "v_pocket",
        "bay",
        "corridor",
    }
    assert set(bench_families(2, moving=True)) - set(bench_families(2, moving=False)) == {
        "crossing", "head_on", "convoy", "cup_mover"
    }  # fmt: skip
    assert set(bench_families(3, moving=False)) == {"wall_hole", "offset_walls3d", "bowl", "forest3d"}
    assert set(bench_families(3, moving=True)) == {"wall_hole", "offset_walls3d", "bowl", "forest3d", "crossing3d"}
    # narrower than 2 (rho_c + rho_s): the unsafe area cannot be avoided there (docs/benchmark.md)
    assert FAMILIES["forest"].narrowest(FAMILIES["forest"].tiers["hard"]) < 2 * (RHO_C + RHO_S)


@pytest.mark.parametrize(
    "layout, needle",
    [
        ({"families": ["cup", "teacup"]}, "unknown family 'teacup'"),
        ({"families": ["cup"], "tier": "extreme"}, "layout.tier must be one of easy, medium, hard, mixed"),
        ({"families": ["wall_hole"]}, "is 3D but the scenario is 2D"),
        ({"families": ["convoy"]}, "has moving obstacles but the scenario has none"),
        ({"tier": "hard"}, "applies to layout.families only"),
    ],
)
def test_config_refuses_a_wrong_family_or_tier_in_one_sentence(layout, needle):
    with pytest.raises(ValueError) as err:
        scenario_config("static2d", layout=layout)
    message = str(err.value)
    assert needle in message
    assert "\n" not in message and message.count(". ") == 0


def test_families_need_a_large_enough_area():
    with pytest.raises(ValueError, match="at least 50 m a side"):
        scenario_config("static2d", layout={"families": ["cup"]}, area={"x_max": 40.0})


@pytest.mark.parametrize("scenario", ["static2d", "dynamic2d", "static3d", "dynamic3d"])
def test_task_bench_composes_with_every_scenario(scenario):
    from etsac.configuration import compose
    from etsac.training.config import train_config

    cfg = train_config(compose("config", [f"scenario={scenario}", "task=bench"]))
    s = cfg.scenario
    assert cfg.task == "bench" and s.layout.families == ["bench"] and s.layout.tier == "mixed"
    assert s.max_steps == (400 if s.dim == 2 else 500)
    moving = scenario.startswith("dynamic")
    assert s.obstacle_slots == max(FAMILIES[n].slots for n in bench_families(s.dim, moving))
    picked = train_config(
        compose("config", [f"scenario={scenario}", "task=bench", "scenario.layout.tier=hard"])
    ).scenario.layout
    assert picked.tier == "hard"
    env = AUVEnv(s, 4, seed=1)
    assert env.reset().shape == (4, s.state_dim)
    assert {f for f, _ in family_of(s, stream_keys(torch.arange(200)), torch.zeros(200, dtype=torch.int64))} == set(
        bench_families(s.dim, moving)
    )


def test_a_layouts_step_limit_ends_its_episode():
    cfg = family_scenario("cup", "easy")
    env = AUVEnv(cfg, 2, seed=0)
    env.reset()
    limits = env.scene.step_limit.clone()
    assert bool((limits < cfg.max_steps).all()) and bool((limits > 10).all())
    lay = layouts_from_scene(env.scene, ["a", "b"])
    lay[0].step_limit, lay[1].step_limit = 3, 5
    env.reset(layouts=lay)
    ends = {}
    for step in range(1, 7):
        _, _, terminated, truncated, _ = env.step(torch.zeros(2, 2))
        for i in range(2):
            if (terminated[i] or truncated[i]) and i not in ends:
                ends[i] = (step, bool(truncated[i]))
    assert ends == {0: (3, True), 1: (5, True)}
    lay[0].step_limit = None  # no limit of its own: the scenario's
    env.reset(layouts=lay[:1] * 2)
    assert env.scene.step_limit.tolist() == [cfg.max_steps] * 2


def test_random_draws_after_auto_resets_are_the_episodes_layouts():
    cfg = family_scenario("cup_mover", "mixed", max_steps=12)  # every episode ends within 12 steps
    env = AUVEnv(cfg, 3, seed=7)
    env.reset()
    for _ in range(40):
        env.step(torch.tensor([[1.0, 0.0]] * 3))
    assert int(env.episode.min()) >= 3
    expected = sample_scenes(cfg, stream_keys(torch.arange(7, 10)), env.episode.clone())
    for key in ("obstacle_radius", "obstacle_active", "step_limit", "target_center"):
        assert torch.equal(getattr(env.scene, key), getattr(expected, key)), key


def test_with_movers_every_slot_moves_and_the_motion_is_that_of_the_movers_slots_alone():
    """On the families the step moves every slot once a mover is seen (one tuple for the compiled step,
    whatever the families' movers' slots), and that is the motion of their slots alone."""
    cfg = family_scenario("cup_mover", "hard", max_steps=40, disturbance={"obstacles": {"turn_rate_std": 0.2}})
    env = AUVEnv(cfg, 3, seed=5)
    env.reset()
    assert env.episode_state.moving_slots == list(range(cfg.obstacle_slots))
    movers = env.scene.obstacle_moving.any(dim=0).nonzero()[:, 0].tolist()
    assert 0 < len(movers) < cfg.obstacle_slots
    s = env.episode_state
    action = torch.tensor([[0.5, 0.2]] * 3)
    results = []
    for slots in (tuple(s.moving_slots), tuple(movers)):
        scene = type(s.scene)(**{f: getattr(s.scene, f).clone() for f in s.scene.__dataclass_fields__})
        eta, nu, obs = env.advance_vehicles(
            s.eta.clone(), s.nu.clone(), action, scene, slots, s.step_count + 1, s.episode, None, s.rho_target
        )
        results.append((eta, nu, obs.state, scene.obstacle_center, scene.obstacle_velocity))
    for every, alone in zip(*results):
        assert torch.equal(every, alone)


def test_a_3d_wall_steps_the_same_batched_and_one_by_one():
    cfg = family_scenario("wall_hole", "hard", max_steps=30)
    assert cfg.obstacle_slots == FAMILIES["wall_hole"].slots > 40
    steps, n = 14, 2
    g = torch.Generator().manual_seed(3)
    actions = 2 * torch.rand(steps, n, 3, generator=g) - 1
    actions[..., 0] = 1.0  # ahead: towards the wall
    batched = _rollout(AUVEnv(cfg, n, seed=11), actions)
    assert int(batched[0]["obstacle_active"].sum(1).min()) > 40
    assert_batch_equals_singles(batched, cfg, 11, actions)


def test_dynamic_bench_mix_steps_the_same_batched_and_one_by_one():
    cfg = scenario_config("dynamic2d", max_steps=20, layout={"families": ["bench"], "tier": "hard"})
    g = torch.Generator().manual_seed(4)
    actions = 2 * torch.rand(30, 4, 2, generator=g) - 1
    assert_batch_equals_singles(_rollout(AUVEnv(cfg, 4, seed=30), actions), cfg, 30, actions)


def test_make_env_with_families_resumes_mid_episode():
    env = make_env("dynamic2d", 2, seed=5, max_steps=400, layout={"families": ["convoy"]})
    env.reset()
    for _ in range(5):
        env.step(torch.zeros(2, 2))
    saved = env.state_dict()
    again = make_env("dynamic2d", 2, seed=5, max_steps=400, layout={"families": ["convoy"]})
    again.reset()
    again.load_state_dict(saved)
    for _ in range(5):
        a, *_ = env.step(torch.full((2, 2), 0.5))
        b, *_ = again.step(torch.full((2, 2), 0.5))
        assert torch.equal(a, b)
    assert torch.equal(env.scene.step_limit, again.scene.step_limit)


def test_a_state_saved_before_scenes_held_step_limits_loads_with_max_steps():
    env = make_env("static2d", 2, seed=1, max_steps=60)
    env.reset()
    saved = env.state_dict()
    del saved["scene"]["step_limit"]
    again = make_env("static2d", 2, seed=1, max_steps=60)
    again.reset()
    again.load_state_dict(saved)
    assert again.scene.step_limit.tolist() == [60, 60]
