"""Explicit layouts: a start pose, a target and obstacles, read from and written to YAML.

File format (``docs/environment.md`` has a worked example)::

    layouts:
      - name: crossing                  # any string, unique within the file
        dim: 2                          # 2 or 3
        start: {position: [5.0, 5.0], heading: 0.78}      # m, rad; 3D adds pitch: 0.0
        target: {center: [45.0, 45.0], radius: 2.0}       # m
        obstacles:
          - {center: [25.0, 25.0], radius: 3.0}            # static: velocity omitted or zeros
          - {center: [30.0, 10.0], radius: 2.0, velocity: [0.0, 0.8]}   # m/s

Optional fields (the benchmark's splits carry them): ``step_limit`` (the episode's step limit, at
most the scenario's ``max_steps``), ``family`` and ``tier`` (the layout family and tier it was drawn
from), ``oracle`` and ``metrics`` (mappings: the oracle's path and the difficulty metrics, kept as
they are).

Positions are metres in the mission-area frame (the box [0, x_max] x [0, y_max] (x [0, z_max])),
angles radians, velocities m/s. ``pitch`` is only allowed in 3D.
"""

from __future__ import annotations

import math
from collections.abc import Iterable
from dataclasses import dataclass, field
from pathlib import Path

import yaml

_SAFE_LOADER = getattr(yaml, "CSafeLoader", yaml.SafeLoader)  # libyaml's where present: the splits are large


class LayoutError(ValueError):
    """A layout file or layout that cannot be used; the message says which and why."""


@dataclass
class Obstacle:
    center: list[float]
    radius: float
    velocity: list[float] | None = None  # None or zeros: static

    @property
    def moving(self) -> bool:
        return self.velocity is not None and any(v != 0 for v in self.velocity)


@dataclass
class Layout:
    name: str
    dim: int
    start_position: list[float]
    start_heading: float
    target_center: list[float]
    target_radius: float = 2.0
    start_pitch: float = 0.0
    obstacles: list[Obstacle] = field(default_factory=list)
    step_limit: int | None = None  # the episode's own step limit (None: the scenario's max_steps)
    family: str | None = None  # the layout family it was drawn from (etsac.sim.layouts.families)
    tier: str | None = None  # easy, medium or hard
    oracle: dict | None = None  # the oracle's record (path, driven length, ...), kept as it is
    metrics: dict | None = None  # difficulty metrics along the oracle's path, kept as they are

    def to_dict(self) -> dict:
        start = {"position": list(self.start_position), "heading": self.start_heading}
        if self.dim == 3:
            start["pitch"] = self.start_pitch
        obstacles = []
        for o in self.obstacles:
            entry = {"center": list(o.center), "radius": o.radius}
            if o.moving:
                entry["velocity"] = list(o.velocity)
            obstacles.append(entry)
        out = {
            "name": self.name,
            "dim": self.dim,
            "start": start,
            "target": {"center": list(self.target_center), "radius": self.target_radius},
            "obstacles": obstacles,
        }
        for key in OPTIONAL:
            if getattr(self, key) is not None:
                out[key] = getattr(self, key)
        return out


OPTIONAL = ("step_limit", "family", "tier", "oracle", "metrics")


def _vector(value, dim: int, where: str) -> list[float]:
    if not isinstance(value, (list, tuple)) or len(value) != dim:
        raise LayoutError(f"{where} must be a list of {dim} numbers, got {value!r}.")
    try:
        out = [float(v) for v in value]
    except (TypeError, ValueError):
        raise LayoutError(f"{where} must hold numbers, got {value!r}.") from None
    if not all(math.isfinite(v) for v in out):
        raise LayoutError(f"{where} must be finite, got {value!r}.")
    return out


def _number(value, where: str) -> float:
    try:
        out = float(value)
    except (TypeError, ValueError):
        raise LayoutError(f"{where} must be a number, got {value!r}.") from None
    if not math.isfinite(out):
        raise LayoutError(f"{where} must be finite, got {value!r}.")
    return out


def _check_keys(entry: dict, allowed: set[str], required: set[str], where: str) -> None:
    if not isinstance(entry, dict):
        raise LayoutError(f"{where} must be a mapping, got {entry!r}.")
    unknown = set(entry) - allowed
    if unknown:
        raise LayoutError(f"{where} has unknown key(s) {sorted(unknown)}; allowed: {sorted(allowed)}.")
    missing = required - set(entry)
    if missing:
        raise LayoutError(f"{where} is missing key(s) {sorted(missing)}.")


def layout_from_dict(entry: dict, where: str = "layout") -> Layout:
    """Parse one layout mapping (the format above); raises ``LayoutError`` on malformed input."""
    _check_keys(
        entry, {"name", "dim", "start", "target", "obstacles", *OPTIONAL}, {"name", "dim", "start", "target"}, where
    )
    name = str(entry["name"])
    where = f"{where} '{name}'"
    dim = entry["dim"]
    if dim not in (2, 3):
        raise LayoutError(f"{where}: dim must be 2 or 3, got {dim!r}.")
    start, target = entry["start"], entry["target"]
    start_keys = {"position", "heading", "pitch"} if dim == 3 else {"position", "heading"}
    _check_keys(start, start_keys, {"position", "heading"}, f"{where}: start")
    _check_keys(target, {"center", "radius"}, {"center"}, f"{where}: target")
    obstacles = []
    for k, o in enumerate(entry.get("obstacles") or []):
        ow = f"{where}: obstacle {k}"
        _check_keys(o, {"center", "radius", "velocity"}, {"center", "radius"}, ow)
        radius = _number(o["radius"], f"{ow} radius")
        if radius <= 0:
            raise LayoutError(f"{ow}: radius must be positive, got {radius}.")
        velocity = _vector(o["velocity"], dim, f"{ow} velocity") if o.get("velocity") is not None else None
        obstacles.append(Obstacle(_vector(o["center"], dim, f"{ow} center"), radius, velocity))
    step_limit = entry.get("step_limit")
    if step_limit is not None and (isinstance(step_limit, bool) or not isinstance(step_limit, int) or step_limit < 1):
        raise LayoutError(f"{where}: step_limit must be a positive integer, got {step_limit!r}.")
    for key in ("family", "tier"):
        if entry.get(key) is not None and not isinstance(entry[key], str):
            raise LayoutError(f"{where}: {key} must be a string, got {entry[key]!r}.")
    for key in ("oracle", "metrics"):
        if entry.get(key) is not None and not isinstance(entry[key], dict):
            raise LayoutError(f"{where}: {key} must be a mapping, got {entry[key]!r}.")
    target_radius = _number(target.get("radius", 2.0), f"{where}: target radius")
    if target_radius <= 0:
        raise LayoutError(f"{where}: target radius must be positive, got {target_radius}.")
    return Layout(
        name=name,
        dim=dim,
        start_position=_vector(start["position"], dim, f"{where}: start position"),
        start_heading=_number(start["heading"], f"{where}: start heading"),
        start_pitch=_number(start.get("pitch", 0.0), f"{where}: start pitch"),
        target_center=_vector(target["center"], dim, f"{where}: target center"),
        target_radius=target_radius,
        obstacles=obstacles,
        **{key: entry.get(key) for key in OPTIONAL},
    )


def load_layouts(path: str | Path) -> list[Layout]:
    """Read a layout file (format in the module docstring); raises ``LayoutError`` if malformed."""
    path = Path(path)
    if not path.is_file():
        raise LayoutError(f"layout file '{path}' does not exist.")
    try:
        data = yaml.load(path.read_text(), Loader=_SAFE_LOADER)
    except yaml.YAMLError as err:
        raise LayoutError(f"layout file '{path}' is not valid YAML: {err}.") from None
    if not isinstance(data, dict) or not isinstance(data.get("layouts"), list) or not data["layouts"]:
        raise LayoutError(f"layout file '{path}' must hold a non-empty list under the key 'layouts'.")
    layouts = [layout_from_dict(e, f"{path.name}: layout {i}") for i, e in enumerate(data["layouts"])]
    names = [lay.name for lay in layouts]
    if len(set(names)) != len(names):
        raise LayoutError(f"layout file '{path}' repeats a layout name: {names}.")
    return layouts


def save_layouts(path: str | Path, layouts: Iterable[Layout]) -> None:
    """Write layouts in the format that ``load_layouts`` reads."""
    data = {"layouts": [lay.to_dict() for lay in layouts]}
    Path(path).write_text(yaml.safe_dump(data, sort_keys=False))


def check_layout(layout: Layout, dim: int, area_max: tuple[float, ...], rho_c: float, slots: int) -> None:
    """Reject a layout that a scenario cannot run; raises ``LayoutError`` naming the problem.

    Checks: the dimension matches; start and target centre inside the area; no obstacle overlaps
    the start (the vehicle would begin in collision, rho <= phi_o + rho_c) or the target; no more
    obstacles than the environment has slots.
    """
    where = f"layout '{layout.name}'"
    if layout.dim != dim:
        raise LayoutError(f"{where} is {layout.dim}D but the scenario is {dim}D.")
    # A Layout built in Python has not been through layout_from_dict: check every field here.
    _vector(layout.start_position, dim, f"{where}: start position")
    _vector(layout.target_center, dim, f"{where}: target center")
    _number(layout.start_heading, f"{where}: start heading")
    _number(layout.start_pitch, f"{where}: start pitch")
    if not _number(layout.target_radius, f"{where}: target radius") > 0:
        raise LayoutError(f"{where}: target radius must be positive, got {layout.target_radius}.")
    for k, o in enumerate(layout.obstacles):
        _vector(o.center, dim, f"{where}: obstacle {k} center")
        if not _number(o.radius, f"{where}: obstacle {k} radius") > 0:
            raise LayoutError(f"{where}: obstacle {k} radius must be positive, got {o.radius}.")
        if o.velocity is not None:
            _vector(o.velocity, dim, f"{where}: obstacle {k} velocity")
    if layout.step_limit is not None and not (isinstance(layout.step_limit, int) and layout.step_limit >= 1):
        raise LayoutError(f"{where}: step_limit must be a positive integer, got {layout.step_limit!r}.")
    if len(layout.obstacles) > slots:
        raise LayoutError(
            f"{where} has {len(layout.obstacles)} obstacles but the environment holds at most {slots}; "
            "raise the scenario's max_obstacles."
        )
    for label, point in (("start position", layout.start_position), ("target center", layout.target_center)):
        if any(not (0 <= p <= m) for p, m in zip(point, area_max)):
            raise LayoutError(f"{where}: {label} {point} lies outside the mission area [0, {list(area_max)}].")
    if dim == 3 and not abs(layout.start_pitch) < math.pi / 2:
        raise LayoutError(f"{where}: start pitch must be in (-pi/2, pi/2), got {layout.start_pitch}.")
    if math.dist(layout.start_position, layout.target_center) <= layout.target_radius:
        raise LayoutError(f"{where}: the start lies inside the target.")
    for k, o in enumerate(layout.obstacles):
        if math.dist(o.center, layout.start_position) <= o.radius + rho_c:
            raise LayoutError(f"{where}: obstacle {k} overlaps the start (closer than its radius + rho_c).")
        if math.dist(o.center, layout.target_center) <= o.radius + layout.target_radius:
            raise LayoutError(f"{where}: obstacle {k} overlaps the target.")
