"""One check shared by every config's ``validate()``: no float setting is NaN or infinite.

The range checks of each config compare values (``x > 0``, ``low <= high``), and a comparison
with NaN is false while inf passes every lower bound, so a NaN or an inf slipped through them and
turned into NaN states or rewards at the first step. ``non_finite`` walks a dataclass instead of
listing fields by hand, so that a field added later is covered without a new line.
"""

from __future__ import annotations

import dataclasses
import math
from collections.abc import Iterator


def float_fields(config, prefix: str = "") -> Iterator[tuple[str, float]]:
    """Every float setting of a dataclass instance, nested dataclasses included, as (dotted name, value).

    A float field gives ``("section.name", value)``; a list or tuple field gives one entry per
    float element, ``("section.name[i]", value)``. Other values (ints, bools, strings, enums) are
    skipped; an int field that holds a float (``max_steps=float("inf")`` built in Python) is a float.
    """
    for f in dataclasses.fields(config):
        value, name = getattr(config, f.name), prefix + f.name
        if dataclasses.is_dataclass(value) and not isinstance(value, type):
            yield from float_fields(value, name + ".")
        elif isinstance(value, float):
            yield name, value
        elif isinstance(value, (list, tuple)):
            yield from ((f"{name}[{i}]", v) for i, v in enumerate(value) if isinstance(v, float))


def non_finite(config, prefix: str = "") -> tuple[str, float] | None:
    """The first float setting of ``config`` that is NaN or +-inf, as (``prefix`` + dotted name,
    value), or ``None``. No setting of etsac's configs gives inf a meaning (no "unlimited" value):
    every one is refused."""
    for name, value in float_fields(config):
        if not math.isfinite(value):
            return prefix + name, value
    return None
