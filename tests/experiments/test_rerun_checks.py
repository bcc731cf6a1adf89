"""The checks by which experiments/reproduce/paper.py (--skip-trained) and experiments/reproduce/sb3_control.py
(without --retrain-sb3) decide that a run is finished and need not be trained again."""

from __future__ import annotations

import importlib.util
from pathlib import Path

import yaml

EXPERIMENTS = Path(__file__).resolve().parents[2] / "experiments"


def _module(name: str):
    spec = importlib.util.spec_from_file_location(name.replace("/", "_"), EXPERIMENTS / f"{name}.py")
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


def _run_dir(tmp_path: Path, total_steps: int, last_step: int, last_env_steps: int) -> Path:
    run_dir = tmp_path / "run"
    run_dir.mkdir(parents=True)
    (run_dir / "config.yaml").write_text(yaml.safe_dump({"total_steps": total_steps, "num_envs": 4}))
    (run_dir / "eval.csv").write_text(f"step,env_steps,return_mean\n0,0,-3.0\n{last_step},{last_env_steps},-1.0\n")
    return run_dir


def test_a_run_is_finished_when_its_last_evaluation_is_at_total_steps_in_vehicle_steps(tmp_path):
    finished = _module("reproduce/paper").finished
    assert finished(_run_dir(tmp_path / "done", total_steps=400, last_step=400, last_env_steps=100))
    assert not finished(_run_dir(tmp_path / "stopped", total_steps=400, last_step=200, last_env_steps=50))
    assert not finished(tmp_path)  # no eval.csv, no config.yaml


def test_an_sb3_run_counts_as_trained_only_with_its_record_and_model(tmp_path):
    sb3_done = _module("reproduce/sb3_control")._sb3_done
    assert not sb3_done(tmp_path)
    (tmp_path / "run.json").write_text("{}")
    assert not sb3_done(tmp_path)  # started, no model saved
    (tmp_path / "model.zip").write_bytes(b"")
    assert sb3_done(tmp_path)
