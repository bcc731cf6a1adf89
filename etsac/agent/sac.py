"""Soft actor-critic (paper Sec. 3.3; Algorithm 1, lines 2-3 and 27-32).

SAC maximises the maximum-entropy objective of Eq. (10), sum_t E[r + alpha_t H(pi(.|s))], which
is the standard objective of Eq. (9) in the limit alpha_t -> 0; the soft Q and V of Eq. (33)-(34)
are what the critic step's target (Eq. (35)) estimates.

The maths lives in small pure functions (one per equation) that ``SAC.update`` calls in the order
of Algorithm 1: critic step (Eq. (35)-(38)), actor step (Eq. (41)-(44)), temperature step
(Eq. (45)-(47)), soft target update (Eq. (39)).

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
from etsac.agent.optim import DirectFusedAdam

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


# --- Helpers ----------------------------------------------------------------------------------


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


def make_adam(parameters: Iterable[nn.Parameter], lr: float, fused: bool) -> tuple[torch.optim.Adam, str]:
    """Adam and the name of its implementation.

    ``fused=True``: torch's fused Adam kernel called directly (``DirectFusedAdam``) where torch has
    one for the parameters' device and dtype, otherwise ``Adam(foreach=True)`` (the multi-tensor
    kernels); ``fused=False``: the plain per-parameter loop. All three compute the same update."""
    parameters = list(parameters)
    if not fused:
        return torch.optim.Adam(parameters, lr=lr, foreach=False, fused=False), "for-loop"
    try:
        return DirectFusedAdam(parameters, lr=lr), "fused"
    except RuntimeError:  # torch raises this when the device or dtype has no fused Adam kernel
        return torch.optim.Adam(parameters, lr=lr, foreach=True), "foreach"


# --- The agent --------------------------------------------------------------------------------


class SAC:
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
        self.actor_optimizer, self.optimizer_implementation = make_adam(
            self.actor.parameters(), cfg.actor_lr, cfg.fused_adam
        )
        self.critic_optimizer, _ = make_adam(self.critic.parameters(), cfg.critic_lr, cfg.fused_adam)
        self.alpha_optimizer, _ = make_adam([self.log_alpha], cfg.alpha_lr, cfg.fused_adam)
        self._critic_parameters = list(self.critic.parameters())
        self._target_parameters = list(self.critic_target.parameters())
        # agent.actor_average (not in the paper): the averaged actor the deterministic policy uses.
        self.actor_average = copy.deepcopy(self.actor).requires_grad_(False) if cfg.actor_average > 0 else None
        self._actor_parameters = list(self.actor.parameters())
        self._average_parameters = list(self.actor_average.parameters()) if self.actor_average is not None else []
        # agent.cuda_graph: the same update, captured once as a CUDA graph and replayed.
        self.graphed_update = (
            GraphedUpdate(self.update, [self.critic_optimizer, self.actor_optimizer, self.alpha_optimizer], self.device)
            if cfg.cuda_graph
            else None
        )

    @property
    def alpha(self) -> torch.Tensor:
        """The temperature alpha = exp(log_alpha), a detached 0-dim tensor."""
        return self.log_alpha.detach().exp()

    @property
    def policy_actor(self) -> SquashedGaussianActor:
        """The actor whose tanh(mean) is the deterministic policy: the average when ``cfg.actor_average`` > 0."""
        return self.actor_average if self.actor_average is not None else self.actor

    @torch.no_grad()
    def act(self, state: torch.Tensor, deterministic: bool = False) -> torch.Tensor:
        """Actions (N, A) in [-1, 1] for states (N, S) (Algorithm 1, lines 12-13): sampled from the
        current actor with torch's global RNG, or tanh(mean) of ``policy_actor`` when ``deterministic``."""
        if deterministic:
            return self.policy_actor.deterministic(state)
        return self.actor.sample(state)[0]

    def update(self, batch: dict[str, torch.Tensor]) -> dict[str, torch.Tensor]:
        """One gradient update on a sampled minibatch (Algorithm 1, lines 28-32).

        Args:
            batch: ``ReplayBuffer.sample`` output: state, next_state (N, S); action (N, A);
                reward, terminated, truncated (N,).
        Returns:
            metric name -> detached 0-dim tensor: loss/critic, loss/actor, loss/alpha, sac/alpha
            (the alpha used in this update), sac/entropy (-mean log pi), sac/q1, sac/q2 (batch
            means of the online critics), sac/target_q (batch mean of y).
        """
        if self.graphed_update is not None and not self.graphed_update.inside:
            return self.graphed_update(batch)  # replays exactly the lines below (agent.cuda_graph)
        cfg = self.cfg
        state, action, reward, next_state = batch["state"], batch["action"], batch["reward"], batch["next_state"]
        done = done_mask(batch["terminated"], batch["truncated"], cfg.bootstrap_on_truncation)
        alpha = self.log_alpha.detach().exp()

        # Algorithm 1, line 29: theta_k <- theta_k - lambda_theta grad J_Q(theta_k), Eq. (38).
        with torch.no_grad():
            next_action, next_log_prob = self.actor.sample(next_state)  # a' ~ pi_omega(. | s')
            next_q1, next_q2 = self.critic_target(next_state, next_action)
            target_q = soft_q_target(reward, done, next_q1, next_q2, next_log_prob, alpha, cfg.gamma)  # Eq. (35)
        q1, q2 = self.critic(state, action)
        loss_critic = critic_loss(q1, q2, target_q)  # Eq. (36)
        self.critic_optimizer.zero_grad(set_to_none=True)
        loss_critic.backward()  # Eq. (37)
        self.critic_optimizer.step()  # Eq. (38)

        # Algorithm 1, line 30: omega <- omega - lambda_omega grad J_pi(omega), Eq. (44).
        new_action, log_prob = self.actor.sample(state)  # a = f_omega(chi; s), Eq. (41)
        with frozen(self._critic_parameters):  # the actor loss moves omega only, not theta_k
            new_q1, new_q2 = self.critic(state, new_action)
        loss_actor = actor_loss(log_prob, new_q1, new_q2, alpha)  # Eq. (42)
        self.actor_optimizer.zero_grad(set_to_none=True)
        loss_actor.backward()  # Eq. (43)
        self.actor_optimizer.step()  # Eq. (44)
        if self.actor_average is not None:  # agent.actor_average, not in the paper
            soft_update_(self._average_parameters, self._actor_parameters, cfg.actor_average)

        # Algorithm 1, line 31: alpha <- alpha - lambda_alpha grad J(alpha), Eq. (47).
        log_prob = log_prob.detach()  # the actor step's log-probs, reused
        loss_alpha = alpha_loss(self.log_alpha.detach(), log_prob, cfg.target_entropy)  # Eq. (45)
        # Eq. (46), times alpha (log_alpha parameterisation): J = -exp(log_alpha) c is its own
        # derivative in log_alpha, so the gradient is J itself, bit for bit what backward() gives,
        # without an autograd pass for one scalar.
        self.log_alpha.grad = loss_alpha
        self.alpha_optimizer.step()  # Eq. (47)

        # Algorithm 1, line 32: theta_bar_k <- rho theta_k + (1 - rho) theta_bar_k, Eq. (39).
        soft_update_(self._target_parameters, self._critic_parameters, cfg.tau)

        return {
            "loss/critic": loss_critic.detach(),
            "loss/actor": loss_actor.detach(),
            "loss/alpha": loss_alpha.detach(),
            "sac/alpha": alpha,
            "sac/entropy": -log_prob.mean(),
            "sac/q1": q1.detach().mean(),
            "sac/q2": q2.detach().mean(),
            "sac/target_q": target_q.mean(),
        }

    def state_dict(self) -> dict:
        """Every network, target network, optimizer state and log_alpha (tensors, not copies)."""
        return {
            "critic_layout": "fused" if self.cfg.fused_critic else "reference",
            "actor": self.actor.state_dict(),
            "critic": self.critic.state_dict(),
            "critic_target": self.critic_target.state_dict(),
            "log_alpha": self.log_alpha.detach(),
            "actor_optimizer": self.actor_optimizer.state_dict(),
            "critic_optimizer": self.critic_optimizer.state_dict(),
            "alpha_optimizer": self.alpha_optimizer.state_dict(),
            **({"actor_average": self.actor_average.state_dict()} if self.actor_average is not None else {}),
        }

    def _check_critic_layout(self, state: dict) -> None:
        layout = "fused" if self.cfg.fused_critic else "reference"
        if state["critic_layout"] != layout:
            raise ValueError(
                f"the saved agent has a {state['critic_layout']} critic but this one is {layout}; "
                f"set agent.fused_critic={state['critic_layout'] == 'fused'} to load it"
            )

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
                raise ValueError(
                    f"the saved networks have other shapes than this agent's (state_dim "
                    f"{self.state_dim}, action_dim {self.action_dim}, actor_hidden "
                    f"{list(self.cfg.actor_hidden)}, critic_hidden {list(self.cfg.critic_hidden)})"
                )
        for module, saved in modules:
            module.load_state_dict(saved)
        with torch.no_grad():
            self.log_alpha.copy_(state["log_alpha"])
        if self.graphed_update is not None:
            self.graphed_update.reset()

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
        if self.graphed_update is not None:
            self.graphed_update.reset()  # new optimizer state tensors: capture again
