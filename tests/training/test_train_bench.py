"""A training run on ``task=bench``: it draws the families' layouts, its checkpoint carries them, and
``load_policy`` and ``etsac.evaluate`` rebuild the same scenario (per family and tier)."""

from __future__ import annotations

import json

from etsac.command_line import run_cli
from etsac.evaluate import main as evaluate
from etsac.policy import load_policy
from etsac.train import run_training

from .conftest import TINY


def test_a_bench_run_trains_and_evaluates_per_family(tmp_path, monkeypatch, capsys):
    monkeypatch.chdir(tmp_path)
    overrides = [*TINY, "scenario=dynamic2d", "task=bench", "total_steps=200", "agent.learning_starts=100"]
    result = run_training(overrides, run_dir="runs/bench")
    assert result.run_dir.is_dir()
    policy = load_policy(result.run_dir)
    assert policy.scenario.layout.families == ["bench"] and policy.scenario.obstacle_slots == 88
    out = tmp_path / "evaluation"
    assert run_cli(evaluate, [f"run={result.run_dir}", "episodes=6", f"out={out}"]) == 0
    summary = json.loads((out / "summary.json").read_text())
    cells = [r for r in summary["results"] if r["set"] == "family"]
    assert sum(r["metrics"]["episodes"] for r in cells) == 6
    assert "per family and tier" in capsys.readouterr().out
