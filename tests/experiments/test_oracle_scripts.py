"""Smoke runs of the oracle's scripts in experiments/bench/ at tiny sizes, in-process: they start,
check their layouts and print their tables (the figures belong in docs/environment.md)."""

from __future__ import annotations

import importlib.util
import sys
from pathlib import Path

BENCH = Path(__file__).resolve().parents[2] / "experiments" / "bench"


def run(script: str, args: list[str], monkeypatch, capsys) -> str:
    spec = importlib.util.spec_from_file_location(script[:-3], BENCH / script)
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    monkeypatch.setattr(sys, "argv", [script, *args])
    module.main()
    return capsys.readouterr().out


def test_oracle_cost_prints_the_pass_rate_and_the_time(monkeypatch, capsys):
    out = run("oracle_cost.py", ["--scenario", "static2d", "--layouts", "3", "--num-static", "4"], monkeypatch, capsys)
    assert "static2d: 3 layouts, 3 passed (100.0%)" in out and "ms a layout" in out


def test_oracle_gaps_prints_a_row_per_width(monkeypatch, capsys):
    out = run("oracle_gaps.py", ["--widths", "3.0", "4.5", "--angles", "0"], monkeypatch, capsys)
    rows = [line.split() for line in out.splitlines()[2:]]
    assert rows == [["3.00", "no", "path"], ["4.50", "pass", "(b=0.5)"]]
