"""Typed configuration of the sonar's beam range sensor (``scenario.sensing.beams``, not in the paper).

The beams are offered to policies beside the state (``info["beams"]``, ``AUVEnv.beams``); the state
of Eq. (24) is unchanged. ``etsac.sim.sensing.beams`` computes them.
"""

from __future__ import annotations

from dataclasses import dataclass

from etsac.configuration import yaml_defaults

MAX_BEAMS = 1024  # count x elevation_count: beyond it the (N, K, M) intersection costs more than it tells


@dataclass
@yaml_defaults("scenario/static2d.yaml", section="sensing.beams", partial=True)
class BeamConfig:
    """K beams over a field of view, from the vehicle's body frame, range rho_max (``sensing.rho_max``).

    2D: a fan of ``count`` beams over ``fov_deg`` of azimuth (``elevation_count`` must be 1). 3D: an
    azimuth x elevation grid of ``count`` x ``elevation_count`` beams over ``fov_deg`` x
    ``elevation_fov_deg``. A field of view of 360 deg spaces the beams 360 / count apart from -180 deg;
    a narrower one spans it edge to edge (one beam: straight ahead). The values are each scenario
    file's ``sensing.beams`` block (the Python defaults: static2d's fan, ``yaml_defaults``); the 3D
    files set a grid.
    """

    enabled: bool  # compute the beams at every step and reset (off: the paper's step pays nothing)
    count: int  # beams across the azimuth
    fov_deg: float  # azimuth field of view, deg, in (0, 360]
    walls: bool  # the mission area's boundary is seen as a surface (False: obstacles only)
    elevation_count: int = 1  # rows of beams across the elevation (3D); 1 in 2D
    elevation_fov_deg: float = 0.0  # elevation field of view, deg, in [0, 180] (3D)

    @property
    def num_beams(self) -> int:
        """K = count x elevation_count."""
        return self.count * self.elevation_count

    def validate(self, dim: int) -> BeamConfig:
        """Check ranges; raise ``ValueError`` with one sentence naming the field and the fix."""

        def need(ok: bool, message: str) -> None:
            if not ok:
                raise ValueError(message)

        for name in ("count", "elevation_count"):
            value = getattr(self, name)
            need(
                not isinstance(value, bool) and isinstance(value, int) and value >= 1,
                f"sensing.beams.{name} must be a positive integer, got {value!r}.",
            )
        need(0 < self.fov_deg <= 360, f"sensing.beams.fov_deg must be in (0, 360] deg, got {self.fov_deg}.")
        need(
            0 <= self.elevation_fov_deg <= 180,
            f"sensing.beams.elevation_fov_deg must be in [0, 180] deg, got {self.elevation_fov_deg}.",
        )
        if dim == 2:
            need(
                self.elevation_count == 1,
                f"a 2D fan has one row of beams: set sensing.beams.elevation_count=1, got {self.elevation_count}.",
            )
        need(
            self.elevation_count == 1 or self.elevation_fov_deg > 0,
            f"sensing.beams.elevation_count={self.elevation_count} rows need an elevation_fov_deg above 0.",
        )
        need(
            self.num_beams <= MAX_BEAMS,
            f"sensing.beams: count x elevation_count = {self.num_beams} beams exceeds {MAX_BEAMS}; use fewer.",
        )
        return self
