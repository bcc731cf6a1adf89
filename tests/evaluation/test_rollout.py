"""The rollout: every vehicle runs exactly its first episode, recorded faithfully, independent of
the batching, on the evaluation seed stream."""

from __future__ import annotations

import math

import pytest
import torch

from etsac.baselines import APFPolicy, RandomPolicy
from etsac.evaluation.metrics import episode_metrics
from etsac.evaluation.rollout import EVAL_SEED_OFFSET, evaluation_env, pose_from_state, rollout, run_episodes
from etsac.sim import Outcome, make_env, scenario_config


def apf(env):
    return APFPolicy(env.cfg)


def test_episode_j_does_not_depend_on_batching():
    cfg = scenario_config("dynamic2d", max_steps=80)
    whole = run_episodes(cfg, apf, 6, seed=3, vehicles_per_batch=6)
    split = run_episodes(cfg, apf, 6, seed=3, vehicles_per_batch=4)
    assert len(whole) == 1 and len(split) == 2
    a = episode_metrics(whole[0], 1.0, 0.2)
    b = [episode_metrics(s, 1.0, 0.2) for s in split]
    for key in ("return", "length", "outcome", "path_length", "energy"):
        assert torch.equal(a[key], torch.cat([b[0][key], b[1][key]])), key


def test_rollout_matches_a_hand_loop_over_one_vehicle_first_episode():
    cfg = scenario_config("static2d", max_steps=120)
    batch = rollout(evaluation_env(cfg, 3, seed=5), APFPolicy(cfg))
    env = make_env(cfg, num_envs=1, seed=EVAL_SEED_OFFSET + 5 + 2)  # vehicle 2 of the batch
    state, total, positions = env.reset(), 0.0, [env.eta[0, :2].clone()]
    for _ in range(cfg.max_steps):
        state, reward, terminated, truncated, info = env.step(APFPolicy(cfg)(state))
        total += float(reward[0])
        done = bool(terminated[0] | truncated[0])
        positions.append(
            pose_from_state(info["final_state"], env.state_names, cfg.area_max)[0, :2]
            if done
            else env.eta[0, :2].clone()
        )
        if done:
            break
    n = int(batch.length[2])
    assert n == len(positions) - 1 == int(info["episode_length"][0])
    assert int(batch.outcome[2]) == int(info["outcome"][0])
    assert float(batch.reward[:n, 2].sum()) == pytest.approx(total, abs=1e-5)
    assert float(batch.reward[:n, 2].sum()) == pytest.approx(float(info["episode_return"][0]), abs=1e-4)
    assert torch.allclose(batch.position[: n + 1, 2], torch.stack(positions), atol=1e-4)
    assert not bool(batch.valid[n:, 2].any()) and bool(batch.valid[:n, 2].all())


def test_final_pose_and_obstacles_are_those_of_the_finished_episode():
    """At auto-reset env.eta and the scene already hold the next episode; the record must not."""
    cfg = scenario_config("dynamic2d", max_steps=60)
    episodes = rollout(evaluation_env(cfg, 8, seed=0), RandomPolicy(2, seed=0), record_obstacles=True)
    dt, v_max = cfg.integration.control_period, cfg.vehicle.v_max
    speed = torch.linalg.vector_norm(episodes.obstacle_velocity, dim=-1)  # (M, K)
    for m in range(episodes.num_episodes):
        n = int(episodes.length[m])
        step = torch.linalg.vector_norm(episodes.position[n, m] - episodes.position[n - 1, m])
        assert float(step) <= math.sqrt(2) * v_max * dt + 1e-4  # no jump to a new start
        jump = torch.linalg.vector_norm(episodes.obstacle_center[n, m] - episodes.obstacle_center[n - 1, m], dim=-1)
        assert bool((jump <= speed[m] * dt + 1e-4).all())  # no jump to re-drawn obstacles
        assert torch.equal(episodes.position[-1, m], episodes.position[n, m])  # padding repeats the end


def test_outcomes_are_terminal_codes_and_seeds_are_the_evaluation_stream():
    cfg = scenario_config("static3d", max_steps=30)
    env = evaluation_env(cfg, 4, seed=7)
    assert env.seed == EVAL_SEED_OFFSET + 7
    episodes = rollout(env, RandomPolicy(3, seed=1))
    assert bool((episodes.outcome != int(Outcome.running)).all())
    assert bool((episodes.length <= 30).all())
    timed_out = episodes.outcome == int(Outcome.timeout)
    assert bool((episodes.length[timed_out] == 30).all())


def test_layouts_are_used_and_named():
    from etsac.sim import Layout, Obstacle

    cfg = scenario_config("static2d", max_steps=20)
    lay = Layout("probe", 2, [10.0, 10.0], 0.0, [40.0, 10.0], obstacles=[Obstacle([25.0, 30.0], 2.0)])
    episodes = run_episodes(cfg, apf, 2, layouts=[lay])[0]
    assert episodes.names == ["probe", "probe"]
    assert episodes.position[0, :, :2].tolist() == [[10.0, 10.0], [10.0, 10.0]]
    assert episodes.target_center.tolist() == [[40.0, 10.0], [40.0, 10.0]]
