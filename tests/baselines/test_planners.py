"""The sonar-only planners (DWA, Bug2) on hand-computed cases, batched = one by one, their memory
reset at episode starts; the oracle policy on an empty and a gap layout; each through
``python -m etsac.evaluate`` (in-process)."""

from __future__ import annotations

import json
import math

import pytest
import torch

from etsac.baselines import BugGains, BugPolicy, DWAGains, DWAPolicy, OraclePolicy
from etsac.baselines.gains import load_gains, make_gains
from etsac.command_line import run_cli
from etsac.evaluate import main
from etsac.evaluation.policy_protocol import prepare, readings
from etsac.evaluation.rollout import evaluation_env, rollout
from etsac.sim import Layout, Obstacle, Outcome, scenario_config

OPEN = Layout("open", 2, [10.0, 25.0], 0.0, [40.0, 25.0])
WALL_AHEAD = Layout("wall ahead", 2, [10.0, 25.0], 0.0, [40.0, 25.0], obstacles=[Obstacle([18.0, 25.0], 4.0)])
# A wall of seven circles across the m-line y = 25 at x = 25, from y = 13 to y = 37.
WALL = [Obstacle([25.0, 13.0 + 4.0 * k], 2.0) for k in range(7)]
WALL_ACROSS = Layout("wall across", 2, [10.0, 25.0], 0.0, [40.0, 25.0], obstacles=WALL)
# The same wall with two circles left out: a gap of 8 m between y = 23 and y = 31.
GAP = Layout("gap", 2, [10.0, 25.0], 0.0, [40.0, 25.0], obstacles=[o for k, o in enumerate(WALL) if k not in (3, 4)])


def first_readings(cfg, layouts, policy_class, gains):
    """An env on ``layouts`` with the beams on, its policy, first state and readings."""
    env = evaluation_env(cfg, len(layouts))
    policy = policy_class(env.cfg, gains, env.dtype, env.device)
    prepare(env, policy.needs)
    state = env.reset(layouts=layouts)
    policy.reset(torch.ones(len(layouts), dtype=torch.bool))
    return env, policy, state, readings(env, state, policy.needs)


def test_dwa_in_an_open_field_drives_straight_at_the_target_at_the_top_speed():
    cfg = scenario_config("static2d")
    _, policy, state, seen = first_readings(cfg, [OPEN], DWAPolicy, DWAGains())
    assert bool((seen["beams"] >= cfg.sensing.rho_max - 1e-4).all())  # nothing within range
    chosen = policy.choose(state, seen)
    # At rest the surge reachable in one period is T tau_u,max / m11 = 0.5 * 100 / 25 = 2 m/s (= max_speed).
    assert chosen[0].tolist() == pytest.approx([2.0, 0.0], abs=1e-6)
    action = policy(state, seen)
    # tau_u = m11 (2 - 0) / T + f_u(2) = 100 + 1.7 N: clipped to 1; tau_r = f_r(0) = 0.
    assert action[0].tolist() == pytest.approx([1.0, 0.0], abs=1e-6)


def test_dwa_in_3d_holds_its_pitch_when_the_target_lies_straight_ahead():
    cfg = scenario_config("static3d")
    layout = Layout("open3d", 3, [10.0, 25.0, 25.0], 0.0, [40.0, 25.0, 25.0])
    _, policy, state, seen = first_readings(cfg, [layout], DWAPolicy, DWAGains())
    window = policy.window(seen["pose"], seen["velocity"])
    # at rest and level, the pitch rate reachable in one period is T tau_q,max / m55 = 2.2 rad/s: q_max bounds it
    assert [float(window["q"][0][0]), float(window["q"][1][0])] == pytest.approx([-0.3, 0.3])
    assert policy.choose(state, seen)[0].tolist() == pytest.approx([2.0, 0.0, 0.0], abs=1e-6)


def test_dwa_turns_away_from_a_wall_ahead_in_the_beams():
    cfg = scenario_config("static2d")
    gains = DWAGains()
    _, policy, state, seen = first_readings(cfg, [WALL_AHEAD], DWAPolicy, gains)
    ahead = int(torch.argmin(policy.view.alpha.abs()))
    assert float(seen["beams"][0, ahead]) == pytest.approx(4.0, abs=1e-3)  # the surface 4 m ahead
    candidates, score, clearance = policy.scores(state, seen)
    straight = int(((candidates[0, :, 0] - candidates[0, :, 0].max()).abs() + candidates[0, :, 1].abs()).argmin())
    assert score[0, straight] == -math.inf  # full speed straight on would pass within the margin
    chosen = policy.choose(state, seen)
    assert abs(float(chosen[0, 1])) > 0.3  # it turns
    best = int(score[0].argmax())
    assert float(clearance[0, best]) >= gains.safety_margin


def test_dwa_window_is_the_surge_and_yaw_rate_reachable_in_one_period():
    cfg = scenario_config("static2d")
    policy = DWAPolicy(cfg, DWAGains(max_speed=3.0))
    p, period = cfg.vehicle, cfg.integration.control_period
    pose = torch.tensor([[20.0, 20.0, 0.3]])
    velocity = torch.tensor([[1.0, 0.1, 0.2]])  # u, v, r
    window = policy.window(pose, velocity)

    def damping(x, c):
        return x * (c[0] + abs(x) * c[1] + x * x * c[2])

    u, v, r = 1.0, 0.1, 0.2
    surge = -damping(u, p.f_u) + p.m22 * v * r
    yaw = -damping(r, p.f_r) + (p.m11 - p.m22) * u * v
    assert float(window["u"][0][0]) == pytest.approx(max(0.0, u + period * (-100.0 + surge) / p.m11), abs=1e-5)
    assert float(window["u"][1][0]) == pytest.approx(u + period * (100.0 + surge) / p.m11, abs=1e-5)
    assert float(window["r"][0][0]) == pytest.approx(max(-p.r_max, r + period * (-100.0 + yaw) / p.m66), abs=1e-5)
    assert float(window["r"][1][0]) == pytest.approx(min(p.r_max, r + period * (100.0 + yaw) / p.m66), abs=1e-5)
    candidates = policy.candidates(window)
    assert candidates.shape == (1, 5 * 11, 2)
    assert float(candidates[..., 0].min()) >= float(window["u"][0][0]) - 1e-6
    assert float(candidates[..., 0].max()) <= float(window["u"][1][0]) + 1e-6
    assert float(candidates[..., 1].abs().max()) <= p.r_max + 1e-6


def test_dwa_estimates_a_hit_points_motion_from_the_previous_readings_and_forgets_it_at_a_reset():
    cfg = scenario_config("dynamic2d")
    policy = DWAPolicy(cfg, DWAGains())
    period = cfg.integration.control_period
    before = torch.tensor([[[10.0, 10.0], [30.0, 30.0]], [[10.0, 10.0], [30.0, 30.0]]])
    now = before + torch.tensor([[[0.5, 0.0], [0.01, 0.0]]])  # 1 m/s, and a static surface's jitter
    policy.previous_points, policy.previous_valid = before, torch.ones(2, 2, dtype=torch.bool)
    motion = policy.obstacle_motion(now, torch.ones(2, 2, dtype=torch.bool))
    assert motion[0, 0].tolist() == pytest.approx([0.5 / period, 0.0])
    assert motion[0, 1].tolist() == [0.0, 0.0]  # 0.02 m/s: under min_obstacle_speed
    policy.reset(torch.tensor([True, False]))
    motion = policy.obstacle_motion(now, torch.ones(2, 2, dtype=torch.bool))
    assert motion[0].abs().sum() == 0 and motion[1, 0].tolist() == pytest.approx([0.5 / period, 0.0])


def test_dwa_extrapolates_a_moving_surface_along_the_horizon():
    """A surface beside the path that the last two readings show coming closer at 1 m/s leaves the
    straight candidate less clearance than the same surface held still (motion_gain 0)."""
    cfg = scenario_config("dynamic2d")
    layout = Layout("beside", 2, [10.0, 25.0], 0.0, [40.0, 25.0], obstacles=[Obstacle([16.0, 30.0], 2.0)])
    clearances = {}
    for gain in (0.0, 1.0):
        _, policy, state, seen = first_readings(cfg, [layout], DWAPolicy, DWAGains(motion_gain=gain))
        points, valid = policy.view.hit_points(seen["beams"], seen["pose"])
        # the previous period saw every hit point 0.5 m further from the m-line: 1 m/s towards it
        policy.previous_points, policy.previous_valid = points + torch.tensor([0.0, 0.5]), valid.clone()
        candidates, _, clearance = policy.scores(state, seen)
        straight = int((candidates[0, :, 1].abs() + (candidates[0, :, 0] - candidates[0, :, 0].max()).abs()).argmin())
        clearances[gain] = float(clearance[0, straight])
    # held still: the straight path passes 5 - 2 - rho_c = 2 m from the surface (the beams sample the
    # circle 11.25 deg apart, so a little more from its hit points); moving in, less
    assert 2.0 <= clearances[0.0] <= 2.4
    assert clearances[1.0] < clearances[0.0] - 1.0


def run_bug(layout, gains=None, max_steps=300):
    """Bug2 on ``layout`` step by step: outcome, positions (T + 1, 2), modes (T,) and the env."""
    cfg = scenario_config("static2d", max_steps=max_steps, max_obstacles=7)
    env, policy, state, seen = first_readings(cfg, [layout], BugPolicy, gains or BugGains())
    positions, modes = [env.eta[0, :2].clone()], []
    for _ in range(max_steps):
        action = policy(state, seen)
        modes.append(bool(policy.following[0]))
        state, _, terminated, truncated, info = env.step(action)
        if bool(terminated[0] | truncated[0]):
            return Outcome(int(info["outcome"][0])), torch.stack(positions), modes
        positions.append(env.eta[0, :2].clone())
        seen = readings(env, state, policy.needs)
    raise AssertionError("the episode did not end")


def test_bug_follows_a_wall_across_the_m_line_and_leaves_it_at_the_m_line():
    gains = BugGains()
    outcome, positions, modes = run_bug(WALL_ACROSS, gains)
    assert outcome == Outcome.success
    assert any(modes) and not modes[0]  # it went to the goal first, then followed
    first = modes.index(True)
    last = len(modes) - 1 - modes[::-1].index(True)
    assert float(positions[first, 0]) < 25.0 - 2.0  # the switch in front of the wall
    leave = positions[last + 1]  # where it left the boundary
    assert abs(float(leave[1]) - 25.0) <= gains.mline_tolerance + 0.6  # on the m-line (within a period's drift)
    assert float(leave[0]) > 25.0  # past the wall
    # keeping the wall on the right, the vehicle went round its upper end (y > 37)
    assert float(positions[:, 1].max()) > 37.0 + 1.0


def test_bug_keeps_the_wall_on_the_side_it_is_told():
    _, positions, _ = run_bug(WALL_ACROSS, BugGains(side="left"))
    assert float(positions[:, 1].min()) < 13.0 - 1.0  # round the lower end


def test_bug_refuses_a_3d_scenario_in_one_sentence():
    with pytest.raises(ValueError, match="give a 2D scenario"):
        BugPolicy(scenario_config("static3d"))


def test_bug_reset_clears_the_mode_and_the_m_line_of_the_starting_vehicles_only():
    cfg = scenario_config("static2d")
    policy = BugPolicy(cfg)
    policy.reset(torch.ones(2, dtype=torch.bool))
    policy.following[:] = True
    policy.fresh[:] = False
    policy.hit_distance[:] = 7.0
    policy.reset(torch.tensor([True, False]))
    assert policy.following.tolist() == [False, True] and policy.fresh.tolist() == [True, False]
    assert policy.hit_distance.tolist() == [math.inf, 7.0]


@pytest.mark.parametrize("policy_class", [DWAPolicy, BugPolicy])
def test_batched_equals_one_by_one(policy_class):
    cfg = scenario_config("static2d", max_steps=15)
    layouts = [WALL_AHEAD, OPEN, GAP]

    def run(group):
        env = evaluation_env(cfg, len(group))
        return rollout(env, policy_class(env.cfg, None, env.dtype, env.device), group)

    together = run(layouts)
    for i, layout in enumerate(layouts):
        alone = run([layout])
        steps = int(alone.length[0])
        assert int(together.length[i]) == steps and int(together.outcome[i]) == int(alone.outcome[0])
        assert torch.allclose(together.pose[: steps + 1, i], alone.pose[: steps + 1, 0], atol=1e-4)


@pytest.mark.parametrize("layout", [OPEN, GAP], ids=["empty", "gap"])
def test_the_oracle_policy_reaches_the_target(layout):
    cfg = scenario_config("static2d")
    env = evaluation_env(cfg, 1)
    policy = OraclePolicy(env)
    episodes = rollout(env, policy, [layout])
    assert Outcome(int(episodes.outcome[0])) == Outcome.success
    assert bool(policy.planned[0])
    if layout is GAP:  # through the gap, not round the wall's ends
        assert float(episodes.pose[:, 0, 1].max()) < 31.0 and float(episodes.pose[:, 0, 1].min()) > 23.0


def test_the_oracle_policy_plans_again_at_an_auto_reset():
    cfg = scenario_config("static2d")
    env = evaluation_env(cfg, 2)
    plans = []

    class Counting(OraclePolicy):
        def plan(self, vehicle):
            plans.append(vehicle)
            return super().plan(vehicle)

    episodes = rollout(env, Counting(env), [Layout("near", 2, [10.0, 25.0], 0.0, [16.0, 25.0]), GAP])
    assert plans[:3] == [0, 1, 0]  # both at the first reset, then vehicle 0 at its auto-reset
    # vehicle 0 finished long before vehicle 1 and went on in new episodes, each planned at its start;
    # vehicle 1 only at the start and at the auto-reset of the step it finished in
    assert int(episodes.length[0]) < int(episodes.length[1]) and plans.count(1) == 2


def test_gains_come_from_the_yaml_and_reject_bad_values_in_one_sentence():
    assert isinstance(load_gains(DWAGains, "dwa"), DWAGains) and isinstance(load_gains(BugGains, "bug"), BugGains)
    assert load_gains(DWAGains, "dwa", {"speeds": 3}).speeds == 3
    with pytest.raises(ValueError, match=r"dwa: unknown gain\(s\) \['speed'\]"):
        load_gains(DWAGains, "dwa", {"speed": 3})
    with pytest.raises(ValueError, match="dwa.speeds must be an integer"):
        make_gains(DWAGains, {"speeds": 2.5}, "dwa")
    with pytest.raises(ValueError, match="dwa.min_speed .* must not exceed dwa.max_speed"):
        DWAGains(min_speed=2.0, max_speed=1.0).validate()
    with pytest.raises(ValueError, match="bug.side must be left or right"):
        BugGains(side="up").validate()


@pytest.mark.parametrize(
    "policy, scenario", [("dwa", "static2d"), ("dwa", "static3d"), ("bug", "dynamic2d"), ("oracle", "dynamic2d")]
)
def test_each_planner_through_evaluate(policy, scenario, tmp_path, capsys):
    out = tmp_path / policy
    argv = [f"policy={policy}", f"scenario={scenario}", "episodes=2", "scenario.max_steps=40", f"out={out}"]
    assert run_cli(main, argv) == 0
    summary = json.loads((out / "summary.json").read_text())
    assert summary["policy"] == policy and summary["results"][0]["metrics"]["episodes"] == 2
    if policy != "oracle":
        assert summary["gains"] == load_gains({"dwa": DWAGains, "bug": BugGains}[policy], policy).as_dict()
    capsys.readouterr()


@pytest.mark.parametrize(
    "argv, message",
    [
        (["policy=bug", "scenario=static3d"], "give a 2D scenario"),
        (["policy=dwa", "scenario=static2d", "bug.side=left"], "bug.<gain>=... overrides only apply to policy=bug"),
        (["policy=dwa", "scenario=static2d", "dwa.horizon=0"], "dwa.horizon must be a positive finite number"),
    ],
)
def test_planner_mistakes_exit_with_one_line(argv, message, capsys):
    assert run_cli(main, [*argv, "episodes=1"]) == 2
    err = capsys.readouterr().err.strip()
    assert message in err and len(err.splitlines()) == 1


def test_the_oracle_policy_for_evaluation_plans_only_first_episodes():
    cfg = scenario_config("static2d")
    env = evaluation_env(cfg, 2)
    policy = OraclePolicy(env, first_episodes_only=True)
    episodes = rollout(env, policy, [Layout("near", 2, [10.0, 25.0], 0.0, [16.0, 25.0]), GAP])
    assert Outcome(int(episodes.outcome[1])) == Outcome.success  # the recorded episodes are planned
    assert not bool(policy.planned[0]) and len(policy.waypoints[0]) == 2  # the later ones drive straight
