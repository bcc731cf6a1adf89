"""The nearest / second nearest obstacle over all K slots at once equals a plain scan over the slots
(the step before it was vectorised), ties, empty slots and the obstacle memory included; a step with
~100 slots costs no Python loop per slot."""

from __future__ import annotations

import math

import pytest
import torch

from etsac.sim.layouts.scene import column_major
from etsac.sim.sensing.geometry import Attitude, nearest_obstacle


def scan(position, center, radius, active, moving, known, rho_max, second):
    """Vehicle by vehicle, slot by slot, in plain floats: (nearest slot, its surface, second slot,
    its surface), first index on ties, slot 0 and +inf where there is none."""
    out = []
    for i in range(center.shape[0]):
        surfaces = [
            math.dist(center[i, k].tolist(), [p[i].item() for p in position]) - radius[i, k].item()
            if active[i, k]
            else math.inf
            for k in range(center.shape[1])
        ]
        best = min(range(len(surfaces)), key=lambda k: (surfaces[k], k))
        best = best if surfaces[best] < math.inf else 0
        others = [(s, k) for k, s in enumerate(surfaces) if k != best or surfaces[best] == math.inf]
        runner = min(others) if others else (math.inf, 0)
        runner = runner if runner[0] < math.inf else (math.inf, 0)
        if known is not None:
            eligible = [
                (s, k)
                for k, s in enumerate(surfaces)
                if (known[i, k] or s <= rho_max) and (k != best or surfaces[best] > rho_max) and s < math.inf
            ]
            if eligible:
                runner = min(eligible)
        out.append((best, surfaces[best], runner[1], runner[0]))
    return out


@pytest.mark.parametrize("dim", [2, 3])
@pytest.mark.parametrize("memory", [False, True])
def test_all_slots_at_once_equal_a_scan_over_the_slots(dim, memory):
    g = torch.Generator().manual_seed(dim * 10 + memory)
    n, k = 48, 9
    position = tuple(torch.rand(n, generator=g) * 20 for _ in range(dim))
    center = torch.rand(n, k, dim, generator=g) * 20
    radius = torch.rand(n, k, generator=g) * 2 + 0.5
    center[:, 4], radius[:, 4] = center[:, 2], radius[:, 2]  # exact ties: the first slot wins
    active = torch.rand(n, k, generator=g) < 0.7
    active[0] = False  # no obstacle at all
    active[1] = False
    active[1, 5] = True  # a single obstacle
    moving = torch.rand(n, k, generator=g) < 0.3
    known = (torch.rand(n, k, generator=g) < 0.4) if memory else None
    attitude = Attitude.of(torch.zeros(n) if dim == 3 else None, torch.rand(n, generator=g) * 6 - 3)
    got = nearest_obstacle(
        position,
        attitude,
        column_major(center),
        column_major(radius),
        column_major(active),
        column_major(moving),
        1.0,
        second=True,
        known=known,
        rho_max=7.0,
    )
    for i, (best, surface, runner, runner_surface) in enumerate(
        scan(position, center, radius, active, moving, known, 7.0, True)
    ):
        assert int(got.index[i]) == best, i
        assert int(got.second.index[i]) == runner, i
        for value, expected in ((got.surface[i], surface), (got.second.surface[i], runner_surface)):
            assert (math.isinf(expected) and math.isinf(value)) or value.item() == pytest.approx(expected, abs=1e-4)
    assert got.radius[0] == 0 and got.second.radius[1] == 0
    assert bool(torch.isinf(got.bearing.rho[0])) and got.bearing.sin_alpha[0] == 0  # nothing: no bearing
    hit = torch.linalg.vector_norm(center - torch.stack(position, -1)[:, None], dim=-1) - radius <= 1.0
    assert torch.equal(got.hit_static, (hit & active & ~moving).any(1))
    assert torch.equal(got.hit_moving, (hit & active & moving).any(1))


@pytest.mark.slow
def test_a_hundred_slots_trace_no_loop_per_slot():
    """The graph torch.fx traces of nearest_obstacle has as many nodes at K = 100 as at K = 6."""
    from torch.fx.experimental.proxy_tensor import make_fx

    def nodes(k):
        def f(x, y, center, radius, active, moving):
            out = nearest_obstacle((x, y), Attitude.of(None, x), center, radius, active, moving, 1.0, second=True)
            return out.surface, out.second.surface, out.hit_static

        args = (torch.rand(4), torch.rand(4), torch.rand(4, k, 2), torch.rand(4, k), torch.ones(4, k, dtype=torch.bool))
        return len(make_fx(f)(*args, torch.zeros(4, k, dtype=torch.bool)).graph.nodes)

    assert nodes(100) == nodes(6)
