"""Runs that would do nothing, or mix with another, are refused at start-up with one sentence."""

from __future__ import annotations

import pytest

from etsac.train import run_training
from etsac.training.config import ConfigError

from .conftest import TINY, copy_of, tiny_config, train_here


def test_a_run_that_ends_before_its_first_update_is_refused(tmp_path):
    done = train_here(["scenario=static2d", "total_steps=3000"], tmp_path)
    assert done.returncode == 1
    message = done.stderr.strip()
    assert len(message.splitlines()) == 1 and "Traceback" not in message
    assert "total_steps=3000 ends before the first update" in message
    assert "agent.buffer_capacity=50000" in message and "agent.learning_starts=" in message
    assert not list(tmp_path.glob("outputs/*/*/eval.csv"))  # nothing was trained
    with pytest.raises(ConfigError, match="agent.learning_starts=5000"):
        tiny_config("total_steps=200", "agent.buffer_capacity=6000", "agent.learning_starts=5000")
    tiny_config("total_steps=256")  # learning at |D| == B = 256: one update, accepted


def test_a_new_run_into_a_directory_that_holds_a_run_is_refused(tiny_run, tmp_path):
    run_dir = copy_of(tiny_run, tmp_path)
    before = (run_dir / "eval.csv").read_text(), (run_dir / ".hydra" / "overrides.yaml").read_text()
    second = train_here(TINY + ["total_steps=400", f"hydra.run.dir={run_dir}"], tmp_path)
    assert second.returncode == 1
    assert f"{run_dir} already holds a run; continue it with resume={run_dir}" in second.stderr, second.stderr
    assert ((run_dir / "eval.csv").read_text(), (run_dir / ".hydra" / "overrides.yaml").read_text()) == before
    with pytest.raises(ConfigError, match="already holds a run"):
        run_training(TINY, run_dir=run_dir)


def test_default_run_directories_of_two_launches_differ(tmp_path):
    short = [*TINY, "total_steps=20", "agent.learning_starts=16", "tensorboard=false"]  # launched within a second
    a = train_here(short, tmp_path)
    b = train_here(short, tmp_path)
    assert a.returncode == b.returncode == 0, (a.stderr, b.stderr)
    runs = sorted(p.parent for p in tmp_path.glob("outputs/*/*/eval.csv"))
    assert len(runs) == 2


@pytest.mark.parametrize(
    "args, hint", [(["--scenario", "dynamic2d"], "scenario=dynamic2d"), (["--total-steps=5"], "total_steps=5")]
)
def test_a_double_dash_option_names_the_key_value_form(tmp_path, args, hint):
    done = train_here(args, tmp_path)
    assert done.returncode == 1
    assert "is not an option; settings are key=value overrides" in done.stderr and hint in done.stderr, done.stderr


def test_a_multirun_says_where_its_runs_are_and_how_to_aggregate_them(tiny_sweep):
    assert f"python -m etsac.evaluate sweep={tiny_sweep.dir}" in tiny_sweep.stderr


def test_train_log_says_which_disturbances_are_on_and_when_learning_starts(tmp_path):
    run_dir = tmp_path / "run"  # the first update at C = 256, then a few more steps
    done = train_here(TINY + ["disturbance=current", "total_steps=260", f"hydra.run.dir={run_dir}"], tmp_path)
    assert done.returncode == 0, done.stderr
    log = (run_dir / "train.log").read_text()
    assert "disturbances on (training and every evaluation): current" in log
    assert "learning starts once D holds 256 transitions, at C = 256" in log
    assert "learning started at C = 256 (|D| = 256): 1 gradient update(s) per vector step from here" in log
