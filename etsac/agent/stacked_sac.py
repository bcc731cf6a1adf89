"""S independent SAC learners updated as one: Algorithm 1, lines 27-32, for a study of S seeds.

Learner k is a ``SAC`` of its own (its networks, target networks, temperature, optimizer state):
``StackedSAC`` builds S ``SAC`` learners, learner k after ``torch.manual_seed(seeds[k])`` exactly as a
single run of seed k builds its one, and stacks their tensors along a leading learner dimension
(``etsac.agent.stacked_networks``). One update is a single learner's update,
``etsac.agent.sac.SACUpdate.update`` (the same lines, the same pure functions), on (S, b_s)
tensors: each loss is the learner's own batch mean, and the backward pass of their sum gives every
learner exactly the gradient of its own loss, since no learner's loss depends on another's
parameters. Adam and the soft target update act elementwise,
so one fused call over the stacked tensors is S learners' calls.

The update draws nothing: the minibatch and the noise chi of its two reparameterised actions come
in the batch (``update_noise`` draws them from each learner's own generator, ``LearnerStreams``,
in a single run's order), so it is a pure function of the batch and the learners' state, and
``agent.cuda_graph`` can capture it whole.

``learner_state_dict(k)`` gives learner k in ``SAC.state_dict()``'s format and
``load_learner_states`` takes S of them: a study's learners write and read the checkpoints of
single runs.
"""

from __future__ import annotations

import copy
from collections.abc import Sequence

import torch

from etsac.agent.config import SACConfig
from etsac.agent.sac import SAC, SACUpdate
from etsac.agent.stacked_networks import StackedActor, StackedTwinCritic
from etsac.agent.streams import LearnerStreams


class StackedSAC(SACUpdate):
    """S SAC learners with stacked networks. Shapes: states (S, N, state_dim), actions (S, N, A).

    Args:
        state_dim, action_dim, cfg, device, dtype: as ``SAC`` (one config for all learners).
        seeds: the learners' seeds. Learner k's networks are those of the ``SAC`` that a single run
            builds right after ``torch.manual_seed(seeds[k])``, and its generator (``streams``)
            starts where torch's global generator then stands, so it draws what that run draws.

    Attributes: actor (``StackedActor``), critic, critic_target (``StackedTwinCritic``), log_alpha
    (S,), actor_average (or ``None``), streams (``LearnerStreams``), optimizer_implementation,
    num_learners. Torch's global generator is left as ``torch.manual_seed(seeds[-1])`` left it.

    ``update`` (``SACUpdate.update``, the lines of a single learner's update on (S, b_s, ...)
    tensors) takes ``StackedReplayBuffer.sample`` and ``update_noise`` together and returns (S,)
    metrics, learner k's at k.
    """

    def __init__(
        self, state_dim: int, action_dim: int, cfg: SACConfig, seeds: Sequence[int], device="cpu", dtype=torch.float32
    ):
        self.cfg = cfg.validate()
        self.state_dim, self.action_dim = state_dim, action_dim
        self.device, self.dtype = torch.device(device), dtype
        self.num_learners = len(seeds)
        learners, generator_states = [], []
        for seed in seeds:  # Algorithm 1, lines 2-3, per learner: its own random networks
            torch.manual_seed(seed)
            learners.append(SAC(state_dim, action_dim, cfg, device=device, dtype=dtype))
            cuda = self.device.type == "cuda"
            generator_states.append(torch.cuda.get_rng_state(self.device) if cuda else torch.get_rng_state())
        self.streams = LearnerStreams(generator_states, self.device)
        activation = cfg.activation
        self.actor = StackedActor([a.actor for a in learners], activation)
        self.critic = StackedTwinCritic([a.critic for a in learners], activation)
        self.critic_target = StackedTwinCritic([a.critic_target for a in learners], activation).requires_grad_(False)
        self.log_alpha = torch.stack([a.log_alpha.detach() for a in learners]).requires_grad_(True)
        self.actor_average = None
        if cfg.actor_average > 0:
            self.actor_average = StackedActor([a.actor_average for a in learners], activation).requires_grad_(False)
        self._set_up_update(  # the stacked tensors in ``slots`` order: learner k's optimizer state maps onto them
            self.actor.stacked_parameters(),
            self.critic.stacked_parameters(),
            self.critic_target.stacked_parameters(),
            self.actor_average.stacked_parameters() if self.actor_average is not None else [],
        )

    @torch.no_grad()
    def act(self, state: torch.Tensor, deterministic: bool = False) -> torch.Tensor:
        """Actions (S, N, A) for states (S, N, state_dim): sampled with each learner's own noise
        (Algorithm 1, lines 12-13), or tanh(mean) of ``policy_actor`` when ``deterministic``."""
        if deterministic:
            return self.policy_actor.deterministic(state)
        noise = self.streams.normal(state.shape[1], self.action_dim, dtype=state.dtype)
        return self.actor.sample(state, noise)[0]

    def update_noise(self, batch_size: int) -> dict[str, torch.Tensor]:
        """chi of a' ~ pi(. | s') and of a = f_omega(chi; s), (S, b_s, A) each, from each learner's
        generator in a single update's order (after the minibatch indices)."""
        draws = [
            (
                torch.randn(batch_size, self.action_dim, generator=g, device=self.device, dtype=self.dtype),
                torch.randn(batch_size, self.action_dim, generator=g, device=self.device, dtype=self.dtype),
            )
            for g in self.streams.generators
        ]
        return {"next_noise": torch.stack([d[0] for d in draws]), "noise": torch.stack([d[1] for d in draws])}

    # ---------------------------------------------------------- one learner's view
    def _modules(self) -> list[tuple[str, object, str | None]]:
        """(state_dict key, stacked module, optimizer key) of every network a learner saves."""
        modules = [
            ("actor", self.actor, "actor_optimizer"),
            ("critic", self.critic, "critic_optimizer"),
            ("critic_target", self.critic_target, None),
        ]
        if self.actor_average is not None:
            modules.append(("actor_average", self.actor_average, None))
        return modules

    @torch.no_grad()
    def learner_state_dict(self, k: int) -> dict:
        """Learner k as ``SAC.state_dict()`` of a single run (copies): networks, optimizers, log_alpha."""
        state = {"critic_layout": self.critic_layout}
        for key, module, optimizer_key in self._modules():
            stacked = module.stacked_parameters()
            state[key] = dict(zip(module.single_keys, [get(stacked[j], k) for j, get, _ in module.slots()]))
            if optimizer_key is not None:
                state[optimizer_key] = _learner_optimizer_state(getattr(self, optimizer_key), module.slots(), k)
        state["log_alpha"] = self.log_alpha.detach()[k].clone()
        state["alpha_optimizer"] = _learner_optimizer_state(self.alpha_optimizer, [(0, _row, _put_row)], k)
        return state

    def learner_parameters(self, k: int) -> list[torch.Tensor]:
        """Every tensor of learner k's networks and its log_alpha (views), for finiteness checks."""
        out = [self.log_alpha.detach()[k]]
        for _, module, _ in self._modules():
            out += [
                p.detach()[k] if isinstance(module, StackedActor) else p.detach()[2 * k : 2 * k + 2]
                for p in module.stacked_parameters()
            ]
        return out

    @torch.no_grad()
    def load_learner_states(self, states: Sequence[dict], networks_only: bool = False) -> None:
        """Put learner k into ``states[k]`` (a ``SAC.state_dict()``), for every k.

        ``networks_only``: the networks and log_alpha, not the optimizers (``init_from``; a state
        without an averaged actor starts the average from its actor, as ``SAC`` does).
        Raises ``ValueError`` for another critic layout or other network shapes.
        """
        if len(states) != self.num_learners:
            raise ValueError(f"load_learner_states needs {self.num_learners} states, got {len(states)}.")
        for state in states:
            self._check_critic_layout(state)
        for key, module, optimizer_key in self._modules():
            stacked = module.stacked_parameters()
            for k, state in enumerate(states):
                saved = state.get(key, state["actor"]) if key == "actor_average" else state[key]
                if list(saved) != module.single_keys or any(
                    tuple(saved[name].shape) != tuple(get(stacked[j], k).shape)
                    for name, (j, get, _) in zip(module.single_keys, module.slots())
                ):
                    raise self._shape_error()
                for name, (j, _, put) in zip(module.single_keys, module.slots()):
                    put(stacked[j], k, saved[name].to(self.device, self.dtype))
            if optimizer_key is not None and not networks_only:
                _load_stacked_optimizer(
                    getattr(self, optimizer_key), stacked, module.slots(), [state[optimizer_key] for state in states]
                )
        for k, state in enumerate(states):
            self.log_alpha[k] = state["log_alpha"].to(self.device, self.dtype)
        if not networks_only:
            _load_stacked_optimizer(
                self.alpha_optimizer,
                [self.log_alpha],
                [(0, _row, _put_row)],
                [state["alpha_optimizer"] for state in states],
            )
        self._reset_graph()


def _row(stacked: torch.Tensor, k: int) -> torch.Tensor:
    return stacked[k].clone()


def _put_row(stacked: torch.Tensor, k: int, value: torch.Tensor) -> None:
    stacked[k] = value


def _learner_optimizer_state(optimizer: torch.optim.Optimizer, slots, k: int) -> dict:
    """Learner k's part of an Adam over stacked tensors, as the state dict of its own Adam (whose
    parameters are the single learner's, in ``slots`` order)."""
    full = optimizer.state_dict()
    group = copy.deepcopy(full["param_groups"][0])
    group["params"] = list(range(len(slots)))
    state = {}
    for i, (j, get, _) in enumerate(slots):
        saved = full["state"].get(j)
        if saved is None:
            continue
        state[i] = {
            "step": saved["step"].clone(),
            "exp_avg": get(saved["exp_avg"], k),
            "exp_avg_sq": get(saved["exp_avg_sq"], k),
        }
    return {"state": state, "param_groups": [group]}


def _load_stacked_optimizer(
    optimizer: torch.optim.Optimizer, stacked: list[torch.Tensor], slots, states: Sequence[dict]
) -> None:
    """Load S learners' own Adam state dicts into the Adam over the stacked tensors."""
    started = [bool(s["state"]) for s in states]
    if not any(started):
        return  # no learner has stepped yet: the stacked Adam starts afresh, as each single one would
    if not all(started):
        raise ValueError(
            "the learners' optimizers are at different points (some never stepped); they cannot be stacked."
        )
    steps = {float(s["state"][0]["step"]) for s in states}
    if len(steps) != 1:
        raise ValueError(
            f"the learners' optimizers have made different numbers of steps ({sorted(steps)}); "
            f"a study's learners update together."
        )
    full = {"state": {}, "param_groups": copy.deepcopy(optimizer.state_dict()["param_groups"])}
    for j, tensor in enumerate(stacked):
        full["state"][j] = {
            "step": states[0]["state"][0]["step"].clone(),
            "exp_avg": torch.zeros_like(tensor),
            "exp_avg_sq": torch.zeros_like(tensor),
        }
    for i, (j, _, put) in enumerate(slots):
        for k, s in enumerate(states):
            for moment in ("exp_avg", "exp_avg_sq"):
                put(full["state"][j][moment], k, s["state"][i][moment].to(stacked[j].device, stacked[j].dtype))
    optimizer.load_state_dict(full)
