"""Every code pointer of docs/algorithm.md, docs/environment.md and docs/howto-reward.md lands where it says.

A pointer is a backticked ``path/to/module.py:Symbol`` (or ``path.py: Symbol``, dotted for
methods, ``Class.method``); the test imports the module of the path and looks the symbol up. A
path without a symbol must name an existing file. Also: every Algorithm 1 line has a row, every
equation 1-47 is named in one of the two pages, and nothing points outside the repository.
"""

from __future__ import annotations

import importlib
import re
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]
PAGES = ("docs/algorithm.md", "docs/environment.md", "docs/howto-reward.md")
POINTER = re.compile(r"`((?:etsac|experiments|conf)/[\w/]+\.(?:py|yaml))(?::\s*([\w.]+(?:\s*,\s*[\w.]+)*))?`")


def pointers():
    for page in PAGES:
        for path, symbols in POINTER.findall((ROOT / page).read_text()):
            yield page, path, [s.strip() for s in symbols.split(",")] if symbols else []


def test_the_pages_have_pointers():
    assert sum(1 for _ in pointers()) > 60


@pytest.mark.parametrize("page, path, symbols", list(pointers()), ids=lambda v: v if isinstance(v, str) else None)
def test_pointer_lands(page, path, symbols):
    file = ROOT / path
    assert file.is_file(), f"{page}: {path} does not exist"
    if not symbols:
        return
    module = importlib.import_module(path[:-3].replace("/", ".").replace("etsac.conf", "etsac.conf"))
    for symbol in symbols:
        target = module
        for part in symbol.split("."):
            assert hasattr(target, part), f"{page}: {path} has no {symbol}"
            target = getattr(target, part)


def test_every_line_of_algorithm_1_has_a_row():
    text = (ROOT / "docs/algorithm.md").read_text()
    covered = set()
    for first, last in re.findall(r"^\| (\d+)(?:-(\d+))? \|", text, re.MULTILINE):
        covered.update(range(int(first), int(last or first) + 1))
    assert covered >= set(range(1, 38)), sorted(set(range(1, 38)) - covered)


def test_every_equation_has_a_home():
    text = " ".join((ROOT / page).read_text() for page in PAGES)
    named = set()
    for first, last in re.findall(r"Eq\. \((\d+)\)(?:-\((\d+)\))?", text):
        named.update(range(int(first), int(last or first) + 1))
    for group in re.findall(r"Eq\. \(([\d), (]+)\)", text):  # "Eq. (9), (10)" and "Eq. (16), (26)"
        named.update(int(n) for n in re.findall(r"\d+", group))
    assert named >= set(range(1, 48)), sorted(set(range(1, 48)) - named)


def test_no_pointer_outside_the_repository():
    for folder in ("etsac", "conf", "docs", "experiments"):
        for file in (ROOT / folder).rglob("*"):
            if file.suffix in (".py", ".md", ".yaml") and file.is_file() and not file.is_symlink():
                text = file.read_text()
                assert "SPEC" not in text and "../shared" not in text, file
