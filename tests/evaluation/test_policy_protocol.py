"""The policy protocol of the rollout (``etsac.evaluation.policy_protocol``): episode starts across
auto-resets, readings a policy declares it needs, and plain policies unchanged."""

from __future__ import annotations

import pytest
import torch

from etsac.baselines import APFPolicy
from etsac.evaluation.policy_protocol import READINGS, policy_needs
from etsac.evaluation.rollout import evaluation_env, pose_from_state, rollout
from etsac.sim import Layout, Obstacle, scenario_config


class StepCounter:
    """Full ahead; counts each vehicle's steps since its episode started and keeps the count at
    every new start (the length of the episode that just ended)."""

    def __init__(self, n: int):
        self.count = torch.full((n,), -1, dtype=torch.int64)
        self.ended: list[list[int]] = [[] for _ in range(n)]
        self.starts = 0

    def reset(self, episode_start: torch.Tensor) -> None:
        self.starts += 1
        for i in episode_start.nonzero()[:, 0].tolist():
            if self.count[i] >= 0:
                self.ended[i].append(int(self.count[i]))
        self.count[episode_start] = 0

    def __call__(self, state: torch.Tensor) -> torch.Tensor:
        self.count += 1
        action = torch.zeros(state.shape[0], 2, dtype=state.dtype)
        action[:, 0] = 1.0
        return action


def _layouts():
    # vehicle 0 runs into an obstacle within a few steps; vehicle 1 is boxed in further away; vehicle 2
    # has open water and times out
    return [
        Layout("short", 2, [10.0, 25.0], 0.0, [40.0, 25.0], obstacles=[Obstacle([15.0, 25.0], 2.0)]),
        Layout("longer", 2, [10.0, 10.0], 0.0, [40.0, 40.0], obstacles=[Obstacle([24.0, 10.0], 2.0)]),
        Layout("open", 2, [10.0, 40.0], 0.0, [40.0, 10.0], obstacles=[Obstacle([45.0, 45.0], 2.0)]),
    ]


def test_a_counting_policy_sees_the_true_episode_lengths_across_auto_resets():
    cfg = scenario_config("static2d", max_steps=20)
    env = evaluation_env(cfg, 3, seed=0)
    counter = StepCounter(3)
    episodes = rollout(env, counter, layouts=_layouts())
    lengths = episodes.length.tolist()
    assert lengths[0] < lengths[1] < lengths[2] == 20  # three different first episodes
    for i in range(3):
        assert counter.ended[i][0] == lengths[i]  # told at the step its first episode ended
    # after an auto-reset the count restarts: the early finishers were stepped in new episodes
    # until the last vehicle finished, and their counts are the steps since their new starts
    for i in (0, 1):
        assert int(counter.count[i]) == lengths[2] - lengths[i] - sum(counter.ended[i][1:])
    assert counter.starts >= 3  # the first reset, and one call per step where some vehicle started


class BeamReader:
    """Needs the beams, the pose and the velocity; records what it was given."""

    needs = {"beams", "pose", "velocity"}

    def __init__(self, env):
        self.env = env
        self.seen: list[dict] = []

    def __call__(self, state: torch.Tensor, readings: dict) -> torch.Tensor:
        self.seen.append({name: value.clone() for name, value in readings.items()})
        torch.testing.assert_close(readings["beams"], self.env.beams, rtol=0, atol=0)
        torch.testing.assert_close(readings["velocity"], self.env.nu, rtol=0, atol=0)
        torch.testing.assert_close(
            readings["pose"], pose_from_state(state, self.env.state_names, self.env.cfg.area_max)
        )
        return APFPolicy(self.env.cfg)(state)


def test_a_policy_that_needs_beams_gets_them_though_the_scenario_has_them_off():
    cfg = scenario_config("dynamic2d", max_steps=12)
    assert not cfg.sensing.beams.enabled
    env = evaluation_env(cfg, 4, seed=1)
    reader = BeamReader(env)
    episodes = rollout(env, reader)
    assert env.beam_sensor is not None
    assert len(reader.seen) == int(episodes.length.max())
    first = reader.seen[0]
    assert set(first) == set(READINGS)
    assert first["beams"].shape == (4, 32) and first["pose"].shape == (4, 3) and first["velocity"].shape == (4, 3)
    torch.testing.assert_close(first["pose"], episodes.pose[0], rtol=0, atol=1e-5)  # the start poses
    assert bool((first["velocity"] == 0).all())  # every episode starts at rest


def test_plain_and_stateless_policies_are_called_as_before():
    cfg = scenario_config("static2d", max_steps=20)
    env = evaluation_env(cfg, 2, seed=0)
    calls = []

    def plain(state):
        calls.append(state.shape)
        return torch.zeros(state.shape[0], 2)

    rollout(env, plain)
    assert calls and all(shape == (2, cfg.state_dim) for shape in calls)
    assert env.beam_sensor is None  # nobody asked for the beams: nothing computed
    assert policy_needs(plain) == frozenset()


def test_an_unknown_need_is_refused_in_one_sentence_before_anything_runs():
    class Greedy:
        needs = {"beams", "map"}

        def __call__(self, state, readings):
            raise AssertionError("never called")

    env = evaluation_env(scenario_config("static2d"), 1)
    with pytest.raises(ValueError, match=r"policy Greedy needs map, which no rollout offers; a policy may need"):
        rollout(env, Greedy())
    assert env.scene is None


class LayoutRecorder(StepCounter):
    """A StepCounter that records what ``first_layouts`` gives and when, relative to the resets."""

    def __init__(self, n: int):
        super().__init__(n)
        self.given: list[tuple[int, list[str]]] = []

    def first_layouts(self, layouts) -> None:
        self.given.append((self.starts, [lay.name for lay in layouts]))


def test_first_layouts_once_before_the_first_reset_and_never_on_random_episodes():
    cfg = scenario_config("static2d", max_steps=30)
    layouts = _layouts()
    policy = LayoutRecorder(len(layouts))
    rollout(evaluation_env(cfg, len(layouts)), policy, layouts)
    assert policy.given == [(0, [lay.name for lay in layouts])] and policy.starts > 1
    one = LayoutRecorder(2)  # one layout for every vehicle, as env.reset takes it
    rollout(evaluation_env(cfg, 2), one, layouts[:1])
    assert one.given == [(0, [layouts[0].name] * 2)]
    random = LayoutRecorder(2)
    rollout(evaluation_env(cfg, 2), random)
    assert random.given == []
