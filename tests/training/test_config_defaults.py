"""Each default in one place: conf/'s YAML holds every value of the learner and of the reward, the
dataclasses read their Python defaults from it, and ``--cfg job`` shows them."""

from __future__ import annotations

import dataclasses
import sys
from importlib import resources

import pytest
from omegaconf import OmegaConf

import etsac.train
from etsac.agent import SACConfig
from etsac.configuration import compose
from etsac.sim import SCENARIOS
from etsac.sim.config.scenario import ObstacleTerm, ProgressCredit, ProgressDistance, RewardConfig
from etsac.training.config import train_config

# Table 2 of the paper: the weights of Eq. (27)-(30) and the terminal rewards of Eq. (31).
PAPER_REWARD = dict(
    zeta_os=0.02, zeta_ou=0.01, zeta_b=0.01, zeta_e=0.01, r_running=0.001, r_timeout=-1.0, r_failure=-1.0, r_success=1.0
)
# The reward's settings beyond the paper, at the values that keep Eq. (27)-(32) exact.
BEYOND_THE_PAPER = dict(
    progress_weight=0.0,
    progress_distance=ProgressDistance.straight,
    progress_credit=ProgressCredit.change,
    obstacle_term=ObstacleTerm.paper,
    zeta_clearance=0.1,
)
PATH_RESOLUTION = {2: 1.0, 3: 2.0}  # m, the free-path field's cells (unused at progress_weight 0)
# Table 2's per-dimension values of the learner: B, b_s, H0 in 3D (the 2D ones are SACConfig()'s).
PAPER_3D_AGENT = dict(buffer_capacity=100_000, batch_size=128, target_entropy=-3.0)


def yaml_file(path: str):
    return OmegaConf.create(resources.files("etsac.conf").joinpath(path).read_text())


def field_names(config_class) -> list[str]:
    return [f.name for f in dataclasses.fields(config_class)]


def test_every_learner_and_reward_field_is_written_in_the_yaml():
    assert list(yaml_file("agent/sac.yaml")) == field_names(SACConfig)
    for scenario in SCENARIOS:
        assert list(yaml_file(f"scenario/{scenario}.yaml").reward) == field_names(RewardConfig), scenario


@pytest.mark.parametrize("scenario", SCENARIOS)
def test_the_composed_config_carries_the_paper_reward_and_the_python_defaults(scenario):
    cfg = train_config(compose("config", [f"scenario={scenario}"]))
    resolution = PATH_RESOLUTION[cfg.scenario.dim]
    assert dataclasses.asdict(cfg.scenario.reward) == {
        **PAPER_REWARD,
        **BEYOND_THE_PAPER,
        "path_resolution": resolution,
    }
    # the Python defaults (the 2D ones) cannot drift from the files
    assert cfg.scenario.reward == dataclasses.replace(RewardConfig(), path_resolution=resolution)
    expected_agent = SACConfig() if cfg.scenario.dim == 2 else dataclasses.replace(SACConfig(), **PAPER_3D_AGENT)
    assert cfg.agent == expected_agent


def test_cfg_job_shows_every_learner_and_reward_value(monkeypatch, capsys):
    monkeypatch.setattr(sys, "argv", ["etsac.train", "--cfg", "job", "scenario=dynamic2d"])
    etsac.train.main()
    shown = OmegaConf.to_container(OmegaConf.create(capsys.readouterr().out), resolve=False)
    assert shown["scenario"]["reward"] == {
        **PAPER_REWARD,
        **BEYOND_THE_PAPER,
        "obstacle_term": "paper",
        "progress_distance": "straight",
        "progress_credit": "change",
        "path_resolution": 1.0,
    }
    assert list(shown["agent"]) == field_names(SACConfig)
    assert shown["agent"]["actor_lr"] == 3e-4 and shown["agent"]["actor_average"] == 0.0


def test_a_default_written_in_the_class_as_well_or_missing_from_the_file_is_refused():
    from etsac.configuration import yaml_defaults

    class Twice:
        zeta_os: float = 0.02

    with pytest.raises(TypeError, match=r"written in the class too: \['zeta_os'\]"):
        yaml_defaults("scenario/static2d.yaml", section="reward")(Twice)

    class Missing:
        zeta_os: float
        zeta_new: float

    with pytest.raises(TypeError, match=r"missing in the file: \['zeta_new'\]"):
        yaml_defaults("scenario/static2d.yaml", section="reward")(Missing)


def test_the_scenario_values_of_static2d_are_written_once_and_are_the_python_defaults():
    from etsac.sim.config.beams import BeamConfig
    from etsac.sim.config.scenario import LayoutConfig, ScenarioConfig

    composed = train_config(compose("config", ["scenario=static2d"])).scenario
    assert (composed.name, composed.dim, composed.max_steps) == ("static2d", 2, 100)
    defaults = ScenarioConfig()
    assert (defaults.name, defaults.dim, defaults.max_steps) == (composed.name, composed.dim, composed.max_steps)
    counts = (defaults.layout.num_static, defaults.layout.num_moving)
    assert counts == (composed.layout.num_static, composed.layout.num_moving) == (LayoutConfig().num_static, 0)
    assert defaults.sensing.beams == composed.sensing.beams == BeamConfig()
    static3d = train_config(compose("config", ["scenario=static3d"])).scenario
    assert (static3d.max_steps, static3d.layout.num_static, static3d.sensing.beams.count) == (125, 8, 7)


def test_a_partial_class_takes_what_the_file_sets_and_keeps_its_own_other_defaults():
    from etsac.configuration import yaml_defaults

    @dataclasses.dataclass
    @yaml_defaults("scenario/static2d.yaml", section="layout", partial=True)
    class Counts:
        num_static: int
        num_moving: int
        placement_note: str = "uniform"

    assert Counts() == Counts(6, 0, "uniform")

    class Twice:
        num_static: int = 6
        num_moving: int

    with pytest.raises(TypeError, match=r"written in the class too: \['num_static'\]"):
        yaml_defaults("scenario/static2d.yaml", section="layout", partial=True)(Twice)

    class Unknown:
        num_static: int

    with pytest.raises(TypeError, match=r"not fields: \['num_moving'\]"):
        yaml_defaults("scenario/static2d.yaml", section="layout", partial=True)(Unknown)
