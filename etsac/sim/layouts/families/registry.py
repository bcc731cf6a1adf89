"""The registry of layout families: name -> ``Family``, with the named difficulty parameters of each
tier. Adding a family: a generator (``static2d``, ``moving2d``, ``three_d``), one entry here, a test
(tests/sim/test_families.py), and the split command (docs/benchmark.md)."""

from __future__ import annotations

from etsac.sim.layouts.families import moving2d, static2d, three_d
from etsac.sim.layouts.families.family import TIERS, Family


def _tiers(easy: dict, medium: dict, hard: dict) -> dict:
    return dict(zip(TIERS, (easy, medium, hard)))


WALL_3D = {"spacing": 4.0, "sphere_radius": 3.0, "half_size": 16.0}  # 9 x 9 spheres, closed (3 > 4 / sqrt 2)
OFFSET_WALL_3D = {"spacing": 5.0, "sphere_radius": 3.7, "half_size": 15.0}  # 7 x 7 spheres, closed

_FAMILIES = (
    # ---------------------------------------------------------------- 2D static
    Family(
        "forest",
        2,
        False,
        static2d.forest,
        24,
        _tiers(
            {"count": 5, "narrowest_gap": 8.0, "radius": (1.0, 2.5)},
            {"count": 16, "narrowest_gap": 4.5, "radius": (1.0, 2.5)},
            {"count": 24, "narrowest_gap": 3.0, "radius": (1.0, 2.5)},
        ),
        {"count": +1, "narrowest_gap": -1},
        "trees scattered between start and target, no two closer than a gap",
        narrowest=lambda p: p["narrowest_gap"],
    ),
    Family(
        "wall_gap",
        2,
        False,
        static2d.wall_gap,
        2 * static2d.WALL_RAY,
        _tiers(
            {"gap_width": 10.0, "gap_position": (0.0, 0.1)},
            {"gap_width": 5.0, "gap_position": (0.4, 0.6)},
            {"gap_width": 4.5, "gap_position": (0.85, 1.0)},
        ),
        {"gap_width": -1, "gap_position": +1},
        "a wall across the area with one gap, at its far end on the hard tier",
        narrowest=lambda p: p["gap_width"],
    ),
    Family(
        "offset_walls",
        2,
        False,
        static2d.offset_walls,
        4 * static2d.WALL_RAY,
        _tiers(
            {"gap_offset": 0.0, "gap_width": 9.0, "wall_distance": 15.0},
            {"gap_offset": 14.0, "gap_width": 5.5, "wall_distance": 13.5},
            {"gap_offset": 24.0, "gap_width": 4.5, "wall_distance": 12.0},
        ),
        {"gap_offset": +1, "gap_width": -1, "wall_distance": -1},
        "two walls with their gaps apart",
        narrowest=lambda p: min(p["gap_width"], p["wall_distance"] - 2 * static2d.WALL_RADIUS),
    ),
    Family(
        "cup",
        2,
        False,
        static2d.cup,
        35,
        _tiers({"depth": 2.0, "mouth": 5.0}, {"depth": 8.0, "mouth": 9.0}, {"depth": 13.0, "mouth": 11.0}),
        {"depth": +1, "mouth": +1},  # a deeper and wider cup is a larger trap
        "a cup whose mouth faces the start, the target behind it",
        extent=(0.0, 11.0),
        half_length=(15.0, 17.0),
    ),
    Family(
        "v_pocket",
        2,
        False,
        static2d.v_pocket,
        24,
        _tiers(
            {"arm_length": 6.0, "opening": 150.0},
            {"arm_length": 11.0, "opening": 80.0},
            {"arm_length": 15.0, "opening": 55.0},
        ),
        {"arm_length": +1, "opening": -1},
        "a V whose apex points at the target, open towards the start",
        extent=(0.0, 9.0),
        half_length=(15.0, 17.0),
    ),
    Family(
        "bay",
        2,
        False,
        static2d.bay,
        40,
        _tiers(
            {"depth": 6.0, "mouth": 12.0, "shield": 0.0},
            {"depth": 9.0, "mouth": 10.0, "shield": 5.0},
            {"depth": 12.0, "mouth": 8.0, "shield": 10.0},
        ),
        {"depth": +1, "mouth": -1, "shield": +1},
        "the target inside a bay whose mouth faces away from the start",
        extent=(9.0, 12.0),
        half_length=(11.0, 13.0),
        narrowest=lambda p: p["mouth"],
    ),
    Family(
        "corridor",
        2,
        False,
        static2d.corridor,
        8,
        _tiers(
            {"count": 3, "halfwidth": 8.0, "radius": (1.5, 3.0), "narrowest_gap": 3.0},
            {"count": 5, "halfwidth": 7.0, "radius": (1.5, 3.0), "narrowest_gap": 3.0},
            {"count": 8, "halfwidth": 6.0, "radius": (1.5, 3.0), "narrowest_gap": 3.0},
        ),
        {"count": +1, "halfwidth": -1},
        "circles near the start-target line (the corridor task's placement)",
        narrowest=lambda p: p["narrowest_gap"],
    ),
    # ---------------------------------------------------------------- 2D moving
    Family(
        "crossing",
        2,
        True,
        moving2d.crossing,
        5,
        _tiers(
            {"count": 2, "speed": 0.5, "radius": (2.0, 3.0)},
            {"count": 3, "speed": 0.75, "radius": (2.0, 3.0)},
            {"count": 5, "speed": 1.0, "radius": (2.0, 3.0)},
        ),
        {"count": +1, "speed": +1},
        "movers crossing the line, timed to meet the vehicle",
    ),
    Family(
        "head_on",
        2,
        True,
        moving2d.head_on,
        6,
        _tiers(
            {"pairs": 1, "gap": 9.0, "speed": 0.5, "radius": 2.0},
            {"pairs": 2, "gap": 6.0, "speed": 0.75, "radius": 2.0},
            {"pairs": 3, "gap": 5.0, "speed": 1.0, "radius": 2.0},
        ),
        {"pairs": +1, "gap": -1, "speed": +1},
        "pairs of movers side by side coming head-on",
        narrowest=lambda p: p["gap"],
    ),
    Family(
        "convoy",
        2,
        True,
        moving2d.convoy,
        2 * moving2d.CONVOY_SIDE,
        _tiers(
            {"gap_width": 10.0, "gap_position": (0.0, 0.15), "speed": 0.4},
            {"gap_width": 9.0, "gap_position": (0.3, 0.5), "speed": 0.55},
            {"gap_width": 8.0, "gap_position": (0.6, 0.8), "speed": 0.7},
        ),
        {"gap_width": -1, "gap_position": +1, "speed": +1},
        "a moving wall across the area with one gap, its members turning together at the walls",
        axis_aligned=True,
        narrowest=lambda p: p["gap_width"],
    ),
    Family(
        "cup_mover",
        2,
        True,
        moving2d.cup_mover,
        36,
        _tiers(
            {"depth": 2.0, "mouth": 5.0, "speed": 0.4},
            {"depth": 8.0, "mouth": 9.0, "speed": 0.6},
            {"depth": 13.0, "mouth": 11.0, "speed": 0.7},
        ),
        {"depth": +1, "mouth": +1, "speed": +1},
        "a cup facing the start with a mover patrolling across its mouth",
        extent=(0.0, 11.0),
        half_length=(15.0, 17.0),
    ),
    # ---------------------------------------------------------------- 3D
    Family(
        "wall_hole",
        3,
        False,
        three_d.wall_hole,
        81,
        _tiers(
            {**WALL_3D, "hole_width": 8.0, "hole_offset": (0.0, 3.0)},
            {**WALL_3D, "hole_width": 6.0, "hole_offset": (5.0, 8.0)},
            {**WALL_3D, "hole_width": 4.0, "hole_offset": (9.0, 12.0)},
        ),
        {"hole_width": -1, "hole_offset": +1},
        "a square wall of spheres across the line with one hole",
        narrowest=lambda p: p["hole_width"],
    ),
    Family(
        "offset_walls3d",
        3,
        False,
        three_d.offset_walls3d,
        98,
        _tiers(
            {**OFFSET_WALL_3D, "hole_width": 8.0, "hole_offset": 6.0, "wall_distance": 14.0},
            {**OFFSET_WALL_3D, "hole_width": 6.5, "hole_offset": 11.0, "wall_distance": 12.0},
            {**OFFSET_WALL_3D, "hole_width": 5.0, "hole_offset": 16.0, "wall_distance": 11.0},
        ),
        {"hole_width": -1, "hole_offset": +1, "wall_distance": -1},
        "two walls of spheres with their holes apart",
        narrowest=lambda p: min(p["hole_width"], p["wall_distance"] - 2 * p["sphere_radius"]),
    ),
    Family(
        "bowl",
        3,
        False,
        three_d.bowl,
        three_d.BOWL_SLOTS,
        _tiers(
            {"bowl_radius": 6.0, "cap_angle": 35.0},
            {"bowl_radius": 9.0, "cap_angle": 90.0},
            {"bowl_radius": 10.0, "cap_angle": 120.0},
        ),
        {"bowl_radius": +1, "cap_angle": +1},
        "a bowl of spheres facing the start, the target behind it",
    ),
    Family(
        "forest3d",
        3,
        False,
        three_d.forest3d,
        40,
        _tiers(
            {"count": 12, "narrowest_gap": 6.0, "radius": (1.5, 3.0)},
            {"count": 24, "narrowest_gap": 4.5, "radius": (1.5, 3.0)},
            {"count": 40, "narrowest_gap": 3.0, "radius": (1.5, 3.0)},
        ),
        {"count": +1, "narrowest_gap": -1},
        "spheres scattered between start and target, no two closer than a gap",
        narrowest=lambda p: p["narrowest_gap"],
    ),
    Family(
        "crossing3d",
        3,
        True,
        three_d.crossing3d,
        5,
        _tiers(
            {"count": 2, "speed": 0.5, "radius": (2.0, 3.0)},
            {"count": 3, "speed": 0.75, "radius": (2.0, 3.0)},
            {"count": 5, "speed": 1.0, "radius": (2.0, 3.0)},
        ),
        {"count": +1, "speed": +1},
        "movers crossing the line in 3D, timed to meet the vehicle",
    ),
)

FAMILIES: dict[str, Family] = {family.name: family for family in _FAMILIES}
BENCH = "bench"  # in ``layout.families``: the benchmark families of the scenario (``bench_families``)
TIER_CHOICES = (*TIERS, "mixed")


def bench_families(dim: int, moving: bool) -> list[str]:
    """The benchmark's families of a scenario: those of its dimension, static ones only where it has
    no moving obstacles (static2d, static3d), the moving ones as well where it has (dynamic2d, dynamic3d)."""
    return [f.name for f in _FAMILIES if f.dim == dim and (moving or not f.moving)]


def resolve_families(names, dim: int, moving: bool) -> list[str]:
    """``names`` with ``bench`` expanded (``bench_families``); the order is kept, repeats weigh."""
    out: list[str] = []
    for name in names:
        out.extend(bench_families(dim, moving) if name == BENCH else [name])
    return out


def family_problem(names, dim: int, moving: bool, tier: str) -> str | None:
    """Why ``layout.families`` / ``layout.tier`` cannot be used by a scenario of ``dim`` (with moving
    obstacles where ``moving``), as one sentence; ``None`` where they can."""
    if tier not in TIER_CHOICES:
        return f"layout.tier must be one of {', '.join(TIER_CHOICES)}, got {tier!r}."
    for name in names:
        if name != BENCH and name not in FAMILIES:
            known = ", ".join((BENCH, *FAMILIES))
            return f"layout.families has an unknown family {name!r}; choose among {known}."
        family = FAMILIES.get(name)
        if family is not None and family.dim != dim:
            return f"layout.families: family {name!r} is {family.dim}D but the scenario is {dim}D."
        if family is not None and family.moving and not moving:
            return (
                f"layout.families: family {name!r} has moving obstacles but the scenario has none "
                "(layout.num_moving = 0); use a dynamic scenario or a static family."
            )
    return None


def family_slots(names, dim: int, moving: bool) -> int:
    """The obstacle slots the families ``names`` need: the largest family's."""
    return max((FAMILIES[n].slots for n in resolve_families(names, dim, moving)), default=0)
