"""Obstacle motion: constant velocity with specular reflection at the walls; static ones stay put."""

from __future__ import annotations

import pytest
import torch

from etsac.sim import make_env
from etsac.sim.task.obstacle_motion import move_obstacles


def test_reflection_by_hand():
    # 2D, area 50 x 50, radius 1, dt 0.2
    center = torch.tensor([[[1.1, 25.0], [48.9, 25.0], [25.0, 25.0], [1.05, 48.95]]], dtype=torch.float64)
    velocity = torch.tensor([[[-1.0, 0.0], [1.0, 0.0], [0.0, 0.0], [-1.0, 1.0]]], dtype=torch.float64)
    radius = torch.ones(1, 4, dtype=torch.float64)
    area = torch.tensor([50.0, 50.0], dtype=torch.float64)
    c, v = move_obstacles(center, velocity, radius, area, 0.2)
    # 1.1 - 0.2 = 0.9 < 1: mirrored about x = 1 -> 1.1, vx flips; likewise at x = 49; the corner flips both
    expected_c = torch.tensor([[[1.1, 25.0], [48.9, 25.0], [25.0, 25.0], [1.15, 48.85]]], dtype=torch.float64)
    expected_v = torch.tensor([[[1.0, 0.0], [-1.0, 0.0], [0.0, 0.0], [1.0, -1.0]]], dtype=torch.float64)
    torch.testing.assert_close(c, expected_c)
    torch.testing.assert_close(v, expected_v)
    # free flight: plain constant velocity
    c, v = move_obstacles(
        torch.tensor([[[20.0, 30.0]]]),
        torch.tensor([[[0.5, -0.25]]]),
        torch.ones(1, 1),
        torch.tensor([50.0, 50.0]),
        0.2,
    )
    torch.testing.assert_close(c, torch.tensor([[[20.1, 29.95]]]))
    torch.testing.assert_close(v, torch.tensor([[[0.5, -0.25]]]))


@pytest.mark.parametrize("dim", [2, 3])
def test_long_run_keeps_speed_and_stays_inside(dim, rng):
    n, k, steps, dt = 4, 5, 2000, 0.2  # 400 s: many wall hits at up to 1 m/s
    area = torch.full((dim,), 50.0, dtype=torch.float64)
    radius = 2 + torch.rand(n, k, generator=rng, dtype=torch.float64)
    center = radius[..., None] + torch.rand(n, k, dim, generator=rng, dtype=torch.float64) * (
        area - 2 * radius[..., None]
    )
    velocity = torch.randn(n, k, dim, generator=rng, dtype=torch.float64)
    velocity = (
        velocity
        / velocity.norm(dim=-1, keepdim=True)
        * (0.3 + 0.7 * torch.rand(n, k, 1, generator=rng, dtype=torch.float64))
    )
    velocity[:, 0] = 0.0  # slot 0 static
    static_center = center[:, 0].clone()
    speed0 = velocity.norm(dim=-1)
    reflections = 0
    for _ in range(steps):
        before = velocity
        center, velocity = move_obstacles(center, velocity, radius, area, dt)
        reflections += int((torch.sign(before) != torch.sign(velocity)).sum())
        low = radius[..., None]
        assert bool(((center >= low - 1e-9) & (center <= area - low + 1e-9)).all())
    torch.testing.assert_close(velocity.norm(dim=-1), speed0, rtol=0, atol=1e-12)
    assert torch.equal(center[:, 0], static_center)
    assert reflections > 50


def test_environment_moves_only_moving_obstacles():
    env = make_env("dynamic3d", 8, seed=3, dtype=torch.float64)
    env.reset()
    zero = torch.zeros(8, 3, dtype=torch.float64)
    area = torch.tensor(env.cfg.area_max, dtype=torch.float64)
    for _ in range(30):
        before = {k: getattr(env.scene, k).clone() for k in ("obstacle_center", "obstacle_velocity")}
        _, _, terminated, truncated, _ = env.step(zero)
        keep = ~(terminated | truncated)  # reset vehicles got new layouts
        sc = env.scene
        static = (sc.obstacle_active & ~sc.obstacle_moving)[keep]
        moving = sc.obstacle_moving[keep]
        assert torch.equal(sc.obstacle_center[keep][static], before["obstacle_center"][keep][static])
        speed_before = before["obstacle_velocity"][keep].norm(dim=-1)[moving]
        torch.testing.assert_close(sc.obstacle_velocity[keep].norm(dim=-1)[moving], speed_before)
        free = moving & (sc.obstacle_velocity[keep] == before["obstacle_velocity"][keep]).all(-1)  # no wall hit
        moved = (sc.obstacle_center[keep] - before["obstacle_center"][keep]).norm(dim=-1)[free]
        speed_free = before["obstacle_velocity"][keep].norm(dim=-1)[free]
        torch.testing.assert_close(moved, speed_free * env.cfg.integration.control_period)
        low = sc.obstacle_radius[..., None]
        inside = ((sc.obstacle_center >= low - 1e-9) & (sc.obstacle_center <= area - low + 1e-9)).all(-1)
        assert bool(inside[sc.obstacle_moving].all())
