"""The benchmark's frozen test splits: per family and tier, ``SPLIT_SIZE`` layouts drawn once from
seeds that training never uses, each passing the oracle check (``etsac.sim.planning.oracle_check``;
a rejected draw is replaced by the same stream's next episode), stored with the oracle's step limit,
path and difficulty metrics (``etsac/sim/layouts/bench/<family>-<tier>.yaml``).

Named on the command line as ``bench:<scenario>`` (every family the scenario's benchmark holds,
``registry.bench_families``), ``bench:<scenario>/<family>`` (its three tiers) or
``bench:<scenario>/<family>/<tier>``.
"""

from __future__ import annotations

import math
from importlib import resources
from pathlib import Path

import torch
import yaml

from etsac.sim.layouts.families.family import TIERS
from etsac.sim.layouts.families.registry import FAMILIES, bench_families
from etsac.sim.layouts.layout import Layout, LayoutError, load_layouts
from etsac.sim.layouts.random_layouts import sample_scenes
from etsac.sim.layouts.scene import layouts_from_scene
from etsac.sim.rng import stream_keys

SPLIT_SIZE = 50
SPLIT_SEED = 7_000_000_000_000  # far from training seeds (small) and evaluation's (2**32 + j)
SCENARIOS = {"static2d": (2, False), "dynamic2d": (2, True), "static3d": (3, False), "dynamic3d": (3, True)}
DECIMALS = 3  # mm: a split's layouts are rounded, then checked
MAX_ROUNDS = 40  # redraws of rejected layouts before giving up


def split_seed(family: str, tier: str) -> int:
    """The first stream seed of a family and tier's split: layout j is vehicle ``split_seed + j``."""
    return SPLIT_SEED + list(FAMILIES).index(family) * 1_000_000 + TIERS.index(tier) * 100_000


def split_path(family: str, tier: str) -> Path:
    """Path of the shipped split of ``family`` and ``tier``."""
    return Path(str(resources.files("etsac.sim.layouts.bench").joinpath(f"{family}-{tier}.yaml")))


def split_scenario(family: str, tier: str = "mixed", max_steps: int = 500):
    """The scenario a family's split is drawn and checked in: the static or dynamic scenario of its
    dimension, with that family alone, of ``tier``."""
    from etsac.sim import scenario_config

    f = FAMILIES[family]
    base = ("dynamic" if f.moving else "static") + f"{f.dim}d"
    return scenario_config(base, max_steps=max_steps, layout={"families": [family], "tier": tier})


def parse_spec(spec: str) -> list[tuple[str, str]]:
    """The (family, tier) pairs that ``bench:<scenario>[/<family>[/<tier>]]`` names (without ``bench:``);
    raises ``LayoutError`` in one sentence naming the choices."""
    parts = spec.split("/")
    if parts[0] not in SCENARIOS or len(parts) > 3:
        raise LayoutError(
            f"bench:{spec} is not a split; use bench:<scenario>[/<family>[/<tier>]] with a scenario among "
            f"{', '.join(SCENARIOS)}."
        )
    families = bench_families(*SCENARIOS[parts[0]])
    if len(parts) >= 2 and parts[1] not in families:
        raise LayoutError(
            f"bench:{spec}: {parts[0]}'s benchmark has no family {parts[1]!r}; choose among {', '.join(families)}."
        )
    if len(parts) == 3 and parts[2] not in TIERS:
        raise LayoutError(f"bench:{spec}: no tier {parts[2]!r}; choose among {', '.join(TIERS)}.")
    chosen = families if len(parts) == 1 else [parts[1]]
    tiers = TIERS if len(parts) < 3 else (parts[2],)
    return [(f, t) for f in chosen for t in tiers]


def split_layouts(spec: str) -> list[Layout]:
    """The layouts of the shipped splits that ``spec`` (``parse_spec``) names, in family then tier order."""
    out = []
    for family, tier in parse_spec(spec):
        path = split_path(family, tier)
        if not path.is_file():
            raise LayoutError(
                f"the split {family}/{tier} is not shipped yet; make it with "
                f"python -m etsac.sim.layouts.make_splits --family {family} --tier {tier}."
            )
        out.extend(load_layouts(path))
    return out


def _rounded(layout: Layout) -> Layout:
    def r(values):
        return [round(float(v), DECIMALS) for v in values]

    layout.start_position, layout.target_center = r(layout.start_position), r(layout.target_center)
    layout.start_heading, layout.start_pitch = (
        round(layout.start_heading, DECIMALS),
        round(layout.start_pitch, DECIMALS),
    )
    for o in layout.obstacles:
        o.center, o.radius = r(o.center), round(o.radius, DECIMALS)
        o.velocity = r(o.velocity) if o.velocity is not None else None
    return layout


def make_split(family: str, tier: str, size: int = SPLIT_SIZE, log=print) -> list[Layout]:
    """``size`` checked layouts of ``family`` and ``tier`` (module docstring), named
    ``<family>-<tier>-<j>``; each carries ``step_limit``, ``oracle`` and ``metrics`` from the oracle."""
    from etsac.sim.planning import oracle_check

    cfg = split_scenario(family, tier)
    seeds = torch.arange(size, dtype=torch.int64) + split_seed(family, tier)
    episode = torch.zeros(size, dtype=torch.int64)
    chosen: list[Layout | None] = [None] * size
    for round_index in range(MAX_ROUNDS):
        pending = [j for j in range(size) if chosen[j] is None]
        if not pending:
            break
        ids = torch.tensor(pending)
        scene = sample_scenes(cfg, stream_keys(seeds[ids]), episode[ids])
        names = [f"{family}-{tier}-{j:03d}" for j in pending]
        drawn = [_rounded(lay) for lay in layouts_from_scene(scene, names)]
        for j, lay, check in zip(pending, drawn, oracle_check(drawn, cfg)):
            if check.passed:
                record = check.record.to_dict()
                lay.metrics = record.pop("metrics")
                lay.oracle, lay.step_limit = record, record["step_limit"]
                lay.family, lay.tier = family, tier
                chosen[j] = lay
            else:
                episode[j] += 1  # the stream's next draw replaces it
        log(f"{family}/{tier}: round {round_index + 1}, {sum(c is not None for c in chosen)}/{size} accepted")
    missing = [j for j in range(size) if chosen[j] is None]
    if missing:
        raise RuntimeError(
            f"{family}/{tier}: {len(missing)} of {size} layouts failed the oracle check {MAX_ROUNDS} times; "
            "the family's tier is too hard for the oracle (widen its passages or slow its movers)."
        )
    return chosen


def remeasure_split(family: str, tier: str, path: Path | None = None) -> list[Layout]:
    """The shipped split of ``family`` and ``tier`` (or the one at ``path``) with its ``metrics`` measured
    again by the oracle, its layouts and the rest of each oracle record unchanged: for a change of the
    difficulty metrics, not of a generator. Raises ``RuntimeError`` when a layout no longer passes or
    its record differs (the planner, the follower or the simulator changed: make the split again)."""
    from etsac.sim.planning import oracle_check

    layouts = load_layouts(path or split_path(family, tier))
    for lay, check in zip(layouts, oracle_check(layouts, split_scenario(family, tier))):
        record = check.record.to_dict() if check.passed else None
        if record is None or {k: v for k, v in record.items() if k != "metrics"} != lay.oracle:
            raise RuntimeError(
                f"{lay.name}: the oracle's record is no longer the one stored; make the split again with "
                f"python -m etsac.sim.layouts.make_splits --family {family} --tier {tier}."
            )
        lay.metrics = record["metrics"]
    return layouts


def split_text(layouts: list[Layout]) -> str:
    """Compact YAML of a split (one line per obstacle), readable by ``load_layouts``."""

    def flow(value) -> str:
        return yaml.safe_dump(value, default_flow_style=True, width=math.inf, sort_keys=False).strip()

    lines = ["layouts:"]
    for lay in layouts:
        d = lay.to_dict()
        lines.append(f"  - name: {d['name']}")
        for key in ("dim", "family", "tier", "step_limit"):
            lines.append(f"    {key}: {d[key]}")
        lines.append(f"    start: {flow(d['start'])}")
        lines.append(f"    target: {flow(d['target'])}")
        lines.append("    obstacles:")
        lines.extend(f"      - {flow(o)}" for o in d["obstacles"])
        lines.append(f"    oracle: {flow(d['oracle'])}")
        lines.append(f"    metrics: {flow(d['metrics'])}")
    return "\n".join(lines) + "\n"
