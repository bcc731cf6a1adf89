"""A planner's gains: the YAML file shipped in conf/baseline/<name>.yaml over its dataclass schema.

``load_gains(schema, name, overrides)`` reads ``conf/baseline/<name>.yaml`` (the tuned values,
docs/evaluation.md), puts ``overrides`` over it and returns ``schema(...).validate()``. A key the
schema lacks, or a value of the wrong type, is a ``ValueError`` of one sentence naming it.
"""

from __future__ import annotations

import dataclasses
from importlib import resources
from typing import Any

import yaml


def gains_file_text(name: str) -> str:
    """The text of ``conf/baseline/<name>.yaml`` as shipped with the package."""
    return resources.files("etsac.conf").joinpath("baseline", f"{name}.yaml").read_text()


def _typed(schema, field: dataclasses.Field, value: Any, where: str) -> Any:
    kind = field.type if isinstance(field.type, str) else field.type.__name__
    if kind == "bool":
        if not isinstance(value, bool):
            raise ValueError(f"{where}.{field.name} must be true or false, got {value!r}.")
        return value
    if kind == "int":
        if isinstance(value, bool) or not (isinstance(value, int) or (isinstance(value, float) and value.is_integer())):
            raise ValueError(f"{where}.{field.name} must be an integer, got {value!r}.")
        return int(value)
    if kind == "float":
        if isinstance(value, bool) or not isinstance(value, (int, float)):
            raise ValueError(f"{where}.{field.name} must be a number, got {value!r}.")
        return float(value)
    if kind == "str":
        return str(value)
    raise TypeError(f"{schema.__name__}.{field.name}: unsupported field type {kind}.")


def make_gains(schema, values: dict, where: str):
    """``schema(**values).validate()``, each value checked against its field's type first."""
    by_name = {f.name: f for f in dataclasses.fields(schema)}
    unknown = sorted(set(values) - set(by_name))
    if unknown:
        raise ValueError(f"{where}: unknown gain(s) {unknown}; known: {', '.join(sorted(by_name))}.")
    return schema(**{k: _typed(schema, by_name[k], v, where) for k, v in values.items()}).validate()


def load_gains(schema, name: str, overrides: dict | None = None):
    """The gains of ``conf/baseline/<name>.yaml`` with ``overrides`` (field -> value) over them."""
    values = yaml.safe_load(gains_file_text(name)) or {}
    if not isinstance(values, dict):
        raise ValueError(f"conf/baseline/{name}.yaml must map gain names to values.")
    return make_gains(schema, {**values, **(overrides or {})}, name)
