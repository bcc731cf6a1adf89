"""Where an evaluation is written without ``out=``: a folder named by what was evaluated, never over another.

``evaluation_name`` names the folder (``latest-1000ep-seed0``); ``default_out`` places it under the
run directory, the checkpoint's folder or, for a baseline, ``outputs/evaluation/<policy>-<scenario>/``
(``OUTPUTS``: the one git-ignored folder of what has no run, never the current directory itself), and
picks the first free ``-2``, ``-3``, ... where an evaluation is already there; ``writable_folder``
refuses a folder where no file can be created before any work is done.
"""

from __future__ import annotations

import hashlib
import json
from pathlib import Path

from etsac import run_directory as files
from etsac.atomic import output_problem
from etsac.command_line import UsageError
from etsac.evaluation.sources import PolicySource

OUTPUTS = Path("outputs")  # below the current directory: where results with no run directory go (git-ignored)


def evaluation_name(
    source: PolicySource,
    which: str,
    episodes: int,
    seed: int,
    layouts_path: Path | None = None,
    nested: dict | None = None,
    grid: list | None = None,
    disturbance: str | None = None,
    safe_distance: float | None = None,
) -> str:
    """The folder name of an evaluation: what was evaluated, on how many episodes, seed, suite, overrides.

    ``latest-1000ep-seed0`` for a run's latest.pt on 1,000 random episodes; a layout suite adds
    ``-<suite file stem>``, ``disturbance=<set>`` ``-dist-<set>``, ``safe_distance=3`` ``-safe3``, scenario or
    APF overrides (``nested``: prefix -> overrides) a short digest of them (``-o1a2b3c4d``), a
    robustness grid (``robustness.GridAxis`` list) ``-grid-<last part of each field>-g<digest of
    its keys and values>`` (``-grid-rho_max-g1a2b3c4d``).
    """
    parts = []
    if source.kind == "sac":
        parts.append(which if source.run_dir is not None else Path(source.checkpoint).stem)
    parts += [f"{episodes}ep", f"seed{seed}"]
    if layouts_path is not None:
        parts.append(layouts_path.stem)
    if disturbance is not None:
        parts.append(f"dist-{disturbance}")
    if safe_distance is not None:
        parts.append(f"safe{safe_distance:g}")
    overrides = {k: v for k, v in (nested or {}).items() if v}
    if overrides:
        digest = hashlib.sha1(json.dumps(overrides, sort_keys=True, default=str).encode()).hexdigest()[:8]
        parts.append(f"o{digest}")
    if grid:
        digest = hashlib.sha1(json.dumps([[a.field, list(a.texts)] for a in grid]).encode()).hexdigest()[:8]
        parts += ["grid"] + [a.field.split(".")[-1] for a in grid] + [f"g{digest}"]
    return "-".join(parts)


def default_out(
    source: PolicySource,
    which: str,
    episodes: int,
    seed: int,
    layouts_path: Path | None = None,
    nested: dict | None = None,
    grid: list | None = None,
    disturbance: str | None = None,
    safe_distance: float | None = None,
) -> Path:
    """Where an evaluation goes without ``out=`` (arguments: ``evaluation_name``'s): never over an earlier one.

    Under ``<run dir>/evaluation/`` (``run=``), the checkpoint's folder + ``evaluation/``
    (``checkpoint=``) or ``outputs/evaluation/<policy>-<scenario>/`` (baselines), a folder named by
    ``evaluation_name``; if it already holds a summary.json or a robustness.csv, the first free
    ``-2``, ``-3``, ...
    """
    if source.run_dir is not None:
        base = source.run_dir / files.EVALUATION
    elif source.checkpoint is not None:
        base = source.checkpoint.resolve().parent / files.EVALUATION
    else:
        base = OUTPUTS / files.EVALUATION / f"{source.kind}-{source.scenario.name}"
    name = evaluation_name(source, which, episodes, seed, layouts_path, nested, grid, disturbance, safe_distance)
    target, n = base / name, 1
    while (target / "summary.json").exists() or (target / "robustness.csv").exists():
        n += 1
        target = base / f"{name}-{n}"
    return target


def writable_folder(out: Path, given: bool = True) -> Path:
    """``out`` if files can be written into it (checked before any episode runs); else ``UsageError`` with
    one sentence naming it (``given``: it came from ``out=``, else it is the default folder)."""
    problem = output_problem(out, folder=True)
    if problem is not None:
        fix = "give another out=<folder>" if given else "give out=<folder> where files can be written"
        raise UsageError(f"{'out=' if given else 'the evaluation folder '}{out} cannot be written: {problem}; {fix}.")
    return out
