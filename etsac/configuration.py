"""Reading etsac's configs (conf/, shipped as ``etsac.conf``): one front for every command.

- ``compose``: Hydra's compose API over ``etsac.conf`` (the one place it is called outside the simulator);
- ``one_sentence``: an OmegaConf or Hydra error as one sentence naming the key;
- ``ConfigError``: a configuration value is wrong (the message names the field and the fix);
- ``yaml_defaults``: a config dataclass whose Python defaults are read from its YAML file, the one
  place each value is written.

Low in the package: it imports nothing of etsac, so every layer (``etsac.sim`` included) may use it;
Hydra is imported by ``compose`` only. Importing it registers the OmegaConf resolvers the YAML files use:

- ``${by_dim:${scenario.dim},v2,v3}``: ``v2`` in a 2D scenario, ``v3`` in a 3D one;
- ``${by_motion:${scenario.layout.num_moving},v_static,v_moving}``: by whether layouts have moving obstacles;
- ``${if_set:value,then,otherwise}``: used for the run directory of ``resume=<run dir>``.

A resolver's mistake raises ``ConfigError`` with one sentence that names the field and the fix.
"""

from __future__ import annotations

import copy
import dataclasses
import functools
import re
import typing
from collections.abc import Sequence
from enum import Enum
from importlib import resources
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


def one_sentence(error: BaseException) -> str:
    """An OmegaConf or Hydra error (multi-line, often wrapped) as one sentence naming the key.

    OmegaConf puts the key on a ``full_key:`` line and Hydra wraps OmegaConf's error in its own; this
    reads the whole chain of causes and gives ``<key>: <reason>``, with the options of a config group
    (``choose one of ...``) or a hint for a misspelt key where Hydra gives them. A ``ConfigError``
    among the causes (a resolver's, an interpolation's check) is already one sentence: it is returned.
    """
    texts, cause = [], error
    while cause is not None:  # Hydra wraps OmegaConf's error, which names the key
        if isinstance(cause, ConfigError) and cause is not error:
            return str(cause)
        texts.append(str(cause))
        cause = cause.__cause__ or cause.__context__
    text = "\n".join(texts)
    lines = [line.strip() for line in text.splitlines() if line.strip()]
    if not lines:
        return type(error).__name__
    full_key = next((line.split(":", 1)[1].strip() for line in lines if line.startswith("full_key:")), None)
    options = []
    if "Available options in" in text:
        start = next(i for i, line in enumerate(lines) if line.startswith("Available options in"))
        options = [line for line in lines[start + 1 :] if not line.startswith(("Config search path", "provider="))]
    reason = next((line for line in lines if "not in '" in line or "could not be converted" in line), lines[0])
    given = None
    if reason.startswith("Error merging override") and len(texts) > 1:  # Hydra's wrapper: the cause says why
        given = reason.split("=", 1)[1] if "=" in reason else None
        reason = texts[1].strip().splitlines()[0]
    # The key goes first, unless the reason names it already (bare, not quoted: "Missing mandatory value: a.b").
    named = bool(full_key) and re.search(rf"(?<![\w.']){re.escape(full_key)}(?![\w.'])", reason) is not None
    if "is not a ListConfig" in reason and full_key and given is not None:
        reason = f"expected a list, got {given} (write a list, e.g. {full_key}=[{given},{given}])"
        if full_key == "seeds":  # a study of one learner is the single run of that seed
            reason = f"expected a list, got {given} (write a list, e.g. seeds=[{given}], or seed={given} for one run)"
    message = f"{full_key}: {reason}" if full_key and not named else reason
    if "To append to your config use" in text:
        message += " (misspelt? a new key needs a leading '+')"
    if options:
        message += f" (choose one of {', '.join(options)})"
    return message.rstrip(".")


def compose(config_name: str = "config", overrides: Sequence[str] = (), conf: bool = True):
    """Hydra's compose of ``conf/<config_name>.yaml`` (package ``etsac.conf``) with command-line style
    ``overrides``, as the app of that config composes it; Hydra's own errors are raised as they are
    (``one_sentence`` turns them into one sentence). ``conf=False``: a config of Hydra's ConfigStore
    only, without conf/ on the search path (whose config groups, such as ``scenario``, would take
    over ``scenario=<name>``)."""
    from hydra import compose as hydra_compose
    from hydra import initialize, initialize_config_module

    context = initialize_config_module("etsac.conf", version_base="1.3") if conf else initialize(version_base="1.3")
    with context:
        return hydra_compose(config_name, overrides=list(overrides))


def yaml_defaults(path: str, section: str | None = None, dim: int = 2, partial: bool = False):
    """Class decorator (under ``@dataclass``): every annotated field's default is its value in
    ``conf/<path>`` (under the dotted key ``section``, when given), resolved for a ``dim``-D scenario
    (``by_dim``), so that the YAML file is the one place each value is written and ``Config()``
    in Python equals what Hydra composes. Enum fields take their member, float fields a float,
    list fields a fresh copy per instance.

    ``partial``: only the fields the file sets take their default from it (a field whose type is a
    dataclass is left to that class); the others keep the default written in the class.

    Raises ``TypeError`` at import when the file and the class differ: a key of the file without a
    field, a default written in the class as well as in the file, or (unless ``partial``) a field
    without a value in the file.
    """

    def decorate(cls: type) -> type:
        where = f"conf/{path}" + (f" ({section})" if section else "")
        node = OmegaConf.create(resources.files("etsac.conf").joinpath(path).read_text())
        chosen = OmegaConf.select(node, section) if section else node
        root = OmegaConf.create({"scenario": {"dim": dim}, "node": chosen})
        values = OmegaConf.to_container(root["node"], resolve=True)  # ${scenario.dim} is dim here
        names = list(cls.__dict__.get("__annotations__", {}))
        hints = typing.get_type_hints(cls)
        if partial:  # a nested dataclass's block belongs to that class
            values = {k: v for k, v in values.items() if not dataclasses.is_dataclass(hints.get(k))}
        written = [name for name in names if name in cls.__dict__ and name in values]
        missing = [] if partial else sorted(set(names) - set(values))
        if written or missing or set(values) - set(names):
            raise TypeError(
                f"{where} and {cls.__name__} must name the same fields, each value written in the file only "
                f"(missing in the file: {missing}; not fields: "
                f"{sorted(set(values) - set(names))}; written in the class too: {written})."
            )
        for name in (n for n in names if n in values):
            value, kind = values[name], hints[name]
            if isinstance(kind, type) and issubclass(kind, Enum):
                value = kind(value)
            elif kind is float:
                value = float(value)
            elif typing.get_origin(kind) is tuple:
                value = tuple(value)
            if isinstance(value, (list, dict)):
                setattr(cls, name, dataclasses.field(default_factory=functools.partial(copy.deepcopy, value)))
            else:
                setattr(cls, name, value)
        return cls

    return decorate
