"""experiments/diagnose/task.py: a tiny run of two rows whose outcome shares add up, whose CSV has
every column, and whose random-policy success count in B follows from its own columns."""

from __future__ import annotations

import csv
import subprocess
import sys
from pathlib import Path

import pytest

SCRIPT = Path(__file__).resolve().parents[2] / "experiments" / "diagnose" / "task.py"


@pytest.mark.slow  # by hand under experiments/ or a long case: the slow tier
def test_two_rows_add_up(tmp_path):
    out = tmp_path / "diag.csv"
    done = subprocess.run(
        [
            sys.executable,
            str(SCRIPT),
            "--rows",
            "corridor-0.2s",
            "s3-uniform-0.5s-125",
            "--episodes",
            "20",
            "--net-seeds",
            "2",
            "--out",
            str(out),
        ],
        capture_output=True,
        text=True,
        timeout=300,
    )
    assert done.returncode == 0, done.stderr
    assert done.stdout.count("\n| ") >= 2 and "corridor-0.2s" in done.stdout
    rows = list(csv.DictReader(out.open(newline="")))
    assert [r["row"] for r in rows] == ["corridor-0.2s", "s3-uniform-0.5s-125"]
    for r in rows:
        shares = sum(float(r[f"random_{k}"]) for k in ("success", "collision", "out_of_area", "timeout"))
        assert shares == pytest.approx(1.0)
        buffer = 50_000 if r["scenario"].endswith("2d") else 100_000
        expected = buffer / float(r["random_length"]) * float(r["random_success"])
        assert float(r["successes_in_B"]) == pytest.approx(expected, rel=1e-6)
        assert float(r["untrained_return"]) < 0 and 0 <= float(r["pursuit_success"]) <= 1
