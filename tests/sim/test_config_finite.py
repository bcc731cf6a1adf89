"""Every float setting of ScenarioConfig (vehicle, integration, area, sensing, reward, layout and the
whole disturbance config, each list element included) refuses NaN, +inf and -inf with a ValueError
that names the field.

The fields are found from the dataclasses' declared types, not from ``etsac.finite``'s walk, so a
float field that the walk missed would fail here.
"""

from __future__ import annotations

import copy
import dataclasses
import math
import re
import typing

import pytest

from etsac.sim import make_env, scenario_config
from etsac.sim.config.scenario import ScenarioConfig

BAD = (math.nan, math.inf, -math.inf)


def _base() -> ScenarioConfig:
    """static2d with every list of floats non-empty, so that their elements are walked too."""
    return scenario_config(
        "static2d",
        disturbance={
            "current": {"velocity": [0.1, 0.2]},
            "force": {"amplitude": [1.0, 1.0, 1.0], "noise_std": [0.1, 0.1, 0.1]},
            "actuator": {"effectiveness": [1.0, 0.9]},
        },
        sensing={"trace": [0.9, 0.99]},
    )


def declared_float_paths(config, prefix: str = "") -> list[tuple[str, ...]]:
    """(dotted field, element index or nothing) of every field declared float, Tuple[float, ...] or List[float]."""
    paths = []
    hints = typing.get_type_hints(type(config))
    for f in dataclasses.fields(config):
        hint, value, name = hints[f.name], getattr(config, f.name), prefix + f.name
        origin, args = typing.get_origin(hint), typing.get_args(hint)
        if dataclasses.is_dataclass(hint):
            paths += declared_float_paths(value, name + ".")
        elif hint is float:
            paths.append((name,))
        elif origin in (list, tuple) and float in args:
            assert len(value) > 0, f"{name} is empty in the base config: give it elements to walk"
            paths += [(name, i) for i in range(len(value))]
    return paths


def _set(config, path: tuple, value: float) -> None:
    *sections, last = path[0].split(".")
    owner = config
    for section in sections:
        owner = getattr(owner, section)
    if len(path) == 1:
        setattr(owner, last, value)
    else:
        old = getattr(owner, last)
        new = list(old)
        new[path[1]] = value
        setattr(owner, last, type(old)(new) if isinstance(old, tuple) else new)


BASE = _base()
PATHS = declared_float_paths(BASE)


def test_the_walk_reaches_every_part():
    sections = {path[0].split(".")[0] for path in PATHS} | {".".join(path[0].split(".")[:2]) for path in PATHS}
    for part in (
        "target_radius",
        "vehicle",
        "integration",
        "area",
        "sensing",
        "reward",
        "layout",
        "disturbance.current",
        "disturbance.force",
        "disturbance.actuator",
        "disturbance.sensors",
        "disturbance.obstacles",
    ):
        assert part in sections, part
    assert len(PATHS) > 90


@pytest.mark.parametrize("bad", BAD, ids=["nan", "inf", "-inf"])
@pytest.mark.parametrize("path", PATHS, ids=lambda p: p[0] + (f"[{p[1]}]" if len(p) > 1 else ""))
def test_a_non_finite_float_is_refused_naming_the_field(path, bad):
    cfg = copy.deepcopy(BASE)
    _set(cfg, path, bad)
    name = path[0] + (f"[{path[1]}]" if len(path) > 1 else "")
    with pytest.raises(ValueError, match=re.escape(f"{name} must be a finite number, got {bad}.")):
        cfg.validate()


@pytest.mark.parametrize("bad", BAD, ids=["nan", "inf", "-inf"])
@pytest.mark.parametrize(
    "override",
    [
        {"current": {"velocity": [None, 0.0]}},
        {"current": {"speed": [0.0, None]}},
        {"current": {"direction": [0.0, None]}},
        {"current": {"speed": [0.5, 0.5], "gauss_markov_time": None}},
        {"sensors": {"range_noise_std": [0.0, None]}},
        {"actuator": {"lag_time": [0.0, None]}},
        {"force": {"noise_std": [0.1, 0.1, 0.1], "noise_time": None}},
    ],
)
def test_make_env_refuses_a_non_finite_disturbance(override, bad):
    def fill(tree):
        if isinstance(tree, dict):
            return {k: fill(v) for k, v in tree.items()}
        if isinstance(tree, list):
            return [bad if v is None else v for v in tree]
        return bad if tree is None else tree

    with pytest.raises(ValueError, match=r"disturbance\.[a-z_]+\.[a-z_]+(\[\d\])? must be a finite number"):
        make_env("static2d", 2, disturbance=fill(override))


def test_vehicle_params_refuse_a_non_finite_value_when_built():
    with pytest.raises(ValueError, match=re.escape("VehicleParams.f_u[1] must be a finite number, got inf.")):
        scenario_config("static2d", vehicle={"f_u": [0.31, math.inf, 0.08]})
