"""The provenance written at the top of an evaluation's summary.json and robustness.json.

One builder for both: what was evaluated (policy, scenario, conditions, checkpoint), on which
episodes (seed, the evaluation seed offset, the counts), how intervals are read, and the source's
own details (APF gains, a checkpoint's counters).
"""

from __future__ import annotations

from importlib import metadata

from etsac.evaluation.rollout import EVAL_SEED_OFFSET
from etsac.evaluation.sources import PolicySource

CONFIDENCE = 0.95  # of every interval an evaluation writes


def etsac_version() -> str:
    """The installed etsac's version (``etsac.__version__``: the package root imports the layers above this one)."""
    try:
        return metadata.version("etsac")
    except metadata.PackageNotFoundError:  # a source tree on sys.path, not installed
        return "unknown"


def evaluation_metadata(
    source: PolicySource,
    command: str,
    seed: int,
    counts: dict,
    safe_distance: float | None = None,
    arguments: dict | None = None,
    intervals: dict | None = None,
) -> dict:
    """The metadata dict of one evaluation of ``source`` (its scenario is the one evaluated).

    Args:
        command: the command line that made it (``python -m etsac.evaluate ...``).
        seed: the evaluation seed (episode j: simulator seed ``EVAL_SEED_OFFSET + seed + j``).
        counts: how many episodes, e.g. ``{"random_episodes": 1000, "layouts": None, ...}``.
        safe_distance: rho_s (m) judging unsafe steps on the clearances; ``None``: the scenario's E_r.
        arguments: the command's arguments as given (a grid records them), placed after ``command``.
        intervals: how the intervals are computed (a grid: ``rate_interval``, ``mean_interval``).
    """
    scenario = source.scenario
    return {
        "etsac_version": etsac_version(),
        "command": command,
        **({"arguments": arguments} if arguments is not None else {}),
        "policy": source.label,
        "policy_kind": source.kind,
        "scenario": scenario.name,
        "dim": scenario.dim,
        "disturbance": scenario.disturbance.changed(),
        "checkpoint": str(source.checkpoint) if source.checkpoint else None,
        "seed": seed,
        "eval_seed_offset": EVAL_SEED_OFFSET,
        **counts,
        "confidence": CONFIDENCE,
        "safe_distance": safe_distance,  # None: unsafe steps are the scenario's E_r
        **(intervals or {}),
        "deterministic_policy": source.kind == "sac",
        **(source.details or {}),
    }
