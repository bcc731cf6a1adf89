"""The replay buffers D of S independent learners (Algorithm 1, lines 4, 26, 28), stacked.

Learner k's buffer is a FIFO ring of capacity B of its own, exactly ``ReplayBuffer``'s: the S
rings are rows of one preallocated (S, B, ...) tensor per field. The learners of a study add the
same number of transitions at every step, so their rings share one position and one size. Sampling
draws learner k's b_s indices from learner k's own generator (``LearnerStreams``), as a single run
draws them from torch's global one, and gathers every learner's minibatch in one indexing call.

``learner_state_dict(k)`` / ``load_learner_states`` speak ``ReplayBuffer.state_dict()``'s format.
"""

from __future__ import annotations

from collections.abc import Sequence

import torch

from etsac.agent.replay_buffer import _FIELDS, ReplayBuffer, check_transitions, transition_shape
from etsac.agent.streams import LearnerStreams


class StackedReplayBuffer:
    """S rings of ``capacity`` transitions: state, next_state (S, B, state_dim); action (S, B, A);
    reward (S, B); terminated, truncated (S, B) bool. ``len`` and ``full`` are per learner (all equal)."""

    def __init__(
        self,
        num_learners: int,
        capacity: int,
        state_dim: int,
        action_dim: int,
        streams: LearnerStreams,
        device="cpu",
        dtype=torch.float32,
    ):
        if not isinstance(capacity, int) or capacity < 1:
            raise ValueError(f"StackedReplayBuffer capacity must be a positive integer, got {capacity!r}.")
        self.num_learners, self.capacity = num_learners, capacity
        self.state_dim, self.action_dim = state_dim, action_dim
        self.streams = streams
        self.device, self.dtype = torch.device(device), dtype
        self.storage = {
            name: torch.zeros(
                transition_shape(name, (num_learners * capacity,), state_dim, action_dim),
                device=self.device,
                dtype=torch.bool if name in ("terminated", "truncated") else dtype,
            )
            for name in _FIELDS
        }  # learner k's ring is rows k * B .. (k + 1) * B - 1
        self._offsets = (torch.arange(num_learners, device=self.device) * capacity)[:, None]  # (S, 1)
        self.position = 0
        self.size = 0

    def __len__(self) -> int:
        return self.size

    @property
    def full(self) -> bool:
        return self.size == self.capacity

    def add(
        self,
        state: torch.Tensor,
        action: torch.Tensor,
        reward: torch.Tensor,
        next_state: torch.Tensor,
        terminated: torch.Tensor,
        truncated: torch.Tensor,
    ) -> None:
        """Append M transitions to every learner's ring (Algorithm 1, line 26): state, next_state
        (S, M, state_dim); action (S, M, A); reward, terminated, truncated (S, M); as
        ``ReplayBuffer.add`` on each learner's own ring, with its checks (``check_transitions``)."""
        values = dict(
            state=state, action=action, reward=reward, next_state=next_state, terminated=terminated, truncated=truncated
        )
        count = check_transitions(
            "StackedReplayBuffer.add", values, (self.num_learners,), self.state_dim, self.action_dim
        )
        kept = min(count, self.capacity)
        start = (self.position + count - kept) % self.capacity
        rows = (start + torch.arange(kept, device=self.device)) % self.capacity  # ring slots, oldest first
        index = (self._offsets + rows).reshape(-1)  # (S * kept,)
        for name, value in values.items():
            value = value[:, count - kept :]
            self.storage[name][index] = value.reshape(-1, *value.shape[2:])
        self.position = (self.position + count) % self.capacity
        self.size = min(self.size + count, self.capacity)

    def sample(self, batch_size: int) -> dict[str, torch.Tensor]:
        """Every learner's b_s transitions, drawn uniformly with replacement from its own ring with
        its own generator (Algorithm 1, line 28): the fields of ``add``, each (S, b_s, ...)."""
        if self.size == 0:
            raise RuntimeError("StackedReplayBuffer.sample was called on an empty buffer; add transitions first.")
        index = (self.streams.randint(self.size, batch_size) + self._offsets).reshape(-1)  # (S * b_s,)
        return {
            name: tensor[index].view(self.num_learners, batch_size, *tensor.shape[1:])
            for name, tensor in self.storage.items()
        }

    def _ring(self, name: str, k: int) -> torch.Tensor:
        return self.storage[name][k * self.capacity : (k + 1) * self.capacity]

    def learner_state_dict(self, k: int) -> dict:
        """Learner k's ring as ``ReplayBuffer.state_dict()`` (the held rows, cloned)."""
        return {
            "capacity": self.capacity,
            "position": self.position,
            "size": self.size,
            **{name: self._ring(name, k)[: self.size].clone() for name in _FIELDS},
        }

    def load_learner_states(self, states: Sequence[dict]) -> None:
        """Restore every learner's ring from its ``ReplayBuffer.state_dict()``; they must agree in
        position and size (a study's learners add together)."""
        if len({(int(s["position"]), int(s["size"])) for s in states}) != 1:
            raise ValueError("the learners' saved buffers have different positions or sizes; they cannot be stacked.")
        for k, state in enumerate(states):
            single = ReplayBuffer(self.capacity, self.state_dim, self.action_dim, device=self.device, dtype=self.dtype)
            single.load_state_dict(state)  # its checks: capacity, shapes
            for name in _FIELDS:
                self._ring(name, k).copy_(single.storage[name])
        self.position, self.size = int(states[0]["position"]), int(states[0]["size"])
