"""Auto-reset inside ``env.step``: the true final state, fresh first states, flag consistency, and
explicit resets of some vehicles (``env.reset(layouts=..., env_ids=...)``)."""

from __future__ import annotations

import math

import pytest
import torch

from etsac.sim import Outcome, make_env, scenario_config

from .conftest import assert_close_list, env_with_layouts, hand_state, layout, obstacles_of


def _scene_copy(env):
    return {k: v.clone() for k, v in vars(env.scene).items()}


def test_final_state_is_pre_reset_and_returned_state_is_fresh():
    env = make_env("static2d", 4, seed=3, dtype=torch.float64, max_steps=2)
    env.reset()
    zero = torch.zeros(4, 2, dtype=torch.float64)
    env.step(zero)
    old = _scene_copy(env)
    old_obstacles = [obstacles_of(env, i) for i in range(4)]
    state, reward, terminated, truncated, info = env.step(zero)
    assert truncated.all() and not terminated.any()
    assert (info["outcome"] == int(Outcome.timeout)).all()
    assert info["episode_length"].tolist() == [2, 2, 2, 2]
    for i in range(4):
        # zero action from rest in 2D: the vehicle has not moved, so the final pose is the old start
        start = old["start_eta"][i].tolist()
        expected_final = hand_state(2, start, [0, 0, 0], old_obstacles[i], old["target_center"][i].tolist(), (0, 1))
        assert_close_list(info["final_state"][i], expected_final, 1e-9)
        # the returned state is the first state of a new random episode
        new_start = env.scene.start_eta[i].tolist()
        expected_first = hand_state(2, new_start, [0, 0, 0], obstacles_of(env, i), env.scene.target_center[i].tolist())
        assert_close_list(state[i], expected_first, 1e-9)
    assert not torch.equal(env.scene.start_eta, old["start_eta"])  # a fresh layout, not the old one again
    assert torch.equal(env.eta, env.scene.start_eta) and bool((env.nu == 0).all())
    assert env.step_count.tolist() == [0, 0, 0, 0]
    # the fresh episode is the one a twin environment reaches by resetting twice (episode index 1)
    twin = make_env("static2d", 4, seed=3, dtype=torch.float64, max_steps=2)
    twin.reset()
    torch.testing.assert_close(twin.reset(), state, rtol=0, atol=0)
    # and the next step continues the new episode
    _, _, terminated, truncated, info = env.step(zero)
    assert info["episode_length"].tolist() == [1, 1, 1, 1] and not (terminated | truncated).any()


def test_only_finished_vehicles_reset():
    lays = [
        layout(2, [10, 25], 0.0, obstacles=[([13.05, 25], 2.0)]),  # collides within a few steps
        layout(2, [10, 25], 0.0),
        layout(2, [30, 10], 1.0),
    ]
    env, _ = env_with_layouts(2, lays)
    before = _scene_copy(env)
    action = torch.tensor([[1.0, 0.0], [0.5, 0.5], [0.0, 0.0]], dtype=torch.float64)
    for t in range(1, 20):
        state, _, terminated, truncated, info = env.step(action)
        if terminated[0]:
            break
        assert not (terminated | truncated).any()
    assert terminated.tolist() == [True, False, False] and not truncated.any()
    assert info["outcome"].tolist() == [int(Outcome.collision_static), 0, 0]
    assert torch.equal(state[1:], info["final_state"][1:])  # running vehicles: s' is the state
    assert not torch.equal(state[0], info["final_state"][0])
    assert env.step_count.tolist() == [0, t, t]
    for name, value in vars(env.scene).items():
        if name not in ("obstacle_center", "obstacle_velocity"):
            assert torch.equal(value[1:], before[name][1:]), name
    assert info["final_state"][0, -2:].tolist() == [1.0, 0.0] and state[0, -2:].tolist() == [0.0, 0.0]


@pytest.mark.parametrize("scenario", ["dynamic2d", "dynamic3d"])
def test_flags_are_consistent_along_a_random_rollout(scenario):
    n = 16
    env = make_env(scenario, n, seed=11, max_steps=15)
    env.reset()
    g = torch.Generator().manual_seed(0)
    finished = 0
    for _ in range(40):
        previous_steps = env.step_count.clone()
        a = 2 * torch.rand(n, env.action_dim, generator=g) - 1
        state, reward, terminated, truncated, info = env.step(a)
        outcome = info["outcome"]
        assert not (terminated & truncated).any()
        assert torch.equal(truncated, outcome == int(Outcome.timeout))
        assert torch.equal(terminated, (outcome >= 1) & (outcome <= 4))
        a0, a1 = info["final_state"][:, -2], info["final_state"][:, -1]
        assert torch.equal(a0 == 1, terminated) and torch.equal(a1 == 1, (outcome == 1) | truncated)
        done = terminated | truncated
        assert torch.equal(info["episode_length"], previous_steps + 1)
        assert bool((state[done, -2:] == 0).all()) and bool((env.step_count[done] == 0).all())
        assert torch.equal(state[~done], info["final_state"][~done])
        finished += int(done.sum())
    assert finished > n  # the rollout did exercise auto-resets


def test_reset_some_vehicles_to_explicit_layouts():
    env = make_env("static2d", 3, seed=0, dtype=torch.float64)
    env.reset()
    before = _scene_copy(env)
    lay = layout(2, [5, 5], 0.7, target=[45, 45], obstacles=[([25, 25], 3.0)])
    state = env.reset(layouts=[lay], env_ids=[1])
    assert state.shape == (3, 17)
    expected = hand_state(2, [5, 5, 0.7], [0, 0, 0], [([25.0, 25.0], 3.0)], [45.0, 45.0])
    assert_close_list(state[1], expected, 1e-9)
    assert env.scene.obstacle_active[1].tolist() == [True] + [False] * 5
    for name, value in vars(env.scene).items():
        assert torch.equal(value[[0, 2]], before[name][[0, 2]]), name
    # one layout for several vehicles is repeated; a tensor of ids works too
    env.reset(layouts=[lay], env_ids=torch.tensor([0, 2]))
    assert torch.equal(env.eta, torch.tensor([[5.0, 5.0, 0.7]] * 3, dtype=torch.float64))


def test_returned_state_is_not_changed_by_a_later_partial_reset():
    env = make_env("static2d", 2, seed=0)
    env.reset()
    state, *_ = env.step(torch.zeros(2, 2))
    kept = state.clone()
    env.reset(env_ids=[0])
    assert torch.equal(state, kept), "a state the caller holds was overwritten by reset(env_ids=[0])"


def _latched_pair(event_flags):
    """Obstacle 5 m (surface) on the +y side, moving away at 1 m/s: detected at first, out of range
    (surface > 7 m) after 2 s; the step limit ends the episode after 3 s. Returns env, state, steps."""
    lay = layout(2, [10, 25], 0.0, obstacles=[([10, 31], 1.0, [0.0, 1.0])])
    steps = math.ceil(3.0 / scenario_config("static2d").integration.control_period - 1e-9)
    env, state = env_with_layouts(2, [lay], max_steps=steps, sensing={"event_flags": event_flags})
    return env, state, steps


def test_latched_event_flags_stay_set_within_an_episode():
    zero = torch.zeros(1, 2, dtype=torch.float64)
    finals = {}
    for mode in ("memoryless", "latched"):
        env, state, steps = _latched_pair(mode)
        assert state[0, 7].item() == 1.0  # detected at the start
        for _ in range(steps):
            _, _, _, truncated, info = env.step(zero)
        assert truncated.item()
        finals[mode] = info["final_state"][0]
    assert finals["memoryless"][7].item() == 0.0  # Eq. (16): out of range now
    assert finals["latched"][7].item() == 1.0  # Algorithm 1, lines 18-20: stays 1


def test_latched_info_flags_are_the_final_steps():
    env, _, steps = _latched_pair("latched")
    zero = torch.zeros(1, 2, dtype=torch.float64)
    for _ in range(steps):
        _, _, _, truncated, info = env.step(zero)
    assert truncated.item()
    assert info["final_state"][0, 7].item() == 1.0
    assert info["E_d"][0].item() == info["final_state"][0, 7].item()
    assert info["E_r"][0].item() == info["final_state"][0, 8].item()


def test_returned_states_are_contiguous_rows():
    env = make_env("dynamic3d", 4, seed=0)
    first = env.reset()
    state, _, _, _, info = env.step(torch.zeros(4, 3))
    for tensor in (first, state, info["final_state"]):
        assert tensor.is_contiguous()
        assert tensor.view(-1).shape == (4 * 26,)
