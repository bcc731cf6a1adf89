"""Random feasible layouts, drawn for many vehicles at once from per-vehicle random streams.

The paper publishes no layouts. etsac draws, for each vehicle (``LayoutConfig``):

* start and target centres uniformly in the area shrunk by ``boundary_margin``, at least
  ``min_start_target_distance`` apart; the start heading uniform in [-pi, pi), pitch 0;
* ``num_static`` static and ``num_moving`` moving obstacles with uniform radii; their centres near
  the start-target segment (``placement: corridor``: a uniform point of the segment's
  ``corridor_span`` plus a uniform offset of at most ``corridor_halfwidth`` per axis) or anywhere in
  the area (``uniform``); moving ones get a uniform speed and a uniform direction;
* nothing overlaps the start (obstacle surface at least ``start_clearance`` from it) or the target
  (surfaces at least ``target_clearance`` apart), and every obstacle lies inside the area.

Rejection sampling: each round offers 16 candidates per item and keeps the first feasible one;
after ``max_attempts`` rounds without one, an error names the constraint to relax. All draws come
from ``etsac.sim.rng``, so a vehicle's layout depends only on its seed and episode index.
"""

from __future__ import annotations

import math

import torch

from etsac.sim import rng
from etsac.sim.config.scenario import LayoutConfig, Placement, ScenarioConfig
from etsac.sim.layouts.families.draw import sample_family_scenes
from etsac.sim.layouts.scene import Scene, column_major

_CANDIDATES = 16
_CHUNKS = (0, 1, 4, 16)  # each round's candidates are looked at in these chunks (see _draw)
_UNIFORMS_PER_CANDIDATE = 8
_HEADING, _START_TARGET, _OBSTACLE = 0, 1, 2  # draw blocks


def _counters(block: int, item: int, attempt: int, width: int, first: int, last: int, device) -> torch.Tensor:
    """Draw indices of candidates ``first .. last - 1`` of one round, ``width`` uniforms each."""
    base = ((block * 4096 + item) * 4096 + attempt) * _CANDIDATES * width
    return torch.arange(base + first * width, base + last * width, device=device, dtype=torch.int64)


def _first_feasible(values: torch.Tensor, feasible: torch.Tensor):
    """Pick, per vehicle, the first feasible of the candidates. values: (M, C, ...); feasible (M, C)."""
    found = feasible.any(dim=1)
    first = torch.argmax(feasible.to(torch.int8), dim=1)  # index of the first True (0 if none)
    index = first.view(-1, *([1] * (values.dim() - 1))).expand(-1, 1, *values.shape[2:])
    return values.gather(1, index)[:, 0], found


def _draw(draw_candidates, keys, episode, block, item, max_attempts, what: str, rows_per_vehicle: int = 1):
    """Rejection loop: ``draw_candidates(uniforms (M, C, W), pending) -> (values (M, C, ...), feasible (M, C))``.

    Each round's 16 candidates are looked at in chunks (``_CHUNKS``), the first for every pending
    row and each next one only for rows with no feasible candidate yet: the first feasible
    candidate of the round is the same as with all 16 at once (its draws do not depend on the
    chunking), at a fraction of the work when most first candidates are feasible.
    """
    m = keys.shape[0]
    result, done = None, torch.zeros(m, dtype=torch.bool, device=keys.device)
    for attempt in range(max_attempts):
        for first, last in zip(_CHUNKS[:-1], _CHUNKS[1:]):
            pending = ~done
            counters = _counters(block, item, attempt, _UNIFORMS_PER_CANDIDATE, first, last, keys.device)
            u = rng.uniform(keys[pending], episode[pending], counters).view(-1, last - first, _UNIFORMS_PER_CANDIDATE)
            values, feasible = draw_candidates(u, pending)
            chosen, found = _first_feasible(values, feasible)
            if result is None:
                result = torch.zeros((m,) + chosen.shape[1:], dtype=chosen.dtype, device=keys.device)
            idx = pending.nonzero()[:, 0][found]
            result[idx] = chosen[found]
            done[idx] = True
            if bool(done.all()):
                return result
    raise RuntimeError(
        f"could not draw a feasible {what} in {max_attempts} rounds for "
        f"{int((~done).view(-1, rows_per_vehicle).any(dim=1).sum())} vehicle(s); "
        "relax the scenario's layout constraints (min_start_target_distance, clearances, radii)."
    )


def sample_scenes(cfg: ScenarioConfig, keys: torch.Tensor, episode: torch.Tensor, dtype=torch.float32) -> Scene:
    """Random layouts for M vehicles.

    Args:
        cfg: a validated scenario. keys: (M,) int64 stream keys (``rng.stream_keys``).
        episode: (M,) int64 episode indices. dtype: floating dtype of the result.

    Returns:
        A ``Scene`` of M layouts on ``keys.device``.
    """
    lay: LayoutConfig = cfg.layout
    if lay.families:  # the benchmark's layout families (etsac.sim.layouts.families)
        return sample_family_scenes(cfg, keys, episode, dtype)
    dim, device = cfg.dim, keys.device
    m, slots = keys.shape[0], cfg.obstacle_slots
    area = torch.tensor(cfg.area_max, dtype=dtype, device=device)
    margin = lay.boundary_margin

    def start_target(u, pending):
        u = u.to(dtype)
        start = margin + u[..., :dim] * (area - 2 * margin)
        target = margin + u[..., 3 : 3 + dim] * (area - 2 * margin)
        far_enough = torch.linalg.vector_norm(target - start, dim=-1) >= lay.min_start_target_distance
        return torch.cat((start, target), dim=-1), far_enough

    pair = _draw(start_target, keys, episode, _START_TARGET, 0, lay.max_attempts, "start and target")
    start, target = pair[:, :dim], pair[:, dim:]
    heading_u = rng.uniform(keys, episode, torch.zeros(1, dtype=torch.int64, device=device), dtype)[:, 0]
    heading = (2 * heading_u - 1) * math.pi
    if dim == 3:
        start_eta = torch.cat((start, torch.zeros_like(heading)[:, None], heading[:, None]), dim=1)
    else:
        start_eta = torch.cat((start, heading[:, None]), dim=1)
    target_radius = torch.full((m,), cfg.target_radius, dtype=dtype, device=device)

    # Every (vehicle, obstacle) pair is one row with a stream of its own, so that all obstacles
    # are drawn in one rejection loop.
    drawn_count = lay.num_static + lay.num_moving
    center = torch.zeros((m, slots, dim), dtype=dtype, device=device) + area / 2
    radius = torch.zeros((m, slots), dtype=dtype, device=device)
    velocity = torch.zeros((m, slots, dim), dtype=dtype, device=device)
    active = torch.zeros((m, slots), dtype=torch.bool, device=device)
    moving = torch.zeros((m, slots), dtype=torch.bool, device=device)
    if drawn_count:
        slot = torch.arange(drawn_count, device=device, dtype=torch.int64)
        slot_moving = slot >= lay.num_static  # (K,)
        row_keys = rng.mix32(keys[:, None] ^ rng.mix32(slot[None, :] * 2 + 1)).reshape(-1)  # (M*K,)
        row_episode = episode[:, None].expand(m, drawn_count).reshape(-1)
        row_moving = slot_moving[None, :].expand(m, drawn_count).reshape(-1)
        row_start = start.repeat_interleave(drawn_count, dim=0)
        row_target = target.repeat_interleave(drawn_count, dim=0)
        s_lo, s_hi = lay.static_radius
        m_lo, m_hi = lay.moving_radius

        def obstacle(u, pending):
            u = u.to(dtype)
            s, t = row_start[pending][:, None, :], row_target[pending][:, None, :]
            is_moving = row_moving[pending][:, None]  # (P, 1)
            r_lo = torch.where(is_moving, m_lo, s_lo).to(dtype)
            r_hi = torch.where(is_moving, m_hi, s_hi).to(dtype)
            rad = r_lo + u[..., 0] * (r_hi - r_lo)  # (P, C)
            if lay.placement == Placement.corridor:
                lo, hi = lay.corridor_span
                frac = (lo + u[..., 1] * (hi - lo))[..., None]
                offset = (2 * u[..., 2 : 2 + dim] - 1) * lay.corridor_halfwidth
                c = s + frac * (t - s) + offset
            else:
                c = u[..., 2 : 2 + dim] * area
            low = torch.where(is_moving, rad, torch.zeros_like(rad))[..., None]  # moving: wholly inside
            inside = ((c >= low) & (c <= area - low)).all(dim=-1)
            clear_start = torch.linalg.vector_norm(c - s, dim=-1) - rad >= lay.start_clearance
            clear_target = torch.linalg.vector_norm(c - t, dim=-1) - rad - cfg.target_radius >= lay.target_clearance
            speed = lay.moving_speed[0] + u[..., 5] * (lay.moving_speed[1] - lay.moving_speed[0])
            vel = (speed * is_moving)[..., None] * _unit_vector(u[..., 6], u[..., 7], dim)
            values = torch.cat((c, rad[..., None], vel), dim=-1)
            return values, inside & clear_start & clear_target

        drawn = _draw(obstacle, row_keys, row_episode, _OBSTACLE, 0, lay.max_attempts, "obstacle", drawn_count)
        drawn = drawn.view(m, drawn_count, -1)
        center[:, :drawn_count] = drawn[..., :dim]
        radius[:, :drawn_count] = drawn[..., dim]
        velocity[:, :drawn_count] = drawn[..., dim + 1 :]
        active[:, :drawn_count] = True
        moving[:, :drawn_count] = slot_moving
    step_limit = torch.full((m,), cfg.max_steps, dtype=torch.int64, device=device)
    fields = (start_eta, target, target_radius, center, radius, velocity, active, moving, step_limit)
    return Scene(*(column_major(t) for t in fields))


def _unit_vector(u1: torch.Tensor, u2: torch.Tensor, dim: int) -> torch.Tensor:
    """Uniform directions from two uniforms in [0, 1): on the circle (2D) or the sphere (3D)."""
    azimuth = 2 * math.pi * u1
    if dim == 2:
        return torch.stack((torch.cos(azimuth), torch.sin(azimuth)), dim=-1)
    z = 2 * u2 - 1
    ring = torch.sqrt((1 - z * z).clamp_min(0))
    return torch.stack((ring * torch.cos(azimuth), ring * torch.sin(azimuth), z), dim=-1)
