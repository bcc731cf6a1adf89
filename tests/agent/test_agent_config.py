"""SACConfig: the paper's defaults (Table 2) and clear errors for bad values."""

import dataclasses
import math
import re
import typing

import pytest

from etsac.agent import Activation, SACConfig


def test_defaults_are_the_paper_2d_values():
    cfg = SACConfig().validate()
    assert cfg.actor_hidden == [320, 320, 160] and cfg.critic_hidden == [320, 320, 160, 80]
    assert (cfg.actor_lr, cfg.critic_lr, cfg.alpha_lr) == (3e-4, 3e-4, 3e-4)
    assert (cfg.gamma, cfg.tau, cfg.batch_size, cfg.buffer_capacity) == (0.99, 0.005, 64, 50_000)
    assert cfg.target_entropy == -0.5 and cfg.activation is Activation.relu
    assert cfg.bootstrap_on_truncation is False
    assert (cfg.learning_starts, cfg.updates_per_step, cfg.actor_average, cfg.cuda_graph) == (0, 1, 0.0, False)


def test_defaults_read_from_the_yaml_are_typed_and_never_shared_between_configs():
    """SACConfig() takes conf/agent/sac.yaml's values (etsac.configuration.yaml_defaults): floats
    as floats, the activation as its enum, and a fresh list for every config."""
    first, second = SACConfig(), SACConfig()
    first.actor_hidden.append(8)
    first.critic_hidden[0] = 1
    assert second.actor_hidden == [320, 320, 160] and second.critic_hidden == [320, 320, 160, 80]
    assert type(second.log_std_max) is float and type(second.batch_size) is int
    assert SACConfig(actor_lr=1e-3).actor_lr == 1e-3  # a keyword still wins over the file


@pytest.mark.parametrize(
    "field, value",
    [
        ("activation", "gelu"),
        ("target_entropy", float("nan")),
        ("log_std_max", float("inf")),
        ("gamma", 1.5),
        ("tau", 0.0),
        ("init_alpha", -1.0),
        ("actor_hidden", []),
        ("log_std_min", 5.0),
        ("batch_size", 0),
        ("buffer_capacity", 10),
        ("learning_starts", -1),
        ("updates_per_step", 0),
    ],
)
def test_bad_values_are_rejected_naming_the_field(field, value):
    with pytest.raises(ValueError, match=field):
        SACConfig(**{field: value}).validate()


def test_activation_may_be_given_by_its_string_value():
    assert SACConfig(activation="elu").validate().activation == "elu"


FLOAT_FIELDS = [f.name for f in dataclasses.fields(SACConfig) if typing.get_type_hints(SACConfig)[f.name] is float]


def test_the_float_fields_are_found():
    assert {"actor_lr", "gamma", "tau", "target_entropy", "log_std_min", "actor_average"} <= set(FLOAT_FIELDS)


@pytest.mark.parametrize("bad", [math.nan, math.inf, -math.inf], ids=["nan", "inf", "-inf"])
@pytest.mark.parametrize("name", FLOAT_FIELDS)
def test_every_float_field_refuses_nan_and_inf_naming_it(name, bad):
    with pytest.raises(ValueError, match=re.escape(f"agent: {name} must be a finite number, got {bad}.")):
        SACConfig(**{name: bad}).validate()


@pytest.mark.parametrize("bad", [math.nan, math.inf])
def test_a_non_finite_value_in_an_int_field_is_refused_too(bad):
    with pytest.raises(ValueError, match=re.escape(f"agent: batch_size must be a finite number, got {bad}.")):
        SACConfig(batch_size=bad).validate()
