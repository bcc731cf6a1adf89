"""The reward's terms are named once (``REWARD_TERMS``): the env's info, train.csv and the interval
sums of a checkpoint follow that tuple, and sums saved under other names load by name."""

from __future__ import annotations

import torch

from etsac.sim import make_env
from etsac.sim.task.reward import REWARD_TERMS
from etsac.training.interval_stats import IntervalStats
from etsac.training.logger import TRAIN_COLUMNS


def _one_step_stats():
    env = make_env("static2d", 3, seed=0, compile=False)
    env.reset()
    _, reward, terminated, truncated, info = env.step(torch.zeros(3, 2))
    stats = IntervalStats("cpu")
    stats.add_step(reward, terminated, truncated, info)
    return info, stats


def test_every_term_reaches_the_info_and_the_logs():
    info, stats = _one_step_stats()
    assert tuple(info["reward_components"]) == REWARD_TERMS
    assert [c for c in TRAIN_COLUMNS if c.startswith("env/r_")] == [f"env/{term}" for term in REWARD_TERMS]
    summary = stats.summary()
    for term in REWARD_TERMS:
        assert summary[f"env/{term}"] == float(info["reward_components"][term].double().mean()), term


def test_interval_sums_load_by_name_whatever_terms_they_were_saved_with():
    _, stats = _one_step_stats()
    saved = stats.state_dict()
    assert saved["step_keys"][1 : 1 + len(REWARD_TERMS)] == list(REWARD_TERMS)
    expected = stats.summary()
    # a checkpoint written before the sums were named holds them in the order of that version
    old = dict(saved, step_sums=saved["step_sums"].clone())
    del old["step_keys"]
    again = IntervalStats("cpu")
    again.load_state_dict(old)
    assert again.summary() == expected
    # one that lacks a term (written before it was added): that sum starts at 0, the others keep theirs
    names = [key for key in saved["step_keys"] if key != "r_p"]
    partial = dict(saved, step_keys=names, step_sums=saved["step_sums"][[saved["step_keys"].index(k) for k in names]])
    again.load_state_dict(partial)
    summary = again.summary()
    assert summary["env/r_p"] == 0.0 and summary["env/r_o"] == expected["env/r_o"]
