"""Soft actor-critic (paper Sec. 3.3; Algorithm 1, lines 2-3 and 27-32).

SAC maximises the maximum-entropy objective of Eq. (10), sum_t E[r + alpha_t H(pi(.|s))], which
is the standard objective of Eq. (9) in the limit alpha_t -> 0; the soft Q and V of Eq. (33)-(34)
are what the critic step's target (Eq. (35)) estimates.

The maths lives in small pure functions (one per equation). ``SACUpdate.update`` calls them in
the order of Algorithm 1: critic step (Eq. (35)-(38)), actor step (Eq. (41)-(44)), temperature
step (Eq. (45)-(47)), soft target update (Eq. (39)). It is written once for one learner (``SAC``,
tensors (N, ...)) and for S stacked learners (``etsac.agent.stacked_sac.StackedSAC``, tensors
(S, N, ...)): every equation acts elementwise or reduces over the last (batch) dimension, so a
leading learner dimension L = () or (S,) passes through unchanged, and each loss has shape L.

Temperature: the learner optimises ``log_alpha`` with alpha = exp(log_alpha), which keeps alpha
positive without clipping. The loss is Eq. (45) evaluated at that alpha, so its gradient with
respect to log_alpha is alpha times Eq. (46): the same sign and the same fixed point (policy
entropy equal to H0), a step size scaled by alpha.

Done flag: ``done = terminated OR (truncated AND NOT bootstrap_on_truncation)``. The paper's
Algorithm 1 (lines 15-17) ends bootstrapping at every terminal A != [0, 0], the step limit
included (``bootstrap_on_truncation=False``, the default); True bootstraps through the step limit.

Speed: ``update`` calls no ``.item()`` and makes no host synchronisation; the actor loss backward
skips the critics' weight gradients; the temperature step reuses the actor step's log-probs and
sets its one gradient in closed form; ``fused_critic`` and ``fused_adam`` switch on faster kernels
over the same maths, and ``cuda_graph`` (CUDA only) replays the whole update as one CUDA graph.
"""

from __future__ import annotations

import contextlib
import copy
import math
from collections.abc import Iterable, Iterator

import torch
from torch import nn

from etsac.agent.config import SACConfig
from etsac.agent.cuda_graph import GraphedUpdate
from etsac.agent.networks import FusedTwinCritic, SquashedGaussianActor, TwinCritic
from etsac.agent.optim import make_adam

# --- The equations, as pure functions on (N,) tensors --------------------------------------------


def done_mask(terminated: torch.Tensor, truncated: torch.Tensor, bootstrap_on_truncation: bool) -> torch.Tensor:
    """(N,) bool: where the target of Eq. (35) must not bootstrap from s'.

    Terminated transitions never bootstrap; truncated ones (step limit) only stop bootstrapping
    when ``bootstrap_on_truncation`` is False (the paper: every terminal is done)."""
    if bootstrap_on_truncation:
        return terminated
    return terminated | truncated


def soft_q_target(
    reward: torch.Tensor,
    done: torch.Tensor,
    next_q1: torch.Tensor,
    next_q2: torch.Tensor,
    next_log_prob: torch.Tensor,
    alpha: torch.Tensor | float,
    gamma: float,
) -> torch.Tensor:
    """y = r + gamma (1 - done) (min_k Q_target_k(s', a') - alpha log pi(a' | s')), Eq. (35).

    All (N,) tensors (``done`` bool), a' ~ pi(. | s') from the current policy; returns y (N,)."""
    soft_value = torch.minimum(next_q1, next_q2) - alpha * next_log_prob  # Eq. (34) with the twin min
    return reward + gamma * (~done).to(reward.dtype) * soft_value  # Eq. (35)


def critic_loss(q1: torch.Tensor, q2: torch.Tensor, target_q: torch.Tensor) -> torch.Tensor:
    """J_Q(theta_1) + J_Q(theta_2), each the mean of 1/2 (Q_k(s, a) - y)^2 over the batch, Eq. (36).

    The batch is the last dimension: (N,) tensors give a 0-dim loss, (S, N) the S learners' losses (S,)."""
    return 0.5 * (q1 - target_q).square().mean(-1) + 0.5 * (q2 - target_q).square().mean(-1)  # Eq. (36)


def actor_loss(log_prob: torch.Tensor, q1: torch.Tensor, q2: torch.Tensor, alpha: torch.Tensor | float) -> torch.Tensor:
    """J_pi(omega) = mean(alpha log pi(a | s) - min_k Q_k(s, a)), a = f_omega(chi; s), Eq. (42)
    (Eq. (40) with the reparameterised action of Eq. (41)); the mean is over the last (batch) dimension."""
    return (alpha * log_prob - torch.minimum(q1, q2)).mean(-1)  # Eq. (42)


def alpha_loss(log_alpha: torch.Tensor, log_prob: torch.Tensor, target_entropy: float) -> torch.Tensor:
    """J(alpha) = mean(-alpha log pi(a | s) - alpha H0) at alpha = exp(log_alpha), Eq. (45).

    ``log_prob`` (N,) is treated as a constant (detached). d J / d log_alpha = alpha (-mean log pi
    - H0) = alpha x Eq. (46): negative when the entropy -mean log pi is below H0, so a descent
    step raises alpha. The mean is over the last (batch) dimension: ``log_alpha`` (S,) with
    ``log_prob`` (S, N) gives the S learners' losses."""
    return -log_alpha.exp() * (log_prob.detach().mean(-1) + target_entropy)  # Eq. (45)


@torch.no_grad()
def soft_update_(target: list[torch.Tensor], online: list[torch.Tensor], tau: float) -> None:
    """theta_bar <- tau theta + (1 - tau) theta_bar in place, for every pair, Eq. (39)."""
    torch._foreach_lerp_(target, online, tau)  # theta_bar + tau (theta - theta_bar), Eq. (39)


# --- The update, once for one learner and for S stacked learners ----------------------------

# The names of the metrics ``SACUpdate.update`` returns, in order; each value has the learner
# shape L (0-dim for one learner, (S,) for S): the critic loss J_Q (Eq. (36)), the actor loss J_pi
# (Eq. (42)), the temperature loss J(alpha) (Eq. (45)), the alpha used in the update, the entropy
# -mean log pi of the actor step's actions, the batch means of the two online critics and of y.
UPDATE_METRICS = (
    "loss/critic",
    "loss/actor",
    "loss/alpha",
    "sac/alpha",
    "sac/entropy",
    "sac/q1",
    "sac/q2",
    "sac/target_q",
)


@contextlib.contextmanager
def frozen(parameters: Iterable[nn.Parameter]) -> Iterator[None]:
    """Parameters record no autograd history inside the block; gradients still flow through them
    to their inputs (the actor loss reaches the action through the critic, not the critic's weights)."""
    parameters = list(parameters)
    flags = [p.requires_grad for p in parameters]
    for p in parameters:
        p.requires_grad_(False)
    try:
        yield
    finally:
        for p, flag in zip(parameters, flags):
            p.requires_grad_(flag)


def backward_each(loss: torch.Tensor) -> None:
    """Backward of the learners' losses, shape L: the gradient of their sum, which gives every
    learner exactly the gradient of its own loss (no learner's loss depends on another's
    parameters); for one learner (L = ()) it is ``loss.backward()``, bit for bit."""
    loss.backward(torch.ones_like(loss))


class SACUpdate:
    """What one SAC learner and a stack of S share: the optimizers, the CUDA graph, the update of
    Algorithm 1 (lines 28-32) and the checks of a saved agent. ``SAC`` and ``StackedSAC`` build
    their networks, then call ``_set_up_update``.

    A subclass sets ``cfg`` (validated ``SACConfig``), ``device``, ``state_dim``, ``action_dim``,
    ``actor`` (``sample(state, noise=None) -> (action, log_prob)``), ``critic`` and
    ``critic_target`` (``(state, action) -> (q1, q2)``), ``log_alpha`` (shape L, requires grad)
    and ``actor_average`` (or ``None``). Tensors carry a leading learner shape L: () for ``SAC``,
    (S,) for ``StackedSAC``.

    Attributes made here: actor_optimizer, critic_optimizer, alpha_optimizer (Adam, see
    ``make_adam``), optimizer_implementation, graphed_update (``GraphedUpdate`` or ``None``).
    """

    def _set_up_update(
        self,
        actor_parameters: list[nn.Parameter],
        critic_parameters: list[nn.Parameter],
        target_parameters: list[nn.Parameter],
        average_parameters: list[nn.Parameter],
    ) -> None:
        """The optimizers over the given parameter lists (their order is the optimizers' state
        order) and, with ``cfg.cuda_graph``, the CUDA graph of the update."""
        cfg = self.cfg
        self._actor_parameters, self._critic_parameters = actor_parameters, critic_parameters
        self._target_parameters, self._average_parameters = target_parameters, average_parameters
        self.actor_optimizer, self.optimizer_implementation = make_adam(actor_parameters, cfg.actor_lr, cfg.fused_adam)
        self.critic_optimizer, _ = make_adam(critic_parameters, cfg.critic_lr, cfg.fused_adam)
        self.alpha_optimizer, _ = make_adam([self.log_alpha], cfg.alpha_lr, cfg.fused_adam)
        # agent.cuda_graph: the same update, captured once as a CUDA graph and replayed.
        optimizers = [self.critic_optimizer, self.actor_optimizer, self.alpha_optimizer]
        self.graphed_update = GraphedUpdate(self._eager_update, optimizers, self.device) if cfg.cuda_graph else None

    @property
    def alpha(self) -> torch.Tensor:
        """The temperature alpha = exp(log_alpha), detached, shape L."""
        return self.log_alpha.detach().exp()

    @property
    def policy_actor(self):
        """The actor whose tanh(mean) is the deterministic policy: the average when ``cfg.actor_average`` > 0."""
        return self.actor_average if self.actor_average is not None else self.actor

    @property
    def critic_layout(self) -> str:
        """The layout a saved agent's critic has, "fused" or "reference" (``cfg.fused_critic``)."""
        return "fused" if self.cfg.fused_critic else "reference"

    def update(self, batch: dict[str, torch.Tensor]) -> dict[str, torch.Tensor]:
        """One gradient update on a sampled minibatch (Algorithm 1, lines 28-32), every learner on its own.

        Args:
            batch: state, next_state (*L, N, state_dim); action (*L, N, A); reward, terminated,
                truncated (*L, N) (``ReplayBuffer.sample``, ``StackedReplayBuffer.sample``); and
                optionally next_noise, noise (*L, N, A), the chi of a' ~ pi(. | s') and of
                a = f_omega(chi; s) (``StackedSAC.update_noise``); without them the actor draws
                chi from torch's global generator.
        Returns:
            ``UPDATE_METRICS`` name -> detached tensor of shape L (learner k's value at k).
        """
        if self.graphed_update is not None:
            return self.graphed_update(batch)  # replays exactly ``_eager_update`` (agent.cuda_graph)
        return self._eager_update(batch)

    def _eager_update(self, batch: dict[str, torch.Tensor]) -> dict[str, torch.Tensor]:
        cfg = self.cfg
        state, action, reward, next_state = batch["state"], batch["action"], batch["reward"], batch["next_state"]
        done = done_mask(batch["terminated"], batch["truncated"], cfg.bootstrap_on_truncation)
        alpha = self.log_alpha.detach().exp().unsqueeze(-1)  # (*L, 1): each learner's alpha for its batch

        # Algorithm 1, line 29: theta_k <- theta_k - lambda_theta grad J_Q(theta_k), Eq. (38).
        with torch.no_grad():
            next_action, next_log_prob = self.actor.sample(next_state, batch.get("next_noise"))  # a' ~ pi_omega(. | s')
            next_q1, next_q2 = self.critic_target(next_state, next_action)
            target_q = soft_q_target(reward, done, next_q1, next_q2, next_log_prob, alpha, cfg.gamma)  # Eq. (35)
        q1, q2 = self.critic(state, action)
        loss_critic = critic_loss(q1, q2, target_q)  # Eq. (36), shape L
        self.critic_optimizer.zero_grad(set_to_none=True)
        backward_each(loss_critic)  # Eq. (37)
        self.critic_optimizer.step()  # Eq. (38)

        # Algorithm 1, line 30: omega <- omega - lambda_omega grad J_pi(omega), Eq. (44).
        new_action, log_prob = self.actor.sample(state, batch.get("noise"))  # a = f_omega(chi; s), Eq. (41)
        with frozen(self._critic_parameters):  # the actor loss moves omega only, not theta_k
            new_q1, new_q2 = self.critic(state, new_action)
        loss_actor = actor_loss(log_prob, new_q1, new_q2, alpha)  # Eq. (42), shape L
        self.actor_optimizer.zero_grad(set_to_none=True)
        backward_each(loss_actor)  # Eq. (43)
        self.actor_optimizer.step()  # Eq. (44)
        if self.actor_average is not None:  # agent.actor_average, not in the paper
            soft_update_(self._average_parameters, self._actor_parameters, cfg.actor_average)

        # Algorithm 1, line 31: alpha <- alpha - lambda_alpha grad J(alpha), Eq. (47).
        log_prob = log_prob.detach()  # the actor step's log-probs, reused
        loss_alpha = alpha_loss(self.log_alpha.detach(), log_prob, cfg.target_entropy)  # Eq. (45), shape L
        # Eq. (46), times alpha (log_alpha parameterisation): J = -exp(log_alpha) c is its own
        # derivative in log_alpha, so the gradient is J itself, bit for bit what backward() gives,
        # without an autograd pass for L scalars.
        self.log_alpha.grad = loss_alpha
        self.alpha_optimizer.step()  # Eq. (47)

        # Algorithm 1, line 32: theta_bar_k <- rho theta_k + (1 - rho) theta_bar_k, Eq. (39).
        soft_update_(self._target_parameters, self._critic_parameters, cfg.tau)

        values = (
            loss_critic.detach(),
            loss_actor.detach(),
            loss_alpha.detach(),
            alpha.squeeze(-1),
            -log_prob.mean(-1),
            q1.detach().mean(-1),
            q2.detach().mean(-1),
            target_q.mean(-1),
        )
        return dict(zip(UPDATE_METRICS, values, strict=True))

    def _reset_graph(self) -> None:
        """After new optimizer state or networks were loaded: the CUDA graph is captured again."""
        if self.graphed_update is not None:
            self.graphed_update.reset()

    def _check_critic_layout(self, state: dict) -> None:
        """Raise ``ValueError`` when a saved agent (``SAC.state_dict()``) has the other critic layout."""
        if state["critic_layout"] != self.critic_layout:
            raise ValueError(
                f"the saved agent has a {state['critic_layout']} critic but this one is {self.critic_layout}; "
                f"set agent.fused_critic={state['critic_layout'] == 'fused'} to load it"
            )

    def _shape_error(self) -> ValueError:
        """The error for saved networks of other shapes than this agent's."""
        return ValueError(
            f"the saved networks have other shapes than this agent's (state_dim "
            f"{self.state_dim}, action_dim {self.action_dim}, actor_hidden "
            f"{list(self.cfg.actor_hidden)}, critic_hidden {list(self.cfg.critic_hidden)})"
        )


# --- The agent --------------------------------------------------------------------------------


class SAC(SACUpdate):
    """The SAC learner: policy pi_omega, twin critics Q_theta1/2, their targets, and alpha.

    Args:
        state_dim: S. action_dim: A (actions in [-1, 1]^A). cfg: the ``SACConfig`` (validated).
        device: where every network and optimizer state lives. dtype: float32 (default) or float64.

    Attributes:
        actor: ``SquashedGaussianActor`` (``forward(state) -> (mean, log_std)``).
        actor_average: the averaged actor of ``cfg.actor_average``, or ``None`` when that is 0.
        policy_actor: the actor of the deterministic policy (``actor_average`` if any, else ``actor``).
        critic, critic_target: ``TwinCritic`` or ``FusedTwinCritic`` (``cfg.fused_critic``).
        log_alpha: 0-dim tensor, alpha = exp(log_alpha).
        optimizer_implementation: "fused", "foreach" or "for-loop" (see ``make_adam``).

    ``update`` (``SACUpdate.update``) takes a ``ReplayBuffer.sample`` minibatch, (N, ...) tensors,
    draws the policy's noise from torch's global generator and returns 0-dim metrics.
    """

    def __init__(self, state_dim: int, action_dim: int, cfg: SACConfig, device="cpu", dtype=torch.float32):
        self.cfg = cfg.validate()
        self.state_dim = state_dim
        self.action_dim = action_dim
        self.device = torch.device(device)
        self.dtype = dtype
        # Algorithm 1, line 2: random theta_1, theta_2, omega (PyTorch's default layer init).
        self.actor = SquashedGaussianActor(
            state_dim, action_dim, cfg.actor_hidden, cfg.activation, cfg.log_std_min, cfg.log_std_max
        ).to(self.device, dtype)
        critic_class = FusedTwinCritic if cfg.fused_critic else TwinCritic
        self.critic = critic_class(state_dim, action_dim, cfg.critic_hidden, cfg.activation).to(self.device, dtype)
        # Algorithm 1, line 3: theta_bar_k <- theta_k.
        self.critic_target = copy.deepcopy(self.critic).requires_grad_(False)
        self.log_alpha = torch.tensor(math.log(cfg.init_alpha), device=self.device, dtype=dtype, requires_grad=True)
        # agent.actor_average (not in the paper): the averaged actor the deterministic policy uses.
        self.actor_average = copy.deepcopy(self.actor).requires_grad_(False) if cfg.actor_average > 0 else None
        self._set_up_update(
            list(self.actor.parameters()),
            list(self.critic.parameters()),
            list(self.critic_target.parameters()),
            list(self.actor_average.parameters()) if self.actor_average is not None else [],
        )

    @torch.no_grad()
    def act(self, state: torch.Tensor, deterministic: bool = False) -> torch.Tensor:
        """Actions (N, A) in [-1, 1] for states (N, S) (Algorithm 1, lines 12-13): sampled from the
        current actor with torch's global RNG, or tanh(mean) of ``policy_actor`` when ``deterministic``."""
        if deterministic:
            return self.policy_actor.deterministic(state)
        return self.actor.sample(state)[0]

    def state_dict(self) -> dict:
        """Every network, target network, optimizer state and log_alpha (tensors, not copies)."""
        return {
            "critic_layout": self.critic_layout,
            "actor": self.actor.state_dict(),
            "critic": self.critic.state_dict(),
            "critic_target": self.critic_target.state_dict(),
            "log_alpha": self.log_alpha.detach(),
            "actor_optimizer": self.actor_optimizer.state_dict(),
            "critic_optimizer": self.critic_optimizer.state_dict(),
            "alpha_optimizer": self.alpha_optimizer.state_dict(),
            **({"actor_average": self.actor_average.state_dict()} if self.actor_average is not None else {}),
        }

    def load_networks(self, state: dict) -> None:
        """Start from another agent's ``state_dict``: its actor (and averaged actor), critics, target
        critics and log_alpha; the optimizers start afresh (fine-tuning, ``init_from``).

        Raises ``ValueError`` when the saved networks do not have this agent's shapes or critic layout.
        """
        self._check_critic_layout(state)
        modules = [
            (self.actor, state["actor"]),
            (self.critic, state["critic"]),
            (self.critic_target, state["critic_target"]),
        ]
        if self.actor_average is not None:
            modules.append((self.actor_average, state.get("actor_average", state["actor"])))
        for module, saved in modules:
            mine = {name: tuple(t.shape) for name, t in module.state_dict().items()}
            theirs = {name: tuple(t.shape) for name, t in saved.items()}
            if mine != theirs:
                raise self._shape_error()
        for module, saved in modules:
            module.load_state_dict(saved)
        with torch.no_grad():
            self.log_alpha.copy_(state["log_alpha"])
        self._reset_graph()

    def load_state_dict(self, state: dict) -> None:
        """Restore a ``state_dict``; the critic layout (cfg.fused_critic) must match the saved one."""
        self._check_critic_layout(state)
        self.actor.load_state_dict(state["actor"])
        if self.actor_average is not None:  # a state saved without an average starts one from its actor
            self.actor_average.load_state_dict(state.get("actor_average", state["actor"]))
        self.critic.load_state_dict(state["critic"])
        self.critic_target.load_state_dict(state["critic_target"])
        with torch.no_grad():
            self.log_alpha.copy_(state["log_alpha"])
        # torch's Optimizer.load_state_dict keeps the given moment tensors when their device and
        # dtype already match: copy them, so that two agents never share optimizer state.
        self.actor_optimizer.load_state_dict(copy.deepcopy(state["actor_optimizer"]))
        self.critic_optimizer.load_state_dict(copy.deepcopy(state["critic_optimizer"]))
        self.alpha_optimizer.load_state_dict(copy.deepcopy(state["alpha_optimizer"]))
        self._reset_graph()  # new optimizer state tensors: capture again
