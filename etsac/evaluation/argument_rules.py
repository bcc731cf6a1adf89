"""One rule for each kind of value, the same in ``etsac.evaluate``, ``etsac.plot`` and the Python functions.

- a seed is a non-negative integer (as ``etsac.train``'s ``seed=`` and ``make_env``'s ``seed``);
- a count (episodes, a batch, markers, frames) is an integer of at least its least value;
- ``threads`` is at least 1 and at most the cores this process may run on;
- a distance (``safe_distance``) is a finite number of at least 0 m;
- an APF gain is a finite number (``etsac.evaluation.sources.apf_gains`` names it ``apf.<gain>``).

Each check raises ``UsageError`` (a ``ValueError``) with one sentence naming the value.
"""

from __future__ import annotations

import math
import os
from numbers import Integral, Real

from etsac.command_line import UsageError


def check_seed(seed, name: str = "seed") -> int:
    """``seed`` if it is a non-negative integer."""
    if isinstance(seed, bool) or not isinstance(seed, Integral) or seed < 0:
        raise UsageError(f"{name} must be a non-negative integer, got {seed!r}.")
    return int(seed)


def check_count(count, name: str, least: int = 1) -> int:
    """``count`` if it is an integer of at least ``least``."""
    if isinstance(count, bool) or not isinstance(count, Integral) or count < least:
        raise UsageError(f"{name} must be an integer of at least {least}, got {count!r}.")
    return int(count)


def usable_cores() -> int:
    """The cores this process may run on (its CPU affinity where the OS tells it)."""
    try:
        return len(os.sched_getaffinity(0))
    except (AttributeError, OSError):
        return os.cpu_count() or 1


def check_threads(threads) -> int:
    """``threads`` if it is between 1 and the usable cores."""
    check_count(threads, "threads")
    cores = usable_cores()
    if threads > cores:
        raise UsageError(
            f"threads={threads} is more than the {cores} core{'s' if cores != 1 else ''} this process may run on; "
            f"give at most threads={cores}."
        )
    return int(threads)


def check_distance(value, name: str) -> float | None:
    """``value`` (m) if it is ``None`` or a finite number of at least 0."""
    if value is not None and not (isinstance(value, Real) and math.isfinite(value) and value >= 0):
        raise UsageError(f"{name} must be a distance of at least 0 m, got {value}.")
    return value


def check_evaluation_arguments(values: dict) -> None:
    """The values of ``etsac.evaluate`` shared by one evaluation, a grid and a sweep (a dict of its options)."""
    if values["which"] not in ("best", "latest"):
        raise UsageError(f"which must be best or latest, got '{values['which']}'.")
    check_seed(values["seed"])
    check_threads(values["threads"])
    for name in ("batch", "episodes_per_layout"):
        if values[name] < 1:
            raise UsageError(f"{name} must be at least 1, got {values[name]}.")
    check_distance(values.get("safe_distance"), "safe_distance")
