"""End-to-end: ``python -m etsac.train`` single run and ``-m`` sweep, outputs, TensorBoard keys."""

from __future__ import annotations

import csv
import json
import subprocess
import sys

from tensorboard.backend.event_processing.event_accumulator import EventAccumulator

from etsac.checkpoint import read_checkpoint
from etsac.training.logger import EVAL_COLUMNS

from .conftest import TINY, only_run_dir, run_train, train_env


def test_single_run_writes_everything_into_its_run_directory(tmp_path):
    done = run_train(
        TINY + ["preset=fast", "num_envs=8", "agent.learning_starts=64", "total_steps=400", "torch_threads=1"], tmp_path
    )
    assert done.returncode == 0, done.stderr
    run_dir = only_run_dir(tmp_path)
    assert sorted(p.name for p in tmp_path.iterdir()) == ["outputs"]  # nothing outside the run directory
    names = {str(p.relative_to(run_dir)) for p in run_dir.rglob("*") if p.is_file() and "tb" not in p.parts}
    assert names == {
        ".hydra/config.yaml",
        ".hydra/hydra.yaml",
        ".hydra/overrides.yaml",
        "config.yaml",
        "train.log",
        "eval.csv",
        "train.csv",
        "selection.csv",
        "checkpoints/latest.pt",
        "checkpoints/best.pt",
    }
    with open(run_dir / "eval.csv", newline="") as handle:
        rows = list(csv.DictReader(handle))
    assert tuple(rows[0]) == EVAL_COLUMNS
    assert [int(r["step"]) for r in rows] == [0, 104, 200, 304, 400]  # C advances by 8 per vector step
    assert read_checkpoint(run_dir / "checkpoints" / "latest.pt")["config"]["preset"] == "fast"

    events = EventAccumulator(str(run_dir / "tb"), size_guidance={"scalars": 0, "images": 0}).Reload()
    tags = events.Tags()
    scalars = set(tags["scalars"])
    for key in (
        "train/episode_return",
        "train/episode_length",
        "train/buffer_size",
        "eval/return_mean",
        "eval/return_min",
        "eval/return_max",
        "eval/success_rate",
        "eval/collision_rate",
        "eval/out_of_area_rate",
        "eval/timeout_rate",
        "loss/critic",
        "loss/actor",
        "loss/alpha",
        "sac/alpha",
        "sac/entropy",
        "sac/q1",
        "sac/q2",
        "sac/target_q",
        "env/r_o",
        "env/r_b",
        "env/r_e",
        "env/r_f",
        "env/E_d_rate",
        "env/E_r_rate",
        "env/success_rate",
        "perf/steps_per_s",
        "perf/updates_per_s",
    ):
        assert key in scalars, key
    assert [e.step for e in events.Scalars("eval/return_mean")] == [0, 104, 200, 304, 400]
    assert "eval/trajectory" in tags["images"]
    assert [e.step for e in events.Images("eval/trajectory")] == [0, 200, 400]  # every 2nd evaluation
    assert "config/text_summary" in tags["tensors"]
    hparams = EventAccumulator(str(run_dir / "tb")).Reload()
    assert "hparams/return_mean" in hparams.Tags()["scalars"]


def test_multirun_with_the_basic_launcher(tmp_path):
    done = run_train(
        ["-m", *TINY, "total_steps=100", "agent.learning_starts=50", "eval_every=50", "scenario=static2d,dynamic2d"],
        tmp_path,
    )
    assert done.returncode == 0, done.stderr
    jobs = sorted(tmp_path.glob("multirun/*/*/[0-9]"))
    assert [j.name for j in jobs] == ["0", "1"]
    scenarios = [read_checkpoint(j / "checkpoints" / "latest.pt")["config"]["scenario"]["name"] for j in jobs]
    assert scenarios == ["static2d", "dynamic2d"]
    for job in jobs:
        assert (job / "eval.csv").is_file() and (job / ".hydra" / "overrides.yaml").is_file()


def test_a_tiny_multirun_aggregates_across_seeds(tmp_path):
    done = run_train(
        ["-m", *TINY, "total_steps=100", "agent.learning_starts=50", "eval_every=50", "scenario=static2d", "seed=0,1"],
        tmp_path,
    )
    assert done.returncode == 0, done.stderr
    (sweep,) = tmp_path.glob("multirun/*/*")
    result = subprocess.run(
        [sys.executable, "-m", "etsac.evaluate", f"sweep={sweep}", "episodes=4"],
        cwd=tmp_path,
        capture_output=True,
        text=True,
        timeout=300,
        env=train_env(),
    )
    assert result.returncode == 0, result.stderr
    summary = json.loads((sweep / "aggregate" / "aggregate.json").read_text())
    (group,) = summary["groups"]
    assert group["group"] == "scenario=static2d" and group["seeds"] == [0, 1]
    assert 0.0 <= group["success_rate"]["mean"] <= 1.0 and (sweep / "aggregate" / "aggregate.png").is_file()
