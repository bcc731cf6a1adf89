"""The beam range sensor (``etsac.sim.sensing.beams``): hand-computed intersections, frames, batching,
the fan / grid layout and the config's checks."""

from __future__ import annotations

import math

import pytest
import torch

from etsac.sim import scenario_config
from etsac.sim.config.beams import BeamConfig
from etsac.sim.sensing.beams import (
    beam_angles,
    beam_basis,
    beam_ranges,
    earth_directions,
    obstacle_ranges,
    wall_ranges,
)
from etsac.sim.sensing.geometry import Attitude, relative_geometry

from .conftest import AREA, RHO_MAX, t1_matrix

F64 = torch.float64


def _read(position, obstacles, angles, heading=0.0, pitch=None, rho_max=50.0, walls=None):
    """Readings (K,) of one vehicle at ``position`` with body-frame beams ``angles`` [(alpha, beta)] or
    [alpha] (2D), among ``obstacles`` [(center, radius)] or [(center, radius, active)]."""
    dim = len(position)
    alpha = torch.tensor([a[0] if dim == 3 else a for a in angles], dtype=F64)
    beta = torch.tensor([a[1] for a in angles], dtype=F64) if dim == 3 else None
    center = torch.tensor([[list(o[0]) for o in obstacles]], dtype=F64).reshape(1, len(obstacles), dim)
    radius = torch.tensor([[float(o[1]) for o in obstacles]], dtype=F64).reshape(1, len(obstacles))
    active = torch.tensor([[bool(o[2]) if len(o) > 2 else True for o in obstacles]]).reshape(1, len(obstacles))
    theta = torch.tensor([pitch], dtype=F64) if dim == 3 else None
    attitude = Attitude.of(theta, torch.tensor([heading], dtype=F64))
    body = beam_basis(alpha, beta)[None]
    p = torch.tensor([list(map(float, position))], dtype=F64)
    return beam_ranges(p, attitude, body, center, radius, active, rho_max, walls)[0]


def test_a_beam_straight_at_a_circle_reads_distance_minus_radius():
    got = _read([10.0, 25.0], [([20.0, 25.0], 2.0)], [0.0])
    assert float(got[0]) == pytest.approx(8.0, abs=1e-12)


def test_tangent_ray_hits_at_the_touching_point_and_a_ray_just_off_misses():
    # from the origin along +x, a circle of radius 1 centred 1 m off the beam touches it at x = 5
    assert float(_read([0.0, 0.0], [([5.0, 1.0], 1.0)], [0.0])[0]) == pytest.approx(5.0, abs=1e-12)
    assert float(_read([0.0, 0.0], [([5.0, 1.0 + 1e-6], 1.0)], [0.0], rho_max=50.0)[0]) == 50.0
    # a nearly tangent ray far away: the stable form keeps the first hit exact to ~1e-9
    far = _read([0.0, 0.0], [([400.0, 1.0 - 1e-6], 1.0)], [0.0], rho_max=1000.0)[0]
    exact = 400.0 - math.sqrt(1.0 - (1.0 - 1e-6) ** 2)
    assert float(far) == pytest.approx(exact, abs=1e-9)


def test_a_miss_an_obstacle_behind_and_one_beyond_range_read_rho_max():
    circle = [([20.0, 25.0], 2.0)]
    assert float(_read([10.0, 25.0], circle, [math.pi / 2])[0]) == 50.0  # sideways: a miss
    behind = _read([10.0, 25.0], [([5.0, 25.0], 1.0)], [0.0, -math.pi])  # ahead, then astern
    assert float(behind[0]) == 50.0 and float(behind[1]) == pytest.approx(4.0, abs=1e-12)
    assert float(_read([10.0, 25.0], circle, [0.0], rho_max=RHO_MAX)[0]) == RHO_MAX  # 8 m > 7 m: no echo


def test_inactive_slots_are_never_hit_and_the_nearest_surface_wins():
    got = _read([10.0, 25.0], [([13.0, 25.0], 1.0, False), ([20.0, 25.0], 2.0), ([16.0, 25.0], 1.0)], [0.0])
    assert float(got[0]) == pytest.approx(5.0, abs=1e-12)


def test_a_vehicle_inside_an_obstacle_reads_zero():
    assert float(_read([10.0, 25.0], [([10.5, 25.0], 2.0)], [math.pi / 3])[0]) == 0.0


def test_beams_turn_with_the_heading():
    # heading +90 deg: straight ahead is +y; a beam at body azimuth -90 deg points along +x
    obstacles = [([10.0, 30.0], 1.0), ([14.0, 25.0], 1.0)]
    got = _read([10.0, 25.0], obstacles, [0.0, -math.pi / 2, math.pi / 2], heading=math.pi / 2)
    assert got.tolist() == pytest.approx([4.0, 3.0, 50.0], abs=1e-12)


def test_walls_from_the_boundary_and_inside():
    walls = (AREA, AREA)
    # on the boundary x = 0, heading +x: astern reads 0, ahead the far wall clipped at rho_max, up 25 m
    got = _read([0.0, 25.0], [([40.0, 40.0], 1.0)], [0.0, -math.pi, math.pi / 2], rho_max=30.0, walls=walls)
    assert got.tolist() == pytest.approx([30.0, 0.0, 25.0], abs=1e-12)
    # 3 m from the wall x = 0, looking back at 45 deg: 3 / cos(45 deg)
    got = _read([3.0, 25.0], [([40.0, 40.0], 1.0)], [-3 * math.pi / 4], rho_max=RHO_MAX, walls=walls)
    assert float(got[0]) == pytest.approx(3.0 * math.sqrt(2.0), abs=1e-12)
    # without walls the same beam sees nothing
    assert float(_read([3.0, 25.0], [([40.0, 40.0], 1.0)], [-3 * math.pi / 4], rho_max=RHO_MAX)[0]) == RHO_MAX
    # 3D: the floor z = 0 straight below a level vehicle (elevation -90 deg), 4 m down
    got = _read([25.0, 25.0, 4.0], [([40.0, 40.0, 40.0], 1.0)], [(0.0, -math.pi / 2)], pitch=0.0, walls=(AREA,) * 3)
    assert float(got[0]) == pytest.approx(4.0, abs=1e-12)


def test_wall_ranges_of_a_vehicle_outside_the_area_are_zero_where_it_points_out():
    p = torch.tensor([[-1.0, 25.0]], dtype=F64)
    d = torch.tensor([[[-1.0, 0.0], [1.0, 0.0]]], dtype=F64)
    assert wall_ranges(p, d, (AREA, AREA))[0].tolist() == [0.0, 51.0]


def test_3d_a_sphere_at_elevation_is_read_on_the_beam_of_its_bearing():
    # level, heading +x: a sphere 10 m away at 30 deg elevation, on the beam (alpha 0, beta 30 deg)
    beta = math.radians(30.0)
    centre = [10.0 + 10.0 * math.cos(beta), 25.0, 25.0 + 10.0 * math.sin(beta)]
    got = _read([10.0, 25.0, 25.0], [(centre, 2.0)], [(0.0, beta), (0.0, 0.0), (0.0, -beta)], pitch=0.0)
    assert got.tolist() == pytest.approx([8.0, 50.0, 50.0], abs=1e-12)


def test_3d_beam_frames_follow_eq5_with_pitch_and_yaw():
    """A sphere placed anywhere is hit at rho - radius by the beam at its Eq. (5)-(8) bearing."""
    position, theta, psi = [20.0, 22.0, 27.0], 0.4, -2.1
    centre = [26.0, 17.0, 31.0]
    seen = relative_geometry(
        tuple(torch.tensor([v], dtype=F64) for v in position),
        Attitude.of(torch.tensor([theta], dtype=F64), torch.tensor([psi], dtype=F64)),
        tuple(torch.tensor([v], dtype=F64) for v in centre),
    )
    angles = [(float(seen.alpha[0]), float(seen.beta[0]))]
    got = _read(position, [(centre, 1.5)], angles, heading=psi, pitch=theta)
    assert float(got[0]) == pytest.approx(float(seen.rho[0]) - 1.5, abs=1e-9)
    # and the earth-frame direction is T1(theta, psi) times the body direction (Eq. (2)'s block)
    body = beam_basis(torch.tensor([0.3], dtype=F64), torch.tensor([-0.2], dtype=F64))[None]  # (1, 1, 3, 3)
    attitude = Attitude.of(torch.tensor([theta], dtype=F64), torch.tensor([psi], dtype=F64))
    earth = earth_directions(body, attitude)[0, 0]
    t1 = t1_matrix(theta, psi)
    for row in range(3):  # each basis vector, the direction first
        hand = [sum(t1[r][c] * float(body[0, 0, row, c]) for c in range(3)) for r in range(3)]
        assert earth[row].tolist() == pytest.approx(hand, abs=1e-12)
    torch.testing.assert_close(earth @ earth.T, torch.eye(3, dtype=F64))  # still orthonormal


def test_fan_and_grid_layouts():
    alpha, beta = beam_angles(BeamConfig(count=4, fov_deg=360.0))
    assert [math.degrees(a) for a in alpha] == pytest.approx([-180.0, -90.0, 0.0, 90.0])
    assert beta == [0.0] * 4
    alpha, _ = beam_angles(BeamConfig(count=3, fov_deg=90.0))
    assert [math.degrees(a) for a in alpha] == pytest.approx([-45.0, 0.0, 45.0])
    assert beam_angles(BeamConfig(count=1, fov_deg=90.0))[0] == [0.0]
    alpha, beta = beam_angles(BeamConfig(count=2, fov_deg=60.0, elevation_count=3, elevation_fov_deg=40.0))
    assert [math.degrees(a) for a in alpha] == pytest.approx([-30.0, 30.0] * 3)  # beam k = e * count + a
    assert [math.degrees(b) for b in beta] == pytest.approx([-20.0, -20.0, 0.0, 0.0, 20.0, 20.0])
    # the shipped defaults: a 32-beam fan all round in 2D, a 7 x 7 grid over 120 x 120 deg in 3D
    assert scenario_config("static2d").sensing.beams.num_beams == 32
    grid = scenario_config("dynamic3d").sensing.beams
    assert (grid.count, grid.elevation_count, grid.fov_deg, grid.elevation_fov_deg) == (7, 7, 120.0, 120.0)
    assert not grid.enabled and grid.walls
    assert 0.0 in beam_angles(grid)[0] and 0.0 in beam_angles(grid)[1]  # a beam straight ahead


def test_batched_equals_one_by_one():
    generator = torch.Generator().manual_seed(4)
    n, k, m = 6, 24, 7
    position = torch.rand(n, 3, generator=generator, dtype=F64) * AREA
    center = torch.rand(n, m, 3, generator=generator, dtype=F64) * AREA
    center[:, :3] = position[:, None, :] + torch.randn(n, 3, 3, generator=generator, dtype=F64) * 4.0
    radius = 1.0 + 2.0 * torch.rand(n, m, generator=generator, dtype=F64)
    active = torch.rand(n, m, generator=generator) > 0.2
    attitude_angles = torch.randn(n, 2, generator=generator, dtype=F64)
    body = beam_basis(torch.linspace(-3.0, 3.0, k, dtype=F64), torch.linspace(-1.2, 1.2, k, dtype=F64))[None]
    attitude = Attitude.of(attitude_angles[:, 0], attitude_angles[:, 1])
    batch = beam_ranges(position, attitude, body, center, radius, active, RHO_MAX, (AREA,) * 3)
    assert bool((batch < RHO_MAX).any()) and bool((batch == RHO_MAX).any())  # some hits, some none
    for i in range(n):
        one = beam_ranges(
            position[i : i + 1],
            Attitude.of(attitude_angles[i : i + 1, 0], attitude_angles[i : i + 1, 1]),
            body,
            center[i : i + 1],
            radius[i : i + 1],
            active[i : i + 1],
            RHO_MAX,
            (AREA,) * 3,
        )
        torch.testing.assert_close(one[0], batch[i], rtol=0, atol=0)


def test_obstacle_ranges_have_no_loop_over_slots_in_their_shape():
    """d columns (N, M) of offsets and (1, K, d, d) bases give (N, K) for any K and M, 80 slots included."""
    n, k, m = 3, 5, 80
    got = obstacle_ranges(
        tuple(torch.randn(n, m, dtype=F64) * 10 for _ in range(2)),
        beam_basis(torch.randn(k, dtype=F64), None)[None],
        torch.ones(n, m, dtype=F64),
        torch.ones(n, m, dtype=torch.bool),
    )
    assert got.shape == (n, k)


@pytest.mark.parametrize(
    "beams, message",
    [
        ({"count": 0}, "sensing.beams.count must be a positive integer"),
        ({"fov_deg": 0.0}, r"sensing.beams.fov_deg must be in \(0, 360\]"),
        ({"fov_deg": 400.0}, r"sensing.beams.fov_deg must be in \(0, 360\]"),
        ({"elevation_count": 3, "elevation_fov_deg": 30.0}, "a 2D fan has one row of beams"),
        ({"elevation_fov_deg": -1.0}, r"elevation_fov_deg must be in \[0, 180\]"),
        ({"count": 2048}, "exceeds 1024"),
    ],
)
def test_bad_beam_configs_are_refused_in_one_sentence(beams, message):
    with pytest.raises(ValueError, match=message):
        scenario_config("static2d", sensing={"beams": beams})


def test_3d_rows_need_an_elevation_field_of_view():
    with pytest.raises(ValueError, match="rows need an elevation_fov_deg above 0"):
        scenario_config("static3d", sensing={"beams": {"elevation_fov_deg": 0.0}})


def test_compiled_beams_equal_eager():
    pytest.importorskip("torch._dynamo")
    torch._dynamo.reset()
    compiled = torch.compile(beam_ranges, dynamic=False)
    generator = torch.Generator().manual_seed(1)
    n, k, m = 4, 16, 6
    position = torch.rand(n, 2, generator=generator) * AREA
    center = position[:, None, :] + torch.randn(n, m, 2, generator=generator) * 5.0
    radius = 1.0 + torch.rand(n, m, generator=generator)
    active = torch.rand(n, m, generator=generator) > 0.3
    attitude = Attitude.of(None, torch.randn(n, generator=generator))
    body = beam_basis(torch.linspace(-3.0, 3.0, k), None)[None]
    eager = beam_ranges(position, attitude, body, center, radius, active, RHO_MAX, (AREA, AREA))
    torch.testing.assert_close(
        compiled(position, attitude, body, center, radius, active, RHO_MAX, (AREA, AREA)), eager, rtol=1e-5, atol=1e-5
    )


test_compiled_beams_equal_eager = pytest.mark.slow(test_compiled_beams_equal_eager)
