"""Typed configuration of what the paper leaves out (Sec. 5): ocean current, disturbance forces,
actuator faults and delay, imperfect sonar and navigation, turning obstacles. Everything is off by
default, and off is exactly the paper's simulator (the step takes the same code path, tested bit for bit).

A magnitude written as a pair ``[low, high]`` is drawn per episode and per vehicle, uniformly
(domain randomisation); ``low == high`` fixes it. Draws come from the vehicle's own counter-based
stream (``etsac.sim.rng``), so a batch of N vehicles reproduces N single runs and a resumed run
continues exactly. The physics of each part is in ``etsac.sim.disturbances.current``,
``etsac.sim.disturbances.forces``, ``etsac.sim.disturbances.actuators``, ``etsac.sim.sensing.sensor_errors`` and
``etsac.sim.task.obstacle_motion``; the
per-episode draws in ``etsac.sim.disturbances.episode_draws``. Units: m, s, rad, N, N*m.
"""

from __future__ import annotations

import dataclasses
import math
from dataclasses import dataclass, field
from enum import Enum

from etsac.finite import non_finite


class CurrentField(Enum):
    """A spatially varying part of the current, added to the uniform one."""

    none = "none"
    shear = "shear"  # V_x += shear_rate * (y - y_max / 2): a horizontal shear across the area
    vortex = "vortex"  # a Lamb-Oseen vortex centred in the area (horizontal plane)


@dataclass
class CurrentConfig:
    """An ocean current V_c in the earth-fixed frame, m/s (``etsac.sim.disturbances.current``).

    ``velocity`` is a constant current ([V_x, V_y] in 2D, [V_x, V_y, V_z] in 3D; empty: none).
    ``speed`` / ``direction`` add a horizontal current of a speed and a direction (the way it flows,
    from the x axis, counter-clockwise) drawn per episode. ``gauss_markov_time`` > 0 lets the
    horizontal uniform current's speed and direction vary as first-order Gauss-Markov processes
    with stationary standard deviations ``speed_std`` and ``direction_std``; the speed's deviation
    acts clipped to 3 ``speed_std`` (``etsac.sim.disturbances.current.SPEED_DEVIATION_CLIP``), so the current
    stays bounded. They need a horizontal uniform current (``speed`` above 0 or a horizontal
    ``velocity``): without one ``validate`` refuses them. ``field`` adds a spatial part.
    """

    velocity: list[float] = field(default_factory=list)
    speed: tuple[float, float] = (0.0, 0.0)  # m/s, drawn per episode
    direction: tuple[float, float] = (-math.pi, math.pi)  # rad, drawn per episode
    gauss_markov_time: float = 0.0  # s, correlation time T of the variation; 0: constant in time
    speed_std: float = 0.0  # m/s
    direction_std: float = 0.0  # rad
    field: CurrentField = CurrentField.none
    shear_rate: tuple[float, float] = (0.0, 0.0)  # 1/s, drawn per episode
    vortex_circulation: tuple[float, float] = (0.0, 0.0)  # m^2/s (positive: counter-clockwise), per episode
    vortex_core_radius: float = 10.0  # m


@dataclass
class ForceConfig:
    """The disturbance terms d of Eq. (3), per degree of freedom (``etsac.sim.disturbances.forces``).

    d_j(t) = s * amplitude_j * mean_k sin(omega_jk t + phi_jk) + g_j(t): ``sinusoids`` sinusoids of
    frequencies drawn per episode from ``frequency`` and phases from [0, 2 pi), scaled by
    ``amplitude_scale`` (drawn per episode), plus a first-order Gauss-Markov noise g_j of stationary
    standard deviation ``noise_std`` and correlation time ``noise_time``, clipped to 3 standard
    deviations, so |d_j| <= amplitude_j * s + 3 noise_std_j. Per-DOF lists: [d_u, d_v, d_r] in 2D,
    [d_u, d_v, d_w, d_q, d_r] in 3D, N (u, v, w) and N*m (q, r); empty: none.
    """

    amplitude: list[float] = field(default_factory=list)
    amplitude_scale: tuple[float, float] = (1.0, 1.0)
    frequency: tuple[float, float] = (0.05, 0.5)  # rad/s
    sinusoids: int = 2
    noise_std: list[float] = field(default_factory=list)
    noise_time: float = 5.0  # s


@dataclass
class ActuatorConfig:
    """What happens between the policy's action and the force of Eq. (3) (``etsac.sim.disturbances.actuators``).

    In order: a delay of k control periods (``delay_steps``, k drawn per episode; the delay line
    starts each episode at rest, zero action); a stuck input (``stuck_input`` held at
    ``stuck_value``, or with probability ``stuck_probability`` per episode one random input held at
    a random value); the loss of effectiveness, a factor per input (``effectiveness``), and one
    random input per episode weakened by a factor from ``weak_input``; a lower tau_max
    (``tau_max_scale``); a first-order lag of time constant ``lag_time``. Inputs: [tau_u, tau_r] in
    2D, [tau_u, tau_q, tau_r] in 3D. The reward's action terms use the commanded action.
    """

    delay_steps: tuple[int, int] = (0, 0)  # control periods, drawn per episode
    stuck_input: int = -1  # index of an input held at stuck_value; -1: none
    stuck_value: float = 0.0  # normalised action in [-1, 1]
    stuck_probability: float = 0.0  # per episode: one random input stuck at a random value
    effectiveness: list[float] = field(default_factory=list)  # per input, in [0, 1]; empty: all 1
    weak_input: tuple[float, float] = (1.0, 1.0)  # factor of one random input per episode
    tau_max_scale: tuple[float, float] = (1.0, 1.0)  # factor on tau_max, per episode, in (0, 1]
    lag_time: tuple[float, float] = (0.0, 0.0)  # s, per episode; 0: no lag


@dataclass
class SensorConfig:
    """What the sonar and the navigation report when they err (``etsac.sim.sensing.sensor_errors``).

    Only the state changes (what the vehicle knows); the reward, the terminal rules and ``info``
    keep the true geometry (what happened). Sonar, for the nearest obstacle (and the second one of
    ``sensing.second_obstacle``): the measured surface distance rho - phi_o gets a noise of
    ``range_noise_std`` (m), the bearings alpha (and beta in 3D) one of ``bearing_noise_std`` (rad);
    an obstacle is detected when the measured distance is within the detection range, which is
    rho_max times a factor drawn per episode from ``range_scale`` (turbid water); a detected
    obstacle is missed with ``miss_probability`` per step, and when none is detected a phantom is
    reported with ``false_probability`` per step (distance and bearings uniform within the range).
    Navigation: the reported position gets a noise of ``position_noise_std`` (m, per axis) and the
    reported yaw one of ``heading_noise_std`` (rad); the target's bearing and distance, the
    position entries and the attitude of the state come from the reported pose. Every noise is
    Gaussian, independent per step, clipped to 3 standard deviations. Every magnitude is a range
    [low, high] drawn per episode and vehicle (``low == high`` fixes it).
    """

    range_noise_std: tuple[float, float] = (0.0, 0.0)  # m, drawn per episode
    bearing_noise_std: tuple[float, float] = (0.0, 0.0)  # rad, per episode
    miss_probability: tuple[float, float] = (0.0, 0.0)  # per step; the probability drawn per episode
    false_probability: tuple[float, float] = (0.0, 0.0)  # per step; per episode
    range_scale: tuple[float, float] = (1.0, 1.0)  # factor on rho_max, per episode, in (0, 1]
    position_noise_std: tuple[float, float] = (0.0, 0.0)  # m, per axis, per episode
    heading_noise_std: tuple[float, float] = (0.0, 0.0)  # rad, per episode

    MAGNITUDES = (
        "range_noise_std",
        "bearing_noise_std",
        "miss_probability",
        "false_probability",
        "range_scale",
        "position_noise_std",
        "heading_noise_std",
    )
    """The per-episode magnitudes, in the order of their draws (``etsac.sim.sensing.sensor_errors.magnitudes``)."""

    def on(self, name: str) -> bool:
        """Whether the error ``name`` (one of ``MAGNITUDES``) can be other than none in an episode."""
        return tuple(getattr(self, name)) != (1.0, 1.0) if name == "range_scale" else getattr(self, name)[1] > 0


@dataclass
class ObstacleMotionConfig:
    """Moving obstacles that turn: a random walk of heading (``etsac.sim.task.obstacle_motion``)."""

    turn_rate_std: float = 0.0  # rad/sqrt(s): the heading changes by N(0, turn_rate_std^2 dt) per step


def _plain(value):
    """A field's value as plain Python: an enum's name, a list for a tuple or list."""
    if isinstance(value, Enum):
        return value.value
    return [float(v) if isinstance(v, float) else v for v in value] if isinstance(value, (list, tuple)) else value


@dataclass
class DisturbanceConfig:
    """Everything beyond the paper; all off by default (``active`` is False)."""

    current: CurrentConfig = field(default_factory=CurrentConfig)
    force: ForceConfig = field(default_factory=ForceConfig)
    actuator: ActuatorConfig = field(default_factory=ActuatorConfig)
    sensors: SensorConfig = field(default_factory=SensorConfig)
    obstacles: ObstacleMotionConfig = field(default_factory=ObstacleMotionConfig)

    # ------------------------------------------------------------ which parts are on
    @property
    def current_on(self) -> bool:
        c = self.current
        return any(v != 0 for v in c.velocity) or c.speed[1] > 0 or self.current_field_on

    @property
    def horizontal_current_on(self) -> bool:
        """The uniform current has a horizontal part in some episode (what ``current_varies`` varies)."""
        c = self.current
        return any(v != 0 for v in list(c.velocity)[:2]) or c.speed[1] > 0

    @property
    def current_field_on(self) -> bool:
        """The current varies in space (a shear or a vortex of non-zero strength)."""
        c = self.current
        if c.field == CurrentField.shear:
            return tuple(c.shear_rate) != (0.0, 0.0)
        if c.field == CurrentField.vortex:
            return tuple(c.vortex_circulation) != (0.0, 0.0)
        return False

    @property
    def current_varies(self) -> bool:
        """The uniform current changes in time (Gauss-Markov)."""
        c = self.current
        return self.current_on and c.gauss_markov_time > 0 and (c.speed_std > 0 or c.direction_std > 0)

    @property
    def force_on(self) -> bool:
        f = self.force
        return (any(a != 0 for a in f.amplitude) and f.amplitude_scale[1] > 0) or any(s > 0 for s in f.noise_std)

    @property
    def actuator_on(self) -> bool:
        a = self.actuator
        return (
            a.delay_steps[1] > 0
            or a.stuck_input >= 0
            or a.stuck_probability > 0
            or any(e != 1 for e in a.effectiveness)
            or tuple(a.weak_input) != (1.0, 1.0)
            or tuple(a.tau_max_scale) != (1.0, 1.0)
            or a.lag_time[1] > 0
        )

    @property
    def sensors_on(self) -> bool:
        return any(self.sensors.on(name) for name in SensorConfig.MAGNITUDES)

    @property
    def turning_on(self) -> bool:
        return self.obstacles.turn_rate_std > 0

    @property
    def active(self) -> bool:
        return self.current_on or self.force_on or self.actuator_on or self.sensors_on or self.turning_on

    # ------------------------------------------------------------- description
    def changed(self) -> dict[str, object]:
        """The fields that differ from the defaults, dotted (``current.speed``), values as plain
        Python (lists for pairs, strings for enums): the conditions, written down for logs."""
        out: dict[str, object] = {}
        for section in dataclasses.fields(self):
            mine, default = getattr(self, section.name), section.default_factory()
            for f in dataclasses.fields(mine):
                value, neutral = _plain(getattr(mine, f.name)), _plain(getattr(default, f.name))
                if value != neutral:
                    out[f"{section.name}.{f.name}"] = value
        return out

    def describe(self) -> str:
        """One line: ``none (the paper's simulator)`` or ``current.speed=[0.5, 0.5], ...``."""
        changed = self.changed()
        if not changed:
            return "none (the paper's simulator)"
        return ", ".join(f"{key}={value}" for key, value in changed.items())

    # ------------------------------------------------------------------ checks
    def validate(self, dim: int) -> None:
        """Raise ``ValueError`` naming the field (``disturbance.<...>``) and the fix. Every float
        setting (list elements included) must be finite (``etsac.finite.non_finite``)."""

        def need(ok: bool, message: str) -> None:
            if not ok:
                raise ValueError(f"disturbance.{message}")

        def pair(section: str, name: str, value, low: float = 0.0, high: float = math.inf) -> None:
            need(
                len(value) == 2 and low <= value[0] <= value[1] <= high,
                f"{section}.{name} must be [low, high] with {low:g} <= low <= high <= {high:g}, got {list(value)}.",
            )

        bad = non_finite(self)  # every float setting and list element: NaN and +-inf are refused
        if bad is not None:
            need(False, f"{bad[0]} must be a finite number, got {bad[1]}.")
        c, f, a = self.current, self.force, self.actuator
        if not isinstance(c.field, CurrentField):
            options = ", ".join(m.value for m in CurrentField)
            need(
                c.field in {m.value for m in CurrentField}, f"current.field must be one of {options}, got {c.field!r}."
            )
            c.field = CurrentField(c.field)
        need(
            len(c.velocity) in (0, dim),
            f"current.velocity must have {dim} entries (earth frame, m/s) or none, got {list(c.velocity)}.",
        )
        pair("current", "speed", c.speed)
        need(
            len(c.direction) == 2 and c.direction[0] <= c.direction[1],
            f"current.direction must be [low, high] rad with low <= high, got {list(c.direction)}.",
        )
        for name in ("gauss_markov_time", "speed_std", "direction_std"):
            need(getattr(c, name) >= 0, f"current.{name} must be non-negative, got {getattr(c, name)}.")
        varying = [name for name in ("gauss_markov_time", "speed_std", "direction_std") if getattr(c, name) > 0]
        fields = " and ".join(f"current.{name}" for name in varying)
        need(
            not varying or self.horizontal_current_on,
            f"{fields} {'act' if len(varying) > 1 else 'acts'} only on the horizontal uniform current (its speed and "
            f"direction vary in time), which is zero here (current.speed is [0, 0] and current.velocity has no "
            f"horizontal part); "
            f"give it a speed (current.speed or current.velocity) or set {fields} to 0.",
        )
        need(c.shear_rate[0] <= c.shear_rate[1], f"current.shear_rate must be [low, high], got {list(c.shear_rate)}.")
        need(
            c.vortex_circulation[0] <= c.vortex_circulation[1],
            f"current.vortex_circulation must be [low, high], got {list(c.vortex_circulation)}.",
        )
        need(c.vortex_core_radius > 0, f"current.vortex_core_radius must be positive, got {c.vortex_core_radius}.")
        dofs = 5 if dim == 3 else 3
        for name in ("amplitude", "noise_std"):
            values = list(getattr(f, name))
            need(
                len(values) in (0, dofs),
                f"force.{name} must have {dofs} entries (one per degree of freedom of Eq. (3)) or none, got {values}.",
            )
            need(all(v >= 0 for v in values), f"force.{name} must be non-negative, got {values}.")
        pair("force", "amplitude_scale", f.amplitude_scale)
        pair("force", "frequency", f.frequency)
        need(f.sinusoids >= 1, f"force.sinusoids must be at least 1, got {f.sinusoids}.")
        need(f.noise_time > 0, f"force.noise_time must be positive, got {f.noise_time}.")
        inputs = 3 if dim == 3 else 2
        delay = a.delay_steps
        need(
            len(delay) == 2
            and all(isinstance(k, int) and not isinstance(k, bool) for k in delay)
            and 0 <= delay[0] <= delay[1],
            f"actuator.delay_steps must be [low, high] whole numbers of control periods with 0 <= low <= high, "
            f"got {list(delay)}.",
        )
        need(
            -1 <= a.stuck_input < inputs,
            f"actuator.stuck_input must be -1 (none) or an input index 0..{inputs - 1}, got {a.stuck_input}.",
        )
        need(
            -1 <= a.stuck_value <= 1,
            f"actuator.stuck_value must be a normalised action in [-1, 1], got {a.stuck_value}.",
        )
        need(0 <= a.stuck_probability <= 1, f"actuator.stuck_probability must be in [0, 1], got {a.stuck_probability}.")
        values = list(a.effectiveness)
        need(
            len(values) in (0, inputs),
            f"actuator.effectiveness must have {inputs} entries (one per input) or none, got {values}.",
        )
        need(all(0 <= v <= 1 for v in values), f"actuator.effectiveness must lie in [0, 1], got {values}.")
        pair("actuator", "weak_input", a.weak_input, 0.0, 1.0)
        need(
            len(a.tau_max_scale) == 2 and 0 < a.tau_max_scale[0] <= a.tau_max_scale[1] <= 1,
            f"actuator.tau_max_scale must be [low, high] with 0 < low <= high <= 1, got {list(a.tau_max_scale)}.",
        )
        pair("actuator", "lag_time", a.lag_time)
        s = self.sensors
        for name in ("range_noise_std", "bearing_noise_std", "position_noise_std", "heading_noise_std"):
            pair("sensors", name, getattr(s, name))
        for name in ("miss_probability", "false_probability"):
            pair("sensors", name, getattr(s, name), 0.0, 1.0)
        need(
            len(s.range_scale) == 2 and 0 < s.range_scale[0] <= s.range_scale[1] <= 1,
            f"sensors.range_scale must be [low, high] with 0 < low <= high <= 1 (a factor on rho_max), "
            f"got {list(s.range_scale)}.",
        )
        need(
            self.obstacles.turn_rate_std >= 0,
            f"obstacles.turn_rate_std must be non-negative, got {self.obstacles.turn_rate_std}.",
        )
