"""Trained policies outside the training app: ``load_policy`` and TorchScript export.

``load_policy(run_dir_or_checkpoint)`` rebuilds the actor of a checkpoint (format
``etsac-checkpoint-v1``, written by ``etsac.train``) from the checkpoint alone: its
``config["agent"]`` (``SACConfig`` fields) and ``config["scenario"]`` (which fixes the state and
action sizes). No Hydra, no run directory layout beyond ``checkpoints/<latest|best>.pt``
(``etsac.run_directory``; a run directory stands for its ``latest.pt``, the final policy).

The returned ``Policy`` maps states to the deterministic action a = tanh(mu) in [-1, 1]:
a torch tensor (N, S) gives a tensor (N, A), a 1-D tensor or numpy array (S,) gives (A,) of the
same kind. ``export_torchscript`` writes a TorchScript file that needs only torch to run;
``export_onnx`` an ONNX file that needs only an ONNX runtime (``pip install 'etsac[onnx]'``).

Checkpoints are read by ``etsac.checkpoint.read_checkpoint`` (pickles,
``torch.load(weights_only=False)``): load only files you trust.
"""

from __future__ import annotations

import copy
import json
import warnings
from pathlib import Path

import numpy as np
import torch
from torch import nn

from etsac.atomic import atomic_write
from etsac.checkpoint import CheckpointError, read_checkpoint
from etsac.run_directory import DEFAULT_WHICH, checkpoint_of


class PolicyError(CheckpointError):
    """A run directory or checkpoint that cannot give a policy; the message says why.

    ``load_policy`` raises it, or its base class ``CheckpointError`` from the checkpoint reader
    (a missing, unreadable or foreign file): catch ``CheckpointError`` for both.
    """


def resolve_checkpoint(run_dir_or_checkpoint: str | Path, which: str = DEFAULT_WHICH) -> Path:
    """The checkpoint file of a run directory (``checkpoints/<which>.pt``, ``latest`` by default:
    the final policy) or the file itself (``etsac.run_directory.checkpoint_of``)."""
    path = Path(run_dir_or_checkpoint)
    try:
        file = checkpoint_of(path, which)
    except ValueError as err:
        raise PolicyError(str(err)) from None
    if path.is_dir():
        if not file.is_file():
            other = "latest" if which == "best" else "best"
            raise PolicyError(
                f"run directory '{path}' has no {file.relative_to(path)}; pass which={other} or checkpoint=<file>."
            )
        return file
    if path.is_file():
        return path
    raise PolicyError(f"'{path}' is neither a run directory nor a checkpoint file (it does not exist).")


def checkpoint_configs(checkpoint: dict):
    """(ScenarioConfig, SACConfig) of a checkpoint's ``config`` (enums stored by value are fine)."""
    from omegaconf import OmegaConf

    from etsac.agent.config import SACConfig
    from etsac.sim import scenario_config

    scenario = scenario_config(checkpoint["config"]["scenario"])
    try:
        merged = OmegaConf.merge(OmegaConf.structured(SACConfig), OmegaConf.create(checkpoint["config"]["agent"]))
        agent = OmegaConf.to_object(merged).validate()
    except Exception as err:
        raise PolicyError(f"checkpoint agent config is invalid: {str(err).splitlines()[0]}") from None
    return scenario, agent


class DeterministicActor(nn.Module):
    """state (N, S) -> tanh(mu(state)) (N, A): the deterministic policy as a plain module."""

    def __init__(self, actor: nn.Module):
        super().__init__()
        self.actor = actor

    def forward(self, state: torch.Tensor) -> torch.Tensor:
        mean, _ = self.actor(state)
        return torch.tanh(mean)


class Policy:
    """The deterministic policy of a checkpoint (see module docstring).

    Attributes:
        module: ``DeterministicActor`` in eval mode. scenario: the checkpoint's ``ScenarioConfig``.
        state_dim, action_dim: S and A. device: where it runs. checkpoint: the file path.
        counters: the checkpoint's counters (step, env_steps, updates, episodes).
    """

    def __init__(
        self, module: DeterministicActor, scenario, device, checkpoint: Path | None = None, counters: dict | None = None
    ):
        self.module = module.eval()
        self.scenario = scenario
        self.state_dim = scenario.state_dim
        self.action_dim = scenario.action_dim
        self.device = torch.device(device)
        self.dtype = next(module.parameters()).dtype
        self.checkpoint = checkpoint
        self.counters = dict(counters or {})

    @torch.no_grad()
    def __call__(self, state):
        is_numpy = isinstance(state, np.ndarray)
        x = torch.as_tensor(state)
        single = x.dim() == 1
        if x.shape[-1] != self.state_dim or x.dim() not in (1, 2):
            sensing = self.scenario.sensing
            k, traces = sensing.history, len(sensing.trace)
            of = f"its entries {', '.join(sensing.trace_of)}" if sensing.trace_of else "the observation"
            parts = [f"with sensing.history={k}: the observation, its {k} previous ones and actions"] if k else []
            parts += [f"with sensing.trace: {traces} trace(s) of {of} after them"] if traces else []
            stacked = f" ({'; '.join(parts)})" if parts else ""
            raise ValueError(
                f"state must have shape (N, {self.state_dim}) or ({self.state_dim},){stacked}, got {tuple(x.shape)}."
            )
        out_dtype = x.dtype if x.is_floating_point() else self.dtype
        action = self.module(x.to(self.device, self.dtype).reshape(-1, self.state_dim))
        if single:
            action = action[0]
        if is_numpy:
            return action.cpu().numpy().astype(state.dtype if state.dtype.kind == "f" else np.float32)
        return action.to(device=x.device, dtype=out_dtype)  # on the caller's device


def load_policy(run_dir_or_checkpoint: str | Path, device="cpu", which: str = DEFAULT_WHICH) -> Policy:
    """The deterministic policy of a run directory (its ``checkpoints/<which>.pt``) or a checkpoint.

    Args:
        run_dir_or_checkpoint: a run directory written by ``etsac.train`` or a checkpoint file.
        device: where the actor runs ("cpu", "cuda", ...). which: for a run directory, "latest"
            (the default: the final policy, the one ``etsac.evaluate`` and the published figures
            use) or "best" (the policy best.pt's selection chose).

    Raises ``PolicyError`` (or the reader's ``CheckpointError``, its base class) with one sentence
    when the path or the file cannot be used.
    """
    from etsac.agent import SAC

    path = resolve_checkpoint(run_dir_or_checkpoint, which)
    checkpoint = read_checkpoint(path, device, require=("agent", "config"))
    scenario, agent_cfg = checkpoint_configs(checkpoint)
    agent_state = checkpoint["agent"]
    dtype = agent_state["actor"][next(iter(agent_state["actor"]))].dtype if "actor" in agent_state else torch.float32
    agent = SAC(scenario.state_dim, scenario.action_dim, agent_cfg, device=device, dtype=dtype)
    try:
        agent.load_state_dict(agent_state)
    except (KeyError, RuntimeError, ValueError) as err:
        raise PolicyError(
            f"checkpoint '{path}' does not match its own agent config: {str(err).splitlines()[0]}"
        ) from None
    actor = agent.policy_actor.requires_grad_(False)  # the averaged actor with agent.actor_average
    return Policy(DeterministicActor(actor), scenario, device, path, checkpoint.get("counters"))


def policy_metadata(policy: Policy, format: str) -> dict:
    """What an exported file says of its policy: scenario name, dim, state and action sizes, state names."""
    from etsac.sim.sensing.state_names import scenario_state_names

    return {
        "format": format,
        "scenario": policy.scenario.name,
        "dim": policy.scenario.dim,
        "state_dim": policy.state_dim,
        "action_dim": policy.action_dim,
        "state_names": list(scenario_state_names(policy.scenario)),
        "checkpoint": str(policy.checkpoint) if policy.checkpoint else None,
        "counters": policy.counters,
    }


ONNX_PACKAGES = ("onnx", "onnxruntime", "onnxscript")
ONNX_INPUT, ONNX_OUTPUT = "state", "action"


def export_onnx(policy_or_path, out_path: str | Path, which: str = "latest", opset: int | None = None) -> Path:
    """Write the deterministic policy a = tanh(mu(state)) as an ONNX file (torch's default exporter).

    Args:
        policy_or_path: a ``Policy``, or a run directory / checkpoint for ``load_policy``
            (``which``: ``latest``, the final policy as the commands take it, or ``best``).
        out_path: the file to write (atomically). opset: the ONNX opset (default: the exporter's).

    The graph maps the float32 input ``state`` (N, S), N free, to the output ``action`` (N, A) in
    [-1, 1]. The model's metadata (``metadata_props``) holds ``etsac`` = the JSON of
    ``policy_metadata`` (scenario, dim, sizes, state names). Needs onnx, onnxruntime and onnxscript
    (``pip install 'etsac[onnx]'``); without them ``PolicyError`` says so before anything is done.
    """
    import importlib.util

    missing = [name for name in ONNX_PACKAGES if importlib.util.find_spec(name) is None]
    if missing:
        raise PolicyError(f"ONNX export needs {', '.join(missing)} (not installed): pip install 'etsac[onnx]'.")
    import logging

    import onnx

    policy = policy_or_path if isinstance(policy_or_path, Policy) else load_policy(policy_or_path, which=which)
    module = copy.deepcopy(policy.module).cpu().float().eval().requires_grad_(False)
    example = torch.zeros(2, policy.state_dim)
    quiet = logging.getLogger("torch.onnx")
    level = quiet.level
    quiet.setLevel(logging.ERROR)
    try:
        with warnings.catch_warnings():
            warnings.simplefilter("ignore")  # the exporter's notes (torchvision absent, deprecations)
            program = torch.onnx.export(
                module,
                (example,),
                dynamo=True,
                input_names=[ONNX_INPUT],
                output_names=[ONNX_OUTPUT],
                dynamic_shapes={"state": {0: torch.export.Dim("batch")}},
                opset_version=opset,
                verbose=False,
            )
    finally:
        quiet.setLevel(level)
    model = program.model_proto
    entry = model.metadata_props.add()
    entry.key, entry.value = "etsac", json.dumps(policy_metadata(policy, "etsac-onnx-v1"))
    return atomic_write(out_path, lambda temporary: onnx.save(model, temporary))


def export_torchscript(policy_or_path, out_path: str | Path, device="cpu") -> Path:
    """Write the deterministic policy as a TorchScript file that needs only torch to load.

    Args:
        policy_or_path: a ``Policy`` or a run directory / checkpoint for ``load_policy``.
        out_path: the file to write (atomically: temp file, fsync, rename).

    The module maps a float tensor (N, S) to actions (N, A) in [-1, 1]. The file carries
    ``metadata.json`` (scenario name, dim, state and action sizes, state names) as an extra file:
    ``torch.jit.load(path, _extra_files={"metadata.json": ""})``.
    """
    policy = policy_or_path if isinstance(policy_or_path, Policy) else load_policy(policy_or_path, device=device)
    module = copy.deepcopy(policy.module).cpu().eval().requires_grad_(False)  # a CPU file, whatever the device
    example = torch.zeros(2, policy.state_dim, dtype=policy.dtype)
    with warnings.catch_warnings():  # torch >= 2.9 flags TorchScript as deprecated; it still works
        warnings.simplefilter("ignore", DeprecationWarning)
        # Tracing records the MLP's operations; they do not depend on the batch size N.
        scripted = torch.jit.trace(module, example)
    metadata = policy_metadata(policy, "etsac-torchscript-v1")

    def write(temporary: str) -> None:
        with warnings.catch_warnings():
            warnings.simplefilter("ignore", DeprecationWarning)
            torch.jit.save(scripted, temporary, _extra_files={"metadata.json": json.dumps(metadata)})

    return atomic_write(out_path, write)
