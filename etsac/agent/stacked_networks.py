"""The networks of S independent SAC learners, stacked along a leading learner dimension.

``StackedActor`` holds S copies of ``SquashedGaussianActor`` (one per learner, each with its own
weights): layer i's weights are one (S, in_i, out_i) tensor and its biases (S, 1, out_i), so the S
actors run as one ``torch.baddbmm`` per layer on states (S, N, state_dim). ``StackedTwinCritic``
does the same for S ``TwinCritic`` pairs: layer i is (2S, in_i, out_i), row 2k + j holding
learner k's Q_theta(j+1), the layout ``FusedTwinCritic`` uses for its two critics. The maths of
each learner is that of its own networks (``tests/agent/test_stacked_sac.py``).

Both are built from the learners' own freshly initialised modules, and give each learner's weights
back in that module's ``state_dict`` layout (``learner_tensors``), so a study's learners write the
checkpoints a single run writes.
"""

from __future__ import annotations

from collections.abc import Callable, Sequence

import torch
from torch import nn

from etsac.agent.networks import (
    FusedTwinCritic,
    SquashedGaussianActor,
    TwinCritic,
    _activation_function,
    squashed_log_prob,
)


def _linears(module: nn.Module) -> list[nn.Linear]:
    return [m for m in module.modules() if isinstance(m, nn.Linear)]


# A parameter of one learner's module, found in a stacked tensor: (stacked index, get, set), with
# get(stacked, k) -> the learner's tensor and set(stacked, k, value) writing it back.
Slot = tuple[int, Callable[[torch.Tensor, int], torch.Tensor], Callable[[torch.Tensor, int, torch.Tensor], None]]


def _transposed(row: Callable[[int], int]) -> tuple[Callable, Callable]:
    """Get/set of an nn.Linear weight (out, in) kept as row ``row(k)`` of a stacked (R, in, out)."""

    def get(stacked: torch.Tensor, k: int) -> torch.Tensor:
        return stacked[row(k)].T.contiguous()

    def put(stacked: torch.Tensor, k: int, value: torch.Tensor) -> None:
        stacked[row(k)].copy_(value.T)

    return get, put


def _bias(row: Callable[[int], int]) -> tuple[Callable, Callable]:
    """Get/set of an nn.Linear bias (out,) kept as row ``row(k)`` of a stacked (R, 1, out)."""

    def get(stacked: torch.Tensor, k: int) -> torch.Tensor:
        return stacked[row(k), 0].clone()

    def put(stacked: torch.Tensor, k: int, value: torch.Tensor) -> None:
        stacked[row(k), 0].copy_(value)

    return get, put


def _pair(stacked: torch.Tensor, k: int) -> torch.Tensor:
    return stacked[2 * k : 2 * k + 2].clone()


def _put_pair(stacked: torch.Tensor, k: int, value: torch.Tensor) -> None:
    stacked[2 * k : 2 * k + 2].copy_(value)


class StackedActor(nn.Module):
    """S squashed-Gaussian policies: states (S, N, state_dim) -> mean, log_std (S, N, A) each.

    ``weights[i]`` is (S, in_i, out_i), ``biases[i]`` (S, 1, out_i); learner k's layer i is row k.
    """

    def __init__(self, actors: Sequence[SquashedGaussianActor], activation):
        super().__init__()
        first = actors[0]
        self.action_dim = first.action_dim
        self.log_std_min, self.log_std_max = first.log_std_min, first.log_std_max
        self.activation = _activation_function(activation)
        self.single_keys = list(first.state_dict())
        per_learner = [_linears(actor) for actor in actors]
        self.weights = nn.ParameterList(
            nn.Parameter(torch.stack([layers[i].weight.detach().T for layers in per_learner]).contiguous())
            for i in range(len(per_learner[0]))
        )
        self.biases = nn.ParameterList(
            nn.Parameter(torch.stack([layers[i].bias.detach()[None] for layers in per_learner]).contiguous())
            for i in range(len(per_learner[0]))
        )
        self._layers = list(zip(self.weights, self.biases))

    @property
    def num_learners(self) -> int:
        return self.weights[0].shape[0]

    def forward(self, state: torch.Tensor) -> tuple[torch.Tensor, torch.Tensor]:
        """state (S, N, state_dim) -> (mean (S, N, A), log_std (S, N, A)), each learner its own net."""
        hidden, last = state, len(self._layers) - 1
        for layer, (weight, bias) in enumerate(self._layers):
            hidden = torch.baddbmm(bias, hidden, weight)
            if layer < last:
                hidden = self.activation(hidden)
        mean, log_std = hidden.chunk(2, dim=-1)
        return mean, log_std.clamp(self.log_std_min, self.log_std_max)

    def sample(self, state: torch.Tensor, noise: torch.Tensor | None) -> tuple[torch.Tensor, torch.Tensor]:
        """Reparameterised actions (S, N, A) a = tanh(mu + sigma chi) with the given chi (S, N, A)
        (Eq. (41)), and their log-probabilities (S, N). Raises ``ValueError`` without ``noise``."""
        if noise is None:
            raise ValueError(
                "StackedActor.sample needs the noise chi (S, N, A): each learner draws its own "
                "(StackedSAC.act, StackedSAC.update_noise for an update's batch)."
            )
        mean, log_std = self(state)
        pre_tanh = torch.addcmul(mean, log_std.exp(), noise)  # u = mu + sigma * chi, Eq. (41)
        return torch.tanh(pre_tanh), squashed_log_prob(pre_tanh, noise, log_std)

    def deterministic(self, state: torch.Tensor) -> torch.Tensor:
        """tanh(mu), (S, N, A)."""
        return torch.tanh(self(state)[0])

    def slots(self) -> list[Slot]:
        """Where each parameter of one learner's ``SquashedGaussianActor`` sits, in its
        ``parameters()`` order (net.0.weight, net.0.bias, net.2.weight, ...)."""
        out: list[Slot] = []
        for i in range(len(self.weights)):
            out.append((2 * i, *_transposed(lambda k: k)))
            out.append((2 * i + 1, *_bias(lambda k: k)))
        return out

    def stacked_parameters(self) -> list[nn.Parameter]:
        """The stacked tensors in the order ``slots`` indexes them: weight 0, bias 0, weight 1, ..."""
        return [p for pair in zip(self.weights, self.biases) for p in pair]


class StackedTwinCritic(nn.Module):
    """S pairs of Q critics: (state (S, N, state_dim), action (S, N, A)) -> (q1, q2), each (S, N).

    ``weights[i]`` is (2S, in_i, out_i) and ``biases[i]`` (2S, 1, out_i); row 2k + j is learner
    k's Q_theta(j+1).
    """

    def __init__(self, critics: Sequence[TwinCritic | FusedTwinCritic], activation):
        super().__init__()
        self.activation = _activation_function(activation)
        self.fused_layout = isinstance(critics[0], FusedTwinCritic)
        self.single_keys = list(critics[0].state_dict())
        pairs = [_critic_pairs(critic) for critic in critics]  # per learner: [(weight (2, in, out), bias (2, 1, out))]
        self.weights = nn.ParameterList(
            nn.Parameter(torch.cat([p[i][0] for p in pairs]).contiguous()) for i in range(len(pairs[0]))
        )
        self.biases = nn.ParameterList(
            nn.Parameter(torch.cat([p[i][1] for p in pairs]).contiguous()) for i in range(len(pairs[0]))
        )
        self._layers = list(zip(self.weights, self.biases))

    def forward(self, state: torch.Tensor, action: torch.Tensor) -> tuple[torch.Tensor, torch.Tensor]:
        learners, n = state.shape[0], state.shape[1]
        state_action = torch.cat([state, action], dim=-1)  # (S, N, in)
        hidden = state_action.unsqueeze(1).expand(learners, 2, n, state_action.shape[-1])
        hidden = hidden.reshape(2 * learners, n, state_action.shape[-1])  # row 2k + j: learner k, critic j
        last = len(self._layers) - 1
        for layer, (weight, bias) in enumerate(self._layers):
            hidden = torch.baddbmm(bias, hidden, weight)  # (2S, N, out)
            if layer < last:
                hidden = self.activation(hidden)
        q = hidden.view(learners, 2, n)
        return q[:, 0], q[:, 1]

    def slots(self) -> list[Slot]:
        """Where each parameter of one learner's critic module sits, in its ``parameters()``
        order: ``FusedTwinCritic`` (weights.0 .. weights.L-1, biases.0 ..) or ``TwinCritic``
        (q1.0.weight, q1.0.bias, q1.2.weight, ..., q2.0.weight, ...)."""
        layers = len(self.weights)
        if self.fused_layout:
            return [(i, _pair, _put_pair) for i in range(layers)] + [
                (layers + i, _pair, _put_pair) for i in range(layers)
            ]
        out: list[Slot] = []
        for j in range(2):
            for i in range(layers):
                out.append((i, *_transposed(lambda k, j=j: 2 * k + j)))
                out.append((layers + i, *_bias(lambda k, j=j: 2 * k + j)))
        return out

    def stacked_parameters(self) -> list[nn.Parameter]:
        """The stacked tensors in the order ``slots`` indexes them: weights 0 .. L-1, biases 0 .. L-1."""
        return [*self.weights, *self.biases]


def _critic_pairs(critic: TwinCritic | FusedTwinCritic) -> list[tuple[torch.Tensor, torch.Tensor]]:
    """Each layer of a learner's two critics as (weight (2, in, out), bias (2, 1, out)), the
    ``FusedTwinCritic`` layout, from either critic class."""
    if isinstance(critic, FusedTwinCritic):
        return [(w.detach(), b.detach()) for w, b in zip(critic.weights, critic.biases)]
    return [
        (
            torch.stack([q1.weight.detach().T, q2.weight.detach().T]),
            torch.stack([q1.bias.detach(), q2.bias.detach()])[:, None],
        )
        for q1, q2 in zip(_linears(critic.q1), _linears(critic.q2))
    ]
