"""Rows and grids of circles (spheres) in a local frame, batched over M layouts: the walls, arms and
trees that the families are built of. Positions in m; every function returns ``(center (M, K, d),
active (M, K) bool)`` with a fixed K, so that layouts of one family stack into one tensor."""

from __future__ import annotations

import math

import torch


def ray(origin: torch.Tensor, direction: torch.Tensor, spacing: float, count: int):
    """``count`` centres ``origin + k * spacing * direction``, k = 0 .. count - 1, all active.

    origin: (M, d); direction: (M, d) unit vectors (or (d,)). A wall that the mission area clips:
    ``frame.place`` drops the centres outside the area."""
    k = torch.arange(count, dtype=origin.dtype, device=origin.device)
    center = origin[:, None, :] + (k[None, :, None] * spacing) * direction.expand_as(origin)[:, None, :]
    return center, torch.ones(center.shape[:2], dtype=torch.bool, device=origin.device)


def segment(start: torch.Tensor, end: torch.Tensor, spacing: float, count: int):
    """Centres from ``start`` to ``end`` (M, d) at most ``spacing`` apart, both ends included; the
    first ``n`` of ``count`` slots active, n = ceil(length / spacing) + 1 (at most ``count``)."""
    length = torch.linalg.vector_norm(end - start, dim=-1)  # (M,)
    n = (torch.ceil(length / spacing) + 1).clamp(max=count)  # (M,)
    k = torch.arange(count, dtype=start.dtype, device=start.device)[None, :]
    t = (k / (n[:, None] - 1).clamp_min(1)).clamp(max=1.0)  # (M, count) in [0, 1]
    center = start[:, None, :] + t[..., None] * (end - start)[:, None, :]
    return center, k < n[:, None]


def cap_points(count: int, polar_max: float, device=None, dtype=torch.float32) -> torch.Tensor:
    """``count`` nearly even unit vectors over the spherical cap of polar angle <= ``polar_max`` (rad)
    about +x (a Fibonacci spiral), (count, 3)."""
    k = torch.arange(count, dtype=torch.float64)
    cos_polar = 1 - (k + 0.5) / count * (1 - math.cos(polar_max))
    azimuth = k * math.pi * (3 - math.sqrt(5))
    ring = torch.sqrt(1 - cos_polar**2)
    points = torch.stack((cos_polar, ring * torch.cos(azimuth), ring * torch.sin(azimuth)), dim=-1)
    return points.to(device=device, dtype=dtype)


def stack(*parts):
    """Concatenate ``(center, active)`` parts along the slot dimension."""
    return torch.cat([c for c, _ in parts], dim=1), torch.cat([a for _, a in parts], dim=1)


def scatter(u, low: torch.Tensor, high: torch.Tensor, count: int, radius: tuple[float, float], gap: float, keep=None):
    """``count`` circles (spheres) thrown one after another into the box [low, high] (each (M, d)),
    radii uniform in ``radius``, no two closer than ``gap`` m (surfaces): each is the first of 16
    uniform candidates that keeps the gap to those placed before it and that ``keep(center (M, C, d),
    radius (M, C)) -> (M, C) bool`` accepts; where none does, its slot stays empty.

    Returns ``(center (M, count, d), radius (M, count), active (M, count))``. The loop runs over the
    draws of a layout, not in the step."""
    candidates, dim = 16, low.shape[1]
    centers, radii, actives = [], [], []
    rows = torch.arange(low.shape[0], device=low.device)
    for _ in range(count):
        c = low[:, None, :] + u.take(candidates * dim).view(-1, candidates, dim) * (high - low)[:, None, :]
        r = u.between(radius[0], radius[1], candidates)
        ok = keep(c, r) if keep is not None else torch.ones(r.shape, dtype=torch.bool, device=r.device)
        if centers:  # against every circle placed before, at once: (M, C, j)
            c0, r0, a0 = torch.stack(centers, 1), torch.stack(radii, 1), torch.stack(actives, 1)
            gaps = torch.linalg.vector_norm(c[:, :, None] - c0[:, None], dim=-1) - r[..., None] - r0[:, None]
            ok = ok & ((gaps >= gap) | ~a0[:, None]).all(dim=-1)
        first = torch.argmax(ok.to(torch.int8), dim=1)
        centers.append(c[rows, first])
        radii.append(r[rows, first])
        actives.append(ok.any(dim=1))
    return torch.stack(centers, 1), torch.stack(radii, 1), torch.stack(actives, 1)
