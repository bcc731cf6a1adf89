"""The beam readings in the environment (``sensing.beams``, ``AUVEnv.beams``, ``info["beams"]``): off by
default and costing nothing there, the state unchanged, the new episode's first reading after an
auto-reset, batched = one by one, a resumed environment, and the sonar's errors per beam."""

from __future__ import annotations

import math

import pytest
import torch

from etsac.sim import make_env
from etsac.sim.sensing.beam_errors import COLUMNS_PER_BEAM
from etsac.sim.sensing.beams import beam_basis, beam_ranges
from etsac.sim.sensing.geometry import Attitude
from etsac.sim.sensing.sensor_errors import CLIP

from .conftest import AREA, RHO_MAX, layout, obstacles_of

ON = {"beams": {"enabled": True}}


def _beam(env, alpha: float) -> int:
    """The index of the beam at body azimuth ``alpha`` (rad), of the elevation row nearest level."""
    angles = env.beam_sensor.alpha.tolist()
    return min(range(len(angles)), key=lambda k: abs(angles[k] - alpha))


def _hand_readings(env, i: int, eta) -> list[float]:
    """Error-free readings of vehicle i at pose ``eta`` (list) among its current obstacles, from the
    pure function with the env's beam angles, as floats."""
    dim = env.dim
    obstacles = obstacles_of(env, i)
    body = beam_basis(env.beam_sensor.alpha.double(), None if dim == 2 else env.beam_sensor.beta.double())[None]
    attitude = Attitude.of(
        torch.tensor([eta[3]], dtype=torch.float64) if dim == 3 else None, torch.tensor([eta[-1]], dtype=torch.float64)
    )
    got = beam_ranges(
        torch.tensor([eta[:dim]], dtype=torch.float64),
        attitude,
        body,
        torch.tensor([[c for c, _ in obstacles]], dtype=torch.float64).reshape(1, len(obstacles), dim),
        torch.tensor([[r for _, r in obstacles]], dtype=torch.float64).reshape(1, len(obstacles)),
        torch.ones(1, len(obstacles), dtype=torch.bool),
        RHO_MAX,
        (AREA,) * dim,
    )
    return got[0].tolist()


def test_off_by_default_nothing_is_computed_or_returned():
    env = make_env("static2d", 2, seed=0)
    env.reset()
    _, _, _, _, info = env.step(torch.zeros(2, 2))
    assert env.beam_sensor is None and env.beams is None
    assert "beams" not in info and "final_beams" not in info


def test_a_fan_reads_an_obstacle_ahead_and_the_wall_behind():
    # 3 m from the wall x = 0, an obstacle of radius 2 centred 6 m ahead
    env = make_env("static2d", 1, seed=0, dtype=torch.float64, sensing=ON)
    env.reset(layouts=[layout(2, [3.0, 25.0], 0.0, obstacles=[([9.0, 25.0], 2.0)])])
    ahead, astern = _beam(env, 0.0), _beam(env, -math.pi)
    assert env.beams.shape == (1, 32)
    assert float(env.beams[0, ahead]) == pytest.approx(4.0, abs=1e-12)
    assert float(env.beams[0, astern]) == pytest.approx(3.0, abs=1e-12)
    # without walls only the obstacle remains
    bare = make_env("static2d", 1, seed=0, dtype=torch.float64, sensing={"beams": {"enabled": True, "walls": False}})
    bare.reset(layouts=[layout(2, [3.0, 25.0], 0.0, obstacles=[([9.0, 25.0], 2.0)])])
    assert float(bare.beams[0, astern]) == RHO_MAX and float(bare.beams[0, ahead]) == pytest.approx(4.0)


@pytest.mark.parametrize("scenario", ["static2d", "dynamic3d"])
def test_the_beams_change_neither_the_state_nor_the_reward(scenario):
    plain = make_env(scenario, 3, seed=2, max_steps=6)
    beams = make_env(scenario, 3, seed=2, max_steps=6, sensing=ON)
    generator = torch.Generator().manual_seed(0)
    torch.testing.assert_close(plain.reset(), beams.reset(), rtol=0, atol=0)
    for _ in range(9):
        action = torch.rand(3, plain.action_dim, generator=generator) * 2 - 1
        a, b = plain.step(action), beams.step(action)
        for x, y in zip(a[:4], b[:4]):
            torch.testing.assert_close(x, y, rtol=0, atol=0)
        assert b[4]["beams"].shape == (3, beams.beam_sensor.num_beams)


def test_after_an_auto_reset_info_carries_the_new_episodes_first_reading():
    env = make_env("dynamic2d", 4, seed=3, dtype=torch.float64, max_steps=2, sensing=ON)
    env.reset()
    zero = torch.zeros(4, 2, dtype=torch.float64)
    env.step(zero)
    _, _, _, truncated, info = env.step(zero)
    assert bool(truncated.all())
    # the returned reading is the new episode's first: that of a twin reset twice (episode 1)
    twin = make_env("dynamic2d", 4, seed=3, dtype=torch.float64, max_steps=2, sensing=ON)
    twin.reset()
    twin.reset()
    torch.testing.assert_close(info["beams"], twin.beams, rtol=0, atol=0)
    assert info["beams"] is env.beams
    for i in range(4):
        assert info["beams"][i].tolist() == pytest.approx(_hand_readings(env, i, env.eta[i].tolist()), abs=1e-9)
    assert not torch.equal(info["final_beams"], info["beams"])  # the finished episodes' last readings


def test_final_beams_are_the_finished_episodes_reading():
    lays = [layout(2, [10.0, 25.0], 0.0, obstacles=[([14.0, 25.0], 1.0)]), layout(2, [30.0, 10.0], 1.0)]
    env = make_env("static2d", 2, seed=1, dtype=torch.float64, max_steps=1, sensing=ON)
    env.reset(layouts=lays)
    expected = [_hand_readings(env, i, env.eta[i].tolist()) for i in range(2)]  # at rest: the start
    _, _, _, truncated, info = env.step(torch.zeros(2, 2, dtype=torch.float64))
    assert bool(truncated.all())
    for i in range(2):
        assert info["final_beams"][i].tolist() == pytest.approx(expected[i], abs=1e-12)
        assert info["beams"][i].tolist() == pytest.approx(_hand_readings(env, i, env.eta[i].tolist()), abs=1e-12)


def test_enable_beams_on_a_running_environment_reads_at_once():
    env = make_env("static3d", 2, seed=4, dtype=torch.float64)
    env.reset()
    env.step(torch.full((2, 3), 0.5, dtype=torch.float64))
    env.enable_beams()
    assert env.beams.shape == (2, 49)
    for i in range(2):
        assert env.beams[i].tolist() == pytest.approx(_hand_readings(env, i, env.eta[i].tolist()), abs=1e-9)


def test_an_explicit_reset_does_not_write_into_readings_already_returned():
    env = make_env("static2d", 2, seed=0, sensing=ON)
    env.reset()
    held = env.beams
    copy = held.clone()
    env.reset(layouts=[layout(2, [3.0, 25.0], 0.0, obstacles=[([9.0, 25.0], 2.0)])], env_ids=[0])
    assert torch.equal(held, copy) and not torch.equal(env.beams[0], copy[0])


SONAR = {
    "range_noise_std": [0.3, 0.3],
    "bearing_noise_std": [0.05, 0.05],
    "miss_probability": [0.05, 0.05],
    "false_probability": [0.02, 0.02],
    "range_scale": [0.7, 1.0],
    "position_noise_std": [0.3, 0.3],
    "heading_noise_std": [0.03, 0.03],
}


def _actions(steps: int, n: int, action_dim: int) -> list[torch.Tensor]:
    generator = torch.Generator().manual_seed(7)
    return [torch.rand(n, action_dim, generator=generator) * 2 - 1 for _ in range(steps)]


def _run(scenario, seed, actions, rows=slice(None)):
    """The readings (steps + 1, n, K) of ``actions`` [(N, A)] (their ``rows``), auto-resets included."""
    n = actions[0][rows].shape[0]
    env = make_env(scenario, n, seed=seed, max_steps=5, sensing=ON, disturbance={"sensors": SONAR})
    env.reset()
    readings = [env.beams.clone()]
    for action in actions:
        readings.append(env.step(action[rows])[4]["beams"].clone())
    return torch.stack(readings)


@pytest.mark.parametrize("scenario", ["dynamic2d", "static3d"])
def test_sensed_beams_are_deterministic_per_seed_and_batched_equals_one_by_one(scenario):
    actions = _actions(8, 3, 2 if scenario.endswith("2d") else 3)
    first = _run(scenario, 11, actions)
    torch.testing.assert_close(_run(scenario, 11, actions), first, rtol=0, atol=0)
    assert not torch.equal(_run(scenario, 12, actions)[:, 0], first[:, 0])
    assert bool((first < RHO_MAX).any())  # something is seen
    # vehicle i of the batch is vehicle 0 of an environment of its own seed, given its actions
    for i in range(3):
        torch.testing.assert_close(
            _run(scenario, 11 + i, actions, slice(i, i + 1))[:, 0], first[:, i], rtol=0, atol=1e-5
        )


def test_range_noise_per_beam_has_its_standard_deviation_and_clip():
    # at rest before an obstacle: every beam that hits it reads the truth plus its own noise
    env = make_env(
        "static2d",
        64,
        seed=3,
        dtype=torch.float64,
        sensing=ON,
        disturbance={"sensors": {"range_noise_std": [0.2, 0.2]}},
    )
    env.reset(layouts=[layout(2, [20.0, 25.0], 0.0, obstacles=[([24.0, 25.0], 2.0)])])
    truth = torch.tensor(_hand_readings(env, 0, env.eta[0].tolist()), dtype=torch.float64)
    hits = truth < 3.0  # the beams on the obstacle, well inside the range
    errors = [env.beams[:, hits] - truth[hits]]
    for _ in range(5):
        errors.append(env.step(torch.zeros(64, 2, dtype=torch.float64))[4]["beams"][:, hits] - truth[hits])
    errors = torch.cat(errors).flatten()
    assert errors.numel() >= 64 * 6 * 3
    assert float(errors.abs().max()) <= CLIP * 0.2 + 1e-9
    assert float(errors.std()) == pytest.approx(0.2, rel=0.1)
    assert abs(float(errors.mean())) < 0.02
    # each beam draws its own noise: neighbouring beams on the obstacle differ
    assert float((env.beams[:, hits][:, 0] - env.beams[:, hits][:, 1]).abs().max()) > 0


def test_every_miss_reads_rho_max_and_phantoms_lie_within_the_detection_range():
    lay = [layout(2, [20.0, 25.0], 0.0, obstacles=[([24.0, 25.0], 2.0)])]
    missing = make_env("static2d", 2, seed=0, sensing=ON, disturbance={"sensors": {"miss_probability": [1.0, 1.0]}})
    missing.reset(layouts=lay)
    assert bool((missing.beams == RHO_MAX).all())
    ghosts = make_env(
        "static2d",
        50,
        seed=0,
        sensing={"beams": {"enabled": True, "walls": False}},
        disturbance={"sensors": {"false_probability": [1.0, 1.0], "range_scale": [0.5, 0.5]}},
    )
    ghosts.reset(layouts=[layout(2, [20.0, 25.0], 0.0)])  # nothing within range: every beam a phantom
    assert bool((ghosts.beams <= 0.5 * RHO_MAX).all()) and float(ghosts.beams.std()) > 0.5


def test_a_shorter_detection_range_reads_rho_max_beyond_it():
    env = make_env("static2d", 1, seed=0, sensing=ON, disturbance={"sensors": {"range_scale": [0.5, 0.5]}})
    env.reset(layouts=[layout(2, [20.0, 25.0], 0.0, obstacles=[([26.0, 25.0], 1.0), ([20.0, 28.0], 1.0)])])
    assert float(env.beams[0, _beam(env, 0.0)]) == RHO_MAX  # 5 m > 3.5 m: not seen
    assert float(env.beams[0, _beam(env, math.pi / 2)]) == pytest.approx(2.0, abs=1e-5)


def test_the_beams_have_streams_of_their_own():
    """Turning the beams on changes no other draw; a beam's draws sit at fixed columns."""
    plain = make_env("dynamic2d", 3, seed=5, max_steps=6, disturbance={"sensors": SONAR})
    beams = make_env("dynamic2d", 3, seed=5, max_steps=6, sensing=ON, disturbance={"sensors": SONAR})
    torch.testing.assert_close(plain.reset(), beams.reset(), rtol=0, atol=0)
    for _ in range(8):
        action = torch.full((3, 2), 0.3)
        torch.testing.assert_close(plain.step(action)[0], beams.step(action)[0], rtol=0, atol=0)
    assert COLUMNS_PER_BEAM == 8


def test_a_resumed_environment_reads_the_same_beams():
    env = make_env("dynamic2d", 3, seed=8, max_steps=7, sensing=ON, disturbance={"sensors": SONAR})
    env.reset()
    for _ in range(4):
        env.step(torch.full((3, 2), 0.4))
    saved = env.state_dict()
    twin = make_env("dynamic2d", 3, seed=8, max_steps=7, sensing=ON, disturbance={"sensors": SONAR})
    twin.load_state_dict(saved)
    torch.testing.assert_close(twin.beams, env.beams, rtol=0, atol=0)
    for _ in range(5):
        a, b = env.step(torch.full((3, 2), -0.2)), twin.step(torch.full((3, 2), -0.2))
        torch.testing.assert_close(a[4]["beams"], b[4]["beams"], rtol=0, atol=0)


@pytest.mark.slow
@pytest.mark.parametrize("scenario", ["dynamic2d", "static3d"])
def test_compiled_step_reads_the_eager_beams(scenario):
    torch._dynamo.reset()
    eager = make_env(scenario, 4, seed=1, max_steps=6, sensing=ON, disturbance={"sensors": SONAR})
    compiled = make_env(scenario, 4, seed=1, max_steps=6, sensing=ON, disturbance={"sensors": SONAR}, compile=True)
    eager.reset()
    compiled.reset()
    for _ in range(8):
        action = torch.full((4, eager.action_dim), 0.5)
        a, b = eager.step(action), compiled.step(action)
        torch.testing.assert_close(a[4]["beams"], b[4]["beams"], rtol=1e-4, atol=1e-4)
