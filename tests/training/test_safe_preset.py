"""``preset=safe``: the paper's procedure with the departures that met both 2D goals (not the paper's)."""

from __future__ import annotations

import csv

import pytest

from etsac.checkpoint import read_checkpoint
from etsac.sim import SCENARIOS
from etsac.training.config import ConfigError, by_motion, config_to_dict, train_config

from .conftest import TINY, compose_config, only_run_dir, train_here

# What the preset adds to preset=paper, as the overrides the measured runs were trained with:
# five on every scenario (the static2d runs), two more where obstacles move (the dynamic2d runs).
SAFE_OVERRIDES = [
    "scenario.sensing.second_obstacle=true",
    "scenario.sensing.obstacle_memory=true",
    "scenario.reward.zeta_ou=0.3",
    "scenario.reward.zeta_os=0.0",
    "scenario.layout.target_clearance=4",
]
MOVING_OVERRIDES = ["scenario.sensing.obstacle_velocity=true", "scenario.reward.zeta_ou=0.6"]


def spelled_out(scenario: str) -> list[str]:
    moving = train_config(compose_config([f"scenario={scenario}"])).scenario.layout.num_moving > 0
    return [f"scenario={scenario}", *SAFE_OVERRIDES, *(MOVING_OVERRIDES if moving else [])]


@pytest.mark.parametrize("scenario", SCENARIOS)
def test_safe_preset_is_the_paper_preset_with_the_measured_overrides(scenario):
    safe = config_to_dict(train_config(compose_config([f"scenario={scenario}", "preset=safe"])))
    spelled = config_to_dict(train_config(compose_config(spelled_out(scenario))))
    assert (safe.pop("preset"), spelled.pop("preset")) == ("safe", "paper")
    assert safe == spelled


@pytest.mark.parametrize(
    ("scenario", "velocity", "zeta_ou"),
    [("static2d", False, 0.3), ("static3d", False, 0.3), ("dynamic2d", True, 0.6), ("dynamic3d", True, 0.6)],
)
def test_safe_preset_adds_velocity_and_a_higher_unsafe_cost_only_where_obstacles_move(scenario, velocity, zeta_ou):
    cfg = train_config(compose_config([f"scenario={scenario}", "preset=safe"]))
    assert cfg.scenario.sensing.obstacle_velocity is velocity and cfg.scenario.reward.zeta_ou == zeta_ou


def test_safe_preset_follows_the_moving_obstacle_count_not_the_scenario_name():
    still = train_config(compose_config(["scenario=dynamic2d", "preset=safe", "scenario.layout.num_moving=0"]))
    moving = train_config(compose_config(["scenario=static2d", "preset=safe", "scenario.layout.num_moving=1"]))
    assert (still.scenario.sensing.obstacle_velocity, still.scenario.reward.zeta_ou) == (False, 0.3)
    assert (moving.scenario.sensing.obstacle_velocity, moving.scenario.reward.zeta_ou) == (True, 0.6)


@pytest.mark.parametrize(
    ("scenario", "moving"), [("static2d", set()), ("dynamic2d", {("sensing", "obstacle_velocity")})]
)
def test_safe_preset_keeps_algorithm_1_and_differs_from_paper_only_where_it_says(scenario, moving):
    paper = config_to_dict(train_config(compose_config([f"scenario={scenario}"])))
    safe = config_to_dict(train_config(compose_config([f"scenario={scenario}", "preset=safe"])))
    assert (safe["num_envs"], safe["agent"]["learning_starts"], safe["agent"]["updates_per_step"]) == (1, 0, 1)
    assert safe["agent"]["bootstrap_on_truncation"] is False and safe["agent"] == paper["agent"]
    changed = {
        (group, key)
        for group in ("sensing", "reward", "layout")
        for key in paper["scenario"][group]
        if paper["scenario"][group][key] != safe["scenario"][group][key]
    }
    assert (
        changed
        == {
            ("sensing", "second_obstacle"),
            ("sensing", "obstacle_memory"),
            ("reward", "zeta_os"),
            ("reward", "zeta_ou"),
            ("layout", "target_clearance"),
        }
        | moving
    )
    assert (
        paper["scenario"]["layout"]["target_clearance"] == 1.0 and safe["scenario"]["layout"]["target_clearance"] == 4.0
    )


def test_by_motion_picks_by_the_moving_obstacle_count_and_refuses_a_non_count():
    assert [by_motion(n, "still", "moving") for n in (0, 1, 2)] == ["still", "moving", "moving"]
    for bad in (-1, 1.5, True, "2"):
        with pytest.raises(ConfigError, match="scenario.layout.num_moving must be a whole number >= 0"):
            by_motion(bad, "still", "moving")


def test_an_override_beats_the_safe_preset():
    cfg = train_config(compose_config(["scenario=static2d", "preset=safe", "scenario.layout.target_clearance=1"]))
    assert cfg.scenario.layout.target_clearance == 1.0 and cfg.scenario.sensing.obstacle_memory
    cfg = train_config(
        compose_config(
            [
                "scenario=dynamic2d",
                "preset=safe",
                "scenario.reward.zeta_ou=0.3",
                "scenario.sensing.obstacle_velocity=false",
            ]
        )
    )
    assert (cfg.scenario.reward.zeta_ou, cfg.scenario.sensing.obstacle_velocity) == (0.3, False)


def test_safe_preset_refuses_a_noisy_sonar_with_a_message_naming_the_fields():
    with pytest.raises(ConfigError, match="sensing.obstacle_memory cannot be combined with disturbance.sensors"):
        train_config(compose_config(["scenario=static2d", "preset=safe", "disturbance=sonar"]))


@pytest.mark.parametrize("scenario", ["dynamic2d", pytest.param("static3d", marks=pytest.mark.slow)])
def test_train_command_runs_with_the_safe_preset(scenario, tmp_path):
    done = train_here(
        TINY + [f"scenario={scenario}", "preset=safe", "total_steps=200", "agent.learning_starts=100"], tmp_path
    )
    assert done.returncode == 0, done.stderr
    run_dir = only_run_dir(tmp_path)
    config = read_checkpoint(run_dir / "checkpoints" / "latest.pt")["config"]
    assert config["preset"] == "safe" and config["scenario"]["sensing"]["obstacle_memory"] is True
    with open(run_dir / "eval.csv", newline="") as handle:
        assert [int(row["step"]) for row in csv.DictReader(handle)] == [0, 100, 200]
