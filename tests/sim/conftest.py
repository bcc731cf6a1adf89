"""Shared helpers of the simulator tests: Table 2 / Sec. 3 constants written out, layout builders,
and hand formulas of Eq. (5)-(8), (11)-(24) and (26)-(32) in plain Python floats.

The hand formulas deliberately do not call etsac: they are the paper's equations typed again, so
that a test compares the simulator with an independent computation.
"""

from __future__ import annotations

import math

import pytest
import torch

from etsac.sim import Layout, Obstacle, make_env

torch.set_num_threads(1)

# Table 2 and Sec. 3 of the paper, as literals (SPEC sections 1-5).
AREA = 50.0  # x_max = y_max = z_max
V_MAX, Q_MAX, R_MAX = 3.0, 0.3, 1.0
TAU_MAX = 100.0
RHO_MAX, RHO_C, RHO_S = 7.0, 1.0, 3.0
PHI_B = 2.0
ZETA_OS, ZETA_OU, ZETA_B, ZETA_E = 0.02, 0.01, 0.01, 0.01
R_F = {(0, 0): 0.001, (0, 1): -1.0, (1, 0): -1.0, (1, 1): 1.0}

SCENARIO_OF_DIM = {2: "static2d", 3: "static3d"}


# ----------------------------------------------------------------------------------- layouts
def layout(
    dim: int,
    start,
    heading: float = 0.0,
    target=None,
    obstacles=(),
    pitch: float = 0.0,
    target_radius: float = PHI_B,
    name: str = "test",
) -> Layout:
    """A Layout from short arguments; ``obstacles`` holds (center, radius) or (center, radius, velocity)."""
    if target is None:
        target = [40.0, 25.0] if dim == 2 else [40.0, 25.0, 25.0]
    obs = []
    for entry in obstacles:
        center, radius = entry[0], entry[1]
        velocity = list(entry[2]) if len(entry) > 2 and entry[2] is not None else None
        obs.append(Obstacle(list(map(float, center)), float(radius), velocity))
    return Layout(
        name=name,
        dim=dim,
        start_position=list(map(float, start)),
        start_heading=heading,
        target_center=list(map(float, target)),
        target_radius=target_radius,
        start_pitch=pitch,
        obstacles=obs,
    )


def env_with_layouts(dim: int, layouts, dtype=torch.float64, scenario=None, **overrides):
    """An environment of len(layouts) vehicles reset to the given explicit layouts."""
    env = make_env(scenario or SCENARIO_OF_DIM[dim], num_envs=len(layouts), seed=0, dtype=dtype, **overrides)
    state = env.reset(layouts=list(layouts))
    return env, state


# ------------------------------------------------------------------------ hand formulas
def t1_matrix(theta: float, psi: float):
    """T1(theta, psi), the upper-left block of Eq. (2), as nested lists (row-major)."""
    ct, st, cp, sp = math.cos(theta), math.sin(theta), math.cos(psi), math.sin(psi)
    return [[ct * cp, -sp, st * cp], [ct * sp, cp, st * sp], [-st, 0.0, ct]]


def hand_geometry(position, theta: float, psi: float, point):
    """(rho, beta, alpha) of Eq. (5)-(8) by hand; 2D when len(position) == 2 (beta is None)."""
    if len(position) == 2:
        position, point = list(position) + [0.0], list(point) + [0.0]
        theta, two_d = 0.0, True
    else:
        two_d = False
    delta = [p - q for p, q in zip(point, position)]
    t1 = t1_matrix(theta, psi)
    body = [sum(t1[row][col] * delta[row] for row in range(3)) for col in range(3)]  # Eq. (5): T1^T delta
    x_r, y_r, z_r = body
    rho = math.sqrt(x_r**2 + y_r**2 + z_r**2)  # Eq. (6)
    beta = math.atan2(z_r, math.sqrt(x_r**2 + y_r**2))  # Eq. (7)
    alpha = math.atan2(y_r, x_r)  # Eq. (8)
    return rho, (None if two_d else beta), alpha


def split_pose(dim: int, eta):
    """(position, theta, psi) from a pose list [x, y, z, theta, psi] or [x, y, psi]."""
    eta = [float(v) for v in eta]
    if dim == 3:
        return eta[:3], eta[3], eta[4]
    return eta[:2], 0.0, eta[2]


def hand_terms(dim: int, eta, obstacles, target_center, target_radius=PHI_B):
    """Event flags and the obstacle/target terms of Eq. (16)-(23) for one vehicle.

    ``obstacles``: list of (center, radius) at the time of the state.
    """
    position, theta, psi = split_pose(dim, eta)
    best = None
    for center, radius in obstacles:  # nearest by surface distance rho - phi_o
        rho, beta, alpha = hand_geometry(position, theta, psi, center)
        if best is None or rho - radius < best[0] - best[1]:
            best = (rho, radius, beta, alpha)
    if best is None:
        e_d, e_r = 0.0, 0.0
    else:
        rho, phi, beta, alpha = best
        e_d = 1.0 if rho <= phi + RHO_MAX else 0.0  # Eq. (16)
        e_r = 1.0 if rho - phi - RHO_C <= RHO_S else 0.0  # Eq. (26)
    if e_d:
        rho_o = rho - phi - RHO_C  # Eq. (17), E_d = 1
        beta_o, alpha_o = beta, alpha  # Eq. (18)-(19)
    else:
        rho_o = RHO_MAX - RHO_C  # Eq. (17), E_d = 0
        beta_o, alpha_o = math.pi / 2, math.pi
    rho_bar_o = rho_o / (RHO_MAX - RHO_C)  # Eq. (20)
    rho_b, beta_b, alpha_b = hand_geometry(position, theta, psi, target_center)
    diagonal = math.sqrt(dim * AREA**2)  # sqrt(x_max^2 + y_max^2 (+ z_max^2))
    rho_bar_b = rho_b / (diagonal - target_radius)  # Eq. (22), phi_b outside the root
    return {
        "E_d": e_d,
        "E_r": e_r,
        "rho_bar_o": rho_bar_o,
        "beta_o": beta_o if dim == 3 else None,
        "alpha_o": alpha_o,
        "rho_bar_b": rho_bar_b,
        "beta_b": beta_b,
        "alpha_b": alpha_b,
        "rho_b": rho_b,
    }


def hand_state(dim: int, eta, nu, obstacles, target_center, flags_a=(0, 0), target_radius=PHI_B):
    """The state of Eq. (24) in SPEC section 3's order, as a list of floats."""
    position, theta, psi = split_pose(dim, eta)
    nu = [float(v) for v in nu]
    k = hand_terms(dim, eta, obstacles, target_center, target_radius)
    if dim == 3:
        u, v, w, q, r = nu
        t1 = t1_matrix(theta, psi)
        vx, vy, vz = (sum(t1[row][col] * (u, v, w)[col] for col in range(3)) / V_MAX for row in range(3))
        return [
            vx,
            vy,
            vz,
            q / Q_MAX,
            r / R_MAX,
            position[0] / AREA,
            position[1] / AREA,
            position[2] / AREA,
            math.sin(theta),
            math.cos(theta),
            math.sin(psi),
            math.cos(psi),
            k["E_d"],
            k["E_r"],
            k["rho_bar_o"],
            math.sin(k["beta_o"]),
            math.cos(k["beta_o"]),
            math.sin(k["alpha_o"]),
            math.cos(k["alpha_o"]),
            k["rho_bar_b"],
            math.sin(k["beta_b"]),
            math.cos(k["beta_b"]),
            math.sin(k["alpha_b"]),
            math.cos(k["alpha_b"]),
            float(flags_a[0]),
            float(flags_a[1]),
        ]
    u, v, r = nu
    vx = (math.cos(psi) * u - math.sin(psi) * v) / V_MAX  # Eq. (11)-(12), theta = w = 0
    vy = (math.sin(psi) * u + math.cos(psi) * v) / V_MAX
    return [
        vx,
        vy,
        r / R_MAX,
        position[0] / AREA,
        position[1] / AREA,
        math.sin(psi),
        math.cos(psi),
        k["E_d"],
        k["E_r"],
        k["rho_bar_o"],
        math.sin(k["alpha_o"]),
        math.cos(k["alpha_o"]),
        k["rho_bar_b"],
        math.sin(k["alpha_b"]),
        math.cos(k["alpha_b"]),
        float(flags_a[0]),
        float(flags_a[1]),
    ]


def hand_reward(dim: int, terms: dict, action, flags_a=(0, 0)):
    """r_o, r_b, r_e, r_f of Eq. (27)-(31) and their sum, Eq. (32)."""
    zeta_oe = ZETA_OS + terms["E_r"] * ZETA_OU  # Eq. (27)
    obstacle = (1 - terms["rho_bar_o"]) + (1 - abs(terms["alpha_o"]) / math.pi)
    target = terms["rho_bar_b"] + abs(terms["alpha_b"]) / math.pi
    if dim == 3:
        obstacle += 1 - 2 * abs(terms["beta_o"]) / math.pi
        target += 2 * abs(terms["beta_b"]) / math.pi
    r_o = -zeta_oe * obstacle  # Eq. (28)
    r_b = -ZETA_B * target  # Eq. (29)
    r_e = -ZETA_E * sum(float(a) ** 2 for a in action)  # Eq. (30), action = tau / tau_max
    r_f = R_F[(int(flags_a[0]), int(flags_a[1]))]  # Eq. (31)
    return {"r_o": r_o, "r_b": r_b, "r_e": r_e, "r_f": r_f, "reward": r_o + r_b + r_e + r_f}


def pose_from_state(dim: int, state):
    """Recover the pose [x, y, (z, theta,) psi] from a state row (Eq. (14)-(15) inverted)."""
    s = [float(v) for v in state]
    if dim == 3:
        return [s[5] * AREA, s[6] * AREA, s[7] * AREA, math.atan2(s[8], s[9]), math.atan2(s[10], s[11])]
    return [s[3] * AREA, s[4] * AREA, math.atan2(s[5], s[6])]


def obstacles_of(env, i: int):
    """[(center, radius)] of the active obstacles of vehicle i, as floats, from env.scene."""
    sc = env.scene
    out = []
    for k in range(sc.obstacle_radius.shape[1]):
        if bool(sc.obstacle_active[i, k]):
            out.append((sc.obstacle_center[i, k].tolist(), float(sc.obstacle_radius[i, k])))
    return out


def assert_close_list(actual, expected, atol=1e-9, names=None):
    """Elementwise comparison with a message naming the first mismatching entry."""
    actual = [float(v) for v in actual]
    assert len(actual) == len(expected), (len(actual), len(expected))
    for j, (a, e) in enumerate(zip(actual, expected)):
        label = names[j] if names else j
        assert abs(a - e) <= atol, f"entry {label}: got {a}, expected {e}"


@pytest.fixture
def rng():
    """A seeded torch.Generator for test inputs."""
    return torch.Generator().manual_seed(1234)
