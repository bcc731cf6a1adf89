"""The classical baselines read what they need from the environment whatever the learner's state:
with memory in the state (``sensing.history``) APF, DWA and Bug act exactly as without it."""

from __future__ import annotations

import pytest
import torch

from etsac.evaluation.policy_protocol import act, policy_needs, prepare, start_episodes
from etsac.evaluation.sources import baseline_source
from etsac.sim import make_env, scenario_config


@pytest.mark.parametrize("kind", ["apf", "dwa", "bug"])
def test_a_baseline_acts_the_same_on_a_stacked_state(kind):
    runs = []
    for history in (0, 2):
        cfg = scenario_config("dynamic2d", max_steps=15, sensing={"history": history})
        env = make_env(cfg, 3, seed=6)
        policy = baseline_source(kind, cfg).factory(env)
        needs = policy_needs(policy)
        prepare(env, needs)
        env.reset()
        start_episodes(policy, torch.ones(3, dtype=torch.bool))
        runs.append((env, policy, needs))
    (plain, *_), (stacked, *_) = runs
    for _ in range(20):  # across the auto-resets at step 15
        actions = [act(policy, env, env.state, needs) for env, policy, needs in runs]
        assert torch.equal(actions[1], actions[0])
        for env, policy, _ in runs:
            _, _, terminated, truncated, _ = env.step(actions[0])
            start_episodes(policy, terminated | truncated)
        assert torch.equal(stacked.state[:, :17], plain.state)
