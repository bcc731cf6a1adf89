"""The replay buffer D of Algorithm 1 (lines 4, 26, 28): fixed capacity B, preallocated on the device.

Transitions (s, a, r, s', terminated, truncated) are written in batches of any size M into a FIFO
ring: once B transitions are held, each new one replaces the oldest. ``sample`` draws b_s indices
uniformly with replacement (``torch.randint`` on the buffer's device, torch's global RNG), so
sampling never leaves the device and never synchronises with the host.
"""

from __future__ import annotations

import torch

_FIELDS = ("state", "action", "reward", "next_state", "terminated", "truncated")


def transition_shape(name: str, leading: tuple[int, ...], state_dim: int, action_dim: int) -> tuple[int, ...]:
    """The shape of field ``name`` for ``leading`` transitions: (*leading, state_dim) for state and
    next_state, (*leading, action_dim) for action, ``leading`` for reward and the flags."""
    trailing = {"state": (state_dim,), "next_state": (state_dim,), "action": (action_dim,)}
    return (*leading, *trailing.get(name, ()))


def check_transitions(
    where: str, values: dict[str, torch.Tensor], learners: tuple[int, ...], state_dim: int, action_dim: int
) -> int:
    """M, the number of transitions in ``values`` (the fields of ``ReplayBuffer.add``), each of
    shape ``transition_shape(name, (*learners, M))``: ``learners`` is () for one buffer, (S,) for S.

    Raises ``ValueError``, one sentence beginning with ``where``, for an empty batch or a field of
    another shape."""
    state = values["state"]
    count = state.shape[len(learners)] if state.dim() > len(learners) else 0
    if count < 1:
        raise ValueError(f"{where} needs a batch of at least one transition, got state of shape {tuple(state.shape)}.")
    for name, value in values.items():
        expected = transition_shape(name, (*learners, count), state_dim, action_dim)
        if tuple(value.shape) != expected:
            raise ValueError(f"{where}: {name} has shape {tuple(value.shape)}, expected {expected}.")
    return count


class ReplayBuffer:
    """FIFO ring of ``capacity`` transitions, stored as preallocated tensors on ``device``.

    Storage: state, next_state (B, S); action (B, A); reward (B,) in ``dtype``; terminated,
    truncated (B,) bool. ``len(buffer)`` is the number held (saturates at B); ``full`` is
    ``len(buffer) == capacity`` (Algorithm 1, line 27: |D| == B).
    """

    def __init__(self, capacity: int, state_dim: int, action_dim: int, device="cpu", dtype=torch.float32):
        if not isinstance(capacity, int) or capacity < 1:
            raise ValueError(f"ReplayBuffer capacity must be a positive integer, got {capacity!r}.")
        self.capacity = capacity
        self.state_dim = state_dim
        self.action_dim = action_dim
        self.device = torch.device(device)
        self.dtype = dtype
        self.storage = {
            "state": torch.zeros(capacity, state_dim, device=self.device, dtype=dtype),
            "action": torch.zeros(capacity, action_dim, device=self.device, dtype=dtype),
            "reward": torch.zeros(capacity, device=self.device, dtype=dtype),
            "next_state": torch.zeros(capacity, state_dim, device=self.device, dtype=dtype),
            "terminated": torch.zeros(capacity, device=self.device, dtype=torch.bool),
            "truncated": torch.zeros(capacity, device=self.device, dtype=torch.bool),
        }
        self.position = 0  # where the next transition goes
        self.size = 0

    def __len__(self) -> int:
        return self.size

    @property
    def full(self) -> bool:
        return self.size == self.capacity

    def _expected_shape(self, name: str, count: int) -> tuple[int, ...]:
        return transition_shape(name, (count,), self.state_dim, self.action_dim)

    def add(
        self,
        state: torch.Tensor,
        action: torch.Tensor,
        reward: torch.Tensor,
        next_state: torch.Tensor,
        terminated: torch.Tensor,
        truncated: torch.Tensor,
    ) -> None:
        """Append M transitions (Algorithm 1, line 26): state, next_state (M, S); action (M, A);
        reward, terminated, truncated (M,). M may exceed the free space or even the capacity: the
        result is as if the M transitions were added one by one (only the newest B are kept)."""
        values = dict(
            state=state, action=action, reward=reward, next_state=next_state, terminated=terminated, truncated=truncated
        )
        count = check_transitions("ReplayBuffer.add", values, (), self.state_dim, self.action_dim)
        kept = min(count, self.capacity)  # only the newest B of a larger batch survive
        start = (self.position + count - kept) % self.capacity
        first = min(kept, self.capacity - start)  # how many fit before the end of the ring
        for name, value in values.items():
            value = value[count - kept :]
            target = self.storage[name]
            target[start : start + first] = value[:first]
            if kept > first:
                target[: kept - first] = value[first:]  # wrap around to the front
        self.position = (self.position + count) % self.capacity
        self.size = min(self.size + count, self.capacity)

    def sample(self, batch_size: int) -> dict[str, torch.Tensor]:
        """b_s transitions drawn uniformly with replacement (Algorithm 1, line 28): a dict with the
        keys state, action, reward, next_state, terminated, truncated, shaped as in ``add``."""
        if self.size == 0:
            raise RuntimeError("ReplayBuffer.sample was called on an empty buffer; add transitions first.")
        index = torch.randint(0, self.size, (batch_size,), device=self.device)
        return {name: tensor[index] for name, tensor in self.storage.items()}

    def state_dict(self) -> dict:
        """Contents, position and size; the held rows only (clones), so it can be saved as is."""
        return {
            "capacity": self.capacity,
            "position": self.position,
            "size": self.size,
            **{name: tensor[: self.size].clone() for name, tensor in self.storage.items()},
        }

    def load_state_dict(self, state: dict) -> None:
        """Restore a ``state_dict``; the capacity and sizes must match this buffer's."""
        if state["capacity"] != self.capacity:
            raise ValueError(
                f"ReplayBuffer.load_state_dict: the saved buffer has capacity {state['capacity']}, "
                f"this one {self.capacity}; create the buffer with the saved capacity."
            )
        size = int(state["size"])
        for name in _FIELDS:
            if tuple(state[name].shape) != self._expected_shape(name, size):
                raise ValueError(
                    f"ReplayBuffer.load_state_dict: saved {name} has shape {tuple(state[name].shape)}, "
                    f"expected {self._expected_shape(name, size)} (state_dim {self.state_dim}, "
                    f"action_dim {self.action_dim})."
                )
        for name in _FIELDS:
            self.storage[name].zero_()
            self.storage[name][:size] = state[name].to(self.device)
        self.position = int(state["position"])
        self.size = size
