"""Typed configuration of a scenario: everything the simulator needs, nothing of the learner.

These dataclasses are both the Python API (``ScenarioConfig(...)``) and the schema that Hydra
validates ``conf/scenario/*.yaml`` against, so a misspelt key or a wrong type fails when the
config is composed. Range checks that a type cannot express live in ``validate()``; each error
names the field and says how to fix it.

Units: metres, seconds, radians. The mission area is the box [0, x_max] x [0, y_max] (x [0, z_max]
in 3D) in the earth-fixed frame (Eq. (14) divides positions by these maxima).
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from enum import Enum

from etsac.configuration import yaml_defaults
from etsac.finite import non_finite
from etsac.sim.config.beams import BeamConfig
from etsac.sim.disturbances.config import DisturbanceConfig
from etsac.sim.physics.params import VehicleParams
from etsac.sim.sensing.state_names import scenario_state_names, scenario_trace_columns


class Integrator(Enum):
    rk4 = "rk4"
    euler = "euler"


class EventFlags(Enum):
    """How E_d and E_r are computed (an open point: docs/environment.md)."""

    memoryless = "memoryless"  # Eq. (16), (26): from the current distance (default)
    latched = "latched"  # Algorithm 1 lines 18-23: once 1 within an episode, stays 1


class StateChoice(Enum):
    """What the state reports of the obstacles (``sensing.state``; not in the paper beyond ``paper``)."""

    paper = "paper"  # the event-triggered nearest obstacle of Eq. (16)-(21), (26) (default: Eq. (24) exact)
    beams = "beams"  # the sonar's beam ranges over rho_max instead of that block
    both = "both"  # the paper's block and the beam ranges


class ObstacleTerm(Enum):
    """The obstacle term r_o of the reward (``reward.obstacle_term``)."""

    paper = "paper"  # Eq. (27)-(28): switched by E_d and E_r (default)
    clearance = "clearance"  # not in the paper: a plain cost on the clearance inside the unsafe area


class ProgressDistance(Enum):
    """What the progress term r_p measures progress along (``reward.progress_distance``)."""

    straight = "straight"  # the straight line to the target centre (default)
    path = "path"  # the shortest way round the static obstacles (etsac.sim.task.path_distance)


class ProgressCredit(Enum):
    """Which metres the progress term r_p pays for (``reward.progress_credit``)."""

    change = "change"  # every metre gained is paid and every metre lost charged (default: telescopes)
    record = "record"  # only metres beyond the episode's best distance so far; a metre lost costs nothing


class Placement(Enum):
    """Where random obstacles are drawn."""

    corridor = "corridor"  # near the start-target segment, so that they are in the way
    uniform = "uniform"  # anywhere in the mission area


@dataclass
class IntegrationConfig:
    """Time stepping of Eq. (1)-(3) (open points: docs/environment.md).

    ``control_period`` is the time one ``env.step`` lasts (the action is held); it is split into
    ``control_period / physics_dt`` integrator steps. Saturation and the pitch bound are applied
    after every integrator step, outside the equations.
    """

    method: Integrator = Integrator.rk4
    physics_dt: float = 0.1  # s: five RK4 steps per control period by default
    control_period: float = 0.5  # s (open point; docs/environment.md gives the measurements behind it)
    saturate_velocity: bool = True  # clamp |u|,|v|,|w| <= v_max, |q| <= q_max, |r| <= r_max
    pitch_max: float = 1.2217304763960306  # rad (70 deg): |theta| <= pitch_max keeps 1/cos finite

    def substeps(self) -> int:
        n = self.control_period / self.physics_dt
        return max(1, int(round(n)))


@dataclass
class AreaConfig:
    """The mission area [0, x_max] x [0, y_max] (x [0, z_max]); Eq. (14) and (22) use the maxima."""

    x_max: float = 50.0
    y_max: float = 50.0
    z_max: float = 50.0


@dataclass
class SensingConfig:
    """Sonar and safety distances of Sec. 3.1-3.2 (Table 2)."""

    rho_max: float = 7.0  # detection range beyond an obstacle's surface, Eq. (16)
    rho_c: float = 1.0  # collision radius, Eq. (17)
    rho_s: float = 3.0  # safe distance, Eq. (26)
    event_flags: EventFlags = EventFlags.memoryless
    # Not in the paper (False keeps Eq. (24) exact): the sonar also reports the nearest point of the
    # mission area's boundary within rho_max, appended to the state as rho_bar_w, sin/cos alpha_w
    # (and sin/cos beta_w in 3D) -- see etsac.sim.sensing.state_vector.boundary_terms.
    sense_boundary: bool = False
    # Not in the paper (False keeps Eq. (24) exact): the second nearest obstacle (by surface distance)
    # is also reported, appended as rho_bar_o2, (sin/cos beta_o2,) sin/cos alpha_o2 with Eq. (17)-(21)
    # applied to it -- see etsac.sim.sensing.state_vector.second_obstacle_terms. E_d, E_r and the reward still use
    # the nearest one only.
    second_obstacle: bool = False
    # Not in the paper (False keeps the second block memoryless): with ``second_obstacle``, a static
    # obstacle once detected (Eq. (16)) stays known for the rest of the episode, and the second block
    # reports the nearest obstacle, detected now or known, that the first block does not show, at any
    # distance (rho_bar_o2 clipped at 3) -- see etsac.sim.sensing.geometry.nearest_obstacle.
    obstacle_memory: bool = False
    # Not in the paper (False keeps Eq. (24) exact): the nearest obstacle's velocity in the body frame,
    # over v_max, appended (2 entries in 2D, 3 in 3D; 0 when it is not detected) -- see
    # etsac.sim.sensing.state_vector.obstacle_velocity_terms.
    obstacle_velocity: bool = False
    # Not in the paper (off by default): the sonar's beam range readings, offered to policies beside
    # the state -- etsac/sim/config/beams.py, etsac.sim.sensing.beams -- and, with ``state``, in it.
    beams: BeamConfig = field(default_factory=BeamConfig)
    # What the state reports of the obstacles: the paper's event-triggered nearest obstacle (E_d, E_r,
    # rho_o and its bearing; the default, Eq. (24) exact), the beams' ranges over rho_max in its place
    # (``beams``), or both -- see etsac.sim.sensing.state_vector.assemble_state.
    state: StateChoice = StateChoice.paper
    # Not in the paper (0 keeps Eq. (24) exact): memory, the state is the observation o_t followed by the
    # k previous ones o_{t-1}..o_{t-k} and, with history_actions, the k previous actions a_{t-1}..a_{t-k}
    # (history_actions is ignored at k = 0; k <= max_steps) -- see etsac.sim.sensing.history.
    history: int = 0
    history_actions: bool = True
    # Not in the paper (empty keeps Eq. (24) exact): memory of the whole episode, one exponential trace of
    # the observations per decay lambda in (0, 1), m = lambda m + (1 - lambda) o_t from the episode's first
    # observation on, appended after the history (a trace of x, y: where the vehicle has been) -- see
    # etsac.sim.sensing.history.
    trace: list[float] = field(default_factory=list)
    # Not in the paper: the observation's entries each trace holds, by name (for example [x, y], where the
    # vehicle has been: 2 entries a trace in place of the whole observation); [] traces them all.
    trace_of: list[str] = field(default_factory=list)


@dataclass
@yaml_defaults("scenario/static2d.yaml", section="reward")
class RewardConfig:
    """Weights of Eq. (27)-(31) (Table 2) and the terminal rewards r_f of Eq. (31).

    Each scenario file writes its values (``conf/scenario/<name>.yaml``, ``reward:``); the Python
    defaults of ``RewardConfig()`` are static2d's, read from that file (``yaml_defaults``)."""

    zeta_os: float
    zeta_ou: float
    zeta_b: float
    zeta_e: float
    r_running: float  # A = [0, 0]
    r_timeout: float  # A = [0, 1]
    r_failure: float  # A = [1, 0]
    r_success: float  # A = [1, 1]
    # Not in the paper (0 keeps Eq. (32) exact): r_p = progress_weight * (rho_b before - rho_b after),
    # a reward per metre of progress towards the target centre, added to r.
    progress_weight: float
    # Not in the paper: what r_p's metres are measured along, ``straight`` (the line to the target centre)
    # or ``path`` (the shortest free way round the static obstacles, on a grid of cells of side
    # path_resolution m, computed once per episode -- etsac.sim.task.path_distance).
    progress_distance: ProgressDistance
    path_resolution: float
    # Not in the paper: ``change`` pays every metre gained and charges every metre lost (a potential-based
    # shaping), ``record`` pays only the metres by which the distance falls below the episode's best so
    # far, so that a detour away from the target costs nothing but time and no loop pays twice.
    progress_credit: ProgressCredit
    # Not in the paper (``paper`` keeps Eq. (27)-(28)): ``clearance`` replaces r_o by a plain shaping on
    # the nearest surface's clearance, without E_d, E_r or the bearing: -zeta_clearance * clip((rho_c +
    # rho_s - clearance) / rho_s, 0, 1), 0 outside the unsafe area, zeta_clearance at the collision radius.
    obstacle_term: ObstacleTerm
    zeta_clearance: float


@dataclass
@yaml_defaults("scenario/static2d.yaml", section="layout", partial=True)
class LayoutConfig:
    """How random layouts (start pose, target, obstacles) are drawn. The paper gives none. The obstacle
    counts are each scenario file's (the Python defaults: static2d's, ``yaml_defaults``)."""

    num_static: int
    num_moving: int
    static_radius: tuple[float, float] = (2.0, 4.0)  # m, uniform
    moving_radius: tuple[float, float] = (2.0, 3.0)  # m, uniform
    moving_speed: tuple[float, float] = (0.3, 1.0)  # m/s, uniform; direction uniform
    min_start_target_distance: float = 30.0  # m between start position and target centre
    boundary_margin: float = 5.0  # m: start and target centres lie this far inside the area
    start_clearance: float = 4.0  # m: obstacle surface to start >= this (rho_c + rho_s)
    target_clearance: float = 1.0  # m: obstacle surface to target surface >= this
    placement: Placement = Placement.uniform  # the paper's task; `corridor` is etsac's harder benchmark
    corridor_halfwidth: float = 6.0  # m: obstacle centres within this of the start-target segment
    corridor_span: tuple[float, float] = (0.15, 0.85)  # fraction of the segment they are drawn on
    max_attempts: int = 64  # rejection-sampling rounds of 16 candidates before giving up
    # Not in the paper (empty keeps the paper's random layouts): layout families of the benchmark
    # (etsac.sim.layouts.families; docs/benchmark.md), drawn uniformly per episode (a repeated name
    # weighs more); "bench" stands for the scenario's benchmark families.
    families: list[str] = field(default_factory=list)
    tier: str = "mixed"  # the families' tier: easy, medium, hard, or mixed (uniform over the three)


@dataclass
@yaml_defaults("scenario/static2d.yaml", partial=True)
class ScenarioConfig:
    """A complete scenario: vehicle, time stepping, area, sensing, reward, layouts, step limit. Its
    name, dimension and step limit are each scenario file's (the Python defaults: static2d's)."""

    name: str
    dim: int
    max_steps: int  # episode step limit (A = [0, 1] when reached)
    target_radius: float = 2.0  # phi_b, Table 2
    max_obstacles: int = 0  # obstacle slots per vehicle; 0 means num_static + num_moving
    vehicle: VehicleParams = field(default_factory=VehicleParams)
    integration: IntegrationConfig = field(default_factory=IntegrationConfig)
    area: AreaConfig = field(default_factory=AreaConfig)
    sensing: SensingConfig = field(default_factory=SensingConfig)
    reward: RewardConfig = field(default_factory=RewardConfig)
    layout: LayoutConfig = field(default_factory=LayoutConfig)
    # Not in the paper (all off by default: the paper's simulator): current, d of Eq. (3), actuator
    # faults and delay, turning obstacles -- etsac/sim/disturbances/config.py.
    disturbance: DisturbanceConfig = field(default_factory=DisturbanceConfig)

    @property
    def obstacle_slots(self) -> int:
        """K: ``max_obstacles``, else num_static + num_moving; with ``layout.families`` at least the
        largest family's."""
        total = self.layout.num_static + self.layout.num_moving
        slots = self.max_obstacles if self.max_obstacles > 0 else total
        if self.layout.families:
            from etsac.sim.layouts.families.registry import family_slots

            slots = max(slots, family_slots(self.layout.families, self.dim, self.layout.num_moving > 0))
        return slots

    @property
    def state_dim(self) -> int:
        """26 (3D) or 17 (2D), plus etsac's optional sensing blocks: the length of the state's names."""
        return len(scenario_state_names(self))

    @property
    def action_dim(self) -> int:
        return 3 if self.dim == 3 else 2

    @property
    def area_max(self) -> tuple[float, ...]:
        a = self.area
        return (a.x_max, a.y_max, a.z_max) if self.dim == 3 else (a.x_max, a.y_max)

    def validate(self) -> ScenarioConfig:
        """Check ranges; raise ``ValueError`` naming the field and the fix. Returns ``self``.

        Every float setting (``etsac.finite.non_finite``: the nested configs and each element of a
        list included) must be finite: NaN and +-inf are refused everywhere."""

        def need(ok: bool, message: str) -> None:
            if not ok:
                raise ValueError(f"scenario '{self.name}': {message}")

        need(self.dim in (2, 3), f"dim must be 2 or 3, got {self.dim}.")
        # Every float setting, nested ones and list elements included, before the range checks
        # (a comparison with NaN is false, so NaN slips through checks written as need(not ...),
        # and inf passes every lower bound).
        bad = non_finite(self)
        if bad is not None:
            need(False, f"{bad[0]} must be a finite number, got {bad[1]}.")
        # A config built in Python may hold strings where the schema has enums: convert them, so
        # that a misspelt value is an error rather than a silent fallback in a comparison.
        for section, name, kind in (
            (self.integration, "method", Integrator),
            (self.sensing, "event_flags", EventFlags),
            (self.sensing, "state", StateChoice),
            (self.reward, "obstacle_term", ObstacleTerm),
            (self.reward, "progress_distance", ProgressDistance),
            (self.reward, "progress_credit", ProgressCredit),
            (self.layout, "placement", Placement),
        ):
            value = getattr(section, name)
            if not isinstance(value, kind):
                options = ", ".join(member.value for member in kind)
                need(value in {member.value for member in kind}, f"{name} must be one of {options}, got {value!r}.")
                setattr(section, name, kind(value))
        need(self.max_steps >= 1, f"max_steps must be at least 1, got {self.max_steps}.")
        need(
            self.reward.zeta_clearance >= 0,
            f"reward.zeta_clearance is a cost and must be non-negative, got {self.reward.zeta_clearance}.",
        )
        need(
            self.reward.path_resolution > 0,
            f"reward.path_resolution is a cell side in m and must be positive, got {self.reward.path_resolution}.",
        )
        need(
            self.reward.progress_distance == ProgressDistance.straight or self.reward.progress_weight != 0,
            "reward.progress_distance=path measures the progress term, which reward.progress_weight=0 turns off; "
            "set a progress_weight (preset=fast and preset=bench use 0.1) or leave progress_distance=straight.",
        )
        need(
            self.reward.progress_credit == ProgressCredit.change or self.reward.progress_weight != 0,
            "reward.progress_credit=record changes the progress term, which reward.progress_weight=0 turns off; "
            "set a progress_weight (preset=fast and preset=bench use 0.1) or leave progress_credit=change.",
        )
        need(self.target_radius > 0, f"target_radius must be positive, got {self.target_radius}.")
        self.vehicle.validate()
        i = self.integration
        need(i.physics_dt > 0, f"integration.physics_dt must be positive, got {i.physics_dt}.")
        need(
            i.control_period >= i.physics_dt,
            f"integration.control_period ({i.control_period}) must be >= physics_dt ({i.physics_dt}).",
        )
        ratio = i.control_period / i.physics_dt
        need(
            abs(ratio - round(ratio)) < 1e-6,
            f"integration.control_period ({i.control_period}) must be a whole multiple of physics_dt ({i.physics_dt}).",
        )
        need(
            0 < i.pitch_max < math.pi / 2,
            f"integration.pitch_max must be in (0, pi/2) rad, got {i.pitch_max}.",
        )
        for name in ("x_max", "y_max", "z_max"):
            need(getattr(self.area, name) > 0, f"area.{name} must be positive.")
        s = self.sensing
        need(s.rho_c > 0, f"sensing.rho_c must be positive, got {s.rho_c}.")
        need(
            s.rho_max > s.rho_c,
            f"sensing.rho_max ({s.rho_max}) is the detection range and must exceed the collision "
            f"radius sensing.rho_c ({s.rho_c}).",
        )
        need(s.rho_s >= 0, f"sensing.rho_s must be non-negative, got {s.rho_s}.")
        need(
            s.rho_c + s.rho_s <= s.rho_max,
            f"the unsafe area (sensing.rho_c + sensing.rho_s = {s.rho_c + s.rho_s}) must lie within the "
            f"detection range sensing.rho_max ({s.rho_max}); lower rho_s or raise rho_max.",
        )
        need(
            not isinstance(s.history, bool) and isinstance(s.history, int) and 0 <= s.history <= self.max_steps,
            f"sensing.history must be a whole number of past steps from 0 (off) to max_steps ({self.max_steps}: "
            f"an episode holds no older observation), got {s.history!r}; set it in that range.",
        )
        need(
            isinstance(s.history_actions, bool),
            f"sensing.history_actions must be true or false, got {s.history_actions!r}.",
        )
        decays = list(s.trace) if isinstance(s.trace, (list, tuple)) else None
        need(
            decays is not None
            and all(not isinstance(d, bool) and isinstance(d, (int, float)) and 0 < d < 1 for d in decays)
            and len(set(decays)) == len(decays),
            f"sensing.trace must be a list of distinct decays between 0 and 1 (for example [0.9,0.99]; [] is off), "
            f"got {s.trace!r}.",
        )
        traced = list(s.trace_of) if isinstance(s.trace_of, (list, tuple)) else None
        need(
            traced is not None and all(isinstance(name, str) for name in traced) and len(set(traced)) == len(traced),
            f"sensing.trace_of must be a list of distinct entry names of the observation (for example [x,y]; [] "
            f"traces them all), got {s.trace_of!r}.",
        )
        need(
            not traced or bool(decays),
            "sensing.trace_of names the entries a trace holds, but sensing.trace is [] (no trace); give "
            "sensing.trace its decays (for example [0.95,0.99]) or leave trace_of at [].",
        )
        try:
            s.beams.validate(self.dim)
        except ValueError as err:
            need(False, str(err))
        try:
            scenario_trace_columns(self)  # every name an entry of this scenario's observation
        except ValueError as err:
            need(False, str(err))
        lay = self.layout
        need(lay.num_static >= 0 and lay.num_moving >= 0, "layout.num_static/num_moving must be >= 0.")
        for name in ("static_radius", "moving_radius", "moving_speed", "corridor_span"):
            lo, hi = getattr(lay, name)
            need(0 <= lo <= hi, f"layout.{name} must be [low, high] with 0 <= low <= high, got {[lo, hi]}.")
        need(lay.static_radius[0] > 0 or lay.num_static == 0, "layout.static_radius must be > 0.")
        need(lay.moving_radius[0] > 0 or lay.num_moving == 0, "layout.moving_radius must be > 0.")
        need(lay.corridor_span[1] <= 1, "layout.corridor_span must lie within [0, 1].")
        need(lay.max_attempts >= 1, "layout.max_attempts must be at least 1.")
        half = min(self.area_max) / 2
        need(
            0 <= lay.boundary_margin < half,
            f"layout.boundary_margin must be in [0, {half}) m, got {lay.boundary_margin}.",
        )
        span = math.dist([lay.boundary_margin] * self.dim, [m - lay.boundary_margin for m in self.area_max])
        need(
            lay.min_start_target_distance < span,
            f"layout.min_start_target_distance ({lay.min_start_target_distance} m) cannot be met "
            f"inside the area (at most {span:.1f} m); lower it or boundary_margin.",
        )
        total = lay.num_static + lay.num_moving
        room, covered, fit = layout_room(self)
        need(
            covered <= room,
            f"layout.num_static={lay.num_static} and num_moving={lay.num_moving} obstacles of the smallest "
            f"radii (static_radius {lay.static_radius[0]} m, moving_radius {lay.moving_radius[0]} m) cover "
            f"{covered:,.0f} m^{self.dim}, more than the whole mission area ({room:,.0f} m^{self.dim}); at most "
            f"{fit:,} static ones fit beside the moving ones: lower the counts or the radii.",
        )
        need(
            self.max_obstacles == 0 or self.max_obstacles >= total,
            f"max_obstacles ({self.max_obstacles}) must be 0 or at least num_static + num_moving ({total}).",
        )
        if lay.families:
            from etsac.sim.layouts.families.registry import family_problem

            problem = family_problem(lay.families, self.dim, lay.num_moving > 0, lay.tier)
            need(problem is None, problem or "")
            need(
                min(self.area_max) >= 50.0,
                f"layout.families are built for a mission area of at least 50 m a side, got {list(self.area_max)}; "
                "enlarge the area or drop layout.families.",
            )
        elif lay.tier != "mixed":
            need(False, f"layout.tier ({lay.tier!r}) applies to layout.families only; set layout.families too.")
        need(self.obstacle_slots >= 1, "a scenario needs at least one obstacle slot; set max_obstacles >= 1.")
        try:
            self.disturbance.validate(self.dim)
        except ValueError as err:
            need(False, str(err))
        need(
            not s.obstacle_memory or s.second_obstacle,
            "sensing.obstacle_memory reports the known obstacles in the second obstacle's block; set "
            "sensing.second_obstacle=true as well.",
        )
        need(
            not (s.obstacle_memory and self.disturbance.sensors_on),
            "sensing.obstacle_memory cannot be combined with disturbance.sensors (the memory holds the true "
            "positions of what was detected); turn one of them off.",
        )
        need(
            not (self.disturbance.sensors_on and s.event_flags == EventFlags.latched),
            "disturbance.sensors cannot be combined with sensing.event_flags=latched (the latched flags would "
            "mix the sonar's reports with the truth); use event_flags=memoryless.",
        )
        return self


def layout_room(cfg: ScenarioConfig) -> tuple[float, float, int]:
    """The bound on how many obstacles a layout may hold, from the area they must fit in.

    Returns ``(room, covered, fit)``: the mission area's size (m^2 in 2D, m^3 in 3D), what the
    obstacles cover at their smallest radii (their discs or balls, as if none overlapped), and how
    many static obstacles of the smallest static radius fit in what the moving ones leave. A layout
    whose obstacles cover more than the whole area is refused (``ScenarioConfig.validate``).
    """
    lay = cfg.layout
    ball = math.pi if cfg.dim == 2 else 4.0 * math.pi / 3.0  # area of the unit disc, volume of the unit ball

    def footprint(radius: float) -> float:
        return ball * radius**cfg.dim

    room = math.prod(cfg.area_max)
    moving = lay.num_moving * footprint(lay.moving_radius[0])
    covered = lay.num_static * footprint(lay.static_radius[0]) + moving
    static = footprint(lay.static_radius[0])
    fit = int(max(0.0, room - moving) // static) if static > 0 else lay.num_static
    return room, covered, fit
