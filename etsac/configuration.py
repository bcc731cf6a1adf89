"""Reading etsac's configs (conf/, shipped as ``etsac.conf``) outside Hydra's apps.

Low in the package: it imports nothing of etsac, so every layer (``etsac.sim`` included) may use it.
Importing it registers the OmegaConf resolvers the YAML files use:

- ``${by_dim:${scenario.dim},v2,v3}``: ``v2`` in a 2D scenario, ``v3`` in a 3D one;
- ``${by_motion:${scenario.layout.num_moving},v_static,v_moving}``: by whether layouts have moving obstacles;
- ``${if_set:value,then,otherwise}``: used for the run directory of ``resume=<run dir>``.

A resolver's mistake raises ``ConfigError`` with one sentence that names the field and the fix.
"""

from __future__ import annotations

from typing import Any

from omegaconf import OmegaConf


class ConfigError(ValueError):
    """A configuration value is wrong; the message names the field and says how to fix it."""


def by_dim(dim: Any, value_2d: Any, value_3d: Any) -> Any:
    """Resolver ``by_dim``: pick the 2D or the 3D value of a per-dimension setting (Table 2)."""
    if dim == 2:
        return value_2d
    if dim == 3:
        return value_3d
    raise ConfigError(f"scenario.dim must be 2 or 3 to pick a per-dimension value, got {dim!r}.")


def by_motion(num_moving: Any, value_static: Any, value_moving: Any) -> Any:
    """Resolver ``by_motion``: pick the value for layouts without moving obstacles or with them."""
    if isinstance(num_moving, bool) or not isinstance(num_moving, int) or num_moving < 0:
        raise ConfigError(
            f"scenario.layout.num_moving must be a whole number >= 0 to pick a per-motion value, got {num_moving!r}."
        )
    return value_static if num_moving == 0 else value_moving


def if_set(value: Any, then: Any, otherwise: Any) -> Any:
    """Resolver ``if_set``: ``then`` when ``value`` is set (not null, empty or ``auto``), else ``otherwise``.

    conf/config.yaml uses it to put a resumed run's Hydra files into the resumed run directory
    (``resume=auto`` names no directory: the job's own one is continued, if it holds a run).
    """
    return then if value not in (None, "", "auto") else otherwise


OmegaConf.register_new_resolver("by_dim", by_dim, replace=True)
OmegaConf.register_new_resolver("by_motion", by_motion, replace=True)
OmegaConf.register_new_resolver("if_set", if_set, replace=True)
