"""Whether a run fits in the memory of its device: inputs too large to be meant, refused up front.

What a run holds that grows with its inputs, in bytes:

- the replay buffers, exactly as ``etsac.agent.ReplayBuffer`` allocates them: per learner, B rows
  of s and s' (S float32 each; S grows with ``scenario.sensing.history``), a (A float32), r (float32)
  and the two done flags (bool);
- the simulator, about ``SIM_BYTES_PER_PAIR`` bytes per (vehicle, obstacle slot) pair: the peak of
  a reset (layout sampling and the first observation, float32), measured with ``num_envs`` of
  1,000 and 2,000 and 200 obstacle slots (247-279 bytes a pair).

Their sum is compared with the memory free on the device (``etsac.memory.available_memory`` on the
CPU, ``torch.cuda.mem_get_info`` on a GPU) before anything is built; a run that cannot fit is
refused with one sentence naming the settings and the bound.
"""

from __future__ import annotations

import torch

from etsac.memory import available_memory, gib
from etsac.training.config import TrainConfig

SIM_BYTES_PER_PAIR = 300  # bytes per (vehicle, obstacle slot) at a reset, rounded up from 279


def buffer_bytes(cfg: TrainConfig) -> int:
    """Bytes of every learner's replay buffer (the preallocated tensors of ``ReplayBuffer``)."""
    row = 4 * (2 * cfg.scenario.state_dim + cfg.scenario.action_dim + 1) + 2
    return len(cfg.seeds or [cfg.seed]) * cfg.agent.buffer_capacity * row


def simulator_bytes(cfg: TrainConfig) -> int:
    """Bytes the simulator of every learner's vehicles needs at a reset (about)."""
    vehicles = len(cfg.seeds or [cfg.seed]) * cfg.num_envs
    return vehicles * cfg.scenario.obstacle_slots * SIM_BYTES_PER_PAIR


def free_memory(device: str) -> int:
    """Bytes free on ``device`` ("cpu", "cuda", "cuda:<i>") now."""
    if device.startswith("cuda"):
        index = torch.device(device).index or 0
        return torch.cuda.mem_get_info(index)[0]
    return available_memory()


def memory_problem(cfg: TrainConfig) -> str | None:
    """One sentence when the run's buffers and simulator cannot fit in its device's free memory, else ``None``."""
    if cfg.device.startswith("cuda") and not torch.cuda.is_available():
        return None  # said elsewhere (no CUDA device)
    buffers, simulator, free = buffer_bytes(cfg), simulator_bytes(cfg), free_memory(cfg.device)
    if buffers + simulator <= free:
        return None
    learners = len(cfg.seeds or [cfg.seed])
    sensing = cfg.scenario.sensing  # the stacked state's length grows with the history and the traces
    memory = [f"scenario.sensing.history ({sensing.history}"] if sensing.history else []
    memory += [f"scenario.sensing.trace ({len(sensing.trace)} trace(s)"] if sensing.trace else []
    state = f", {'), '.join(memory)}: {cfg.scenario.state_dim:,} state entries)" if memory else ""
    return (
        f"the run needs about {gib(buffers + simulator)} on {cfg.device} ({gib(buffers)} for {learners} replay "
        f"buffer(s) of agent.buffer_capacity={cfg.agent.buffer_capacity:,}, {gib(simulator)} for num_envs="
        f"{cfg.num_envs:,} vehicle(s) x {cfg.scenario.obstacle_slots:,} obstacle slot(s)) but {gib(free)} is free; "
        f"lower agent.buffer_capacity{state}, num_envs or the number of obstacles."
    )
