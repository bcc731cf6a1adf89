"""Every metric on hand-built episodes with known answers, and the Wilson interval against the
published values of Newcombe (1998, Stat. Med. 17:857, Table II, method 3)."""

from __future__ import annotations

import math

import pytest
import torch

from etsac.evaluation.episodes import Episodes
from etsac.evaluation.metrics import (
    control_energy,
    episode_metrics,
    masked_min,
    path_length,
    step_fraction,
    summarize,
    unsafe_steps,
    wilson_interval,
)
from etsac.sim import Outcome

RHO_C, PERIOD = 1.0, 0.2


def two_episodes() -> Episodes:
    """Episode A: 3 steps, success. Episode B: 2 steps, static collision, then padding whose
    values (huge rewards, negative clearance, ...) must be ignored by every metric."""
    # poses (T+1 = 4, M = 2, 3) = [x, y, psi]
    a = [(0, 0), (3, 0), (3, 4), (6, 4)]
    b = [(0, 0), (1, 0), (1, 1), (9, 9)]  # the last pose is padding
    pose = torch.tensor([[[*pa, 0.0], [*pb, 0.0]] for pa, pb in zip(a, b)], dtype=torch.float32)
    action = torch.tensor([[[1.0, 0.0], [0.0, 1.0]], [[0.5, 0.5], [1.0, 1.0]], [[0.0, 0.0], [1.0, 1.0]]])
    reward = torch.tensor([[0.1, -0.5], [0.2, -1.0], [0.7, 50.0]])
    e_d = torch.tensor([[1.0, 0.0], [1.0, 1.0], [1.0, 1.0]])
    e_r = torch.tensor([[0.0, 1.0], [1.0, 1.0], [1.0, 1.0]])
    clearance = torch.tensor([[5.0, 0.5], [2.5, 0.8], [3.0, -100.0]])
    valid = torch.tensor([[True, True], [True, True], [True, False]])
    return Episodes(
        dim=2,
        pose=pose,
        action=action,
        reward=reward,
        e_d=e_d,
        e_r=e_r,
        clearance=clearance,
        valid=valid,
        length=torch.tensor([3, 2]),
        outcome=torch.tensor([int(Outcome.success), int(Outcome.collision_static)]),
        target_center=torch.tensor([[6.0, 8.0], [0.0, 5.0]]),
        target_radius=torch.tensor([2.0, 2.0]),
    )


def test_per_episode_metrics_on_constructed_episodes():
    m = episode_metrics(two_episodes(), RHO_C, PERIOD)
    expected = {
        "return": [1.0, -1.5],
        "length": [3, 2],
        "path_length": [10.0, 2.0],  # 3 + 4 + 3;  1 + 1
        "straight_distance": [10.0, 5.0],  # |(6, 8)|;  |(0, 5)|
        "path_ratio": [1.0, 0.4],
        "min_clearance": [1.5, -0.5],  # min(5, 2.5, 3) - rho_c;  min(0.5, 0.8) - rho_c
        "unsafe_step_fraction": [2 / 3, 1.0],
        "detected_step_fraction": [1.0, 0.5],
        "time": [0.6, 0.4],
        "energy": [1.5, 3.0],  # 1 + 0.5 + 0;  1 + 2
    }
    for name, values in expected.items():
        assert m[name].tolist() == pytest.approx(values, abs=1e-6), name
    assert m["ever_unsafe"].tolist() == [True, True]
    assert m["ever_detected"].tolist() == [True, True]


def test_summary_on_constructed_episodes():
    s = summarize(episode_metrics(two_episodes(), RHO_C, PERIOD))
    assert s["episodes"] == 2
    assert (s["success_count"], s["collision_count"], s["collision_static_count"]) == (1, 1, 1)
    assert (s["collision_moving_count"], s["out_of_area_count"], s["timeout_count"]) == (0, 0, 0)
    assert s["success_rate"] == 0.5 and s["collision_rate"] == 0.5 and s["timeout_rate"] == 0.0
    assert (s["success_rate_ci_low"], s["success_rate_ci_high"]) == pytest.approx(wilson_interval(1, 2))
    assert s["path_ratio_mean"] == pytest.approx(1.0)  # successes only: episode B's 0.4 is left out
    assert s["time_to_goal_mean"] == pytest.approx(0.6)
    assert s["min_clearance_mean"] == pytest.approx(0.5) and s["min_clearance_min"] == pytest.approx(-0.5)
    assert s["energy_mean"] == pytest.approx(2.25)
    assert (s["return_mean"], s["return_min"], s["return_max"]) == pytest.approx((-0.25, -1.5, 1.0))
    assert s["unsafe_step_fraction_mean"] == pytest.approx(5 / 6)
    assert s["detected_step_fraction_mean"] == pytest.approx(0.75)
    assert s["unsafe_episode_rate"] == 1.0 and s["detected_episode_rate"] == 1.0
    assert s["safe_success_count"] == 0 and s["safe_share_of_successes"] == 0.0  # A's success entered E_r


def test_a_success_without_an_unsafe_step_is_a_safe_success():
    ep = two_episodes()
    ep.e_r[:, 0] = 0.0  # episode A never in an unsafe area
    s = summarize(episode_metrics(ep, RHO_C, PERIOD))
    assert s["safe_success_count"] == 1 and s["safe_success_rate"] == 0.5 and s["safe_share_of_successes"] == 1.0
    ep.outcome = torch.tensor([int(Outcome.timeout), int(Outcome.collision_static)])  # no success at all
    s = summarize(episode_metrics(ep, RHO_C, PERIOD))
    assert s["safe_success_count"] == 0 and math.isnan(s["safe_share_of_successes"])


def test_a_safe_distance_counts_unsafe_steps_from_the_clearances():
    ep = two_episodes()  # clearances A: 5.0, 2.5, 3.0; B: 0.5, 0.8 (then padding)
    assert unsafe_steps(ep.clearance, RHO_C, 3.0)[:, 0].tolist() == [0, 1, 1]  # 5 - 1 > 3; 2.5 - 1, 3 - 1 <= 3
    m = episode_metrics(ep, RHO_C, PERIOD, safe_distance=1.5)  # unsafe when clearance <= 2.5 m
    assert m["unsafe_step_fraction"].tolist() == pytest.approx([1 / 3, 1.0])
    assert m["ever_unsafe"].tolist() == [True, True]
    m = episode_metrics(ep, RHO_C, PERIOD, safe_distance=1.0)  # clearance <= 2 m: A never, B always
    assert m["unsafe_step_fraction"].tolist() == pytest.approx([0.0, 1.0])
    s = summarize(m)
    assert s["safe_success_count"] == 1 and s["safe_share_of_successes"] == 1.0  # though A's E_r was 1
    ep.clearance[:, 0] = math.inf  # no obstacle: never unsafe
    assert not episode_metrics(ep, RHO_C, PERIOD, safe_distance=100.0)["ever_unsafe"][0]


def test_success_only_metrics_are_nan_without_success_and_clearance_skips_empty_layouts():
    ep = two_episodes()
    ep.outcome = torch.tensor([int(Outcome.timeout), int(Outcome.collision_moving)])
    ep.clearance[:, 0] = math.inf  # a layout without obstacles
    s = summarize(episode_metrics(ep, RHO_C, PERIOD))
    assert math.isnan(s["path_ratio_mean"]) and math.isnan(s["time_to_goal_mean"])
    assert s["timeout_count"] == 1 and s["collision_moving_count"] == 1 and s["collision_count"] == 1
    assert s["min_clearance_mean"] == pytest.approx(-0.5)  # only episode B has an obstacle


def test_building_blocks_ignore_padding():
    valid = torch.tensor([[True], [False]])
    assert masked_min(torch.tensor([[2.0], [-9.0]]), valid).tolist() == [2.0]
    assert step_fraction(torch.tensor([[0.0], [1.0]]), valid).tolist() == [0.0]
    assert control_energy(torch.tensor([[[0.5, -0.5]], [[1.0, 1.0]]]), valid).tolist() == pytest.approx([0.5])
    position = torch.tensor([[[0.0, 0.0]], [[0.0, 2.0]], [[7.0, 2.0]]])
    assert path_length(position, torch.tensor([1])).tolist() == [2.0]
    assert path_length(position, torch.tensor([2])).tolist() == [9.0]


@pytest.mark.parametrize(
    "k, n, low, high",
    [
        (81, 263, 0.2553, 0.3662),  # Newcombe (1998), Table II, method 3
        (15, 148, 0.0624, 0.1605),
        (0, 20, 0.0, 0.1611),
        (1, 29, 0.0061, 0.1718),
        (0, 10, 0.0, 0.2775),  # hand: centre = half = (1.96^2 / 20) / (1 + 1.96^2 / 10)
        (5, 10, 0.2366, 0.7634),
        (10, 10, 0.7225, 1.0),
    ],
)
def test_wilson_interval_published_values(k, n, low, high):
    got = wilson_interval(k, n)
    assert got == pytest.approx((low, high), abs=6e-5)


def test_wilson_interval_edge_cases():
    assert all(math.isnan(x) for x in wilson_interval(0, 0))
    lo90, hi90 = wilson_interval(5, 10, confidence=0.90)
    lo95, hi95 = wilson_interval(5, 10)
    assert lo95 < lo90 < 0.5 < hi90 < hi95
    with pytest.raises(ValueError, match="successes"):
        wilson_interval(3, 2)
