"""Smoke run of experiments/reproduce/robustness.py: it evaluates each policy over each axis on the paper's
simulator plus one magnitude, prints the success table, writes the CSVs and the panels."""

from __future__ import annotations

import csv
import subprocess
import sys
from pathlib import Path

import pytest

from .scripts import run_script

SCRIPT = Path(__file__).resolve().parents[2] / "experiments" / "reproduce" / "robustness.py"


@pytest.mark.slow  # by hand under experiments/ or a long case: the slow tier
def test_apf_over_two_axes_writes_tables_and_the_figure(tmp_path):
    out = tmp_path / "rob"
    done = subprocess.run(
        [
            sys.executable,
            str(SCRIPT),
            "--scenario",
            "static2d",
            "--apf",
            "--episodes",
            "3",
            "--axes",
            "delay",
            "effectiveness",
            "--out",
            str(out),
        ],
        capture_output=True,
        text=True,
        timeout=300,
    )
    assert done.returncode == 0, done.stderr
    assert "actuator delay (control periods)" in done.stdout and "| 3 |" in done.stdout
    for axis in ("delay", "effectiveness"):
        assert (out / axis / "APF" / "robustness.csv").is_file()
    assert (out / "robustness.png").stat().st_size > 10_000
    with open(out / "success.csv", newline="") as handle:
        rows = list(csv.DictReader(handle))
    assert [r["axis"] for r in rows] == ["delay"] * 4 + ["effectiveness"] * 4
    assert all(0.0 <= float(r["APF"]) <= 1.0 for r in rows)
    again = run_script(
        SCRIPT, "--scenario", "static2d", "--apf", "--episodes", "3", "--axes", "delay", "--out", str(out)
    )
    assert again.returncode == 0 and "$ " not in again.stdout  # nothing evaluated again


def test_a_policy_needs_an_existing_run(tmp_path):
    done = run_script(SCRIPT, "--scenario", "static2d", "--policy", f"x={tmp_path / 'no'}", "--out", str(tmp_path))
    assert done.returncode == 2 and "--policy must be LABEL=RUN_DIR with an existing run directory" in done.stderr
