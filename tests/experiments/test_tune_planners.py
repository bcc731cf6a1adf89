"""A smoke run of experiments/tune/planners.py at a tiny size, in-process: trial 0 is the shipped
gains, the best trial is written with the before / after rates."""

from __future__ import annotations

import importlib.util
import json
import sys
from pathlib import Path

import pytest
import yaml

SCRIPT = Path(__file__).resolve().parents[2] / "experiments" / "tune" / "planners.py"


@pytest.mark.slow  # the families' random layouts are oracle-checked as they are drawn: ~5-15 s
def test_the_tuning_starts_from_the_shipped_gains_and_writes_the_best(tmp_path, monkeypatch, capsys):
    spec = importlib.util.spec_from_file_location("planners", SCRIPT)
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    out = tmp_path / "bug.json"
    argv = ["planners.py", "--planner", "bug", "--trials", "2", "--episodes", "2", "--max-steps", "15"]
    monkeypatch.setattr(sys, "argv", [*argv, "--out", str(out)])
    module.main()
    printed = capsys.readouterr().out
    assert "trial   0" in printed and "trial   1" in printed and f"wrote {out}" in printed
    result = json.loads(out.read_text())
    shipped = yaml.safe_load((SCRIPT.parents[2] / "conf" / "baseline" / "bug.yaml").read_text())
    assert result["shipped"]["values"] == {k: shipped[k] for k in module.SPACES["bug"]}
    assert result["counts"] == {"bench": 2, "paper": 1} and len(result["trials"]) == 2
    assert result["best"]["success"] == max(t["success"] for t in result["trials"])
