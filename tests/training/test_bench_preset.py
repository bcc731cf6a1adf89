"""``preset=bench`` on ``task=bench``: the composed settings (preset=fast's, the beam ranges in the state,
its own budget) and a tiny run on the families whose policy takes the state with the beams."""

from __future__ import annotations

import torch

import etsac
from etsac.sim import make_env
from etsac.sim.config.scenario import ProgressDistance, StateChoice
from etsac.training.single_run import SingleRun

from .conftest import tiny_config


def test_the_preset_is_fast_with_the_beams_in_the_state():
    bench = tiny_config("scenario=dynamic2d", "task=bench", "preset=bench", "agent.learning_starts=64")
    fast = tiny_config("scenario=dynamic2d", "task=bench", "preset=fast", "agent.learning_starts=64")
    assert bench.scenario.sensing.state == StateChoice.both and fast.scenario.sensing.state == StateChoice.paper
    assert bench.max_minutes == 45 and fast.max_minutes == 15
    assert bench.agent == fast.agent and bench.num_envs == fast.num_envs == 16
    assert bench.scenario.reward == fast.scenario.reward  # fast's reward, its progress term included
    assert bench.scenario.layout.families == ["bench"]
    assert bench.scenario.state_dim == 17 + 32 + 3 + 3  # Eq. (24), 32 beams, the boundary, the second obstacle


def test_a_tiny_run_trains_on_the_families_and_its_policy_reads_the_beams(tmp_path):
    cfg = tiny_config("scenario=static2d", "task=bench", "preset=bench", "num_envs=4", "agent.learning_starts=64")
    run = SingleRun(cfg, tmp_path)
    run.train()
    policy = etsac.load_policy(tmp_path)
    env = make_env(cfg.scenario, 3, seed=9)
    action = policy(env.reset())
    assert action.shape == (3, 2) and bool(torch.isfinite(action).all())
    assert [n for n in env.state_names if n.startswith("beam_")] == [f"beam_{k:02d}" for k in range(32)]


def test_the_best_entry_preset_is_bench_with_the_progress_along_the_free_path_and_twice_its_2d_budget():
    bench = tiny_config("scenario=dynamic2d", "task=bench", "preset=bench", "agent.learning_starts=64")
    best = tiny_config("scenario=dynamic2d", "task=bench", "preset=bench_path", "agent.learning_starts=64")
    assert best.preset == "bench_path" and best.scenario.reward.progress_distance == ProgressDistance.path
    assert bench.scenario.reward.progress_distance == ProgressDistance.straight
    assert best.max_minutes == 90 and bench.max_minutes == 45
    assert (
        tiny_config("scenario=static3d", "task=bench", "preset=bench_path", "agent.learning_starts=64").max_minutes
        == 120
    )
    best.scenario.reward.progress_distance = ProgressDistance.straight
    best.preset, best.max_minutes = bench.preset, bench.max_minutes
    assert best == bench  # nothing else differs


def test_a_tiny_run_of_the_best_entry_preset_trains(tmp_path):
    cfg = tiny_config("scenario=static2d", "task=bench", "preset=bench_path", "num_envs=4", "agent.learning_starts=64")
    SingleRun(cfg, tmp_path).train()
    policy = etsac.load_policy(tmp_path)
    action = policy(make_env(cfg.scenario, 2, seed=3).reset())
    assert action.shape == (2, 2) and bool(torch.isfinite(action).all())
