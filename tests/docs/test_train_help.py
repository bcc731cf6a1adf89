"""`python -m etsac.train --help` prints conf/hydra/help/etsac.yaml: short, with the groups and examples.

The command runs in a subprocess with this checkout's ``conf/`` as ``etsac.conf`` (an editable install
of another checkout would otherwise supply its own), exactly as ``python -m etsac.train`` runs it.
"""

from __future__ import annotations

import os
import subprocess
import sys
from pathlib import Path

import pytest

REPO = Path(__file__).resolve().parents[2]

# Runs etsac.train as __main__ with etsac and etsac.conf taken from this checkout.
RUN_HELP = """
import importlib.util, runpy, sys
from pathlib import Path
repo = Path(sys.argv[1])
sys.argv = ["etsac.train", "--help"]
sys.path.insert(0, str(repo))
import etsac
spec = importlib.util.spec_from_file_location(
    "etsac.conf", repo / "conf" / "__init__.py", submodule_search_locations=[str(repo / "conf")]
)
conf = importlib.util.module_from_spec(spec)
sys.modules["etsac.conf"] = conf
spec.loader.exec_module(conf)
etsac.conf = conf
runpy.run_module("etsac.train", run_name="__main__", alter_sys=True)
"""


@pytest.fixture(scope="module")
def help_text() -> str:
    env = dict(os.environ, PYTHONPATH=str(REPO))
    done = subprocess.run(
        [sys.executable, "-c", RUN_HELP, str(REPO)],
        capture_output=True,
        text=True,
        timeout=120,
        cwd=REPO,
        env=env,
    )
    assert done.returncode == 0, done.stdout + done.stderr
    return done.stdout


def test_help_is_at_most_80_lines(help_text):
    lines = help_text.rstrip("\n").splitlines()
    assert 10 <= len(lines) <= 80, len(lines)


def test_help_says_what_the_app_does_and_where_the_docs_are(help_text):
    assert "soft actor-critic" in help_text
    assert "docs/configuration.md" in help_text and "README.md" in help_text


def test_help_lists_every_config_group_and_its_choices(help_text):
    groups = sorted(p.name for p in (REPO / "conf").iterdir() if p.is_dir() and p.name not in ("hydra", "__pycache__"))
    assert {"scenario", "preset", "task", "agent", "disturbance"} <= set(groups)
    for group in groups:
        choices = sorted(p.stem for p in (REPO / "conf" / group).glob("*.yaml"))
        line = next((ln for ln in help_text.splitlines() if ln.startswith(f"{group}: ")), None)
        assert line is not None, f"group {group} missing from --help"
        assert line == f"{group}: {', '.join(choices)}", line


@pytest.mark.parametrize(
    "example",
    [
        "python -m etsac.train scenario=dynamic2d",
        "preset=fast",
        "preset=safe",
        'seeds=[0,1,2]"',
        "python -m etsac.train -m ",
        "resume=",
    ],
)
def test_help_shows_the_examples(help_text, example):
    assert example in help_text


def test_the_installed_command_prints_the_same(help_text):
    """Where this checkout is the one installed (CI), the plain command prints exactly this text."""
    env = dict(os.environ, PYTHONPATH=str(REPO))
    where = subprocess.run(
        [sys.executable, "-c", "import etsac.conf; print(etsac.conf.__file__)"],
        capture_output=True,
        text=True,
        cwd=REPO,
        env=env,
    )
    if Path(where.stdout.strip()).resolve().parent != (REPO / "conf").resolve():
        pytest.skip("etsac.conf is another checkout's conf/ (an editable install elsewhere)")
    done = subprocess.run(
        [sys.executable, "-m", "etsac.train", "--help"], capture_output=True, text=True, timeout=120, cwd=REPO, env=env
    )
    assert done.returncode == 0, done.stdout + done.stderr
    assert done.stdout == help_text
