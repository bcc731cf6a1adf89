"""State (Eq. (11)-(24)) and reward (Eq. (26)-(32)) on constructed layouts, against hand formulas.

Each case is an explicit ``Layout`` given to ``env.reset(layouts=[...])``; after one ``env.step``
with a zero or known action the expected state and reward are computed from the resulting
``env.eta`` / ``env.nu`` by the hand formulas of ``conftest`` (the paper's equations typed again).
"""

from __future__ import annotations

import math

import pytest
import torch

from etsac.sim import make_env, state_names

from .conftest import (
    AREA,
    PHI_B,
    RHO_C,
    RHO_MAX,
    ZETA_OS,
    ZETA_OU,
    assert_close_list,
    env_with_layouts,
    hand_reward,
    hand_state,
    hand_terms,
    layout,
)

SPEC_ORDER_3D = (
    "v_x",
    "v_y",
    "v_z",
    "q",
    "r",
    "x",
    "y",
    "z",
    "sin_theta",
    "cos_theta",
    "sin_psi",
    "cos_psi",
    "E_d",
    "E_r",
    "rho_o",
    "sin_beta_o",
    "cos_beta_o",
    "sin_alpha_o",
    "cos_alpha_o",
    "rho_b",
    "sin_beta_b",
    "cos_beta_b",
    "sin_alpha_b",
    "cos_alpha_b",
    "A_0",
    "A_1",
)
SPEC_ORDER_2D = (
    "v_x",
    "v_y",
    "r",
    "x",
    "y",
    "sin_psi",
    "cos_psi",
    "E_d",
    "E_r",
    "rho_o",
    "sin_alpha_o",
    "cos_alpha_o",
    "rho_b",
    "sin_alpha_b",
    "cos_alpha_b",
    "A_0",
    "A_1",
)


def test_state_names_and_lengths_follow_spec_section_3():
    assert state_names(3) == SPEC_ORDER_3D and len(SPEC_ORDER_3D) == 26
    assert state_names(2) == SPEC_ORDER_2D and len(SPEC_ORDER_2D) == 17
    for scenario, dim, n_state, n_action in (("static2d", 2, 17, 2), ("dynamic3d", 3, 26, 3)):
        env = make_env(scenario, 2, seed=0)
        assert (env.state_dim, env.action_dim) == (n_state, n_action)
        assert tuple(env.state_names) == state_names(dim)
        assert env.reset().shape == (2, n_state)


# 2D cases: vehicle at (10, 25), target (40, 25); (name, heading, obstacles, action, expected flags).
CASES_2D = [
    ("ahead within range", 0.0, [([17.5, 25], 2.0)], [0.0, 0.0], (1, 0)),
    ("beside plus-y", 0.0, [([10, 31], 1.0)], [0.5, -0.3], (1, 0)),
    ("beside minus-y", 0.0, [([10, 19], 1.0)], [0.0, 0.0], (1, 0)),
    ("behind", 0.0, [([4, 25], 1.0)], [-0.2, 0.9], (1, 0)),
    ("out of range", 0.0, [([30, 40], 2.0)], [0.0, 0.0], (0, 0)),
    ("no obstacle", 0.0, [], [1.0, 1.0], (0, 0)),
    ("unsafe area", 0.0, [([14, 25], 1.5)], [0.0, 0.0], (1, 1)),
    ("rotated heading, ahead", 2.0, [([10 + 6 * math.cos(2.0), 25 + 6 * math.sin(2.0)], 1.0)], [0.0, 0.0], (1, 0)),
    ("nearest of several by surface", -1.0, [([18, 25], 1.0), ([10, 34], 4.0), ([30, 5], 2.0)], [0.3, 0.3], (1, 0)),
]

# 3D cases: vehicle at (10, 25, 25), target (40, 25, 25).
CASES_3D = [
    ("ahead within range", 0.0, 0.0, [([17.5, 25, 25], 2.0)], [0.0, 0.0, 0.0], (1, 0)),
    ("beside plus-y", 0.0, 0.0, [([10, 31, 25], 1.0)], [0.5, 0.1, -0.3], (1, 0)),
    ("beside minus-y", 0.0, 0.0, [([10, 19, 25], 1.0)], [0.0, 0.0, 0.0], (1, 0)),
    ("behind", 0.0, 0.0, [([4, 25, 25], 1.0)], [0.0, 0.0, 0.0], (1, 0)),
    ("plus-z", 0.0, 0.0, [([10, 25, 31], 1.0)], [0.0, 0.0, 0.0], (1, 0)),
    ("minus-z, pitched and turned", 0.3, 1.0, [([11, 24, 19], 1.0)], [0.2, -0.4, 0.6], (1, 0)),
    ("out of range", 0.0, 0.0, [([30, 40, 10], 2.0)], [0.0, 0.0, 0.0], (0, 0)),
    ("no obstacle", 0.2, -2.0, [], [1.0, -1.0, 1.0], (0, 0)),
    ("unsafe area", 0.0, 0.0, [([14, 25, 25], 1.5)], [0.0, 0.0, 0.0], (1, 1)),
]


def _check_step(dim, cases):
    if dim == 2:
        lays = [layout(2, [10, 25], heading, obstacles=obs, name=n) for n, heading, obs, _, _ in cases]
        actions = [c[3] for c in cases]
    else:
        lays = [
            layout(3, [10, 25, 25], heading, obstacles=obs, pitch=pitch, name=n)
            for n, pitch, heading, obs, _, _ in cases
        ]
        actions = [c[4] for c in cases]
    env, state0 = env_with_layouts(dim, lays, integration={"control_period": 0.2})  # the cases' "a little" turns
    names = state_names(dim)
    target = [40.0, 25.0] if dim == 2 else [40.0, 25.0, 25.0]
    # the first state: at rest at the start, A = [0, 0]
    for i, lay in enumerate(lays):
        start = lay.start_position + ([lay.start_pitch, lay.start_heading] if dim == 3 else [lay.start_heading])
        obstacles = [(o.center, o.radius) for o in lay.obstacles]
        assert_close_list(state0[i], hand_state(dim, start, [0.0] * len(start), obstacles, target), 1e-9, names)

    action = torch.tensor(actions, dtype=torch.float64)
    state, reward, terminated, truncated, info = env.step(action)
    assert not terminated.any() and not truncated.any()
    for i, (case, lay) in enumerate(zip(cases, lays)):
        flags = case[-1]
        eta, nu = env.eta[i].tolist(), env.nu[i].tolist()
        obstacles = [(o.center, o.radius) for o in lay.obstacles]
        expected = hand_state(dim, eta, nu, obstacles, target)
        assert_close_list(state[i], expected, 1e-9, names)
        assert_close_list(info["final_state"][i], expected, 1e-9, names)
        terms = hand_terms(dim, eta, obstacles, target)
        assert (terms["E_d"], terms["E_r"]) == flags, f"{case[0]}: the test layout does not give the intended flags"
        assert (info["E_d"][i].item(), info["E_r"][i].item()) == flags
        r = hand_reward(dim, terms, actions[i])
        for key in ("r_o", "r_b", "r_e", "r_f"):
            assert info["reward_components"][key][i].item() == pytest.approx(r[key], abs=1e-12), (case[0], key)
        assert reward[i].item() == pytest.approx(r["reward"], abs=1e-12)
        assert info["outcome"][i].item() == 0 and info["episode_length"][i].item() == 1
        assert info["episode_return"][i].item() == pytest.approx(r["reward"], abs=1e-12)
        if obstacles:
            position = eta[:dim]
            clearance = min(math.dist(c, position) - rad for c, rad in obstacles)
            assert info["clearance"][i].item() == pytest.approx(clearance, abs=1e-9)
        else:
            assert info["clearance"][i].item() == math.inf
    return env, state, info


def test_2d_state_and_reward_by_hand():
    env, state, info = _check_step(2, CASES_2D)
    by_name = {c[0]: i for i, c in enumerate(CASES_2D)}
    # out of range and no obstacle: E_d = 0 -> rho_bar_o = 1, alpha_o = pi, r_o = 0 (Eq. (17)-(19), (28))
    for name in ("out of range", "no obstacle"):
        i = by_name[name]
        assert state[i, 7:12].tolist() == pytest.approx([0.0, 0.0, 1.0, 0.0, -1.0], abs=1e-12)
        assert info["reward_components"]["r_o"][i].item() == pytest.approx(0.0, abs=1e-15)
    # beside: sin(alpha_o) = +-1
    assert state[by_name["beside plus-y"], 10].item() > 0.99  # the action turned it a little
    assert state[by_name["beside minus-y"], 10].item() == pytest.approx(-1.0, abs=1e-9)  # at rest
    assert state[by_name["behind"], 11].item() < -0.99
    # unsafe area: zeta_oe = zeta_os + zeta_ou = 0.03 (Eq. (27))
    i = by_name["unsafe area"]
    obstacle_sum = (1 - state[i, 9].item()) + (1 - abs(math.atan2(state[i, 10].item(), state[i, 11].item())) / math.pi)
    assert info["reward_components"]["r_o"][i].item() == pytest.approx(-0.03 * obstacle_sum, abs=1e-12)
    assert ZETA_OS + ZETA_OU == pytest.approx(0.03)
    # rho_bar_b = distance to the target centre / (sqrt(50^2 + 50^2) - phi_b), Eq. (22)
    i = by_name["out of range"]
    rho_b = math.dist(env.eta[i, :2].tolist(), [40.0, 25.0])
    assert state[i, 12].item() == pytest.approx(rho_b / (math.sqrt(2) * AREA - PHI_B), abs=1e-12)
    # the "nearest of several" case picks the big obstacle on the +y side (surface 5 vs 7)
    i = by_name["nearest of several by surface"]
    assert state[i, 9].item() == pytest.approx(
        (math.dist(env.eta[i, :2].tolist(), [10, 34]) - 4 - RHO_C) / (RHO_MAX - RHO_C), abs=1e-9
    )


def test_3d_state_and_reward_by_hand():
    env, state, info = _check_step(3, CASES_3D)
    by_name = {c[0]: i for i, c in enumerate(CASES_3D)}
    for name in ("out of range", "no obstacle"):
        i = by_name[name]
        # E_d, E_r, rho_bar_o, sin/cos beta_o (beta_o = pi/2), sin/cos alpha_o (alpha_o = pi)
        assert state[i, 12:19].tolist() == pytest.approx([0.0, 0.0, 1.0, 1.0, 0.0, 0.0, -1.0], abs=1e-12)
        assert info["reward_components"]["r_o"][i].item() == pytest.approx(0.0, abs=1e-15)
    assert state[by_name["plus-z"], 15].item() == pytest.approx(1.0, abs=1e-9)  # sin(beta_o) = 1, at rest
    i = by_name["out of range"]
    rho_b = math.dist(env.eta[i, :3].tolist(), [40.0, 25.0, 25.0])
    assert state[i, 19].item() == pytest.approx(rho_b / (math.sqrt(3) * AREA - PHI_B), abs=1e-12)
    i = by_name["unsafe area"]
    assert state[i, 13].item() == 1.0


def test_float32_default_dtype_matches_hand_formulas():
    lays = [layout(2, [10, 25], 0.5, obstacles=[([15, 27], 1.0)]), layout(2, [20, 20], -2.0)]
    env = make_env("static2d", 2, seed=0)
    assert env.reset(layouts=lays).dtype == torch.float32
    state, reward, *_, info = env.step(torch.tensor([[0.4, -0.2], [1.0, 0.0]]))
    for i, lay in enumerate(lays):
        obstacles = [(o.center, o.radius) for o in lay.obstacles]
        expected = hand_state(2, env.eta[i].tolist(), env.nu[i].tolist(), obstacles, [40.0, 25.0])
        assert_close_list(state[i], expected, atol=2e-6)


def test_reward_terms_are_signed_as_in_the_paper():
    """r_b <= 0, r_e <= 0, r_o <= 0 while not colliding, and r_f = 0.001 while running."""
    lays = [layout(2, [10, 25], 0.0, obstacles=[([14, 25], 1.5)]), layout(2, [10, 25], 0.0)]
    env, _ = env_with_layouts(2, lays)
    _, _, _, _, info = env.step(torch.tensor([[1.0, -1.0], [0.0, 0.0]], dtype=torch.float64))
    comp = info["reward_components"]
    assert bool((comp["r_b"] < 0).all()) and bool((comp["r_o"] <= 0).all())
    assert comp["r_e"].tolist() == pytest.approx([-0.02, 0.0], abs=1e-15)  # -0.01 (1 + 1), Eq. (30)
    assert comp["r_f"].tolist() == pytest.approx([0.001, 0.001], abs=1e-15)
