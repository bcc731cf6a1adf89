"""The benchmark's metrics against the oracle's records: BARN's score on hand-computed cases, the
path over the oracle's, the summary's means, and ``etsac.evaluate`` writing them per episode."""

from __future__ import annotations

import csv
import json
import math

import pytest
import torch

from etsac.command_line import run_cli
from etsac.evaluate import main
from etsac.evaluation.metrics import barn_score, benchmark_metrics, summarize
from etsac.evaluation.oracle_reference import oracle_reference
from etsac.sim import Layout, Outcome

OT = 10.0  # s


@pytest.mark.parametrize(
    "success, time, expected",
    [
        (True, 15.0, 0.5),  # faster than 2 OT: clipped up to 2 OT, OT / 20 s
        (True, 20.0, 0.5),  # exactly 2 OT
        (True, 40.0, 0.25),  # between: OT / T
        (True, 80.0, 0.125),  # exactly 8 OT
        (True, 300.0, 0.125),  # slower than 8 OT: clipped down to 8 OT
        (False, 15.0, 0.0),  # a failure scores 0 however fast
        (False, 40.0, 0.0),
    ],
)
def test_barn_score_by_hand(success, time, expected):
    score = barn_score(torch.tensor([success]), torch.tensor([time]), torch.tensor([OT]))
    assert float(score[0]) == pytest.approx(expected, abs=1e-12)


def test_barn_score_is_batched_and_empty_without_a_record():
    score = barn_score(
        torch.tensor([True, True, False, True]),
        torch.tensor([30.0, 12.0, 5.0, 9.0]),
        torch.tensor([6.0, 2.0, 1.0, math.nan]),
    )
    assert score[:3].tolist() == pytest.approx([6 / 30, 2 / 12, 0.0]) and math.isnan(float(score[3]))


def per_episode(outcomes, time, path, unsafe):
    n = len(outcomes)
    return {
        "outcome": torch.tensor([int(o) for o in outcomes]),
        "time": torch.tensor(time, dtype=torch.float64),
        "path_length": torch.tensor(path, dtype=torch.float64),
        "unsafe_step_fraction": torch.tensor(unsafe, dtype=torch.float64),
        "return": torch.zeros(n),
        "length": torch.ones(n, dtype=torch.int64),
        "ever_detected": torch.zeros(n, dtype=torch.bool),
        "ever_unsafe": torch.tensor([u > 0 for u in unsafe]),
        "detected_step_fraction": torch.zeros(n),
        "min_clearance": torch.ones(n),
        "energy": torch.zeros(n),
        "path_ratio": torch.ones(n),
    }


def test_cell_means_score_over_all_episodes_path_and_unsafe_over_successes():
    s, c, t = Outcome.success, Outcome.collision_static, Outcome.timeout
    per = per_episode([s, s, c, t], [15.0, 40.0, 3.0, 100.0], [22.0, 30.0, 5.0, 40.0], [0.1, 0.3, 0.9, 0.5])
    per |= benchmark_metrics(per, torch.full((4,), OT, dtype=torch.float64), torch.full((4,), 20.0))
    assert per["oracle_path_ratio"].tolist() == pytest.approx([1.1, 1.5, 0.25, 2.0])
    m = summarize(per)
    assert m["barn_score_mean"] == pytest.approx((0.5 + 0.25 + 0 + 0) / 4)
    assert m["oracle_path_ratio_mean"] == pytest.approx((1.1 + 1.5) / 2)  # the successes only
    assert m["unsafe_step_fraction_success_mean"] == pytest.approx((0.1 + 0.3) / 2)
    assert m["unsafe_step_fraction_mean"] == pytest.approx((0.1 + 0.3 + 0.9 + 0.5) / 4)  # all, as before


def test_without_records_the_oracle_metrics_are_empty():
    plain = Layout("mine", 2, [5.0, 5.0], 0.0, [40.0, 40.0])
    stored = Layout("split", 2, [5.0, 5.0], 0.0, [40.0, 40.0], oracle={"optimal_time": 12.5, "driven_length": 25.0})
    time, length = oracle_reference([plain, stored, None])
    assert math.isnan(time[0]) and math.isnan(length[2]) and (time[1], length[1]) == (12.5, 25.0)
    per = per_episode([Outcome.success], [15.0], [22.0], [0.0])
    m = summarize(per)  # no benchmark_metrics at all: nan, not an error
    assert math.isnan(m["barn_score_mean"]) and math.isnan(m["oracle_path_ratio_mean"])


def test_evaluate_writes_the_score_per_episode_and_per_cell(tmp_path, capsys):
    out = tmp_path / "oracle"
    argv = ["policy=oracle", "scenario=static2d", "layouts=bench:static2d/corridor/easy", f"out={out}"]
    assert run_cli(main, argv) == 0
    printed = capsys.readouterr().out
    assert "path/oracle" in printed and "BARN score" in printed
    with open(out / "episodes.csv", newline="") as f:
        rows = list(csv.DictReader(f))
    scores = [float(r["barn_score"]) for r in rows]
    assert all(0.0 <= x <= 0.5 for x in scores)
    for r, x in zip(rows, scores):  # the score as defined, from the row's own time and the split's OT
        assert (x > 0) == (r["outcome"] == "success")
    cell = [r for r in json.loads((out / "summary.json").read_text())["results"] if r["set"] == "family"][0]
    assert cell["metrics"]["barn_score_mean"] == pytest.approx(sum(scores) / len(scores))
    ratios = [float(r["oracle_path_ratio"]) for r in rows if r["outcome"] == "success"]
    assert cell["metrics"]["oracle_path_ratio_mean"] == pytest.approx(sum(ratios) / len(ratios))
    assert 0.9 < cell["metrics"]["oracle_path_ratio_mean"] < 1.1  # the oracle drives its own path
    # each episode's stored difficulty, and the cell's mean of it
    from etsac.sim.layouts.families.splits import split_layouts

    stored = {lay.name: lay.metrics for lay in split_layouts("static2d/corridor/easy")}
    for r in rows:
        assert float(r["difficulty"]) == pytest.approx(stored[r["name"]]["score"])
        assert float(r["trap_depth"]) == pytest.approx(stored[r["name"]]["trap_depth"])
    assert cell["metrics"]["difficulty_mean"] == pytest.approx(sum(float(r["difficulty"]) for r in rows) / len(rows))


def test_random_episodes_leave_the_oracle_columns_empty(tmp_path, capsys):
    out = tmp_path / "random"
    argv = ["policy=random", "scenario=static2d", "episodes=3", "scenario.max_steps=20", f"out={out}"]
    assert run_cli(main, argv) == 0
    assert "BARN score" not in capsys.readouterr().out  # no oracle record: no line about it
    with open(out / "episodes.csv", newline="") as f:
        rows = list(csv.DictReader(f))
    assert [(r["barn_score"], r["oracle_path_ratio"], r["difficulty"]) for r in rows] == [("", "", "")] * 3
    metrics = json.loads((out / "summary.json").read_text())["results"][0]["metrics"]
    assert metrics["barn_score_mean"] is None and metrics["oracle_path_ratio_mean"] is None
    assert "unsafe_step_fraction_success_mean" in metrics
