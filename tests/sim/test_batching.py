"""A batch of N vehicles with seed s is N single-vehicle runs with seeds s + i; seeds determine
everything (layouts and, under the same actions, trajectories), including across auto-resets."""

from __future__ import annotations

import pytest
import torch

from etsac.sim import AUVEnv, make_env

SCENE_FIELDS = (
    "start_eta",
    "target_center",
    "target_radius",
    "obstacle_center",
    "obstacle_radius",
    "obstacle_velocity",
    "obstacle_active",
    "obstacle_moving",
)


def _rollout(env, actions):
    """Run the action sequence (T, N, action_dim); returns a list of per-step records."""
    records = [{"state": env.reset().clone(), **{k: getattr(env.scene, k).clone() for k in SCENE_FIELDS}}]
    for a in actions:
        state, reward, terminated, truncated, info = env.step(a)
        records.append(
            {
                "state": state.clone(),
                "reward": reward.clone(),
                "terminated": terminated.clone(),
                "truncated": truncated.clone(),
                "final_state": info["final_state"].clone(),
                "outcome": info["outcome"].clone(),
                **{k: getattr(env.scene, k).clone() for k in SCENE_FIELDS},
            }
        )
    return records


def _stack(records):
    """{key: (T, N, ...)} over the steps (the reset record lacks the step keys)."""
    keys = records[-1].keys()
    out = {k: torch.stack([r[k] for r in records[1:]]) for k in keys}
    out.update({f"reset_{k}": v[None] for k, v in records[0].items()})
    return out


@pytest.mark.parametrize("scenario", ["dynamic2d", "static3d"])
def test_batch_equals_single_vehicle_runs(scenario):
    n, seed, steps = 8, 40, 30
    batch = make_env(scenario, n, seed=seed, max_steps=12)
    g = torch.Generator().manual_seed(99)
    actions = 2 * torch.rand(steps, n, batch.action_dim, generator=g) - 1
    batched = _rollout(batch, actions)
    resets = sum(int((r["terminated"] | r["truncated"]).sum()) for r in batched[1:])
    assert resets >= n, "the rollout must exercise auto-resets"
    assert_batch_equals_singles(batched, batch.cfg, seed, actions)


def assert_batch_equals_singles(batched, cfg, seed, actions):
    """Vehicle i of the batch rollout ``batched`` equals a one-vehicle run of seed ``seed + i``."""
    stacked = _stack(batched)
    for i in range(actions.shape[1]):
        # AUVEnv(cfg, ...) is what make_env builds; reusing the batch's validated cfg skips re-composing it
        single = _stack(_rollout(AUVEnv(cfg, 1, seed=seed + i), actions[:, i : i + 1]))
        for key, value in single.items():
            mine = stacked[key][:, i : i + 1]
            if value.dtype.is_floating_point:
                torch.testing.assert_close(mine, value, rtol=1e-5, atol=1e-5, msg=lambda m: f"vehicle {i}, {key}: {m}")
            else:
                assert torch.equal(mine, value), f"vehicle {i}, {key}"


def test_same_seed_same_everything_different_seed_different_layouts():
    steps = 25
    g = torch.Generator().manual_seed(5)
    actions = 2 * torch.rand(steps, 4, 2, generator=g) - 1
    a = _rollout(make_env("dynamic2d", 4, seed=123, max_steps=10), actions)
    b = _rollout(make_env("dynamic2d", 4, seed=123, max_steps=10), actions)
    for ra, rb in zip(a, b):
        for key in ra:
            assert torch.equal(ra[key], rb[key]), key
    c = _rollout(make_env("dynamic2d", 4, seed=124, max_steps=10), actions[:1])
    # seed 124's vehicle i is seed 123's vehicle i + 1 (streams seed + i); a seed far away shares none
    assert torch.equal(c[0]["start_eta"][:3], a[0]["start_eta"][1:])
    d = _rollout(make_env("dynamic2d", 4, seed=10_000, max_steps=10), actions[:1])
    for key in ("start_eta", "target_center", "obstacle_center", "obstacle_velocity"):
        differs = (d[0][key] - a[0][key]).abs().flatten(1).max(dim=1).values > 1e-3
        assert bool(differs.all()), key


def test_each_episode_gets_a_new_layout():
    env = make_env("static2d", 2, seed=0)
    starts = [env.reset().clone() for _ in range(4)]
    for i in range(len(starts)):
        for j in range(i):
            assert not torch.equal(starts[i], starts[j])


def test_partial_random_reset_draws_the_vehicles_next_episode():
    batch = make_env("dynamic3d", 4, seed=20)
    batch.reset()
    batch.reset(env_ids=[2])  # vehicle 2 starts its episode 1, the others stay in episode 0
    batch.reset(env_ids=torch.tensor([2, 3]))  # vehicle 2: episode 2, vehicle 3: episode 1
    for i, episodes in ((0, 1), (1, 1), (2, 3), (3, 2)):
        single = AUVEnv(batch.cfg, 1, seed=20 + i)
        for _ in range(episodes):
            state = single.reset()
        assert torch.equal(batch.state[i : i + 1], state), i
        for key in SCENE_FIELDS:
            assert torch.equal(getattr(batch.scene, key)[i : i + 1], getattr(single.scene, key)), (i, key)
    assert batch.episode.tolist() == [0, 0, 2, 1]
