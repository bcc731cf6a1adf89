"""The oracle's path follower (etsac.sim.planning.follower): it drives the simulator's own vehicle
model (its actions replayed through ``make_env`` give the same positions and outcome), reaches the
target of an empty and of a gap layout at the required clearance, batched = one by one, and its
time-aware speed choice near a moving obstacle (waits for a crossing one; fails, as designed, against
one coming head-on)."""

from __future__ import annotations

import math

import numpy as np
import pytest
import torch

from etsac.sim import Layout, Obstacle, Outcome, make_env, scenario_config
from etsac.sim.planning import OracleConfig, follow_paths, plan_path

from .test_planner import REQUIRED, small_scenario, wall_with_gap


def drive(cfg, layouts, oracle=None, buffer=0.5, budget=200):
    plans = [plan_path(lay, cfg, oracle, buffer) for lay in layouts]
    return plans, follow_paths(cfg, layouts, [p.waypoints for p in plans], [budget] * len(layouts), oracle)


def test_the_follower_drives_the_environment_s_vehicle_model():
    cfg = small_scenario()
    lay = Layout("empty", 2, [3.0, 4.0], 2.5, [16.0, 13.0])  # starts facing away from the target
    _, (result,) = drive(cfg, [lay])
    assert result.reached and result.steps == len(result.actions)
    assert np.abs(result.actions).max() <= 1.0
    env = make_env(cfg, 1, dtype=torch.float64, max_steps=1000)
    env.reset(layouts=[lay])
    for k, action in enumerate(result.actions):
        np.testing.assert_allclose(env.eta[0, :2].numpy(), result.positions[k], atol=1e-9)
        _, _, terminated, _, info = env.step(torch.tensor(action[None]))
        if k < len(result.actions) - 1:
            assert not bool(terminated[0])
    assert int(info["outcome"][0]) == int(Outcome.success)


def test_empty_layout_reached_along_a_nearly_straight_drive():
    cfg = small_scenario()
    lay = Layout("empty", 2, [3.0, 4.0], math.atan2(9.0, 13.0), [16.0, 13.0])  # facing the target
    (plan,), (result,) = drive(cfg, [lay])
    distance = math.dist([3.0, 4.0], [16.0, 13.0])
    assert result.reached and result.min_clearance == math.inf
    # it stops on entering the target disc (radius 2 m), driving almost straight: the last step goes at
    # most cruise_speed * control period = 1 m into the disc
    assert distance - 2.0 - 1e-6 <= result.driven_length <= distance - 2.0 + 1.0
    offset = result.positions - [3.0, 4.0]
    lateral = np.abs(offset[:, 0] * 9.0 - offset[:, 1] * 13.0) / math.hypot(13.0, 9.0)
    assert lateral.max() < 0.05
    assert result.waited_steps == 0 and result.obstacle_centres is None


def test_gap_layout_reached_at_the_required_clearance():
    cfg = small_scenario()
    lay = Layout("gap", 2, [3.0, 6.0], 0.0, [17.0, 14.0], obstacles=wall_with_gap(gap=4.5, gap_centre=10.0))
    _, (result,) = drive(cfg, [lay], buffer=0.25)
    assert result.reached and result.min_clearance >= REQUIRED
    centres = np.array([o.center for o in lay.obstacles])
    radii = np.array([o.radius for o in lay.obstacles])
    gaps = np.linalg.norm(result.positions[:, None] - centres[None], axis=-1) - radii
    assert gaps.min() >= result.min_clearance - 1e-9  # the chords' minimum is below the positions'


def test_3d_climb_reached():
    cfg = small_scenario(dim=3, size=20.0)
    lay = Layout("climb", 3, [3.0, 3.0, 3.0], 0.0, [16.0, 15.0, 12.0], obstacles=[Obstacle([10.0, 9.0, 7.0], 2.0)])
    (plan,), (result,) = drive(cfg, [lay], buffer=1.0)
    assert result.reached and result.min_clearance >= REQUIRED
    assert result.positions[-1][2] > 10.0 and len(plan.waypoints) <= 5


def test_batched_equals_one_by_one():
    cfg = small_scenario()
    layouts = [
        Layout("a", 2, [3.0, 4.0], 2.5, [16.0, 13.0]),
        Layout("b", 2, [3.0, 6.0], 0.0, [17.0, 14.0], obstacles=wall_with_gap(gap=4.5)),
    ]
    plans = [plan_path(lay, cfg) for lay in layouts]
    together = follow_paths(cfg, layouts, [p.waypoints for p in plans], [150, 150])
    for lay, plan, joint in zip(layouts, plans, together):
        (alone,) = follow_paths(cfg, [lay], [plan.waypoints], [150])
        assert (alone.outcome, alone.steps) == (joint.outcome, joint.steps)
        np.testing.assert_allclose(alone.positions, joint.positions, atol=1e-12)


def test_step_budget_ends_the_drive():
    cfg = small_scenario()
    lay = Layout("empty", 2, [3.0, 4.0], 0.0, [16.0, 13.0])
    _, (result,) = drive(cfg, [lay], budget=5)
    assert result.outcome == "timed out" and result.steps == 5 and len(result.positions) == 6


def crossing_layout(velocity):
    # the vehicle drives along y = 25; a mover reaches the line at x = 25 when the vehicle would
    return Layout("mover", 2, [5.0, 25.0], 0.0, [45.0, 25.0], obstacles=[Obstacle([25.0, 13.0], 2.0, velocity)])


def test_the_follower_waits_for_a_crossing_mover():
    cfg = scenario_config("dynamic2d")
    lay = crossing_layout([0.0, 1.0])
    _, (result,) = drive(cfg, [lay], budget=300)
    assert result.reached and result.waited_steps > 0 and result.min_clearance >= REQUIRED
    assert result.obstacle_centres.shape == (result.steps + 1, 1, 2)
    np.testing.assert_allclose(result.obstacle_centres[-1, 0], [25.0, 13.0 + 0.5 * result.steps], atol=1e-9)
    # without slowing down (only full speed allowed) the same drive comes too close
    _, (rushed,) = drive(cfg, [lay], OracleConfig(speed_fractions=(1.0,)), budget=300)
    assert rushed.outcome == "too close" and rushed.min_clearance < REQUIRED


def test_a_head_on_mover_fails_the_check_as_designed():
    cfg = scenario_config("dynamic2d")
    lay = Layout("head-on", 2, [5.0, 25.0], 0.0, [45.0, 25.0], obstacles=[Obstacle([30.0, 25.0], 2.0, [-1.0, 0.0])])
    _, (result,) = drive(cfg, [lay], budget=300)
    assert result.outcome == "too close" and result.min_clearance < REQUIRED


@pytest.mark.parametrize("field,value", [("cruise_speed", 0.0), ("buffers", ()), ("speed_fractions", (1.5,))])
def test_oracle_config_rejects_bad_values_naming_the_field(field, value):
    with pytest.raises(ValueError, match=f"oracle: {field}"):
        OracleConfig(**{field: value}).validate()


def test_oracle_config_is_a_structured_config_schema():
    from omegaconf import OmegaConf

    merged = OmegaConf.merge(OmegaConf.structured(OracleConfig), {"buffers": [0.5, 0.0], "cruise_speed": 1.5})
    oracle = OmegaConf.to_object(merged).validate()
    assert isinstance(oracle, OracleConfig) and list(oracle.buffers) == [0.5, 0.0] and oracle.cruise_speed == 1.5
    with pytest.raises(Exception, match="bufers"):
        OmegaConf.merge(OmegaConf.structured(OracleConfig), {"bufers": [0.5]})


def test_the_pursuit_controller_drives_an_environment_as_a_policy():
    from etsac.sim.planning.pursuit import PursuitController

    cfg = scenario_config("dynamic2d")
    lay = crossing_layout([0.0, 1.0])
    plan = plan_path(lay, cfg, buffer=0.5)
    env = make_env(cfg, 1, dtype=torch.float64, max_steps=300)
    env.reset(layouts=[lay])
    controller = PursuitController(cfg, [plan.waypoints])
    slowed_steps = 0
    for _ in range(300):
        scene = env.scene
        action, slowed = controller.act(
            env.eta, env.nu, scene.obstacle_center, scene.obstacle_velocity, scene.obstacle_radius, [0]
        )
        slowed_steps += int(slowed[0])
        _, _, terminated, truncated, info = env.step(action)
        assert float(info["clearance"][0]) >= REQUIRED
        if bool(terminated[0] | truncated[0]):
            break
    assert int(info["outcome"][0]) == int(Outcome.success) and slowed_steps > 0
