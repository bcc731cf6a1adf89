"""``policy=oracle`` on the frozen splits follows each layout's stored path: the same episode as a
fresh plan where the stored record is that plan (the first buffer, no sweep; the stored waypoints
are rounded to 0.1 mm, the poses agree to 1 cm), the record's own step count where the record went
round the movers' sweeps, and planning as before on layouts that store nothing."""

from __future__ import annotations

import torch

from etsac.baselines import OraclePolicy
from etsac.baselines.oracle import stored_waypoints
from etsac.evaluation.rollout import evaluation_env, rollout
from etsac.sim import Layout, Outcome, scenario_config
from etsac.sim.layouts.families.splits import split_layouts

POSE_TOLERANCE = 0.01  # m


def roll(scenario: str, layouts: list[Layout], stored: bool):
    cfg = scenario_config(scenario, max_steps=max(lay.step_limit or 200 for lay in layouts))
    most = max(len(lay.obstacles) for lay in layouts)
    if most > cfg.obstacle_slots:
        cfg = scenario_config(cfg, max_obstacles=most)
    env = evaluation_env(cfg, len(layouts))
    policy = OraclePolicy(env, first_episodes_only=True)
    if not stored:  # as before the splits stored their paths: plan every layout again
        policy.first_layouts = lambda layouts: None
    return policy, rollout(env, policy, layouts)


def test_the_stored_path_gives_the_episode_a_fresh_plan_gives():
    layouts = split_layouts("static2d/wall_gap/medium")[:3] + split_layouts("static2d/cup/hard")[:2]
    assert all(not lay.oracle["swept"] for lay in layouts)
    policy, stored = roll("static2d", layouts, stored=True)
    replanned, fresh = roll("static2d", layouts, stored=False)
    assert policy.stored.all() and not replanned.stored.any()
    assert torch.equal(stored.outcome, fresh.outcome) and torch.equal(stored.length, fresh.length)
    assert (stored.outcome == int(Outcome.success)).all()
    assert torch.allclose(stored.position, fresh.position, atol=POSE_TOLERANCE)
    # the environment drives the stored path as the oracle check's follower did
    assert stored.length.tolist() == [lay.oracle["oracle_steps"] for lay in layouts]


def test_a_path_round_the_movers_sweeps_is_followed_as_recorded():
    layouts = [lay for lay in split_layouts("dynamic2d/crossing/hard") if lay.oracle["swept"]][:1]
    assert layouts, "the hard crossing split holds a layout planned round the movers' sweeps"
    policy, episodes = roll("dynamic2d", layouts, stored=True)
    assert bool(policy.stored[0]) and Outcome(int(episodes.outcome[0])) == Outcome.success
    assert int(episodes.length[0]) == layouts[0].oracle["oracle_steps"]
    path = stored_waypoints(layouts[0])
    assert path.shape == (len(layouts[0].oracle["waypoints"]), 2) and list(path[0]) == layouts[0].start_position


def test_a_layout_without_a_stored_path_is_planned():
    plain = Layout("mine", 2, [10.0, 25.0], 0.0, [40.0, 25.0])
    split = split_layouts("static2d/corridor/easy")[0]
    policy, episodes = roll("static2d", [plain, split], stored=True)
    assert stored_waypoints(plain) is None
    assert policy.stored.tolist() == [False, True]
    assert (episodes.outcome == int(Outcome.success)).all()


def test_a_static_layout_beside_movers_drives_as_alone():
    """A vehicle slows for its own movers only: a static corridor's obstacles that share slots with
    another vehicle's movers do not stop it (batched = one by one)."""
    static = next(lay for lay in split_layouts("dynamic2d/corridor/hard") if lay.name == "corridor-hard-003")
    moving = split_layouts("dynamic2d/convoy/hard")[0]  # movers in its first 36 slots
    _, together = roll("dynamic2d", [moving, static], stored=True)
    for i, layout in enumerate([moving, static]):
        _, alone = roll("dynamic2d", [layout], stored=True)
        assert int(together.length[i]) == int(alone.length[0]) and int(together.outcome[i]) == int(alone.outcome[0])
        assert Outcome(int(alone.outcome[0])) == Outcome.success
