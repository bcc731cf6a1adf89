"""Vehicle constants of the paper (Table 2), as one dataclass.

Every number here is the paper's (Table 2, Sec. 2-3). Units are SI: metres, seconds, radians,
kilograms (added masses), newtons and newton-metres (forces and torques).
"""

from __future__ import annotations

from dataclasses import dataclass, fields

from etsac.finite import non_finite


@dataclass
class VehicleParams:
    """Hydrodynamic parameters of the underactuated 5-DOF AUV of Eq. (3) (Table 2).

    A plain (mutable) dataclass so that it can serve as an OmegaConf/Hydra schema; treat it as
    read-only once an environment holds it. The damping terms are ``f_j = a_j j + b_j j|j| + c_j j^3`` for j in
    u, v, w, q, r; the tuple
    ``f_u`` holds ``(a_u, b_u, c_u)`` and likewise for the others.
    """

    m11: float = 25.0
    m22: float = 17.5
    m33: float = 30.0
    m55: float = 22.5
    m66: float = 15.0
    f_u: tuple[float, float, float] = (0.31, 0.11, 0.08)
    f_v: tuple[float, float, float] = (20.23, 15.56, 12.17)
    f_w: tuple[float, float, float] = (10.51, 9.29, 7.16)
    f_q: tuple[float, float, float] = (11.13, 10.69, 9.48)
    f_r: tuple[float, float, float] = (3.11, 2.31, 0.91)
    rho_g_nabla_gml: float = 9.7  # buoyancy term rho*g*nabla*GM_L of Eq. (3), N*m
    tau_max: tuple[float, float, float] = (100.0, 100.0, 100.0)  # tau_u, tau_q, tau_r maxima
    v_max: float = 3.0  # m/s, Eq. (12)
    q_max: float = 0.3  # rad/s, Eq. (13)
    r_max: float = 1.0  # rad/s, Eq. (13)

    def __post_init__(self) -> None:
        self.validate()

    def validate(self) -> None:
        """Raise ``ValueError`` naming the field when a value is out of its range (NaN and +-inf included)."""
        bad = non_finite(self)
        if bad is not None:
            raise ValueError(f"VehicleParams.{bad[0]} must be a finite number, got {bad[1]}.")
        for name in ("m11", "m22", "m33", "m55", "m66", "v_max", "q_max", "r_max"):
            value = getattr(self, name)
            if not value > 0:
                raise ValueError(f"VehicleParams.{name} must be positive, got {value}.")
        for name in ("f_u", "f_v", "f_w", "f_q", "f_r", "tau_max"):
            value = getattr(self, name)
            if len(value) != 3:
                raise ValueError(f"VehicleParams.{name} must have 3 entries, got {value}.")
        if any(t <= 0 for t in self.tau_max):
            raise ValueError(f"VehicleParams.tau_max entries must be positive, got {self.tau_max}.")

    @classmethod
    def from_dict(cls, values: dict | None) -> VehicleParams:
        """Build from a mapping (a YAML/OmegaConf block); unknown keys are an error."""
        if values is None:
            return cls()
        known = {f.name for f in fields(cls)}
        unknown = set(values) - known
        if unknown:
            raise ValueError(f"Unknown vehicle parameter(s) {sorted(unknown)}; valid names are {sorted(known)}.")
        converted = {k: tuple(v) if isinstance(v, (list, tuple)) else v for k, v in values.items()}
        return cls(**converted)


TABLE2 = VehicleParams()
"""The paper's Table 2 values."""
