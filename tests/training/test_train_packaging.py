"""The wheel ships every config file: conf/**/*.yaml must be inside it as etsac/conf/**."""

from __future__ import annotations

import shutil
import subprocess
import sys
import zipfile
from pathlib import Path

import pytest

REPO = Path(__file__).resolve().parents[2]


@pytest.mark.slow
def test_wheel_contains_every_config_file(tmp_path):
    # Build from a copy, so that setuptools' build/ and egg-info stay out of the checkout.
    source = tmp_path / "src"
    shutil.copytree(
        REPO,
        source,
        ignore=shutil.ignore_patterns(
            ".git", "build", "dist", "*.egg-info", "__pycache__", "outputs", "multirun", ".pytest_cache", ".hypothesis"
        ),
    )
    build = subprocess.run(
        [sys.executable, "-m", "pip", "wheel", str(source), "--no-deps", "--no-build-isolation", "-w", str(tmp_path)],
        capture_output=True,
        text=True,
        timeout=300,
        cwd=tmp_path,
    )
    assert build.returncode == 0, build.stdout + build.stderr
    wheels = list(tmp_path.glob("etsac-*.whl"))
    assert len(wheels) == 1
    names = set(zipfile.ZipFile(wheels[0]).namelist())
    configs = sorted(p.relative_to(REPO / "conf") for p in (REPO / "conf").rglob("*.yaml"))
    assert {"agent/sac.yaml", "preset/paper.yaml", "preset/fast.yaml", "preset/safe.yaml", "config.yaml"} <= {
        str(p) for p in configs
    }
    missing = [str(p) for p in configs if f"etsac/conf/{p.as_posix()}" not in names]
    assert not missing, f"not in the wheel: {missing}"
    assert "etsac/conf/__init__.py" in names and "etsac/train.py" in names
    splits = sorted(p.name for p in (REPO / "etsac/sim/layouts/bench").glob("*.yaml"))
    assert len(splits) == 48, "the benchmark's frozen splits: 16 families x 3 tiers"
    missing = [name for name in splits if f"etsac/sim/layouts/bench/{name}" not in names]
    assert not missing, f"splits not in the wheel: {missing}"
    assert "etsac/sim/layouts/families/registry.py" in names
