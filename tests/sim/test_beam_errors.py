"""The sonar's errors per beam (``etsac.sim.sensing.beam_errors``): every draw a pure function of the
vehicle's stream, episode, step and beam index, at fixed columns; the readings they give."""

from __future__ import annotations

import torch

from etsac.sim import rng
from etsac.sim.disturbances.config import SensorConfig
from etsac.sim.sensing.beam_errors import BEAM_SALT, beam_errors, sensed_ranges
from etsac.sim.sensing.sensor_errors import SENSOR_SALT, magnitudes

ALL = SensorConfig(
    range_noise_std=(0.3, 0.3),
    bearing_noise_std=(0.05, 0.05),
    miss_probability=(0.1, 0.1),
    false_probability=(0.05, 0.05),
    range_scale=(0.6, 1.0),
)


def _errors(cfg, num_beams, episode=(0, 3, 1), step=(0, 7, 2), seeds=(5, 6, 7), dim=3):
    keys = rng.stream_keys(torch.tensor(seeds))
    size = magnitudes(cfg, rng.salted_keys(keys, SENSOR_SALT), torch.tensor(episode), torch.float64)
    return beam_errors(
        cfg,
        dim,
        rng.salted_keys(keys, BEAM_SALT),
        torch.tensor(episode),
        torch.tensor(step),
        size,
        num_beams,
        torch.float64,
    )


def test_a_beams_draws_do_not_depend_on_how_many_beams_there_are():
    few, many = _errors(ALL, 4), _errors(ALL, 9)
    for name in ("range", "alpha", "beta", "miss", "false", "false_range"):
        assert torch.equal(few[name], many[name][:, :4]), name


def test_a_draw_depends_on_the_vehicle_the_episode_and_the_step():
    base = _errors(ALL, 6)["range"]
    assert torch.equal(_errors(ALL, 6)["range"], base)  # a pure function
    for changed in ({"seeds": (5, 6, 8)}, {"episode": (0, 3, 2)}, {"step": (0, 7, 3)}):
        other = _errors(ALL, 6, **changed)["range"]
        assert torch.equal(other[:2], base[:2]) and not torch.equal(other[2], base[2]), changed
    assert len(set(base[0].tolist())) == 6  # each beam its own draw


def test_turning_one_error_on_leaves_the_others_draws_alone():
    range_only = _errors(SensorConfig(range_noise_std=(0.3, 0.3)), 5)
    assert set(range_only) == {"reach", "range"}
    torch.testing.assert_close(range_only["range"], _errors(ALL, 5)["range"], rtol=0, atol=0)
    two_d = _errors(ALL, 5, dim=2)
    assert "beta" not in two_d and torch.equal(two_d["alpha"], _errors(ALL, 5)["alpha"])


def test_sensed_ranges_by_hand():
    true = torch.tensor([[2.0, 5.0, float("inf"), 1.0]])
    error = {
        "reach": torch.tensor([[0.5]]),  # a detection range of 3.5 m
        "range": torch.tensor([[0.2, 0.0, 0.0, -1.5]]),
        "miss": torch.tensor([[False, False, False, False]]),
        "false": torch.tensor([[False, False, True, False]]),
        "false_range": torch.tensor([[0.9, 0.9, 0.4, 0.9]]),
    }
    got = sensed_ranges(true, error, 7.0)
    # 2.2 m seen; 5 m beyond the 3.5 m range: rho_max; nothing, a phantom at 0.4 * 3.5; a noise below 0: 0
    torch.testing.assert_close(got, torch.tensor([[2.2, 7.0, 1.4, 0.0]]))
    error["miss"] = torch.tensor([[True, False, False, False]])
    assert float(sensed_ranges(true, error, 7.0)[0, 0]) == 7.0  # a missed echo reads rho_max
