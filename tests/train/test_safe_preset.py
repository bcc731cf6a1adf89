"""``preset=safe``: the paper's procedure with the departures that met both 2D goals on static2d (not the paper's)."""

from __future__ import annotations

import csv

import pytest

from etsac.sim import SCENARIOS
from etsac.training.checkpoint import read_checkpoint
from etsac.training.config import ConfigError, config_to_dict, train_config

from .conftest import TINY, compose_config, only_run_dir, run_train

# What the preset adds to preset=paper, as the overrides the measured runs were trained with.
SAFE_OVERRIDES = [
    "scenario.sensing.second_obstacle=true",
    "scenario.sensing.obstacle_memory=true",
    "scenario.reward.zeta_ou=0.3",
    "scenario.reward.zeta_os=0.0",
    "scenario.layout.target_clearance=4",
]


@pytest.mark.parametrize("scenario", SCENARIOS)
def test_safe_preset_is_the_paper_preset_with_the_measured_overrides(scenario):
    safe = config_to_dict(train_config(compose_config([f"scenario={scenario}", "preset=safe"])))
    spelled = config_to_dict(train_config(compose_config([f"scenario={scenario}", *SAFE_OVERRIDES])))
    assert (safe.pop("preset"), spelled.pop("preset")) == ("safe", "paper")
    assert safe == spelled


def test_safe_preset_keeps_algorithm_1_and_differs_from_paper_only_where_it_says():
    paper = config_to_dict(train_config(compose_config(["scenario=dynamic2d"])))
    safe = config_to_dict(train_config(compose_config(["scenario=dynamic2d", "preset=safe"])))
    assert (safe["num_envs"], safe["agent"]["learning_starts"], safe["agent"]["updates_per_step"]) == (1, 0, 1)
    assert safe["agent"]["bootstrap_on_truncation"] is False and safe["agent"] == paper["agent"]
    changed = {(group, key) for group in ("sensing", "reward", "layout")
               for key in paper["scenario"][group] if paper["scenario"][group][key] != safe["scenario"][group][key]}
    assert changed == {("sensing", "second_obstacle"), ("sensing", "obstacle_memory"), ("reward", "zeta_os"),
                       ("reward", "zeta_ou"), ("layout", "target_clearance")}  # fmt: skip
    assert paper["scenario"]["layout"]["target_clearance"] == 1.0 and safe["scenario"]["layout"]["target_clearance"] == 4.0


def test_an_override_beats_the_safe_preset():
    cfg = train_config(compose_config(["scenario=static2d", "preset=safe", "scenario.layout.target_clearance=1"]))
    assert cfg.scenario.layout.target_clearance == 1.0 and cfg.scenario.sensing.obstacle_memory


def test_safe_preset_refuses_a_noisy_sonar_with_a_message_naming_the_fields():
    with pytest.raises(ConfigError, match="sensing.obstacle_memory cannot be combined with disturbance.sensors"):
        train_config(compose_config(["scenario=static2d", "preset=safe", "disturbance=sonar"]))


@pytest.mark.parametrize("scenario", ["dynamic2d", "static3d"])
def test_train_command_runs_with_the_safe_preset(scenario, tmp_path):
    done = run_train(TINY + [f"scenario={scenario}", "preset=safe"], tmp_path)
    assert done.returncode == 0, done.stderr
    run_dir = only_run_dir(tmp_path)
    config = read_checkpoint(run_dir / "checkpoints" / "latest.pt")["config"]
    assert config["preset"] == "safe" and config["scenario"]["sensing"]["obstacle_memory"] is True
    with open(run_dir / "eval.csv", newline="") as handle:
        assert [int(row["step"]) for row in csv.DictReader(handle)] == [0, 100, 200, 300]
