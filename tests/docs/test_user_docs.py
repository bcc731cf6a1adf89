"""What a new user reads first: the install, the run folders' names, the presets, the reward's
settings, and the how-to for a reward term, against the code they describe."""

from __future__ import annotations

import dataclasses
import re
from enum import Enum
from pathlib import Path

import yaml

from etsac.sim.config.scenario import RewardConfig
from etsac.sim.task.reward import REWARD_TERMS

ROOT = Path(__file__).resolve().parents[2]
README = (ROOT / "README.md").read_text()
PAGES = [ROOT / "README.md", ROOT / "conf/hydra/help/etsac.yaml", *sorted((ROOT / "docs").glob("*.md"))]


def test_the_install_makes_a_virtual_environment_before_pip_and_advises_a_gpu():
    install = README.split("## Install", 1)[1].split("\n## ", 1)[0]
    commands = [line for line in install.splitlines() if line.startswith(("python -m venv", "pip install"))]
    assert commands[0] == "python -m venv .venv && . .venv/bin/activate"
    assert commands[1].startswith("pip install torch")
    for advice in ("device=cuda", "preset=fast", "num_envs=", "agent.batch_size="):
        assert advice in install, advice


def test_run_folders_are_named_as_hydra_names_them():
    run_dir = yaml.safe_load((ROOT / "conf/config.yaml").read_text())["hydra"]["run"]["dir"]
    assert "${now:%H-%M-%S-%f}" in run_dir  # the time carries microseconds
    for page in PAGES:
        text = page.read_text()
        for match in re.finditer(r"(?:outputs|multirun)/<date>/<time>(\S*)", text):
            assert match.group(1).startswith("-<microseconds>"), (page.name, match.group(0))
        for match in re.finditer(r"(?:outputs|multirun)/\d{4}-\d\d-\d\d/(\d\d-\d\d-\d\d(?:-\d{6})?)", text):
            assert len(match.group(1)) == 15, (page.name, match.group(0))  # HH-MM-SS-ffffff


def test_the_config_table_lists_every_preset():
    presets = sorted(p.stem for p in (ROOT / "conf/preset").glob("*.yaml"))
    row = next(line for line in (ROOT / "docs/configuration.md").read_text().splitlines() if "conf/preset/" in line)
    listed = re.search(r"conf/preset/\{([\w,]+)\}\.yaml", row).group(1).split(",")
    assert sorted(listed) == presets


def test_the_reward_section_documents_every_setting_and_term():
    section = (ROOT / "docs/environment.md").read_text().split("## Reward (Eq. (26)-(32))", 1)[1].split("\n## ", 1)[0]
    for field in dataclasses.fields(RewardConfig):
        default = field.default.value if isinstance(field.default, Enum) else f"{field.default:g}"
        assert f"`{field.name}` ({default}" in section.replace("−", "-").replace("+1", "1"), field.name
    for term in REWARD_TERMS:
        assert f"| {term} |" in section, term


def test_the_reward_how_to_is_linked_and_its_steps_name_what_exists():
    assert "(howto-reward.md)" in (ROOT / "docs/index.md").read_text()
    howto = (ROOT / "docs/howto-reward.md").read_text()
    for name in ("REWARD_TERMS", "reward_components", "RewardConfig", "EpisodeState", "TENSORS", "observe"):
        assert f"`{name}" in howto, name
    assert "def env_with_layouts" in (ROOT / "tests/sim/conftest.py").read_text()  # the test's helpers
    assert "def layout" in (ROOT / "tests/sim/conftest.py").read_text()
