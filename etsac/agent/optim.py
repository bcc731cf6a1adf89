"""The learners' Adam: ``make_adam`` (the one place it is made) and ``DirectFusedAdam``.

``DirectFusedAdam`` calls the fused kernel directly: the same update as ``torch.optim.Adam(fused=True)``.

``torch.optim.Adam.step`` spends most of its time at these network sizes in Python bookkeeping
(grouping the tensors by device and dtype, hooks, profiler records) before it reaches the one
fused kernel ``torch._fused_adam_``. ``DirectFusedAdam`` is a ``torch.optim.Adam(fused=True)``
whose first ``step`` is torch's own (it creates the state), and whose later steps hand the same
lists of parameters, gradients and state tensors to that kernel: the same arithmetic, bit for bit
(``tests/agent/test_optim.py``), in about a fifth of the Python time. Its ``state_dict`` is an
ordinary Adam state dict, so checkpoints do not depend on it.
"""

from __future__ import annotations

from collections.abc import Iterable

import torch
from torch import nn
from torch.optim.optimizer import _global_optimizer_post_hooks, _global_optimizer_pre_hooks


class DirectFusedAdam(torch.optim.Adam):
    """``torch.optim.Adam(params, lr, fused=True)`` with a lean ``step`` and ``zero_grad``.

    Supported: the defaults torch's fused path supports without extras (no amsgrad, no
    weight-decay variant other than plain L2, no ``maximize``, no grad scaler); ``lr``, ``betas``,
    ``eps`` and ``weight_decay`` are read from the param groups at every step, so schedulers work.
    Every parameter must have a gradient when ``step`` is called (SAC's updates guarantee it).
    """

    def __init__(self, params: Iterable[nn.Parameter], lr: float):
        super().__init__(params, lr=lr, fused=True)
        self._groups: list[tuple[dict, list, list, list, list, list]] | None = None

    def _cache(self) -> None:
        self._groups = []
        for group in self.param_groups:
            params = list(group["params"])
            states = [self.state[p] for p in params]
            steps = [s["step"] for s in states]
            # Every parameter steps together (each has a gradient at every step), so their step
            # counts are equal: one shared tensor, incremented once, stands for all of them (the
            # kernel reads it per parameter). That saves one scalar operation per parameter.
            if all(torch.equal(step, steps[0]) for step in steps):
                for s in states:
                    s["step"] = steps[0]
                increments = [steps[0]]
                steps = [steps[0]] * len(steps)
            else:
                increments = steps
            self._groups.append(
                (group, params, [s["exp_avg"] for s in states], [s["exp_avg_sq"] for s in states], steps, increments)
            )

    def step(self, closure=None):
        """One Adam step. torch wraps every optimizer's ``step`` in a profiler record and a walk over
        the step hooks (~40 µs); this one takes that path only when a hook is registered or the
        profiler is on, and otherwise goes straight to the kernel."""
        if closure is not None:
            raise ValueError("DirectFusedAdam.step takes no closure; compute the loss before calling step().")
        if (
            self._optimizer_step_pre_hooks
            or self._optimizer_step_post_hooks
            or _global_optimizer_pre_hooks
            or _global_optimizer_post_hooks
            or torch.autograd._profiler_enabled()
        ):
            return self._hooked_step()
        return self._direct_step()

    step.hooked = True  # tells torch.optim.Optimizer not to wrap it again

    @torch.no_grad()
    def _direct_step(self):
        if self._groups is None:  # the first step: torch creates the state (exp_avg, exp_avg_sq, step)
            adam_step = torch.optim.Adam.step  # once any Adam exists torch has wrapped it in its hook walk,
            if getattr(adam_step, "hooked", False):  # which our own step has already done
                adam_step = adam_step.__wrapped__
            adam_step(self)
            self._cache()
            return None
        for group, params, exp_avgs, exp_avg_sqs, steps, increments in self._groups:
            grads = [p.grad for p in params]
            torch._foreach_add_(increments, 1)  # as torch.optim.adam._fused_adam does before the kernel
            beta1, beta2 = group["betas"]
            torch._fused_adam_(
                params,
                grads,
                exp_avgs,
                exp_avg_sqs,
                [],
                steps,
                lr=group["lr"],
                beta1=beta1,
                beta2=beta2,
                weight_decay=group["weight_decay"],
                eps=group["eps"],
                amsgrad=False,
                maximize=False,
            )
        return None

    _hooked_step = torch.optim.Optimizer.profile_hook_step(_direct_step)  # torch's wrapper: hooks, profiler

    def zero_grad(self, set_to_none: bool = True) -> None:
        if not set_to_none:
            super().zero_grad(set_to_none=False)
            return
        for group in self.param_groups:
            for p in group["params"]:
                p.grad = None

    def __setstate__(self, state: dict) -> None:  # copy.deepcopy and pickle keep only torch's fields
        super().__setstate__(state)
        self._groups = None
        self._cache_if_ready()

    def _cache_if_ready(self) -> None:
        if all("step" in self.state[p] for group in self.param_groups for p in group["params"]):
            self._cache()

    def load_state_dict(self, state_dict: dict) -> None:
        super().load_state_dict(state_dict)  # new state tensors: re-read them before the next step
        self._groups = None
        self._cache_if_ready()


def make_adam(parameters: Iterable[nn.Parameter], lr: float, fused: bool) -> tuple[torch.optim.Adam, str]:
    """Adam over ``parameters`` (in that order) and the name of its implementation.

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
