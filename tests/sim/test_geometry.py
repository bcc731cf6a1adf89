"""Eq. (4)-(8): distance rho, relative pitch beta and relative yaw alpha of a point, by hand.

Sign conventions come from T1 of Eq. (2): with theta = psi = 0 the body x axis is the earth x axis,
body y is earth y, body z is earth z; a positive pitch theta tips the body x axis towards -z
(z_dot = -sin(theta) u). alpha > 0 means the point lies on the body's +y side, beta > 0 on its
+z side.
"""

from __future__ import annotations

import math

import pytest
import torch

from etsac.sim.sensing.geometry import Attitude, nearest_obstacle, relative_geometry, to_body_frame

from .conftest import hand_geometry

PI = math.pi
P3 = [10.0, 20.0, 30.0]  # the vehicle's position in the 3D cases


def _columns(values):
    return tuple(torch.tensor([float(v)], dtype=torch.float64) for v in values)


def _check_sines(b):
    """The Bearing's sines and cosines are those of its angles (the state uses them, Eq. (21)/(23))."""
    assert b.sin_alpha.item() == pytest.approx(math.sin(b.alpha.item()), abs=1e-12)
    assert b.cos_alpha.item() == pytest.approx(math.cos(b.alpha.item()), abs=1e-12)
    if b.beta is not None:
        assert b.sin_beta.item() == pytest.approx(math.sin(b.beta.item()), abs=1e-12)
        assert b.cos_beta.item() == pytest.approx(math.cos(b.beta.item()), abs=1e-12)


def _geometry_3d(position, theta, psi, point):
    attitude = Attitude.of(*_columns([theta, psi]))
    b = relative_geometry(_columns(position), attitude, _columns(point))
    _check_sines(b)
    return b.rho.item(), b.beta.item(), b.alpha.item()


def _geometry_2d(position, psi, point):
    b = relative_geometry(_columns(position), Attitude.of(None, *_columns([psi])), _columns(point))
    assert b.beta is None and b.sin_beta is None
    _check_sines(b)
    return b.rho.item(), b.alpha.item()


def _offset(d):
    return [p + q for p, q in zip(P3, d)]


c30, s30 = math.sqrt(3) / 2, 0.5
CASES_3D = [
    # (name, theta, psi, offset of the point from the vehicle, rho, beta, alpha)
    ("ahead", 0.0, 0.0, [5, 0, 0], 5.0, 0.0, 0.0),
    ("plus-y side", 0.0, 0.0, [0, 4, 0], 4.0, 0.0, PI / 2),
    ("minus-y side", 0.0, 0.0, [0, -4, 0], 4.0, 0.0, -PI / 2),
    ("behind", 0.0, 0.0, [-3, 0, 0], 3.0, 0.0, PI),
    ("plus-z (above in this frame)", 0.0, 0.0, [0, 0, 6], 6.0, PI / 2, 0.0),
    ("minus-z", 0.0, 0.0, [0, 0, -6], 6.0, -PI / 2, 0.0),
    ("ahead and up 45 deg", 0.0, 0.0, [3, 0, 3], 3 * math.sqrt(2), PI / 4, 0.0),
    ("ahead-left 45 deg", 0.0, 0.0, [2, 2, 0], 2 * math.sqrt(2), 0.0, PI / 4),
    # heading 90 deg: body x is earth +y, body y is earth -x
    ("heading 90, ahead", 0.0, PI / 2, [0, 5, 0], 5.0, 0.0, 0.0),
    ("heading 90, point at earth -x", 0.0, PI / 2, [-5, 0, 0], 5.0, 0.0, PI / 2),
    ("heading 90, point at earth +x", 0.0, PI / 2, [5, 0, 0], 5.0, 0.0, -PI / 2),
    ("heading 90, behind", 0.0, PI / 2, [0, -5, 0], 5.0, 0.0, PI),
    ("heading -135, ahead", 0.0, -3 * PI / 4, [-2, -2, 0], 2 * math.sqrt(2), 0.0, 0.0),
    # pitch 30 deg: the body x axis is [cos30 cos psi, cos30 sin psi, -sin30]
    ("pitch 30, along the nose", PI / 6, 0.0, [4 * c30, 0, -4 * s30], 4.0, 0.0, 0.0),
    ("pitch 30, earth +x", PI / 6, 0.0, [4, 0, 0], 4.0, PI / 6, 0.0),  # z_r = sin30 * 4 > 0
    ("pitch 30, earth +z", PI / 6, 0.0, [0, 0, 4], 4.0, PI / 3, PI),  # x_r = -2 (behind), z_r = 4 cos30
    ("pitch 30 heading 90, along the nose", PI / 6, PI / 2, [0, 4 * c30, -4 * s30], 4.0, 0.0, 0.0),
    ("pitch -30, earth +x", -PI / 6, 0.0, [4, 0, 0], 4.0, -PI / 6, 0.0),
]


@pytest.mark.parametrize("name,theta,psi,offset,rho,beta,alpha", CASES_3D, ids=[c[0] for c in CASES_3D])
def test_3d_cases_by_hand(name, theta, psi, offset, rho, beta, alpha):
    got_rho, got_beta, got_alpha = _geometry_3d(P3, theta, psi, _offset(offset))
    assert got_rho == pytest.approx(rho, abs=1e-12)
    assert got_beta == pytest.approx(beta, abs=1e-12)
    if abs(alpha) == PI:  # (-pi, pi] in exact arithmetic; rounding may land on either side
        assert abs(got_alpha) == pytest.approx(PI, abs=1e-12)
    else:
        assert got_alpha == pytest.approx(alpha, abs=1e-12)
    # and the independent hand formula of conftest agrees
    h_rho, h_beta, h_alpha = hand_geometry(P3, theta, psi, _offset(offset))
    assert (h_rho, h_beta) == (pytest.approx(rho, abs=1e-12), pytest.approx(beta, abs=1e-12))


def test_behind_exactly_is_plus_pi():
    # atan2 returns values in (-pi, pi]: a point exactly behind (y_r = +0) gives +pi
    assert _geometry_3d(P3, 0.0, 0.0, _offset([-3, 0, 0]))[2] == PI
    assert _geometry_2d([5.0, 5.0], 0.0, [1.0, 5.0])[1] == PI


CASES_2D = [
    ("ahead", 0.0, [3, 0], 3.0, 0.0),
    ("plus-y side", 0.0, [0, 2], 2.0, PI / 2),
    ("minus-y side", 0.0, [0, -2], 2.0, -PI / 2),
    ("heading 45, ahead", PI / 4, [3, 3], 3 * math.sqrt(2), 0.0),
    ("heading 45, earth +y", PI / 4, [0, 2], 2.0, PI / 4),
    ("heading 45, earth -x +y", PI / 4, [-1, 1], math.sqrt(2), PI / 2),
    ("heading 45, earth +x", PI / 4, [2, 0], 2.0, -PI / 4),
    ("heading 180, earth +x is behind", PI, [4, 0], 4.0, PI),
    ("heading -90, earth +x", -PI / 2, [4, 0], 4.0, PI / 2),
    ("heading 30, 3-4-5 point", PI / 6, [4 * c30 - 3 * s30, 4 * s30 + 3 * c30], 5.0, math.atan2(3, 4)),
]


@pytest.mark.parametrize("name,psi,offset,rho,alpha", CASES_2D, ids=[c[0] for c in CASES_2D])
def test_2d_alpha_by_hand(name, psi, offset, rho, alpha):
    position = [20.0, 30.0]
    point = [position[0] + offset[0], position[1] + offset[1]]
    got_rho, got_alpha = _geometry_2d(position, psi, point)
    assert got_rho == pytest.approx(rho, abs=1e-12)
    if abs(alpha) == PI:
        assert abs(got_alpha) == pytest.approx(PI, abs=1e-12)
    else:
        assert got_alpha == pytest.approx(alpha, abs=1e-12)


def test_body_frame_rotation_is_t1_transpose_and_keeps_norm(rng):
    n = 32
    delta = 10 * torch.randn(n, 3, generator=rng, dtype=torch.float64)
    theta = 1.2 * (2 * torch.rand(n, generator=rng, dtype=torch.float64) - 1)
    psi = PI * (2 * torch.rand(n, generator=rng, dtype=torch.float64) - 1)
    body = torch.stack(to_body_frame(delta.unbind(-1), Attitude.of(theta, psi)), dim=-1)
    torch.testing.assert_close(body.norm(dim=-1), delta.norm(dim=-1))
    for i in range(4):
        expected = hand_geometry([0.0, 0.0, 0.0], float(theta[i]), float(psi[i]), delta[i].tolist())
        _, beta, alpha = _geometry_3d([0.0, 0.0, 0.0], float(theta[i]), float(psi[i]), delta[i].tolist())
        assert beta == pytest.approx(expected[1], abs=1e-12) and alpha == pytest.approx(expected[2], abs=1e-12)
    # 2D is 3D with theta = 0 and no z
    body2 = to_body_frame(delta[:, :2].unbind(-1), Attitude.of(None, psi))
    flat = to_body_frame(
        (delta[:, 0], delta[:, 1], torch.zeros(n, dtype=torch.float64)),
        Attitude.of(torch.zeros(n, dtype=torch.float64), psi),
    )
    torch.testing.assert_close(torch.stack(body2, -1), torch.stack(flat[:2], -1))
    torch.testing.assert_close(flat[2], torch.zeros(n, dtype=torch.float64))


def test_relative_geometry_is_batched():
    position = (
        torch.tensor([10.0, 0.0, 7.0], dtype=torch.float64),
        torch.tensor([10.0, 0.0, 7.0], dtype=torch.float64),
    )
    psi = torch.tensor([0.0, PI / 2, -PI / 2], dtype=torch.float64)
    point = (torch.tensor([13.0, 5.0, 7.0], dtype=torch.float64), torch.tensor([10.0, 0.0, 9.0], dtype=torch.float64))
    b = relative_geometry(position, Attitude.of(None, psi), point)
    torch.testing.assert_close(b.rho, torch.tensor([3.0, 5.0, 2.0], dtype=torch.float64))
    torch.testing.assert_close(b.alpha, torch.tensor([0.0, -PI / 2, PI], dtype=torch.float64), atol=1e-12, rtol=0)


def test_point_straight_above_uses_atan2_zero_zero():
    # x_r = y_r = 0: alpha = atan2(0, 0) = 0, beta = pi/2; the sines and cosines agree
    rho, beta, alpha = _geometry_3d(P3, 0.0, 1.0, _offset([0, 0, 2]))
    assert (rho, beta, alpha) == (pytest.approx(2.0), pytest.approx(PI / 2), 0.0)


def _nearest(position, theta, psi, center, radius, active, moving, rho_c=1.0):
    """nearest_obstacle for one vehicle (theta None in 2D); center (K, d), the rest (K,) lists."""
    (psi_column,) = _columns([psi])
    attitude = Attitude.of(None if theta is None else _columns([theta])[0], psi_column)
    return nearest_obstacle(
        _columns(position),
        attitude,
        torch.tensor([center], dtype=torch.float64),
        torch.tensor([radius], dtype=torch.float64),
        torch.tensor([active]),
        torch.tensor([moving]),
        rho_c,
    )


def test_nearest_obstacle_is_nearest_by_surface_and_skips_empty_slots():
    # Vehicle at the origin heading +x. Obstacle 0: centre 6 m ahead, radius 1 (surface 5).
    # Obstacle 1: centre 8 m on the +y side, radius 4 (surface 4): nearer by surface, farther by centre.
    # Slot 2 is empty but would be nearest.
    center = [[6.0, 0.0, 0.0], [0.0, 8.0, 0.0], [0.5, 0.0, 0.0]]
    near = _nearest([0, 0, 0], 0.0, 0.0, center, [1.0, 4.0, 0.0], [True, True, False], [False, True, False])
    assert near.index.item() == 1 and near.radius.item() == pytest.approx(4.0)
    assert near.surface.item() == pytest.approx(4.0) and near.bearing.rho.item() == pytest.approx(8.0)
    assert near.bearing.alpha.item() == pytest.approx(PI / 2) and near.bearing.beta.item() == pytest.approx(0.0)
    _check_sines(near.bearing)
    assert not near.hit_static.item() and not near.hit_moving.item()
    # no active obstacle at all: infinite surface distance, no collision
    none = _nearest([0, 0, 0], 0.0, 0.0, center, [1.0, 4.0, 0.0], [False] * 3, [False] * 3)
    assert none.surface.item() == math.inf and not none.hit_static.item()


@pytest.mark.parametrize(
    "surfaces,moving,hit_static,hit_moving",
    [
        ([1.0, 5.0], [False, True], True, False),  # rho = phi_o + rho_c exactly: a collision (<=)
        ([1.0 + 1e-9, 5.0], [False, True], False, False),
        ([5.0, 0.5], [False, True], False, True),
        ([0.5, 0.2], [False, True], True, True),  # both reported; the terminal precedence picks static
        ([0.5, 0.2], [True, False], True, True),
    ],
)
def test_collision_tests_of_every_obstacle(surfaces, moving, hit_static, hit_moving):
    # 2D, vehicle at (20, 20); obstacle k of radius 2 on the x axis at distance 2 + surfaces[k]
    center = [[20.0 + 2.0 + surfaces[0], 20.0], [20.0 - 2.0 - surfaces[1], 20.0]]
    near = _nearest([20.0, 20.0], None, 0.3, center, [2.0, 2.0], [True, True], moving)
    assert (near.hit_static.item(), near.hit_moving.item()) == (hit_static, hit_moving)
    assert near.surface.item() == pytest.approx(min(surfaces), abs=1e-12)
