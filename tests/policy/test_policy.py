"""load_policy on a checkpoint written in the contract's format, and TorchScript export checked
in a subprocess where etsac cannot be imported."""

from __future__ import annotations

import json
import subprocess
import sys
import textwrap

import numpy as np
import pytest
import torch

import etsac
from etsac.checkpoint import CheckpointError
from etsac.policy import PolicyError, export_torchscript, load_policy, resolve_checkpoint
from tests.run_files import write_checkpoint


def test_load_policy_gives_the_deterministic_actor(run_dir, tmp_path):
    agent = write_checkpoint(tmp_path / "alone.pt", "static3d", seed=4)
    policy = etsac.load_policy(tmp_path / "alone.pt")
    assert (policy.state_dim, policy.action_dim, policy.scenario.name) == (26, 3, "static3d")
    state = torch.randn(9, 26)
    expected = torch.tanh(agent.actor(state)[0]).detach()
    assert torch.allclose(policy(state), expected, atol=1e-6)
    assert torch.allclose(policy(state), agent.act(state, deterministic=True), atol=1e-6)
    assert policy.counters["step"] == 1000


def test_load_policy_accepts_numpy_and_one_state(run_dir):
    policy = load_policy(run_dir)  # checkpoints/latest.pt
    state = np.random.default_rng(0).standard_normal(17).astype(np.float32)
    action = policy(state)
    assert isinstance(action, np.ndarray) and action.shape == (2,) and action.dtype == np.float32
    assert np.allclose(action, policy(torch.from_numpy(state)[None])[0].numpy(), atol=1e-6)
    assert np.all(np.abs(action) <= 1)
    with pytest.raises(ValueError, match="shape"):
        policy(np.zeros(5))


def test_which_selects_best_or_latest(run_dir):
    best, latest = load_policy(run_dir, which="best"), load_policy(run_dir, which="latest")
    state = torch.randn(3, 17)
    assert not torch.allclose(best(state), latest(state))  # seeds 1 and 2 in conftest
    assert resolve_checkpoint(run_dir, "latest").name == "latest.pt"
    assert load_policy(run_dir).checkpoint == resolve_checkpoint(run_dir) == run_dir / "checkpoints" / "latest.pt"
    with pytest.raises(PolicyError, match="which must be 'best' or 'latest'"):
        load_policy(run_dir, which="last")


def test_load_policy_errors(tmp_path):
    with pytest.raises(PolicyError, match="does not exist"):
        load_policy(tmp_path / "missing")
    (tmp_path / "empty_run").mkdir()
    with pytest.raises(PolicyError, match="no checkpoints/latest.pt; pass which=best"):
        load_policy(tmp_path / "empty_run")
    with pytest.raises(PolicyError, match="no checkpoints/best.pt; pass which=latest"):
        load_policy(tmp_path / "empty_run", which="best")
    torch.save({"format": "something-else"}, tmp_path / "other.pt")
    with pytest.raises(CheckpointError, match="not an etsac-checkpoint-v1"):  # the one reader's error
        load_policy(tmp_path / "other.pt")
    (tmp_path / "junk.pt").write_bytes(b"not a checkpoint")
    with pytest.raises(CheckpointError, match="is a text file, not a checkpoint"):
        load_policy(tmp_path / "junk.pt")


# The subprocess hides etsac: -I drops PYTHONPATH and the cwd, and the editable-install finder
# (a meta path hook that `pip install -e .` puts into site-packages) is removed before any import.
CHILD = textwrap.dedent(
    """
    import json, sys
    sys.meta_path[:] = [f for f in sys.meta_path if "__editable__" not in getattr(f, "__module__", "")]
    sys.path[:] = [p for p in sys.path if not p.startswith(REPO)]
    try:
        import etsac
    except ImportError:
        pass
    else:
        raise SystemExit("etsac is importable in the child: the test would prove nothing")
    import torch
    extra = {"metadata.json": ""}
    module = torch.jit.load(sys.argv[1], _extra_files=extra)
    states = torch.tensor(json.loads(sys.argv[2]))
    print(json.dumps({"actions": module(states).tolist(), "metadata": json.loads(extra["metadata.json"])}))
    """
)


def test_torchscript_export_runs_without_etsac(run_dir, tmp_path):
    policy = load_policy(run_dir)
    out = export_torchscript(run_dir, tmp_path / "exported" / "policy.ts")
    states = torch.randn(6, 17)
    repo = str(__import__("pathlib").Path(etsac.__file__).resolve().parent.parent)
    code = CHILD.replace("REPO", repr(repo))
    result = subprocess.run(
        [sys.executable, "-I", "-c", code, str(out), json.dumps(states.tolist())],
        cwd=tmp_path,
        env={"PYTHONPATH": "", "PATH": "/usr/bin:/bin"},
        capture_output=True,
        text=True,
        timeout=120,
    )
    assert result.returncode == 0, result.stderr[-2000:]
    reply = json.loads(result.stdout.strip().splitlines()[-1])
    assert torch.allclose(torch.tensor(reply["actions"]), policy(states), atol=1e-6)
    assert reply["metadata"]["state_dim"] == 17 and reply["metadata"]["scenario"] == "static2d"
    assert reply["metadata"]["state_names"][7] == "E_d"


def test_import_etsac_stays_light():
    """`import etsac` must not pull in the learner, Hydra or matplotlib (load_policy is lazy)."""
    code = (
        "import sys, etsac; assert callable(etsac.load_policy); "
        "print(sorted(m for m in ('etsac.agent', 'hydra', 'matplotlib', 'etsac.policy') if m in sys.modules))"
    )
    result = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=120)
    assert result.returncode == 0, result.stderr[-2000:]
    assert result.stdout.strip() == "[]"
