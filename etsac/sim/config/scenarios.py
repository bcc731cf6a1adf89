"""The named scenarios: ``conf/scenario/<name>.yaml`` (shipped as ``etsac.conf``) over the schema."""

from __future__ import annotations

from importlib import resources
from typing import Any

from omegaconf import OmegaConf

from etsac.configuration import one_sentence
from etsac.sim.config.scenario import ScenarioConfig

SCENARIOS = ("static2d", "static3d", "dynamic2d", "dynamic3d")


def scenario_config(scenario: str | ScenarioConfig | dict | Any, **overrides: Any) -> ScenarioConfig:
    """A validated ``ScenarioConfig`` from a scenario name, a config object, or a mapping.

    Args:
        scenario: one of ``SCENARIOS``, a ``ScenarioConfig``, or a dict / OmegaConf node with
            ``ScenarioConfig`` fields (unknown keys are an error).
        overrides: nested values merged on top, e.g. ``max_steps=100`` or
            ``layout={"num_static": 2}``.
    """
    schema = OmegaConf.structured(ScenarioConfig)
    if isinstance(scenario, str):
        if scenario not in SCENARIOS:
            raise ValueError(f"unknown scenario '{scenario}'; choose one of {', '.join(SCENARIOS)}.")
        text = resources.files("etsac.conf").joinpath("scenario", f"{scenario}.yaml").read_text()
        values = OmegaConf.create(text)
    elif isinstance(scenario, ScenarioConfig):
        values = OmegaConf.structured(scenario)
    else:
        values = OmegaConf.create(scenario) if isinstance(scenario, dict) else scenario
    try:
        merged = OmegaConf.merge(schema, values, OmegaConf.create(overrides))
    except Exception as err:  # OmegaConf's error spans lines; the message is one sentence naming the key
        raise ValueError(f"invalid scenario configuration: {one_sentence(err)}") from None
    cfg = OmegaConf.to_object(merged)
    return cfg.validate()
