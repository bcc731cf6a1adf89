"""Composition of conf/ against the typed schema: per-dimension values, presets, and errors."""

from __future__ import annotations

import pytest
from hydra.errors import HydraException
from omegaconf import OmegaConf

from etsac.sim import SCENARIOS
from etsac.training.config import ConfigError, config_from_dict, config_to_dict, train_config

from .conftest import compose_config, train_here

# Table 2 and Sec. 4: (B, b_s, H0, eval every, default total steps) per scenario.
PAPER = {
    "static2d": (50_000, 64, -0.5, 1_000, 150_000),
    "dynamic2d": (50_000, 64, -0.5, 1_000, 150_000),
    "static3d": (100_000, 128, -3.0, 3_000, 300_000),
    "dynamic3d": (100_000, 128, -3.0, 3_000, 300_000),
}


@pytest.mark.parametrize("scenario", SCENARIOS)
def test_each_scenario_composes_with_the_paper_values(scenario):
    cfg = train_config(compose_config([f"scenario={scenario}"]))
    capacity, batch, entropy, eval_every, total = PAPER[scenario]
    assert cfg.scenario.name == scenario
    assert cfg.agent.buffer_capacity == capacity
    assert cfg.agent.batch_size == batch
    assert cfg.agent.target_entropy == entropy
    assert cfg.eval_every == eval_every
    assert cfg.total_steps == total
    # preset=paper is the default: Algorithm 1 exactly.
    assert cfg.preset == "paper"
    assert cfg.num_envs == 1
    assert cfg.agent.learning_starts == 0  # |D| == B
    assert cfg.agent.updates_per_step == 1
    assert cfg.agent.bootstrap_on_truncation is False
    assert cfg.eval_episodes == 10 and cfg.max_minutes == 0  # no wall-clock budget: C_max ends the run
    # Table 2's shared values.
    assert cfg.agent.actor_hidden == [320, 320, 160]
    assert cfg.agent.critic_hidden == [320, 320, 160, 80]
    assert (cfg.agent.actor_lr, cfg.agent.critic_lr, cfg.agent.alpha_lr) == (3e-4, 3e-4, 3e-4)
    assert (cfg.agent.gamma, cfg.agent.tau) == (0.99, 0.005)


def test_explicit_override_beats_the_per_dimension_value():
    cfg = train_config(compose_config(["scenario=static3d", "agent.batch_size=32", "eval_every=500"]))
    assert cfg.agent.batch_size == 32
    assert cfg.eval_every == 500
    assert cfg.agent.buffer_capacity == 100_000  # still following the scenario


@pytest.mark.parametrize("scenario", ["static2d", "dynamic3d"])
def test_fast_preset(scenario):
    cfg = train_config(compose_config([f"scenario={scenario}", "preset=fast"]))
    assert cfg.preset == "fast"
    assert cfg.num_envs == 16
    assert cfg.agent.updates_per_step == 4
    assert cfg.agent.bootstrap_on_truncation is True
    assert 0 < cfg.agent.learning_starts < cfg.agent.buffer_capacity
    assert cfg.agent.learning_starts == (5_000 if "2d" in scenario else 10_000)
    # batch and buffer as Table 2 fixes them; the smaller networks and the extensions not in the paper
    assert cfg.agent.batch_size == PAPER[scenario][1]
    assert cfg.agent.buffer_capacity == PAPER[scenario][0]
    assert cfg.agent.actor_hidden == cfg.agent.critic_hidden == [256, 256]
    assert cfg.agent.actor_average == 0.0005
    assert cfg.scenario.sensing.sense_boundary and cfg.scenario.sensing.second_obstacle
    assert cfg.scenario.reward.progress_weight == 0.1
    assert cfg.scenario.state_dim == (23 if "2d" in scenario else 36)
    # its own run length: a wall-clock budget, C_max as a bound, an evaluation every 10,000 transitions
    assert (cfg.max_minutes, cfg.total_steps, cfg.eval_every) == (
        (15, 1_000_000, 10_000) if "2d" in scenario else (30, 3_000_000, 10_000)
    )


def test_paper_preset_keeps_the_paper_state_and_policy():
    cfg = train_config(compose_config(["scenario=dynamic3d"]))
    assert not cfg.scenario.sensing.sense_boundary and not cfg.scenario.sensing.second_obstacle
    assert cfg.agent.actor_average == 0.0 and cfg.scenario.state_dim == 26
    assert cfg.agent.actor_hidden == [320, 320, 160] and cfg.agent.critic_hidden == [320, 320, 160, 80]


@pytest.mark.parametrize("scenario", SCENARIOS)
def test_task_corridor_is_the_earlier_benchmark_and_paper_the_scenario_itself(scenario):
    plain = train_config(compose_config([f"scenario={scenario}"]))
    named = train_config(compose_config([f"scenario={scenario}", "task=paper"]))
    assert plain.task == named.task == "paper" and config_to_dict(plain) == config_to_dict(named)
    corridor = train_config(compose_config([f"scenario={scenario}", "task=corridor"]))
    assert corridor.task == "corridor"
    assert corridor.scenario.layout.placement.value == "corridor"
    assert corridor.scenario.integration.control_period == 0.2
    assert corridor.scenario.max_steps == (200 if "2d" in scenario else 250)
    # only those three fields (and the label) differ from the paper task
    a, b = config_to_dict(plain), config_to_dict(corridor)
    for d in (a, b):
        del d["task"], d["scenario"]["layout"]["placement"], d["scenario"]["integration"]["control_period"]
        del d["scenario"]["max_steps"]
    assert a == b
    # an explicit override still wins over the task's value
    mine = train_config(compose_config([f"scenario={scenario}", "task=corridor", "scenario.max_steps=77"]))
    assert mine.scenario.max_steps == 77


def test_config_round_trips_through_a_plain_dict():
    cfg = train_config(compose_config(["scenario=dynamic3d", "seed=3"]))
    plain = config_to_dict(cfg)
    assert plain["agent"]["activation"] == "relu"  # enums by their string value
    assert plain["scenario"]["sensing"]["event_flags"] == "memoryless"
    OmegaConf.create(plain)  # only plain values
    assert config_from_dict(plain) == cfg


@pytest.mark.parametrize(
    "overrides, field",
    [
        (["agent.gamma=1.5"], "gamma"),
        (["agent.batch_size=0"], "batch_size"),
        (["agent.learning_starts=60000"], "learning_starts"),
        (["num_envs=0"], "num_envs"),
        (["device=gpu"], "device"),
        (["agent.cuda_graph=true"], "agent.cuda_graph=true needs device=cuda"),
        (["agent.cuda_graph=true", "device=cuda", "agent.fused_adam=false"], "cuda_graph=true needs fused_adam"),
        (["scenario.max_steps=0"], "max_steps"),
        (["scenario.dim=4"], "scenario.dim"),
        (["+foo=1"], "foo"),
        (["+agent.batchsize=3"], "agent.batchsize"),
    ],
)
def test_range_and_unknown_key_errors_name_the_field(overrides, field):
    with pytest.raises(ConfigError) as info:
        train_config(compose_config(overrides))
    message = str(info.value)
    assert field in message
    assert "\n" not in message


@pytest.mark.parametrize(
    "overrides, field",
    [
        (["scenario=foo"], "scenario/foo"),
        (["agent.batch_size=abc"], "agent.batch_size"),
        (["agent.batchsize=3"], "agent.batchsize"),
        (["seed=abc"], "seed"),
    ],
)
def test_composition_errors_name_the_field(overrides, field):
    with pytest.raises(HydraException) as info:
        compose_config(overrides)
    assert field in str(info.value) + str(info.value.__cause__)


@pytest.mark.parametrize(
    "args, needle",
    [
        (["agent.batch_size=abc"], "agent.batch_size"),  # Hydra's composition error
        (["agent.gamma=1.5"], "gamma must be in (0, 1], got 1.5"),  # our range check
    ],
)
def test_command_line_errors_exit_non_zero_without_traceback(tmp_path, args, needle):
    done = train_here(args, tmp_path)
    assert done.returncode == 1
    assert needle in done.stderr
    assert "Traceback" not in done.stderr
    if args == ["agent.gamma=1.5"]:  # our own checks: exactly one line
        assert done.stderr.strip().splitlines() == ["etsac.train: agent: gamma must be in (0, 1], got 1.5."]


@pytest.mark.parametrize(
    "args, line",
    [
        (
            ["scenario=foo"],
            "etsac.train: In 'config': Could not find 'scenario/foo' "
            "(choose one of dynamic2d, dynamic3d, static2d, static3d)",
        ),
        (
            ["agent.batch_size=abc"],
            "etsac.train: agent.batch_size: Value 'abc' of type 'str' could not be converted to Integer",
        ),
        (
            ["agent.batchsize=3"],
            "etsac.train: agent.batchsize: Key 'batchsize' not in 'SACConfig' "
            "(misspelt? a new key needs a leading '+')",
        ),
        (
            ["scenario.sensing.sense_boundary=maybe"],
            "etsac.train: scenario.sensing.sense_boundary: Value 'maybe' is not a valid bool (type str)",
        ),
        (
            ["agent.actor_hidden=256"],
            "etsac.train: agent.actor_hidden: expected a list, got 256 (write a list, "
            "e.g. agent.actor_hidden=[256,256])",
        ),
    ],
)
def test_command_line_composition_errors_are_one_line(tmp_path, args, line):
    done = train_here(args, tmp_path)
    assert done.returncode == 1
    assert done.stderr.strip().splitlines() == [line]


def _run_float_fields():
    import dataclasses
    import typing

    from etsac.training.config import TrainConfig

    hints = typing.get_type_hints(TrainConfig)
    return [f.name for f in dataclasses.fields(TrainConfig) if hints[f.name] is float]


@pytest.mark.parametrize("value", ["nan", "inf", "-inf"])
@pytest.mark.parametrize(
    "field",
    _run_float_fields()
    + ["agent.actor_lr", "scenario.reward.zeta_ou", "scenario.disturbance.current.gauss_markov_time"],
)
def test_every_float_setting_refuses_nan_and_inf_naming_the_field(field, value):
    """The run's own float fields (found from the schema's type hints) and, through the same front,
    the scenario's and the agent's (their own walks are tests/sim/test_config_finite.py and
    tests/agent/test_agent_config.py)."""
    from etsac.training.config import ConfigError, train_config

    assert {"max_minutes", "progress_interval_s"} <= set(_run_float_fields())
    with pytest.raises(ConfigError, match=field.split(".")[-1] + ".*finite"):
        train_config(compose_config([f"{field}={value}"]))
