"""Smoke run of experiments/bench/beam_cost.py with tiny sizes: it times the step with the beams off
and on side by side and prints one row per scenario and size with their ratio."""

from __future__ import annotations

from pathlib import Path

from .scripts import run_script

SCRIPT = Path(__file__).resolve().parents[2] / "experiments" / "bench" / "beam_cost.py"


def test_beam_cost_prints_off_on_and_their_ratio():
    args = ["--scenarios", "static2d", "--sizes", "1", "4", "--steps", "2", "--repeats", "1"]
    result = run_script(SCRIPT, *args)
    assert result.returncode == 0, result.stderr
    rows = [line.split() for line in result.stdout.splitlines() if line.startswith("static2d")]
    assert [row[3] for row in rows] == ["1", "4"] and all(row[2] == "32" for row in rows)
    for row in rows:
        off, on, ratio = map(float, row[4:7])
        assert off > 0 and on > 0 and abs(ratio - on / off) <= 0.005 + 0.01 * ratio
