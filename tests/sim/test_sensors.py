"""Imperfect sonar and navigation (``disturbance.sensors``): only the state changes, the reward and
the terminal rules keep the truth; the error statistics match their settings over many vehicles;
the first state of every episode (an auto-reset's too) is sensed; batched equals one by one; a
resumed environment continues exactly; bad values fail naming the field."""

from __future__ import annotations

import math

import pytest
import torch

from etsac.sim import make_env, scenario_config
from etsac.sim.disturbances.config import SensorConfig
from etsac.sim.sensing.sensor_errors import CLIP, magnitudes
from etsac.sim.sensing.state_vector import state_bounds

from .conftest import AREA, RHO_C, RHO_MAX, layout
from .test_batching import _rollout, _stack, assert_batch_equals_singles

# The standard deviation of a standard normal clipped to +-CLIP (3): sqrt(1 - 2 c phi(c) / (2 Phi(c) - 1)).
_PHI = math.exp(-(CLIP**2) / 2) / math.sqrt(2 * math.pi)
CLIPPED_STD = math.sqrt(1 - 2 * CLIP * _PHI / math.erf(CLIP / math.sqrt(2)))

ALL_ON = {
    "range_noise_std": [0.3, 0.3],
    "bearing_noise_std": [0.05, 0.1],
    "miss_probability": [0.1, 0.1],
    "false_probability": [0.05, 0.05],
    "range_scale": [0.6, 1.0],
    "position_noise_std": [0.5, 0.5],
    "heading_noise_std": [0.05, 0.05],
}


def _sensed_env(dim, n, errors, start=None, obstacles=(), **overrides):
    """n vehicles reset to one explicit layout (at rest), with the sensor errors ``errors``."""
    start = start or ([10.0, 25.0] if dim == 2 else [10.0, 25.0, 25.0])
    env = make_env(
        "static2d" if dim == 2 else "static3d",
        n,
        seed=5,
        dtype=torch.float64,
        disturbance={"sensors": errors},
        **overrides,
    )
    env.reset(layouts=[layout(dim, start, obstacles=obstacles)])
    return env


def _held_states(env, steps):
    """The states of ``steps`` steps of zero action (a vehicle at rest stays put): (steps + 1) * N rows."""
    rows = [env.state.clone()]
    zero = torch.zeros(env.num_envs, env.action_dim, dtype=env.dtype)
    for _ in range(steps):
        state, *_ = env.step(zero)
        rows.append(state.clone())
    assert float(env.nu.abs().max()) == 0.0
    return torch.cat(rows)


def _column(env, states, name):
    return states[:, env.state_names.index(name)]


@pytest.mark.parametrize("scenario", ["static2d", "dynamic3d"])
def test_sensor_errors_change_the_state_and_nothing_else(scenario):
    """The same actions with and without every error: the same motion, rewards, outcomes, flags of
    ``info`` (the truth) and layouts; the states differ."""
    extended = {"sense_boundary": True, "second_obstacle": True, "obstacle_velocity": True}
    actions = 2 * torch.rand(60, 12, 3 if "3d" in scenario else 2, generator=torch.Generator().manual_seed(2)) - 1
    runs = []
    for errors in ({}, ALL_ON):
        env = make_env(scenario, 12, seed=9, max_steps=25, sensing=extended, disturbance={"sensors": errors})
        env.reset()
        record = {}
        for a in actions:
            state, reward, _, _, info = env.step(a)
            for key, value in (
                ("state", state),
                ("reward", reward),
                ("outcome", info["outcome"]),
                ("E_d", info["E_d"]),
                ("E_r", info["E_r"]),
                ("clearance", info["clearance"]),
                ("eta", env.eta),
                ("center", env.scene.obstacle_center),
                *(("r_" + k, v) for k, v in info["reward_components"].items() if v is not None),
            ):
                record.setdefault(key, []).append(value.clone())
        runs.append({k: torch.stack(v) for k, v in record.items()})
    truth, sensed = runs
    assert truth.keys() == sensed.keys() and {"r_r_o", "r_r_b", "r_r_e", "r_r_f"} <= set(truth)
    for key in set(truth) - {"state"}:
        assert torch.equal(truth[key], sensed[key]), key
    assert not torch.equal(truth["state"], sensed["state"])


@pytest.mark.parametrize("dim", [2, 3])
def test_range_noise_has_the_set_standard_deviation(dim):
    env = _sensed_env(
        dim, 2000, {"range_noise_std": [0.3, 0.3]}, obstacles=[([15.0, 25.0] + [25.0] * (dim - 2), 2.0)]
    )  # surface distance 3 m
    states = _held_states(env, 9)
    measured = _column(env, states, "rho_o") * (RHO_MAX - RHO_C) + RHO_C  # Eq. (17), (20) inverted
    error = measured - 3.0
    assert abs(float(error.mean())) < 4 * 0.3 / math.sqrt(error.numel())
    assert float(error.std()) == pytest.approx(0.3 * CLIPPED_STD, rel=0.03)
    assert float(error.abs().max()) <= CLIP * 0.3 + 1e-9
    assert bool((_column(env, states, "E_d") == 1).all())  # 3 m + at most 0.9 m is within rho_max


@pytest.mark.parametrize("dim", [2, 3])
def test_bearing_noise_has_the_set_standard_deviation(dim):
    env = _sensed_env(
        dim, 2000, {"bearing_noise_std": [0.1, 0.1]}, obstacles=[([15.0, 25.0] + [25.0] * (dim - 2), 2.0)]
    )  # straight ahead
    states = _held_states(env, 9)
    alpha = torch.atan2(_column(env, states, "sin_alpha_o"), _column(env, states, "cos_alpha_o"))
    assert float(alpha.mean()) == pytest.approx(0.0, abs=4 * 0.1 / math.sqrt(alpha.numel()))
    assert float(alpha.std()) == pytest.approx(0.1 * CLIPPED_STD, rel=0.03)
    if dim == 3:
        beta = torch.atan2(_column(env, states, "sin_beta_o"), _column(env, states, "cos_beta_o"))
        assert float(beta.std()) == pytest.approx(0.1 * CLIPPED_STD, rel=0.03)
    rho = _column(env, states, "rho_o") * (RHO_MAX - RHO_C) + RHO_C
    torch.testing.assert_close(rho, torch.full_like(rho, 3.0))  # the range is exact


def test_detections_are_missed_with_the_set_probability():
    env = _sensed_env(2, 2000, {"miss_probability": [0.2, 0.2]}, obstacles=[([15.0, 25.0], 2.0)])
    e_d = _column(env, _held_states(env, 9), "E_d")
    assert float(1 - e_d.mean()) == pytest.approx(0.2, abs=4 * math.sqrt(0.2 * 0.8 / e_d.numel()))
    missed = _column(env, _held_states(env, 0), "rho_o")[_column(env, env.state, "E_d") == 0]
    assert bool((missed == 1.0).all())  # a missed obstacle reads as none, Eq. (17), (20)


@pytest.mark.parametrize("dim", [2, 3])
def test_false_detections_appear_with_the_set_probability_within_the_range(dim):
    far = [45.0, 45.0] + [45.0] * (dim - 2)  # surface distance > 30 m: nothing truly detected
    env = _sensed_env(dim, 2000, {"false_probability": [0.1, 0.1]}, obstacles=[(far, 2.0)])
    states = _held_states(env, 9)
    e_d = _column(env, states, "E_d")
    assert float(e_d.mean()) == pytest.approx(0.1, abs=4 * math.sqrt(0.1 * 0.9 / e_d.numel()))
    phantom = e_d == 1
    measured = _column(env, states, "rho_o")[phantom] * (RHO_MAX - RHO_C) + RHO_C
    assert float(measured.min()) >= 0.0 and float(measured.max()) <= RHO_MAX
    assert float(measured.mean()) == pytest.approx(RHO_MAX / 2, abs=0.25)  # uniform in [0, rho_max]


def test_the_state_flags_follow_the_sonar_and_info_keeps_the_truth():
    """An obstacle 2 m away (inside rho_c + rho_s = 4 m) missed half the time: the state's E_d and E_r
    are 0 together when it is missed, 1 together when seen; info's flags are 1 throughout."""
    env = _sensed_env(2, 1000, {"miss_probability": [0.5, 0.5]}, obstacles=[([14.0, 25.0], 2.0)])
    zero = torch.zeros(1000, 2, dtype=env.dtype)
    for _ in range(5):
        state, _, _, _, info = env.step(zero)
        e_d, e_r = _column(env, state, "E_d"), _column(env, state, "E_r")
        assert torch.equal(e_d, e_r) and 0.4 < float(e_d.mean()) < 0.6
        assert bool((info["E_d"] == 1).all() and (info["E_r"] == 1).all())


def test_a_phantom_has_no_velocity_and_a_real_obstacle_has_its_own():
    far = _sensed_env(
        2,
        500,
        {"false_probability": [0.5, 0.5]},
        obstacles=[([45.0, 45.0], 2.0, [0.0, -0.8])],
        sensing={"obstacle_velocity": True},
    )  # a moving obstacle out of range
    state = far.state
    assert 0.3 < float(_column(far, state, "E_d").mean()) < 0.7  # phantoms half the time
    assert bool((_column(far, state, "u_o") == 0).all() and (_column(far, state, "v_o") == 0).all())
    near = _sensed_env(
        2,
        500,
        {"false_probability": [0.5, 0.5], "range_noise_std": [0.3, 0.3]},
        obstacles=[([15.0, 25.0], 2.0, [0.0, -0.8])],
        sensing={"obstacle_velocity": True},
    )
    state = near.state  # heading 0: the body frame is the earth frame, v_o = -0.8 / v_max
    assert bool((_column(near, state, "E_d") == 1).all())
    torch.testing.assert_close(_column(near, state, "v_o"), torch.full((500,), -0.8 / 3.0, dtype=near.dtype))


def test_a_shorter_detection_range_detects_only_within_it():
    """range_scale 0.5: the range is 3.5 m; an obstacle 3 m away is seen, one 5 m away is not."""
    near = _sensed_env(2, 10, {"range_scale": [0.5, 0.5]}, obstacles=[([15.0, 25.0], 2.0)])
    far = _sensed_env(2, 10, {"range_scale": [0.5, 0.5]}, obstacles=[([17.0, 25.0], 2.0)])
    assert bool((_column(near, near.state, "E_d") == 1).all())
    assert bool((_column(far, far.state, "E_d") == 0).all())
    paper = make_env("static2d", 1, seed=5, dtype=torch.float64)
    paper.reset(layouts=[layout(2, [10.0, 25.0], obstacles=[([17.0, 25.0], 2.0)])])
    assert float(_column(paper, paper.state, "E_d")[0]) == 1.0  # the paper's 7 m sees it


@pytest.mark.parametrize("dim", [2, 3])
def test_navigation_noise_has_the_set_standard_deviation(dim):
    env = _sensed_env(dim, 2000, {"position_noise_std": [0.5, 0.5], "heading_noise_std": [0.05, 0.05]})
    states = _held_states(env, 9)
    for axis, name in enumerate(("x", "y", "z")[:dim]):
        error = _column(env, states, name) * AREA - env.eta[0, axis]
        assert float(error.std()) == pytest.approx(0.5 * CLIPPED_STD, rel=0.03), name
        assert abs(float(error.mean())) < 4 * 0.5 / math.sqrt(error.numel()), name
    psi = torch.atan2(_column(env, states, "sin_psi"), _column(env, states, "cos_psi"))
    assert float(psi.std()) == pytest.approx(0.05 * CLIPPED_STD, rel=0.03)


def test_navigation_errors_move_the_target_terms_and_leave_the_sonar_alone():
    """The target's distance and bearing are those seen from the reported pose (rebuilt from the
    state's x, y, psi); the obstacle straight ahead keeps its exact range and bearing."""
    env = _sensed_env(
        2, 300, {"position_noise_std": [0.5, 0.5], "heading_noise_std": [0.05, 0.05]}, obstacles=[([15.0, 25.0], 2.0)]
    )
    state = env.state.to(torch.float64)
    x, y = _column(env, state, "x") * AREA, _column(env, state, "y") * AREA
    psi = torch.atan2(_column(env, state, "sin_psi"), _column(env, state, "cos_psi"))
    dx, dy = 40.0 - x, 25.0 - y  # the layout's target centre
    alpha = torch.atan2(-torch.sin(psi) * dx + torch.cos(psi) * dy, torch.cos(psi) * dx + torch.sin(psi) * dy)
    torch.testing.assert_close(_column(env, state, "sin_alpha_b"), torch.sin(alpha))
    torch.testing.assert_close(_column(env, state, "cos_alpha_b"), torch.cos(alpha))
    scale = math.sqrt(2) * AREA - 2.0  # Eq. (22)'s denominator
    torch.testing.assert_close(_column(env, state, "rho_b"), torch.sqrt(dx * dx + dy * dy) / scale)
    assert float((x - 10.0).abs().max()) > 0.3  # the reported pose is off ...
    rho = _column(env, state, "rho_o") * (RHO_MAX - RHO_C) + RHO_C
    torch.testing.assert_close(rho, torch.full_like(rho, 3.0))  # ... the sonar is not
    torch.testing.assert_close(_column(env, state, "sin_alpha_o"), torch.zeros_like(rho))


def test_magnitudes_are_drawn_per_episode_within_their_ranges():
    cfg = SensorConfig(range_noise_std=(0.1, 0.5), miss_probability=(0.0, 0.2), range_scale=(0.5, 1.0))
    keys = torch.arange(20000, dtype=torch.int64) * 7919
    drawn = magnitudes(cfg, keys, torch.zeros_like(keys), torch.float64)
    column = {name: j for j, name in enumerate(SensorConfig.MAGNITUDES)}
    for name, (low, high) in (
        ("range_noise_std", (0.1, 0.5)),
        ("miss_probability", (0.0, 0.2)),
        ("range_scale", (0.5, 1.0)),
    ):
        values = drawn[:, column[name]]
        assert float(values.min()) >= low and float(values.max()) <= high, name
        assert float(values.mean()) == pytest.approx((low + high) / 2, abs=0.01 * (high - low) + 1e-12), name
    again = magnitudes(cfg, keys, torch.ones_like(keys), torch.float64)
    assert not torch.equal(again[:, column["range_noise_std"]], drawn[:, column["range_noise_std"]])  # new episode
    assert torch.equal(drawn[:, column["bearing_noise_std"]], torch.zeros(20000, dtype=torch.float64))


def test_a_drawn_noise_magnitude_holds_for_the_whole_episode():
    """range_noise_std drawn from [0, 1] per episode: within an episode the errors of a vehicle have
    the spread of its own magnitude, which differs between vehicles."""
    env = _sensed_env(2, 400, {"range_noise_std": [0.0, 1.0]}, obstacles=[([15.0, 25.0], 2.0)])
    states = _held_states(env, 29).view(30, 400, -1)
    error = states[:, :, env.state_names.index("rho_o")] * (RHO_MAX - RHO_C) + RHO_C - 3.0
    spread = error.std(dim=0)  # per vehicle, over its 30 steps
    own = env.disturbances.sensor_magnitudes[:, SensorConfig.MAGNITUDES.index("range_noise_std")]
    ratio = (spread / (own * CLIPPED_STD))[own > 0.1]  # 30 samples: a relative spread of about 13%
    assert float(ratio.median()) == pytest.approx(1.0, abs=0.05)
    assert float((ratio - 1).abs().max()) < 0.6
    assert float(own.min()) < 0.2 and float(own.max()) > 0.8


def test_the_first_state_of_every_episode_is_sensed_auto_resets_included():
    env = make_env(
        "static2d",
        64,
        seed=3,
        max_steps=4,
        dtype=torch.float64,
        disturbance={"sensors": {"position_noise_std": [0.5, 0.5]}},
    )
    x = env.state_names.index("x")
    state = env.reset()
    assert float((state[:, x] * AREA - env.eta[:, 0]).abs().max()) > 0.1
    zero = torch.zeros(64, 2, dtype=torch.float64)
    for _ in range(4):  # the step limit: every vehicle starts a new episode
        state, _, _, truncated, _ = env.step(zero)
    assert bool(truncated.all()) and bool((env.step_count == 0).all())
    error = state[:, x] * AREA - env.eta[:, 0]
    assert float(error.abs().max()) > 0.1 and float(error.abs().max()) <= CLIP * 0.5 + 1e-9


def test_every_episode_uses_its_own_magnitudes_auto_resets_included():
    """range_scale drawn in [0.3, 1.0] per episode and an obstacle 4 m away: whether the first state
    of an episode (after auto-resets too) detects it is decided by that episode's range."""
    errors = {"range_scale": [0.3, 1.0]}
    layouts = [layout(2, [10.0, 25.0], obstacles=[([16.0, 25.0], 2.0)])]
    env = make_env("static2d", 200, seed=4, max_steps=2, dtype=torch.float64, disturbance={"sensors": errors})
    env.reset(layouts=layouts * 200)
    zero = torch.zeros(200, 2, dtype=torch.float64)
    for episode in range(3):
        reach = env.disturbances.sensor_magnitudes[:, SensorConfig.MAGNITUDES.index("range_scale")] * RHO_MAX
        torch.testing.assert_close(
            env.disturbances.sensor_magnitudes,
            magnitudes(env.cfg.disturbance.sensors, env.disturbances.sensor_keys, env.episode, torch.float64),
        )
        seen = _column(env, env.state, "E_d") == 1
        if episode == 0:  # the explicit layout: the obstacle's surface is 4 m away
            assert torch.equal(seen, reach >= 4.0) and 0 < int(seen.sum()) < 200
        for _ in range(2):
            env.step(zero)  # the step limit: every vehicle starts its next (random) episode
        assert bool((env.episode == episode + 1).all())


@pytest.mark.parametrize("scenario", ["dynamic2d", "static3d"])
def test_batched_sensor_errors_equal_single_vehicle_runs(scenario):
    n, seed = 6, 21
    batch = make_env(
        scenario, n, seed=seed, max_steps=10, sensing={"second_obstacle": True}, disturbance={"sensors": ALL_ON}
    )
    actions = 2 * torch.rand(25, n, batch.action_dim, generator=torch.Generator().manual_seed(4)) - 1
    assert_batch_equals_singles(_rollout(batch, actions), batch.cfg, seed, actions)


def test_an_env_with_sensor_errors_resumes_mid_episode_exactly():
    actions = 2 * torch.rand(30, 5, 2, generator=torch.Generator().manual_seed(8)) - 1
    first = make_env("dynamic2d", 5, seed=2, max_steps=12, disturbance={"sensors": ALL_ON})
    first.reset()
    for a in actions[:13]:
        first.step(a)
    saved = first.state_dict()
    rest = _stack(_rollout_from(first, actions[13:]))
    second = make_env("dynamic2d", 5, seed=2, max_steps=12, disturbance={"sensors": ALL_ON})
    second.reset()
    second.load_state_dict(saved)
    again = _stack(_rollout_from(second, actions[13:]))
    for key, value in rest.items():
        assert torch.equal(again[key], value), key


def test_loading_a_state_without_sensor_magnitudes_draws_those_of_the_running_episodes():
    plain = make_env("static2d", 8, seed=2, max_steps=5, disturbance={"current": {"speed": [0.3, 0.3]}})
    plain.reset()
    for _ in range(12):  # past two auto-resets
        plain.step(torch.zeros(8, 2))
    saved = plain.state_dict()
    assert "sensor_magnitudes" not in saved["tensors"] and "sensor_magnitudes" not in saved["plain"]
    sensed = make_env(
        "static2d",
        8,
        seed=2,
        max_steps=5,
        disturbance={"current": {"speed": [0.3, 0.3]}, "sensors": {"range_scale": [0.5, 1.0]}},
    )
    sensed.reset()
    sensed.load_state_dict(saved)
    expected = magnitudes(sensed.cfg.disturbance.sensors, sensed.disturbances.sensor_keys, sensed.episode)
    assert bool((sensed.episode >= 2).all()) and torch.equal(sensed.disturbances.sensor_magnitudes, expected)
    back = make_env("static2d", 8, seed=2, max_steps=5, disturbance={"current": {"speed": [0.3, 0.3]}})
    back.reset()
    back.load_state_dict(sensed.state_dict())  # saved with sensors, loaded without: they stay off
    assert back.disturbances.sensor_keys is None


def _rollout_from(env, actions):
    records = [{"state": env.state.clone()}]
    for a in actions:
        state, reward, terminated, truncated, info = env.step(a)
        records.append({"state": state.clone(), "reward": reward.clone(), "outcome": info["outcome"].clone()})
    return records


def test_emitted_states_stay_within_the_state_bounds():
    cfg = scenario_config(
        "dynamic3d",
        disturbance={"sensors": ALL_ON},
        sensing={"sense_boundary": True, "second_obstacle": True, "obstacle_velocity": True},
    )
    low, high = (torch.tensor(b, dtype=torch.float64) for b in state_bounds(cfg))
    env = make_env(cfg, 256, seed=1)
    env.reset()
    g = torch.Generator().manual_seed(0)
    for _ in range(cfg.max_steps + 5):
        state, _, _, _, info = env.step(2 * torch.rand(256, 3, generator=g) - 1)
        for emitted in (state, info["final_state"]):
            x = emitted.to(torch.float64)
            bad = ((x < low - 1e-5) | (x > high + 1e-5)).any(dim=0)
            assert not bool(bad.any()), [env.state_names[i] for i in torch.nonzero(bad).flatten()]


def test_zero_errors_are_off():
    cfg = scenario_config(
        "static2d", disturbance={"sensors": {"range_noise_std": [0.0, 0.0], "range_scale": [1.0, 1.0]}}
    )
    assert not cfg.disturbance.sensors_on and not cfg.disturbance.active
    assert make_env(cfg, 2).disturbances.sensor_keys is None


@pytest.mark.parametrize(
    "errors, field",
    [
        ({"range_noise_std": [-0.1, 0.2]}, "disturbance.sensors.range_noise_std"),
        ({"bearing_noise_std": [0.3, 0.1]}, "disturbance.sensors.bearing_noise_std"),
        ({"position_noise_std": [-1.0, -1.0]}, "disturbance.sensors.position_noise_std"),
        ({"heading_noise_std": [0.0, -0.1]}, "disturbance.sensors.heading_noise_std"),
        ({"miss_probability": [0.0, 1.5]}, "disturbance.sensors.miss_probability"),
        ({"false_probability": [-0.1, 0.1]}, "disturbance.sensors.false_probability"),
        ({"range_scale": [0.0, 1.0]}, "disturbance.sensors.range_scale"),
        ({"range_scale": [0.5, 1.2]}, "disturbance.sensors.range_scale"),
    ],
)
def test_bad_sensor_values_fail_naming_the_field(errors, field):
    with pytest.raises(ValueError, match=field.replace(".", r"\.")):
        scenario_config("static2d", disturbance={"sensors": errors})


def test_sensor_errors_refuse_latched_event_flags():
    with pytest.raises(ValueError, match=r"disturbance\.sensors cannot be combined with sensing\.event_flags=latched"):
        scenario_config("static2d", sensing={"event_flags": "latched"}, disturbance={"sensors": ALL_ON})
