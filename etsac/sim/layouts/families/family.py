"""What a layout family is: a seeded generator in a local frame, its named difficulty parameters and
its three tiers.

A generator builds M layouts at once in the *local frame* of each: the start at (-h, 0(, 0)), the
target at (h, 0(, 0)), x along the start-target line (``etsac.sim.layouts.families.frame`` then turns
and moves it into the mission area). It returns a ``LocalLayout``: obstacle slots with an ``active``
mask (walls and forests hold a varying number of circles or spheres), and ``path_length``, the length
of a collision-free reference path that the generator knows from its construction (through the gap,
round the cup), from which the benchmark's step limit follows.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass, field

import torch

from etsac.sim import rng

TIERS = ("easy", "medium", "hard")
FAMILY_COUNTER_BASE = 1 << 40  # draw indices of the families, apart from those of the paper's layouts


class Uniforms:
    """Hands out fresh columns of uniforms in [0, 1) from each vehicle's stream, (M, k) at a time.

    Column j of the whole sequence depends only on the vehicle's key, its episode index and j
    (``etsac.sim.rng.uniform``), so a layout is a pure function of (seed, vehicle, episode).
    """

    def __init__(self, keys: torch.Tensor, episode: torch.Tensor, dtype, start: int = 0):
        self.keys, self.episode, self.dtype = keys, episode, dtype
        self.next = FAMILY_COUNTER_BASE + start

    def take(self, count: int) -> torch.Tensor:
        """(M, count) uniforms in [0, 1)."""
        counters = torch.arange(self.next, self.next + count, dtype=torch.int64, device=self.keys.device)
        self.next += count
        return rng.uniform(self.keys, self.episode, counters, self.dtype)

    def one(self) -> torch.Tensor:
        """(M,) uniforms in [0, 1)."""
        return self.take(1)[:, 0]

    def between(self, low: float, high: float, count: int | None = None) -> torch.Tensor:
        """Uniform in [low, high): (M,) or (M, count)."""
        u = self.one() if count is None else self.take(count)
        return low + (high - low) * u

    def sign(self) -> torch.Tensor:
        """(M,) +1 or -1 with equal probability."""
        return torch.where(self.one() < 0.5, -1.0, 1.0).to(self.dtype)


@dataclass
class LocalLayout:
    """M layouts of one family in their local frames (m, m/s).

    Attributes:
        center: (M, K, d) obstacle centres. radius: (M, K). velocity: (M, K, d) (zeros: static).
        active: (M, K) bool, the slots that hold an obstacle.
        path_length: (M,) length of a collision-free reference path from start to target, m.
    """

    center: torch.Tensor
    radius: torch.Tensor
    velocity: torch.Tensor
    active: torch.Tensor
    path_length: torch.Tensor


@dataclass
class Context:
    """What a generator may read of its layouts and the scenario.

    Attributes:
        half_length: (M,) h, m: the start lies at (-h, 0(, 0)), the target centre at (h, 0(, 0)).
        v_max: the vehicle's surge limit, m/s. mover_speed_max: the scenario's
        ``layout.moving_speed[1]``, m/s.
        frame: the layouts' world poses (``etsac.sim.layouts.families.frame.Frame``). area: (d,) the
        area's upper corner, m.
    """

    half_length: torch.Tensor
    v_max: float
    mover_speed_max: float
    frame: object
    area: torch.Tensor

    def lateral_range(self, x_local: torch.Tensor) -> torch.Tensor:
        """2D: (M, 2) the local y where the line x = ``x_local`` (M,) leaves the area."""
        return self.frame.lateral_range(x_local, self.area)


Generator = Callable[[Uniforms, dict, Context], LocalLayout]


@dataclass(frozen=True)
class Family:
    """A layout family.

    Attributes:
        name: its registry name. dim: 2 or 3. moving: whether it holds moving obstacles.
        generate: ``(uniforms, parameters, context) -> LocalLayout``.
        slots: the most obstacles one of its layouts holds (K).
        tiers: ``{"easy": {...}, "medium": {...}, "hard": {...}}``, each the named difficulty
            parameters (floats, or ``(low, high)`` ranges drawn uniformly).
        harder: for each named parameter, +1 if a larger value is harder, -1 if smaller is harder.
        summary: one line for the docs and errors.
        half_length: (low, high) of h, m, drawn uniformly. extent: (behind, lateral), m: the local
            box [-h, h + behind] x [-lateral, lateral] that the frame keeps inside the area where it can.
        narrowest: ``parameters -> m``, the narrowest passage its reference path takes (``inf``: none).
        axis_aligned: the layout is turned by a multiple of 90 degrees only (a convoy turns at the
            walls together only if it moves along an axis).
    """

    name: str
    dim: int
    moving: bool
    generate: Generator
    slots: int
    tiers: dict
    harder: dict
    summary: str
    half_length: tuple[float, float] = (15.0, 18.0)
    extent: tuple[float, float] = (0.0, 0.0)
    axis_aligned: bool = False
    narrowest: Callable[[dict], float] = field(default=lambda p: math.inf)

    def parameters(self, tier: str) -> dict:
        return self.tiers[tier]
