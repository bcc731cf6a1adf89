"""gymnasium stays optional: with it hidden, the core and the evaluation tools import, and
etsac.integrations.gymnasium fails with an install hint."""

from __future__ import annotations

import subprocess
import sys
import textwrap

CHILD = textwrap.dedent(
    """
    import sys

    class HideGymnasium:
        def find_spec(self, name, path=None, target=None):
            if name.split(".")[0] in ("gymnasium", "stable_baselines3"):
                raise ImportError(f"{name} hidden by the test")
            return None

    sys.meta_path.insert(0, HideGymnasium())
    import etsac, etsac.evaluate, etsac.plot, etsac.policy, etsac.sim, etsac.agent  # noqa: F401
    try:
        import etsac.integrations.gymnasium  # noqa: F401
    except ImportError as err:
        print("adapter:", err)
    """
)


def test_core_imports_without_gymnasium():
    result = subprocess.run([sys.executable, "-c", CHILD], capture_output=True, text=True, timeout=120)
    assert result.returncode == 0, result.stderr[-2000:]
    assert "adapter: etsac.integrations.gymnasium needs gymnasium >= 1.0: pip install 'etsac[gym]'." in result.stdout
