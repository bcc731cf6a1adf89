"""``sensing.obstacle_memory`` (etsac's extension, not the paper's): static obstacles, once detected,
stay in the second obstacle's block for the rest of the episode.

The expected block is computed by hand each step from the vehicle's pose: the nearest obstacle
that is detected now (Eq. (16)) or was detected earlier and is static, other than the nearest one
where that one is detected; its Eq. (17)-(21) terms with E_d = 1 at any distance, rho_bar_o2
clipped at MEMORY_RHO_BAR_MAX.
"""

from __future__ import annotations

import math

import pytest
import torch

from etsac.sim import make_env, scenario_config
from etsac.sim.sensing.state_vector import MEMORY_RHO_BAR_MAX

from .conftest import RHO_C, RHO_MAX, env_with_layouts, hand_geometry, layout, split_pose


def _scenario(name: str = "static2d", memory: bool = True, **sensing):
    return scenario_config(name, sensing={"second_obstacle": True, "obstacle_memory": memory, **sensing})


def _hand_memory_block(eta, obstacles, known: set[int]):
    """(rho_bar_o2, sin alpha_o2, cos alpha_o2) by hand (2D) and the slots known after this state.

    ``obstacles``: [(center, radius, moving)] where they are now; ``known``: slots known before."""
    position, _, psi = split_pose(2, eta)
    surfaces = [math.dist(c, position) - r for c, r, _ in obstacles]
    detected = {k for k, s in enumerate(surfaces) if s <= RHO_MAX}
    known = known | {k for k in detected if not obstacles[k][2]}
    nearest = min(range(len(obstacles)), key=lambda k: surfaces[k])
    candidates = [k for k in known | detected if k != nearest or surfaces[nearest] > RHO_MAX]
    if not candidates:
        return [1.0, 0.0, -1.0], known  # Eq. (17)-(21) with E_d = 0
    k = min(candidates, key=lambda j: surfaces[j])
    _, _, alpha = hand_geometry(position, 0.0, psi, obstacles[k][0])
    rho_bar = min((surfaces[k] - RHO_C) / (RHO_MAX - RHO_C), MEMORY_RHO_BAR_MAX)  # Eq. (17), (20), E_d = 1
    return [rho_bar, math.sin(alpha), math.cos(alpha)], known


def _drive(env, state, steps: int, action):
    """Yield (state, the env's pose) for the first state and after each step (no auto-reset expected)."""
    yield state
    for _ in range(steps):
        state, _, terminated, truncated, _ = env.step(action)
        assert not bool((terminated | truncated).any())
        yield state


PASSED = [  # A is detected at the start and passed; B comes into range later; C is never detected
    [([16.0, 21.5], 2.0), ([26.0, 30.0], 2.0), ([40.0, 45.0], 2.0)],
    [([16.0, 21.5], 2.0), ([40.0, 45.0], 2.0), ([10.0, 45.0], 3.0)],  # A alone: the nearest, out of range, known
]


@pytest.mark.parametrize("obstacles", PASSED)
@pytest.mark.parametrize("heading", [0.0, 0.05, 0.1])
def test_a_passed_static_obstacle_stays_in_the_second_block(heading, obstacles):
    lay = layout(2, [10, 25], heading, target=[45, 25], obstacles=obstacles)
    env, state = env_with_layouts(2, [lay], scenario=_scenario())
    action = torch.tensor([[1.0, 0.0]], dtype=torch.float64)
    known: set[int] = set()
    beyond_range = 0
    for observed in _drive(env, state, 12, action):
        eta = env.eta[0].tolist()
        expected, known = _hand_memory_block(eta, [(c, r, False) for c, r in obstacles], known)
        assert observed[0, -3:].tolist() == pytest.approx(expected, abs=1e-9)
        beyond_range += expected[0] > 1.0
        assert env.episode_state.known[0, :3].tolist() == [k in known for k in range(3)]
    assert beyond_range >= 3  # the test passes A and keeps it in view beyond rho_max


def test_moving_obstacles_are_not_remembered():
    # A moving obstacle, detected at the start, moves away and drops out of the block.
    lay = layout(2, [10, 25], 0.0, target=[45, 25], obstacles=[([15.0, 20.0], 2.0, [0.0, -1.0]), ([16.0, 31.0], 1.0)])
    env, state = env_with_layouts(2, [lay], scenario=_scenario("dynamic2d"))
    action = torch.tensor([[0.0, 0.0]], dtype=torch.float64)
    known: set[int] = set()
    for observed in _drive(env, state, 8, action):
        eta = env.eta[0].tolist()
        now = [
            (c.tolist(), float(r), bool(m))
            for c, r, m in zip(
                env.scene.obstacle_center[0, :2], env.scene.obstacle_radius[0, :2], env.scene.obstacle_moving[0, :2]
            )
        ]
        expected, known = _hand_memory_block(eta, now, known)
        assert observed[0, -3:].tolist() == pytest.approx(expected, abs=1e-9)
    assert 0 not in known and not bool(env.episode_state.known[0, 0])


def test_the_paper_entries_and_the_reward_do_not_change():
    cfg_plain, cfg_memory = _scenario(memory=False), _scenario()
    plain, memory = make_env(cfg_plain, 64, seed=5), make_env(cfg_memory, 64, seed=5)
    s_plain, s_memory = plain.reset(), memory.reset()
    assert torch.equal(s_plain[:, :17], s_memory[:, :17])
    generator = torch.Generator().manual_seed(1)
    differs = 0
    for _ in range(60):  # crosses auto-resets
        action = torch.rand(64, 2, generator=generator) * 2 - 1
        a, b = plain.step(action), memory.step(action)
        assert torch.equal(a[0][:, :17], b[0][:, :17]) and torch.equal(a[1], b[1])
        assert torch.equal(a[2], b[2]) and torch.equal(a[3], b[3])
        differs += int((a[0][:, 17:] != b[0][:, 17:]).any(dim=1).sum())
    assert differs > 0  # the memory shows something the memoryless block does not


def test_an_auto_reset_starts_with_what_the_first_state_detects():
    cfg = _scenario()
    env = make_env(cfg, 128, seed=2)
    env.reset()
    generator = torch.Generator().manual_seed(3)
    resets = 0
    for _ in range(80):
        state, _, terminated, truncated, _ = env.step(torch.rand(128, 2, generator=generator) * 2 - 1)
        ids = (terminated | truncated).nonzero()[:, 0]
        resets += ids.numel()
        if ids.numel():
            position = env.eta[ids, :2]
            surface = torch.linalg.vector_norm(env.scene.obstacle_center[ids] - position[:, None], dim=-1)
            surface = surface - env.scene.obstacle_radius[ids]
            detected = (surface <= RHO_MAX) & env.scene.obstacle_active[ids] & ~env.scene.obstacle_moving[ids]
            assert torch.equal(env.episode_state.known[ids], detected)
            assert bool((env.step_count[ids] == 0).all())
    assert resets > 0


def test_a_batch_equals_single_vehicles_and_resume_continues_exactly():
    cfg = _scenario("dynamic2d")
    batch = make_env(cfg, 4, seed=11)
    batch.reset()
    singles = [make_env(cfg, 1, seed=11 + i) for i in range(4)]
    for single in singles:
        single.reset()
    generator = torch.Generator().manual_seed(4)
    actions = [torch.rand(4, 2, generator=generator) * 2 - 1 for _ in range(70)]
    for t, action in enumerate(actions):
        state, *_ = batch.step(action)
        for i, single in enumerate(singles):
            state_i, *_ = single.step(action[i : i + 1])
            assert torch.equal(state[i], state_i[0]), (t, i)
        if t == 30:
            saved = batch.state_dict()
    resumed = make_env(cfg, 4, seed=11)
    resumed.load_state_dict(saved)
    replay = make_env(cfg, 4, seed=11)
    replay.load_state_dict(saved)
    for action in actions[31:]:
        assert torch.equal(resumed.step(action)[0], replay.step(action)[0])
    assert torch.equal(resumed.episode_state.known, replay.episode_state.known)
    assert torch.equal(resumed.step(actions[0])[0], batch.step(actions[0])[0])


def test_bad_combinations_fail_at_start_up_naming_the_field():
    with pytest.raises(ValueError, match="sensing.obstacle_memory .* set sensing.second_obstacle=true"):
        scenario_config("static2d", sensing={"obstacle_memory": True}).validate()
    with pytest.raises(ValueError, match="sensing.obstacle_memory cannot be combined with disturbance.sensors"):
        scenario_config(
            "static2d",
            sensing={"second_obstacle": True, "obstacle_memory": True},
            disturbance={"sensors": {"range_noise_std": [0.1, 0.1]}},
        ).validate()
