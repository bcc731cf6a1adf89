"""Terminal states of Table 1, their precedence, the outcome codes and r_f of Eq. (31).

``terminal_flags`` is called directly for the precedence rules; whole episodes on constructed
layouts check that the environment reaches each outcome and reports it consistently.
"""

from __future__ import annotations

import pytest
import torch

from etsac.sim import Outcome
from etsac.sim.task.terminal import left_area, terminal_flags

from .conftest import (
    assert_close_list,
    env_with_layouts,
    hand_reward,
    hand_state,
    hand_terms,
    layout,
    pose_from_state,
)


def _flags(rows):
    """rows: dicts of the bool events hit_static, hit_moving, outside, reached, timed_out (default False)."""
    events = {
        name: torch.tensor([r.get(name, False) for r in rows])
        for name in ("hit_static", "hit_moving", "outside", "reached", "timed_out")
    }
    flags, outcome = terminal_flags(**events, dtype=torch.float64)
    assert flags.dtype == torch.float64 and outcome.dtype == torch.int64
    return flags.tolist(), outcome.tolist()


S, M, OUT, REACH, TIME = "hit_static", "hit_moving", "outside", "reached", "timed_out"
PRECEDENCE = [
    # (name, events that happen in the step, expected outcome, expected A)
    ("running", (), Outcome.running, [0, 0]),
    ("timeout alone", (TIME,), Outcome.timeout, [0, 1]),
    ("success alone", (REACH,), Outcome.success, [1, 1]),
    ("success beats timeout", (REACH, TIME), Outcome.success, [1, 1]),
    ("static collision alone", (S,), Outcome.collision_static, [1, 0]),
    ("moving collision alone", (M,), Outcome.collision_moving, [1, 0]),
    ("out of area alone", (OUT,), Outcome.out_of_area, [1, 0]),
    ("static collision beats success", (S, REACH), Outcome.collision_static, [1, 0]),
    ("moving collision beats success", (M, REACH), Outcome.collision_moving, [1, 0]),
    ("collision beats timeout", (M, TIME), Outcome.collision_moving, [1, 0]),
    ("static beats moving", (S, M), Outcome.collision_static, [1, 0]),
    ("out of area beats success", (OUT, REACH), Outcome.out_of_area, [1, 0]),
    ("out of area beats timeout", (OUT, TIME), Outcome.out_of_area, [1, 0]),
    ("collision beats out of area", (S, OUT), Outcome.collision_static, [1, 0]),
    ("moving collision beats out of area", (M, OUT), Outcome.collision_moving, [1, 0]),
    ("everything at once", (S, M, OUT, REACH, TIME), Outcome.collision_static, [1, 0]),
]


def test_terminal_precedence():
    flags, outcome = _flags([{e: True for e in events} for _, events, _, _ in PRECEDENCE])
    for (name, _, expected_outcome, expected_a), a, o in zip(PRECEDENCE, flags, outcome):
        assert o == int(expected_outcome), name
        assert a == expected_a, name


def test_outcome_codes():
    assert [int(o) for o in Outcome] == [0, 1, 2, 3, 4, 5]
    assert [o.name for o in Outcome] == [
        "running",
        "success",
        "collision_static",
        "collision_moving",
        "out_of_area",
        "timeout",
    ]


@pytest.mark.parametrize(
    "position,outside",
    [
        ([25.0, 25.0], False),
        ([0.0, 50.0], False),
        ([-0.01, 25.0], True),
        ([25.0, 50.01], True),
        ([50.5, 25.0], True),
        ([25.0, 25.0, 25.0], False),
        ([25.0, 25.0, -0.1], True),
        ([25.0, 25.0, 50.1], True),
        ([0.0, 0.0, 50.0], False),
    ],
)
def test_left_area(position, outside):
    columns = tuple(torch.tensor([p], dtype=torch.float64) for p in position)
    assert left_area(columns, (50.0,) * len(position)).tolist() == [outside]


# Whole episodes. (name, dim, layout, action, max_steps, expected outcome, obstacle velocity for the hand check)
EPISODES = [
    ("success 2d", 2, layout(2, [20, 25], 0.0, target=[22.4, 25]), [1.0, 0.0], 300, Outcome.success),
    ("success 3d", 3, layout(3, [20, 25, 25], 0.0, target=[22.4, 25, 25]), [1.0, 0.0, 0.0], 400, Outcome.success),
    ("out of area 2d", 2, layout(2, [0.05, 25], 3.14159), [1.0, 0.0], 300, Outcome.out_of_area),
    ("out of area 3d", 3, layout(3, [25, 49.95, 25], 1.5708), [1.0, 0.0, 0.0], 400, Outcome.out_of_area),
    (
        "static collision 2d",
        2,
        layout(2, [10, 25], 0.0, obstacles=[([13.2, 25], 2.0)]),
        [1.0, 0.0],
        300,
        Outcome.collision_static,
    ),
    (
        "static collision 3d",
        3,
        layout(3, [10, 25, 25], 0.0, obstacles=[([13.2, 25, 25], 2.0)]),
        [1.0, 0.0, 0.0],
        400,
        Outcome.collision_static,
    ),
    (
        "moving collision 2d",
        2,
        layout(2, [10, 25], 0.0, obstacles=[([13.5, 25], 2.0, [-1.0, 0.0])]),
        [0.0, 0.0],
        300,
        Outcome.collision_moving,
    ),
    (
        "moving collision 3d",
        3,
        layout(3, [10, 25, 25], 0.0, obstacles=[([10, 25, 28.5], 2.0, [0.0, 0.0, -1.0])]),
        [0.0, 0.0, 0.0],
        400,
        Outcome.collision_moving,
    ),
    # max_steps None: the step limit is set to the step at which the collision happens
    (
        "moving collision at the step limit",
        2,
        layout(2, [10, 25], 0.0, obstacles=[([13.5, 25], 2.0, [-1.0, 0.0])]),
        [0.0, 0.0],
        None,
        Outcome.collision_moving,
    ),
    ("timeout 2d", 2, layout(2, [10, 25], 0.0), [0.0, 0.0], 3, Outcome.timeout),
    ("timeout 3d", 3, layout(3, [10, 25, 25], 0.0), [0.0, 0.0, 0.0], 4, Outcome.timeout),
]

A_OF = {
    Outcome.success: (1, 1),
    Outcome.out_of_area: (1, 0),
    Outcome.collision_static: (1, 0),
    Outcome.collision_moving: (1, 0),
    Outcome.timeout: (0, 1),
}


@pytest.mark.parametrize("name,dim,lay,action,max_steps,outcome", EPISODES, ids=[e[0] for e in EPISODES])
def test_episode_outcomes(name, dim, lay, action, max_steps, outcome):
    a = torch.tensor([action], dtype=torch.float64)
    period = {"control_period": 0.2}  # the episodes were laid out for five steps a second
    if max_steps is None:
        env, _ = env_with_layouts(dim, [lay], integration=period)
        max_steps = next(t for t in range(1, 100) if env.step(a)[2].item())
        assert max_steps > 1
    env, _ = env_with_layouts(dim, [lay], max_steps=max_steps, integration=period)
    total = 0.0
    for t in range(1, 40):
        state, reward, terminated, truncated, info = env.step(a)
        total += reward.item()
        assert not (terminated.item() and truncated.item())
        if info["outcome"].item() != 0:
            break
        assert state[0, -2:].tolist() == [0.0, 0.0] and info["reward_components"]["r_f"].item() == pytest.approx(0.001)
    assert info["outcome"].item() == int(outcome), name
    is_timeout = outcome == Outcome.timeout
    assert truncated.item() is is_timeout and terminated.item() is (not is_timeout)
    if is_timeout or name.endswith("step limit"):
        assert t == max_steps and info["episode_length"].item() == max_steps
    flags_a = A_OF[outcome]
    final = info["final_state"][0]
    assert final[-2:].tolist() == list(flags_a)
    # the reward of the last step, by hand from the final pose and the obstacles at that time (Eq. (26)-(32))
    pose = pose_from_state(dim, final)
    obstacles, period = [], env.cfg.integration.control_period
    for o in lay.obstacles:
        v = o.velocity or [0.0] * dim
        obstacles.append(([c + period * t * vk for c, vk in zip(o.center, v)], o.radius))
    terms = hand_terms(dim, pose, obstacles, lay.target_center)
    expected = hand_reward(dim, terms, action, flags_a)
    assert info["reward_components"]["r_f"].item() == expected["r_f"]
    assert reward.item() == pytest.approx(expected["reward"], abs=1e-9)
    assert info["episode_length"].item() == t
    assert info["episode_return"].item() == pytest.approx(total, abs=1e-12)
    # a finished vehicle starts over at once: the returned state is a first state
    assert state[0, -2:].tolist() == [0.0, 0.0]
    assert env.step_count.item() == 0
    assert not torch.equal(state[0], final)
    # the final state is consistent with itself: its entries after the velocities follow from its pose
    expected_state = hand_state(dim, pose, [0.0] * len(pose), obstacles, lay.target_center, flags_a)
    first_pose_entry = 3 if dim == 2 else 5
    assert_close_list(final[first_pose_entry:], expected_state[first_pose_entry:], atol=1e-9)
