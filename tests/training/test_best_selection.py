"""best.pt is chosen on a selection evaluation of ``select_episodes`` episodes, not on Sec. 4's 10."""

from __future__ import annotations

import csv

import pytest

from etsac.checkpoint import read_checkpoint
from etsac.train import resumed_config
from etsac.training.config import ConfigError, config_to_dict
from etsac.training.logger import SELECTION_COLUMNS
from etsac.training.single_run import SingleRun

from .conftest import tiny_config


def read_csv(path):
    with open(path, newline="") as handle:
        return list(csv.DictReader(handle))


def running_best(rows, rate: str):
    """(the best (rate, return) score, the steps that set a new best) of selection.csv's rows; checks
    that each row's ``best`` flag is 1 exactly where its score beats every earlier one."""
    best_so_far, winners = (-float("inf"), -float("inf")), []
    for row in rows:
        score = (float(row[rate]), float(row["return_mean"]))
        assert row["best"] == str(int(score > best_so_far))
        if score > best_so_far:
            best_so_far, winners = score, winners + [int(row["step"])]
    return best_so_far, winners


def test_best_checkpoint_is_the_best_selection_by_success_then_return(tmp_path):
    cfg = tiny_config("select_episodes=12", "total_steps=500")
    SingleRun(cfg, tmp_path).train()
    rows = read_csv(tmp_path / "selection.csv")
    assert list(rows[0]) == list(SELECTION_COLUMNS)
    assert [int(r["step"]) for r in rows] == [100, 200, 300, 400, 500]  # every checkpoint, the last one once
    assert {r["episodes"] for r in rows} == {"12"}
    best_so_far, winners = running_best(rows, "success_rate")
    best = read_checkpoint(tmp_path / "checkpoints" / "best.pt")
    assert best["counters"]["step"] == winners[-1]
    assert best["selection"]["step"] == winners[-1]
    assert (best["selection"]["success_rate"], best["selection"]["return_mean"]) == pytest.approx(best_so_far)


@pytest.mark.slow  # a run with and without selections (8 s); selection's own tests stay in the default tier
def test_selection_does_not_change_training(tmp_path):
    """The selection draws nothing from the training generators: same losses with and without it."""
    losses = []
    for select in (0, 12):
        run_dir = tmp_path / f"select{select}"
        SingleRun(tiny_config(f"select_episodes={select}", "total_steps=400"), run_dir).train()
        losses.append([(r["loss/critic"], r["loss/actor"], r["sac/alpha"]) for r in read_csv(run_dir / "train.csv")])
        latest = read_checkpoint(run_dir / "checkpoints" / "latest.pt")
        losses[-1].append(tuple(float(v.sum()) for v in latest["agent"]["actor"].values()))
    assert losses[0] == losses[1]
    assert not (tmp_path / "select0" / "selection.csv").read_text().strip().splitlines()[1:]  # header only


def test_select_episodes_zero_keeps_the_best_periodic_return(tmp_path):
    SingleRun(tiny_config("select_episodes=0"), tmp_path).train()
    evals = read_csv(tmp_path / "eval.csv")
    best_row = max(evals, key=lambda r: float(r["return_mean"]))  # the first of equal maxima wins
    best = read_checkpoint(tmp_path / "checkpoints" / "best.pt")
    assert best["counters"]["step"] == int(best_row["step"])


def test_a_run_started_before_the_selection_resumes_with_the_old_rule(tmp_path):
    saved = config_to_dict(tiny_config())
    del saved["select_episodes"]  # a checkpoint of the earlier code
    assert resumed_config(saved, tiny_config(), [], tmp_path).select_episodes == 0
    assert (
        resumed_config(saved, tiny_config("select_episodes=50"), ["select_episodes=50"], tmp_path).select_episodes == 50
    )


def test_negative_select_episodes_is_refused_with_the_fix():
    with pytest.raises(ConfigError, match="select_episodes must be 0"):
        tiny_config("select_episodes=-1")


@pytest.mark.slow  # beside the default tier: kept under its 5 minutes
def test_select_metric_safe_success_ranks_by_safe_successes_then_return(tmp_path):
    cfg = tiny_config("select_episodes=12", "total_steps=500", "select_metric=safe_success")
    SingleRun(cfg, tmp_path).train()
    rows = read_csv(tmp_path / "selection.csv")
    assert len(rows) == 5
    assert all(0.0 <= float(row["safe_success_rate"]) <= float(row["success_rate"]) for row in rows)
    _, winners = running_best(rows, "safe_success_rate")
    best = read_checkpoint(tmp_path / "checkpoints" / "best.pt")
    assert best["counters"]["step"] == winners[-1]
    assert best["workspace"]["best_selection_metric"] == "safe_success"


@pytest.mark.parametrize(
    "overrides, message",
    [
        (["select_metric=safest"], "select_metric must be one of success, safe_success"),
        (
            ["select_metric=safe_success", "select_episodes=0"],
            "select_metric=safe_success ranks the selection evaluations",
        ),
    ],
)
def test_a_bad_select_metric_is_refused_naming_the_field(overrides, message):
    with pytest.raises(ConfigError, match=message):
        tiny_config(*overrides)


def test_resuming_with_another_select_metric_chooses_best_afresh(tmp_path):
    SingleRun(tiny_config("select_episodes=12", "total_steps=300"), tmp_path).train()
    saved = read_checkpoint(tmp_path / "checkpoints" / "latest.pt")
    overrides = ["total_steps=400", "select_metric=safe_success"]
    resumed = resumed_config(saved["config"], tiny_config("select_episodes=12", *overrides), overrides, tmp_path)
    assert resumed.select_metric == "safe_success"
    SingleRun(resumed, tmp_path, checkpoint=saved).train()
    rows = read_csv(tmp_path / "selection.csv")
    assert [int(r["step"]) for r in rows] == [100, 200, 300, 400]
    assert rows[-1]["best"] == "1"  # the first selection under the new metric replaces best.pt
    best = read_checkpoint(tmp_path / "checkpoints" / "best.pt")
    assert best["counters"]["step"] == 400 and best["workspace"]["best_selection_metric"] == "safe_success"


def test_a_selection_table_of_an_older_version_gains_the_new_column(tmp_path):
    from etsac.training.logger import CsvTable

    path = tmp_path / "selection.csv"
    old = [c for c in SELECTION_COLUMNS if c != "safe_success_rate"]
    path.write_text(",".join(old) + "\n" + ",".join(["100", "12", "0.5", "-1.0", "0", "0", "0.5", "1"]) + "\n")
    table = CsvTable(path, SELECTION_COLUMNS)
    table.append({"step": 200, "episodes": 12, "success_rate": 0.75, "safe_success_rate": 0.5, "best": 1})
    rows = read_csv(path)
    assert list(rows[0]) == list(SELECTION_COLUMNS)
    assert rows[0]["success_rate"] == "0.5" and rows[0]["safe_success_rate"] == ""
    assert rows[1]["safe_success_rate"] == "0.5"
    with pytest.raises(ValueError, match="has columns"):
        CsvTable(path, ("step", "other"))  # not an older version of this table: refused
