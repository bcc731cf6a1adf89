"""experiments/benchmark/difficulty_check.py: Spearman's rho against hand-computed ranks (with ties),
the candidates' scores from stored metrics, and the script on a few layouts (APF run in-process, and
read back from an etsac.evaluate output)."""

from __future__ import annotations

import importlib.util
import math
from pathlib import Path

import numpy as np
import pytest

from etsac.sim.layouts.families.splits import split_layouts, split_scenario
from etsac.sim.planning.metrics import difficulty_score

from .scripts import run_script

BENCHMARK = Path(__file__).resolve().parents[2] / "experiments" / "benchmark"


def load(name: str):
    spec = importlib.util.spec_from_file_location(name, BENCHMARK / f"{name}.py")
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


ranking = load("rank_correlation")


def test_average_ranks_share_the_mean_of_tied_ranks():
    np.testing.assert_array_equal(ranking.average_ranks([3.0, 1.0, 2.0]), [3.0, 1.0, 2.0])
    np.testing.assert_array_equal(ranking.average_ranks([1.0, 2.0, 2.0, 3.0]), [1.0, 2.5, 2.5, 4.0])
    np.testing.assert_array_equal(ranking.average_ranks([0.0, 0.0, 0.0, 5.0, 0.0]), [2.5, 2.5, 2.5, 5.0, 2.5])


def test_spearman_by_hand():
    # no ties: 1 - 6 sum d^2 / (n (n^2 - 1)) = 1 - 6 * 4 / 120
    assert ranking.spearman([1, 2, 3, 4, 5], [2, 1, 4, 3, 5]) == pytest.approx(0.8)
    assert ranking.spearman([1, 2, 3], [30, 20, 10]) == pytest.approx(-1.0)
    # ties: y's ranks [1, 2, 3.5, 5, 3.5]; centred products 4 + 1 + 0 + 2 + 1 = 8; norms 10 and 9.5
    assert ranking.spearman([10, 20, 30, 40, 50], [5, 6, 7, 8, 7]) == pytest.approx(8 / math.sqrt(95))
    assert math.isnan(ranking.spearman([1, 2, 3], [4, 4, 4]))
    with pytest.raises(ValueError, match="same length"):
        ranking.spearman([1, 2], [1, 2, 3])


def test_spearman_equals_scipy_with_ties():
    stats = pytest.importorskip("scipy.stats")
    rng = np.random.default_rng(0)
    x, y = rng.integers(0, 5, 40), rng.integers(0, 7, 40)
    assert ranking.spearman(x, y) == pytest.approx(stats.spearmanr(x, y).statistic)


def test_the_candidates_from_stored_metrics():
    check = load("difficulty_check")
    layout = split_layouts("static2d/cup/hard")[0]
    cfg = split_scenario("cup", "hard")
    scores = check.candidate_scores(layout, cfg)
    barn = {k: 1.0 for k in check.BARN}
    assert scores["BARN's five alone"] == pytest.approx(difficulty_score(layout.metrics, 1.5, 7.0, barn))
    assert scores["+ trap depth (the shipped score)"] == pytest.approx(layout.metrics["score"], abs=1e-4)
    # a cup facing the start: the straight line crosses its bottom, a fifth to a third of it blocked at c
    assert 0.1 < check.blocked_share(layout, cfg, 1.5) < 0.4


@pytest.mark.slow
def test_the_script_on_training_draws():
    out = run_script(
        BENCHMARK / "difficulty_check.py", "--scenario", "static2d", "--family", "wall_gap", "--draws", "2"
    )
    assert out.returncode == 0, out.stderr
    assert "| `wall_gap` |" in out.stdout and "Spearman rho" in out.stdout


def test_the_script_reads_an_evaluation(tmp_path):
    from etsac.evaluation.policy_evaluation import evaluate_policy
    from etsac.evaluation.sources import baseline_source
    from etsac.sim import scenario_config

    layouts = split_layouts("static2d/corridor")[::50]  # the first layout of each tier
    evaluate_policy(
        baseline_source("apf", scenario_config("static2d")), tmp_path, episodes=0,
        layouts_path=Path("bench-static2d-corridor"), layouts=layouts, log=lambda line: None,
    )  # fmt: skip
    read = run_script(BENCHMARK / "difficulty_check.py", "--evaluation", str(tmp_path), "--candidates")
    assert read.returncode == 0, read.stderr
    assert "| `corridor` |" in read.stdout and "| + trap depth (the shipped score) |" in read.stdout
