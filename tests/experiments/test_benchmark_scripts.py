"""Smoke runs of the benchmark's scripts: env_steps.py / env_ops.py on the families' layouts, and
experiments/benchmark/ (the families' table, their pictures, the step limits against the oracle)."""

from __future__ import annotations

from pathlib import Path

import pytest

from .scripts import run_script

ROOT = Path(__file__).resolve().parents[2]


def run(script: str, *args: str) -> str:
    """``python <script> <args>`` run in this process (tests/experiments/scripts.py): its stdout."""
    result = run_script(ROOT / script, *args)
    assert result.returncode == 0, result.stderr
    return result.stdout


@pytest.mark.slow  # the default tier under 5 min on a slower host
def test_env_steps_and_env_ops_on_a_3d_wall():
    out = run(
        "experiments/bench/env_steps.py", "--scenarios", "static3d", "--sizes", "2", "--steps", "2", "--repeats", "1",
        "--families", "wall_hole", "--tier", "hard",
    )  # fmt: skip
    assert "obstacle slots K: {'static3d': 81}" in out
    assert any(line.startswith("static3d") for line in out.splitlines())
    ops = run(
        "experiments/bench/env_ops.py", "--scenarios", "static3d", "--disturbances", "none", "--num-envs", "4",
        "--steps", "2", "--families", "wall_hole", "--tier", "hard",
    )  # fmt: skip
    assert "calls/step" in ops and "observe" in ops


def test_the_family_table_has_a_row_per_family():
    from etsac.sim.layouts.families.registry import FAMILIES

    out = run("experiments/benchmark/family_table.py")
    assert all(f"| `{name}` |" in out for name in FAMILIES)


def test_family_pictures_and_step_limits(tmp_path):
    out = run("experiments/benchmark/family_pictures.py", "--out", str(tmp_path), "--family", "v_pocket")
    assert (tmp_path / "v_pocket.png").stat().st_size > 1000 and "v_pocket.png" in out
    limits = run("experiments/benchmark/step_limits.py", "--count", "1", "--family", "head_on")
    row = [line for line in limits.splitlines() if line.startswith("| `head_on`")]
    assert len(row) == 1 and len(row[0].split("|")) == 8
