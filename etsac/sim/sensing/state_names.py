"""The names of the state's entries, in order (Eq. (24), then etsac's optional sensing blocks).

A module of plain tuples that imports nothing of etsac but the stacking (``history``), so that the scenario's config
(``ScenarioConfig.state_dim``), the state assembly (``etsac.sim.sensing.state_vector``), the baselines and the
exported policies read one record of the layout. docs/environment.md, "State layout", shows it.
"""

from __future__ import annotations

from etsac.sim.sensing.history import history_names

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


def state_names(
    dim: int, sense_boundary: bool = False, second_obstacle: bool = False, obstacle_velocity: bool = False
) -> tuple[str, ...]:
    """Names of the state entries, in order, for ``dim`` = 2 or 3 (and the optional sensing blocks)."""
    names = STATE_NAMES_3D if dim == 3 else STATE_NAMES_2D
    if sense_boundary:
        names = names + (BOUNDARY_NAMES_3D if dim == 3 else BOUNDARY_NAMES_2D)
    if second_obstacle:
        names = names + (SECOND_NAMES_3D if dim == 3 else SECOND_NAMES_2D)
    if obstacle_velocity:
        names = names + ("u_o", "v_o", "w_o")[:dim]
    return names


def scenario_state_names(cfg) -> tuple[str, ...]:
    """``state_names`` of a ``ScenarioConfig`` (its dim and optional sensing blocks), stacked with
    ``sensing.history`` (``etsac.sim.sensing.history.history_names``)."""
    s = cfg.sensing
    names = state_names(cfg.dim, s.sense_boundary, s.second_obstacle, s.obstacle_velocity)
    return history_names(names, cfg.action_dim, s.history, s.history_actions)
