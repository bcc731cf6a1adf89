"""A small Hydra-like command-line parser: ``key=value`` pairs (``--key value`` also works).

Used by ``python -m etsac.evaluate`` and ``python -m etsac.plot`` (not by ``etsac.train``, which is Hydra's).
Values are parsed by type;
keys with a registered prefix (``scenario.max_steps=100``, ``apf.repulsion=2``) are collected as
nested overrides whose values are read as YAML scalars; keys with a *verbatim* prefix
(``grid.scenario.sensing.rho_max=3,5,7``) are collected as flat dotted keys with their text as
given, for the caller to read. Every mistake raises ``UsageError`` with one sentence; ``run_cli``
prints it as ``error: ...`` and exits with status 2.
"""

from __future__ import annotations

import sys
from collections.abc import Callable, Sequence
from dataclasses import dataclass
from typing import Any

import yaml


class UsageError(ValueError):
    """A command line that cannot be run; the message says what to change."""


@dataclass
class Option:
    name: str
    kind: type  # str, int, float or bool
    default: Any
    help: str


def _convert(option: Option, text: str) -> Any:
    if option.kind is bool:
        lowered = text.lower()
        if lowered in ("true", "1", "yes", "on"):
            return True
        if lowered in ("false", "0", "no", "off"):
            return False
        raise UsageError(f"{option.name} must be true or false, got '{text}'.")
    try:
        return option.kind(text)
    except ValueError:
        raise UsageError(
            f"{option.name} must be {'an integer' if option.kind is int else 'a number'}, got '{text}'."
        ) from None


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


def parse(
    argv: Sequence[str],
    options: Sequence[Option],
    prefixes: Sequence[str] = (),
    positional: str | None = None,
    verbatim: Sequence[str] = (),
):
    """Parse ``argv`` into (values, given, nested).

    Args:
        argv: the arguments (without the program name).
        options: the accepted keys with their types and defaults.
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
    values = {o.name: o.default for o in options}
    given: set[str] = set()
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
        if key in given:
            raise UsageError(f"{key} is given twice.")
        values[key] = _convert(by_name[key], text)
        given.add(key)
    if positional is not None:
        values[positional] = bare
    return values, given, nested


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

    They are all ``ValueError``: ``UsageError``, the checkpoint reader's ``CheckpointError`` (and
    ``load_policy``'s ``PolicyError``), the layout reader's ``LayoutError``, the configs' checks.
    """
    try:
        return main(list(sys.argv[1:] if argv is None else argv))
    except ValueError as err:
        message = " ".join(str(err).split())  # one line
        print(f"error: {message}", file=sys.stderr)
        return 2
