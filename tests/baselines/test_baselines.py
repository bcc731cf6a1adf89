"""Baselines: the APF controller goes round an obstacle on the straight line and reaches the
target (2D and 3D) from the state vector alone; the random policy is uniform and seeded."""

from __future__ import annotations

import math

import pytest
import torch

from etsac.baselines import APFGains, APFPolicy, RandomPolicy
from etsac.evaluation.metrics import episode_metrics
from etsac.evaluation.rollout import evaluation_env, rollout
from etsac.sim import Layout, Obstacle, Outcome, scenario_config, state_names


def run_layout(scenario: str, layout: Layout, gains: APFGains | None = None):
    cfg = scenario_config(scenario)
    episodes = rollout(evaluation_env(cfg, 1), APFPolicy(cfg, gains), [layout])
    return episodes, episode_metrics(episodes, cfg.sensing.rho_c, cfg.integration.control_period)


@pytest.mark.parametrize(
    "scenario, layout",
    [
        ("static2d", Layout("line2d", 2, [10.0, 25.0], 0.0, [40.0, 25.0], obstacles=[Obstacle([25.0, 25.0], 3.0)])),
        ("static2d", Layout("diagonal", 2, [8.0, 8.0], 2.0, [40.0, 40.0], obstacles=[Obstacle([24.0, 24.0], 4.0)])),
        (
            "static3d",
            Layout(
                "line3d", 3, [10.0, 20.0, 15.0], 0.0, [40.0, 30.0, 35.0], obstacles=[Obstacle([25.0, 25.0, 25.0], 3.5)]
            ),
        ),
    ],
)
def test_apf_goes_round_an_obstacle_on_the_straight_line(scenario, layout):
    # The obstacle centre lies on the start-target segment (the midpoint), so the straight path collides.
    start, target, centre = (
        torch.tensor(v) for v in (layout.start_position, layout.target_center, layout.obstacles[0].center)
    )
    assert torch.allclose((start + target) / 2, centre)
    episodes, m = run_layout(scenario, layout)
    assert Outcome(int(episodes.outcome[0])) == Outcome.success
    assert bool(m["ever_detected"][0])  # it saw the obstacle...
    assert float(m["min_clearance"][0]) > 0.0  # ...never touched the collision boundary...
    assert float(m["path_ratio"][0]) > (1 - 2.0 / float(m["straight_distance"][0]))  # ...and detoured
    assert torch.linalg.vector_norm(episodes.position[-1, 0] - target) <= layout.target_radius + 1e-4


def test_apf_without_repulsion_hits_the_obstacle_on_the_line():
    """The same layout with the repulsion switched off collides: the first test is not vacuous."""
    layout = Layout("line2d", 2, [10.0, 25.0], 0.0, [40.0, 25.0], obstacles=[Obstacle([25.0, 25.0], 3.0)])
    episodes, _ = run_layout("static2d", layout, APFGains(repulsion=0.0))
    assert Outcome(int(episodes.outcome[0])) == Outcome.collision_static


def test_apf_reads_only_the_state_and_ignores_undetected_obstacle_terms():
    cfg = scenario_config("static3d")
    names = {n: i for i, n in enumerate(state_names(3))}
    policy = APFPolicy(cfg)
    torch.manual_seed(0)
    state = torch.rand(5, cfg.state_dim) * 2 - 1
    state[:, names["E_d"]] = 0.0
    other = state.clone()
    other[:, names["rho_o"]] = 0.01  # would be a huge repulsion if it were detected
    other[:, names["sin_alpha_o"]] = 0.3
    a, b = policy(state), policy(other)
    assert torch.equal(a, b)
    assert a.shape == (5, 3) and bool((a.abs() <= 1).all())
    state[:, names["E_d"]] = 1.0
    other[:, names["E_d"]] = 1.0
    assert not torch.equal(policy(state), policy(other))


def test_apf_pitch_sign_follows_eq1():
    """A target above the vehicle (beta_b > 0) asks for nose-up pitch, i.e. a negative pitch torque."""
    cfg = scenario_config("static3d")
    names = {n: i for i, n in enumerate(state_names(3))}
    state = torch.zeros(1, cfg.state_dim)
    state[0, names["cos_theta"]] = state[0, names["cos_psi"]] = state[0, names["cos_alpha_b"]] = 1.0
    state[0, names["cos_alpha_o"]] = -1.0
    state[0, names["rho_o"]] = 1.0
    state[0, names["sin_beta_b"]], state[0, names["cos_beta_b"]] = 0.5, 0.75**0.5
    assert float(APFPolicy(cfg)(state)[0, 1]) < 0


def test_apf_gains_are_validated():
    with pytest.raises(ValueError, match="cruise_speed"):
        APFGains(cruise_speed=0.0).validate()
    with pytest.raises(ValueError, match="repulsion"):
        APFGains(repulsion=-1.0).validate()


def test_random_policy_is_uniform_and_seeded():
    state = torch.zeros(4000, 17)
    a = RandomPolicy(2, seed=3)(state)
    assert a.shape == (4000, 2) and bool((a.abs() <= 1).all())
    assert abs(float(a.mean())) < 0.05 and float(a.var()) == pytest.approx(1 / 3, abs=0.03)
    assert torch.equal(a, RandomPolicy(2, seed=3)(state))
    assert not torch.equal(a, RandomPolicy(2, seed=4)(state))
    before = torch.get_rng_state()
    RandomPolicy(2, seed=3)(state)
    assert torch.equal(before, torch.get_rng_state())  # the global RNG is left alone


def test_apf_side_preference_keeps_one_side_when_the_target_is_nearly_behind_the_obstacle():
    """Obstacle dead ahead, target 3 degrees to the right behind it: the target's side alone would
    turn right (and flip to left for a target 3 degrees to the left); the fixed preference
    (side_bias) turns left in both cases, so the choice does not flip as the bearing jitters."""
    cfg = scenario_config("static2d")
    names = {n: i for i, n in enumerate(state_names(2))}

    def yaw_command(alpha_b: float, gains: APFGains) -> float:
        state = torch.zeros(1, cfg.state_dim)
        state[0, names["cos_psi"]] = 1.0
        state[0, names["E_d"]] = 1.0
        state[0, names["rho_o"]] = 2.0 / (cfg.sensing.rho_max - cfg.sensing.rho_c)  # 2 m from the boundary
        state[0, names["cos_alpha_o"]] = 1.0  # obstacle dead ahead
        state[0, names["sin_alpha_b"]], state[0, names["cos_alpha_b"]] = math.sin(alpha_b), math.cos(alpha_b)
        return float(APFPolicy(cfg, gains)(state)[0, 1])

    small = math.radians(3)
    assert yaw_command(-small, APFGains(side_bias=0.0)) < 0 < yaw_command(small, APFGains(side_bias=0.0))
    assert yaw_command(-small, APFGains()) > 0 and yaw_command(small, APFGains()) > 0  # left: positive yaw
