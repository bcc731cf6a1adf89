"""Fixtures shared by every test folder: run_dir, a run directory with checkpoints and an eval.csv."""

from __future__ import annotations

from pathlib import Path

import pytest

from tests.run_files import write_checkpoint, write_eval_csv


@pytest.fixture(scope="session")
def run_dir(tmp_path_factory) -> Path:
    """A run directory: checkpoints/best.pt and latest.pt (static2d) and an eval.csv."""
    root = tmp_path_factory.mktemp("run_static2d")
    write_checkpoint(root / "checkpoints" / "best.pt", "static2d", seed=1)
    write_checkpoint(root / "checkpoints" / "latest.pt", "static2d", seed=2)
    write_eval_csv(
        root / "eval.csv",
        [0, 1000, 2000, 3000, 4000],
        [-2.3, -2.1, -1.0, -0.4, -0.05],
        learning_from=2000,
        success=[0.0, 0.0, 0.3, 0.7, 0.9],
    )
    return root
