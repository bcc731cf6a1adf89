"""Every figure in README's results table is one of docs/results.md: the README copies, results.md holds.

A figure is a percentage in a cell of the table under README's "## Results" heading (the seed counts
are not checked). It matches when results.md has it as a whole number, not as part of a longer one
(86.3% is not found in 186.3%).
"""

from __future__ import annotations

import re
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]
FIGURE = re.compile(r"\d+(?:\.\d+)?%")


def results_table(readme: str) -> list[list[str]]:
    section = readme.split("\n## Results", 1)[1].split("\n## ", 1)[0]
    rows = [line for line in section.splitlines() if line.startswith("|")]
    cells = [[c.strip() for c in row.strip("|").split("|")] for row in rows]
    return [r for r in cells[2:] if r]  # without the header and the |---| line


def missing_from(figures: list[str], results: str) -> list[str]:
    return [f for f in figures if not re.search(rf"(?<![\d.]){re.escape(f)}", results)]


def readme_figures() -> list[str]:
    rows = results_table((ROOT / "README.md").read_text())
    return [f for row in rows for cell in row[2:] for f in FIGURE.findall(cell)]


def test_the_table_is_short_and_links_to_results():
    readme = (ROOT / "README.md").read_text()
    rows = results_table(readme)
    assert 1 <= len(rows) <= 8, len(rows)
    section = readme.split("\n## Results", 1)[1].split("\n## ", 1)[0]
    assert "docs/results.md" in section


def test_every_figure_of_the_table_is_in_results_md():
    figures = readme_figures()
    assert len(figures) >= 8, figures
    missing = missing_from(figures, (ROOT / "docs/results.md").read_text())
    assert not missing, f"README's results table has figures that docs/results.md does not: {missing}"


def test_the_check_finds_a_figure_that_differs():
    results = "| success | **86.3%** [75.9, 92.2] | 186.4% |"
    assert missing_from(["86.3%", "75.9%"], results) == ["75.9%"]  # a bare number is not a percentage
    assert missing_from(["86.4%"], results) == ["86.4%"]
    assert missing_from(["6.3%"], results) == ["6.3%"]
