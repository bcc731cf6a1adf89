"""Layouts of the benchmark's families for many vehicles at once: each vehicle's family and tier, then
its layout, from its own random stream (``etsac.sim.rng``), so that a layout is a pure function of
(seed, vehicle, episode) like the paper's random layouts (``etsac.sim.layouts.random_layouts``).

Per layout: the family is uniform over ``layout.families`` (``bench`` expanded; a repeated name
weighs more), the tier is ``layout.tier`` or, with ``mixed``, uniform over easy / medium / hard. The
vehicles that drew the same family and tier are generated together (a loop over those groups, not
over obstacles). The step limit of a layout is ceil(``STEP_LIMIT_FACTOR`` * OT / control period),
OT = the family's reference path length / v_max (a bound known from the construction: through the gap,
round the cup), at most the scenario's ``max_steps``.
"""

from __future__ import annotations

import torch

from etsac.sim.layouts.families.family import TIERS, Context, Uniforms
from etsac.sim.layouts.families.frame import draw_frame, place, start_pose
from etsac.sim.layouts.families.registry import FAMILIES, resolve_families
from etsac.sim.layouts.scene import Scene, column_major

STEP_LIMIT_FACTOR = 3.0
_CHOICE_DRAWS = 16  # uniforms reserved for the choice of family and tier, before the layout's own


def family_choices(cfg, keys: torch.Tensor, episode: torch.Tensor) -> tuple[list[str], torch.Tensor, torch.Tensor]:
    """The family names, and each vehicle's family index (M,) and tier index (M,) into ``TIERS``."""
    names = resolve_families(cfg.layout.families, cfg.dim, cfg.layout.num_moving > 0)
    u = Uniforms(keys, episode, torch.float64).take(2)
    family = torch.floor(u[:, 0] * len(names)).long().clamp(max=len(names) - 1)
    tier_name = cfg.layout.tier if isinstance(cfg.layout.tier, str) else cfg.layout.tier.value
    if tier_name == "mixed":
        tier = torch.floor(u[:, 1] * len(TIERS)).long().clamp(max=len(TIERS) - 1)
    else:
        tier = torch.full_like(family, TIERS.index(tier_name))
    return names, family, tier


def sample_family_scenes(cfg, keys: torch.Tensor, episode: torch.Tensor, dtype=torch.float32) -> Scene:
    """Layouts of ``cfg.layout.families`` for M vehicles: keys (M,) int64 stream keys, episode (M,)
    int64 episode indices. Returns a ``Scene`` with ``cfg.obstacle_slots`` slots and each layout's
    ``step_limit``."""
    m, dim, slots, device = keys.shape[0], cfg.dim, cfg.obstacle_slots, keys.device
    area = torch.tensor(cfg.area_max, dtype=dtype, device=device)
    names, family_index, tier_index = family_choices(cfg, keys, episode)
    start_eta = torch.zeros(m, 5 if dim == 3 else 3, dtype=dtype, device=device)
    target = torch.zeros(m, dim, dtype=dtype, device=device)
    center = torch.zeros(m, slots, dim, dtype=dtype, device=device) + area / 2
    radius = torch.zeros(m, slots, dtype=dtype, device=device)
    velocity = torch.zeros(m, slots, dim, dtype=dtype, device=device)
    active = torch.zeros(m, slots, dtype=torch.bool, device=device)
    step_limit = torch.zeros(m, dtype=torch.int64, device=device)
    for f, name in enumerate(names):
        for t, tier in enumerate(TIERS):
            ids = ((family_index == f) & (tier_index == t)).nonzero()[:, 0]
            if ids.numel() == 0:
                continue
            group = draw_group(cfg, FAMILIES[name], tier, keys[ids], episode[ids], area, dtype)
            k = group["radius"].shape[1]
            start_eta[ids], target[ids] = group["start_eta"], group["target"]
            center[ids, :k], radius[ids, :k] = group["center"], group["radius"]
            velocity[ids, :k], active[ids, :k] = group["velocity"], group["active"]
            step_limit[ids] = group["step_limit"]
    radius = torch.where(active, radius, torch.zeros_like(radius))
    center = torch.where(active[..., None], center, area / 2)
    velocity = torch.where(active[..., None], velocity, torch.zeros_like(velocity))
    moving = active & (velocity != 0).any(dim=-1)
    target_radius = torch.full((m,), cfg.target_radius, dtype=dtype, device=device)
    fields = (start_eta, target, target_radius, center, radius, velocity, active, moving, step_limit)
    return Scene(*(column_major(x) for x in fields))


def draw_group(cfg, family, tier: str, keys, episode, area, dtype) -> dict:
    """Layouts of one family and tier for M vehicles, as world tensors (M, ...) by name."""
    u = Uniforms(keys, episode, dtype, start=_CHOICE_DRAWS)
    lay = cfg.layout
    half_length = u.between(*family.half_length)
    frame = draw_frame(u, half_length, family.extent, area, family.axis_aligned)
    ctx = Context(half_length, cfg.vehicle.v_max, lay.moving_speed[1], frame, area)
    local = family.generate(u, family.parameters(tier), ctx)
    start, start_eta = start_pose(u, frame)
    target = frame.midpoint + half_length[:, None] * frame.axes[:, :, 0]
    center = frame.to_world(local.center.to(dtype))
    velocity = frame.rotate(local.velocity.to(dtype))
    radius = local.radius.to(dtype)
    center, active = place(
        center, radius, velocity, local.active, start, target, cfg.target_radius, area,
        lay.start_clearance, lay.target_clearance,
    )  # fmt: skip
    period = cfg.integration.control_period
    limit = torch.ceil(STEP_LIMIT_FACTOR * local.path_length / cfg.vehicle.v_max / period - 1e-6)
    step_limit = limit.clamp(1, cfg.max_steps).to(torch.int64)
    return {
        "start_eta": start_eta,
        "target": target,
        "center": center,
        "radius": radius,
        "velocity": velocity,
        "active": active,
        "step_limit": step_limit,
    }


def family_of(cfg, keys: torch.Tensor, episode: torch.Tensor) -> list[tuple[str, str]]:
    """(family, tier) of each of M layouts (what ``sample_family_scenes`` draws for them)."""
    names, family, tier = family_choices(cfg, keys, episode)
    return [(names[int(f)], TIERS[int(t)]) for f, t in zip(family, tier)]
