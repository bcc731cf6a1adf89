"""Named layout suites shipped with etsac, one YAML file per scenario (format: etsac.sim.layouts.layout)."""

from __future__ import annotations

from importlib import resources
from pathlib import Path

SUITES = ("static2d", "static3d", "dynamic2d", "dynamic3d")


def suite_path(scenario: str) -> Path:
    """Path of the shipped layout suite of ``scenario``."""
    if scenario not in SUITES:
        raise ValueError(f"no layout suite named '{scenario}'; choose one of {', '.join(SUITES)}.")
    return Path(str(resources.files(__name__).joinpath(f"{scenario}.yaml")))
