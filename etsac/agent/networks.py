"""The networks of SAC (paper Sec. 3.3, Table 2): a squashed-Gaussian policy and twin Q critics.

* ``SquashedGaussianActor``: pi_omega, an MLP (hidden 320, 320, 160) from the state (N, S) to the
  mean mu and log std ln(sigma) of a Gaussian over the pre-squash action u, each (N, A). An
  action is ``a = tanh(u)`` with ``u = mu + sigma * chi``, ``chi ~ N(0, I)`` (Eq. (41)), so a
  lies in (-1, 1)^A; the environment scales it to the thrust limits.
* ``TwinCritic``: Q_theta1 and Q_theta2 as two separate MLPs (hidden 320, 320, 160, 80) on
  concat(state, action) (N, S + A). The readable reference.
* ``FusedTwinCritic``: the same two MLPs with each layer's weights stacked as (2, in, out), so
  both critics are evaluated with one ``torch.baddbmm`` per layer. Same maths, fewer kernels.

Both critics return ``(q1, q2)``, each (N,). The learner knows nothing of what the state means.
"""

from __future__ import annotations

import math
from collections.abc import Sequence

import torch
import torch.nn.functional as F
from torch import nn

from etsac.agent.config import Activation

_HALF_LOG_TWO_PI = 0.5 * math.log(2.0 * math.pi)
_LOG_TWO = math.log(2.0)


def activation_module(activation: Activation | str) -> nn.Module:
    """The nn.Module of a config ``Activation`` (or its string value). ReLU and ELU work in place
    (the layer before them keeps no copy of its output for its backward, so autograd allows it;
    it saves one (N, width) tensor per hidden layer)."""
    activation = Activation(activation)
    if activation is Activation.tanh:
        return nn.Tanh()
    return {Activation.relu: nn.ReLU, Activation.elu: nn.ELU}[activation](inplace=True)


def _activation_function(activation: Activation | str):
    """The in-place function of a config ``Activation``, as ``activation_module``."""
    activation = Activation(activation)
    return {Activation.relu: torch.relu_, Activation.tanh: torch.tanh_, Activation.elu: F.elu_}[activation]


def mlp(in_dim: int, hidden: Sequence[int], out_dim: int, activation: Activation | str) -> nn.Sequential:
    """Fully connected net ``in_dim -> hidden[0] -> ... -> hidden[-1] -> out_dim``, the activation
    after every hidden layer and none on the output. PyTorch's default ``nn.Linear`` init."""
    sizes = [in_dim, *hidden]
    layers: list[nn.Module] = []
    for fan_in, fan_out in zip(sizes[:-1], sizes[1:]):
        layers += [nn.Linear(fan_in, fan_out), activation_module(activation)]
    layers.append(nn.Linear(sizes[-1], out_dim))
    return nn.Sequential(*layers)


def squashed_log_prob(pre_tanh: torch.Tensor, noise: torch.Tensor, log_std: torch.Tensor) -> torch.Tensor:
    """log pi(a | s) of ``a = tanh(u)``, ``u = mu + sigma * chi`` (Eq. (41)), summed over actions.

    Change of variables: log pi(a) = log N(u; mu, sigma^2) - sum_i log(1 - tanh(u_i)^2), with
    log N(u; mu, sigma^2) = sum_i (-chi_i^2 / 2 - ln sigma_i - ln(2 pi) / 2) and the Jacobian term in
    the overflow-free form log(1 - tanh(u)^2) = 2 (log 2 - u - softplus(-2u)).

    Args:
        pre_tanh: u, (N, A). noise: chi = (u - mu) / sigma, (N, A). log_std: ln sigma, (N, A).
    Returns:
        (N,) log-densities of the squashed actions.
    """
    # Summed over the A actions: sum_i (-chi_i^2 / 2 - ln sigma_i - 2 (log 2 - u_i - softplus(-2 u_i)))
    # - A ln(2 pi) / 2, written with the constants pulled out of the sum (fewer tensor operations).
    per_action = torch.addcmul(F.softplus(-2.0 * pre_tanh).add_(pre_tanh).mul_(2.0) - log_std, noise, noise, value=-0.5)
    return per_action.sum(-1) - pre_tanh.shape[-1] * (_HALF_LOG_TWO_PI + 2.0 * _LOG_TWO)


class SquashedGaussianActor(nn.Module):
    """The policy pi_omega(a | s): state (N, S) -> mean mu and log std ln sigma, each (N, A).

    ``log_std`` is clamped to [log_std_min, log_std_max]. ``sample`` draws a reparameterised action
    a = tanh(mu + sigma * chi) (Eq. (41)) with its log-probability; ``deterministic`` is tanh(mu).
    """

    def __init__(
        self,
        state_dim: int,
        action_dim: int,
        hidden: Sequence[int],
        activation: Activation | str,
        log_std_min: float,
        log_std_max: float,
    ):
        super().__init__()
        self.action_dim = action_dim
        self.log_std_min = float(log_std_min)
        self.log_std_max = float(log_std_max)
        self.net = mlp(state_dim, hidden, 2 * action_dim, activation)

    def forward(self, state: torch.Tensor) -> tuple[torch.Tensor, torch.Tensor]:
        """state (N, S) -> (mean (N, A), log_std (N, A)), Algorithm 1, line 12."""
        mean, log_std = self.net(state).chunk(2, dim=-1)
        return mean, log_std.clamp(self.log_std_min, self.log_std_max)

    def sample(self, state: torch.Tensor, noise: torch.Tensor | None = None) -> tuple[torch.Tensor, torch.Tensor]:
        """Reparameterised action (N, A) in (-1, 1) and its log-probability (N,), with the given
        chi (N, A), or chi drawn from torch's global RNG (``torch.randn``) on the state's device."""
        mean, log_std = self(state)
        if noise is None:
            noise = torch.randn_like(mean)  # chi ~ N(0, I)
        pre_tanh = torch.addcmul(mean, log_std.exp(), noise)  # u = mu + sigma * chi, Eq. (41)
        return torch.tanh(pre_tanh), squashed_log_prob(pre_tanh, noise, log_std)

    def deterministic(self, state: torch.Tensor) -> torch.Tensor:
        """The mean action tanh(mu), (N, A)."""
        return torch.tanh(self(state)[0])


class TwinCritic(nn.Module):
    """Q_theta1, Q_theta2 (Eq. (33)) as two separate MLPs on concat(state, action): the reference.

    ``forward(state (N, S), action (N, A)) -> (q1 (N,), q2 (N,))``.
    """

    def __init__(self, state_dim: int, action_dim: int, hidden: Sequence[int], activation: Activation | str):
        super().__init__()
        self.q1 = mlp(state_dim + action_dim, hidden, 1, activation)
        self.q2 = mlp(state_dim + action_dim, hidden, 1, activation)

    def forward(self, state: torch.Tensor, action: torch.Tensor) -> tuple[torch.Tensor, torch.Tensor]:
        state_action = torch.cat([state, action], dim=-1)
        return self.q1(state_action).squeeze(-1), self.q2(state_action).squeeze(-1)


class FusedTwinCritic(nn.Module):
    """The twin critics of ``TwinCritic`` with layer l's weights stacked: ``weights[l]`` is
    (2, in_l, out_l) and ``biases[l]`` is (2, 1, out_l); index 0 is Q_theta1, index 1 is Q_theta2.

    Each layer is one ``torch.baddbmm`` over both critics. Built from a freshly initialised
    ``TwinCritic`` (same random draws, same values), so with the same seed both classes hold the
    same numbers and give the same update. ``forward`` is as ``TwinCritic.forward``.
    """

    def __init__(self, state_dim: int, action_dim: int, hidden: Sequence[int], activation: Activation | str):
        super().__init__()
        self.activation = _activation_function(activation)
        self.weights = nn.ParameterList()
        self.biases = nn.ParameterList()
        self.copy_from_(TwinCritic(state_dim, action_dim, hidden, activation), create=True)
        # The same Parameter objects in a plain list: iterating an nn.ParameterList costs ~10
        # Python calls per item, three forwards per update. load_state_dict, .to() and deepcopy
        # keep these objects (they change .data in place or copy the list with the module);
        # forward re-reads it if they were replaced (load_state_dict(assign=True)).
        self._layers = list(zip(self.weights, self.biases))

    @torch.no_grad()
    def copy_from_(self, reference: TwinCritic, create: bool = False) -> FusedTwinCritic:
        """Set (or with ``create`` first make) the stacked parameters from a ``TwinCritic``."""
        linears1 = [m for m in reference.q1 if isinstance(m, nn.Linear)]
        linears2 = [m for m in reference.q2 if isinstance(m, nn.Linear)]
        for layer, (lin1, lin2) in enumerate(zip(linears1, linears2)):
            weight = torch.stack([lin1.weight.T, lin2.weight.T])  # (2, in, out)
            bias = torch.stack([lin1.bias, lin2.bias]).unsqueeze(1)  # (2, 1, out)
            if create:
                self.weights.append(nn.Parameter(weight.contiguous()))
                self.biases.append(nn.Parameter(bias.contiguous()))
            else:
                self.weights[layer].copy_(weight)
                self.biases[layer].copy_(bias)
        return self

    def forward(self, state: torch.Tensor, action: torch.Tensor) -> tuple[torch.Tensor, torch.Tensor]:
        state_action = torch.cat([state, action], dim=-1)
        hidden = state_action.unsqueeze(0).expand(2, *state_action.shape)  # (2, N, S + A), no copy
        if self._layers[0][0] is not self.weights._parameters["0"]:
            self._layers = list(zip(self.weights, self.biases))
        last = len(self._layers) - 1
        for layer, (weight, bias) in enumerate(self._layers):
            hidden = torch.baddbmm(bias, hidden, weight)  # (2, N, out): both critics in one call
            if layer < last:
                hidden = self.activation(hidden)
        q = hidden.squeeze(-1)  # (2, N)
        return q[0], q[1]
