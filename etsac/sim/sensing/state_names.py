"""The names of the state's entries, in order (Eq. (24), then etsac's optional sensing blocks).

A module of plain tuples that imports nothing of etsac but the stacking (``history``), so that the scenario's config
(``ScenarioConfig.state_dim``), the state assembly (``etsac.sim.sensing.state_vector``), the baselines and the
exported policies read one record of the layout. docs/environment.md, "State layout", shows it.
"""

from __future__ import annotations

from etsac.sim.sensing.history import history_names, traced_columns

STATE_NAMES_3D = (
    "v_x",
    "v_y",
    "v_z",
    "q",
    "r",
    "x",
    "y",
    "z",
    "sin_theta",
    "cos_theta",
    "sin_psi",
    "cos_psi",
    "E_d",
    "E_r",
    "rho_o",
    "sin_beta_o",
    "cos_beta_o",
    "sin_alpha_o",
    "cos_alpha_o",
    "rho_b",
    "sin_beta_b",
    "cos_beta_b",
    "sin_alpha_b",
    "cos_alpha_b",
    "A_0",
    "A_1",
)
STATE_NAMES_2D = (
    "v_x",
    "v_y",
    "r",
    "x",
    "y",
    "sin_psi",
    "cos_psi",
    "E_d",
    "E_r",
    "rho_o",
    "sin_alpha_o",
    "cos_alpha_o",
    "rho_b",
    "sin_alpha_b",
    "cos_alpha_b",
    "A_0",
    "A_1",
)


BOUNDARY_NAMES_3D = ("rho_w", "sin_beta_w", "cos_beta_w", "sin_alpha_w", "cos_alpha_w")
BOUNDARY_NAMES_2D = ("rho_w", "sin_alpha_w", "cos_alpha_w")
SECOND_NAMES_3D = ("rho_o2", "sin_beta_o2", "cos_beta_o2", "sin_alpha_o2", "cos_alpha_o2")
SECOND_NAMES_2D = ("rho_o2", "sin_alpha_o2", "cos_alpha_o2")
# The paper's event-triggered obstacle block of Eq. (16)-(21), (26): what ``sensing.state=beams`` leaves out.
OBSTACLE_BLOCK_3D = ("E_d", "E_r", "rho_o", "sin_beta_o", "cos_beta_o", "sin_alpha_o", "cos_alpha_o")
OBSTACLE_BLOCK_2D = ("E_d", "E_r", "rho_o", "sin_alpha_o", "cos_alpha_o")
STATE_CHOICES = ("paper", "beams", "both")  # ``sensing.state``


def beam_names(num_beams: int) -> tuple[str, ...]:
    """``beam_00``, ``beam_01``, ...: the beams' ranges over rho_max, beam k as numbered by
    ``etsac.sim.sensing.beams.beam_angles`` (k = elevation row x count + azimuth)."""
    width = max(2, len(str(num_beams - 1)))
    return tuple(f"beam_{k:0{width}d}" for k in range(num_beams))


def state_names(
    dim: int,
    sense_boundary: bool = False,
    second_obstacle: bool = False,
    obstacle_velocity: bool = False,
    state: str = "paper",
    num_beams: int = 0,
) -> tuple[str, ...]:
    """Names of the state entries, in order, for ``dim`` = 2 or 3 (and the optional sensing blocks).

    ``state`` (``sensing.state``): ``paper`` keeps Eq. (24); ``beams`` leaves out the obstacle block
    (``OBSTACLE_BLOCK_*``) and appends the ``num_beams`` beam ranges; ``both`` appends them to Eq. (24).
    The optional blocks follow the beams."""
    names = STATE_NAMES_3D if dim == 3 else STATE_NAMES_2D
    if state == "beams":
        block = OBSTACLE_BLOCK_3D if dim == 3 else OBSTACLE_BLOCK_2D
        names = tuple(name for name in names if name not in block)
    if state in ("beams", "both"):
        names = names + beam_names(num_beams)
    if sense_boundary:
        names = names + (BOUNDARY_NAMES_3D if dim == 3 else BOUNDARY_NAMES_2D)
    if second_obstacle:
        names = names + (SECOND_NAMES_3D if dim == 3 else SECOND_NAMES_2D)
    if obstacle_velocity:
        names = names + ("u_o", "v_o", "w_o")[:dim]
    return names


def scenario_observation_names(cfg) -> tuple[str, ...]:
    """``state_names`` of a ``ScenarioConfig`` (its dim and optional sensing blocks): one observation,
    before ``sensing.history`` and ``sensing.trace`` stack it."""
    s = cfg.sensing
    state = getattr(s.state, "value", s.state)  # a StateChoice, or its string before validation
    return state_names(cfg.dim, s.sense_boundary, s.second_obstacle, s.obstacle_velocity, state, s.beams.num_beams)


def scenario_trace_columns(cfg) -> tuple[int, ...] | None:
    """The observation's entries a trace holds (``sensing.trace_of``; ``None``: all of them)."""
    return traced_columns(scenario_observation_names(cfg), tuple(cfg.sensing.trace_of))


def scenario_state_names(cfg) -> tuple[str, ...]:
    """``scenario_observation_names`` stacked with ``sensing.history`` and ``sensing.trace``
    (``etsac.sim.sensing.history.history_names``)."""
    s = cfg.sensing
    names = scenario_observation_names(cfg)
    columns = traced_columns(names, tuple(s.trace_of))
    return history_names(names, cfg.action_dim, s.history, s.history_actions, tuple(s.trace), columns)
