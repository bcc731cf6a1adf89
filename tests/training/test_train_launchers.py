"""The joblib launcher (the optional `sweep` extra) runs a two-job sweep in parallel."""

from __future__ import annotations

import subprocess
import sys

import pytest


@pytest.mark.slow
def test_joblib_sweep_runs_both_jobs(tmp_path):
    pytest.importorskip("hydra_plugins.hydra_joblib_launcher")
    done = subprocess.run(
        [
            sys.executable,
            "-m",
            "etsac.train",
            "-m",
            "hydra/launcher=joblib",
            "hydra.launcher.n_jobs=2",
            "scenario=static2d,dynamic2d",
            "agent.buffer_capacity=256",
            "total_steps=200",
            "agent.learning_starts=100",
            "eval_every=100",
            "scenario.max_steps=50",
            "progress=false",
            f"hydra.sweep.dir={tmp_path}",
        ],
        capture_output=True,
        text=True,
        timeout=300,
        cwd=tmp_path,
    )
    assert done.returncode == 0, done.stderr[-2000:]
    for job in ("0", "1"):
        assert (tmp_path / job / "eval.csv").is_file()
        assert (tmp_path / job / "checkpoints" / "latest.pt").is_file()
