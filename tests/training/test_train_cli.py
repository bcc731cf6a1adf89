"""End-to-end: ``python -m etsac.train`` single run and ``-m`` sweep (one subprocess each), outputs,
TensorBoard keys, a sweep evaluated and aggregated across seeds."""

from __future__ import annotations

import csv
import json

from tensorboard.backend.event_processing.event_accumulator import EventAccumulator

from etsac import evaluate
from etsac.checkpoint import read_checkpoint
from etsac.training.logger import EVAL_COLUMNS

from .conftest import TINY, copy_of, only_run_dir, run_train


def test_single_run_writes_everything_into_its_run_directory(tmp_path):
    done = run_train(
        TINY
        + [
            "preset=fast",
            "num_envs=8",
            "agent.learning_starts=64",
            "total_steps=400",
            "torch_threads=1",
            "figure_every=2",
        ],
        tmp_path,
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


def test_multirun_with_the_basic_launcher(tiny_sweep):
    jobs = sorted(tiny_sweep.dir.glob("[0-9]"))
    assert [j.name for j in jobs] == ["0", "1", "2", "3"]
    configs = [read_checkpoint(j / "checkpoints" / "latest.pt")["config"] for j in jobs]
    assert [(c["scenario"]["name"], c["seed"]) for c in configs] == [
        ("static2d", 0),
        ("static2d", 1),
        ("dynamic2d", 0),
        ("dynamic2d", 1),
    ]
    for job in jobs:
        assert (job / "eval.csv").is_file() and (job / ".hydra" / "overrides.yaml").is_file()


def test_a_tiny_multirun_aggregates_across_seeds(tiny_sweep, tmp_path, capsys):
    sweep = copy_of(tiny_sweep.dir, tmp_path)
    assert evaluate.main([f"sweep={sweep}", "episodes=4"]) == 0, capsys.readouterr().err
    summary = json.loads((sweep / "aggregate" / "aggregate.json").read_text())
    groups = {group["group"]: group for group in summary["groups"]}
    assert set(groups) == {"scenario=static2d", "scenario=dynamic2d"}
    for group in groups.values():
        assert group["seeds"] == [0, 1] and 0.0 <= group["success_rate"]["mean"] <= 1.0
    assert (sweep / "aggregate" / "aggregate.png").is_file()
