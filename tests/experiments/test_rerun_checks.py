"""The checks by which experiments/reproduce/paper.py (--skip-trained) and experiments/reproduce/sb3_control.py
(without --retrain-sb3) decide that a run is finished and need not be trained again (etsac.run_directory.finished)."""

from __future__ import annotations

import importlib.util
from pathlib import Path

import torch
import yaml

from etsac import run_directory

EXPERIMENTS = Path(__file__).resolve().parents[2] / "experiments"


def _module(name: str):
    spec = importlib.util.spec_from_file_location(name.replace("/", "_"), EXPERIMENTS / f"{name}.py")
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


def _run_dir(tmp_path: Path, total_steps: int, step: int, finished: bool | None) -> Path:
    """A run directory whose latest.pt is at C = ``step`` (``finished`` None: written before the
    checkpoints recorded it)."""
    run_dir = tmp_path / "run"
    (run_dir / "checkpoints").mkdir(parents=True)
    (run_dir / "config.yaml").write_text(yaml.safe_dump({"total_steps": total_steps, "num_envs": 4}))
    workspace = {} if finished is None else {"finished": finished}
    checkpoint = {
        "format": "etsac-checkpoint-v1",
        "counters": {"step": step},
        "config": {"total_steps": total_steps},
        "workspace": workspace,
    }
    torch.save(checkpoint, run_dir / "checkpoints" / "latest.pt")
    return run_dir


def test_both_scripts_use_the_one_definition_of_a_finished_run():
    assert _module("reproduce/paper").finished is run_directory.finished
    assert _module("reproduce/sb3_control").files.finished is run_directory.finished


def test_a_run_is_finished_when_its_latest_checkpoint_says_so(tmp_path):
    finished = run_directory.finished
    assert finished(_run_dir(tmp_path / "done", total_steps=400, step=400, finished=True))
    assert finished(_run_dir(tmp_path / "budget", total_steps=400, step=240, finished=True))  # max_minutes spent
    assert not finished(_run_dir(tmp_path / "stopped", total_steps=400, step=200, finished=False))
    assert finished(_run_dir(tmp_path / "old", total_steps=400, step=400, finished=None))  # by its steps
    assert not finished(_run_dir(tmp_path / "old-stopped", total_steps=400, step=200, finished=None))
    assert not finished(tmp_path)  # no checkpoint
    assert run_directory.run_state(tmp_path / "stopped" / "run") == "still training or stopped at C = 200 of 400"


def test_an_sb3_run_counts_as_trained_only_with_its_record_and_model(tmp_path):
    sb3_done = _module("reproduce/sb3_control")._sb3_done
    assert not sb3_done(tmp_path)
    (tmp_path / "run.json").write_text("{}")
    assert not sb3_done(tmp_path)  # started, no model saved
    (tmp_path / "model.zip").write_bytes(b"")
    assert sb3_done(tmp_path)
