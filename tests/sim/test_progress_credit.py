"""Which metres the progress reward pays (``reward.progress_credit``, not in the paper): ``record`` pays
w per metre by which the distance falls below the episode's best so far, against the same trajectory
under ``change``, by hand; never a cost; an episode's sum telescopes to w (start - least distance);
along the free path; resume; and the config's refusals."""

from __future__ import annotations

import math

import pytest
import torch

from etsac.sim import make_env, scenario_config
from etsac.sim.task.path_distance import path_distance_at

from .conftest import env_with_layouts, layout
from .test_path_progress import assert_random_episodes_resume_exactly

W = 0.1
RECORD = {"progress_weight": W, "progress_credit": "record"}


def _actions(count: int, seed: int = 0) -> list[torch.Tensor]:
    """Surge forward, then turn about and drive back, then forward again: the distance to the target
    falls, rises and falls below its earlier least value."""
    generator = torch.Generator().manual_seed(seed)
    turn = [[1.0, 1.0]] * 8 + [[0.3, 0.0]] * 4 + [[1.0, -1.0]] * 8
    actions = [[1.0, 0.0]] * 6 + turn + [[1.0, 0.0]] * 6 + turn + [[1.0, 0.0]] * 30
    noise = torch.rand(len(actions), 2, generator=generator, dtype=torch.float64) * 0.1
    return [
        (torch.tensor([a], dtype=torch.float64) - n).clamp(-1.0, 1.0)
        for a, n in zip(actions[:count], noise[:count], strict=True)
    ]


def _run(reward: dict, steps: int, obstacles=()):
    env, _ = env_with_layouts(2, [layout(2, [10.0, 25.0], obstacles=obstacles)], reward=reward)
    r_p, distance = [], []
    for action in _actions(steps):
        _, _, terminated, truncated, info = env.step(action)
        if bool(terminated | truncated):
            break
        r_p.append(info["reward_components"]["r_p"].item())
        distance.append(math.dist(env.eta[0, :2].tolist(), [40.0, 25.0]))
    return r_p, distance


def test_record_pays_only_the_metres_below_the_best_distance_so_far():
    """The same actions under ``change`` and ``record`` drive the same path (r_p does not move the
    vehicle): at every step record's r_p is w * max(0, least earlier distance - distance now)."""
    change, distance = _run({"progress_weight": W}, 60)
    record, distance_record = _run(RECORD, 60)
    assert distance == distance_record and len(distance) > 40
    start = 30.0
    assert change[0] == pytest.approx(W * (start - distance[0]), abs=1e-9)
    best, lost = start, 0
    for step, (paid, now) in enumerate(zip(record, distance, strict=True)):
        assert paid == pytest.approx(W * max(0.0, best - now), abs=1e-9), step
        lost += now > best
        best = min(best, now)
    assert lost >= 5  # the turn about drove away from the target for several steps
    assert min(record) >= 0.0 and min(change) < -0.01
    assert sum(record) == pytest.approx(W * (start - min(distance)), abs=1e-9)  # telescopes to the record
    assert sum(change) == pytest.approx(W * (start - distance[-1]), abs=1e-9)


def test_record_along_the_free_path_never_costs_and_telescopes_to_the_least_distance():
    """Round a wall: along the free path's field the same holds, the field's distances in place of the
    straight line's (each step's gain also clipped to 1.15 x its metres, as under ``change``)."""
    wall = [([32.0, 18.0 + 2.5 * k], 1.5) for k in range(6)]
    reward = {**RECORD, "progress_distance": "path"}
    env, _ = env_with_layouts(2, [layout(2, [10.0, 25.0], obstacles=wall)], reward=reward)
    field, h = env._path_field.clone(), env.cfg.reward.path_resolution
    best = start = path_distance_at(field, env.eta[:, :2], h).item()
    total = 0.0
    for action in _actions(40):
        before = env.eta[0, :2].tolist()
        _, _, terminated, truncated, info = env.step(action)
        assert not bool(terminated | truncated)
        r_p = info["reward_components"]["r_p"].item()
        now = path_distance_at(field, env.eta[:, :2], h).item()
        assert 0.0 <= r_p <= W * 1.15 * math.dist(before, env.eta[0, :2].tolist()) + 1e-12
        assert r_p == pytest.approx(W * max(0.0, best - now), abs=1e-9)
        best, total = min(best, now), total + r_p
    assert total == pytest.approx(W * (start - best), abs=1e-9) and total > 0.5


def test_a_new_episode_starts_its_record_from_its_own_start():
    """After an auto-reset the best distance is the new start's, not the last episode's least."""
    cfg = scenario_config("static2d", reward=RECORD, max_steps=5)
    env = make_env(cfg, 2, seed=3, dtype=torch.float64)
    env.reset()
    action = torch.tensor([[1.0, 0.0], [1.0, 0.0]], dtype=torch.float64)
    for _ in range(5):
        _, _, terminated, truncated, _ = env.step(action)
    assert bool((terminated | truncated).all())
    starts = torch.linalg.vector_norm(env.scene.target_center - env.scene.start_eta[:, :2], dim=-1)
    assert torch.equal(env.episode_state.rho_target, starts)


def test_random_episodes_with_record_progress_resume_exactly():
    """The least distance so far is saved with the episode state: a loaded environment pays the same."""
    assert_random_episodes_resume_exactly({**RECORD, "progress_distance": "path"}, ["cup", "wall_gap"])


def test_record_progress_is_refused_without_a_progress_weight_or_misspelt():
    with pytest.raises(ValueError, match="progress_credit=record.*progress_weight"):
        scenario_config("static2d", reward={"progress_credit": "record"}).validate()
    with pytest.raises(ValueError, match="progress_credit.*change, record"):
        scenario_config("static2d", reward={**RECORD, "progress_credit": "best"}).validate()


@pytest.mark.slow
def test_the_compiled_step_equals_eager_with_record_progress():
    from .test_compile import assert_steps_agree

    cfg = scenario_config("dynamic2d", reward={**RECORD, "progress_distance": "path"})
    cfg.layout.families = ["bench"]
    eager = make_env(cfg, 8, seed=2)
    fast = make_env(cfg, 8, seed=2, compile=True)
    eager.reset(), fast.reset()
    assert_steps_agree(eager, fast, steps=30)
