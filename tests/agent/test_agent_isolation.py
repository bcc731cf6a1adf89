"""The learner knows nothing of AUVs: no module of etsac/agent imports the simulator."""

import pathlib
import subprocess
import sys

import etsac.agent

AGENT_DIR = pathlib.Path(etsac.agent.__file__).parent


def test_no_agent_source_mentions_the_simulator():
    sources = sorted(AGENT_DIR.glob("*.py"))
    assert len(sources) >= 5
    for path in sources:
        text = path.read_text()
        for needle in ("etsac.sim", "from etsac import sim", "from .. import sim", "from ..sim"):
            assert needle not in text, f"{path.name} mentions {needle!r}"


def test_importing_the_agent_loads_no_simulator_module():
    code = "import sys, etsac.agent; print(sorted(m for m in sys.modules if m.startswith('etsac.sim')))"
    result = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True)
    assert result.stdout.strip() == "[]"
