"""One environment of several learners' vehicles (explicit per-vehicle seeds) against their own environments."""

import pytest
import torch

from etsac.sim import make_env


def rollout(env, actions):
    env.reset()
    for action in actions:
        env.step(action)


@pytest.mark.parametrize(
    "scenario, disturbance", [("dynamic2d", None), ("static3d", None), ("static2d", {"current": {"speed": [0.1, 0.3]}})]
)
def test_a_slice_of_vehicles_is_the_environment_of_its_seeds(scenario, disturbance):
    extra = {"disturbance": disturbance} if disturbance else {}
    extra["max_steps"] = 30  # episodes of at most 30 steps: 40 steps reset every vehicle at least once
    seeds, n = [5, 0, 9], 2  # learner k's vehicles: seeds[k], seeds[k] + 1
    joint = make_env(scenario, len(seeds) * n, seeds=[s + i for s in seeds for i in range(n)], seed=seeds[0], **extra)
    g = torch.Generator().manual_seed(0)
    actions = [torch.rand(len(seeds) * n, joint.action_dim, generator=g) * 2 - 1 for _ in range(40)]
    rollout(joint, actions)
    assert bool((joint.episode >= 1).all())  # every vehicle has been reset at least once
    for k, seed in enumerate(seeds):
        own = make_env(scenario, n, seed=seed, **extra)
        rollout(own, [a[k * n : (k + 1) * n] for a in actions])
        mine, theirs = joint.state_dict(vehicles=slice(k * n, (k + 1) * n)), own.state_dict()
        assert (mine["num_envs"], mine["seed"]) == (theirs["num_envs"], theirs["seed"])
        for group in ("tensors", "scene", "conditions"):
            assert mine.get(group, {}).keys() == theirs.get(group, {}).keys(), group
            for name, value in theirs.get(group, {}).items():
                assert torch.allclose(mine[group][name].double(), value.double(), atol=1e-4), (group, name)
    restored = make_env(
        scenario, len(seeds) * n, seeds=[s + i for s in seeds for i in range(n)], seed=seeds[0], **extra
    )
    restored.load_vehicle_states([joint.state_dict(vehicles=slice(k * n, (k + 1) * n)) for k in range(len(seeds))])
    step = [torch.rand(len(seeds) * n, joint.action_dim, generator=g) * 2 - 1 for _ in range(5)]
    for action in step:
        a = joint.step(action)
        b = restored.step(action)
        assert torch.equal(a[0], b[0]) and torch.equal(a[1], b[1])


def test_vehicle_states_are_refused_where_they_do_not_fit():
    joint = make_env("static2d", 4, seeds=[0, 1, 7, 8])
    joint.reset()
    with pytest.raises(ValueError, match="consecutive seeds"):
        joint.state_dict(vehicles=slice(1, 3))
    other = make_env("static2d", 4, seeds=[0, 1, 2, 3])
    with pytest.raises(ValueError, match="not vehicles 2"):
        other.load_vehicle_states([joint.state_dict(vehicles=slice(0, 2)), joint.state_dict(vehicles=slice(2, 4))])
    with pytest.raises(ValueError, match="one per vehicle"):
        make_env("static2d", 2, seeds=[0])


def test_a_state_saved_before_episode_state_loads_under_its_old_names():
    # Before EpisodeState the env saved its tensor attributes by attribute name, constants included.
    extra = {"disturbance": {"current": {"speed": [0.1, 0.3]}}}
    env = make_env("dynamic2d", 3, seed=4, max_steps=20, **extra)
    g = torch.Generator().manual_seed(1)
    rollout(env, [torch.rand(3, 2, generator=g) * 2 - 1 for _ in range(30)])
    saved = env.state_dict()
    renamed = {"latched": "_latched", "known": "_known", "episode_return": "_return", "rho_target": "_rho_target"}
    old = {
        **saved,
        "tensors": {
            **{renamed.get(name, name): value for name, value in saved["tensors"].items()},
            "_keys": torch.zeros(3, 2, dtype=torch.int64),  # constants: not read back
            "_tau_max": torch.zeros(2),
        },
        "plain": {"_moving_slots": saved["plain"]["moving_slots"]},
    }
    new, again = (
        make_env("dynamic2d", 3, seed=4, max_steps=20, **extra),
        make_env("dynamic2d", 3, seed=4, max_steps=20, **extra),
    )
    new.reset()
    again.reset()
    assert torch.equal(new.load_state_dict(saved), again.load_state_dict(old))
    for _ in range(25):
        action = torch.rand(3, 2, generator=g) * 2 - 1
        a, b, c = env.step(action), new.step(action), again.step(action)
        assert torch.equal(a[0], b[0]) and torch.equal(b[0], c[0]) and torch.equal(b[1], c[1])
