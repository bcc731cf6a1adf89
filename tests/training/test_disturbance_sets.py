"""The named disturbance sets of conf/disturbance/ compose with every scenario and validate."""

from __future__ import annotations

from importlib import resources

import pytest

from etsac.sim import SCENARIOS, scenario_config

from .conftest import tiny_config

SETS = sorted(
    p.name[: -len(".yaml")]
    for p in resources.files("etsac.conf").joinpath("disturbance").iterdir()
    if p.name.endswith(".yaml")
)


def test_the_documented_sets_exist():
    assert {"none", "current", "delay", "weak_thruster", "sonar", "randomised", "harsh"} <= set(SETS)


@pytest.mark.parametrize("scenario", SCENARIOS)
@pytest.mark.parametrize("name", SETS)
def test_every_set_composes_with_every_scenario(scenario, name):
    cfg = tiny_config(f"scenario={scenario}", f"disturbance={name}")
    assert cfg.scenario.disturbance.active == (name != "none")
    cfg.scenario.validate()


def test_none_is_the_paper_simulator_and_fields_override_a_set():
    assert tiny_config("disturbance=none").scenario == tiny_config().scenario == scenario_config(tiny_config().scenario)
    cfg = tiny_config(
        "scenario=static2d",
        "disturbance=current",
        "scenario.disturbance.current.speed=[1.0,1.0]",
        "scenario.disturbance.current.velocity=[0.0,0.2]",
    )
    assert tuple(cfg.scenario.disturbance.current.speed) == (1.0, 1.0)
    assert list(cfg.scenario.disturbance.current.velocity) == [0.0, 0.2]


def test_a_bad_override_of_a_set_fails_at_start_up_naming_the_field():
    from etsac.training.config import ConfigError

    with pytest.raises(ConfigError, match="disturbance.actuator.weak_input"):
        tiny_config("disturbance=weak_thruster", "scenario.disturbance.actuator.weak_input=[0.5,1.5]")


def test_a_run_logs_the_conditions_of_its_evaluations(tmp_path):
    """TensorBoard holds the conditions the evaluations meet: a text and the HPARAMS entries."""
    from tensorboard.backend.event_processing.event_accumulator import EventAccumulator
    from tensorboard.plugins.hparams import plugin_data_pb2

    from etsac.training.single_run import SingleRun

    cfg = tiny_config(
        "scenario=static2d", "disturbance=sonar", "total_steps=200", "agent.learning_starts=100", "select_episodes=0"
    )
    SingleRun(cfg, tmp_path).train()
    events = EventAccumulator(str(tmp_path / "tb"), size_guidance={"tensors": 0}).Reload()
    text = events.Tensors("eval/conditions/text_summary")[0].tensor_proto.string_val[0].decode()
    assert "static2d, disturbance: " in text and "sensors.range_noise_std=[0.3, 0.3]" in text
    hparams = {}
    for _tag, content in events.PluginTagToContent("hparams").items():
        data = plugin_data_pb2.HParamsPluginData.FromString(content)
        if data.HasField("session_start_info"):
            hparams.update({k: v for k, v in data.session_start_info.hparams.items()})
    assert "sensors.range_noise_std=[0.3, 0.3]" in hparams["disturbance"].string_value
    assert hparams["disturbance/sensors.range_scale"].string_value == "[0.7, 1.0]"
