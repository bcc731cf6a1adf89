"""Does torch.compile pay for the critic step? Eager against compiled forward and backward.

Times the critic half of ``SAC.update`` (Algorithm 1, line 29 without the Adam step: the target
y of Eq. (35) with a' from the actor and the target critics, the loss of Eq. (36) and its backward,
Eq. (37)) at the paper's sizes, eager and through ``torch.compile`` (TorchDynamo, AOTAutograd and
inductor: the forward and the backward each become one compiled graph whose pointwise operations
are fused; the matrix products stay calls to the same library). Both run in one process, interleaved
round by round, on the same minibatches, one torch thread; the gradients are checked equal first.

    python experiments/bench/compiled_loss.py
    python experiments/bench/compiled_loss.py --dims 2d --cpp-wrapper

``--cpp-wrapper`` sets inductor's ``cpp_wrapper`` (the compiled graph's calls made from C++
instead of Python). The noise a' needs is drawn by torch's own generator in both paths
(inductor's ``fallback_random``), so the two compute the same numbers.
"""

from __future__ import annotations

import argparse
import statistics
import sys
import time
from pathlib import Path

import torch
import torch._inductor.config as inductor_config

from etsac.agent.sac import critic_loss, done_mask, soft_q_target

sys.path.insert(0, str(Path(__file__).resolve().parent))
from updates import make  # noqa: E402  (the same learner and buffer as updates.py)


def critic_loss_function(agent):
    """(state, action, reward, next_state, done, alpha) -> the critic loss of Eq. (36), as in ``SAC.update``."""

    def loss(state, action, reward, next_state, done, alpha):
        with torch.no_grad():
            next_action, next_log_prob = agent.actor.sample(next_state)  # a' ~ pi(. | s')
            next_q1, next_q2 = agent.critic_target(next_state, next_action)
            target_q = soft_q_target(reward, done, next_q1, next_q2, next_log_prob, alpha, agent.cfg.gamma)  # Eq. (35)
        q1, q2 = agent.critic(state, action)
        return critic_loss(q1, q2, target_q)  # Eq. (36)

    return loss


def backward(agent, loss_function, batch) -> None:
    """The critic's gradients (Eq. (37)) for one minibatch, left in its parameters' ``.grad``."""
    done = done_mask(batch["terminated"], batch["truncated"], agent.cfg.bootstrap_on_truncation)
    agent.critic_optimizer.zero_grad(set_to_none=True)
    loss_function(batch["state"], batch["action"], batch["reward"], batch["next_state"], done, agent.alpha).backward()


def gradients(agent, loss_function, batch, seed: int) -> list[torch.Tensor]:
    """Copies of the critic's gradients for one minibatch, with torch's generator at ``seed``."""
    torch.manual_seed(seed)
    backward(agent, loss_function, batch)
    return [p.grad.clone() for p in agent.critic.parameters()]


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--dims", nargs="+", choices=["2d", "3d"], default=["2d", "3d"])
    parser.add_argument("--rounds", type=int, default=10, help="interleaved rounds")
    parser.add_argument("--steps", type=int, default=50, help="critic steps per path per round")
    parser.add_argument("--cpp-wrapper", action="store_true", help="inductor's cpp_wrapper")
    args = parser.parse_args()
    torch.set_num_threads(1)
    inductor_config.fallback_random = True  # a' drawn by torch's generator, as in eager
    inductor_config.cpp_wrapper = args.cpp_wrapper
    print(f"# torch {torch.__version__}, one thread, cpp_wrapper={args.cpp_wrapper}")
    for dim in args.dims:
        agent, buffer, batch_size = make(dim)
        eager = critic_loss_function(agent)
        compiled = torch.compile(eager)
        batch = buffer.sample(batch_size)
        start = time.perf_counter()
        compiled_grads = gradients(agent, compiled, batch, seed=1)
        compile_s = time.perf_counter() - start
        eager_grads = gradients(agent, eager, batch, seed=1)
        difference = max((a - b).abs().max().item() for a, b in zip(compiled_grads, eager_grads))
        scale = max(g.abs().max().item() for g in eager_grads)
        if difference > 1e-4 * scale:
            raise SystemExit(
                f"{dim}: the compiled gradients differ from eager by {difference:.3g} (scale {scale:.3g})."
            )
        times: dict[str, list[float]] = {"eager": [], "compiled": []}
        for _ in range(args.rounds):
            for name, function in (("eager", eager), ("compiled", compiled)):
                start = time.perf_counter()
                for _ in range(args.steps):
                    backward(agent, function, buffer.sample(batch_size))
                times[name].append((time.perf_counter() - start) / args.steps)
        eager_ms, compiled_ms = (statistics.median(times[name]) * 1e3 for name in ("eager", "compiled"))
        print(
            f"{dim} b{batch_size}: eager {eager_ms:.3f} ms, compiled {compiled_ms:.3f} ms "
            f"(compiled / eager {compiled_ms / eager_ms:.2f}; compile {compile_s:.0f} s; "
            f"max |gradient difference| {difference:.2g} of {scale:.2g})",
            flush=True,
        )


if __name__ == "__main__":
    main()
