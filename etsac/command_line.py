"""The command lines of ``python -m etsac.evaluate`` and ``python -m etsac.plot``: key=value, composed by Hydra.

``etsac.train`` is a Hydra app; these two commands compose their configs with Hydra's compose API
too (``etsac.configuration.compose``), each a structured config of its own in Hydra's ConfigStore
(``cli/evaluate``, ``cli/plot_<figure>``) built from the command's ``Option`` list: each key's type,
default and help. Hydra checks the types (``episodes=lots`` is refused) and fills in the defaults.
What Hydra's override syntax lacks is done here first:
``--key value`` (and a bare ``--flag`` for a boolean), bare arguments (the run directories of
``etsac.plot curves``), a key given twice, an unknown key, and the overrides of another config:
keys with a registered prefix (``scenario.max_steps=100``, ``apf.repulsion=2``) are collected as
nested overrides whose values are read as YAML scalars (for ``scenario_config`` and the APF gains);
keys with a *verbatim* prefix (``grid.scenario.sensing.rho_max=3,5,7``) are collected as flat
dotted keys with their text as given, for the caller to read. Every mistake raises ``UsageError``
with one sentence; ``run_cli`` prints it as ``error: ...`` and exits with status 2.
"""

from __future__ import annotations

import dataclasses
import re
import sys
from collections.abc import Callable, Sequence
from dataclasses import dataclass
from typing import Any, Optional

import yaml
from hydra.core.config_store import ConfigStore
from omegaconf import OmegaConf

from etsac.configuration import compose, one_sentence

INTERRUPTED = "interrupted (Ctrl-C): stopped; the files written before are complete, nothing else was written."


class UsageError(ValueError):
    """A command line that cannot be run; the message says what to change."""


@dataclass
class Option:
    name: str
    kind: type  # str, int, float or bool
    default: Any
    help: str


def yaml_scalar(text: str) -> Any:
    """``text`` read as YAML (``3`` -> 3, ``[1, 2]`` -> [1, 2]); text that is not valid YAML stays text."""
    try:
        return yaml.safe_load(text)
    except yaml.YAMLError:
        return text


def _nest(target: dict, dotted: str, value: Any) -> None:
    *parents, leaf = dotted.split(".")
    for part in parents:
        target = target.setdefault(part, {})
    target[leaf] = value


def _store(config: str, options: Sequence[Option]) -> None:
    """Store ``cli/<config>`` in Hydra's ConfigStore: a dataclass of ``options`` (types and defaults)."""
    fields = [(o.name, Optional[o.kind], dataclasses.field(default=o.default)) for o in options]  # noqa: UP045
    node = dataclasses.make_dataclass(config, fields)
    ConfigStore.instance().store(group="cli", name=config, node=node, package="_global_")


def _quoted(text: str) -> str:
    """``text`` as a quoted value of Hydra's override grammar (commas, spaces and quotes kept as given)."""
    text = re.sub(r"(\\*)'", lambda m: m.group(1) * 2 + "\\'", text)  # backslashes before a quote are escapes
    text = re.sub(r"(\\+)$", lambda m: m.group(1) * 2, text)  # and so are those before the closing quote
    return "'" + text.replace("${", "\\${") + "'"  # no interpolation of the user's text


_KIND_WORDS = {
    "could not be converted to Integer": "an integer",
    "could not be converted to Float": "a number",
    "is not a valid bool": "true or false",
}


def compose_options(config: str, options: Sequence[Option], texts: dict[str, str]) -> dict:
    """Compose ``cli/<config>`` with ``key=text`` overrides (each text as given); the values, typed."""
    _store(config, options)
    try:
        cfg = compose(f"cli/{config}", [f"{key}={_quoted(text)}" for key, text in texts.items()], conf=False)
        return OmegaConf.to_container(cfg, resolve=True)
    except Exception as err:  # Hydra's composition errors, OmegaConf's type checks
        message = one_sentence(err)
        key = message.split(":", 1)[0]
        for needle, kind in _KIND_WORDS.items():
            if needle in message and key in texts:
                raise UsageError(f"{key} must be {kind}, got '{texts[key]}'.") from None
        raise UsageError(f"{message}.") from None


def parse(
    argv: Sequence[str],
    config: str,
    options: Sequence[Option],
    prefixes: Sequence[str] = (),
    positional: str | None = None,
    verbatim: Sequence[str] = (),
):
    """Parse ``argv`` into (values, given, nested), the values composed by Hydra (``cli/<config>``).

    Args:
        argv: the arguments (without the program name).
        config: the name of the command's config (``cli/<config>`` in Hydra's ConfigStore).
        options: the accepted keys with their types, defaults and help.
        prefixes: prefixes of nested overrides (``"scenario"`` accepts ``scenario.a.b=v``).
        positional: the name under which bare arguments (no ``=``) are collected as a list, or
            ``None`` to reject them.
        verbatim: prefixes whose keys are kept flat and whose values are kept as text
            (``"grid"`` turns ``grid.scenario.a.b=1,2`` into ``{"scenario.a.b": "1,2"}``), in
            the order given; a key given twice is an error.

    Returns:
        ``values`` (every option, defaults filled in), ``given`` (names set on the command line)
        and ``nested`` (prefix -> nested dict of overrides; verbatim prefix -> flat dict of text).
    """
    by_name = {o.name: o for o in options}
    texts: dict[str, str] = {}
    nested: dict[str, dict] = {p: {} for p in (*prefixes, *verbatim)}
    bare: list[str] = []
    args = list(argv)
    i = 0
    while i < len(args):
        arg = args[i]
        i += 1
        if arg.startswith("--"):
            key, has_value, text = arg[2:].partition("=")
            if not has_value:
                option = by_name.get(key.replace("-", "_"))
                if option is not None and option.kind is bool:
                    text = "true"
                elif i < len(args):
                    text = args[i]
                    i += 1
                else:
                    raise UsageError(f"--{key} needs a value.")
            key = key.replace("-", "_")
        elif "=" in arg:
            key, _, text = arg.partition("=")
        elif positional is not None:
            bare.append(arg)
            continue
        else:
            raise UsageError(f"unexpected argument '{arg}'; arguments are key=value pairs (see --help).")
        head = key.split(".")[0]
        if "." in key and head in verbatim:
            rest = key[len(head) + 1 :]
            if rest in nested[head]:
                raise UsageError(f"{key} is given twice.")
            nested[head][rest] = text
            continue
        if "." in key and head in nested:
            _nest(nested[head], key[len(head) + 1 :], yaml_scalar(text))
            continue
        if key not in by_name:
            known = ", ".join(sorted(by_name) + [f"{p}.<field>" for p in (*prefixes, *verbatim)])
            raise UsageError(f"unknown argument '{key}'; known: {known}.")
        if key in texts:
            raise UsageError(f"{key} is given twice.")
        texts[key] = text
    values = compose_options(config, options, texts)
    if positional is not None:
        values[positional] = bare
    return values, set(texts), nested


def usage(program: str, summary: str, options: Sequence[Option], prefixes: Sequence[str] = ()) -> str:
    lines = [f"usage: python -m {program} key=value ...", "", summary, "", "arguments:"]
    for o in options:
        default = "" if o.default is None else f" (default: {o.default})"
        lines.append(f"  {o.name}=<{o.kind.__name__}>  {o.help}{default}")
    for p in prefixes:
        lines.append(f"  {p}.<field>=<value>  override a field of {p} (nested with dots)")
    return "\n".join(lines)


def run_cli(main: Callable[[list[str]], int], argv: Sequence[str] | None = None) -> int:
    """Call ``main(argv)``; print a one-line ``error: ...`` and return 2 for the known user errors.

    Ctrl-C (``KeyboardInterrupt``) prints ``INTERRUPTED`` and returns 130, the shell's status for SIGINT.
    The known user errors are all ``ValueError``: ``UsageError``, the checkpoint reader's ``CheckpointError`` (and
    ``load_policy``'s ``PolicyError``), the layout reader's ``LayoutError``, the configs' checks.
    """
    try:
        return main(list(sys.argv[1:] if argv is None else argv))
    except ValueError as err:
        message = " ".join(str(err).split())  # one line
        print(f"error: {message}", file=sys.stderr)
        return 2
    except KeyboardInterrupt:  # Ctrl-C: every file etsac writes is atomic, so what exists is whole
        print(INTERRUPTED, file=sys.stderr)
        return 130
